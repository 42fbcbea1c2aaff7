//! The parts of the FMI 2.0 C interface this master uses (`fmi2Functions.h`,
//! `fmi2FunctionTypes.h`), written here from the standard rather than taken
//! from the export layer, so that both sides are checked against it.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Component = *mut c_void;
pub type ValueReference = c_uint;
pub type Status = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const ERROR: Status = 3;
pub const CO_SIMULATION: c_int = 1;

/// The logger as the FMU calls it: `(env, instance, status, category,
/// format, ...)`, variadic in C. The FMUs always pass the format `"%s"`
/// and the message as the one variadic argument. On the System V x86-64
/// and the Windows x64 calling conventions a variadic call with integer
/// and pointer arguments places them exactly where a fixed-arity callee
/// with the same argument list reads them, and so does AArch64's AAPCS64
/// on Linux (not Apple's variant, which passes variadic arguments on the
/// stack), so the logger is declared with
/// that sixth `const char*` parameter (stable Rust cannot define a
/// variadic function).
pub type Logger = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

pub type GetVersion = unsafe extern "C" fn() -> *const c_char;
pub type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> Component;
pub type FreeInstance = unsafe extern "C" fn(Component);
pub type SetupExperiment = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
pub type ComponentCall = unsafe extern "C" fn(Component) -> Status;
pub type GetReal =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut f64) -> Status;
pub type SetReal =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const f64) -> Status;
pub type SetInteger =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const c_int) -> Status;
pub type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
pub type GetInteger =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut c_int) -> Status;
