//! The reference from the inputs (`ReferenceSource::Inputs`): started at
//! the first estimate, marched with the samples, and moved to each new
//! target with the gain of the mode designed for the move.

use nalgebra::SVector;
use short_float::Short;

use mbs_numerics::equilibrium::{static_equilibrium, Equilibrium};
use mbs_numerics::inverse::InverseMarcher;
use mbs_numerics::reference::Move;

use super::feedforward::{Feedforward, March};
use super::gain::Gain;
use super::reach::reach;
use crate::controller::config::Mode;
use crate::controller::error::ReferenceNote;

/// What became of a target from the inputs.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetOutcome {
    /// The same as the current one (or as the last refused one), or no
    /// reference yet to start from.
    Unchanged,
    /// A move to it started, with the time its design took (s).
    Started { design_seconds: f64 },
    /// Refused, with the reason; the current target is kept.
    Refused(ReferenceNote),
}

fn other(why: String) -> ReferenceNote {
    ReferenceNote::Other(why)
}

/// A move planned to a new target: the move, its end equilibrium and the
/// gain of the mode (`None`: the online design follows the move by itself).
type PlannedMove<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> = (
    Move<NU>,
    Equilibrium<NY, NC, NU>,
    Option<Gain<NY, NC, NU, N, NX, NT, NW>>,
);

impl_plan! {
    /// The estimate (full state in the design's frame) gives the first
    /// reference at `t`, at rest in the equilibrium of the platform's
    /// estimated pose. `Ok(false)`: there already is one.
    pub(super) fn anchor(&mut self, t: f64, y: &SVector<f64, 6>) -> Result<bool, ReferenceNote> {
        let Feedforward::Live(live) = &self.ff else {
            return Ok(false);
        };
        if live.march.is_some() {
            return Ok(false);
        }
        let pose = [y[3], y[4], y[5]];
        let eq = reach(&self.model, &pose).map_err(|e| other(e.to_string()))?;
        let marcher = InverseMarcher::from_equilibrium(&eq, t, &live.settings)
            .map_err(|e| other(e.to_string()))?;
        let gain = self
            .gain_at_rest(&eq)
            .map_err(|e| other(format!("the LQR design at the estimated pose failed: {e}")))?;
        let march = March {
            mv: Move::constant(self.model.prescribed(&pose)),
            marcher,
            slack_reported: false,
        };
        let Feedforward::Live(live) = &mut self.ff else {
            unreachable!("checked above");
        };
        live.march = Some(march);
        self.gain = gain;
        self.end = eq;
        Ok(true)
    }

    /// The inverse model marched to the sample at `t`. A failure stops the
    /// reference at rest where it is (reported); a slack cable on the way
    /// is reported once per move.
    pub(super) fn advance(&mut self, t: f64) -> Option<ReferenceNote> {
        let Feedforward::Live(live) = &mut self.ff else {
            return None;
        };
        let settings = live.settings;
        let march = live.march.as_mut()?;
        let mut note = None;
        while march.marcher.time() < t - 1e-6 * settings.dt {
            let before = march.marcher;
            match march.marcher.step(&self.model, &march.mv) {
                Ok(s) => {
                    if !march.slack_reported {
                        if let Some(&tension) = s.lambda.iter().find(|f| !(**f > 0.0)) {
                            march.slack_reported = true;
                            note = Some(ReferenceNote::Slackens { tension, t: s.t });
                        }
                    }
                }
                Err(e) => {
                    // Stop at rest at the desired output reached.
                    let s = before.sample();
                    let z = self.model.outputs(&s.y);
                    let stop = static_equilibrium(&self.model, &z, &s.y)
                        .ok()
                        .and_then(|eq| {
                            InverseMarcher::from_equilibrium(&eq, s.t, &settings)
                                .ok()
                                .map(|m| (eq, m))
                        });
                    let Some((eq, m)) = stop else {
                        march.marcher = before;
                        return Some(other(format!(
                            "the inverse model failed at t = {} s ({e}); the desired state is held",
                        Short(t))));
                    };
                    march.marcher = m;
                    march.mv = Move::constant(z);
                    self.end = eq;
                    return Some(other(format!(
                        "the inverse model failed at t = {} s ({e}); the reference stops at rest at the desired output reached",
                    Short(t))));
                }
            }
        }
        let job_note = self.work_on_table();
        note.or(job_note)
    }

    /// A target from the inputs at `t`. A new one (more than 1e-9 from the
    /// current one) starts a move of the configured duration from the
    /// current desired output with its derivatives; the gain of the mode is
    /// designed for it (`Mode::MaggiLtv`: the LTV table along the new move
    /// is started, made over the following samples). Targets that cannot work are
    /// refused with the reason.
    pub(super) fn request(&mut self, t: f64, target: &[f64; 3]) -> TargetOutcome {
        let Feedforward::Live(live) = &self.ff else {
            return TargetOutcome::Unchanged;
        };
        let Some(march) = &live.march else {
            return TargetOutcome::Unchanged;
        };
        let z = self.model.prescribed(target);
        let same = |a: &SVector<f64, NU>| (a - z).amax() <= 1e-9;
        if same(march.mv.target()) || live.refused.as_ref().is_some_and(same) {
            return TargetOutcome::Unchanged;
        }
        let clock = std::time::Instant::now();
        let outcome = self.plan_move(t, target, &z);
        let Feedforward::Live(live) = &mut self.ff else {
            unreachable!("checked above");
        };
        match outcome {
            Ok((mv, eq, gain)) => {
                let march = live.march.as_mut().expect("checked above");
                march.mv = mv;
                march.slack_reported = false;
                live.refused = None;
                self.end = eq;
                if let Some(g) = gain {
                    self.gain = g;
                }
                if self.mode == Mode::MaggiLtv {
                    self.start_table(t);
                }
                TargetOutcome::Started {
                    design_seconds: clock.elapsed().as_secs_f64(),
                }
            }
            Err(why) => {
                live.refused = Some(z);
                TargetOutcome::Refused(why)
            }
        }
    }

    /// The move to `target`, its end equilibrium and the gain of the mode.
    fn plan_move(
        &self,
        t: f64,
        target: &[f64; 3],
        z: &SVector<f64, NU>,
    ) -> Result<PlannedMove<NY, NC, NU, N, NX, NT, NW>, ReferenceNote> {
        let Feedforward::Live(live) = &self.ff else {
            unreachable!("only a live reference takes targets");
        };
        let march = live.march.as_ref().expect("a live reference has started");
        let eq = reach(&self.model, target).map_err(|e| other(e.to_string()))?;
        let mv = march.mv.retarget(t, *z, live.duration);
        let gain = match self.mode {
            Mode::MaggiOnline | Mode::FeedforwardOnly | Mode::OdeMinimal => None,
            // The table is made over the following samples (`ltv_job`).
            Mode::MaggiLtv => None,
            Mode::MaggiLti | Mode::Descriptor => Some(
                self.gain_at_rest(&eq)
                    .map_err(|e| other(format!("the LQR design at the target failed: {e}")))?,
            ),
        };
        Ok((mv, eq, gain))
    }
}
