//! Why a configuration cannot work, and what the reference from the inputs
//! meets, as typed errors that name the configuration's fields by
//! [`FieldId`]; whoever shows them spells the fields ([`Explain`]).

use mbs_numerics::lqr::LqrError;
use mbs_numerics::params::{
    Choice, Explain, FieldError, FieldId, FieldProblem, Fields, Names, TableNames,
};
use mbs_numerics::ukf::UkfError;

use short_float::Short;

use super::config::{ControllerConfig, Mode, ReferenceSource, ReferenceSpec, MAX_GRID_SAMPLES};
use crate::model::Variant;

/// Why the platform cannot be held at a pose.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ReachError {
    #[error("a platform rotation of {} deg is outside the reachable range (|delta_p| < 90 deg; beyond it the platform would hang upside down)", Short(.0.to_degrees()))]
    Rotation(f64),
    #[error("the model variant cannot hold the platform at {}: {why}", short_pose(.pose))]
    NoEquilibrium { pose: [f64; 3], why: String },
    #[error("the platform at {} would need a cable length of {} m", short_pose(.pose), Short(*.length))]
    CableLength { pose: [f64; 3], length: f64 },
    #[error("holding the platform at {} needs a cable tension of {} N; cables can only pull", short_pose(.pose), Short(*.tension))]
    Pushing { pose: [f64; 3], tension: f64 },
    #[error("the minimal model cannot hold the platform at {}: {why}", short_pose(.pose))]
    Minimal { pose: [f64; 3], why: String },
}

/// `[x_p, z_p, delta_p]` in short form.
pub fn short_pose(z: &[f64; 3]) -> String {
    format!("[{}, {}, {}]", Short(z[0]), Short(z[1]), Short(z[2]))
}

/// How the controller's model fails at a pose.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelFault {
    /// No static equilibrium with the cables in tension.
    Hold(ReachError),
    /// The linearisation there cannot be stabilised.
    Stabilise(LqrError),
    /// Holding the platform there needs a command of a drive (0 trolley,
    /// 1 and 2 winches) beyond its limit.
    Drive {
        input: usize,
        command: f64,
        limit: f64,
    },
}

/// A check of the controller's own model that failed at a pose of the
/// design, made before the weights and the reference are used.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelCheck {
    pub fault: ModelFault,
    pub pose: [f64; 3],
    /// Which pose (`"reference's end pose"`).
    pub what: &'static str,
    /// The model is at fault (the paper's model passes at the pose),
    /// otherwise the pose.
    pub model_at_fault: bool,
}

impl ModelCheck {
    pub fn new(
        fault: ModelFault,
        pose: [f64; 3],
        what: &'static str,
        model_at_fault: bool,
    ) -> Self {
        Self {
            fault,
            pose,
            what,
            model_at_fault,
        }
    }
}

impl std::fmt::Display for ModelCheck {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (what, at) = (self.what, short_pose(&self.pose));
        let test = "the weight-independent test Q = I, R = I has no stabilising Riccati solution";
        match (&self.fault, self.model_at_fault) {
            (ModelFault::Hold(e), _) => write!(
                f,
                "the controller's model cannot hold the platform at the {what} with the cables in tension ({e}); with these parameters' defaults it can"
            ),
            (ModelFault::Drive { input, command, limit }, _) => write!(
                f,
                "holding the platform at the {what} {at} needs a {} command of {} m/s, beyond its limit of {} m/s (the drive's force k u cannot carry the load); with these parameters' defaults it is within",
                if *input == 0 { "trolley" } else { "winch" },
                Short(*command),
                Short(*limit)
            ),
            (ModelFault::Stabilise(e), true) => write!(
                f,
                "the controller's model cannot be stabilised at the {what} {at} ({test}: {e}); with these parameters' defaults it can"
            ),
            (ModelFault::Stabilise(e), false) => write!(
                f,
                "the controller's model cannot be stabilised at the {what} {at} ({test}: {e})"
            ),
        }
    }
}

/// What is wrong with a configuration.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// The field's declaration refuses its value.
    Field(FieldProblem),
    /// The reference from the inputs moves for a positive duration.
    MoveNeedsDuration { duration: f64 },
    /// A reference latched at activation while the reference comes from
    /// the inputs.
    LatchWithTargets,
    /// The mode works on one variant only.
    ModeNeedsVariant { mode: Mode, variant: Variant },
    /// A state weight in use is negative.
    StateWeight(f64),
    /// An input weight in use is not positive.
    InputWeight(f64),
    /// The platform cannot be held at the pose of the fields.
    Unreachable(ReachError),
    /// With these weights the Riccati equation has no stabilising solution.
    NoGain(LqrError),
    /// The inverse model cannot follow the reference.
    InverseModel(String),
    /// The start state of the fields is not a state of the robot.
    StartState(String),
    /// The observer cannot start.
    Observer(UkfError),
    /// The model of the field cannot work (why).
    Model(String),
    /// A check of the controller's model at a pose failed (boxed: it
    /// holds the solver's diagnosis).
    ModelCheck(Box<ModelCheck>),
    /// The observer's prediction is unstable at this rate (1/s); `needed`
    /// substeps would make it stable.
    Prediction { rate: f64, needed: f64, ts: f64 },
    /// A sensor's standard deviation below what the observer can use.
    SensorFloor { floor: f64, value: f64 },
    /// A table on the sample grid would hold more than
    /// [`MAX_GRID_SAMPLES`] samples.
    Tables { samples: f64, ts: f64 },
}

/// A configuration that cannot work: the fields at fault and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    fields: Vec<FieldId>,
    /// The fields' names in the configuration's table (`"Q_LQR[2]"`;
    /// several: `"x_p_d_end, z_p_d_end, delta_p_d_end"`).
    pub name: String,
    pub problem: Problem,
}

impl ConfigError {
    pub fn new(fields: impl IntoIterator<Item = FieldId>, problem: Problem) -> Self {
        let fields: Vec<FieldId> = fields.into_iter().collect();
        let table = TableNames(ControllerConfig::FIELDS);
        let names: Vec<String> = fields.iter().map(|&f| table.field(f)).collect();
        Self {
            fields,
            name: names.join(", "),
            problem,
        }
    }
}

impl From<FieldError> for ConfigError {
    fn from(e: FieldError) -> Self {
        Self::new([e.field], Problem::Field(e.problem))
    }
}

impl Explain for ConfigError {
    fn fields(&self) -> Vec<FieldId> {
        self.fields.clone()
    }

    fn explain(&self, n: &dyn Names) -> String {
        type C = ControllerConfig;
        let inputs = || {
            let f = C::reference_source;
            format!(
                "{} = {}",
                n.field(f),
                n.choice(f, ReferenceSource::Inputs.index())
            )
        };
        match &self.problem {
            Problem::Field(p) => p.to_string(),
            Problem::MoveNeedsDuration { duration } => format!(
                "with {} each new target starts a move of this duration; it must be > 0, got {}",
                inputs(),
            Short(*duration)),
            Problem::LatchWithTargets => format!(
                "latches a constant reference at {}; with {} the reference comes from the targets: set {} = false",
                n.field(C::t_on),
                inputs(),
                n.field(C::hold_at_on)
            ),
            Problem::ModeNeedsVariant { mode, variant } => format!(
                "{} needs {} = {}",
                n.choice(C::mode, mode.index()),
                n.field(C::variant),
                n.choice(C::variant, variant.index())
            ),
            Problem::StateWeight(q) => format!("weights must be finite and >= 0, got {}", Short(*q)),
            Problem::InputWeight(r) => format!("input weights must be positive, got {}", Short(*r)),
            Problem::Unreachable(e) => e.to_string(),
            Problem::NoGain(e) => format!(
                "with these weights ({}, {}) the Riccati equation has no stabilising solution: {e}",
                n.field(C::q),
                n.field(C::r)
            ),
            Problem::InverseModel(e) => format!("the inverse model failed: {e}"),
            Problem::StartState(e) => e.clone(),
            Problem::Observer(e) => format!("the observer cannot start: {e}"),
            Problem::Model(why) => why.clone(),
            Problem::ModelCheck(c) => c.to_string(),
            Problem::Prediction { rate, needed, ts } => format!(
                "the observer's RK4 prediction is unstable: the model's rate of {} 1/s needs at least {} steps per {} = {} s",
                Short(*rate),
                Short(*needed),
                n.field(C::ts),
                Short(*ts)
            ),
            Problem::SensorFloor { floor, value } => format!(
                "the observer needs a standard deviation of at least {} (below it its gain is numerically singular), got {}",
                Short(*floor),
                Short(*value)
            ),
            Problem::Tables { samples, ts } => format!(
                "with {} = {} s the tables would hold {} samples; at most {} fit the memory budget",
                n.field(C::ts),
                Short(*ts),
                Short(*samples),
                MAX_GRID_SAMPLES
            ),
        }
    }
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(&TableNames(ControllerConfig::FIELDS)))
    }
}

impl std::error::Error for ConfigError {}

/// What the reference from the inputs met at a sample, or why a target is
/// refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ReferenceNote {
    /// On the move a cable slackens (the move goes on).
    Slackens { tension: f64, t: f64 },
    /// On the planned move a cable would have to push (the target is
    /// refused).
    Pushes { tension: f64, t: f64 },
    /// A design at the new reference cannot work (why, without the fields).
    Design(Box<ConfigError>),
    /// A note with what it happened in.
    In(&'static str, Box<ReferenceNote>),
    /// Anything else, in words that name no field.
    Other(String),
}

impl Explain for ReferenceNote {
    fn fields(&self) -> Vec<FieldId> {
        Vec::new()
    }

    fn explain(&self, n: &dyn Names) -> String {
        let duration = || n.field(ControllerConfig::reference.then(ReferenceSpec::duration));
        match self {
            ReferenceNote::Slackens { tension, t } => format!(
                "the move to the target needs a cable tension of {} N at t = {} s: cables can only pull, the cable will slacken (a longer {} avoids it)",
                Short(*tension), Short(*t),
                duration()
            ),
            ReferenceNote::Pushes { tension, t } => format!(
                "on the move a cable would have to push ({} N at t = {} s); cables can only pull (a longer {} may help)",
                Short(*tension), Short(*t),
                duration()
            ),
            ReferenceNote::Design(e) => e.explain(n),
            ReferenceNote::In(what, note) => format!("{what}: {}", note.explain(n)),
            ReferenceNote::Other(why) => why.clone(),
        }
    }
}

impl std::fmt::Display for ReferenceNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.explain(&TableNames(ControllerConfig::FIELDS)))
    }
}

/// A sample that cannot be taken.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleError {
    /// The sample's time (s).
    pub t: f64,
    /// The reference latched at `t_on` cannot work.
    pub latch: ConfigError,
}

impl Explain for SampleError {
    fn fields(&self) -> Vec<FieldId> {
        Vec::new()
    }

    fn explain(&self, n: &dyn Names) -> String {
        format!(
            "latching the reference at t = {} s: {}",
            Short(self.t),
            self.latch.message(n)
        )
    }
}

impl std::fmt::Display for SampleError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.explain(&TableNames(ControllerConfig::FIELDS)))
    }
}

impl std::error::Error for SampleError {}
