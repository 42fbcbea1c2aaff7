//! The LTV table for a target from the inputs, spread over the samples
//! that follow its arrival (`Mode::MaggiLtv`, reference from the inputs):
//! a copy of the inverse model runs ahead along the new move and the
//! tangent system is taken at each of its points, then the differential
//! Riccati equation runs backwards, 3 points or 4 intervals per sample
//! ([`WORK_PER_SAMPLE`]). Meanwhile the online design at the sample's
//! desired state commands (a gain that is valid for the new move from its
//! first sample); once the table is complete the command blends from the
//! bridging gain to the table's over [`HANDOVER_SAMPLES`] samples. Every
//! buffer is reserved when the plan is made, and the work per sample is a
//! count, not a time, so a rollback continues bit for bit.

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};
use short_float::Short;

use mbs_numerics::inverse::InverseMarcher;
use mbs_numerics::lqr::{GainTable, LtvSweep};
use mbs_numerics::reference::Move;

use super::feedforward::{Desired, Feedforward};
use super::gain::{Gain, Online};
use crate::controller::error::ReferenceNote;

/// Each sample's share of the table, in units of a quarter of a point
/// of the run ahead: a point ahead (one inverse-model step and one
/// linearisation, 68k instructions at rest, more in the fast part of a
/// move) costs [`AHEAD_COST`], an interval of the backward Riccati equation (91k)
/// [`BACK_COST`]. With the bridging design (167k) and the filter (203k) a
/// sample of either kind stays near 90 us (with 4 points ahead the
/// samples rose from 80 to 105 us along a move); a table along a 10 s
/// move (1000 points ahead, 1000 intervals back) takes 5.8 s.
pub const WORK_PER_SAMPLE: usize = 12;

/// A point of the run ahead: 3 a sample.
const AHEAD_COST: usize = 4;

/// An interval of the backward Riccati equation: 4 a sample.
const BACK_COST: usize = 3;

/// What the algebraic Riccati equation at the end of the move costs: a
/// sample of its own.
const CARE_WORK: usize = WORK_PER_SAMPLE;

/// Samples over which the command blends from the bridging gain to the
/// table's.
pub const HANDOVER_SAMPLES: usize = 20;

/// Where the table of the current move is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum Phase<const NY: usize, const NC: usize, const NU: usize> {
    /// No table under way: the plan's gain commands.
    Idle,
    /// Running the inverse model ahead: `left` points still to take.
    Ahead {
        ahead: InverseMarcher<NY, NC, NU>,
        mv: Move<NU>,
        left: usize,
    },
    /// The Riccati equation backwards.
    Back,
    /// The table is the plan's gain; `left` samples of blending to go.
    Handover { left: usize },
    /// No table for this move (reported): the bridging gain commands until
    /// the next target.
    Bridging,
}

/// The LTV table under way, with the bridging design.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LtvJob<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    phase: Phase<NY, NC, NU>,
    sweep: LtvSweep<NY, N, NX, NT, NU>,
    bridge: Online<NY, NC, NU, N, NX, NT, NW>,
    /// Points a table can have: the room reserved.
    capacity: usize,
    /// The buffer the first table takes (later ones swap with the last).
    #[serde(skip)]
    spare: Vec<SMatrix<f64, NU, NX>>,
}

impl<
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NW: usize,
    > LtvJob<NY, NC, NU, N, NX, NT, NW>
{
    /// No table under way, room for tables of `capacity` points.
    pub(super) fn new(capacity: usize) -> Self {
        Self {
            phase: Phase::Idle,
            sweep: LtvSweep::with_capacity(capacity),
            bridge: Online {
                design: Default::default(),
                // None: the first bridging design is made at the first
                // sample that needs it.
                at: None,
            },
            capacity,
            spare: Vec::with_capacity(capacity),
        }
    }

    /// Puts back a saved job, keeping this one's room (a restored copy
    /// continues without allocating); refused if its sweep has more points
    /// than a table of this configuration.
    pub(super) fn restore(
        &mut self,
        saved: &Self,
        gain: &mut Gain<NY, NC, NU, N, NX, NT, NW>,
    ) -> Result<(), String> {
        if saved.sweep.len() > self.capacity {
            return Err(format!(
                "the saved LTV table under way has {} points, more than this configuration's tables ({})",
                saved.sweep.len(),
                self.capacity
            ));
        }
        self.phase = saved.phase.clone();
        self.sweep = saved.sweep.clone();
        self.sweep.reserve(self.capacity);
        self.bridge = saved.bridge.clone();
        match gain {
            Gain::Table(tab) => tab.k.reserve(self.capacity.saturating_sub(tab.k.len())),
            _ => self.spare.reserve(self.capacity),
        }
        Ok(())
    }
}

/// Points of the table from `t` to the LTV horizon (at least the end of
/// the move and one sample).
pub(super) fn table_points(t: f64, t_end: f64, ltv_horizon: f64, dt: f64) -> usize {
    let horizon = ltv_horizon.max(t_end + dt);
    ((horizon - t) / dt).round().max(1.0) as usize + 1
}

impl_plan! {
    /// A new move at `t` (the live reference already on it): its table
    /// starts, the bridging design commands meanwhile (kept warm when a
    /// table was under way).
    pub(super) fn start_table(&mut self, t: f64) {
        let (Some(job), Feedforward::Live(live)) = (self.ltv.as_deref_mut(), &self.ff) else {
            return;
        };
        let Some(march) = &live.march else {
            return;
        };
        let dt = live.settings.dt;
        // The table ends with the move: from the algebraic solution at rest
        // there the differential equation stays at it (the Riccati flow's
        // fixed point), so a horizon further on would only add points of the
        // same gain.
        let n = table_points(t, march.mv.t_end(), 0.0, dt);
        job.sweep.start(t, dt);
        let s = march.marcher.sample();
        job.sweep.push::<M, NC, NW>(&self.model, &s.y, &s.yd, &s.u, &self.q);
        job.phase = Phase::Ahead {
            ahead: march.marcher,
            mv: march.mv,
            left: n - 1,
        };
    }

    /// This sample's share of the table under way; what went wrong, if
    /// anything (the bridging design then commands until the next target).
    pub(super) fn work_on_table(&mut self) -> Option<ReferenceNote> {
        let job = self.ltv.as_deref_mut()?;
        if let Phase::Handover { left } = &mut job.phase {
            *left = left.saturating_sub(1);
            if *left == 0 {
                job.phase = Phase::Idle;
            }
            return None;
        }
        let mut work = WORK_PER_SAMPLE;
        let fail = |job: &mut LtvJob<NY, NC, NU, N, NX, NT, NW>, note| {
            job.phase = Phase::Bridging;
            Some(note)
        };
        if let Phase::Ahead { ahead, mv, left } = &mut job.phase {
            while work >= AHEAD_COST && *left > 0 {
                let s = match ahead.step(&self.model, &*mv) {
                    Ok(s) => s,
                    Err(e) => {
                        let note = ReferenceNote::Other(format!(
                            "the inverse model fails on the move ({e}): no LTV table, the online design at the desired state commands"
                        ));
                        return fail(job, note);
                    }
                };
                if let Some(&tension) = s.lambda.iter().find(|f| !(**f > 0.0)) {
                    return fail(job, ReferenceNote::Pushes { tension, t: s.t });
                }
                job.sweep.push::<M, NC, NW>(&self.model, &s.y, &s.yd, &s.u, &self.q);
                *left -= 1;
                work -= AHEAD_COST;
            }
            if *left > 0 || work < CARE_WORK {
                return None;
            }
            if let Err(e) = job.sweep.begin_back::<M>(&self.r) {
                let note = ReferenceNote::Other(format!(
                    "the LTV design along the move failed ({e}): the online design at the desired state commands"
                ));
                return fail(job, note);
            }
            work -= CARE_WORK;
            job.phase = Phase::Back;
        }
        if !matches!(job.phase, Phase::Back) || work < BACK_COST {
            return None;
        }
        match job.sweep.step_back::<M>(&self.r, work / BACK_COST) {
            Ok(false) => None,
            Ok(true) => {
                match &mut self.gain {
                    Gain::Table(tab) => job.sweep.hand_over(tab),
                    other => {
                        let mut tab = GainTable {
                            t0: 0.0,
                            dt: 1.0,
                            k: std::mem::take(&mut job.spare),
                        };
                        job.sweep.hand_over(&mut tab);
                        *other = Gain::Table(tab);
                    }
                }
                job.phase = Phase::Handover {
                    left: HANDOVER_SAMPLES,
                };
                None
            }
            Err(e) => {
                let note = ReferenceNote::Other(format!(
                    "the LTV design along the move failed ({e}): the online design at the desired state commands"
                ));
                fail(job, note)
            }
        }
    }

    /// The gain while a table is under way or being handed over: the
    /// bridging design at the desired state `d`, blended into the table's
    /// gain at `t`; `None` when the plan's gain commands alone. A failed
    /// bridging design keeps its previous gain and says why.
    pub(super) fn bridging_gain(
        &mut self,
        t: f64,
        d: &Desired<NY, NU>,
    ) -> Option<(SMatrix<f64, NU, NX>, Option<String>)> {
        let job = self.ltv.as_deref_mut()?;
        let weight = match job.phase {
            Phase::Idle => return None,
            Phase::Handover { left } => {
                Some((HANDOVER_SAMPLES - left) as f64 / HANDOVER_SAMPLES as f64)
            }
            _ => None,
        };
        let mut failed = None;
        let on = &mut job.bridge;
        if on.at != Some(*d) {
            match on.design.update(&self.model, &d.0, &d.1, &d.2, &self.q, &self.r) {
                Ok(_) => on.at = Some(*d),
                Err(e) => failed = Some(format!("the online design failed at t = {} s: {e}", Short(t))),
            }
        }
        let k = match (weight, &self.gain) {
            (Some(w), Gain::Table(tab)) => on.design.k * (1.0 - w) + tab.at(t) * w,
            _ => on.design.k,
        };
        Some((k, failed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{consistent_state, CableRobot, CableRobotParams, StartPose};
    use nalgebra::SVector;

    #[test]
    fn a_saved_sweep_longer_than_the_configurations_tables_is_refused() {
        // A hold is only counted, so a forged count would cost nothing to
        // store and that many linearisations at the next push.
        let m = CableRobot::new(CableRobotParams::default());
        let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
        let (u, q) = (
            SVector::<f64, 3>::zeros(),
            SMatrix::<f64, 12, 12>::identity(),
        );
        let mut saved = LtvJob::<6, 2, 3, 4, 12, 8, 15>::new(10);
        saved.sweep.start(0.0, 0.01);
        for _ in 0..10 {
            saved.sweep.push::<CableRobot, 2, 15>(&m, &y, &yd, &u, &q);
        }
        let (mut job, mut gain) = (LtvJob::new(10), Gain::None);
        assert_eq!(job.restore(&saved, &mut gain), Ok(()));
        assert_eq!(job.sweep, saved.sweep);
        saved.sweep.push::<CableRobot, 2, 15>(&m, &y, &yd, &u, &q);
        let e = job.restore(&saved, &mut gain).unwrap_err();
        assert!(e.contains("11 points"), "{e}");
    }
}
