//! The variable table of CableRobotController, declared once: the single
//! source of truth for `modelDescription.xml`, the value store and the
//! handles the controller reads and writes. The parameters are the
//! configuration's table ([`ControllerConfig`]), the outputs the
//! controller's output table ([`OUTPUTS`]); the inputs are the plant's
//! readings, the manual commands, `enable` and the targets.

use cable_robot::controller::{ControllerConfig, ControllerOutputs, TARGETS};
use cable_robot::controller::{OUTPUTS, REFERENCE_OUTPUTS};
use cable_robot::model::{HOME, INPUTS};
use cable_robot::sensors::SENSORS;
use fmi_export::{boolean, real, Boolean, Reals, Table};
use mbs_fmu::{quantity, FieldBlock, Outputs};

/// Handles of every variable of the controller.
#[derive(Clone, Debug)]
pub struct Vars {
    pub meas: Reals,
    pub manual: Reals,
    pub enable: Boolean,
    pub target: Reals,
    /// The parameters: the controller's configuration.
    pub config: FieldBlock<ControllerConfig>,
    pub outputs: Outputs<ControllerOutputs>,
}

/// Declares every variable of the controller.
pub fn declare(t: &mut Table) -> Vars {
    let input =
        |name: String, unit, text: String| quantity(real(name).input().describe(text), unit);
    let meas = t.reals(SENSORS.iter().map(|s| {
        let text = format!("Sensor signal {} of the plant", s.name);
        input(s.name.into(), s.unit, text).start(0.0)
    }));
    let manual = t.reals(INPUTS.iter().map(|q| {
        let text = format!(
            "Command {} applied while the controller is not active",
            q.name
        );
        input(format!("{}_manual", q.name), q.unit, text).start(0.0)
    }));
    let enable = t.boolean(boolean("enable").input().start(true).describe(
        "The controller may act (with t >= t_on); otherwise the manual inputs are applied",
    ));
    let mut outputs = Outputs::default();
    outputs.sampled(t, &OUTPUTS);
    let config = FieldBlock::declare(t, &ControllerConfig::default(), "");
    let target = t.reals(TARGETS.iter().zip(HOME).map(|(q, start)| {
        let text = format!(
            "Target {} (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning",
            q.description
        );
        input(q.name.into(), q.unit, text).start(start)
    }));
    outputs.sampled(t, &REFERENCE_OUTPUTS);
    Vars {
        meas,
        manual,
        enable,
        target,
        config,
        outputs,
    }
}
