//! What the samples meet, logged: each lasting finding of the controller
//! ([`Finding`]) when it starts and when it ends, in its category
//! ([`mbs_fmu::findings`]), and the events of the reference from the inputs
//! as they happen.

use serde::{Deserialize, Serialize};

use cable_robot::controller::{ControllerConfig, Event, Finding, SampleReport, Topic};
use fmi_export::Logger;
use mbs_fmu::{Cause, Findings};
use mbs_numerics::params::Names;

/// Log categories of the controller.
pub const LOG_READINGS: &str = "logReadings";
pub const LOG_OBSERVER: &str = "logObserver";
pub const LOG_LIMITS: &str = "logLimits";
pub const LOG_DESIGN: &str = "logDesign";
pub const LOG_TIMING: &str = "logTiming";

/// The log category of a topic.
fn category(topic: Topic) -> &'static str {
    match topic {
        Topic::Readings => LOG_READINGS,
        Topic::Observer => LOG_OBSERVER,
        Topic::Limits => LOG_LIMITS,
        Topic::Design => LOG_DESIGN,
    }
}

/// How a finding of the controller is logged.
fn cause(f: Finding) -> Cause {
    let (what, warning) = (f.what(), f.worrying());
    Cause {
        what,
        category: category(f.topic()),
        warning,
    }
}

/// Logs `e` at `t` if someone listens.
fn tell(e: Event, t: f64, names: &dyn Names, log: &Logger) {
    let text = || format!("fmi2DoStep: {}", e.describe(t, names));
    mbs_fmu::tell(log, category(e.topic()), e.worrying(), text);
}

/// The findings' conditions, and whether the timing warning was given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Conditions {
    findings: Findings,
    /// A step that is neither a multiple nor a divisor of `Ts` was reported.
    pub warned_step: bool,
}

impl Default for Conditions {
    fn default() -> Self {
        Conditions {
            findings: Findings::new(Finding::ALL.len()),
            warned_step: false,
        }
    }
}

impl Conditions {
    /// Logs what the sample at `t` met.
    pub fn observe(
        &mut self,
        t: f64,
        r: &SampleReport,
        cfg: &ControllerConfig,
        names: &dyn Names,
        log: &Logger,
    ) {
        if r.readings_unset() {
            tell(Event::ReadingsUnset, t, names, log);
        }
        for (i, f) in Finding::ALL.into_iter().enumerate() {
            if f == Finding::Held && r.observer_started() {
                tell(Event::ObserverStarted, t, names, log);
            }
            let detail = || r.detail(f, cfg, names);
            let present = r.shows(f);
            self.findings
                .note(i, &cause(f), "fmi2DoStep", t, present, detail, log);
        }
    }

    /// Whether this is bookkeeping that samples can leave (for a restored
    /// state).
    pub fn is_consistent(&self) -> bool {
        self.findings.is_consistent(Finding::ALL.len())
    }

    /// At the end of the run: what is still going on.
    pub fn finish(&mut self, t: f64, log: &Logger) {
        let causes = Finding::ALL.map(cause);
        self.findings.finish(&causes, "fmi2Terminate", t, log);
    }
}

/// Logs what the reference from the inputs met at the sample at `t`: each
/// is a single event (a target, a move), logged when it happens.
pub fn reference_events(t: f64, r: &SampleReport, names: &dyn Names, log: &Logger) {
    for e in r.events() {
        tell(e, t, names, log);
    }
}
