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

mod support;

use alloc_count::{allocation_sites, installed, CountingAllocator};
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};
use support::{
    command_vrs, reading_vrs, s3_controller, s3_controller_from_inputs, Controller, Plant,
};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Runs `steps` closed-loop samples and returns where the controller
/// allocated in those from `skip` on, with the largest distance of the
/// plant's platform from the desired one.
fn closed_loop(c: &Controller, steps: usize, skip: usize) -> (Vec<String>, f64) {
    let (sites, worst, _) = closed_loop_with_target(c, steps, skip, None);
    (sites, worst)
}

/// As [`closed_loop`], with a new target `(x_p, z_p, delta_p)` set before
/// the sample `k`; also returns the allocations of that sample (left out of
/// the others).
fn closed_loop_with_target(
    c: &Controller,
    steps: usize,
    skip: usize,
    target: Option<(usize, [f64; 3])>,
) -> (Vec<String>, f64, usize) {
    let mut plant = Plant::new(3);
    let inputs = reading_vrs(c);
    let commands = command_vrs(c);
    let outputs = c.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let mut u = [0.0; 3];
    let x_p_d = outputs.iter().position(|&o| o == c.vr("x_p_d")).unwrap();
    let targets = [
        c.vr("x_p_target"),
        c.vr("z_p_target"),
        c.vr("delta_p_target"),
    ];
    let mut counted = Vec::new();
    let mut at_target = 0;
    let mut worst: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * 0.01;
        let z = plant.readings(&u);
        let new_target = target.filter(|(kt, _)| *kt == k);
        if let Some((_, zt)) = new_target {
            assert_eq!(c.set_reals(&targets, &zt), fmi2Status::fmi2OK);
        }
        let ((), sites) = allocation_sites(|| {
            assert_eq!(c.set_reals(&inputs, &z), fmi2Status::fmi2OK);
            assert_eq!(c.do_step(t, 0.01), fmi2Status::fmi2OK, "step at t = {t}");
            assert_eq!(c.get_reals(&outputs, &mut values), fmi2Status::fmi2OK);
            assert_eq!(c.get_reals(&commands, &mut u), fmi2Status::fmi2OK);
        });
        if new_target.is_some() {
            at_target = sites.len();
        } else if k >= skip {
            counted.extend(sites);
        }
        // The plant's platform against the desired one.
        worst = worst.max((plant.sim.y[3] - values[x_p_d]).abs());
        plant.step(&u);
    }
    assert!(values.iter().all(|v| v.is_finite()));
    (counted, worst, at_target)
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
        let c = s3_controller(mode, variant, false);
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
    let c = s3_controller(1, 0, true);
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

#[test]
fn with_targets_from_the_inputs_nothing_is_allocated() {
    // The first sample starts the reference (the hanging equilibrium) and
    // the move to (6, 6, 0); a new target mid-move at 6 s. At the new target
    // the equilibrium there and the LTI, descriptor and online designs are
    // made on the stack; the LTV table is made over the following samples
    // in buffers reserved at initialisation. The inverse model's march and
    // every other sample allocate nothing either.
    for (mode, variant) in [
        (0, 0),
        (1, 0),
        (2, 0),
        (3, 0),
        (3, 1),
        (3, 2),
        (5, 0),
        (1, 1),
        (4, 2),
    ] {
        let c = s3_controller_from_inputs(mode, variant);
        let (sites, worst, at_target) =
            closed_loop_with_target(&c, 1001, 1, Some((600, [5.0, 4.5, 0.0])));
        println!(
            "inputs, controller {mode}, variant {variant}: {} allocations outside the first sample and the new target, {at_target} at the new target, |x_p - x_p_d| <= {worst:.4} m",
            sites.len()
        );
        assert!(worst < 0.05, "controller {mode}: x_p off by {worst} m");
        assert!(
            sites.is_empty(),
            "controller {mode}, variant {variant}: {} allocations, the first at\n{}",
            sites.len(),
            sites[0]
        );
        assert_eq!(
            at_target, 0,
            "controller {mode}, variant {variant}: the new target allocates"
        );
    }
}
