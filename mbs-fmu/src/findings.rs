//! Lasting findings of a model, logged as quiet conditions
//! ([`fmi_export::conditions::Condition`]): when one starts (with its
//! details), while it lasts (at most once a second) and when it ends; each
//! kind in its log category, as a warning or as information.

use serde::{Deserialize, Serialize};

use fmi_export::conditions::{Condition, Report};
use fmi_export::{Logger, Status};

/// Logs a single event (no condition: it is not repeated and does not
/// end) in `category`, as a warning or as information; `text` is built
/// only when someone listens.
pub fn tell(log: &Logger, category: &str, warning: bool, text: impl FnOnce() -> String) {
    if warning && log.shown(Status::Warning, category) {
        log.warning(category, text());
    } else if !warning && log.shown(Status::Ok, category) {
        log.info(category, text());
    }
}

/// How one kind of finding is logged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cause {
    /// What it is ("observer lost").
    pub what: &'static str,
    pub category: &'static str,
    /// Logged as a warning (otherwise as information, shown with debug
    /// logging on).
    pub warning: bool,
}

impl Cause {
    fn log(&self, log: &Logger, text: String) {
        if self.warning {
            log.warning(self.category, text);
        } else {
            log.info(self.category, text);
        }
    }
}

/// The conditions of a model's kinds of findings, by index.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Findings {
    conditions: Vec<Condition>,
}

impl Findings {
    /// `n` kinds of findings, none present.
    pub fn new(n: usize) -> Self {
        Findings {
            conditions: vec![Condition::new(1.0); n],
        }
    }

    /// Logs what changed of finding `i` at `t` in the call `call` (e.g.
    /// `fmi2DoStep`): whether it is `present` now; `detail` is built only
    /// when it starts or repeats and someone listens.
    #[allow(clippy::too_many_arguments)] // what a condition report is made of
    pub fn note(
        &mut self,
        i: usize,
        cause: &Cause,
        call: &str,
        t: f64,
        present: bool,
        detail: impl FnOnce() -> String,
        log: &Logger,
    ) {
        let Some(rep) = self.conditions[i].update(t, present) else {
            return;
        };
        let status = if cause.warning {
            Status::Warning
        } else {
            Status::Ok
        };
        if !log.shown(status, cause.category) {
            // Nobody listens: build no message.
            return;
        }
        let detail = match rep {
            Report::Started { .. } | Report::Repeated { active: true, .. } => detail(),
            _ => String::new(),
        };
        let text = Condition::describe(&rep, cause.what, &detail);
        cause.log(log, format!("{call}: {text}"));
    }

    /// Whether these are `n` kinds' bookkeeping that runs can leave (for a
    /// restored state).
    pub fn is_consistent(&self, n: usize) -> bool {
        let fresh = Condition::new(1.0).min_interval();
        self.conditions.len() == n
            && self
                .conditions
                .iter()
                .all(|c| c.is_consistent() && c.min_interval() == fresh)
    }

    /// At the end of the run (`t`): what is still going on.
    pub fn finish(&mut self, causes: &[Cause], call: &str, t: f64, log: &Logger) {
        for (c, cause) in self.conditions.iter_mut().zip(causes) {
            for rep in c.finish(t) {
                let text = Condition::describe(&rep, cause.what, "");
                cause.log(log, format!("{call}: {text}"));
            }
        }
    }
}
