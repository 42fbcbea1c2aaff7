//! The sampled two-degree-of-freedom controller of the paper (Eq. 30):
//! `u = u_d + K(t) (x_hat - x_d(t))` in the paper's sign, here
//! `u = u_d - K (x_hat - x_d)`, with the servo-constraint feedforward
//! `(x_d, u_d)`, one of the LQR designs, and the DAE unscented Kalman filter
//! for `x_hat` on the full model.
//!
//! Everything that follows from the configuration (feedforward table, gain
//! table) is computed once in [`TwoDofController::new`]; a sample costs one
//! filter step and one matrix-vector product.

use nalgebra::{DMatrix, DVector};

use crate::model::{
    consistent_state, CableRobot, CableRobotParams, FixedTrolley, MinimalSway, StartPose,
    SynchronousCables, Variant,
};
use crate::observer::{CableRobotObserver, ObserverSettings, ObserverState};
use crate::sensors::SensorReadings;
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::{descriptor_lti, maggi_lti, maggi_ltv, GainTable};
use mbs_numerics::maggi;
use mbs_numerics::model::OutputModel;
use mbs_numerics::reference::RestToRest;

/// Which feedback the controller applies (`controller` of the FMU).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Feedforward `u_d` alone.
    FeedforwardOnly,
    /// LQR on the Maggi/QR projection at the final reference point.
    MaggiLti,
    /// LQR on the Maggi/QR projection along the reference (differential Riccati).
    MaggiLtv,
    /// Descriptor LQR after Bender and Laub (1987) at the final reference point.
    Descriptor,
    /// LQR on the minimal-coordinate ODE model (synchronous cables only).
    OdeMinimal,
}

impl Mode {
    pub fn from_index(i: i32) -> Option<Mode> {
        Some(match i {
            0 => Mode::FeedforwardOnly,
            1 => Mode::MaggiLti,
            2 => Mode::MaggiLtv,
            3 => Mode::Descriptor,
            4 => Mode::OdeMinimal,
            _ => return None,
        })
    }
    pub fn index(self) -> i32 {
        match self {
            Mode::FeedforwardOnly => 0,
            Mode::MaggiLti => 1,
            Mode::MaggiLtv => 2,
            Mode::Descriptor => 3,
            Mode::OdeMinimal => 4,
        }
    }
}

/// The reference of the platform output `[x_p, z_p, delta_p]`: the
/// degree-9 rest-to-rest law, or constant at the end values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceSpec {
    pub z_start: [f64; 3],
    pub z_end: [f64; 3],
    pub t_start: f64,
    pub duration: f64,
}

/// Everything the controller is built from.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerConfig {
    pub mode: Mode,
    /// `Full`, `FixedTrolley` or `Synchronous`.
    pub variant: Variant,
    /// The controller's internal model.
    pub params: CableRobotParams,
    /// Sample time (s).
    pub ts: f64,
    /// Start of the experiment (s); samples at `k ts` from here on.
    pub t0: f64,
    /// Activation time (s).
    pub t_on: f64,
    pub reference: ReferenceSpec,
    /// Latch the estimated position at `t_on` as a constant reference.
    pub hold_at_on: bool,
    /// Diagonal of `Q_LQR` (the first `2 len(y)` entries are used).
    pub q: [f64; 12],
    /// Diagonal of `R_LQR` (the first `len(u)` entries are used).
    pub r: [f64; 3],
    /// End of the LTV design horizon (s); the gain is held after it.
    pub ltv_horizon: f64,
    pub observer: ObserverSettings,
    /// The observer's initial estimate.
    pub start: StartPose,
}

/// A configuration that cannot work: the parameter and the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    pub name: String,
    pub reason: String,
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter '{}': {}", self.name, self.reason)
    }
}

impl std::error::Error for ConfigError {}

fn err(name: impl Into<String>, reason: impl Into<String>) -> ConfigError {
    ConfigError {
        name: name.into(),
        reason: reason.into(),
    }
}

/// Feedforward on the sample grid, in the design variant's coordinates.
#[derive(Clone, Debug, PartialEq)]
struct Feedforward {
    t0: f64,
    dt: f64,
    /// `(y_d, y'_d, u_d)` per sample; held after the last one.
    samples: Vec<(DVector<f64>, DVector<f64>, DVector<f64>)>,
}

impl Feedforward {
    fn constant(y: DVector<f64>, u: DVector<f64>) -> Self {
        let n = y.len();
        Self {
            t0: 0.0,
            dt: 1.0,
            samples: vec![(y, DVector::zeros(n), u)],
        }
    }
    fn at(&self, t: f64) -> &(DVector<f64>, DVector<f64>, DVector<f64>) {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.samples[i.min(self.samples.len() - 1)]
    }
}

/// The feedback gain on the feedback coordinates.
#[derive(Clone, Debug, PartialEq)]
enum Gain {
    None,
    Constant(DMatrix<f64>),
    Table(GainTable),
}

/// What the configuration determines.
#[derive(Clone, Debug, PartialEq)]
struct Design {
    ff: Feedforward,
    gain: Gain,
}

/// One sample's result.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ControllerOutputs {
    /// Command sent `[u_s, u_l1, u_l2]`.
    pub u: [f64; 3],
    /// Its feedforward part.
    pub u_ff: [f64; 3],
    /// Estimated `y`, `y'` of the full model.
    pub y_est: [f64; 6],
    pub yd_est: [f64; 6],
    pub tensions_est: [f64; 2],
    pub phi_est: f64,
    /// Desired `y`, `y'` of the full model.
    pub y_d: [f64; 6],
    pub yd_d: [f64; 6],
    /// The controller (not the manual input) set the command.
    pub active: bool,
}

/// The controller between samples.
#[derive(Clone, Debug)]
pub struct TwoDofController {
    config: ControllerConfig,
    design: Design,
    observer: CableRobotObserver,
    /// Samples taken so far.
    samples: u64,
    /// Outputs latched at `t_on` (when `hold_at_on`).
    latched: Option<Vec<f64>>,
    out: ControllerOutputs,
    /// Consecutive refused readings.
    rejected: u32,
    /// Why the last readings were refused (reported once).
    rejection: Option<String>,
}

/// Gate of the normalised innovation squared (8 readings): far beyond any
/// chi-square quantile, so only gross outliers are refused.
pub const NIS_GATE: f64 = 1.0e3;
/// Refusals in a row after which readings are taken regardless.
pub const MAX_REJECTED: u32 = 10;

fn diag(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_row_slice(v))
}

fn to_array<const N: usize>(v: &DVector<f64>) -> [f64; N] {
    let mut a = [0.0; N];
    a.copy_from_slice(v.as_slice());
    a
}

impl ControllerConfig {
    fn n_coords(&self) -> usize {
        match self.variant {
            Variant::Full => 6,
            Variant::FixedTrolley => 5,
            _ => 4,
        }
    }
    fn n_inputs(&self) -> usize {
        match self.variant {
            Variant::Full => 3,
            _ => 2,
        }
    }

    /// The prescribed outputs of the variant from `[x_p, z_p, delta_p]`.
    fn variant_outputs(&self, z: &[f64; 3]) -> DVector<f64> {
        match self.variant {
            Variant::Full => DVector::from_row_slice(z),
            Variant::FixedTrolley => DVector::from_vec(vec![z[1], z[2]]),
            _ => DVector::from_vec(vec![z[0], z[1]]),
        }
    }

    /// A starting guess of the variant's coordinates hanging at `z`.
    fn guess(&self, z: &[f64; 3]) -> DVector<f64> {
        let l = z[1] - self.params.h;
        match self.variant {
            Variant::Full => DVector::from_vec(vec![z[0], l, l, z[0], z[1], z[2]]),
            Variant::FixedTrolley => DVector::from_vec(vec![l, l, self.start.s, z[1], z[2]]),
            _ => DVector::from_vec(vec![z[0], l, z[0], z[1]]),
        }
    }

    fn check(&self) -> Result<(), ConfigError> {
        self.params.validate().map_err(|e| err(e.name, e.reason))?;
        if !(self.ts.is_finite() && self.ts > 0.0) {
            return Err(err("Ts", format!("must be positive, got {}", self.ts)));
        }
        for (name, v) in [
            ("t_on", self.t_on),
            ("t_ref_start", self.reference.t_start),
            ("ltv_horizon", self.ltv_horizon),
        ] {
            if !v.is_finite() {
                return Err(err(name, format!("must be finite, got {v}")));
            }
        }
        if !(self.reference.duration.is_finite() && self.reference.duration >= 0.0) {
            return Err(err(
                "t_ref_duration",
                format!("must be >= 0, got {}", self.reference.duration),
            ));
        }
        let names = ["x_p_d", "z_p_d", "delta_p_d"];
        for i in 0..3 {
            for (which, z) in [
                ("start", &self.reference.z_start),
                ("end", &self.reference.z_end),
            ] {
                if !z[i].is_finite() {
                    return Err(err(format!("{}_{which}", names[i]), "must be finite"));
                }
            }
        }
        if self.mode == Mode::OdeMinimal && self.variant != Variant::Synchronous {
            return Err(err(
                "controller",
                "4 (ODE LQR in minimal coordinates) needs model_variant = 2 (synchronous cables)",
            ));
        }
        if !matches!(
            self.variant,
            Variant::Full | Variant::FixedTrolley | Variant::Synchronous
        ) {
            return Err(err("model_variant", "must be 0, 1 or 2"));
        }
        let nq = if self.mode == Mode::OdeMinimal {
            6
        } else {
            2 * self.n_coords()
        };
        for (i, &q) in self.q.iter().enumerate().take(nq) {
            if !(q.is_finite() && q >= 0.0) {
                return Err(err(
                    format!("Q_LQR[{}]", i + 1),
                    format!("weights must be finite and >= 0, got {q}"),
                ));
            }
        }
        for (i, &r) in self.r.iter().enumerate().take(self.n_inputs()) {
            if !(r.is_finite() && r > 0.0) {
                return Err(err(
                    format!("R_LQR[{}]", i + 1),
                    format!("input weights must be positive, got {r}"),
                ));
            }
        }
        self.observer.validate().map_err(|e| match e {
            mbs_numerics::ukf::UkfError::InvalidSetting { name, reason } => {
                let name = match name {
                    "alpha" | "beta" | "kappa" | "substeps" => format!("ukf_{name}"),
                    other => other.to_string(),
                };
                err(name, reason)
            }
            other => err("observer", other.to_string()),
        })?;
        Ok(())
    }
}

/// `[s, l, phi]`, rates, of the synchronous variant's `[s, l, x_p, z_p]`.
fn synchronous_to_minimal(
    p: &CableRobotParams,
    y: &DVector<f64>,
    yd: &DVector<f64>,
) -> (DVector<f64>, DVector<f64>) {
    let (dx, dz) = (y[2] - y[0], y[3] - p.h);
    let (vx, vz) = (yd[2] - yd[0], yd[3]);
    let phi = dx.atan2(dz);
    let phid = (vx * dz - dx * vz) / (dx * dx + dz * dz);
    (
        DVector::from_vec(vec![y[0], y[1], phi]),
        DVector::from_vec(vec![yd[0], yd[1], phid]),
    )
}

/// Feedforward and gain for one variant model.
fn design_for<M: OutputModel>(
    cfg: &ControllerConfig,
    model: &M,
    reference: Option<&[f64; 3]>,
) -> Result<Design, ConfigError> {
    let ny = model.n_coords();
    let nu = model.n_inputs();
    let q = diag(&cfg.q[..2 * ny]);
    let r = diag(&cfg.r[..nu]);
    let reach = |z: &[f64; 3], which: &str| {
        let name = format!("x_p_d_{which}, z_p_d_{which}, delta_p_d_{which}");
        let eq =
            static_equilibrium(model, &cfg.variant_outputs(z), &cfg.guess(z)).map_err(|e| {
                err(
                    name.clone(),
                    format!("the model variant cannot hold this reference: {e}"),
                )
            })?;
        // Cables only pull: an equilibrium with a pushing cable is no pose.
        if let Some(t) = eq.lambda.iter().find(|t| !(**t > 0.0)) {
            return Err(err(
                name,
                format!(
                    "the reference would need a cable tension of {t:.3} N; cables can only pull"
                ),
            ));
        }
        Ok(eq)
    };
    let spec = &cfg.reference;
    let (z_end, moving) = match reference {
        Some(z) => (z, false),
        None => (&spec.z_end, spec.duration > 0.0),
    };
    let end = reach(z_end, "end")?;
    let ff = if moving {
        reach(&spec.z_start, "start")?;
        let law = RestToRest::new(
            cfg.variant_outputs(&spec.z_start),
            cfg.variant_outputs(&spec.z_end),
            spec.t_start,
            spec.duration,
        );
        let t_end = (spec.t_start + spec.duration).max(cfg.t0) + cfg.ts;
        let settings = InverseSettings {
            dt: cfg.ts,
            ..InverseSettings::default()
        };
        let table = solve_inverse(
            model,
            &law,
            &cfg.guess(&spec.z_start),
            cfg.t0,
            t_end,
            &settings,
        )
        .map_err(|e| err("t_ref_duration", format!("the inverse model failed: {e}")))?;
        Feedforward {
            t0: table.t0,
            dt: table.dt,
            samples: (0..table.len())
                .map(|k| (table.y[k].clone(), table.yd[k].clone(), table.u[k].clone()))
                .collect(),
        }
    } else {
        Feedforward::constant(end.y.clone(), end.u.clone())
    };
    let rest = DVector::zeros(ny);
    let riccati = |e: mbs_numerics::lqr::LqrError| {
        err(
            "Q_LQR",
            format!("with these weights (Q_LQR, R_LQR) the Riccati equation has no stabilising solution: {e}"),
        )
    };
    let gain = match cfg.mode {
        Mode::FeedforwardOnly => Gain::None,
        Mode::MaggiLti => {
            Gain::Constant(maggi_lti(model, &end.y, &rest, &end.u, &q, &r).map_err(riccati)?)
        }
        Mode::Descriptor => Gain::Constant(
            descriptor_lti(model, &end.y, &rest, &rest, &end.lambda, &end.u, &q, &r)
                .map_err(riccati)?,
        ),
        Mode::MaggiLtv => {
            if moving {
                let horizon = cfg.ltv_horizon.max(spec.t_start + spec.duration + cfg.ts);
                let n = ((horizon - ff.t0) / cfg.ts).round().max(1.0) as usize + 1;
                let traj: Vec<_> = (0..n)
                    .map(|k| ff.at(ff.t0 + k as f64 * cfg.ts).clone())
                    .collect();
                Gain::Table(maggi_ltv(model, &traj, ff.t0, cfg.ts, &q, &r).map_err(riccati)?)
            } else {
                // Along a constant reference the LTV design is the LTI one.
                Gain::Constant(maggi_lti(model, &end.y, &rest, &end.u, &q, &r).map_err(riccati)?)
            }
        }
        Mode::OdeMinimal => {
            let min = MinimalSway::new(cfg.params);
            let (qm, _) = synchronous_to_minimal(&cfg.params, &end.y, &rest);
            let z = DVector::from_vec(vec![z_end[0], z_end[1]]);
            let eq = static_equilibrium(&min, &z, &qm).map_err(|e| {
                err(
                    "x_p_d_end, z_p_d_end",
                    format!("the minimal model cannot hold this reference: {e}"),
                )
            })?;
            let q6 = diag(&cfg.q[..6]);
            Gain::Constant(
                maggi_lti(&min, &eq.y, &DVector::zeros(3), &eq.u, &q6, &r).map_err(riccati)?,
            )
        }
    };
    Ok(Design { ff, gain })
}

fn design(cfg: &ControllerConfig, reference: Option<&[f64; 3]>) -> Result<Design, ConfigError> {
    let p = cfg.params;
    match cfg.variant {
        Variant::Full => design_for(cfg, &CableRobot::new(p), reference),
        Variant::FixedTrolley => design_for(cfg, &FixedTrolley::new(p, cfg.start.s), reference),
        _ => design_for(cfg, &SynchronousCables::new(p), reference),
    }
}

impl TwoDofController {
    /// Check the configuration and compute the feedforward and gain tables.
    pub fn new(config: ControllerConfig) -> Result<Self, ConfigError> {
        config.check()?;
        let design = design(&config, None)?;
        Self::with_design(config, design)
    }

    fn with_design(config: ControllerConfig, design: Design) -> Result<Self, ConfigError> {
        let model = CableRobot::new(config.params);
        let (y0, yd0) = consistent_state(&model, &config.start)
            .map_err(|e| err("s_start, x_p_start, z_p_start, delta_p_start", e))?;
        let observer = CableRobotObserver::new(model, &y0, &yd0, config.observer)
            .map_err(|e| err("observer", e.to_string()))?;
        let mut c = Self {
            config,
            design,
            observer,
            samples: 0,
            latched: None,
            out: ControllerOutputs::default(),
            rejected: 0,
            rejection: None,
        };
        c.refresh_outputs(c.config.t0);
        Ok(c)
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    pub fn outputs(&self) -> &ControllerOutputs {
        &self.out
    }

    /// Samples taken so far.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Time of the next sample.
    pub fn next_sample_time(&self) -> f64 {
        self.config.t0 + self.samples as f64 * self.config.ts
    }

    /// The desired state of the full model and the feedforward at `t`.
    fn desired_full(&self, t: f64) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
        let (y, yd, u) = self.design.ff.at(t);
        let v = self.config.variant;
        let full = |x: &DVector<f64>, s: f64| -> DVector<f64> {
            match v {
                Variant::Full => x.clone(),
                Variant::FixedTrolley => FixedTrolley::embed(x, s),
                _ => DVector::from_vec(vec![x[0], x[1], x[1], x[2], x[3], 0.0]),
            }
        };
        (
            full(y, self.config.start.s),
            full(yd, 0.0),
            v.expand_input(u),
        )
    }

    fn refresh_outputs(&mut self, t: f64) {
        let (y, yd) = self.observer.estimate();
        let (y_d, yd_d, u_ff) = self.desired_full(t);
        self.out.y_est = to_array(&y);
        self.out.yd_est = to_array(&yd);
        self.out.tensions_est = self.observer.tensions();
        self.out.phi_est = self.observer.sway();
        self.out.y_d = to_array(&y_d);
        self.out.yd_d = to_array(&yd_d);
        self.out.u_ff = to_array(&u_ff);
    }

    /// Latch the estimated trolley position and cable length: the platform
    /// hanging at rest below them becomes the constant reference.
    fn latch(&mut self) -> Result<(), ConfigError> {
        let (y, _) = self.observer.estimate();
        let l = 0.5 * (y[1] + y[2]);
        let z = [y[0], l + self.config.params.h, 0.0];
        self.design = design(&self.config, Some(&z))?;
        self.latched = Some(z.to_vec());
        Ok(())
    }

    /// One sample at `t`: filter the readings, then compute the command
    /// that holds until the next sample. `None`: no new readings and no new
    /// command (the master exchanges values less often than `Ts`); the
    /// filter only predicts with the command held, so a held reading is not
    /// counted twice.
    pub fn sample(
        &mut self,
        t: f64,
        z: Option<&SensorReadings>,
        enable: bool,
        manual: [f64; 3],
    ) -> Result<(), String> {
        let applied = DVector::from_row_slice(&self.out.u);
        let at = |e: mbs_numerics::ukf::UkfError| format!("observer at t = {t} s: {e}");
        if self.samples > 0 {
            self.observer.predict(&applied).map_err(at)?;
        }
        let Some(z) = z else {
            // The outputs stay those of the sample that set the command.
            self.samples += 1;
            return Ok(());
        };
        self.correct(t, &applied, z).map_err(at)?;
        self.samples += 1;
        let active = enable && t >= self.config.t_on - 1e-9 * self.config.ts;
        if active && self.config.hold_at_on && self.latched.is_none() {
            self.latch()
                .map_err(|e| format!("latching the reference at t = {t} s: {e}"))?;
        }
        self.refresh_outputs(t);
        self.out.active = active;
        self.out.u = if active {
            to_array(&self.command(t))
        } else {
            manual
        };
        Ok(())
    }

    /// The filter's correction, refusing gross outliers: readings whose
    /// normalised innovation squared exceeds [`NIS_GATE`] (a sensor that is
    /// not connected yet reads 0, which would throw the estimate off the
    /// robot). After [`MAX_REJECTED`] refusals in a row the readings are
    /// taken, so a real change of the plant is followed.
    fn correct(
        &mut self,
        t: f64,
        u: &DVector<f64>,
        z: &SensorReadings,
    ) -> Result<(), mbs_numerics::ukf::UkfError> {
        let before = self.observer.save_state();
        self.observer.update(u, z)?;
        let nis = self
            .observer
            .last_innovation()
            .map(|i| i.nis())
            .unwrap_or(0.0);
        if !(nis <= NIS_GATE) && self.rejected < MAX_REJECTED {
            self.observer.restore_state(&before)?;
            self.rejected += 1;
            self.rejection = Some(format!(
                "sensor readings at t = {t} s refused as implausible (normalised innovation {nis:.3e} > {NIS_GATE:e}); the estimate is predicted instead"
            ));
        } else {
            self.rejected = 0;
        }
        Ok(())
    }

    /// The reason the last readings were refused, once.
    pub fn take_rejection(&mut self) -> Option<String> {
        self.rejection.take()
    }

    /// `u = u_d - K (x_hat - x_d)` on the design's coordinates.
    fn command(&self, t: f64) -> DVector<f64> {
        let cfg = &self.config;
        let (y_d, yd_d, u_d) = self.design.ff.at(t);
        let k = match &self.design.gain {
            Gain::None => return cfg.variant.expand_input(u_d),
            Gain::Constant(k) => k,
            Gain::Table(tab) => tab.at(t),
        };
        let (y, yd) = self.observer.estimate();
        let (x, x_d) = if cfg.mode == Mode::OdeMinimal {
            let (q, qd) = Variant::Minimal.project(&cfg.params, &y, &yd);
            let (qd_, qdd_) = synchronous_to_minimal(&cfg.params, y_d, yd_d);
            (maggi::join(&q, &qd), maggi::join(&qd_, &qdd_))
        } else {
            let (yv, ydv) = cfg.variant.project(&cfg.params, &y, &yd);
            (maggi::join(&yv, &ydv), maggi::join(y_d, yd_d))
        };
        cfg.variant.expand_input(&(u_d - k * (x - x_d)))
    }

    /// The state that evolves between samples, as plain numbers
    /// (the tables follow from the configuration).
    pub fn save_state(&self) -> Vec<f64> {
        let mut v = self.observer.save_state().to_vec();
        v.push(self.samples as f64);
        v.extend_from_slice(&self.out.u);
        v.push(if self.out.active { 1.0 } else { 0.0 });
        v.push(self.rejected as f64);
        match &self.latched {
            Some(z) => {
                v.push(1.0);
                v.extend_from_slice(z);
            }
            None => v.extend_from_slice(&[0.0, 0.0, 0.0, 0.0]),
        }
        v
    }

    /// Restore what [`TwoDofController::save_state`] wrote.
    pub fn restore_state(&mut self, v: &[f64]) -> Result<(), String> {
        let n = ObserverState::LEN;
        if v.len() != n + 10 {
            return Err(format!(
                "controller state has {} numbers, expected {}",
                v.len(),
                n + 10
            ));
        }
        let obs = ObserverState::from_slice(&v[..n]).map_err(|e| e.to_string())?;
        let samples = v[n];
        if !(samples >= 0.0 && samples.fract() == 0.0) {
            return Err(format!("sample counter {samples} is not a count"));
        }
        let rejected = v[n + 5];
        if !(rejected >= 0.0 && rejected.fract() == 0.0 && rejected <= MAX_REJECTED as f64) {
            return Err(format!("refusal counter {rejected} is out of range"));
        }
        let latched = if v[n + 6] == 1.0 {
            Some([v[n + 7], v[n + 8], v[n + 9]])
        } else {
            None
        };
        match (&latched, &self.latched) {
            (Some(z), Some(old)) if old.as_slice() == z.as_slice() => {}
            (Some(z), _) => {
                self.design = design(&self.config, Some(z)).map_err(|e| e.to_string())?;
            }
            (None, Some(_)) => {
                self.design = design(&self.config, None).map_err(|e| e.to_string())?;
            }
            (None, None) => {}
        }
        self.latched = latched.map(|z| z.to_vec());
        self.observer
            .restore_state(&obs)
            .map_err(|e| e.to_string())?;
        self.samples = samples as u64;
        self.out.u = [v[n + 1], v[n + 2], v[n + 3]];
        self.out.active = v[n + 4] == 1.0;
        self.rejected = rejected as u32;
        self.rejection = None;
        let t = if self.samples == 0 {
            self.config.t0
        } else {
            self.next_sample_time() - self.config.ts
        };
        self.refresh_outputs(t);
        Ok(())
    }
}

impl ControllerConfig {
    /// Length of [`ControllerConfig::to_vec`].
    pub const LEN: usize = 64;

    /// All numbers of the configuration, for saving a controller's state.
    pub fn to_vec(&self) -> Vec<f64> {
        let p = &self.params;
        let o = &self.observer;
        let s = &self.start;
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        let variant = match self.variant {
            Variant::Full => 0.0,
            Variant::FixedTrolley => 1.0,
            Variant::Synchronous => 2.0,
            Variant::Minimal => 3.0,
        };
        let mut v = vec![self.mode.index() as f64, variant];
        v.extend_from_slice(&[
            p.m_p, p.i_p, p.m_s, p.m_w, p.k_s, p.k_w, p.a, p.b, p.h, p.g, p.d_x, p.d_z, p.d_delta,
        ]);
        v.extend_from_slice(&[self.ts, self.t0, self.t_on]);
        v.extend_from_slice(&self.reference.z_start);
        v.extend_from_slice(&self.reference.z_end);
        v.extend_from_slice(&[
            self.reference.t_start,
            self.reference.duration,
            b(self.hold_at_on),
        ]);
        v.extend_from_slice(&self.q);
        v.extend_from_slice(&self.r);
        v.push(self.ltv_horizon);
        v.extend_from_slice(&[
            o.ts,
            o.substeps as f64,
            o.alpha,
            o.beta,
            o.kappa,
            o.process_noise,
            o.sigmas.encoder,
            o.sigmas.force,
            o.sigmas.acc,
            o.sigmas.gyro,
            b(o.use_force_sensors),
            o.init_sigma_position,
            o.init_sigma_velocity,
        ]);
        v.extend_from_slice(&[
            s.s, s.x_p, s.z_p, s.delta_p, s.v_s, s.v_x_p, s.v_z_p, s.omega_p,
        ]);
        debug_assert_eq!(v.len(), Self::LEN);
        v
    }

    /// Inverse of [`ControllerConfig::to_vec`].
    pub fn from_slice(v: &[f64]) -> Result<Self, String> {
        if v.len() != Self::LEN {
            return Err(format!(
                "controller configuration has {} numbers, expected {}",
                v.len(),
                Self::LEN
            ));
        }
        let int = |x: f64| -> Result<i32, String> {
            if x.fract() == 0.0 && x.abs() < 1e9 {
                Ok(x as i32)
            } else {
                Err(format!("{x} is not an integer"))
            }
        };
        let mode = Mode::from_index(int(v[0])?).ok_or("unknown controller mode")?;
        let variant = match int(v[1])? {
            0 => Variant::Full,
            1 => Variant::FixedTrolley,
            2 => Variant::Synchronous,
            3 => Variant::Minimal,
            _ => return Err("unknown model variant".into()),
        };
        let p = &v[2..15];
        let params = CableRobotParams {
            m_p: p[0],
            i_p: p[1],
            m_s: p[2],
            m_w: p[3],
            k_s: p[4],
            k_w: p[5],
            a: p[6],
            b: p[7],
            h: p[8],
            g: p[9],
            d_x: p[10],
            d_z: p[11],
            d_delta: p[12],
        };
        let mut q = [0.0; 12];
        q.copy_from_slice(&v[27..39]);
        let mut r = [0.0; 3];
        r.copy_from_slice(&v[39..42]);
        let o = &v[43..56];
        let substeps = int(o[1])?;
        if substeps < 1 {
            return Err("observer substeps must be >= 1".into());
        }
        let s = &v[56..64];
        Ok(Self {
            mode,
            variant,
            params,
            ts: v[15],
            t0: v[16],
            t_on: v[17],
            reference: ReferenceSpec {
                z_start: [v[18], v[19], v[20]],
                z_end: [v[21], v[22], v[23]],
                t_start: v[24],
                duration: v[25],
            },
            hold_at_on: v[26] == 1.0,
            q,
            r,
            ltv_horizon: v[42],
            observer: ObserverSettings {
                ts: o[0],
                substeps: substeps as usize,
                alpha: o[2],
                beta: o[3],
                kappa: o[4],
                process_noise: o[5],
                sigmas: crate::sensors::SensorSigmas {
                    encoder: o[6],
                    force: o[7],
                    acc: o[8],
                    gyro: o[9],
                },
                use_force_sensors: o[10] == 1.0,
                init_sigma_position: o[11],
                init_sigma_velocity: o[12],
            },
            start: StartPose {
                s: s[0],
                x_p: s[1],
                z_p: s[2],
                delta_p: s[3],
                v_s: s[4],
                v_x_p: s[5],
                v_z_p: s[6],
                omega_p: s[7],
            },
        })
    }
}
