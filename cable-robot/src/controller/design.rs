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
use mbs_numerics::inverse::{solve_inverse, InverseMarcher, InverseSettings};
use mbs_numerics::lqr::{
    descriptor_lti, maggi_lti, maggi_ltv, GainTable, LqrError, OnlineDesign, Sizes, TangentRiccati,
};
use mbs_numerics::maggi;
use mbs_numerics::reference::{Move, RestToRest};

use super::config::{err, ConfigError, ControllerConfig, Mode, ReferenceSource};
use crate::model::{
    CableRobot, DesignModel, FixedTrolley, MinimalSway, SynchronousCables, Variant,
};

/// The first `N` weights as a diagonal matrix.
fn diag<const N: usize>(w: &[f64]) -> SMatrix<f64, N, N> {
    SMatrix::from_diagonal(&SVector::from_column_slice(&w[..N]))
}

/// `(y_d, y'_d, u_d)` of a variant with `NY` coordinates and `NU` inputs.
type Desired<const NY: usize, const NU: usize> =
    (SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>);

/// Feedforward on the sample grid, in the design variant's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FeedforwardTable<const NY: usize, const NU: usize> {
    t0: f64,
    dt: f64,
    /// `(y_d, y'_d, u_d)` per sample; held after the last one.
    samples: Vec<(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>)>,
}

impl<const NY: usize, const NU: usize> FeedforwardTable<NY, NU> {
    fn constant(y: SVector<f64, NY>, u: SVector<f64, NU>) -> Self {
        Self {
            t0: 0.0,
            dt: 1.0,
            samples: vec![(y, SVector::zeros(), u)],
        }
    }

    pub(crate) fn at(&self, t: f64) -> &Desired<NY, NU> {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.samples[i.min(self.samples.len() - 1)]
    }
}

/// A move under way from the targets of the inputs: the move
/// (`reference::Move`, retargeted from its own jet when a new target
/// arrives) and the inverse model marching along it with the samples.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct March<const NY: usize, const NC: usize, const NU: usize> {
    mv: Move<NU>,
    marcher: InverseMarcher<NY, NC, NU>,
    /// A slack cable on this move was reported.
    slack_reported: bool,
}

/// The reference from the inputs (`reference_source = 1`): it starts at
/// rest where the first estimate puts the platform; every new target
/// starts a move from the current desired output and its first four
/// derivatives (`reference::Move`), along which the servo-constraint
/// inverse model marches one grid step per sample. Marching costs the same
/// few microseconds at every sample; tabulating a whole move when its
/// target arrives would cost a thousand of those steps in one sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Live<const NY: usize, const NC: usize, const NU: usize> {
    settings: InverseSettings,
    /// Duration of every move (s).
    duration: f64,
    /// End of the LTV design horizon (s), as for the parameters.
    ltv_horizon: f64,
    /// What the desired state is before the first estimate: the
    /// equilibrium at the configured start pose.
    rest: Equilibrium<NY, NC, NU>,
    march: Option<March<NY, NC, NU>>,
    /// The last target refused (reported once, until another one comes).
    refused: Option<SVector<f64, NU>>,
}

impl<const NY: usize, const NC: usize, const NU: usize> Live<NY, NC, NU> {
    fn desired(&self) -> Desired<NY, NU> {
        match &self.march {
            Some(m) => {
                let s = m.marcher.sample();
                (s.y, s.yd, s.u)
            }
            None => (self.rest.y, SVector::zeros(), self.rest.u),
        }
    }
}

/// Where the feedforward comes from.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Feedforward<const NY: usize, const NC: usize, const NU: usize> {
    /// Tabulated at initialisation for the move of the parameters.
    Table(FeedforwardTable<NY, NU>),
    /// Marched with the samples along the targets of the inputs.
    Live(Box<Live<NY, NC, NU>>),
}

impl<const NY: usize, const NC: usize, const NU: usize> Feedforward<NY, NC, NU> {
    /// The desired state and input at `t` (for the live reference: at the
    /// last sample, which is `t` once the sample has advanced it).
    fn at(&self, t: f64) -> Desired<NY, NU> {
        match self {
            Feedforward::Table(tab) => *tab.at(t),
            Feedforward::Live(live) => live.desired(),
        }
    }
}

/// What became of a target from the inputs.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetOutcome {
    /// The same as the current one (or as the last refused one), or no
    /// reference yet to start from.
    Unchanged,
    /// A move to it started, with the time its design took (s).
    Started { design_seconds: f64 },
    /// Refused, with the reason; the current target is kept.
    Refused(String),
}

/// The feedback gain on the variant's `[y, y']`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

/// What of a plan changes at run time, for the FMU state: the live
/// reference, and the gain when it does not follow from the configuration
/// alone (designed online, or at the targets of the inputs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanState<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NT: usize,
    const NX: usize,
> {
    live: Option<Live<NY, NC, NU>>,
    gain: Option<Gain<NY, N, NT, NU, NX>>,
    end: Equilibrium<NY, NC, NU>,
}

/// The run-time part of the design, for the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[allow(clippy::large_enum_variant)] // saved once per FMU state
pub enum DesignState {
    Full(PlanState<6, 2, 3, 4, 8, 12>),
    FixedTrolley(PlanState<5, 2, 2, 3, 6, 10>),
    Synchronous(PlanState<4, 1, 2, 3, 6, 8>),
    Minimal(PlanState<4, 1, 2, 3, 6, 8>, SMatrix<f64, 2, 6>),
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
    mode: Mode,
    ff: Feedforward<NY, NC, NU>,
    gain: Gain<NY, N, NT, NU, NX>,
    q: SMatrix<f64, NX, NX>,
    r: SMatrix<f64, NU, NU>,
    /// The equilibrium at the end of the reference (the current target).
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
        let settings = InverseSettings {
            dt: cfg.ts,
            ..InverseSettings::default()
        };
        if cfg.reference_source == ReferenceSource::Inputs && reference.is_none() {
            // Until the first estimate the plan rests at the configured start
            // pose; the design there shows at initialisation whether the
            // weights can work.
            let s = &cfg.start;
            let rest = reach(
                &model,
                &[s.x_p, s.z_p, s.delta_p],
                "x_p_start, z_p_start, delta_p_start",
            )?;
            let live = Live {
                settings,
                duration: spec.duration,
                ltv_horizon: cfg.ltv_horizon,
                rest,
                march: None,
                refused: None,
            };
            let mut plan = Self {
                model,
                mode: cfg.mode,
                ff: Feedforward::Live(Box::new(live)),
                gain: Gain::None,
                q,
                r,
                end: rest,
            };
            plan.gain = plan.gain_at_rest(&rest).map_err(riccati_error)?;
            return Ok(plan);
        }
        let (z_end, moving) = match reference {
            Some(z) => (z, false),
            None => (&spec.z_end, spec.duration > 0.0),
        };
        let end = reach(&model, z_end, "x_p_d_end, z_p_d_end, delta_p_d_end")?;
        let ff = if moving {
            reach(
                &model,
                &spec.z_start,
                "x_p_d_start, z_p_d_start, delta_p_d_start",
            )?;
            let law = RestToRest::new(
                model.prescribed(&spec.z_start),
                model.prescribed(&spec.z_end),
                spec.t_start,
                spec.duration,
            );
            let t_end = (spec.t_start + spec.duration).max(cfg.t0) + cfg.ts;
            let table = solve_inverse(
                &model,
                &law,
                &model.guess(&spec.z_start),
                cfg.t0,
                t_end,
                &settings,
            )
            .map_err(|e| err("t_ref_duration", format!("the inverse model failed: {e}")))?;
            FeedforwardTable {
                t0: table.t0,
                dt: table.dt,
                samples: (0..table.len())
                    .map(|k| (table.y[k], table.yd[k], table.u[k]))
                    .collect(),
            }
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
        };
        plan.gain = match (cfg.mode, &plan.ff) {
            (Mode::MaggiLtv, Feedforward::Table(ff)) if moving => {
                let horizon = cfg.ltv_horizon.max(spec.t_start + spec.duration + cfg.ts);
                let n = ((horizon - ff.t0) / cfg.ts).round().max(1.0) as usize + 1;
                let traj: Vec<_> = (0..n).map(|k| *ff.at(ff.t0 + k as f64 * cfg.ts)).collect();
                Gain::Table(
                    maggi_ltv::<M, NY, NC, NU, N, NX, NT, NW>(
                        &plan.model,
                        &traj,
                        ff.t0,
                        cfg.ts,
                        &q,
                        &r,
                    )
                    .map_err(riccati_error)?,
                )
            }
            (Mode::MaggiOnline, _) => {
                // The first design, at the first sample's desired state,
                // shows at initialisation whether the weights can work.
                let at = plan.ff.at(cfg.t0);
                let mut design = OnlineDesign::default();
                design
                    .update::<M, NC, NW>(&plan.model, &at.0, &at.1, &at.2, &q, &r)
                    .map_err(riccati_error)?;
                Gain::Online(Box::new(Online { design, at }))
            }
            // Along a constant reference the LTV design is the LTI one.
            _ => plan.gain_at_rest(&end).map_err(riccati_error)?,
        };
        Ok(plan)
    }

    /// The gain of the mode for a reference resting in `eq` (for the
    /// online design, the design there from scratch).
    fn gain_at_rest(
        &self,
        eq: &Equilibrium<NY, NC, NU>,
    ) -> Result<Gain<NY, N, NT, NU, NX>, LqrError> {
        let rest = SVector::<f64, NY>::zeros();
        let (model, q, r) = (&self.model, &self.q, &self.r);
        Ok(match self.mode {
            Mode::FeedforwardOnly | Mode::OdeMinimal => Gain::None,
            Mode::MaggiLti | Mode::MaggiLtv => {
                Gain::Constant(maggi_lti::<M, NY, NC, NU, N, NX, NT, NW>(
                    model, &eq.y, &rest, &eq.u, q, r,
                )?)
            }
            Mode::Descriptor => Gain::Constant(descriptor_lti(
                model, &eq.y, &rest, &rest, &eq.lambda, &eq.u, q, r,
            )?),
            Mode::MaggiOnline => {
                let at = (eq.y, rest, eq.u);
                let mut design = OnlineDesign::default();
                design.update::<M, NC, NW>(model, &at.0, &at.1, &at.2, q, r)?;
                Gain::Online(Box::new(Online { design, at }))
            }
        })
    }

    /// Live reference: the estimate (full state in the design's frame)
    /// gives the first reference at `t`, at rest in the equilibrium of the
    /// platform's estimated pose. `Ok(false)`: there already is one.
    fn anchor(&mut self, t: f64, y: &SVector<f64, 6>) -> Result<bool, String> {
        let Feedforward::Live(live) = &self.ff else {
            return Ok(false);
        };
        if live.march.is_some() {
            return Ok(false);
        }
        let pose = [y[3], y[4], y[5]];
        let eq = reach(&self.model, &pose, "the estimated pose").map_err(|e| e.reason)?;
        let marcher =
            InverseMarcher::from_equilibrium(&eq, t, &live.settings).map_err(|e| e.to_string())?;
        let gain = self
            .gain_at_rest(&eq)
            .map_err(|e| format!("the LQR design at the estimated pose failed: {e}"))?;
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

    /// Live reference: the inverse model marched to the sample at `t`.
    /// A failure stops the reference at rest where it is (reported); a
    /// slack cable on the way is reported once per move.
    fn advance(&mut self, t: f64) -> Option<String> {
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
                        if let Some(f) = s.lambda.iter().find(|f| !(**f > 0.0)) {
                            march.slack_reported = true;
                            note = Some(format!(
                                "the move to the target needs a cable tension of {f:.1} N at t = {:.3} s: cables can only pull, the cable will slacken (a longer t_ref_duration avoids it)",
                                s.t
                            ));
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
                        return Some(format!("the inverse model failed at t = {t} s ({e}); the desired state is held"));
                    };
                    march.marcher = m;
                    march.mv = Move::constant(z);
                    self.end = eq;
                    return Some(format!(
                        "the inverse model failed at t = {t} s ({e}); the reference stops at rest at the desired output reached"
                    ));
                }
            }
        }
        note
    }

    /// Live reference: a target from the inputs at `t`. A new one (more
    /// than 1e-9 from the current one) starts a move of the configured
    /// duration from the current desired output with its derivatives; the
    /// gain of the mode is designed for it (mode 2: the LTV table along
    /// the new move, from a copy of the inverse model run ahead). Targets
    /// that cannot work are refused with the reason.
    fn request(&mut self, t: f64, target: &[f64; 3]) -> TargetOutcome
    where
        M: Clone,
    {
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

    /// The move to `target`, its end equilibrium and the gain of the mode
    /// (`None`: the online design follows the move by itself).
    #[allow(clippy::type_complexity)]
    fn plan_move(
        &self,
        t: f64,
        target: &[f64; 3],
        z: &SVector<f64, NU>,
    ) -> Result<
        (
            Move<NU>,
            Equilibrium<NY, NC, NU>,
            Option<Gain<NY, N, NT, NU, NX>>,
        ),
        String,
    > {
        let Feedforward::Live(live) = &self.ff else {
            unreachable!("only a live reference takes targets");
        };
        let march = live.march.as_ref().expect("a live reference has started");
        let eq = reach(
            &self.model,
            target,
            "x_p_target, z_p_target, delta_p_target",
        )
        .map_err(|e| e.reason)?;
        let mv = march.mv.retarget(t, *z, live.duration);
        let gain = match self.mode {
            Mode::MaggiOnline | Mode::FeedforwardOnly | Mode::OdeMinimal => None,
            Mode::MaggiLtv => {
                // The inverse model run ahead along the new move, then the
                // differential Riccati equation backwards along it.
                let horizon = live.ltv_horizon.max(mv.t_end() + live.settings.dt);
                let n = ((horizon - t) / live.settings.dt).round().max(1.0) as usize + 1;
                let mut ahead = march.marcher;
                let mut traj = Vec::with_capacity(n);
                let s = ahead.sample();
                traj.push((s.y, s.yd, s.u));
                for _ in 1..n {
                    let s = ahead
                        .step(&self.model, &mv)
                        .map_err(|e| format!("the inverse model fails on the move: {e}"))?;
                    if let Some(f) = s.lambda.iter().find(|f| !(**f > 0.0)) {
                        return Err(format!(
                            "on the move a cable would have to push ({f:.1} N at t = {:.3} s); cables can only pull (a longer t_ref_duration may help)",
                            s.t
                        ));
                    }
                    traj.push((s.y, s.yd, s.u));
                }
                Some(Gain::Table(
                    maggi_ltv::<M, NY, NC, NU, N, NX, NT, NW>(
                        &self.model,
                        &traj,
                        t,
                        live.settings.dt,
                        &self.q,
                        &self.r,
                    )
                    .map_err(|e| format!("the LTV design along the move failed: {e}"))?,
                ))
            }
            Mode::MaggiLti | Mode::Descriptor => Some(
                self.gain_at_rest(&eq)
                    .map_err(|e| format!("the LQR design at the target failed: {e}"))?,
            ),
        };
        Ok((mv, eq, gain))
    }

    /// Whether a move is under way at `t`.
    fn moving(&self, t: f64, cfg_spec: &super::config::ReferenceSpec) -> bool {
        let eps = 1e-9;
        match &self.ff {
            Feedforward::Live(live) => live.march.as_ref().is_some_and(|m| {
                m.mv.duration() > 0.0 && t >= m.mv.t_start() - eps && t < m.mv.t_end() - eps
            }),
            Feedforward::Table(tab) => {
                tab.samples.len() > 1
                    && t >= cfg_spec.t_start - eps
                    && t < cfg_spec.t_start + cfg_spec.duration - eps
            }
        }
    }

    /// Live reference: the time the inverse model has marched to, and the
    /// number of gains of an LTV table along a move (for a restored state).
    fn run_time_extent(&self) -> (Option<f64>, Option<(usize, f64)>) {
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
    fn waits_for_estimate(&self) -> bool {
        matches!(&self.ff, Feedforward::Live(live) if live.march.is_none())
    }

    /// The run-time part, for the FMU state (`None`: it follows from the
    /// configuration).
    fn save(&self) -> Option<PlanState<NY, NC, NU, N, NT, NX>> {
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
        })
    }

    /// Puts back what [`Plan::save`] returned; a live reference only if
    /// what the configuration fixes of it is this plan's and its inverse
    /// model is one that stepping leaves.
    fn restore(&mut self, s: &PlanState<NY, NC, NU, N, NT, NX>) -> Result<(), String> {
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
        self.end = s.end;
        Ok(())
    }

    /// The desired full state and the three drive commands of the
    /// feedforward at `t`.
    fn desired(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        let (y, yd, u) = self.ff.at(t);
        let (yf, ydf) = self.model.full_state(&y, &yd);
        (yf, ydf, self.model.expand_input(&u))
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
        let (y_d, yd_d, u_d) = self.ff.at(t);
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
    fn feedforward(&self, t: f64) -> Desired<NY, NU> {
        self.ff.at(t)
    }
}

/// The equilibrium of `model` holding the platform at `z`, refused when a
/// cable would have to push.
fn reach<M: DesignModel<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    z: &[f64; 3],
    name: &str,
) -> Result<Equilibrium<NY, NC, NU>, ConfigError> {
    // Beyond a quarter turn the cables' anchor points are below the centre
    // of gravity: an equilibrium there is upside down and unstable.
    if !(z[2].abs() < std::f64::consts::FRAC_PI_2) {
        return Err(err(
            name,
            format!(
                "a platform rotation of {:.1} deg is outside the reachable range (|delta_p| < 90 deg; beyond it the platform would hang upside down)",
                z[2].to_degrees()
            ),
        ));
    }
    let eq = static_equilibrium(model, &model.prescribed(z), &model.guess(z)).map_err(|e| {
        err(
            name,
            format!("the model variant cannot hold the platform at {z:?}: {e}"),
        )
    })?;
    let (y, _) = model.full_state(&eq.y, &SVector::zeros());
    if let Some(l) = [y[1], y[2]].iter().find(|l| !(**l > 0.0)) {
        return Err(err(
            name,
            format!("the platform at {z:?} would need a cable length of {l:.3} m"),
        ));
    }
    // Cables only pull: an equilibrium with a pushing cable is no pose.
    if let Some(t) = eq.lambda.iter().find(|t| !(**t > 0.0)) {
        return Err(err(
            name,
            format!("holding the platform at {z:?} needs a cable tension of {t:.3} N; cables can only pull"),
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
    /// The LTI design at the platform pose `z`, the synchronous model's
    /// equilibrium there being `sync_eq`.
    fn new(
        cfg: &ControllerConfig,
        sync_eq: &Equilibrium<4, 1, 2>,
        z: &[f64; 3],
    ) -> Result<Self, ConfigError> {
        let model = MinimalSway::new(cfg.params);
        let (qm, _) = model.from_synchronous(&sync_eq.y, &SVector::zeros());
        let eq = static_equilibrium(&model, &model.prescribed(z), &qm).map_err(|e| {
            err(
                "x_p_d_end, z_p_d_end",
                format!("the minimal model cannot hold the platform at {z:?}: {e}"),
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
        let (q_d, qd_d) = self.model.from_synchronous(&y_d, &yd_d);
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

/// `$body` with `$p` bound to the plan of whichever variant `$design` is.
macro_rules! each_plan {
    ($design:expr, $p:ident => $body:expr) => {
        match $design {
            Design::Full($p) => $body,
            Design::FixedTrolley($p) => $body,
            Design::Synchronous($p) | Design::Minimal($p, _) => $body,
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
        let p = cfg.params;
        Ok(match (cfg.variant, cfg.mode) {
            (_, Mode::OdeMinimal) => {
                let sync = Plan::new(cfg, SynchronousCables::new(p), reference)?;
                let s = &cfg.start;
                let z = match (reference, cfg.reference_source) {
                    (Some(z), _) => *z,
                    (None, ReferenceSource::Inputs) => [s.x_p, s.z_p, s.delta_p],
                    (None, ReferenceSource::Parameters) => cfg.reference.z_end,
                };
                let fb = MinimalFeedback::new(cfg, &sync.end, &z)?;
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
            Design::Full(p) => p.command(t, estimate),
            Design::FixedTrolley(p) => p.command(t, estimate),
            Design::Synchronous(p) => p.command(t, estimate),
            Design::Minimal(p, fb) => match estimate {
                Some((y, yd)) => (fb.command(p, t, y, yd), None),
                None => (SVector::zeros(), None),
            },
        }
    }

    /// Whether the command needs an estimate: every mode but feedforward
    /// alone, and that too until the estimate has started the reference
    /// from the inputs.
    pub(crate) fn needs_estimate(&self) -> bool {
        match self {
            Design::Minimal(..) => true,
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
    ) -> Result<bool, String> {
        let started = each_plan!(self, p => p.anchor(t, y))?;
        if started {
            if let Design::Minimal(sync, fb) = self {
                *fb = MinimalFeedback::new(cfg, &sync.end, &pose_of(y)).map_err(|e| e.reason)?;
            }
        }
        Ok(started)
    }

    /// Reference from the inputs: the inverse model marched to `t`; what it
    /// met, if anything worth a warning.
    pub(crate) fn advance(&mut self, t: f64) -> Option<String> {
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
        if let (Design::Minimal(sync, fb), TargetOutcome::Started { .. }) = (&mut *self, &outcome) {
            match MinimalFeedback::new(cfg, &sync.end, target) {
                Ok(f) => *fb = f,
                Err(e) => {
                    return TargetOutcome::Refused(format!(
                        "the minimal-coordinate design at the target failed: {}",
                        e.reason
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
        match self {
            Design::Full(p) => p.save().map(DesignState::Full),
            Design::FixedTrolley(p) => p.save().map(DesignState::FixedTrolley),
            Design::Synchronous(p) => p.save().map(DesignState::Synchronous),
            Design::Minimal(p, fb) => p.save().map(|s| DesignState::Minimal(s, fb.k)),
        }
    }

    /// Puts back what [`Design::save`] returned.
    pub(crate) fn restore(&mut self, s: &DesignState) -> Result<(), String> {
        match (self, s) {
            (Design::Full(p), DesignState::Full(saved)) => p.restore(saved),
            (Design::FixedTrolley(p), DesignState::FixedTrolley(saved)) => p.restore(saved),
            (Design::Synchronous(p), DesignState::Synchronous(saved)) => p.restore(saved),
            (Design::Minimal(p, fb), DesignState::Minimal(saved, k)) => {
                fb.k = *k;
                p.restore(saved)
            }
            _ => Err("the saved design does not belong to this configuration".into()),
        }
    }
}
