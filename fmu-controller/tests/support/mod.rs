//! What the controller's allocation test and its benchmark share: the
//! controller configured for scenario S3 and a plant simulated beside it
//! (outside anything measured) that produces its readings.

use cable_robot::sensors::SENSORS;
use cable_robot::{consistent_state, sensors, CableRobot, SensorNoise, StartPose};
use fmi_export::types::fmi2Status;
use fmi_test_host::Host;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;

pub type Controller = Host<fmu_controller::controller::Controller>;

/// The value references of the eight readings, in the sensors' order.
pub fn reading_vrs(c: &Controller) -> Vec<u32> {
    SENSORS.iter().map(|s| c.vr(s.name)).collect()
}

/// The value references of the three commands.
pub fn command_vrs(c: &Controller) -> [u32; 3] {
    [c.vr("u_s"), c.vr("u_l1"), c.vr("u_l2")]
}

/// The S3 start pose.
pub fn s3_start() -> StartPose {
    StartPose {
        s: 4.0,
        x_p: 4.0,
        z_p: 4.0,
        ..StartPose::default()
    }
}

/// A controller initialised for the S3 move with `controller` and
/// `model_variant`, its observer started from the readings or at the S3
/// start.
pub fn s3_controller(mode: i32, variant: i32, from_readings: bool) -> Controller {
    let c = Controller::new("controller");
    for (name, v) in [
        ("x_p_d_start", 4.0),
        ("z_p_d_start", 4.0),
        ("x_p_d_end", 6.0),
        ("z_p_d_end", 6.0),
        ("t_ref_duration", 10.0),
        ("s_start", 4.0),
        ("x_p_start", 4.0),
        ("z_p_start", 4.0),
    ] {
        assert_eq!(c.set_real(name, v), fmi2Status::fmi2OK, "{name}");
    }
    assert_eq!(c.set_integer("controller", mode), fmi2Status::fmi2OK);
    assert_eq!(c.set_integer("model_variant", variant), fmi2Status::fmi2OK);
    assert_eq!(
        c.set_boolean("init_from_readings", from_readings),
        fmi2Status::fmi2OK
    );
    assert_eq!(
        c.initialise(0.0),
        fmi2Status::fmi2OK,
        "controller {mode}, variant {variant}"
    );
    c
}

/// A controller for the S3 start with its reference from the inputs:
/// moves of 10 s, the target `(6, 6, 0)` set before the first sample; the
/// observer starts from the readings.
pub fn s3_controller_from_inputs(mode: i32, variant: i32) -> Controller {
    let c = Controller::new("controller");
    for (name, v) in [
        ("t_ref_duration", 10.0),
        ("s_start", 4.0),
        ("x_p_target", 6.0),
        ("z_p_target", 6.0),
        ("delta_p_target", 0.0),
    ] {
        assert_eq!(c.set_real(name, v), fmi2Status::fmi2OK, "{name}");
    }
    assert_eq!(c.set_integer("reference_source", 1), fmi2Status::fmi2OK);
    assert_eq!(c.set_integer("controller", mode), fmi2Status::fmi2OK);
    assert_eq!(c.set_integer("model_variant", variant), fmi2Status::fmi2OK);
    assert_eq!(
        c.initialise(0.0),
        fmi2Status::fmi2OK,
        "controller {mode}, variant {variant}"
    );
    c
}

/// The plant of the loop, at the S3 start, with seeded sensor noise.
pub struct Plant {
    pub sim: Simulator<CableRobot, 6, 2, 3>,
    noise: SensorNoise,
}

impl Plant {
    pub fn new(seed: u64) -> Self {
        let model = CableRobot::default();
        let (y, yd) = consistent_state(&model, &s3_start()).unwrap();
        Self {
            sim: Simulator::new(model, SimSettings::default(), 0.0, y, yd),
            noise: SensorNoise::new(Default::default(), seed),
        }
    }

    /// The noisy readings now, with the command `u` acting.
    pub fn readings(&mut self, u: &[f64; 3]) -> [f64; 8] {
        let r = self.sim.evaluate(&SVector::from(*u));
        let s = &self.sim;
        sensors::noisy_readings(&s.model.p, &s.y, &s.yd, &r.ydd, &r.lambda, &mut self.noise)
    }

    /// One 10 ms step under `u`.
    pub fn step(&mut self, u: &[f64; 3]) {
        self.sim.advance(&SVector::from(*u), 0.01).unwrap();
    }
}
