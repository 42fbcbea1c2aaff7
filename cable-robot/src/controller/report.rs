//! What a sample met, for whoever logs it: the report of the last sample,
//! the findings in it that last (a condition that starts and ends), each
//! with what it is and, when it starts, its details, and the events that
//! are told once.

use mbs_numerics::params::{Explain, Names};
use short_float::Short;

use super::config::{CommandLimits, ControllerConfig, TARGETS};
use super::design::TargetOutcome;
use super::error::ReferenceNote;
use crate::observer::estimator::COMPONENT_GATE;
use crate::observer::{Assessment, Restart};

/// What the last sample met.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SampleReport {
    /// The sample took readings (the first of a communication step).
    pub took_readings: bool,
    /// The first sample's readings are all exactly 0: the master has not
    /// set them yet (they are not taken, and not called implausible).
    pub unset: bool,
    /// With `command_delay = 1`, the readings fitted the command just
    /// passed on better than the one that acted, and were taken with it.
    pub feedthrough_next: bool,
    /// What became of them.
    pub assessment: Assessment,
    /// The prediction failed (the filter was then restarted or lost).
    pub prediction_failed: Option<String>,
    /// Active, but the estimate is not valid: the drives are held.
    pub held: bool,
    /// The command was clipped to its limits.
    pub saturated: bool,
    /// The online design failed at this sample (the previous gain was
    /// kept), and why.
    pub design_failed: Option<String>,
    /// Reference from the inputs: it started from the estimate at this
    /// sample.
    pub reference_started: bool,
    /// Reference from the inputs: what became of a new target.
    pub target: Option<TargetOutcome>,
    /// Reference from the inputs: what the inverse model met (a slack
    /// cable on the move, a failure), or why the reference could not start.
    pub reference_note: Option<ReferenceNote>,
}

/// A condition a sample can meet that lasts over samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Finding {
    /// Readings no state of the robot gives.
    Implausible,
    /// Some readings far from the prediction, left out.
    Outliers,
    /// Readings refused as a whole.
    Refused,
    /// The filter restarted from the readings.
    Restarted,
    /// No estimate left.
    Lost,
    /// Active without a valid estimate: the drives hold.
    Held,
    /// The command clipped to its limits.
    Saturated,
    /// The online design failed; the previous gain is kept.
    DesignFailed,
}

/// What a message about the controller is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topic {
    /// The readings and what became of them.
    Readings,
    /// The observer's start, restarts and losses.
    Observer,
    /// The command limits.
    Limits,
    /// The design at run time (online design, reference from the inputs).
    Design,
}

impl Finding {
    /// Every finding, in the order a sample reports them.
    pub const ALL: [Finding; 8] = [
        Finding::Implausible,
        Finding::Outliers,
        Finding::Refused,
        Finding::Restarted,
        Finding::Lost,
        Finding::Held,
        Finding::Saturated,
        Finding::DesignFailed,
    ];

    /// What it is about.
    pub fn topic(self) -> Topic {
        match self {
            Finding::Implausible | Finding::Outliers | Finding::Refused => Topic::Readings,
            Finding::Restarted | Finding::Lost | Finding::Held => Topic::Observer,
            Finding::Saturated => Topic::Limits,
            Finding::DesignFailed => Topic::Design,
        }
    }

    /// Worth a warning (otherwise worth knowing: the drives held while
    /// the observer settles).
    pub fn worrying(self) -> bool {
        self != Finding::Held
    }

    /// What it is.
    pub fn what(self) -> &'static str {
        match self {
            Finding::Implausible => "readings refused as implausible",
            Finding::Outliers => "readings left out as outliers",
            Finding::Refused => "readings refused as surprising",
            Finding::Restarted => "observer restarted from the readings",
            Finding::Lost => "observer lost",
            Finding::Held => "estimate not valid, drives held",
            Finding::Saturated => "command at its limit",
            Finding::DesignFailed => "online design failed, previous gain kept",
        }
    }
}

impl SampleReport {
    /// Whether the sample met `f`.
    pub fn shows(&self, f: Finding) -> bool {
        let a = &self.assessment;
        match f {
            Finding::Implausible => a.implausible.is_some() && !self.unset,
            Finding::Outliers => a.outliers != 0,
            Finding::Refused => a.refused,
            Finding::Restarted => matches!(a.restart, Some(Restart::Refused | Restart::Failure(_))),
            Finding::Lost => {
                a.lost.is_some() || (self.prediction_failed.is_some() && a.restart.is_none())
            }
            Finding::Held => self.held,
            Finding::Saturated => self.saturated,
            Finding::DesignFailed => self.design_failed.is_some(),
        }
    }

    /// The readings are not set yet ([`SampleReport::unset`]) and were
    /// therefore not taken.
    pub fn readings_unset(&self) -> bool {
        self.unset && self.assessment.implausible.is_some()
    }

    /// The observer started from these readings.
    pub fn observer_started(&self) -> bool {
        matches!(self.assessment.restart, Some(Restart::FirstReadings))
    }

    /// What the sample's `f` is about under `cfg`, fields named by `names`.
    pub fn detail(&self, f: Finding, cfg: &ControllerConfig, names: &dyn Names) -> String {
        let a = &self.assessment;
        match f {
            Finding::Implausible => format!(
                "{}; no state of the robot gives them, they are never taken",
                a.implausible.as_deref().unwrap_or("")
            ),
            Finding::Outliers => format!(
                "{} beyond {COMPONENT_GATE} standard deviations of the prediction",
                a.outlier_names()
            ),
            Finding::Refused => {
                "more than half of the sensors disagree with the prediction; the estimate is predicted"
                    .into()
            }
            Finding::Restarted => match &a.restart {
                Some(Restart::Refused) => "the readings were refused too often in a row".into(),
                Some(Restart::Failure(why)) => format!("the filter failed ({why})"),
                _ => String::new(),
            },
            Finding::Lost => format!(
                "{}; waiting for plausible readings",
                a.lost
                    .as_deref()
                    .or(self.prediction_failed.as_deref())
                    .unwrap_or("")
            ),
            Finding::Held => "the controller commands 0 until the observer has settled".into(),
            Finding::Saturated => {
                let limit = |f| names.field(ControllerConfig::limits.then(f));
                format!(
                    "clipped to {} = {} m/s, {} = {} m/s",
                    limit(CommandLimits::u_s_max),
                    Short(cfg.limits.u_s_max),
                    limit(CommandLimits::u_l_max),
                    Short(cfg.limits.u_l_max)
                )
            }
            Finding::DesignFailed => self.design_failed.clone().unwrap_or_default(),
        }
    }
}

/// Something a sample met that is told once, when it happens.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event<'a> {
    /// The first sample's readings are all 0, not set yet: the observer
    /// waits for readings.
    ReadingsUnset,
    /// The observer started from the readings.
    ObserverStarted,
    /// Reference from the inputs: it starts at rest at the estimated pose.
    ReferenceStarted,
    /// A move to a new target starts; its design took this long (s).
    TargetStarted { design_seconds: f64 },
    /// A new target is refused.
    TargetRefused(&'a ReferenceNote),
    /// What the reference met.
    Note(&'a ReferenceNote),
}

impl SampleReport {
    /// The events of the reference from the inputs, in the order they are
    /// told.
    pub fn events(&self) -> impl Iterator<Item = Event<'_>> {
        let target = match &self.target {
            Some(TargetOutcome::Started { design_seconds }) => Some(Event::TargetStarted {
                design_seconds: *design_seconds,
            }),
            Some(TargetOutcome::Refused(why)) => Some(Event::TargetRefused(why)),
            _ => None,
        };
        let started = self.reference_started.then_some(Event::ReferenceStarted);
        let note = self.reference_note.as_ref().map(Event::Note);
        started.into_iter().chain(target).chain(note)
    }
}

impl Event<'_> {
    /// What it is about.
    pub fn topic(&self) -> Topic {
        match self {
            Event::ReadingsUnset => Topic::Readings,
            Event::ObserverStarted => Topic::Observer,
            _ => Topic::Design,
        }
    }

    /// Worth a warning (otherwise worth knowing).
    pub fn worrying(&self) -> bool {
        matches!(self, Event::TargetRefused(_) | Event::Note(_))
    }

    /// The event at `t`, fields named by `names`.
    pub fn describe(&self, t: f64, names: &dyn Names) -> String {
        match self {
            Event::ReadingsUnset => format!(
                "every sensor input is 0 at the first sample t = {} s (not set by the master yet); the observer waits for readings",
            Short(t)),
            Event::ObserverStarted => format!("observer started from the readings at t = {} s", Short(t)),
            Event::ReferenceStarted => {
                format!("the reference starts at rest at the estimated pose at t = {} s", Short(t))
            }
            Event::TargetStarted { design_seconds } => format!(
                "a move to the new target starts at t = {} s (designed in {} ms)",
                Short(t), Short(design_seconds * 1e3)),
            Event::TargetRefused(why) => format!(
                "target ({}) refused at t = {} s: {}; the current target is kept",
                TARGETS.map(|q| q.name).join(", "), Short(t),
                why.explain(names)
            ),
            Event::Note(note) => note.explain(names),
        }
    }
}
