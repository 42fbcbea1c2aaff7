//! The paper's real-time claim (217 us per 10 ms step for linearisation, QR
//! decomposition and gain): linearise Eq. 9 of the full model at a new
//! reference point, restrict it to the tangent space and solve the
//! algebraic Riccati equation; and the whole LTV gain table of scenario S3.

use cable_robot::{consistent_state, CableRobot, CableRobotParams, StartPose};
use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::{maggi_lti, maggi_ltv, OnlineDesign};
use mbs_numerics::reference::RestToRest;
use nalgebra::{SMatrix, SVector};

fn weights() -> (SMatrix<f64, 12, 12>, SMatrix<f64, 3, 3>) {
    let q = [
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ];
    (
        SMatrix::from_diagonal(&SVector::from(q)),
        SMatrix::identity(),
    )
}

fn lti_at_new_point(c: &mut Criterion) {
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = weights();
    let mut k = 0usize;
    c.bench_function(
        "LTI design at a new reference point (linearise, QR, CARE), full model",
        |b| {
            b.iter(|| {
                // A different point every time: nothing can be reused.
                k += 1;
                let x = 16.0 + 1e-3 * (k % 1000) as f64;
                let pose = StartPose {
                    s: x,
                    x_p: x + 0.01,
                    ..StartPose::default()
                };
                let (y, _) = consistent_state(&m, &pose).unwrap();
                let u = SVector::<f64, 3>::new(0.0, -0.0046, -0.0046);
                maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &y, &SVector::zeros(), &u, &q, &r)
                    .unwrap()
            })
        },
    );
}

/// The online design (`controller = 5`) at the next sample of a moving
/// reference (the platform 2 mm further from the trolley, the S3 speed of
/// 0.2 m/s), warm-started from the design at the previous one.
fn online_at_next_point(c: &mut Criterion) {
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = weights();
    let u = SVector::<f64, 3>::new(0.0, -0.0046, -0.0046);
    let point = |x: f64| {
        let pose = StartPose {
            s: 16.0,
            x_p: x,
            ..StartPose::default()
        };
        consistent_state(&m, &pose).unwrap().0
    };
    let points: Vec<_> = (0..1001).map(|k| point(15.5 + 1e-3 * k as f64)).collect();
    let designs: Vec<OnlineDesign<6, 2, 3, 4, 12, 8, 15>> = points
        .iter()
        .scan(OnlineDesign::default(), |d, y| {
            let before = d.clone();
            d.update(&m, y, &SVector::zeros(), &u, &q, &r).unwrap();
            Some(before)
        })
        .collect();
    let mut probe = designs[500].clone();
    probe
        .update(&m, &points[500], &SVector::zeros(), &u, &q, &r)
        .unwrap();
    println!(
        "online design warm from the previous point: {} Newton steps, {} cold starts",
        probe.newton_steps, probe.cold_starts
    );
    let mut k = 0usize;
    c.bench_function(
        "Online design at the next point (linearise, QR, CARE warm from the previous point), full model",
        |b| {
            b.iter_batched_ref(
                || {
                    k = k % 1000 + 1;
                    (designs[k].clone(), k)
                },
                |(d, k)| {
                    d.update(&m, &points[*k], &SVector::zeros(), &u, &q, &r)
                        .unwrap();
                },
                // One copy at a time, made just before: a batch of copies would be
            // read from beyond the cache, which no sampled controller does.
            criterion::BatchSize::PerIteration,
            )
        },
    );
}

fn ltv_table_s3(c: &mut Criterion) {
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = weights();
    let z0 = SVector::<f64, 3>::new(4.0, 4.0, 0.0);
    let zf = SVector::<f64, 3>::new(6.0, 6.0, 0.0);
    let guess = SVector::<f64, 6>::new(4.0, 3.82, 3.82, 4.0, 4.0, 0.0);
    let eq = static_equilibrium(&m, &z0, &guess).unwrap();
    let table = solve_inverse(
        &m,
        &RestToRest::new(z0, zf, 0.0, 10.0),
        &eq.y,
        0.0,
        10.0 + 0.01,
        &InverseSettings::default(),
    )
    .unwrap();
    // As the controller makes it at initialisation: the feedforward to one
    // sample after the move, held from there to `ltv_horizon`.
    let traj: Vec<_> = (0..2001)
        .map(|k| k.min(table.len() - 1))
        .map(|k| (table.y[k], table.yd[k], table.u[k]))
        .collect();
    let mut group = c.benchmark_group("S3");
    group.sample_size(10);
    group.bench_function(
        "LTV gain table 0-20 s on the 10 ms grid (DRE backwards)",
        |b| b.iter(|| maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &traj, 0.0, 0.01, &q, &r).unwrap()),
    );
    group.finish();
}

criterion_group!(
    benches,
    lti_at_new_point,
    online_at_next_point,
    ltv_table_s3
);
criterion_main!(benches);
