//! One 10 ms sample of the controller through its FMI functions (readings
//! set, `fmi2DoStep`, every output read), in each mode, during the S3 move
//! (0-10 s): the readings are those of a closed-loop run recorded first, so
//! the observer, the gates and the online design work as in the loop. When
//! the recorded run is used up the instance is rolled back to its start
//! (`fmi2SetFMUstate`, outside the measured time).
//!
//! With the reference from the inputs (`reference_source = 1`, target
//! (6, 6, 0) from t = 0): a sample in mid-move, the inverse model marching
//! with it; and the sample at which a new target arrives at t = 6 s (the
//! instance rolled back to t = 6 s before each).

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};

#[path = "../tests/support/mod.rs"]
mod support;
use support::{
    command_vrs, reading_vrs, s3_controller, s3_controller_from_inputs, Controller, Plant,
};

const SAMPLES: usize = 1000;

/// The readings of the closed loop of S3 with this controller.
fn recorded_readings(c: &Controller) -> Vec<[f64; 8]> {
    recorded_readings_with_target(c, None)
}

/// As [`recorded_readings`], with a new target set before sample `k`.
fn recorded_readings_with_target(
    c: &Controller,
    target: Option<(usize, [f64; 3])>,
) -> Vec<[f64; 8]> {
    let targets = [
        c.vr("x_p_target"),
        c.vr("z_p_target"),
        c.vr("delta_p_target"),
    ];
    let mut plant = Plant::new(7);
    let (inputs, commands) = (reading_vrs(c), command_vrs(c));
    let mut u = [0.0; 3];
    let mut out = Vec::with_capacity(SAMPLES);
    for k in 0..SAMPLES {
        let z = plant.readings(&u);
        if let Some((_, zt)) = target.filter(|(kt, _)| *kt == k) {
            c.set_reals(&targets, &zt);
        }
        c.set_reals(&inputs, &z);
        assert_eq!(c.do_step(k as f64 * 0.01, 0.01), fmi2Status::fmi2OK);
        c.get_reals(&commands, &mut u);
        plant.step(&u);
        out.push(z);
    }
    out
}

/// Measures one sample after another from `first` on (readings set, step,
/// outputs read), rolling `fmu` back to `start` (its state before sample
/// `first`) when the recorded readings are used up.
fn bench_samples(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    label: &str,
    fmu: &Controller,
    readings: &[[f64; 8]],
    first: usize,
) {
    let start = fmu.get_state();
    let inputs = reading_vrs(fmu);
    let outputs = fmu.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let mut k = first;
    group.bench_function(label, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                if k == readings.len() {
                    assert_eq!(fmu.set_state(&start), fmi2Status::fmi2OK);
                    k = first;
                }
                let t0 = Instant::now();
                fmu.set_reals(&inputs, &readings[k]);
                let st = fmu.do_step(k as f64 * 0.01, 0.01);
                fmu.get_reals(&outputs, &mut values);
                total += t0.elapsed();
                assert_eq!(st, fmi2Status::fmi2OK);
                k += 1;
            }
            total
        })
    });
    fmu.free_state(start);
}

fn do_step(c: &mut Criterion) {
    let mut group =
        c.benchmark_group("controller fmi2DoStep (S3 move, set 8 readings, step, get outputs)");
    for (mode, variant, label) in [
        (1, 0, "maggi_lti, full"),
        (0, 0, "feedforward_only, full"),
        (2, 0, "maggi_ltv, full"),
        (3, 0, "descriptor_lti, full"),
        (4, 2, "ode_minimal_lti, synchronous"),
        (5, 0, "maggi_online, full"),
        (5, 1, "maggi_online, fixed_trolley"),
        (5, 2, "maggi_online, synchronous"),
    ] {
        let recorder = s3_controller(mode, variant, false);
        let readings = recorded_readings(&recorder);
        drop(recorder);
        let fmu = s3_controller(mode, variant, false);
        bench_samples(&mut group, label, &fmu, &readings, 0);
    }
    group.finish();
}

/// A sample in mid-move with the reference from the inputs.
fn marching(c: &mut Criterion) {
    let mut group = c.benchmark_group(
        "controller fmi2DoStep, reference from the inputs (S3 move, inverse model marching)",
    );
    for (mode, label) in [
        (0, "feedforward_only"),
        (1, "maggi_lti"),
        (2, "maggi_ltv"),
        (5, "maggi_online"),
    ] {
        let readings = recorded_readings(&s3_controller_from_inputs(mode, 0));
        let fmu = s3_controller_from_inputs(mode, 0);
        // The first sample starts the reference and the move: not measured here.
        fmu.set_reals(&reading_vrs(&fmu), &readings[0]);
        assert_eq!(fmu.do_step(0.0, 0.01), fmi2Status::fmi2OK);
        bench_samples(&mut group, label, &fmu, &readings, 1);
    }
    group.finish();
}

/// The sample at which the new target (5, 4.5, 0) arrives in mid-move.
fn new_target(c: &mut Criterion) {
    const K: usize = 600;
    let target = [5.0, 4.5, 0.0];
    let mut group = c.benchmark_group("controller fmi2DoStep at a new target (t = 6 s, mid-move)");
    group.sample_size(20);
    for (mode, label) in [
        (0, "feedforward_only"),
        (1, "maggi_lti (CARE at the target)"),
        (
            2,
            "maggi_ltv (inverse model ahead and DRE along the new move)",
        ),
        (3, "descriptor_lti (at the target)"),
        (5, "maggi_online"),
    ] {
        let readings =
            recorded_readings_with_target(&s3_controller_from_inputs(mode, 0), Some((K, target)));
        let fmu = s3_controller_from_inputs(mode, 0);
        let inputs = reading_vrs(&fmu);
        let targets = [
            fmu.vr("x_p_target"),
            fmu.vr("z_p_target"),
            fmu.vr("delta_p_target"),
        ];
        let outputs = fmu.vrs(Kind::Real, Causality::Output);
        let mut values = vec![0.0; outputs.len()];
        for (k, z) in readings.iter().enumerate().take(K) {
            fmu.set_reals(&inputs, z);
            assert_eq!(fmu.do_step(k as f64 * 0.01, 0.01), fmi2Status::fmi2OK);
        }
        let before = fmu.get_state();
        group.bench_function(label, |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    assert_eq!(fmu.set_state(&before), fmi2Status::fmi2OK);
                    let t0 = Instant::now();
                    fmu.set_reals(&targets, &target);
                    fmu.set_reals(&inputs, &readings[K]);
                    let st = fmu.do_step(K as f64 * 0.01, 0.01);
                    fmu.get_reals(&outputs, &mut values);
                    total += t0.elapsed();
                    assert_eq!(st, fmi2Status::fmi2OK);
                }
                total
            })
        });
        fmu.free_state(before);
    }
    group.finish();
}

criterion_group!(benches, do_step, marching, new_target);
criterion_main!(benches);
