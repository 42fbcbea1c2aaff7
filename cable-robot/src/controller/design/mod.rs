//! What the configuration determines: the servo-constraint feedforward on
//! the sample grid (paper Eq. 10, [`feedforward`]) and the feedback gain
//! of the chosen LQR design (Eqs. 11-12, [`gain`]), both in the design
//! variant's coordinates, held by a [`plan`] for one variant model; the
//! reference from the inputs ([`targets`]); the poses a variant can hold
//! ([`reach`]); the ODE comparison controller ([`minimal`]). [`Design`] is
//! the plan of the configured variant, and dispatches to it.

/// `impl Plan { .. }` for every variant model `M` with its sizes in the
/// canonical order `NY, NC, NU, N, NX, NT, NW`: the generic header of the
/// plan's methods, written once for the modules that add them.
macro_rules! impl_plan {
    ($($body:tt)*) => {
        impl<
                M: crate::model::DesignModel<NY, NC, NU>
                    + mbs_numerics::lqr::TangentRiccati<NT, NU>
                    + mbs_numerics::lqr::PencilLqr<NY, NC, NU, NX>,
                const NY: usize,
                const NC: usize,
                const NU: usize,
                const N: usize,
                const NX: usize,
                const NT: usize,
                const NW: usize,
            > crate::controller::design::plan::Plan<M, NY, NC, NU, N, NX, NT, NW>
        {
            $($body)*
        }
    };
}

pub mod feedforward;
pub mod gain;
pub mod ltv_job;
pub mod minimal;
pub mod model_check;
pub mod plan;
pub mod reach;
pub mod targets;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use mbs_numerics::sized;

use super::config::{ControllerConfig, Mode, ReferenceSource};
use super::error::{ConfigError, ReferenceNote};
use crate::model::{CableRobot, FixedTrolley, SynchronousCables, Variant};
use gain::Gain;
use minimal::{MinimalFeedback, MinimalGain};
use plan::Plan;

pub use gain::Online;
pub use plan::PlanState;
pub use targets::TargetOutcome;

/// One value per design variant: the plans of a [`Design`], or what of
/// them changes at run time ([`DesignState`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[allow(clippy::large_enum_variant)] // one per controller, on the stack by design (no allocation in a sample)
pub enum PerVariant<F, X, S, M> {
    Full(F),
    FixedTrolley(X),
    Synchronous(S),
    /// The synchronous variant's feedforward with the minimal-coordinate
    /// feedback.
    Minimal(S, M),
}

pub(crate) type FullPlan = sized!(Plan<CableRobot>);
pub(crate) type FixedPlan = sized!(Plan<FixedTrolley>);
pub(crate) type SyncPlan = sized!(Plan<SynchronousCables>);

/// The plan of the configured variant.
pub(crate) type Design = PerVariant<FullPlan, FixedPlan, SyncPlan, MinimalFeedback>;

/// The run-time part of the design, for the FMU state.
pub type DesignState = PerVariant<
    sized!(PlanState for CableRobot),
    sized!(PlanState for FixedTrolley),
    sized!(PlanState for SynchronousCables),
    MinimalGain,
>;

/// `$body` with `$p` bound to the plan of whichever variant `$design` is.
macro_rules! each_plan {
    ($design:expr, $p:ident => $body:expr) => {
        match $design {
            PerVariant::Full($p) => $body,
            PerVariant::FixedTrolley($p) => $body,
            PerVariant::Synchronous($p) | PerVariant::Minimal($p, _) => $body,
        }
    };
}

/// The platform pose `[x_p, z_p, delta_p]` of a full state.
fn pose_of(y: &SVector<f64, 6>) -> [f64; 3] {
    [y[3], y[4], y[5]]
}

impl Design {
    /// Check what the configuration asks for and compute its tables; with
    /// `reference`, a constant reference there.
    pub(crate) fn new(
        cfg: &ControllerConfig,
        reference: Option<&[f64; 3]>,
    ) -> Result<Self, ConfigError> {
        // The model first, so that what fails later is the weights'.
        model_check::check_model(cfg, reference)?;
        let p = cfg.params;
        Ok(match (cfg.variant, cfg.mode) {
            (_, Mode::OdeMinimal) => {
                let sync = Plan::new(cfg, SynchronousCables::new(p), reference)?;
                let s = &cfg.start;
                let z = match (reference, cfg.reference_source) {
                    (Some(z), _) => *z,
                    (None, ReferenceSource::Inputs) => [s.x_p, s.z_p, s.delta_p],
                    (None, ReferenceSource::Parameters) => cfg.reference.end(),
                };
                let fb = MinimalFeedback::new(cfg, &sync.end, &z)?;
                PerVariant::Minimal(sync, fb)
            }
            (Variant::Full, _) => PerVariant::Full(Plan::new(cfg, CableRobot::new(p), reference)?),
            (Variant::FixedTrolley, _) => PerVariant::FixedTrolley(Plan::new(
                cfg,
                FixedTrolley::new(p, cfg.start.s),
                reference,
            )?),
            (Variant::Synchronous, _) => {
                PerVariant::Synchronous(Plan::new(cfg, SynchronousCables::new(p), reference)?)
            }
        })
    }

    /// The desired full state and the feedforward drive commands at `t`.
    pub(crate) fn desired(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        each_plan!(self, p => p.desired(t))
    }

    /// The command at `t` for the estimate (in the design's frame), or the
    /// feedforward alone when the design has no gain; the estimate is only
    /// read when there is a gain. A failed online design is reported.
    pub(crate) fn command(
        &mut self,
        t: f64,
        estimate: Option<(&SVector<f64, 6>, &SVector<f64, 6>)>,
    ) -> (SVector<f64, 3>, Option<String>) {
        match self {
            PerVariant::Minimal(p, fb) => match estimate {
                Some((y, yd)) => (fb.command(p, t, y, yd), None),
                None => (SVector::zeros(), None),
            },
            _ => each_plan!(self, p => p.command(t, estimate)),
        }
    }

    /// Whether the command needs an estimate: every mode but feedforward
    /// alone, and that too until the estimate has started the reference
    /// from the inputs.
    pub(crate) fn needs_estimate(&self) -> bool {
        match self {
            PerVariant::Minimal(..) => true,
            _ => each_plan!(self, p => p.gain != Gain::None || p.waits_for_estimate()),
        }
    }

    /// The time the live reference has marched to and the size and step
    /// of the LTV gain table, if there are such.
    pub(crate) fn run_time_extent(&self) -> (Option<f64>, Option<(usize, f64)>) {
        each_plan!(self, p => p.run_time_extent())
    }

    /// Reference from the inputs: it has not started yet (no estimate so
    /// far).
    pub(crate) fn waits_for_estimate(&self) -> bool {
        each_plan!(self, p => p.waits_for_estimate())
    }

    /// Reference from the inputs: started at `t` from the estimate (full
    /// state in the design's frame) if it has not started yet. `Ok(true)`
    /// when it started now.
    pub(crate) fn anchor(
        &mut self,
        cfg: &ControllerConfig,
        t: f64,
        y: &SVector<f64, 6>,
    ) -> Result<bool, ReferenceNote> {
        let started = each_plan!(self, p => p.anchor(t, y))?;
        if started {
            if let PerVariant::Minimal(sync, fb) = self {
                *fb = MinimalFeedback::new(cfg, &sync.end, &pose_of(y))
                    .map_err(|e| ReferenceNote::Design(Box::new(e)))?;
            }
        }
        Ok(started)
    }

    /// Reference from the inputs: the inverse model marched to `t`; what it
    /// met, if anything worth a warning.
    pub(crate) fn advance(&mut self, t: f64) -> Option<ReferenceNote> {
        each_plan!(self, p => p.advance(t))
    }

    /// Reference from the inputs: the target at `t`.
    pub(crate) fn request(
        &mut self,
        cfg: &ControllerConfig,
        t: f64,
        target: &[f64; 3],
    ) -> TargetOutcome {
        let outcome = each_plan!(self, p => p.request(t, target));
        if let (PerVariant::Minimal(sync, fb), TargetOutcome::Started { .. }) =
            (&mut *self, &outcome)
        {
            match MinimalFeedback::new(cfg, &sync.end, target) {
                Ok(f) => *fb = f,
                Err(e) => {
                    return TargetOutcome::Refused(ReferenceNote::In(
                        "the minimal-coordinate design at the target failed",
                        Box::new(ReferenceNote::Design(Box::new(e))),
                    ))
                }
            }
        }
        outcome
    }

    /// A move is under way at `t`.
    pub(crate) fn moving(&self, cfg: &ControllerConfig, t: f64) -> bool {
        each_plan!(self, p => p.moving(t, &cfg.reference))
    }

    /// The run-time part of the design, for the FMU state (`None`: it
    /// follows from the configuration).
    pub(crate) fn save(&self) -> Option<DesignState> {
        Some(match self {
            PerVariant::Full(p) => PerVariant::Full(p.save()?),
            PerVariant::FixedTrolley(p) => PerVariant::FixedTrolley(p.save()?),
            PerVariant::Synchronous(p) => PerVariant::Synchronous(p.save()?),
            PerVariant::Minimal(p, fb) => PerVariant::Minimal(p.save()?, fb.k),
        })
    }

    /// Puts back what [`Design::save`] returned.
    pub(crate) fn restore(&mut self, s: &DesignState) -> Result<(), String> {
        match (self, s) {
            (PerVariant::Full(p), PerVariant::Full(saved)) => p.restore(saved),
            (PerVariant::FixedTrolley(p), PerVariant::FixedTrolley(saved)) => p.restore(saved),
            (PerVariant::Synchronous(p), PerVariant::Synchronous(saved)) => p.restore(saved),
            (PerVariant::Minimal(p, fb), PerVariant::Minimal(saved, k)) => {
                fb.k = *k;
                p.restore(saved)
            }
            _ => Err("the saved design does not belong to this configuration".into()),
        }
    }
}
