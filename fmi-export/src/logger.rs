//! Logging through the host's `fmi2CallbackLogger`.
//!
//! House rules: the message is passed as data (`"%s"` format, message as the
//! vararg), the category is never NULL, the instance name is the instance's
//! own copy, interior NULs are replaced.
//!
//! Filtering: informational (debug) messages, status OK, are emitted only
//! when their category is enabled (`loggingOn` at instantiation and
//! `fmi2SetDebugLogging`). Messages with status Warning or Discard reach
//! the host even with logging off, unless the host switched their category
//! off by name (`fmi2SetDebugLogging(c, fmi2False, n, names)`): they
//! explain a status other than fmi2OK or a condition the user should know
//! of. Errors and fatal errors always reach the host.

use std::ffi::CString;

use crate::fmi3::types::fmi3LogMessageCallback;
use crate::model::Status;
use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment};

/// The host's logger of either standard: FMI 2.0's is variadic and
/// takes the instance name, FMI 3.0's takes the message as a plain string.
#[derive(Clone, Copy)]
pub(crate) enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

impl Sink {
    fn is_some(self) -> bool {
        match self {
            Sink::Fmi2(cb) => cb.is_some(),
            Sink::Fmi3(cb) => cb.is_some(),
        }
    }
}

/// Category used for every message whose status is Error.
pub const CAT_ERROR: &str = "logStatusError";
pub const CAT_WARNING: &str = "logStatusWarning";
pub const CAT_DISCARD: &str = "logStatusDiscard";
pub const CAT_FATAL: &str = "logStatusFatal";
pub const CAT_CALLS: &str = "logCalls";
pub const CAT_ALL: &str = "logAll";

/// Logger of one instance, handed to the model.
pub struct Logger {
    callback: Sink,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: Vec<String>,
    enabled: Vec<bool>,
    /// Switched off by name: warnings of these categories are dropped too.
    muted: Vec<bool>,
}

// SAFETY: the host's callback and environment pointer are only used from the
// thread that currently drives the instance; FMI forbids concurrent calls on
// one instance.
unsafe impl Send for Logger {}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).expect("NULs were replaced")
}

impl Logger {
    /// `logging_on` enables every declared category.
    pub(crate) fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: Vec<String>,
        logging_on: bool,
    ) -> Logger {
        Logger::with_sink(
            Sink::Fmi2(callback),
            env,
            instance_name,
            categories,
            logging_on,
        )
    }

    /// The logger of an FMI 3.0 instance (`env` is the host's
    /// `instanceEnvironment`).
    pub(crate) fn fmi3(
        callback: fmi3LogMessageCallback,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: Vec<String>,
        logging_on: bool,
    ) -> Logger {
        Logger::with_sink(
            Sink::Fmi3(callback),
            env,
            instance_name,
            categories,
            logging_on,
        )
    }

    fn with_sink(
        callback: Sink,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        categories: Vec<String>,
        logging_on: bool,
    ) -> Logger {
        let enabled = vec![logging_on; categories.len()];
        let muted = vec![false; categories.len()];
        Logger {
            callback,
            env,
            instance_name: to_cstring(instance_name),
            categories,
            enabled,
            muted,
        }
    }

    /// A logger that drops everything (for tests of models).
    pub fn silent() -> Logger {
        Logger::new(None, std::ptr::null_mut(), "", Vec::new(), false)
    }

    /// The instance name as given to `fmi2Instantiate` (our own copy).
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// Whether a debug message of `category` would be emitted.
    pub fn enabled(&self, category: &str) -> bool {
        let on = |name: &str| {
            self.categories
                .iter()
                .position(|c| c == name)
                .is_some_and(|i| self.enabled[i])
        };
        on(category) || on(CAT_ALL)
    }

    /// Whether a warning of `category` would be emitted.
    pub fn warnings_shown(&self, category: &str) -> bool {
        !self
            .categories
            .iter()
            .position(|c| c == category)
            .is_some_and(|i| self.muted[i])
    }

    /// `fmi2SetDebugLogging`: with no categories, `on` applies to all;
    /// otherwise `on` enables exactly the listed ones (others off), and
    /// `!on` disables the listed ones, their warnings included. Unknown
    /// names are an error.
    pub(crate) fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        for n in names {
            if !self.categories.contains(n) {
                return Err(format!(
                    "unknown log category '{n}' (declared: {})",
                    self.categories.join(", ")
                ));
            }
        }
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
        } else {
            if on {
                self.enabled.iter_mut().for_each(|e| *e = false);
            }
            for n in names {
                let i = self
                    .categories
                    .iter()
                    .position(|c| c == n)
                    .expect("checked above");
                self.enabled[i] = on;
                self.muted[i] = !on;
            }
        }
        Ok(())
    }

    /// Whether a message of `category` with `status` reaches the host: a
    /// logger callback exists and the filters let it pass. A caller that
    /// builds a message only then allocates nothing while nobody listens.
    pub fn shown(&self, status: Status, category: &str) -> bool {
        let always =
            status >= Status::Error || (status >= Status::Warning && self.warnings_shown(category));
        self.callback.is_some() && (always || self.enabled(category))
    }

    /// Logs `message` under `category` with `status`, subject to filtering.
    pub fn log(&self, status: Status, category: &str, message: impl AsRef<str>) {
        if self.shown(status, category) {
            self.emit(status, category, message.as_ref());
        }
    }

    /// Informational message (status OK).
    pub fn info(&self, category: &str, message: impl AsRef<str>) {
        self.log(Status::Ok, category, message);
    }
    /// Warning (status fmi2Warning).
    pub fn warning(&self, category: &str, message: impl AsRef<str>) {
        self.log(Status::Warning, category, message);
    }
    /// Error (status fmi2Error). Warnings and errors are always emitted.
    pub fn error(&self, category: &str, message: impl AsRef<str>) {
        self.log(Status::Error, category, message);
    }

    /// Logs with a message built only when it will be emitted (`logCalls`).
    pub(crate) fn trace(&self, message: impl FnOnce() -> String) {
        if self.callback.is_some() && self.enabled(CAT_CALLS) {
            self.emit(Status::Ok, CAT_CALLS, &message());
        }
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        let category = to_cstring(category);
        let message = match self.callback {
            Sink::Fmi3(_) => to_cstring(&fmi3_wording(message)),
            Sink::Fmi2(_) => to_cstring(message),
        };
        match self.callback {
            // SAFETY: the callback is the host's logger; every pointer passed
            // is a valid NUL-terminated string that outlives the call.
            Sink::Fmi2(Some(cb)) => unsafe {
                cb(
                    self.env,
                    self.instance_name.as_ptr(),
                    status.to_fmi2() as i32,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                );
            },
            // FMI 3.0's logger takes no format: the message is data already.
            // SAFETY: as above.
            Sink::Fmi3(Some(cb)) => unsafe {
                cb(
                    self.env,
                    status.to_fmi3(),
                    category.as_ptr(),
                    message.as_ptr(),
                );
            },
            _ => {}
        }
    }
}

/// FMI 2.0 names the models' messages use, and what FMI 3.0 calls them.
const FMI3_NAMES: [(&str, &str); 14] = [
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2Terminate", "fmi3Terminate"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("fmi2Reset", "fmi3Reset"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetBoolean", "fmi3GetBoolean"),
    ("fmi2SetBoolean", "fmi3SetBoolean"),
    ("fmi2Warning", "fmi3Warning"),
    ("fmi2Error", "fmi3Error"),
    ("fmi2Discard", "fmi3Discard"),
];

/// A model's message as an FMI 3.0 host reads it: the models word their
/// messages once, after the FMI 2.0 calls ("fmi2DoStep: ..."); an FMI 3.0
/// instance names its own calls.
fn fmi3_wording(message: &str) -> std::borrow::Cow<'_, str> {
    if !message.contains("fmi2") {
        return message.into();
    }
    let mut m = message.to_owned();
    for (two, three) in FMI3_NAMES {
        m = m.replace(two, three);
    }
    m.into()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cats() -> Vec<String> {
        ["logStatusError", "logCalls", "logAll"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    #[test]
    fn debug_logging_rules() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", cats(), false);
        assert!(!l.enabled("logCalls"));
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.enabled("logCalls") && l.enabled("logStatusError"));
        l.set_debug_logging(true, &["logCalls".into()]).unwrap();
        assert!(l.enabled("logCalls") && !l.enabled("logStatusError"));
        l.set_debug_logging(false, &["logCalls".into()]).unwrap();
        assert!(!l.enabled("logCalls"));
        assert!(!l.warnings_shown("logCalls"), "switched off by name");
        assert!(l.warnings_shown("logStatusError"));
        l.set_debug_logging(true, &["logAll".into()]).unwrap();
        assert!(l.enabled("logStatusError"), "logAll enables everything");
        l.set_debug_logging(true, &["logCalls".into()]).unwrap();
        assert!(l.warnings_shown("logCalls"), "switched on again");
        let e = l.set_debug_logging(true, &["nope".into()]).unwrap_err();
        assert!(e.contains("unknown log category 'nope'"));
    }

    #[test]
    fn fmi3_messages_name_fmi3_calls() {
        assert_eq!(
            fmi3_wording("fmi2DoStep: readings refused; fmi2Terminate next, fmi2SetReal x"),
            "fmi3DoStep: readings refused; fmi3Terminate next, fmi3SetFloat64 x"
        );
        assert_eq!(fmi3_wording("no call named"), "no call named");
    }

    #[test]
    fn interior_nul_replaced() {
        assert_eq!(to_cstring("a\0b").to_str().unwrap(), "a\u{fffd}b");
        let l = Logger::new(None, std::ptr::null_mut(), "in\0st", cats(), true);
        assert_eq!(l.instance_name(), "in\u{fffd}st");
    }
}
