//! The master's logger: records every message with its status and
//! category, per instance (the FMU passes back the instance's
//! `componentEnvironment`, a pointer to its record list).

use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

use crate::ffi::Status;

#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub status: Status,
    pub category: String,
    /// The message; the format string itself if it was not `"%s"`.
    pub message: String,
    pub format_was_s: bool,
}

pub type Records = Mutex<Vec<Record>>;

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the FMU passes NUL-terminated strings (FMI contract).
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// See [`crate::ffi::Logger`] for why this has six fixed parameters.
///
/// # Safety
///
/// Called by the FMU with the `componentEnvironment` of an instance this
/// master created (or NULL) and NUL-terminated strings (or NULL).
pub unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the `Records` this master registered for the instance.
    let records = unsafe { &*(env as *const Records) };
    let format = text(format);
    let format_was_s = format == "%s";
    let message = if format_was_s { text(arg) } else { format };
    if let Ok(mut r) = records.lock() {
        r.push(Record {
            status,
            category: text(category),
            message,
            format_was_s,
        });
    }
}
