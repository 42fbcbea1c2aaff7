//! The inverse model of scenario S3: the whole feedforward table (0-20 s on
//! the 10 ms grid), as the controller computes it at initialisation, and
//! one grid step of the marcher in mid-move, as a controller that retargets
//! online advances it at each sample.

use cable_robot::{CableRobot, CableRobotParams};
use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::inverse::{solve_inverse, InverseMarcher, InverseSettings};
use mbs_numerics::reference::{Move, RestToRest};
use nalgebra::Vector3;
use std::hint::black_box;

#[path = "../tests/support/s3.rs"]
mod s3;

fn bench_inverse(c: &mut Criterion) {
    let model = CableRobot::new(CableRobotParams::default());
    let guess = s3::start_coordinates(&model);
    let (z0, zf) = (Vector3::new(4.0, 4.0, 0.0), Vector3::new(6.0, 6.0, 0.0));
    let reference = RestToRest::new(z0, zf, 0.0, 10.0);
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

    // The marcher at t = 5 s, halfway along S3; each iteration steps a copy
    // of it to 5.01 s (four BDF steps with Newton).
    let s3 = Move::rest_to_rest(z0, zf, 0.0, 10.0);
    let mut marcher =
        InverseMarcher::at_rest(&model, &z0, &guess, 0.0, &settings).expect("S3 start");
    for _ in 0..500 {
        marcher.step(&model, &s3).expect("S3 march");
    }
    assert!((marcher.time() - 5.0).abs() < 1e-9);
    let mut group = c.benchmark_group("inverse");
    group.bench_function("marcher_step_mid_move", |b| {
        b.iter(|| {
            let mut m = black_box(marcher);
            m.step(black_box(&model), black_box(&s3)).expect("step")
        })
    });
    group.finish();
}

criterion_group!(benches, bench_inverse);
criterion_main!(benches);
