//! The whole S3 feedforward table (0-20 s on the 10 ms grid), as the
//! controller computes it at initialisation.

use cable_robot::{consistent_state, CableRobot, CableRobotParams, StartPose};
use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::reference::RestToRest;
use nalgebra::SVector;
use std::hint::black_box;

fn bench_s3_table(c: &mut Criterion) {
    let model = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        s: 4.0,
        x_p: 4.0,
        z_p: 4.0,
        ..StartPose::default()
    };
    let (guess, _) = consistent_state(&model, &pose).expect("S3 start pose");
    let reference = RestToRest::new(
        SVector::<f64, 3>::new(4.0, 4.0, 0.0),
        SVector::<f64, 3>::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    );
    let settings = InverseSettings::default();
    let mut group = c.benchmark_group("inverse");
    group.sample_size(20);
    group.bench_function("s3_table_0_20s", |b| {
        b.iter(|| {
            solve_inverse(
                black_box(&model),
                black_box(&reference),
                &guess,
                0.0,
                20.0,
                &settings,
            )
            .expect("S3 inverse model")
        })
    });
    group.finish();
}

criterion_group!(benches, bench_s3_table);
criterion_main!(benches);
