//! The worst sample: S4 (targets from the inputs at 0, 6 and 20 s, moves
//! of 10 s, 0-40 s) through the FMI functions (readings set, `fmi2DoStep`,
//! every output read) in every controller mode, each sample's time the
//! shortest over repeated runs of the same recorded readings (preemption
//! by the rest of a shared machine only ever adds time). Prints per mode
//! the median, p99, p99.9 and the worst sample with the time it happened.
//!
//! `cargo bench -p fmu-controller --bench worst_case [-- repeats [mode ..]]`
//! (default 5 runs, every mode).

use std::time::Instant;

use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};

#[path = "../tests/support/mod.rs"]
#[allow(dead_code)] // the S3 set-up of the other benchmark
mod support;
use support::{command_vrs, reading_vrs, s3_controller_from_inputs, Controller, Plant};

/// 40 s of 10 ms samples.
const SAMPLES: usize = 4000;

/// S4's targets after the first one (set before the first sample): sample
/// index and pose.
const TARGETS: [(usize, [f64; 3]); 2] = [(600, [5.0, 4.5, 0.0]), (2000, [4.5, 5.5, 0.0])];

fn set_target(c: &Controller, k: usize) {
    if let Some((_, zt)) = TARGETS.iter().find(|(kt, _)| *kt == k) {
        let vrs = [
            c.vr("x_p_target"),
            c.vr("z_p_target"),
            c.vr("delta_p_target"),
        ];
        assert_eq!(c.set_reals(&vrs, zt), fmi2Status::fmi2OK);
    }
}

/// The readings of S4 in closed loop with this controller, and the largest
/// distance of the plant's platform from the last target over 35-40 s.
fn recorded(c: &Controller) -> (Vec<[f64; 8]>, f64) {
    let mut plant = Plant::new(7);
    let (inputs, commands) = (reading_vrs(c), command_vrs(c));
    let mut u = [0.0; 3];
    let mut out = Vec::with_capacity(SAMPLES);
    let mut err: f64 = 0.0;
    for k in 0..SAMPLES {
        let z = plant.readings(&u);
        set_target(c, k);
        c.set_reals(&inputs, &z);
        assert_eq!(c.do_step(k as f64 * 0.01, 0.01), fmi2Status::fmi2OK);
        c.get_reals(&commands, &mut u);
        plant.step(&u);
        if k >= 3500 {
            let y = &plant.sim.y;
            err = err.max((y[3] - 4.5).hypot(y[4] - 5.5));
        }
        out.push(z);
    }
    (out, err)
}

/// One run over the recorded readings on a fresh instance: the time of
/// every sample (s).
fn timed_run(mode: i32, variant: i32, readings: &[[f64; 8]]) -> Vec<f64> {
    let c = s3_controller_from_inputs(mode, variant);
    let inputs = reading_vrs(&c);
    let outputs = c.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let mut times = vec![0.0; readings.len()];
    for (k, z) in readings.iter().enumerate() {
        set_target(&c, k);
        let t0 = Instant::now();
        c.set_reals(&inputs, z);
        let st = c.do_step(k as f64 * 0.01, 0.01);
        c.get_reals(&outputs, &mut values);
        times[k] = t0.elapsed().as_secs_f64();
        assert_eq!(st, fmi2Status::fmi2OK);
    }
    times
}

fn main() {
    // `[repeats] [mode...]` (cargo bench adds `--bench`).
    let numbers: Vec<i32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let repeats = numbers.first().map_or(5, |&r| r.max(1) as usize);
    let only = &numbers[numbers.len().min(1)..];
    println!(
        "S4 through the FMI functions, {SAMPLES} samples, each the shortest of {repeats} runs"
    );
    println!(
        "| mode | median | p99 | p99.9 | worst (at t) | samples over 1 ms | error at 35-40 s |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (mode, variant, label) in [
        (0, 0, "feedforward only"),
        (1, 0, "LTI"),
        (2, 0, "LTV"),
        (3, 0, "descriptor"),
        (4, 2, "ODE (synchronous)"),
        (5, 0, "online"),
    ] {
        if !only.is_empty() && !only.contains(&mode) {
            continue;
        }
        let (readings, err) = recorded(&s3_controller_from_inputs(mode, variant));
        let mut best = vec![f64::INFINITY; SAMPLES];
        for _ in 0..repeats {
            for (b, t) in best.iter_mut().zip(timed_run(mode, variant, &readings)) {
                *b = b.min(t);
            }
        }
        let (k_worst, worst) = best
            .iter()
            .copied()
            .enumerate()
            .fold((0, 0.0), |a, (k, t)| if t > a.1 { (k, t) } else { a });
        let over = best.iter().filter(|t| **t > 1e-3).count();
        let mut sorted = best.clone();
        sorted.sort_by(f64::total_cmp);
        let q = |p: f64| sorted[((p * SAMPLES as f64).ceil() as usize).min(SAMPLES) - 1] * 1e6;
        println!(
            "| {mode} {label} | {:.1} us | {:.1} us | {:.1} us | {:.1} us ({:.2} s) | {over} | {:.2} mm |",
            q(0.5),
            q(0.99),
            q(0.999),
            worst * 1e6,
            k_worst as f64 * 0.01,
            err * 1e3
        );
    }
}
