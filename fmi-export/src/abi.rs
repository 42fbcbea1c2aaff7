//! The FMI 2.0 C functions as generic Rust functions: [`export_fmu!`]
//! forwards each exported symbol to the function of the same name here.
//!
//! Every function checks its pointers, runs the call under
//! `catch_unwind`, logs failures and applies the state-machine rules; no
//! panic crosses the C boundary. A failure with status Error moves the
//! instance to the Error state (FMI 2.0: only Reset, FreeInstance, Get*,
//! SetFMUstate and the like remain possible), Fatal to Fatal.
//!
//! # Safety
//!
//! The functions are `unsafe` because they dereference the host's pointers;
//! the host must follow the FMI 2.0 calling conventions: a component from
//! `fmi2Instantiate` of the same FMU, not yet freed and not in another call
//! at the same time; arrays of the given lengths; NUL-terminated strings;
//! writable out-parameters. Each dereference is its own `unsafe` block
//! saying which of these it relies on; everything else is safe Rust on the
//! instance.
//!
//! [`export_fmu!`]: crate::export_fmu

use std::any::Any;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{
    category_for, Failure, Instance, Outcome, SavedState, INSTANCE_MAGIC, SAVED_STATE_MAGIC,
};
use crate::logger::{Logger, CAT_ERROR};
use crate::model::{CoSimModel, InstanceContext, Status};
use crate::state_machine::{allowed, Call, State};
use crate::types::*;
use crate::{validate_model, xml};

pub(crate) fn panic_message(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".to_owned())
}

/// The instance behind `c`, if `c` is non-NULL and carries the instance tag.
///
/// # Safety
/// `c` is NULL or a component that `instantiate::<M>` returned and
/// `free_instance::<M>` has not freed, and no other call on it is under way
/// (FMI 2.0 forbids concurrent calls on one instance).
unsafe fn instance_mut<'a, M: CoSimModel>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-NULL, so by the caller's contract a live `Instance<M>`
    // boxed by `instantiate::<M>`, borrowed by nobody else.
    let inst = unsafe { &mut *c.cast::<Instance<M>>() };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Turns the outcome of a call into its status: logs failures, applies the
/// state transitions for Error/Fatal, and contains panics.
fn conclude<M: CoSimModel>(
    inst: &mut Instance<M>,
    func: &str,
    result: std::thread::Result<Outcome>,
) -> fmi2Status {
    match result {
        Ok(Ok(status)) => status.to_fmi2(),
        Ok(Err(f)) => {
            let status = f.status.max(Status::Warning);
            inst.log.log(
                status,
                category_for(status),
                format!("{func}: {}", f.message),
            );
            match status {
                Status::Fatal => inst.state = State::Fatal,
                Status::Error if inst.state != State::Fatal => inst.state = State::Error,
                _ => {}
            }
            status.to_fmi2()
        }
        Err(payload) => {
            inst.poisoned = true;
            if inst.state != State::Fatal {
                inst.state = State::Error;
            }
            let msg = format!(
                "{func}: internal error (panic): {}",
                panic_message(payload.as_ref())
            );
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log.error(CAT_ERROR, msg)));
            fmi2Status::fmi2Error
        }
    }
}

/// Runs `f` on the instance (`None`: not an instance, fmi2Error) if `call`
/// is allowed in its state.
fn guarded<M: CoSimModel>(
    inst: Option<&mut Instance<M>>,
    func: &'static str,
    call: Option<Call>,
    f: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    guarded_traced(inst, func, || func.to_owned(), call, f)
}

/// [`guarded`] with the `logCalls` message (e.g. with the arguments).
fn guarded_traced<M: CoSimModel>(
    inst: Option<&mut Instance<M>>,
    func: &'static str,
    trace: impl FnOnce() -> String,
    call: Option<Call>,
    f: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    let Some(inst) = inst else {
        return fmi2Status::fmi2Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        inst.log.trace(trace);
        if let Some(call) = call {
            if !allowed(call, inst.state) {
                return Err(Failure::error(format!(
                    "not allowed in state {:?}",
                    inst.state
                )));
            }
        }
        f(&mut *inst)
    }));
    conclude(inst, func, result)
}

/// Refuses a length no array of `T` can have.
fn check_length<T>(n: usize, what: &str) -> Result<(), Failure> {
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::error(format!("{what}: length {n} is impossible")));
    }
    Ok(())
}

/// A host array of `n` elements as a slice (NULL is fine only for `n == 0`).
///
/// # Safety
/// A non-NULL `p` points to `n` initialised elements that stay valid and
/// unchanged for `'a` (the host's arrays during the call).
pub(crate) unsafe fn slice_in<'a, T>(
    p: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], Failure> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Failure::error(format!("{what} is NULL (length {n})")));
    }
    check_length::<T>(n, what)?;
    // SAFETY: non-NULL, and by the caller's contract `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A writable host array of `n` elements as a slice.
///
/// # Safety
/// A non-NULL `p` points to `n` writable elements that nothing else
/// accesses during `'a`.
pub(crate) unsafe fn slice_out<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Failure> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Failure::error(format!("{what} is NULL (length {n})")));
    }
    check_length::<T>(n, what)?;
    // SAFETY: non-NULL, and by the caller's contract `n` writable elements
    // nobody else touches.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A host string as UTF-8 (lossily; `None` for NULL).
///
/// # Safety
/// A non-NULL `p` points to a NUL-terminated string.
unsafe fn host_text(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and by the caller's contract NUL-terminated.
    let s = unsafe { CStr::from_ptr(p) };
    Some(s.to_string_lossy().into_owned())
}

/// `*p = v` for a host's out-parameter, refused when `p` is NULL.
///
/// # Safety
/// A non-NULL `p` points to a writable `T`.
pub(crate) unsafe fn write_out<T>(p: *mut T, v: T, what: &str) -> Result<(), Failure> {
    non_null(p, what)?;
    // SAFETY: non-NULL, and by the caller's contract writable.
    unsafe { p.write(v) };
    Ok(())
}

pub(crate) fn non_null<T>(p: *const T, what: &str) -> Result<(), Failure> {
    if p.is_null() {
        Err(Failure::error(format!("{what} is NULL")))
    } else {
        Ok(())
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

// ---- instantiation ----------------------------------------------------------

/// `fmi2Instantiate`: NULL (after a log message, if a logger is given) on
/// any problem.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate<M: CoSimModel>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, so the host's callback struct (FMI contract).
    let cb = unsafe { *functions };
    // SAFETY: the strings are NULL or NUL-terminated (FMI contract).
    let name = unsafe { host_text(instance_name) };
    // SAFETY: as above.
    let guid = unsafe { host_text(fmu_guid) };
    // SAFETY: as above.
    let resources = unsafe { host_text(resource_location) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        let categories = info.log_categories.iter().map(|c| c.name.clone()).collect();
        let log = Logger::new(
            cb.logger,
            cb.componentEnvironment,
            name.as_deref().unwrap_or(""),
            categories,
            logging_on != 0,
        );
        let refuse = |log: &Logger, msg: String| {
            log.error(CAT_ERROR, format!("fmi2Instantiate: {msg}"));
            Err(())
        };
        let Some(name) = name.clone() else {
            return refuse(&log, "instanceName is NULL".to_owned());
        };
        if fmu_type != fmi2CoSimulation {
            return refuse(
                &log,
                format!(
                    "fmuType = {fmu_type} requested, but {} supports Co-Simulation only",
                    info.model_identifier
                ),
            );
        }
        let (vars, handles) = crate::model::declared::<M>();
        if let Err(problems) = validate_model(&info, &vars) {
            return refuse(
                &log,
                format!("invalid variable table: {}", problems.join("; ")),
            );
        }
        let expected = xml::guid(&info, &vars);
        match guid.as_deref() {
            None => return refuse(&log, "fmuGUID is NULL".to_owned()),
            Some(g) if g != expected => {
                return refuse(
                    &log,
                    format!(
                        "fmuGUID {g} does not match {} (GUID {expected})",
                        info.model_identifier
                    ),
                )
            }
            Some(_) => {}
        }
        let ctx = InstanceContext {
            instance_name: name,
            resource_location: resources.clone(),
            visible: visible != 0,
        };
        let model = M::instantiate(&ctx, &handles);
        let start = info
            .default_experiment
            .as_ref()
            .map_or(0.0, |e| e.start_time);
        log.trace(|| {
            let res = ctx.resource_location.as_deref().unwrap_or("(none)");
            format!("fmi2Instantiate: instance created, resources at {res}")
        });
        Ok(Box::new(Instance::new(
            model, vars, handles, &info, expected, log, ctx, start,
        )))
    }));
    match result {
        Ok(Ok(inst)) => Box::into_raw(inst).cast(),
        Ok(Err(())) => std::ptr::null_mut(),
        Err(payload) => {
            let msg = format!(
                "fmi2Instantiate: internal error (panic): {}",
                panic_message(payload.as_ref())
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                let log = Logger::new(
                    cb.logger,
                    cb.componentEnvironment,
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

/// `fmi2FreeInstance`: frees the instance and any FMU states it still owns.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_instance<M: CoSimModel>(c: fmi2Component) {
    // SAFETY: the host's component (module contract).
    let Some(inst) = (unsafe { instance_mut::<M>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        inst.log.trace(|| "fmi2FreeInstance".to_owned());
        inst.magic = 0;
        for p in inst.fmu_states.drain() {
            // SAFETY: the registry only holds boxes this instance created
            // and has not freed; each is removed from it as it is freed.
            drop(unsafe { Box::from_raw(p as *mut SavedState) });
        }
        // SAFETY: `c` is the box `instantiate` made; `inst` is not used
        // after this, and the host does not use `c` again (FMI contract).
        drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
    }));
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: CoSimModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2SetDebugLogging",
        Some(Call::SetDebugLogging),
        |inst| {
            // SAFETY: `categories` holds `n` strings (FMI contract).
            let cats = unsafe { slice_in(categories, n, "categories") }?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in cats.iter().enumerate() {
                non_null(p, &format!("categories[{i}]"))?;
                // SAFETY: non-NULL category names are NUL-terminated.
                names.push(unsafe { host_text(p) }.unwrap_or_default());
            }
            inst.log
                .set_debug_logging(logging_on != 0, &names)
                .map_err(Failure::error)?;
            Ok(Status::Ok)
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment<M: CoSimModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2SetupExperiment",
        Some(Call::SetupExperiment),
        |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2EnterInitializationMode",
        Some(Call::EnterInitializationMode),
        Instance::enter_initialization,
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2ExitInitializationMode",
        Some(Call::ExitInitializationMode),
        Instance::exit_initialization,
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn terminate<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2Terminate",
        Some(Call::Terminate),
        Instance::terminate,
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn reset<M: CoSimModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2Reset", Some(Call::Reset), Instance::reset)
}

// ---- get / set ------------------------------------------------------------------

/// # Safety
/// See the module documentation.
pub unsafe fn get_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetReal", Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` has room for `nvr` values (FMI contract).
        let out = unsafe { slice_out(value, nvr, "value") }?;
        inst.get_real(vrs, out)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetInteger", Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` has room for `nvr` values (FMI contract).
        let out = unsafe { slice_out(value, nvr, "value") }?;
        inst.get_integer(vrs, out)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetBoolean", Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` has room for `nvr` values (FMI contract).
        let out = unsafe { slice_out(value, nvr, "value") }?;
        inst.get_boolean(vrs, out)
    })
}

/// The returned strings stay valid until the next `fmi2GetString` call on
/// the instance (or its end).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetString", Some(Call::Get), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` has room for `nvr` string pointers (FMI contract).
        let out = unsafe { slice_out(value, nvr, "value") }?;
        let status = inst.get_string(vrs)?;
        for (o, s) in out.iter_mut().zip(&inst.string_buf) {
            *o = s.as_ptr();
        }
        Ok(status)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_real<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2SetReal", Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` holds `nvr` values (FMI contract).
        let values = unsafe { slice_in(value, nvr, "value") }?;
        inst.set_real(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_integer<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2SetInteger", Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` holds `nvr` values (FMI contract).
        let values = unsafe { slice_in(value, nvr, "value") }?;
        inst.set_integer(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_boolean<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2SetBoolean", Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` holds `nvr` values (FMI contract).
        let values = unsafe { slice_in(value, nvr, "value") }?;
        inst.set_boolean(vrs, values)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: CoSimModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2SetString", Some(Call::Set), |inst| {
        // SAFETY: `vr` holds `nvr` value references (FMI contract).
        let vrs = unsafe { slice_in(vr, nvr, "vr") }?;
        // SAFETY: `value` holds `nvr` string pointers (FMI contract).
        let ptrs = unsafe { slice_in(value, nvr, "value") }?;
        let mut values = Vec::with_capacity(nvr);
        for (i, &p) in ptrs.iter().enumerate() {
            non_null(p, &format!("value[{i}]"))?;
            // SAFETY: non-NULL strings are NUL-terminated (FMI contract).
            let s = unsafe { CStr::from_ptr(p) }
                .to_str()
                .map_err(|_| Failure::error(format!("value[{i}] is not UTF-8")))?;
            values.push(s.to_owned());
        }
        inst.set_string(vrs, values)
    })
}

// ---- FMU state ------------------------------------------------------------------

/// The boxed state behind `s`, if this instance created it and has not
/// freed it (borrowed with the instance: the instance owns its states).
fn saved_state<M: CoSimModel>(
    inst: &mut Instance<M>,
    s: fmi2FMUstate,
) -> Result<&mut SavedState, Failure> {
    if s.is_null() {
        return Err(Failure::error("FMUstate is NULL"));
    }
    if !inst.fmu_states.contains(&(s as usize)) {
        return Err(Failure::error(format!(
            "FMUstate {s:p} was not created by this instance (or was freed)"
        )));
    }
    // SAFETY: the registry only holds live boxes this instance created
    // (added in `register`, removed as they are freed); the `&mut` of the
    // instance makes this the only reference to it.
    let saved = unsafe { &mut *s.cast::<SavedState>() };
    if saved.magic != SAVED_STATE_MAGIC {
        return Err(Failure::error(format!("FMUstate {s:p} is damaged")));
    }
    Ok(saved)
}

fn register<M: CoSimModel>(inst: &mut Instance<M>, bytes: Vec<u8>) -> fmi2FMUstate {
    let p = Box::into_raw(Box::new(SavedState {
        magic: SAVED_STATE_MAGIC,
        bytes,
    }));
    inst.fmu_states.insert(p as usize);
    p.cast()
}

/// Frees a state this instance created (and forgets it).
fn unregister<M: CoSimModel>(inst: &mut Instance<M>, s: fmi2FMUstate) -> Result<(), Failure> {
    saved_state(inst, s)?;
    inst.fmu_states.remove(&(s as usize));
    // SAFETY: a live box this instance created (checked just above), out
    // of the registry now, so freed exactly once.
    drop(unsafe { Box::from_raw(s.cast::<SavedState>()) });
    Ok(())
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetFMUstate", Some(Call::FmuState), |inst| {
        non_null(state, "FMUstate")?;
        // SAFETY: non-NULL, so the host's fmi2FMUstate variable (FMI contract).
        let current = unsafe { *state };
        let bytes = inst.snapshot()?;
        if current.is_null() {
            let p = register(inst, bytes);
            // SAFETY: as above, writable.
            unsafe { *state = p };
        } else {
            // FMI 2.0: a non-NULL *FMUstate is overwritten in place.
            saved_state(inst, current)?.bytes = bytes;
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: CoSimModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2SetFMUstate", Some(Call::FmuState), |inst| {
        let bytes = std::mem::take(&mut saved_state(inst, state)?.bytes);
        let result = inst.restore(&bytes);
        saved_state(inst, state)?.bytes = bytes;
        result
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2FreeFMUstate", Some(Call::FmuState), |inst| {
        non_null(state, "FMUstate")?;
        // SAFETY: non-NULL, so the host's fmi2FMUstate variable (FMI contract).
        let s = unsafe { *state };
        if s.is_null() {
            return Ok(Status::Ok); // FMI 2.0: freeing NULL is ignored
        }
        unregister(inst, s)?;
        // SAFETY: as above, writable.
        unsafe { *state = std::ptr::null_mut() };
        Ok(Status::Ok)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: CoSimModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2SerializedFMUstateSize",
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
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2SerializeFMUstate",
        Some(Call::FmuState),
        |inst| {
            let saved = saved_state(inst, state)?;
            let n = saved.bytes.len();
            if size < n {
                return Err(Failure::error(format!(
                    "buffer of {size} bytes is too small, {n} needed"
                )));
            }
            // SAFETY: `bytes` has room for `size` >= `n` bytes (FMI contract).
            let out = unsafe { slice_out(bytes.cast::<u8>(), n, "serializedState") }?;
            out.copy_from_slice(&saved.bytes);
            Ok(Status::Ok)
        },
    )
}

/// # Safety
/// See the module documentation.
pub unsafe fn de_serialize_fmu_state<M: CoSimModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(
        inst,
        "fmi2DeSerializeFMUstate",
        Some(Call::FmuState),
        |inst| {
            non_null(state, "FMUstate")?;
            // SAFETY: `bytes` holds `size` bytes (FMI contract).
            let data = unsafe { slice_in(bytes.cast::<u8>(), size, "serializedState") }?;
            inst.check_snapshot(data)?;
            // SAFETY: non-NULL, so the host's fmi2FMUstate variable (FMI contract).
            let current = unsafe { *state };
            if !current.is_null() && inst.fmu_states.contains(&(current as usize)) {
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

// ---- stepping and status --------------------------------------------------------

/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: CoSimModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded_traced(
        inst,
        "fmi2DoStep",
        || format!("fmi2DoStep(t = {current_communication_point}, h = {communication_step_size})"),
        Some(Call::DoStep),
        |inst| inst.do_step(current_communication_point, communication_step_size),
    )
}

#[allow(non_upper_case_globals)] // the FMI names of the status kinds
fn status_kind_name(kind: c_int) -> Result<&'static str, Failure> {
    match kind {
        fmi2DoStepStatus => Ok("fmi2DoStepStatus"),
        fmi2PendingStatus => Ok("fmi2PendingStatus"),
        fmi2LastSuccessfulTime => Ok("fmi2LastSuccessfulTime"),
        fmi2Terminated => Ok("fmi2Terminated"),
        k => Err(Failure::error(format!("{k} is not an fmi2StatusKind"))),
    }
}

fn no_such_status(kind: c_int) -> Outcome {
    let name = status_kind_name(kind)?;
    Err(Failure::discard(format!(
        "{name} is not available (this FMU never returns fmi2Pending)"
    )))
}

/// `fmi2GetStatus`: no status kind applies to a synchronous slave.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: CoSimModel>(
    c: fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetStatus", Some(Call::GetStatus), |_| {
        non_null(value, "value")?;
        no_such_status(kind)
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current time.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real_status<M: CoSimModel>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetRealStatus", Some(Call::GetStatus), |inst| {
        non_null(value, "value")?;
        if kind == fmi2LastSuccessfulTime {
            // SAFETY: `value` is the host's writable fmi2Real (FMI contract).
            unsafe { write_out(value, inst.last_successful_time(), "value") }?;
            return Ok(Status::Ok);
        }
        no_such_status(kind)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer_status<M: CoSimModel>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetIntegerStatus", Some(Call::GetStatus), |_| {
        non_null(value, "value")?;
        no_such_status(kind)
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is false (the slave never asks
/// to end the simulation).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean_status<M: CoSimModel>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetBooleanStatus", Some(Call::GetStatus), |_| {
        non_null(value, "value")?;
        if kind == fmi2Terminated {
            // SAFETY: `value` is the host's writable fmi2Boolean (FMI contract).
            unsafe { write_out(value, fmi2False, "value") }?;
            return Ok(Status::Ok);
        }
        no_such_status(kind)
    })
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_string_status<M: CoSimModel>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, "fmi2GetStringStatus", Some(Call::GetStatus), |_| {
        non_null(value, "value")?;
        no_such_status(kind)
    })
}

/// Functions this FMU does not provide: `fmi2Error` and a log message
/// naming the function and the reason.
///
/// # Safety
/// See the module documentation.
pub unsafe fn unsupported<M: CoSimModel>(
    c: fmi2Component,
    func: &'static str,
    reason: &'static str,
) -> fmi2Status {
    // SAFETY: the host's component (module contract).
    let inst = unsafe { instance_mut::<M>(c) };
    guarded(inst, func, None, |_| {
        Err(Failure::error(format!("not supported ({reason})")))
    })
}

/// Reason text for the Model-Exchange functions.
pub const REASON_ME: &str = "this FMU implements Co-Simulation only";
pub const REASON_DIRECTIONAL: &str = "providesDirectionalDerivative=\"false\"";
pub const REASON_INPUT_DERIVATIVES: &str = "canInterpolateInputs=\"false\"";
pub const REASON_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder=\"0\"";
pub const REASON_CANCEL: &str =
    "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending";
