//! One predict-and-update of the cable robot's DAE unscented Kalman filter
//! (full model, 12 states, 8 tangent coordinates, all eight sensors).

use cable_robot::observer::{CableRobotObserver, ObserverSettings};
use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, SensorReadings, StartPose,
};
use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::maggi;
use nalgebra::SVector;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let model = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        x_p: 16.2,
        v_x_p: 0.1,
        ..StartPose::default()
    };
    let (y, yd) = consistent_state(&model, &pose).unwrap();
    let u = SVector::<f64, 3>::new(0.1, 0.0, 0.0);
    let r = maggi::rhs(&model, &y, &yd, &u, 0.0);
    let z: SensorReadings = sensors::exact_readings(&model.p, &y, &yd, &r.ydd, &r.lambda);
    let obs = CableRobotObserver::new(model, &y, &yd, ObserverSettings::default()).unwrap();
    let mut group = c.benchmark_group("ukf");
    group.bench_function("cable_robot_predict_and_update", |b| {
        b.iter_batched_ref(
            || obs.clone(),
            |o| o.step(black_box(&u), black_box(&z)).unwrap(),
            // One copy at a time, made just before: a batch of copies would be
            // read from beyond the cache, which no sampled controller does.
            criterion::BatchSize::PerIteration,
        )
    });
    group.bench_function("cable_robot_predict", |b| {
        b.iter_batched_ref(
            || obs.clone(),
            |o| o.predict(black_box(&u)).unwrap(),
            // One copy at a time, made just before: a batch of copies would be
            // read from beyond the cache, which no sampled controller does.
            criterion::BatchSize::PerIteration,
        )
    });
    let mut o = obs.clone();
    group.bench_function("cable_robot_update", |b| {
        b.iter(|| o.update(black_box(&u), black_box(&z)).unwrap())
    });
    group.bench_function("maggi_rhs", |b| {
        b.iter(|| maggi::rhs(&model, black_box(&y), black_box(&yd), &u, 0.0))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
