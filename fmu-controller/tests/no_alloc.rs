//! After initialisation `fmi2DoStep` allocates nothing, in every controller
//! mode and model variant: 1000 samples of the S3 move in closed loop with
//! a plant simulated here (outside the count), readings set, step, every
//! output read, counted by a global allocator that counts this thread's
//! allocations.
//!
//! The observer starts at the user's start pose (`init_from_readings =
//! false`), so every counted step is a regular sample. A start from the
//! readings (the default) computes the hanging equilibrium and logs once;
//! that sample is left out of the count in the second test.

use alloc_count::{allocation_sites, installed, CountingAllocator};
use cable_robot::{consistent_state, sensors, CableRobot, SensorNoise, StartPose};
use fmi_export::host::Host;
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

type Controller = Host<fmu_controller::controller::Controller>;

const INPUTS: [&str; 8] = [
    "s_meas",
    "l1_meas",
    "l2_meas",
    "F1_meas",
    "F2_meas",
    "acc_x_meas",
    "acc_z_meas",
    "omega_meas",
];

/// The S3 start pose.
fn s3_start() -> StartPose {
    StartPose {
        s: 4.0,
        x_p: 4.0,
        z_p: 4.0,
        ..StartPose::default()
    }
}

/// A controller configured for S3 with `controller` and `model_variant`.
fn controller(mode: i32, variant: i32, from_readings: bool) -> Controller {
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
        "mode {mode}, variant {variant}"
    );
    c
}

/// The plant of the loop.
struct Plant {
    sim: Simulator<CableRobot, 6, 2, 3>,
    noise: SensorNoise,
}

impl Plant {
    fn new() -> Self {
        let model = CableRobot::default();
        let (y, yd) = consistent_state(&model, &s3_start()).unwrap();
        Self {
            sim: Simulator::new(model, SimSettings::default(), 0.0, y, yd),
            noise: SensorNoise::new(Default::default(), 3),
        }
    }

    fn readings(&mut self, u: &SVector<f64, 3>) -> [f64; 8] {
        let r = self.sim.evaluate(u);
        let exact = sensors::exact_readings(
            &self.sim.model.p,
            &self.sim.y,
            &self.sim.yd,
            &r.ydd,
            &r.lambda,
        )
        .to_array();
        let n = self.noise.sample();
        std::array::from_fn(|i| exact[i] + n[i])
    }
}

/// Runs `steps` closed-loop samples and counts the controller's
/// allocations in those from `skip` on; returns them with the largest
/// platform error from the desired one.
fn closed_loop(c: &Controller, steps: usize, skip: usize) -> (Vec<String>, f64) {
    let mut plant = Plant::new();
    let inputs: Vec<u32> = INPUTS.iter().map(|n| c.vr(n)).collect();
    let commands = [c.vr("u_s"), c.vr("u_l1"), c.vr("u_l2")];
    let outputs = c.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let mut u = [0.0; 3];
    let x_p_d = c.vr("x_p_d");
    let mut counted = Vec::new();
    let mut worst: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * 0.01;
        let z = plant.readings(&SVector::from(u));
        let ((), sites) = allocation_sites(|| {
            assert_eq!(c.set_reals(&inputs, &z), fmi2Status::fmi2OK);
            assert_eq!(c.do_step(t, 0.01), fmi2Status::fmi2OK, "step at t = {t}");
            assert_eq!(c.get_reals(&outputs, &mut values), fmi2Status::fmi2OK);
            assert_eq!(c.get_reals(&commands, &mut u), fmi2Status::fmi2OK);
        });
        if k >= skip {
            counted.extend(sites);
        }
        let at = |vr: u32| values[outputs.iter().position(|&o| o == vr).unwrap()];
        // The plant's platform against the desired one.
        worst = worst.max((plant.sim.y[3] - at(x_p_d)).abs());
        plant.sim.advance(&SVector::from(u), 0.01).unwrap();
    }
    assert!(values.iter().all(|v| v.is_finite()));
    (counted, worst)
}

#[test]
fn a_thousand_samples_allocate_nothing_in_any_mode() {
    assert!(installed());
    // (controller, model_variant): every mode, and every variant once.
    let cases = [
        (0, 0),
        (1, 0),
        (2, 0),
        (3, 0),
        (4, 2),
        (5, 0),
        (1, 1),
        (5, 1),
        (2, 2),
        (5, 2),
    ];
    for (mode, variant) in cases {
        let c = controller(mode, variant, false);
        let (sites, worst) = closed_loop(&c, 1000, 0);
        println!(
            "controller {mode}, variant {variant}: {} allocations, |x_p - x_p_d| <= {worst:.4} m",
            sites.len()
        );
        // The loop followed the move: the steps did their work.
        assert!(
            worst < 0.05,
            "controller {mode}, variant {variant}: x_p off by {worst} m"
        );
        assert!(
            sites.is_empty(),
            "controller {mode}, variant {variant}: {} allocations in 1000 samples, the first at\n{}",
            sites.len(),
            sites[0]
        );
    }
}

#[test]
fn after_the_start_from_the_readings_nothing_is_allocated() {
    let c = controller(1, 0, true);
    let (sites, worst) = closed_loop(&c, 1001, 1);
    println!(
        "from the readings: {} allocations after the first sample, |x_p - x_p_d| <= {worst:.4} m",
        sites.len()
    );
    assert!(worst < 0.05);
    assert!(
        sites.is_empty(),
        "{} allocations in 1000 samples after the start, the first at\n{}",
        sites.len(),
        sites[0]
    );
}
