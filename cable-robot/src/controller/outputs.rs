//! What the controller reports after each sample, declared once as a
//! table ([`OUTPUTS`], [`REFERENCE_OUTPUTS`]): every value named after the
//! model's quantities, with its description and where it lives in
//! [`ControllerOutputs`].

use serde::{Deserialize, Serialize};

use mbs_numerics::params::{Output, Value};
use mbs_numerics::quantity::Quantity;

use crate::model::{COORDINATES, INPUTS, TENSIONS};

/// One sample's outputs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerOutputs {
    /// Command sent `[u_s, u_l1, u_l2]`.
    pub u: [f64; 3],
    /// Its feedforward part.
    pub u_ff: [f64; 3],
    /// Estimated `y`, `y'` of the full model (0 while there is none).
    pub y_est: [f64; 6],
    pub yd_est: [f64; 6],
    pub tensions_est: [f64; 2],
    pub phi_est: f64,
    /// Desired `y`, `y'` of the full model.
    pub y_d: [f64; 6],
    pub yd_d: [f64; 6],
    /// The controller (not the manual input) set the command.
    pub active: bool,
    /// The estimate can be acted on.
    pub estimate_valid: bool,
    /// A component of the command was clipped to its limit.
    pub saturated: bool,
    /// A move of the reference is under way.
    pub moving: bool,
}

/// Positions (`velocity = false`) or velocities of the coordinates.
const fn coordinates(velocity: bool) -> [Quantity; 6] {
    let mut q = [COORDINATES[0].position; 6];
    let mut i = 0;
    while i < 6 {
        q[i] = match velocity {
            true => COORDINATES[i].velocity,
            false => COORDINATES[i].position,
        };
        i += 1;
    }
    q
}

const POSITIONS: [Quantity; 6] = coordinates(false);
const VELOCITIES: [Quantity; 6] = coordinates(true);

/// The quantity's description as the text.
fn as_is(q: &Quantity, _: usize) -> String {
    q.description.into()
}

fn estimated(q: &Quantity, _: usize) -> String {
    let what = q.description.to_lowercase();
    format!("Estimated {what} (0 until the observer has started)")
}

fn desired(q: &Quantity, _: usize) -> String {
    format!("Desired {} (inverse model)", q.description.to_lowercase())
}

const PHI: [Quantity; 1] = [Quantity::new("phi_est", "rad", "Estimated sway angle")];
const ACTIVE: [Quantity; 1] = [Quantity::new(
    "active",
    "",
    "The controller, not the manual input, set the current command",
)];
const VALID: [Quantity; 1] = [Quantity::new(
    "estimate_valid",
    "",
    "The estimate can be acted on: the observer has settled on plausible readings; \
     while false an active controller commands 0 (drives hold)",
)];
const SATURATED: [Quantity; 1] = [Quantity::new(
    "saturated",
    "",
    "A component of the command was clipped to u_s_max or u_l_max",
)];
const MOVING: [Quantity; 1] = [Quantity::new(
    "moving",
    "",
    "A move of the reference is under way",
)];

/// A block of outputs with the values `value`.
const fn block(
    quantities: &'static [Quantity],
    suffix: &'static str,
    describe: fn(&Quantity, usize) -> String,
    value: for<'a> fn(&'a ControllerOutputs) -> Value<'a>,
) -> Output<ControllerOutputs> {
    Output {
        quantities,
        suffix,
        describe,
        initially: None,
        value,
    }
}

/// The outputs in the order tools show them (the commands, their
/// feedforward part, the estimate, the desired state, the flags).
pub const OUTPUTS: [Output<ControllerOutputs>; 11] = [
    Output {
        // Before the first sample the command is the manual one.
        initially: Some("_manual"),
        ..block(
            &INPUTS,
            "",
            |q, _| {
                format!(
                    "Command {} actually sent (held between samples, within its limit)",
                    q.name
                )
            },
            |o| Value::Reals(&o.u),
        )
    },
    block(
        &INPUTS,
        "_ff",
        |q, _| {
            format!(
                "Feedforward part u_d of {} (servo-constraint inverse model)",
                q.name
            )
        },
        |o| Value::Reals(&o.u_ff),
    ),
    block(&POSITIONS, "_est", estimated, |o| Value::Reals(&o.y_est)),
    block(&VELOCITIES, "_est", estimated, |o| Value::Reals(&o.yd_est)),
    block(
        &TENSIONS,
        "_est",
        |_, i| format!("Estimated tension of cable {i} (Eq. 19)"),
        |o| Value::Reals(&o.tensions_est),
    ),
    block(&PHI, "", as_is, |o| Value::Real(o.phi_est)),
    block(&POSITIONS, "_d", desired, |o| Value::Reals(&o.y_d)),
    block(&VELOCITIES, "_d", desired, |o| Value::Reals(&o.yd_d)),
    block(&ACTIVE, "", as_is, |o| Value::Boolean(o.active)),
    block(&VALID, "", as_is, |o| Value::Boolean(o.estimate_valid)),
    block(&SATURATED, "", as_is, |o| Value::Boolean(o.saturated)),
];

/// The outputs of the reference from the inputs.
pub const REFERENCE_OUTPUTS: [Output<ControllerOutputs>; 1] =
    [block(&MOVING, "", as_is, |o| Value::Boolean(o.moving))];
