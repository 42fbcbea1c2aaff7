//! The controller in a co-simulation: the samples that fall into a
//! communication step (the plant receives one command per step, so only
//! the first sample of a step takes the readings and sets the command;
//! later ones inside the same step advance the filter with that command
//! held), and the controller continued from a saved state.

use mbs_numerics::params::{Explain, FieldId, Names};
use short_float::Short;

use super::config::ControllerConfig;
use super::error::{ConfigError, SampleError};
use super::runtime::{RuntimeState, TwoDofController};
use crate::sensors::SensorReadings;

/// What the controller reads at the start of a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInputs {
    pub readings: SensorReadings,
    /// The controller may act (from `t_on`).
    pub enable: bool,
    /// The command while the controller does not act.
    pub manual: [f64; 3],
    /// The target pose when the reference comes from the inputs.
    pub target: [f64; 3],
}

/// Why a communication step cannot be taken.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// A sample before the step's start was never taken.
    Skipped {
        sample: f64,
        start: f64,
    },
    Sample(SampleError),
}

impl Explain for StepError {
    fn fields(&self) -> Vec<FieldId> {
        Vec::new()
    }

    fn explain(&self, names: &dyn Names) -> String {
        match self {
            StepError::Skipped { sample, start } => format!(
                "the sample at t = {} s was skipped (the step started at t = {} s)",
                Short(*sample),
                Short(*start)
            ),
            StepError::Sample(e) => e.explain(names),
        }
    }
}

/// Why a saved state cannot be continued.
#[derive(Clone, Debug, PartialEq)]
pub enum ResumeError {
    /// The saved configuration does not work here.
    Config(ConfigError),
    /// The state does not belong to the configuration.
    State(String),
    /// The state's next sample is not the one due at the time `t` (s) it
    /// is resumed at.
    NextSample { next: f64, t: f64 },
}

impl Explain for ResumeError {
    fn fields(&self) -> Vec<FieldId> {
        match self {
            ResumeError::Config(e) => e.fields(),
            _ => Vec::new(),
        }
    }

    fn explain(&self, names: &dyn Names) -> String {
        match self {
            ResumeError::Config(e) => e.explain(names),
            ResumeError::State(why) => why.clone(),
            ResumeError::NextSample { next, t } => format!(
                "its next sample at t = {} s does not follow the instance's time t = {} s",
                Short(*next),
                Short(*t)
            ),
        }
    }
}

impl TwoDofController {
    /// Whether a communication step `h` is a multiple or a divisor of the
    /// sample time (otherwise a sample inside a step uses the inputs set at
    /// the step's start).
    pub fn fits(&self, h: f64) -> bool {
        let ts = self.config().ts;
        let ratio = if h >= ts { h / ts } else { ts / h };
        (ratio - ratio.round()).abs() <= 1e-6 * ratio
    }

    /// Every sample instant `t_k` in `[t, t + h)` with the inputs read at
    /// `t`; `each(t_k, first, self)` after each sample, `first` for the one
    /// that took the readings. Instants closer than `tol` (the host's time
    /// tolerance, at most a thousandth of `Ts`) count as the same.
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        tol: f64,
        inputs: &StepInputs,
        mut each: impl FnMut(f64, bool, &Self),
    ) -> Result<(), StepError> {
        let eps = tol.min(1e-3 * self.config().ts);
        let mut first = true;
        while self.next_sample_time() < t + h - eps {
            let tk = self.next_sample_time();
            if tk < t - eps {
                return Err(StepError::Skipped {
                    sample: tk,
                    start: t,
                });
            }
            let readings = first.then_some(&inputs.readings);
            self.sample(tk, readings, inputs.enable, inputs.manual, &inputs.target)
                .map_err(StepError::Sample)?;
            each(tk, first, self);
            first = false;
        }
        Ok(())
    }

    /// The controller of `cfg` continued from `state` at the time `t`,
    /// its next sample due by then (within a millionth of `Ts`). The tables
    /// follow from the configuration, so `held` is reused when it holds the
    /// same one. Refused, `held` keeps what it held (a reused controller
    /// half-restored, to be restored again).
    pub fn resume(
        held: &mut Option<Self>,
        cfg: ControllerConfig,
        state: &RuntimeState,
        t: f64,
    ) -> Result<Self, ResumeError> {
        let reuse = held.as_ref().is_some_and(|c| *c.config() == cfg);
        let mut ctrl = match held.take() {
            Some(c) if reuse => c,
            other => {
                *held = other;
                Self::new(cfg).map_err(ResumeError::Config)?
            }
        };
        let result = ctrl.restore_state(state).map_err(ResumeError::State);
        let (next, ts) = (ctrl.next_sample_time(), ctrl.config().ts);
        let due = next >= t - 1e-6 * ts && next <= t + ts * (1.0 + 1e-6);
        match result.and_then(|()| due.then_some(()).ok_or(ResumeError::NextSample { next, t })) {
            Ok(()) => Ok(ctrl),
            Err(e) => {
                if reuse {
                    *held = Some(ctrl);
                }
                Err(e)
            }
        }
    }
}
