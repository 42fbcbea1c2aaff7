//! What the controller is built from, declared once as a parameter table
//! ([`mbs_numerics::params`]): every setting with its name, unit, default,
//! rule and description, in the order tools show them; and the rules
//! across settings that refuse a configuration that cannot work.

use std::f64::consts::PI;

use mbs_numerics::lqr::ModelSizes;
use mbs_numerics::params::{FieldId, FieldProblem, Fields, Rule};
use mbs_numerics::quantity::Quantity;
use mbs_numerics::ukf::SigmaParams;
use mbs_numerics::{choice, parameters};

use super::error::{ConfigError, Problem};
use crate::model::{
    CableRobot, CableRobotParams, FixedTrolley, MinimalSway, StartPose, SynchronousCables, Variant,
    HOME,
};
use crate::observer::ObserverSettings;
use crate::sensors::SensorSigmas;

choice! {
    /// Which feedback the controller applies.
    pub enum Mode as "Controller", "The feedback of the two-degree-of-freedom controller" {
        /// Feedforward `u_d` alone.
        FeedforwardOnly = "feedforward_only", "Servo-constraint feedforward u_d alone";
        /// LQR on the Maggi/QR projection at the final reference point.
        MaggiLti = "maggi_lti", "Feedforward plus LQR on the Maggi/QR projection, LTI at the final reference point";
        /// LQR on the Maggi/QR projection along the reference (differential Riccati).
        MaggiLtv = "maggi_ltv", "Feedforward plus LQR on the Maggi/QR projection, LTV along the reference (differential Riccati)";
        /// Descriptor LQR after Bender and Laub (1987) at the final reference point.
        Descriptor = "descriptor_lti", "Feedforward plus descriptor LQR (Bender and Laub 1987), LTI";
        /// LQR on the minimal-coordinate ODE model (synchronous cables only).
        OdeMinimal = "ode_minimal_lti", "Feedforward plus LQR on the minimal-coordinate ODE model (synchronous cables only), LTI";
        /// LQR on the Maggi/QR projection designed at every sample's desired
        /// state, the CARE warm-started from the previous sample's solution.
        MaggiOnline = "maggi_online", "Feedforward plus LQR on the Maggi/QR projection, designed online at every sample's desired state (CARE warm-started from the previous sample)";
    }
}

choice! {
    /// Where the reference comes from.
    pub enum ReferenceSource as "ReferenceSource", "Where the controller's reference comes from" {
        /// One move fixed by the parameters before initialisation.
        Parameters = "parameters", "One move from *_d_start to *_d_end, fixed by the parameters";
        /// Targets from the inputs at run time: each new one starts a move
        /// from the current desired output.
        Inputs = "inputs", "Targets from the inputs x_p_target, z_p_target, delta_p_target at run time; each new target starts a move of t_ref_duration from the current desired output";
    }
}

parameters! {
    /// The reference of the platform output `[x_p, z_p, delta_p]`: the
    /// degree-9 rest-to-rest law from the start pose to the end pose, or
    /// constant at the end pose.
    #[derive(Copy)]
    pub struct ReferenceSpec {
        x_p_start: "x_p_d_start", "m", Finite, HOME[0], "Reference start: platform x", range(-1e3, 1e3);
        z_p_start: "z_p_d_start", "m", Finite, HOME[1], "Reference start: platform z", range(-1e3, 1e3);
        delta_p_start: "delta_p_d_start", "rad", Finite, HOME[2], "Reference start: platform rotation", range(-PI, PI);
        x_p_end: "x_p_d_end", "m", Finite, HOME[0], "Reference end: platform x", range(-1e3, 1e3);
        z_p_end: "z_p_d_end", "m", Finite, HOME[1], "Reference end: platform z", range(-1e3, 1e3);
        delta_p_end: "delta_p_d_end", "rad", Finite, HOME[2], "Reference end: platform rotation", range(-PI, PI);
        t_start: "t_ref_start", "s", Finite, 0.0, "Start of the rest-to-rest motion", range(-1e4, 1e4);
        duration: "t_ref_duration", "s", NonNegative, 0.0, "Duration of the degree-9 rest-to-rest law; 0: constant reference at the end values", range(0.0, 1e4);
    }
}

impl ReferenceSpec {
    /// The fields of the start pose and of the end pose.
    pub const START: [FieldId; 3] = [Self::x_p_start, Self::z_p_start, Self::delta_p_start];
    pub const END: [FieldId; 3] = [Self::x_p_end, Self::z_p_end, Self::delta_p_end];

    /// A move from `start` to `end` over `duration` from `t_start`.
    pub fn new(start: [f64; 3], end: [f64; 3], t_start: f64, duration: f64) -> Self {
        let ([x_p_start, z_p_start, delta_p_start], [x_p_end, z_p_end, delta_p_end]) = (start, end);
        Self {
            x_p_start,
            z_p_start,
            delta_p_start,
            x_p_end,
            z_p_end,
            delta_p_end,
            t_start,
            duration,
        }
    }

    /// The start pose `[x_p, z_p, delta_p]`.
    pub fn start(&self) -> [f64; 3] {
        [self.x_p_start, self.z_p_start, self.delta_p_start]
    }

    /// The end pose `[x_p, z_p, delta_p]`.
    pub fn end(&self) -> [f64; 3] {
        [self.x_p_end, self.z_p_end, self.delta_p_end]
    }
}

/// The targets of the platform `[x_p, z_p, delta_p]` when the reference
/// comes from the inputs.
pub const TARGETS: [Quantity; 3] = [
    Quantity::new("x_p_target", "m", "platform x"),
    Quantity::new("z_p_target", "m", "platform z"),
    Quantity::new("delta_p_target", "rad", "platform rotation"),
];

parameters! {
    /// The largest commands the drives are sent (m/s): by default 2 m/s and
    /// 1 m/s, far above what the paper's experiments command.
    #[derive(Copy)]
    pub struct CommandLimits {
        /// Trolley.
        u_s_max: "u_s_max", "m/s", Positive, 2.0, "Largest trolley command; every command is clipped to it", range(1e-3, 100.0);
        /// Each winch.
        u_l_max: "u_l_max", "m/s", Positive, 1.0, "Largest winch command; every command is clipped to it", range(1e-3, 100.0);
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

/// The most samples (one per `Ts`) a table on the sample grid may hold:
/// the feedforward along the parameters' move (with the inverse model's
/// lead-in) and the LTV gains, made at initialisation or for a move at run
/// time. With the LTV gains (about 1 kB a sample with the Riccati solution)
/// this bounds the design's memory to some tens of MB and its time to a
/// fraction of a second; a configuration needing more is refused, and a
/// restored state is bounded by the same number.
pub const MAX_GRID_SAMPLES: usize = 20_000;

/// The longest table on the sample grid a configuration makes
/// ([`ControllerConfig::grid_samples`]).
#[derive(Clone, Debug, PartialEq)]
pub struct GridLength {
    /// Samples (`f64`: absurd spans stay comparable).
    pub samples: f64,
    /// The fields that make it that long.
    pub fields: Vec<FieldId>,
}

/// RK4's stability limit on the real axis (`rate * step`).
const RK4_STABLE: f64 = 2.78;

/// The smallest standard deviations the observer accepts for its sensors
/// (encoder, acc, gyro, force; `1e-4` of the defaults): below them the
/// filter's innovation covariance is numerically singular.
const SIGMA_FLOOR: [f64; 4] = [1e-8, 2e-6, 2e-7, 5e-5];

/// Scenario S3's state weights, the default.
pub const Q_DEFAULT: [f64; 12] = [
    1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
];

parameters! {
    /// Everything the controller is built from.
    pub struct ControllerConfig {
        /// Sample time (s).
        ts: "Ts", "s", Positive, 0.01, "Sample time; samples at t = k Ts", range(1e-4, 1.0);
        /// Activation time (s).
        t_on: "t_on", "s", Finite, 0.0, "The controller is active when enable is true and t >= t_on", range(-1e6, 1e6);
        /// The reference from the parameters; with the reference from the
        /// inputs, `reference.duration` is the duration of every move.
        reference: ReferenceSpec = group("");
        /// End of the LTV design horizon (s); the gain is held after it.
        ltv_horizon: "ltv_horizon", "s", Finite, 20.0, "controller = {controller:maggi_ltv}: the differential Riccati equation is solved backwards from here (at least the end of the motion); the gain is held after it", range(0.0, 1e4);
        /// Diagonal of the state weight (the first `2 len(y)` entries are used).
        q: [f64; 12] = reals("Q_LQR", "", Finite, Q_DEFAULT, "Diagonal state weight on [y, y'] of the chosen variant (the first 2 len(y) are used; controller {controller:ode_minimal_lti}: [s, l, phi, s', l', phi'])", range(0.0, 1e6));
        /// Diagonal of the input weight (the first `len(u)` entries are used).
        r: [f64; 3] = reals("R_LQR", "", Finite, [1.0; 3], "Diagonal input weight (the first len(u) are used)", range(1e-6, 1e6));
        /// Spectral density of the white acceleration noise of the observer (m^2/s^3).
        process_noise: "process_noise", "", NonNegative, 1e-3, "UKF process noise: spectral density of white acceleration noise per tangent coordinate (m2/s3)", range(1e-8, 100.0);
        /// Sigma-point spread.
        alpha: "ukf_alpha", "", Finite, SigmaParams::default().alpha, "Unscented transform: sigma-point spread alpha", range(1e-2, 2.0);
        /// Distribution parameter (2 for a Gaussian).
        beta: "ukf_beta", "", Finite, SigmaParams::default().beta, "Unscented transform: beta (2 for Gaussian)", range(0.0, 10.0);
        /// Secondary scaling.
        kappa: "ukf_kappa", "", Finite, SigmaParams::default().kappa, "Unscented transform: secondary scaling kappa", range(0.0, 10.0);
        /// Initial standard deviation of the tangent positions (m).
        init_sigma_position: "init_sigma_position", "m", Positive, 0.1, "Initial standard deviation of the estimate, tangent positions", range(1e-6, 10.0);
        /// Initial standard deviation of the tangent velocities (m/s).
        init_sigma_velocity: "init_sigma_velocity", "m/s", Positive, 0.1, "Initial standard deviation of the estimate, tangent velocities (the observer starts at rest)", range(1e-6, 10.0);
        limits: CommandLimits = group("");
        /// The observer's model of the sensors' noise.
        sigmas: SensorSigmas = group("measurement noise model of the observer");
        /// The controller's internal model.
        params: CableRobotParams = group("the controller's model");
        /// The observer's initial estimate when `init_from_readings` is
        /// false; the trolley position of the fixed-trolley design.
        start: StartPose = group("used only when init_from_readings is false");
        mode: Mode = choice("controller", Mode::MaggiLti, "The feedback: {controller:feedforward_only} feedforward only; {controller:maggi_lti} Maggi/QR LQR, LTI; {controller:maggi_ltv} Maggi/QR LQR, LTV; {controller:descriptor_lti} descriptor LQR (Bender and Laub), LTI; {controller:ode_minimal_lti} ODE LQR in minimal coordinates (synchronous cables only); {controller:maggi_online} Maggi/QR LQR designed online at every sample");
        /// The model the controller is designed on.
        variant: Variant = choice("model_variant", Variant::Full, "The design model: {model_variant:full} full; {model_variant:fixed_trolley} fixed trolley; {model_variant:synchronous_cables} synchronous cables");
        /// RK4 steps of the observer's prediction per sample.
        ukf_substeps: usize = integer("ukf_substeps", 1, "RK4 steps of the UKF prediction per sample", range(1, 100));
        /// Latch the estimated position at `t_on` as a constant reference.
        hold_at_on: bool = boolean("hold_at_on", false, "Latch the estimated position at t_on as a constant reference (platform at rest below the trolley)");
        /// The observer uses the cable force sensors.
        use_force_sensors: bool = boolean("use_force_sensors", true, "The observer uses the cable force measurements (algebraic variables)");
        /// Start the observer from the first plausible readings (otherwise
        /// at `start`).
        init_from_readings: bool = boolean("init_from_readings", true, "The observer starts from the state the first plausible readings imply (platform at rest below the measured cables); false: from the *_start parameters");
        reference_source: ReferenceSource = choice("reference_source", ReferenceSource::Parameters, "{reference_source:parameters} parameters: one move from *_d_start to *_d_end; {reference_source:inputs} inputs: the reference starts where the first estimate puts the platform, and each new target (x_p_target, z_p_target, delta_p_target) starts a move of t_ref_duration from the current desired output");
        /// Communication steps between the sample that sets a command and
        /// the plant applying it: 0 when the master passes the command on
        /// before the plant steps (Gauss-Seidel), 1 when it steps both with
        /// the values of the last exchange (Jacobi). The observer predicts
        /// with the command the plant applies.
        command_delay: u32 = integer("command_delay", 0, "Communication steps until a command reaches the plant, for the observer's prediction: 0 the master passes each command on before the plant steps (controller first, then plant: Gauss-Seidel; the project's own master); 1 it steps both with the values of the last exchange (Jacobi: SSP readers, libcosim, Ecos, OMSimulator, FMU containers in parallel mode)", range(0, 1));
        /// Start of the experiment (s); samples at `t0 + k ts`.
        t0: f64 = internal(0.0);
    }
}

impl ControllerConfig {
    /// The fields of the start pose `s, x_p, z_p, delta_p`.
    pub const START_POSE: [FieldId; 4] = [
        Self::start.then(StartPose::s),
        Self::start.then(StartPose::x_p),
        Self::start.then(StartPose::z_p),
        Self::start.then(StartPose::delta_p),
    ];

    /// Number of coordinates of the design variant.
    pub fn n_coords(&self) -> usize {
        match self.variant {
            Variant::Full => CableRobot::NY,
            Variant::FixedTrolley => FixedTrolley::NY,
            Variant::Synchronous => SynchronousCables::NY,
        }
    }

    /// Number of inputs of the design variant.
    pub fn n_inputs(&self) -> usize {
        match self.variant {
            Variant::Full => CableRobot::NU,
            Variant::FixedTrolley => FixedTrolley::NU,
            Variant::Synchronous => SynchronousCables::NU,
        }
    }

    /// The observer's settings.
    pub fn observer(&self) -> ObserverSettings {
        ObserverSettings {
            ts: self.ts,
            substeps: self.ukf_substeps,
            alpha: self.alpha,
            beta: self.beta,
            kappa: self.kappa,
            process_noise: self.process_noise,
            sigmas: self.sigmas,
            use_force_sensors: self.use_force_sensors,
            init_sigma_position: self.init_sigma_position,
            init_sigma_velocity: self.init_sigma_velocity,
        }
    }

    /// The longest table on the sample grid this configuration makes
    /// (one sample per `Ts`, the inverse model's lead-in included), in
    /// samples, and the fields that make it that long: what initialisation
    /// refuses beyond [`MAX_GRID_SAMPLES`] and what a restored state may
    /// hold at most. `f64`, so that absurd values stay comparable.
    pub fn grid_samples(&self) -> GridLength {
        let (ts, t0, spec) = (self.ts, self.t0, &self.reference);
        let t_start = Self::reference.then(ReferenceSpec::t_start);
        let duration = Self::reference.then(ReferenceSpec::duration);
        let t_end = spec.t_start + spec.duration;
        let mut longest = GridLength {
            samples: 0.0,
            fields: vec![duration],
        };
        let mut consider = |span: f64, fields: Vec<FieldId>| {
            let samples = (span / ts).ceil() + 1.0;
            if !(samples <= longest.samples) {
                longest = GridLength { samples, fields };
            }
        };
        let moving = spec.duration > 0.0;
        let from_parameters = self.reference_source == ReferenceSource::Parameters;
        // The march of the inverse model: for the parameters' move from its
        // start (a lead-in when that is before t0) or t0 to a sample past
        // its end; for a target from the inputs, one move.
        let march = if from_parameters {
            let fields = match () {
                _ if t_end < t0 => vec![t_start],
                _ if spec.t_start > t0 => vec![t_start, duration],
                _ => vec![duration],
            };
            (t_end.max(t0) + ts - spec.t_start.min(t0), fields)
        } else {
            (spec.duration + ts, vec![duration])
        };
        if moving {
            consider(march.0, march.1.clone());
        }
        // The LTV gains from the start of the table to the horizon or a
        // sample past the move's end; a move from the inputs may start at
        // any t >= t0.
        if self.mode == Mode::MaggiLtv && (moving || !from_parameters) {
            let horizon = self.ltv_horizon - t0;
            let reference_end = if from_parameters {
                t_end + ts - t0
            } else {
                spec.duration + ts
            };
            if horizon >= reference_end {
                consider(horizon, vec![Self::ltv_horizon]);
            } else {
                consider(reference_end, march.1);
            }
        }
        longest
    }

    /// Refuse what cannot work, naming the fields: first each field by its
    /// declaration, then the model, then the rules across fields.
    pub fn check(&self) -> Result<(), ConfigError> {
        self.validate()?;
        let refuse = |field, problem| Err(ConfigError::new([field], problem));
        let model = |fields: [FieldId; 2]| fields.map(|f| Self::params.then(f));
        self.params
            .check_rates()
            .map_err(|(fields, why)| ConfigError::new(model(fields), Problem::Model(why)))?;
        // The observer's RK4 prediction is stable for rate * step < 2.78:
        // the substeps, or the model's gain and mass that set the rate.
        let (fields, rate) = self.params.stiffest_rate();
        let rk4_step = self.ts / self.ukf_substeps as f64;
        if rate * rk4_step > RK4_STABLE {
            let needed = (rate * self.ts / RK4_STABLE).ceil();
            let [gain, mass] = model(fields);
            return Err(ConfigError::new(
                [Self::ukf_substeps, gain, mass],
                Problem::Prediction {
                    rate,
                    needed,
                    ts: self.ts,
                },
            ));
        }
        // The tables within their budget, which also bounds what a
        // restored state may hold.
        let GridLength { samples, fields } = self.grid_samples();
        if !(samples <= MAX_GRID_SAMPLES as f64) {
            let ts = self.ts;
            return Err(ConfigError::new(fields, Problem::Tables { samples, ts }));
        }
        if self.reference_source == ReferenceSource::Inputs {
            let duration = self.reference.duration;
            if !(duration > 0.0) {
                return refuse(
                    Self::reference.then(ReferenceSpec::duration),
                    Problem::MoveNeedsDuration { duration },
                );
            }
            if self.hold_at_on {
                return refuse(Self::hold_at_on, Problem::LatchWithTargets);
            }
        }
        if self.mode == Mode::OdeMinimal && self.variant != Variant::Synchronous {
            return refuse(
                Self::mode,
                Problem::ModeNeedsVariant {
                    mode: self.mode,
                    variant: Variant::Synchronous,
                },
            );
        }
        let nq = if self.mode == Mode::OdeMinimal {
            MinimalSway::NX
        } else {
            2 * self.n_coords()
        };
        if let Some((i, &q)) = self
            .q
            .iter()
            .enumerate()
            .take(nq)
            .find(|(_, q)| !(**q >= 0.0))
        {
            return refuse(Self::q.at(i), Problem::StateWeight(q));
        }
        let nu = self.n_inputs();
        if let Some((i, &r)) = self
            .r
            .iter()
            .enumerate()
            .take(nu)
            .find(|(_, r)| !(**r > 0.0))
        {
            return refuse(Self::r.at(i), Problem::InputWeight(r));
        }
        // The observer divides by the noise of every sensor it uses.
        let s = &self.sigmas;
        let used = [
            (SensorSigmas::encoder, s.encoder, true),
            (SensorSigmas::acc, s.acc, true),
            (SensorSigmas::gyro, s.gyro, true),
            (SensorSigmas::force, s.force, self.use_force_sensors),
        ];
        for ((field, value, in_use), floor) in used.into_iter().zip(SIGMA_FLOOR) {
            if in_use && !Rule::Positive.admits(value) {
                let rule = Rule::Positive;
                return refuse(
                    Self::sigmas.then(field),
                    Problem::Field(FieldProblem::Rule { rule, value }),
                );
            }
            if in_use && value < floor {
                return refuse(
                    Self::sigmas.then(field),
                    Problem::SensorFloor { floor, value },
                );
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type C = ControllerConfig;
    const T_START: FieldId = C::reference.then(ReferenceSpec::t_start);
    const DURATION: FieldId = C::reference.then(ReferenceSpec::duration);

    fn moving(t_start: f64, duration: f64) -> ControllerConfig {
        let mut c = C::default();
        (c.reference.t_start, c.reference.duration) = (t_start, duration);
        c
    }

    #[test]
    fn a_constant_reference_makes_no_table() {
        assert_eq!(C::default().grid_samples().samples, 0.0);
    }

    #[test]
    fn the_march_of_the_move_names_what_makes_it_long() {
        // From t0 to a sample past the end: 10 s + Ts at Ts = 10 ms.
        let g = moving(0.0, 10.0).grid_samples();
        assert_eq!((g.samples, g.fields), (1002.0, vec![DURATION]));
        // A later start lengthens it.
        let g = moving(5.0, 10.0).grid_samples();
        assert_eq!((g.samples, g.fields), (1502.0, vec![T_START, DURATION]));
        // A move that started before t0 is marched from its start (the
        // lead-in): its duration alone sets the length ...
        let g = moving(-5.0, 10.0).grid_samples();
        assert_eq!((g.samples, g.fields), (1002.0, vec![DURATION]));
        // ... and one that ended before t0 its start alone.
        let g = moving(-50.0, 10.0).grid_samples();
        assert_eq!((g.samples, g.fields), (5002.0, vec![T_START]));
    }

    #[test]
    fn the_ltv_horizon_names_itself_when_it_is_the_longest() {
        let mut c = moving(0.0, 10.0);
        c.mode = Mode::MaggiLtv;
        c.ltv_horizon = 150.0;
        let g = c.grid_samples();
        assert_eq!((g.samples, g.fields), (15001.0, vec![C::ltv_horizon]));
        c.ltv_horizon = 1.0;
        assert_eq!(c.grid_samples().fields, vec![DURATION]);
        // From the inputs a move may start at any time: one move's length.
        c.reference_source = ReferenceSource::Inputs;
        let g = c.grid_samples();
        assert_eq!((g.samples, g.fields), (1002.0, vec![DURATION]));
    }

    #[test]
    fn initialisation_refuses_what_the_table_length_names() {
        let c = moving(50.0, 200.0);
        let g = c.grid_samples();
        assert!(g.samples > MAX_GRID_SAMPLES as f64);
        let e = c.check().unwrap_err();
        assert_eq!(e.name, "t_ref_start, t_ref_duration");
        assert_eq!(
            e.problem,
            Problem::Tables {
                samples: g.samples,
                ts: c.ts
            }
        );
        assert!(e.to_string().contains("25002 samples"), "{e}");
        assert!(moving(0.0, 150.0).check().is_ok());
    }

    #[test]
    fn a_stiff_drive_names_the_substeps_and_the_drive() {
        let mut c = C::default();
        c.params.m_s = 10.0;
        let e = c.check().unwrap_err();
        assert_eq!(e.name, "ukf_substeps, k_s, m_s", "{e}");
        c.ukf_substeps = 8;
        assert!(c.check().is_ok());
    }
}
