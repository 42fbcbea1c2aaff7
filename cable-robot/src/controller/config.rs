//! What the controller is built from, and the checks that refuse a
//! configuration that cannot work, naming the parameter.

use serde::{Deserialize, Serialize};

use mbs_numerics::params::Fields;

use crate::model::{CableRobotParams, StartPose, Variant};
use crate::observer::ObserverSettings;

/// Which feedback the controller applies (`controller` of the FMU).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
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
    /// LQR on the Maggi/QR projection designed at every sample's desired
    /// state, the CARE warm-started from the previous sample's solution.
    MaggiOnline,
}

impl Mode {
    /// Every mode with its index, name and description (the choices of the
    /// FMU's `controller` enumeration).
    pub const ALL: [(Mode, i32, &'static str, &'static str); 6] = [
        (Mode::FeedforwardOnly, 0, "feedforward_only", "Servo-constraint feedforward u_d alone"),
        (Mode::MaggiLti, 1, "maggi_lti", "Feedforward plus LQR on the Maggi/QR projection, LTI at the final reference point"),
        (Mode::MaggiLtv, 2, "maggi_ltv", "Feedforward plus LQR on the Maggi/QR projection, LTV along the reference (differential Riccati)"),
        (Mode::Descriptor, 3, "descriptor_lti", "Feedforward plus descriptor LQR (Bender and Laub 1987), LTI"),
        (Mode::OdeMinimal, 4, "ode_minimal_lti", "Feedforward plus LQR on the minimal-coordinate ODE model (synchronous cables only), LTI"),
        (Mode::MaggiOnline, 5, "maggi_online", "Feedforward plus LQR on the Maggi/QR projection, designed online at every sample's desired state (CARE warm-started from the previous sample)"),
    ];

    pub fn from_index(i: i32) -> Option<Mode> {
        Self::ALL.iter().find(|m| m.1 == i).map(|m| m.0)
    }
    pub fn index(self) -> i32 {
        Self::ALL
            .iter()
            .find(|m| m.0 == self)
            .map(|m| m.1)
            .expect("every mode is listed")
    }
}

impl Variant {
    /// The variants a controller is designed on, with index, name and
    /// description (the choices of the FMU's `model_variant` enumeration).
    pub const SELECTABLE: [(Variant, i32, &'static str, &'static str); 3] = [
        (
            Variant::Full,
            0,
            "full",
            "Full model y = [s, l1, l2, x_p, z_p, delta_p], inputs [u_s, u_l1, u_l2]",
        ),
        (
            Variant::FixedTrolley,
            1,
            "fixed_trolley",
            "Trolley held (u_s = 0): y = [l1, l2, x_p, z_p, delta_p], inputs [u_l1, u_l2]",
        ),
        (
            Variant::Synchronous,
            2,
            "synchronous_cables",
            "Both cables driven together: y = [s, l, x_p, z_p], inputs [u_s, u_l]",
        ),
    ];

    pub fn from_index(i: i32) -> Option<Variant> {
        Self::SELECTABLE.iter().find(|v| v.1 == i).map(|v| v.0)
    }
}

/// Where the reference comes from (`reference_source` of the FMU).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ReferenceSource {
    /// One move fixed by the parameters before initialisation.
    #[default]
    Parameters,
    /// Targets from the inputs at run time: each new one starts a move
    /// from the current desired output.
    Inputs,
}

impl ReferenceSource {
    /// Every source with its index, name and description (the choices of
    /// the FMU's `reference_source` enumeration).
    pub const ALL: [(ReferenceSource, i32, &'static str, &'static str); 2] = [
        (ReferenceSource::Parameters, 0, "parameters", "One move from *_d_start to *_d_end, fixed by the parameters"),
        (ReferenceSource::Inputs, 1, "inputs", "Targets from the inputs x_p_target, z_p_target, delta_p_target at run time; each new target starts a move of t_ref_duration from the current desired output"),
    ];

    pub fn from_index(i: i32) -> Option<ReferenceSource> {
        Self::ALL.iter().find(|m| m.1 == i).map(|m| m.0)
    }
}

/// The reference of the platform output `[x_p, z_p, delta_p]`: the
/// degree-9 rest-to-rest law, or constant at the end values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReferenceSpec {
    pub z_start: [f64; 3],
    pub z_end: [f64; 3],
    pub t_start: f64,
    pub duration: f64,
}

/// The largest commands the drives are sent (m/s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CommandLimits {
    /// Trolley.
    pub u_s_max: f64,
    /// Each winch.
    pub u_l_max: f64,
}

impl Default for CommandLimits {
    /// 2 m/s and 1 m/s: far above what the paper's experiments command.
    fn default() -> Self {
        Self {
            u_s_max: 2.0,
            u_l_max: 1.0,
        }
    }
}

impl CommandLimits {
    /// `u` clipped to the limits, and whether any component was.
    pub fn clip(&self, u: [f64; 3]) -> ([f64; 3], bool) {
        let max = [self.u_s_max, self.u_l_max, self.u_l_max];
        let mut out = u;
        let mut clipped = false;
        for (o, m) in out.iter_mut().zip(max) {
            let c = o.clamp(-m, m);
            clipped |= c != *o;
            *o = c;
        }
        (out, clipped)
    }
}

/// Everything the controller is built from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
    /// Parameters (`reference`) or targets from the inputs (then
    /// `reference.duration` is the duration of each move).
    pub reference_source: ReferenceSource,
    /// Latch the estimated position at `t_on` as a constant reference.
    pub hold_at_on: bool,
    /// Diagonal of `Q_LQR` (the first `2 len(y)` entries are used).
    pub q: [f64; 12],
    /// Diagonal of `R_LQR` (the first `len(u)` entries are used).
    pub r: [f64; 3],
    /// End of the LTV design horizon (s); the gain is held after it.
    pub ltv_horizon: f64,
    pub observer: ObserverSettings,
    /// Start the observer from the first plausible readings (otherwise at
    /// `start`).
    pub init_from_readings: bool,
    /// The observer's initial estimate when `init_from_readings` is false;
    /// the trolley position of the fixed-trolley design.
    pub start: StartPose,
    pub limits: CommandLimits,
}

/// The most samples a table on the sample grid may hold: the feedforward
/// along the parameters' move (with the inverse model's lead-in) and the
/// LTV gains, made at initialisation or for a move at run time. 10^5
/// samples are 1000 s at `Ts` = 10 ms and take at most a few hundred MB
/// (the LTV design's tangent systems); a configuration needing more is
/// refused rather than exhausting the memory of the host.
pub const MAX_GRID_SAMPLES: usize = 100_000;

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

pub(crate) fn err(name: impl Into<String>, reason: impl Into<String>) -> ConfigError {
    ConfigError {
        name: name.into(),
        reason: reason.into(),
    }
}

impl ControllerConfig {
    /// Number of coordinates of the design variant.
    pub fn n_coords(&self) -> usize {
        match self.variant {
            Variant::Full => 6,
            Variant::FixedTrolley => 5,
            _ => 4,
        }
    }

    /// Number of inputs of the design variant.
    pub fn n_inputs(&self) -> usize {
        match self.variant {
            Variant::Full => 3,
            _ => 2,
        }
    }

    /// The longest table on the sample grid this configuration makes, in
    /// samples, and the parameter that makes it that long (for
    /// [`MAX_GRID_SAMPLES`]); `f64`, so that absurd values stay comparable.
    pub fn grid_samples(&self) -> (f64, &'static str) {
        let (ts, t0, spec) = (self.ts, self.t0, &self.reference);
        let tabulated = self.reference_source == ReferenceSource::Parameters && spec.duration > 0.0;
        let mut longest = (0.0, "t_ref_duration");
        let mut consider = |span: f64, name| {
            if !(span / ts <= longest.0) {
                longest = (span / ts, name);
            }
        };
        if tabulated {
            // The inverse model marches from the start of the move (or t0)
            // to a sample past its end.
            consider((t0 - spec.t_start).max(0.0), "t_ref_start");
            consider(
                (spec.t_start + spec.duration).max(t0) + ts - t0,
                "t_ref_duration",
            );
        }
        if self.mode == Mode::MaggiLtv {
            let span = match self.reference_source {
                ReferenceSource::Parameters if tabulated => {
                    self.ltv_horizon.max(spec.t_start + spec.duration + ts) - t0
                }
                ReferenceSource::Parameters => 0.0,
                // A move from the inputs at any t >= t0.
                ReferenceSource::Inputs => (self.ltv_horizon - t0).max(spec.duration + ts),
            };
            consider(span, "ltv_horizon");
        }
        (longest.0 + 2.0, longest.1)
    }

    /// Refuse what cannot work, naming the parameter.
    pub fn check(&self) -> Result<(), ConfigError> {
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
        let (samples, name) = self.grid_samples();
        if !(samples <= MAX_GRID_SAMPLES as f64) {
            return Err(err(
                name,
                format!(
                    "the reference needs a table of {samples:.3e} samples of Ts = {} s; at most {MAX_GRID_SAMPLES} are allowed (a longer Ts or a shorter reference)",
                    self.ts
                ),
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
        if self.reference_source == ReferenceSource::Inputs {
            if !(self.reference.duration > 0.0) {
                return Err(err(
                    "t_ref_duration",
                    format!(
                        "with reference_source = 1 (inputs) each new target starts a move of this duration; it must be > 0, got {}",
                        self.reference.duration
                    ),
                ));
            }
            if self.hold_at_on {
                return Err(err(
                    "hold_at_on",
                    "latches a constant reference at t_on; with reference_source = 1 (inputs) the reference comes from the targets: set hold_at_on = false",
                ));
            }
        }
        if self.mode == Mode::OdeMinimal && self.variant != Variant::Synchronous {
            return Err(err(
                "controller",
                "4 (ODE LQR in minimal coordinates) needs model_variant = 2 (synchronous cables)",
            ));
        }
        if !Variant::SELECTABLE.iter().any(|v| v.0 == self.variant) {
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
        for (name, v) in [
            ("u_s_max", self.limits.u_s_max),
            ("u_l_max", self.limits.u_l_max),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(
                    name,
                    format!("a command limit must be positive, got {v}"),
                ));
            }
        }
        self.start.validate().map_err(|e| err(e.name, e.reason))?;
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
