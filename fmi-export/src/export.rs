//! [`export_fmu!`](crate::export_fmu): the one line an FMU crate needs.

/// Exports every FMI 2.0 and every FMI 3.0 function for the model type
/// (one library for both standards), plus
/// `pub fn model_description_xml() -> String`, its FMI 3.0 twin
/// `pub fn model_description_xml3() -> String`,
/// `pub fn terminals_and_icons_xml() -> String` (FMI 3.0, empty without
/// terminals) and `pub fn documentation_html() -> String` for the
/// packaging tool.
///
/// ```
/// // In the FMU crate (`crate-type = ["cdylib", "rlib"]`), with a type
/// // that implements `fmi_export::CoSimModel`, as the reference FMU
/// // `fmi-export-demo` does:
/// //     fmi_export::export_fmu!(Oscillator);
/// let xml = fmi_export_demo::model_description_xml();
/// assert!(xml.contains("modelIdentifier=\"DemoOscillator\""));
/// ```
///
/// Invoke it once per shared library: the C symbols have fixed names.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The `modelDescription.xml` of this FMU.
        pub fn model_description_xml() -> ::std::string::String {
            $crate::model_description_xml::<$model>()
        }

        /// The FMI 3.0 `modelDescription.xml` of this FMU.
        pub fn model_description_xml3() -> ::std::string::String {
            $crate::fmi3::model_description_xml::<$model>()
                .unwrap_or_else(|e| panic!("no FMI 3.0 view of the table: {e}"))
        }

        /// The FMI 3.0 `terminalsAndIcons.xml` of this FMU (empty: none).
        pub fn terminals_and_icons_xml() -> ::std::string::String {
            $crate::fmi3::terminals_and_icons_xml::<$model>()
                .unwrap_or_else(|e| panic!("the terminals do not fit the table: {e}"))
                .unwrap_or_default()
        }

        $crate::export_fmi3!($model);

        /// The `documentation/index.html` of this FMU.
        pub fn documentation_html() -> ::std::string::String {
            $crate::documentation_html::<$model>()
        }

        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod __fmi2_exports {
            #[allow(unused_imports)]
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::abi;
            use $crate::types::*;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_debug_logging::<M>(c, logging_on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::instantiate::<M>(
                        instance_name,
                        fmu_type,
                        guid,
                        resources,
                        functions,
                        visible,
                        logging_on,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::setup_experiment::<M>(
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
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::set_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::free_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::serialized_fmu_state_size::<M>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::serialize_fmu_state::<M>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::de_serialize_fmu_state::<M>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        abi::REASON_DIRECTIONAL,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2EnterEventMode", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2NewDiscreteStates", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_prior: fmi2Boolean,
                _enter_event_mode: *mut fmi2Boolean,
                _terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2CompletedIntegratorStep", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _time: fmi2Real) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2SetTime", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2SetContinuousStates", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _dx: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2GetDerivatives", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _z: *mut fmi2Real,
                _nz: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2GetEventIndicators", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2GetContinuousStates", abi::REASON_ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _nx: usize,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", abi::REASON_ME)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        abi::REASON_INPUT_DERIVATIVES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe {
                    abi::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        abi::REASON_OUTPUT_DERIVATIVES,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::do_step::<M>(c, t, h, no_set_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::unsupported::<M>(c, "fmi2CancelStep", abi::REASON_CANCEL) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: c_int,
                value: *mut c_int,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: c_int,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_real_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: c_int,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_integer_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: c_int,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_boolean_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: c_int,
                value: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the host's arguments, under the FMI 2.0 contract of `abi`.
                unsafe { abi::get_string_status::<M>(c, kind, value) }
            }
        }
    };
}
