//! A [`Plan`]: the feedforward and the gain schedule of one variant model
//! of fixed size (every vector and gain on the stack), made once from the
//! configuration; a sample then costs a table lookup and one
//! matrix-vector product, or, for the online design (`Mode::MaggiOnline`), one
//! linearisation and one warm-started CARE at the sample's desired state.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};
use short_float::Short;

use mbs_numerics::equilibrium::Equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::LqrError;
use mbs_numerics::maggi;
use mbs_numerics::params::FieldId;
use mbs_numerics::reference::RestToRest;

use super::feedforward::{Desired, Feedforward, FeedforwardTable, Live};
use super::gain::Gain;
use super::ltv_job::{table_points, LtvJob};
use super::reach::reach;
use crate::controller::config::{ControllerConfig, Mode, ReferenceSource, ReferenceSpec};
use crate::controller::error::{ConfigError, Problem};
use crate::model::StartPose;

type C = ControllerConfig;

/// The first `N` weights as a diagonal matrix.
pub(super) fn diag<const N: usize>(w: &[f64]) -> SMatrix<f64, N, N> {
    SMatrix::from_diagonal(&SVector::from_column_slice(&w[..N]))
}

/// The fields of a pose of the reference.
fn reference_pose(fields: [FieldId; 3]) -> [FieldId; 3] {
    fields.map(|f| C::reference.then(f))
}

/// A design without a stabilising gain on a checked model
/// ([`check_model`](super::model_check::check_model)) blames the weights.
pub(super) fn no_gain(e: LqrError) -> ConfigError {
    ConfigError::new([C::q, C::r], Problem::NoGain(e))
}

/// Feedforward and gain of one variant model with `NY` coordinates, `NC`
/// constraints, `NU` inputs (`N = NY - NC`, `NX = 2 NY`, `NT = 2 N`,
/// `NW = NX + NU`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Plan<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    pub(super) model: M,
    pub(super) mode: Mode,
    pub(super) ff: Feedforward<NY, NC, NU>,
    pub(super) gain: Gain<NY, NC, NU, N, NX, NT, NW>,
    pub(super) q: SMatrix<f64, NX, NX>,
    pub(super) r: SMatrix<f64, NU, NU>,
    /// The equilibrium at the end of the reference (the current target).
    pub(super) end: Equilibrium<NY, NC, NU>,
    /// The LTV table under way for a target from the inputs
    /// (`Mode::MaggiLtv` with a live reference only).
    pub(super) ltv: Option<Box<LtvJob<NY, NC, NU, N, NX, NT, NW>>>,
}

/// What of a plan changes at run time, for the FMU state: the live
/// reference, and the gain when it does not follow from the configuration
/// alone (designed online, or at the targets of the inputs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanState<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    live: Option<Live<NY, NC, NU>>,
    gain: Option<Gain<NY, NC, NU, N, NX, NT, NW>>,
    end: Equilibrium<NY, NC, NU>,
    ltv: Option<LtvJob<NY, NC, NU, N, NX, NT, NW>>,
}

impl_plan! {
    /// The plan of `cfg` on `model`; with `reference`, a constant reference
    /// there instead of the configured one.
    pub(super) fn new(
        cfg: &ControllerConfig,
        model: M,
        reference: Option<&[f64; 3]>,
    ) -> Result<Self, ConfigError> {
        let spec = &cfg.reference;
        let settings = InverseSettings {
            dt: cfg.ts,
            ..InverseSettings::default()
        };
        let (q, r) = (diag::<NX>(&cfg.q), diag::<NU>(&cfg.r));
        let unreachable = |fields, e| ConfigError::new(fields, Problem::Unreachable(e));
        if cfg.reference_source == ReferenceSource::Inputs && reference.is_none() {
            // Until the first estimate the plan rests at the configured start
            // pose; the design there shows at initialisation whether the
            // weights can work.
            let s = &cfg.start;
            let fields = [StartPose::x_p, StartPose::z_p, StartPose::delta_p];
            let rest = reach(&model, &[s.x_p, s.z_p, s.delta_p])
                .map_err(|e| unreachable(fields.map(|f| C::start.then(f)), e))?;
            let live = Live {
                settings,
                duration: spec.duration,
                ltv_horizon: cfg.ltv_horizon,
                rest,
                march: None,
                refused: None,
            };
            // Room for the longest table a target can need, reserved now
            // so that no sample allocates (at most an hour of samples).
            let ltv = (cfg.mode == Mode::MaggiLtv).then(|| {
                let longest = table_points(cfg.t0, cfg.t0 + spec.duration, cfg.ltv_horizon, cfg.ts);
                Box::new(LtvJob::new(longest.min((3600.0 / cfg.ts) as usize)))
            });
            let mut plan = Self {
                model,
                mode: cfg.mode,
                ff: Feedforward::Live(Box::new(live)),
                gain: Gain::None,
                q,
                r,
                end: rest,
                ltv,
            };
            plan.gain = plan.gain_at_rest(&rest).map_err(no_gain)?;
            return Ok(plan);
        }
        let (z_end, moving) = match reference {
            Some(z) => (*z, false),
            None => (spec.end(), spec.duration > 0.0),
        };
        let end = reach(&model, &z_end)
            .map_err(|e| unreachable(reference_pose(ReferenceSpec::END), e))?;
        let ff = if moving {
            Self::tabulate(&model, cfg, &settings)?
        } else {
            FeedforwardTable::constant(end.y, end.u)
        };
        let mut plan = Self {
            model,
            mode: cfg.mode,
            ff: Feedforward::Table(ff),
            gain: Gain::None,
            q,
            r,
            end,
            ltv: None,
        };
        plan.gain = match (cfg.mode, &plan.ff) {
            (Mode::MaggiLtv, Feedforward::Table(ff)) if moving => {
                let horizon = cfg.ltv_horizon.max(spec.t_start + spec.duration + cfg.ts);
                let n = ((horizon - ff.t0) / cfg.ts).round().max(1.0) as usize + 1;
                let traj: Vec<_> = (0..n).map(|k| *ff.at(ff.t0 + k as f64 * cfg.ts)).collect();
                plan.gain_along(&traj, ff.t0, cfg.ts).map_err(no_gain)?
            }
            // The first design, at the first sample's desired state, shows at
            // initialisation whether the weights can work.
            (Mode::MaggiOnline, _) => plan.online_at(plan.ff.at(cfg.t0)).map_err(no_gain)?,
            // Along a constant reference the LTV design is the LTI one.
            _ => plan.gain_at_rest(&end).map_err(no_gain)?,
        };
        Ok(plan)
    }

    /// The feedforward of the configured move on the sample grid.
    fn tabulate(
        model: &M,
        cfg: &ControllerConfig,
        settings: &InverseSettings,
    ) -> Result<FeedforwardTable<NY, NU>, ConfigError> {
        let spec = &cfg.reference;
        reach(model, &spec.start()).map_err(|e| {
            ConfigError::new(
                reference_pose(ReferenceSpec::START),
                Problem::Unreachable(e),
            )
        })?;
        let law = RestToRest::new(
            model.prescribed(&spec.start()),
            model.prescribed(&spec.end()),
            spec.t_start,
            spec.duration,
        );
        let t_end = (spec.t_start + spec.duration).max(cfg.t0) + cfg.ts;
        let table = solve_inverse(
            model,
            &law,
            &model.guess(&spec.start()),
            cfg.t0,
            t_end,
            settings,
        )
        .map_err(|e| {
            ConfigError::new(
                [C::reference.then(ReferenceSpec::duration)],
                Problem::InverseModel(e.to_string()),
            )
        })?;
        Ok(FeedforwardTable {
            t0: table.t0,
            dt: table.dt,
            samples: (0..table.len())
                .map(|k| (table.y[k], table.yd[k], table.u[k]))
                .collect(),
        })
    }

    /// Whether a move is under way at `t`.
    pub(super) fn moving(&self, t: f64, spec: &ReferenceSpec) -> bool {
        let eps = 1e-9;
        match &self.ff {
            Feedforward::Live(live) => live.march.as_ref().is_some_and(|m| {
                m.mv.duration() > 0.0 && t >= m.mv.t_start() - eps && t < m.mv.t_end() - eps
            }),
            Feedforward::Table(tab) => {
                tab.samples.len() > 1
                    && t >= spec.t_start - eps
                    && t < spec.t_start + spec.duration - eps
            }
        }
    }

    /// Live reference: the time the inverse model has marched to, and the
    /// number of gains of an LTV table along a move (for a restored state).
    pub(super) fn run_time_extent(&self) -> (Option<f64>, Option<(usize, f64)>) {
        let marched = match &self.ff {
            Feedforward::Live(live) => live.march.as_ref().map(|m| m.marcher.time()),
            Feedforward::Table(_) => None,
        };
        let gains = match &self.gain {
            Gain::Table(tab) => Some((tab.k.len(), tab.dt)),
            _ => None,
        };
        (marched, gains)
    }

    /// Whether the plan can command only once an estimate has given the
    /// live reference its start.
    pub(super) fn waits_for_estimate(&self) -> bool {
        matches!(&self.ff, Feedforward::Live(live) if live.march.is_none())
    }

    /// The run-time part, for the FMU state (`None`: it follows from the
    /// configuration).
    pub(super) fn save(&self) -> Option<PlanState<NY, NC, NU, N, NX, NT, NW>> {
        let live = match &self.ff {
            Feedforward::Live(l) => Some((**l).clone()),
            Feedforward::Table(_) => None,
        };
        let online = matches!(self.gain, Gain::Online(_));
        if live.is_none() && !online {
            return None;
        }
        Some(PlanState {
            live,
            gain: Some(self.gain.clone()),
            end: self.end,
            ltv: self.ltv.as_deref().cloned(),
        })
    }

    /// Puts back what [`Plan::save`] returned; a live reference only if
    /// what the configuration fixes of it is this plan's and its inverse
    /// model is one that stepping leaves.
    pub(super) fn restore(
        &mut self,
        s: &PlanState<NY, NC, NU, N, NX, NT, NW>,
    ) -> Result<(), String> {
        match (&mut self.ff, &s.live) {
            (Feedforward::Live(l), Some(saved)) => {
                let fixed = saved.settings == l.settings
                    && saved.duration.to_bits() == l.duration.to_bits()
                    && saved.ltv_horizon.to_bits() == l.ltv_horizon.to_bits()
                    && saved.rest == l.rest
                    && saved
                        .march
                        .as_ref()
                        .is_none_or(|m| *m.marcher.settings() == l.settings);
                if !fixed {
                    return Err("the saved reference does not belong to this configuration".into());
                }
                if let Some(m) = &saved.march {
                    m.marcher.check_consistent()?;
                }
                **l = saved.clone();
            }
            (Feedforward::Table(_), None) => {}
            _ => return Err("the saved reference does not belong to this configuration".into()),
        }
        if let Some(g) = &s.gain {
            self.gain = g.clone();
        }
        match (self.ltv.as_deref_mut(), &s.ltv) {
            (Some(job), Some(saved)) => job.restore(saved, &mut self.gain)?,
            (None, None) => {}
            _ => return Err("the saved LTV table does not belong to this configuration".into()),
        }
        self.end = s.end;
        Ok(())
    }

    /// The desired full state and the three drive commands of the
    /// feedforward at `t`.
    pub(super) fn desired(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        let (y, yd, u) = self.ff.at(t);
        let (yf, ydf) = self.model.full_state(&y, &yd);
        (yf, ydf, self.model.expand_input(&u))
    }

    /// `u = u_d - K (x_hat - x_d)` at `t` for the full estimate
    /// `(y, y')` (in the design's frame); feedforward alone without a
    /// gain. An online design that fails keeps the previous gain and says
    /// why.
    pub(super) fn command(
        &mut self,
        t: f64,
        estimate: Option<(&SVector<f64, 6>, &SVector<f64, 6>)>,
    ) -> (SVector<f64, 3>, Option<String>) {
        let (y_d, yd_d, u_d) = self.ff.at(t);
        let mut failed = None;
        let bridged = self.bridging_gain(t, &(y_d, yd_d, u_d));
        let k = match &mut self.gain {
            _ if bridged.is_some() => {
                let (k, f) = bridged.expect("checked");
                failed = f;
                k
            }
            Gain::None => return (self.model.expand_input(&u_d), None),
            Gain::Constant(k) => *k,
            Gain::Table(tab) => *tab.at(t),
            Gain::Online(on) => {
                if on.at != Some((y_d, yd_d, u_d)) {
                    match on
                        .design
                        .update(&self.model, &y_d, &yd_d, &u_d, &self.q, &self.r)
                    {
                        Ok(_) => on.at = Some((y_d, yd_d, u_d)),
                        Err(e) => {
                            failed = Some(format!("the online design failed at t = {} s: {e}", Short(t)))
                        }
                    }
                }
                on.design.k
            }
        };
        let Some((y, yd)) = estimate else {
            return (SVector::zeros(), failed);
        };
        let (yv, ydv) = self.model.reduce_state(y, yd);
        let x: SVector<f64, NX> = maggi::join(&yv, &ydv);
        let x_d: SVector<f64, NX> = maggi::join(&y_d, &yd_d);
        (self.model.expand_input(&(u_d - k * (x - x_d))), failed)
    }

    /// The feedforward on the variant's coordinates at `t`.
    pub(super) fn feedforward(&self, t: f64) -> Desired<NY, NU> {
        self.ff.at(t)
    }
}
