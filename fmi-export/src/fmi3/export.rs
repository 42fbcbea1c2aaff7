//! [`export_fmi3!`](crate::export_fmi3): the 75 FMI 3.0 functions of
//! `fmi3Functions.h` for a model type, each forwarding to
//! [`fmi3::abi`](crate::fmi3::abi). [`export_fmu!`](crate::export_fmu)
//! invokes it, so one library serves both standards.

/// Exports every FMI 3.0 function for the model type (invoked by
/// [`export_fmu!`](crate::export_fmu); not to be invoked on its own).
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod __fmi3_exports {
            #[allow(unused_imports)]
            use super::*;
            use ::std::ffi::c_char;
            use $crate::fmi3::abi;
            use $crate::fmi3::state_machine::Call;
            use $crate::fmi3::types::*;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                logging_on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set_debug_logging::<M>(c, logging_on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::instantiate_other::<M>("fmi3InstantiateModelExchange", name, env, log)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required: *const fmi3ValueReference,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::instantiate_co_simulation::<M>(
                        name,
                        token,
                        resources,
                        visible,
                        logging_on,
                        event_mode_used,
                        early_return_allowed,
                        required,
                        n_required,
                        env,
                        log,
                        update,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::instantiate_other::<M>("fmi3InstantiateScheduledExecution", name, env, log)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::enter_initialization_mode::<M>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3EnterEventMode",
                        Some(Call::EnterEventMode),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Float32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetFloat32", "Float32", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut f64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get::<M, f64>(c, "fmi3GetFloat64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Int8,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetInt8", "Int8", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3UInt8,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetUInt8", "UInt8", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Int16,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetInt16", "Int16", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3UInt16,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetUInt16", "UInt16", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut i32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get::<M, i32>(c, "fmi3GetInt32", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3UInt32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetUInt32", "UInt32", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut i64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get::<M, i64>(c, "fmi3GetInt64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3UInt64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get::<M, u64>(c, "fmi3GetUInt64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get::<M, fmi3Boolean>(c, "fmi3GetBoolean", vr, nvr, values, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get_string::<M>(c, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *mut usize,
                _values: *mut fmi3Binary,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3GetBinary", "Binary", false, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get_set_none::<M>(c, "fmi3GetClock", "Clock", false, vr, nvr, nvr) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Float32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetFloat32", "Float32", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const f64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set::<M, f64>(c, "fmi3SetFloat64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Int8,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get_set_none::<M>(c, "fmi3SetInt8", "Int8", true, vr, nvr, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3UInt8,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetUInt8", "UInt8", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Int16,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetInt16", "Int16", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3UInt16,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetUInt16", "UInt16", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const i32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set::<M, i32>(c, "fmi3SetInt32", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3UInt32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetUInt32", "UInt32", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const i64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set::<M, i64>(c, "fmi3SetInt64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3UInt64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set::<M, u64>(c, "fmi3SetUInt64", vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::set::<M, fmi3Boolean>(c, "fmi3SetBoolean", vr, nvr, values, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set_string::<M>(c, vr, nvr, values, n_values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *const usize,
                _values: *const fmi3Binary,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::get_set_none::<M>(c, "fmi3SetBinary", "Binary", true, vr, nvr, n_values)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get_set_none::<M>(c, "fmi3SetClock", "Clock", true, vr, nvr, nvr) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfVariableDependencies",
                        Some(Call::Dependencies),
                        abi::REASON_DEPENDENCIES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                _dependent: fmi3ValueReference,
                _element_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetVariableDependencies",
                        Some(Call::Dependencies),
                        abi::REASON_DEPENDENCIES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::get_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::set_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::free_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::serialized_fmu_state_size::<M>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::serialize_fmu_state::<M>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::deserialize_fmu_state::<M>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetDirectionalDerivative",
                        Some(Call::Derivatives),
                        abi::REASON_DERIVATIVES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetAdjointDerivative",
                        Some(Call::Derivatives),
                        abi::REASON_DERIVATIVES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3EnterConfigurationMode",
                        Some(Call::EnterConfigurationMode),
                        abi::REASON_CONFIGURATION,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3ExitConfigurationMode",
                        Some(Call::ExitConfigurationMode),
                        abi::REASON_CONFIGURATION,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetIntervalDecimal",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetIntervalFraction",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetShiftDecimal",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetShiftFraction",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3SetIntervalDecimal",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3SetIntervalFraction",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3SetShiftDecimal",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3SetShiftFraction",
                        Some(Call::Clock),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3EvaluateDiscreteStates",
                        Some(Call::DiscreteStates),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _update: *mut fmi3Boolean,
                _terminate: *mut fmi3Boolean,
                _nominals: *mut fmi3Boolean,
                _values: *mut fmi3Boolean,
                _next_defined: *mut fmi3Boolean,
                _next: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3UpdateDiscreteStates",
                        Some(Call::DiscreteStates),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(c, "fmi3EnterContinuousTimeMode", None, abi::REASON_ME)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_set_prior: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate: *mut fmi3Boolean,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(c, "fmi3CompletedIntegratorStep", None, abi::REASON_ME)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(
                c: fmi3Instance,
                _time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi3SetTime", None, abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _x: *const fmi3Float64,
                _nx: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi3SetContinuousStates", None, abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _dx: *mut fmi3Float64,
                _nx: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetContinuousStateDerivatives",
                        None,
                        abi::REASON_ME,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                _z: *mut fmi3Float64,
                _nz: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi3GetEventIndicators", None, abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                _x: *mut fmi3Float64,
                _nx: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi3GetContinuousStates", None, abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _x: *mut fmi3Float64,
                _nx: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNominalsOfContinuousStates",
                        None,
                        abi::REASON_ME,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(c, "fmi3GetNumberOfEventIndicators", None, abi::REASON_ME)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetNumberOfContinuousStates",
                        None,
                        abi::REASON_ME,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3EnterStepMode",
                        Some(Call::EnterStepMode),
                        abi::REASON_EVENTS,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _orders: *const fmi3Int32,
                _values: *mut fmi3Float64,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi3GetOutputDerivatives",
                        Some(Call::GetOutputDerivatives),
                        abi::REASON_OUTPUT_DERIVATIVES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_set_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::do_step::<M>(
                        c,
                        t,
                        h,
                        no_set_prior,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                _clock: fmi3ValueReference,
                _time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: the host's arguments, under the FMI 3.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(c, "fmi3ActivateModelPartition", None, abi::REASON_ME)
                }
            }
        }
    };
}
