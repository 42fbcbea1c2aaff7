//! The FMI 3.0 C functions as generic Rust functions: [`export_fmu!`]
//! forwards each `fmi3*` symbol to the function of the same name here,
//! beside the FMI 2.0 ones of [`crate::abi`].
//!
//! As for FMI 2.0: every pointer is checked, every call runs under
//! `catch_unwind`, failures are logged (the message as data, a non-NULL
//! category) and a refused call moves the instance on as the FMI 3.0
//! state machine says ([`after_failure`]). What FMI 3.0 adds is handled
//! here: `nValues` against the variables' lengths (arrays), `time` as a
//! variable, sized integer types, `fmi3DoStep`'s out-arguments
//! (`earlyReturn` is never set: `mightReturnEarlyFromDoStep="false"`).
//!
//! # Safety
//!
//! The functions are `unsafe` because they dereference the host's
//! pointers; the host must follow the FMI 3.0 calling conventions.

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::access::Slot;
use super::instance::{Instance3, INSTANCE3_MAGIC};
use super::model_variables::ModelVariables;
use super::state_machine::{allowed, Call};
use super::types::*;
use crate::abi::{non_null, panic_message, slice_in, slice_out, write_out};
use crate::instance::{category_for, Failure, Instance, Outcome, SavedState, SAVED_STATE_MAGIC};
use crate::logger::{Logger, CAT_ERROR};
use crate::model::{CoSimModel, InstanceContext, Status};
use crate::validate_model;

/// The instance behind `c`, if `c` is non-NULL and carries the FMI 3.0 tag.
unsafe fn instance_mut<'a, M: CoSimModel>(c: fmi3Instance) -> Option<&'a mut Instance3<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-NULL instances come from `instantiate_co_simulation::<M>`
    // (host contract); the tag is the first field either standard writes.
    let inst = unsafe { &mut *(c as *mut Instance3<M>) };
    (inst.magic == INSTANCE3_MAGIC).then_some(inst)
}

fn conclude<M: CoSimModel>(
    inst: &mut Instance3<M>,
    func: &str,
    result: std::thread::Result<Outcome>,
) -> fmi3Status {
    match result {
        Ok(Ok(status)) => status.to_fmi3(),
        Ok(Err(f)) => {
            let status = f.status.max(Status::Warning);
            inst.inner.log.log(
                status,
                category_for(status),
                format!("{func}: {}", f.message),
            );
            if status >= Status::Error {
                inst.fail(status == Status::Fatal);
            }
            status.to_fmi3()
        }
        Err(payload) => {
            inst.inner.poisoned = true;
            inst.fail(false);
            let msg = format!(
                "{func}: internal error (panic): {}",
                panic_message(payload.as_ref())
            );
            let _ = catch_unwind(AssertUnwindSafe(|| inst.inner.log.error(CAT_ERROR, msg)));
            fmi3Status::fmi3Error
        }
    }
}

fn guarded<M: CoSimModel>(
    inst: Option<&mut Instance3<M>>,
    func: &'static str,
    call: Option<Call>,
    f: impl FnOnce(&mut Instance3<M>) -> Outcome,
) -> fmi3Status {
    let Some(inst) = inst else {
        return fmi3Status::fmi3Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        inst.inner.log.trace(|| func.to_owned());
        if let Some(call) = call {
            if !allowed(call, inst.state) {
                return Err(Failure::error(format!(
                    "not allowed in {}",
                    inst.state.name()
                )));
            }
        }
        f(&mut *inst)
    }));
    conclude(inst, func, result)
}

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// FMI 3.0's `resourcePath` (a directory path) as the `file:` URI the
/// shared [`InstanceContext`] holds.
fn resource_uri(path: &str) -> String {
    let p = path.replace('\\', "/").replace('%', "%25");
    if p.starts_with('/') {
        format!("file://{p}")
    } else {
        format!("file:///{p}")
    }
}

// ---- instantiation ----------------------------------------------------------

/// `fmi3InstantiateCoSimulation`: NULL (after a log message, if a logger
/// is given) on any problem.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: CoSimModel>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let text = |p: fmi3String| {
        // SAFETY: non-NULL, and NUL-terminated by the FMI contract.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let name = text(instance_name);
    let token = text(token);
    let resources = text(resource_path);
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        let categories = info.log_categories.iter().map(|c| c.name.clone()).collect();
        let log = Logger::fmi3(
            log_message,
            env,
            name.as_deref().unwrap_or(""),
            categories,
            logging_on != 0,
        );
        let refuse = |log: &Logger, msg: String| {
            log.error(CAT_ERROR, format!("fmi3InstantiateCoSimulation: {msg}"));
            Err(())
        };
        let Some(name) = name.clone() else {
            return refuse(&log, "instanceName is NULL".to_owned());
        };
        if event_mode_used != 0 {
            return refuse(
                &log,
                format!(
                    "eventModeUsed = true, but {} has hasEventMode=\"false\" (no clocks, no events)",
                    info.model_identifier
                ),
            );
        }
        if n_required_intermediate != 0 {
            return refuse(
                &log,
                "requiredIntermediateVariables given, but providesIntermediateUpdate=\"false\""
                    .to_owned(),
            );
        }
        let (vars, handles) = crate::model::declared::<M>();
        if let Err(problems) = validate_model(&info, &vars) {
            return refuse(
                &log,
                format!("invalid variable table: {}", problems.join("; ")),
            );
        }
        let view = match ModelVariables::of_table(&vars) {
            Ok(v) => v,
            Err(e) => return refuse(&log, format!("invalid variable table: {e}")),
        };
        let expected = super::xml::instantiation_token(&info, &vars, &view);
        match token.as_deref() {
            None => return refuse(&log, "instantiationToken is NULL".to_owned()),
            Some(g) if g != expected => {
                return refuse(
                    &log,
                    format!(
                        "instantiationToken {g} does not match {} (token {expected}; an FMI 2.0 GUID is not an FMI 3.0 token)",
                        info.model_identifier
                    ),
                )
            }
            Some(_) => {}
        }
        let ctx = InstanceContext {
            instance_name: name,
            resource_location: resources.as_deref().map(resource_uri),
            visible: visible != 0,
        };
        let model = M::instantiate(&ctx, &handles);
        let start = info
            .default_experiment
            .as_ref()
            .map_or(0.0, |e| e.start_time);
        log.trace(|| "fmi3InstantiateCoSimulation: instance created".to_owned());
        let inner = Instance::new(model, vars, handles, &info, expected, log, ctx, start);
        Ok(Box::new(Instance3::new(inner, view)))
    }));
    match result {
        Ok(Ok(inst)) => Box::into_raw(inst).cast(),
        Ok(Err(())) => std::ptr::null_mut(),
        Err(payload) => {
            let msg = format!(
                "fmi3InstantiateCoSimulation: internal error (panic): {}",
                panic_message(payload.as_ref())
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                let log = Logger::fmi3(
                    log_message,
                    env,
                    name.as_deref().unwrap_or(""),
                    vec![CAT_ERROR.to_owned()],
                    true,
                );
                log.error(CAT_ERROR, msg);
            }));
            std::ptr::null_mut()
        }
    }
}

/// The interface types this FMU does not provide: NULL and a message.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate_other<M: CoSimModel>(
    func: &'static str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = (!instance_name.is_null()).then(|| {
            // SAFETY: non-NULL, and NUL-terminated by the FMI contract.
            unsafe { CStr::from_ptr(instance_name) }
                .to_string_lossy()
                .into_owned()
        });
        let info = M::info();
        let log = Logger::fmi3(
            log_message,
            env,
            name.as_deref().unwrap_or(""),
            vec![CAT_ERROR.to_owned()],
            true,
        );
        log.error(
            CAT_ERROR,
            format!(
                "{func}: {} implements Co-Simulation only",
                info.model_identifier
            ),
        );
    }));
    std::ptr::null_mut()
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi3Instance) {
    // SAFETY: forwarded host contract.
    let Some(inst) = (unsafe { instance_mut::<M>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        inst.inner.log.trace(|| "fmi3FreeInstance".to_owned());
        inst.magic = 0;
        inst.inner.magic = 0;
        for p in inst.inner.fmu_states.drain() {
            // SAFETY: the registry only holds boxes this instance created.
            drop(unsafe { Box::from_raw(p as *mut SavedState) });
        }
        // SAFETY: created by Box::into_raw in `instantiate_co_simulation`.
        drop(unsafe { Box::from_raw(c as *mut Instance3<M>) });
    }));
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi3SetDebugLogging",
        Some(Call::SetDebugLogging),
        |inst| {
            // SAFETY: `categories` holds `n` strings (FMI contract).
            let cats = unsafe { slice_in(categories, n, "categories") }?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in cats.iter().enumerate() {
                non_null(p, &format!("categories[{i}]"))?;
                // SAFETY: non-NULL strings are NUL-terminated (FMI contract).
                names.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
            }
            inst.inner
                .log
                .set_debug_logging(logging_on != 0, &names)
                .map_err(Failure::error)?;
            Ok(Status::Ok)
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: CoSimModel>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    let call = Some(Call::EnterInitializationMode);
    guarded(inst, "fmi3EnterInitializationMode", call, |inst| {
        inst.enter_initialization(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    let call = Some(Call::ExitInitializationMode);
    guarded(
        inst,
        "fmi3ExitInitializationMode",
        call,
        Instance3::exit_initialization,
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn terminate<M: CoSimModel>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi3Terminate",
        Some(Call::Terminate),
        Instance3::terminate,
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn reset<M: CoSimModel>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3Reset", Some(Call::Reset), Instance3::reset)
}

// ---- get / set ------------------------------------------------------------------

/// One value of an `fmi3Set{Type}` call, as the store takes it.
#[derive(Clone, Copy)]
pub enum Incoming {
    Real(f64),
    Integer(i64),
    /// A seed's value: the 32 bits of its Integer, unsigned.
    Seed(u64),
    Boolean(bool),
}

/// A value FMI 3.0 exchanges in a numeric or Boolean get/set, and how it
/// maps onto the store.
pub trait Fmi3Value: Copy {
    /// The function family (`"Float64"`, `"Int32"`, ...).
    const ACCESS: &'static str;
    fn read(slot: Slot, time: f64, store: &crate::store::Store) -> Self;
    fn incoming(self) -> Incoming;
}

impl Fmi3Value for f64 {
    const ACCESS: &'static str = "Float64";
    fn read(slot: Slot, time: f64, store: &crate::store::Store) -> f64 {
        match slot {
            Slot::Time => time,
            Slot::Store { index, .. } => store.reals[index],
        }
    }
    fn incoming(self) -> Incoming {
        Incoming::Real(self)
    }
}

impl Fmi3Value for i32 {
    const ACCESS: &'static str = "Int32";
    fn read(slot: Slot, _: f64, store: &crate::store::Store) -> i32 {
        match slot {
            Slot::Time => 0,
            Slot::Store { index, .. } => store.integers[index],
        }
    }
    fn incoming(self) -> Incoming {
        Incoming::Integer(i64::from(self))
    }
}

/// Enumerations.
impl Fmi3Value for i64 {
    const ACCESS: &'static str = "Int64";
    fn read(slot: Slot, _: f64, store: &crate::store::Store) -> i64 {
        match slot {
            Slot::Time => 0,
            Slot::Store { index, .. } => i64::from(store.integers[index]),
        }
    }
    fn incoming(self) -> Incoming {
        Incoming::Integer(self)
    }
}

/// Seeds: the Integer's 32 bits read as unsigned.
impl Fmi3Value for u64 {
    const ACCESS: &'static str = "UInt64";
    fn read(slot: Slot, _: f64, store: &crate::store::Store) -> u64 {
        match slot {
            Slot::Time => 0,
            Slot::Store { index, .. } => u64::from(store.integers[index] as u32),
        }
    }
    fn incoming(self) -> Incoming {
        Incoming::Seed(self)
    }
}

/// `fmi3Boolean` (C `bool`, read as a byte: any non-zero is true).
impl Fmi3Value for u8 {
    const ACCESS: &'static str = "Boolean";
    fn read(slot: Slot, _: f64, store: &crate::store::Store) -> u8 {
        match slot {
            Slot::Time => 0,
            Slot::Store { index, .. } => u8::from(store.booleans[index]),
        }
    }
    fn incoming(self) -> Incoming {
        Incoming::Boolean(self != 0)
    }
}

/// `fmi3Get{Float64, Int32, Int64, UInt64, Boolean}`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get<M: CoSimModel, T: Fmi3Value>(
    c: fmi3Instance,
    func: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, func, Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "valueReferences") }?;
        inst.check(func, T::ACCESS, vrs, n_values)?;
        // SAFETY: `values` has room for `nValues` values (FMI contract).
        let out = unsafe { slice_out(values, n_values, "values") }?;
        inst.get(vrs, |k, slot, i| out[k] = T::read(slot, i.time, &i.store))
    })
}

/// `fmi3Set{Float64, Int32, Int64, UInt64, Boolean}`: all values checked (NaN,
/// bounds, enumeration items, settable now) before any is written.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set<M: CoSimModel, T: Fmi3Value>(
    c: fmi3Instance,
    func: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, func, Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "valueReferences") }?;
        inst.check(func, T::ACCESS, vrs, n_values)?;
        // SAFETY: `values` holds `nValues` values (FMI contract).
        let input = unsafe { slice_in(values, n_values, "values") }?;
        inst.set(vrs, |k| input[k].incoming())
    })
}

/// The get/set functions of types no variable here has (Float32, the
/// 8-, 16- and other unsigned integers, Binary, Clock): only empty calls pass;
/// any value reference is named as not of that type.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_set_none<M: CoSimModel>(
    c: fmi3Instance,
    func: &'static str,
    access: &'static str,
    set: bool,
    vr: *const fmi3ValueReference,
    nvr: usize,
    n_values: usize,
) -> fmi3Status {
    let call = if set { Call::Set } else { Call::Get };
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, func, Some(call), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "valueReferences") }?;
        inst.check(func, access, vrs, n_values)?;
        Ok(Status::Ok)
    })
}

/// `fmi3GetString`: the strings stay valid until the next `fmi3GetString`
/// on the instance (or its end).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3GetString", Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "valueReferences") }?;
        inst.check("fmi3GetString", "String", vrs, n_values)?;
        // SAFETY: `values` has room for `nValues` strings (FMI contract).
        let out = unsafe { slice_out(values, n_values, "values") }?;
        let mut buf = Vec::with_capacity(n_values);
        inst.get(vrs, |_, slot, i| {
            let s = match slot {
                Slot::Store { index, .. } => i.store.strings[index].replace('\0', "\u{fffd}"),
                Slot::Time => String::new(),
            };
            buf.push(CString::new(s).expect("NULs replaced"));
        })?;
        inst.string_buf = buf;
        for (o, s) in out.iter_mut().zip(&inst.string_buf) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3SetString", Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "valueReferences") }?;
        inst.check("fmi3SetString", "String", vrs, n_values)?;
        // SAFETY: `values` holds `nValues` strings (FMI contract).
        let ptrs = unsafe { slice_in(values, n_values, "values") }?;
        let mut strings = Vec::with_capacity(n_values);
        for (i, &p) in ptrs.iter().enumerate() {
            non_null(p, &format!("values[{i}]"))?;
            // SAFETY: non-NULL strings are NUL-terminated (FMI contract).
            let s = unsafe { CStr::from_ptr(p) }
                .to_str()
                .map_err(|_| Failure::error(format!("values[{i}] is not UTF-8")))?;
            strings.push(s.to_owned());
        }
        // Strings are scalars here: one table entry per value reference.
        let mut store_vrs = Vec::with_capacity(nvr);
        for &v in vrs {
            let var = inst.view.get(v).expect("checked");
            let t = var.elements.as_ref().map_or(0, |r| r.start);
            store_vrs.push(inst.inner.vars[t].vr);
        }
        inst.inner.set_string(&store_vrs, strings)
    })
}

// ---- FMU state ------------------------------------------------------------------

/// The boxed state behind `s`, if this instance created it and has not
/// freed it (borrowed with the instance: the instance owns its states).
fn saved_state<M: CoSimModel>(
    inst: &mut Instance3<M>,
    s: fmi3FMUState,
) -> Result<&mut SavedState, Failure> {
    if s.is_null() {
        return Err(Failure::error("FMUState is NULL"));
    }
    if !inst.inner.fmu_states.contains(&(s as usize)) {
        return Err(Failure::error(format!(
            "FMUState {s:p} was not created by this instance (or was freed)"
        )));
    }
    // SAFETY: the registry only holds live boxes this instance created
    // (added in `register`, removed as they are freed); the `&mut` of the
    // instance makes this the only reference to it.
    let saved = unsafe { &mut *(s as *mut SavedState) };
    if saved.magic != SAVED_STATE_MAGIC {
        return Err(Failure::error(format!("FMUState {s:p} is damaged")));
    }
    Ok(saved)
}

fn register<M: CoSimModel>(inst: &mut Instance3<M>, bytes: Vec<u8>) -> fmi3FMUState {
    let p = Box::into_raw(Box::new(SavedState {
        magic: SAVED_STATE_MAGIC,
        bytes,
    }));
    inst.inner.fmu_states.insert(p as usize);
    p.cast()
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3GetFMUState", Some(Call::FmuState), |inst| {
        non_null(state, "FMUState")?;
        // SAFETY: non-NULL, so the host's fmi3FMUState variable (FMI contract).
        let current = unsafe { *state };
        let bytes = inst.inner.snapshot()?;
        if current.is_null() {
            let p = register(inst, bytes);
            // SAFETY: as above, writable.
            unsafe { *state = p };
        } else {
            // As in FMI 2.0: a non-NULL *FMUState is overwritten in place.
            saved_state(inst, current)?.bytes = bytes;
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3SetFMUState", Some(Call::FmuState), |inst| {
        let bytes = std::mem::take(&mut saved_state(inst, state)?.bytes);
        let result = inst.restore(&bytes);
        saved_state(inst, state)?.bytes = bytes;
        result
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3FreeFMUState", Some(Call::FmuState), |inst| {
        non_null(state, "FMUState")?;
        // SAFETY: non-NULL, so the host's fmi3FMUState variable (FMI contract).
        let s = unsafe { *state };
        if s.is_null() {
            return Ok(Status::Ok); // freeing NULL is ignored
        }
        saved_state(inst, s)?;
        inst.inner.fmu_states.remove(&(s as usize));
        // SAFETY: a live box this instance created (checked just above), out
        // of the registry now, so freed exactly once.
        drop(unsafe { Box::from_raw(s.cast::<SavedState>()) });
        // SAFETY: as above, writable.
        unsafe { *state = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi3SerializedFMUStateSize",
        Some(Call::FmuState),
        |inst| {
            non_null(size, "size")?;
            let n = saved_state(inst, state)?.bytes.len();
            // SAFETY: `size` is the host's writable size_t (FMI contract).
            unsafe { write_out(size, n, "size") }?;
            Ok(Status::Ok)
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi3SerializeFMUState",
        Some(Call::FmuState),
        |inst| {
            let saved = saved_state(inst, state)?;
            let n = saved.bytes.len();
            if size < n {
                return Err(Failure::error(format!(
                    "buffer of {size} bytes is too small, {n} needed"
                )));
            }
            // SAFETY: `serializedState` has room for `size` >= n bytes (FMI contract).
            let out = unsafe { slice_out(bytes, n, "serializedState") }?;
            out.copy_from_slice(&saved.bytes);
            Ok(Status::Ok)
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: CoSimModel>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi3DeserializeFMUState",
        Some(Call::FmuState),
        |inst| {
            non_null(state, "FMUState")?;
            // SAFETY: `serializedState` holds `size` bytes (FMI contract).
            let data = unsafe { slice_in(bytes, size, "serializedState") }?;
            inst.inner.check_snapshot(data)?;
            // SAFETY: non-NULL, so the host's fmi3FMUState variable (FMI contract).
            let current = unsafe { *state };
            if !current.is_null() && inst.inner.fmu_states.contains(&(current as usize)) {
                saved_state(inst, current)?.bytes = data.to_vec();
            } else {
                let p = register(inst, data.to_vec());
                // SAFETY: as above, writable.
                unsafe { *state = p };
            }
            Ok(Status::Ok)
        },
    )
}

// ---- stepping -------------------------------------------------------------------

/// `fmi3DoStep`: synchronous, never early (`earlyReturn` false,
/// `lastSuccessfulTime` the time reached), no events, never asks to end.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: CoSimModel>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi3DoStep", Some(Call::DoStep), |inst| {
        inst.inner
            .log
            .trace(|| format!("fmi3DoStep(t = {t}, h = {h})"));
        non_null(event_handling_needed, "eventHandlingNeeded")?;
        non_null(terminate_simulation, "terminateSimulation")?;
        non_null(early_return, "earlyReturn")?;
        non_null(last_successful_time, "lastSuccessfulTime")?;
        // SAFETY: each out-argument is the host's writable fmi3Boolean
        // (FMI contract), non-NULL (checked above).
        unsafe { *event_handling_needed = fmi3False };
        // SAFETY: as above.
        unsafe { *terminate_simulation = fmi3False };
        // SAFETY: as above.
        unsafe { *early_return = fmi3False };
        let r = inst.do_step(t, h);
        // SAFETY: the host's writable fmi3Float64, non-NULL (checked above).
        unsafe { *last_successful_time = inst.inner.time };
        r
    })
}

/// Functions this FMU does not provide: `fmi3Error` and a message naming
/// the function and the reason. `call`: the row of the state machine
/// whose rule applies first (a call out of order is named as such).
///
/// # Safety
/// See the module documentation.
pub unsafe fn unsupported<M: CoSimModel>(
    c: fmi3Instance,
    func: &'static str,
    call: Option<Call>,
    reason: &'static str,
) -> fmi3Status {
    // SAFETY: the host's instance (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, func, call, |_| {
        Err(Failure::error(format!("not supported ({reason})")))
    })
}

pub const REASON_ME: &str = "this FMU implements Co-Simulation only";
pub const REASON_EVENTS: &str = "hasEventMode=\"false\": no clocks, no events";
pub const REASON_CONFIGURATION: &str = "the FMU has no structural parameters";
pub const REASON_DERIVATIVES: &str =
    "providesDirectionalDerivatives=\"false\", providesAdjointDerivatives=\"false\"";
pub const REASON_DEPENDENCIES: &str =
    "the dependencies are those of modelDescription.xml (providesPerElementDependencies=\"false\")";
pub const REASON_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder=\"0\"";
