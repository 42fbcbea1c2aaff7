//! What the configuration determines: the servo-constraint feedforward on
//! the sample grid (paper Eq. 10) and the feedback gain of the chosen LQR
//! design (Eqs. 11-12), both in the design variant's coordinates.
//!
//! A [`Plan`] holds them for one variant model of fixed size (every vector
//! and gain on the stack); [`Design`] is the plan of the configured variant.
//! A sample then costs a table lookup and one matrix-vector product, or,
//! for the online design (mode 5), one linearisation and one warm-started
//! CARE at the sample's desired state.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use mbs_numerics::equilibrium::{static_equilibrium, Equilibrium};
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::{
    descriptor_lti, maggi_lti, maggi_ltv, GainTable, LqrError, OnlineDesign, Sizes, TangentRiccati,
};
use mbs_numerics::maggi;
use mbs_numerics::reference::RestToRest;

use super::config::{err, ConfigError, ControllerConfig, Mode};
use crate::model::{
    CableRobot, DesignModel, FixedTrolley, MinimalSway, SynchronousCables, Variant,
};

/// The first `N` weights as a diagonal matrix.
fn diag<const N: usize>(w: &[f64]) -> SMatrix<f64, N, N> {
    SMatrix::from_diagonal(&SVector::from_column_slice(&w[..N]))
}

/// Feedforward on the sample grid, in the design variant's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Feedforward<const NY: usize, const NU: usize> {
    t0: f64,
    dt: f64,
    /// `(y_d, y'_d, u_d)` per sample; held after the last one.
    samples: Vec<(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>)>,
}

impl<const NY: usize, const NU: usize> Feedforward<NY, NU> {
    fn constant(y: SVector<f64, NY>, u: SVector<f64, NU>) -> Self {
        Self {
            t0: 0.0,
            dt: 1.0,
            samples: vec![(y, SVector::zeros(), u)],
        }
    }

    pub(crate) fn at(&self, t: f64) -> &(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>) {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.samples[i.min(self.samples.len() - 1)]
    }
}

/// The feedback gain on the variant's `[y, y']`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Gain<
    const NY: usize,
    const N: usize,
    const NT: usize,
    const NU: usize,
    const NX: usize,
> {
    /// Feedforward alone.
    None,
    /// LTI designs.
    Constant(SMatrix<f64, NU, NX>),
    /// The LTV design along the move.
    Table(GainTable<NU, NX>),
    /// Designed at every sample's desired state (mode 5).
    Online(Box<Online<NY, N, NT, NU, NX>>),
}

/// The online design and the desired state it was last made at (the gain
/// is kept while the reference rests there); saved with the FMU state so
/// that a rollback continues the warm starts bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Online<
    const NY: usize,
    const N: usize,
    const NT: usize,
    const NU: usize,
    const NX: usize,
> {
    design: OnlineDesign<NY, N, NT, NU, NX>,
    at: (SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>),
}

impl<const NY: usize, const N: usize, const NT: usize, const NU: usize, const NX: usize>
    Online<NY, N, NT, NU, NX>
{
    /// Newton-Kleinman steps of the last design and cold starts so far.
    pub fn work(&self) -> (usize, usize) {
        (self.design.newton_steps, self.design.cold_starts)
    }
}

/// The online design's state, for the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[allow(clippy::large_enum_variant)] // saved once per FMU state; on the stack by design
pub enum OnlineState {
    Full(Online<6, 4, 8, 3, 12>),
    FixedTrolley(Online<5, 3, 6, 2, 10>),
    Synchronous(Online<4, 3, 6, 2, 8>),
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
    model: M,
    ff: Feedforward<NY, NU>,
    gain: Gain<NY, N, NT, NU, NX>,
    q: SMatrix<f64, NX, NX>,
    r: SMatrix<f64, NU, NU>,
    /// The equilibrium at the end of the reference.
    end: Equilibrium<NY, NC, NU>,
}

fn riccati_error(e: LqrError) -> ConfigError {
    err(
        "Q_LQR",
        format!(
            "with these weights (Q_LQR, R_LQR) the Riccati equation has no stabilising solution: {e}"
        ),
    )
}

impl<
        M: DesignModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NW: usize,
    > Plan<M, NY, NC, NU, N, NX, NT, NW>
where
    Sizes<NT, NU>: TangentRiccati<NT, NU>,
{
    /// The plan of `cfg` on `model`; with `reference`, a constant reference
    /// there instead of the configured one.
    fn new(
        cfg: &ControllerConfig,
        model: M,
        reference: Option<&[f64; 3]>,
    ) -> Result<Self, ConfigError> {
        let q = diag::<NX>(&cfg.q);
        let r = diag::<NU>(&cfg.r);
        let spec = &cfg.reference;
        let (z_end, moving) = match reference {
            Some(z) => (z, false),
            None => (&spec.z_end, spec.duration > 0.0),
        };
        let end = reach(&model, z_end, "end")?;
        let ff = if moving {
            reach(&model, &spec.z_start, "start")?;
            let law = RestToRest::new(
                model.prescribed(&spec.z_start),
                model.prescribed(&spec.z_end),
                spec.t_start,
                spec.duration,
            );
            let t_end = (spec.t_start + spec.duration).max(cfg.t0) + cfg.ts;
            let settings = InverseSettings {
                dt: cfg.ts,
                ..InverseSettings::default()
            };
            let table = solve_inverse(
                &model,
                &law,
                &model.guess(&spec.z_start),
                cfg.t0,
                t_end,
                &settings,
            )
            .map_err(|e| err("t_ref_duration", format!("the inverse model failed: {e}")))?;
            Feedforward {
                t0: table.t0,
                dt: table.dt,
                samples: (0..table.len())
                    .map(|k| (table.y[k], table.yd[k], table.u[k]))
                    .collect(),
            }
        } else {
            Feedforward::constant(end.y, end.u)
        };
        let rest = SVector::<f64, NY>::zeros();
        let lti = || {
            maggi_lti::<M, NY, NC, NU, N, NX, NT, NW>(&model, &end.y, &rest, &end.u, &q, &r)
                .map_err(riccati_error)
        };
        let gain = match cfg.mode {
            Mode::FeedforwardOnly | Mode::OdeMinimal => Gain::None,
            Mode::MaggiLti => Gain::Constant(lti()?),
            Mode::Descriptor => Gain::Constant(
                descriptor_lti(&model, &end.y, &rest, &rest, &end.lambda, &end.u, &q, &r)
                    .map_err(riccati_error)?,
            ),
            Mode::MaggiLtv if moving => {
                let horizon = cfg.ltv_horizon.max(spec.t_start + spec.duration + cfg.ts);
                let n = ((horizon - ff.t0) / cfg.ts).round().max(1.0) as usize + 1;
                let traj: Vec<_> = (0..n).map(|k| *ff.at(ff.t0 + k as f64 * cfg.ts)).collect();
                Gain::Table(
                    maggi_ltv::<M, NY, NC, NU, N, NX, NT, NW>(&model, &traj, ff.t0, cfg.ts, &q, &r)
                        .map_err(riccati_error)?,
                )
            }
            // Along a constant reference the LTV design is the LTI one.
            Mode::MaggiLtv => Gain::Constant(lti()?),
            Mode::MaggiOnline => {
                // The first design, at the first sample's desired state,
                // shows at initialisation whether the weights can work.
                let at = *ff.at(cfg.t0);
                let mut design = OnlineDesign::default();
                design
                    .update::<M, NC, NW>(&model, &at.0, &at.1, &at.2, &q, &r)
                    .map_err(riccati_error)?;
                Gain::Online(Box::new(Online { design, at }))
            }
        };
        Ok(Self {
            model,
            ff,
            gain,
            q,
            r,
            end,
        })
    }

    /// The desired full state and the three drive commands of the
    /// feedforward at `t`.
    fn desired(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        let (y, yd, u) = self.ff.at(t);
        let (yf, ydf) = self.model.full_state(y, yd);
        (yf, ydf, self.model.expand_input(u))
    }

    /// `u = u_d - K (x_hat - x_d)` at `t` for the full estimate
    /// `(y, y')` (in the design's frame); feedforward alone without a
    /// gain. An online design that fails keeps the previous gain and says
    /// why.
    fn command(
        &mut self,
        t: f64,
        estimate: Option<(&SVector<f64, 6>, &SVector<f64, 6>)>,
    ) -> (SVector<f64, 3>, Option<String>) {
        let (y_d, yd_d, u_d) = *self.ff.at(t);
        let mut failed = None;
        let k = match &mut self.gain {
            Gain::None => return (self.model.expand_input(&u_d), None),
            Gain::Constant(k) => *k,
            Gain::Table(tab) => *tab.at(t),
            Gain::Online(on) => {
                if on.at != (y_d, yd_d, u_d) {
                    match on.design.update::<M, NC, NW>(
                        &self.model,
                        &y_d,
                        &yd_d,
                        &u_d,
                        &self.q,
                        &self.r,
                    ) {
                        Ok(_) => on.at = (y_d, yd_d, u_d),
                        Err(e) => {
                            failed = Some(format!("the online design failed at t = {t} s: {e}"))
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
    fn feedforward(&self, t: f64) -> &(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>) {
        self.ff.at(t)
    }
}

/// The equilibrium of `model` holding the platform at `z`, refused when a
/// cable would have to push.
fn reach<M: DesignModel<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    z: &[f64; 3],
    which: &str,
) -> Result<Equilibrium<NY, NC, NU>, ConfigError> {
    let name = format!("x_p_d_{which}, z_p_d_{which}, delta_p_d_{which}");
    let eq = static_equilibrium(model, &model.prescribed(z), &model.guess(z)).map_err(|e| {
        err(
            name.clone(),
            format!("the model variant cannot hold this reference: {e}"),
        )
    })?;
    // Cables only pull: an equilibrium with a pushing cable is no pose.
    if let Some(t) = eq.lambda.iter().find(|t| !(**t > 0.0)) {
        return Err(err(
            name,
            format!("the reference would need a cable tension of {t:.3} N; cables can only pull"),
        ));
    }
    Ok(eq)
}

/// The ODE comparison controller: the synchronous variant's feedforward
/// with an LTI gain on the minimal coordinates `q = [s, l, phi]`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct MinimalFeedback {
    model: MinimalSway,
    k: SMatrix<f64, 2, 6>,
}

impl MinimalFeedback {
    fn new(cfg: &ControllerConfig, sync: &SyncPlan, z_end: &[f64; 3]) -> Result<Self, ConfigError> {
        let model = MinimalSway::new(cfg.params);
        let (qm, _) = model.from_synchronous(&sync.end.y, &SVector::zeros());
        let eq = static_equilibrium(&model, &model.prescribed(z_end), &qm).map_err(|e| {
            err(
                "x_p_d_end, z_p_d_end",
                format!("the minimal model cannot hold this reference: {e}"),
            )
        })?;
        let k = maggi_lti::<MinimalSway, 3, 0, 2, 3, 6, 6, 8>(
            &model,
            &eq.y,
            &SVector::zeros(),
            &eq.u,
            &diag::<6>(&cfg.q),
            &diag::<2>(&cfg.r),
        )
        .map_err(riccati_error)?;
        Ok(Self { model, k })
    }

    /// `u = u_d - K (q_hat - q_d)` in minimal coordinates.
    fn command(
        &self,
        sync: &SyncPlan,
        t: f64,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> SVector<f64, 3> {
        let (y_d, yd_d, u_d) = sync.feedforward(t);
        let (q, qd) = self.model.reduce_state(y, yd);
        let (q_d, qd_d) = self.model.from_synchronous(y_d, yd_d);
        let x: SVector<f64, 6> = maggi::join(&q, &qd);
        let x_d: SVector<f64, 6> = maggi::join(&q_d, &qd_d);
        self.model.expand_input(&(u_d - self.k * (x - x_d)))
    }
}

type FullPlan = Plan<CableRobot, 6, 2, 3, 4, 12, 8, 15>;
type FixedPlan = Plan<FixedTrolley, 5, 2, 2, 3, 10, 6, 12>;
type SyncPlan = Plan<SynchronousCables, 4, 1, 2, 3, 8, 6, 10>;

/// The plan of the configured variant.
#[derive(Clone, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per controller, on the stack by design (no allocation in a sample)
pub(crate) enum Design {
    Full(FullPlan),
    FixedTrolley(FixedPlan),
    Synchronous(SyncPlan),
    Minimal(SyncPlan, MinimalFeedback),
}

impl Design {
    /// Check what the configuration asks for and compute its tables; with
    /// `reference`, a constant reference there.
    pub(crate) fn new(
        cfg: &ControllerConfig,
        reference: Option<&[f64; 3]>,
    ) -> Result<Self, ConfigError> {
        let p = cfg.params;
        Ok(match (cfg.variant, cfg.mode) {
            (_, Mode::OdeMinimal) => {
                let sync = Plan::new(cfg, SynchronousCables::new(p), reference)?;
                let z_end = reference.unwrap_or(&cfg.reference.z_end);
                let fb = MinimalFeedback::new(cfg, &sync, z_end)?;
                Design::Minimal(sync, fb)
            }
            (Variant::Full, _) => Design::Full(Plan::new(cfg, CableRobot::new(p), reference)?),
            (Variant::FixedTrolley, _) => Design::FixedTrolley(Plan::new(
                cfg,
                FixedTrolley::new(p, cfg.start.s),
                reference,
            )?),
            _ => Design::Synchronous(Plan::new(cfg, SynchronousCables::new(p), reference)?),
        })
    }

    /// The desired full state and the feedforward drive commands at `t`.
    pub(crate) fn desired(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        match self {
            Design::Full(p) => p.desired(t),
            Design::FixedTrolley(p) => p.desired(t),
            Design::Synchronous(p) | Design::Minimal(p, _) => p.desired(t),
        }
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
            Design::Full(p) => p.command(t, estimate),
            Design::FixedTrolley(p) => p.command(t, estimate),
            Design::Synchronous(p) => p.command(t, estimate),
            Design::Minimal(p, fb) => match estimate {
                Some((y, yd)) => (fb.command(p, t, y, yd), None),
                None => (SVector::zeros(), None),
            },
        }
    }

    /// Whether the command needs an estimate (every mode but feedforward
    /// alone).
    pub(crate) fn needs_estimate(&self) -> bool {
        match self {
            Design::Full(p) => p.gain != Gain::None,
            Design::FixedTrolley(p) => p.gain != Gain::None,
            Design::Synchronous(p) => p.gain != Gain::None,
            Design::Minimal(..) => true,
        }
    }

    /// The online design, when the mode is 5.
    pub(crate) fn online(&self) -> Option<OnlineState> {
        match self {
            Design::Full(Plan {
                gain: Gain::Online(on),
                ..
            }) => Some(OnlineState::Full((**on).clone())),
            Design::FixedTrolley(Plan {
                gain: Gain::Online(on),
                ..
            }) => Some(OnlineState::FixedTrolley((**on).clone())),
            Design::Synchronous(Plan {
                gain: Gain::Online(on),
                ..
            }) => Some(OnlineState::Synchronous((**on).clone())),
            _ => None,
        }
    }

    /// Puts back what [`Design::online`] returned.
    pub(crate) fn restore_online(&mut self, s: &OnlineState) -> Result<(), String> {
        match (self, s) {
            (
                Design::Full(Plan {
                    gain: Gain::Online(on),
                    ..
                }),
                OnlineState::Full(saved),
            ) => **on = saved.clone(),
            (
                Design::FixedTrolley(Plan {
                    gain: Gain::Online(on),
                    ..
                }),
                OnlineState::FixedTrolley(saved),
            ) => **on = saved.clone(),
            (
                Design::Synchronous(Plan {
                    gain: Gain::Online(on),
                    ..
                }),
                OnlineState::Synchronous(saved),
            ) => **on = saved.clone(),
            _ => {
                return Err("the saved online design does not belong to this configuration".into())
            }
        }
        Ok(())
    }
}
