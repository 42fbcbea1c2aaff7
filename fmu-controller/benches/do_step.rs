//! One 10 ms sample of the controller through its FMI functions (readings
//! set, `fmi2DoStep`, every output read), in each mode, during the S3 move
//! (0-10 s): the readings are those of a closed-loop run recorded first, so
//! the observer, the gates and the online design work as in the loop. When
//! the recorded run is used up the instance is rolled back to its start
//! (`fmi2SetFMUstate`, outside the measured time).

use std::time::{Duration, Instant};

use cable_robot::{consistent_state, sensors, CableRobot, SensorNoise, StartPose};
use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::host::Host;
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;

type Controller = Host<fmu_controller::controller::Controller>;

const READINGS: [&str; 8] = [
    "s_meas",
    "l1_meas",
    "l2_meas",
    "F1_meas",
    "F2_meas",
    "acc_x_meas",
    "acc_z_meas",
    "omega_meas",
];
const SAMPLES: usize = 1000;

fn s3_controller(mode: i32, variant: i32) -> Controller {
    let c = Controller::new("bench");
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
        assert_eq!(c.set_real(name, v), fmi2Status::fmi2OK);
    }
    assert_eq!(c.set_integer("controller", mode), fmi2Status::fmi2OK);
    assert_eq!(c.set_integer("model_variant", variant), fmi2Status::fmi2OK);
    assert_eq!(c.initialise(0.0), fmi2Status::fmi2OK);
    c
}

/// The readings of the closed loop of S3 with this controller.
fn recorded_readings(c: &Controller) -> Vec<[f64; 8]> {
    let model = CableRobot::default();
    let start = StartPose {
        s: 4.0,
        x_p: 4.0,
        z_p: 4.0,
        ..StartPose::default()
    };
    let (y, yd) = consistent_state(&model, &start).unwrap();
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y, yd);
    let mut noise = SensorNoise::new(Default::default(), 7);
    let inputs: Vec<u32> = READINGS.iter().map(|n| c.vr(n)).collect();
    let commands = [c.vr("u_s"), c.vr("u_l1"), c.vr("u_l2")];
    let mut u = [0.0; 3];
    let mut out = Vec::with_capacity(SAMPLES);
    for k in 0..SAMPLES {
        let uv = SVector::from(u);
        let r = sim.evaluate(&uv);
        let exact =
            sensors::exact_readings(&model.p, &sim.y, &sim.yd, &r.ydd, &r.lambda).to_array();
        let n = noise.sample();
        let z: [f64; 8] = std::array::from_fn(|i| exact[i] + n[i]);
        c.set_reals(&inputs, &z);
        assert_eq!(c.do_step(k as f64 * 0.01, 0.01), fmi2Status::fmi2OK);
        c.get_reals(&commands, &mut u);
        sim.advance(&SVector::from(u), 0.01).unwrap();
        out.push(z);
    }
    out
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
        let recorder = s3_controller(mode, variant);
        let readings = recorded_readings(&recorder);
        drop(recorder);
        let fmu = s3_controller(mode, variant);
        let start = fmu.get_state();
        let inputs: Vec<u32> = READINGS.iter().map(|n| fmu.vr(n)).collect();
        let outputs = fmu.vrs(Kind::Real, Causality::Output);
        let mut values = vec![0.0; outputs.len()];
        let mut k = 0usize;
        group.bench_function(label, |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    if k == SAMPLES {
                        assert_eq!(fmu.set_state(&start), fmi2Status::fmi2OK);
                        k = 0;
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
    group.finish();
}

criterion_group!(benches, do_step);
criterion_main!(benches);
