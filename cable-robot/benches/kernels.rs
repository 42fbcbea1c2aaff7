//! The kernels of the criterion benchmarks (`ukf`, `lqr`) as one plain
//! binary, for instruction counts and for the shortest time of many runs.
//!
//! `valgrind --tool=callgrind` counts the same instructions for the same
//! binary and inputs whatever else the machine is doing, where wall-clock
//! timings on a shared machine are noisy: `kernels <kernel> <repetitions>`
//! runs the setup and then the kernel `repetitions` times, and the
//! difference of two counts (`n` and `0` repetitions) divided by `n` is the
//! kernel's count. With `--time` it prints the shortest and the median time
//! of one repetition instead (preemption only ever adds time, so the
//! shortest of many runs is the figure least disturbed by a busy machine).
//!
//! Kernels: `ukf_step`, `ukf_predict`, `ukf_update` (each on a fresh copy
//! of the observer of the `ukf` benchmark, made outside the timing;
//! `ukf_clone` is that copy alone), `maggi_rhs`, `qr`, `kinematics`,
//! `solve_tangent`, `cold_design`, `warm_design`, `linearise` (the tangent
//! system at a point of a move), `dre_step` (one backward interval of the
//! DRE there), `ltv_table`, `descriptor_design` (the descriptor LQR on
//! stack matrices, as the controller makes it at a target) and
//! `descriptor_dyn` (the run-time sized one).

use std::hint::black_box;
use std::time::Instant;

use cable_robot::observer::{CableRobotObserver, ObserverSettings};
use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, SensorReadings, StartPose,
};
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::{maggi_lti, maggi_ltv, OnlineDesign};
use mbs_numerics::maggi::{self, QrProjection};
use mbs_numerics::model::MultibodyModel;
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

/// The observer and readings of the `ukf` benchmark.
fn observer() -> (CableRobotObserver, SVector<f64, 3>, SensorReadings) {
    let model = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        x_p: 16.2,
        v_x_p: 0.1,
        ..StartPose::default()
    };
    let (y, yd) = consistent_state(&model, &pose).unwrap();
    let u = SVector::<f64, 3>::new(0.1, 0.0, 0.0);
    let r = maggi::rhs(&model, &y, &yd, &u, 0.0);
    let z = sensors::exact_readings(&model.p, &y, &yd, &r.ydd, &r.lambda);
    let obs = CableRobotObserver::new(model, &y, &yd, ObserverSettings::default()).unwrap();
    (obs, u, z)
}

/// Runs `body` on a fresh `setup()` `n` times; with `time`, prints the
/// shortest and the median time of `body` alone.
fn run<S>(n: usize, time: bool, mut setup: impl FnMut() -> S, mut body: impl FnMut(&mut S)) {
    let mut times = Vec::with_capacity(if time { n } else { 0 });
    for _ in 0..n {
        let mut s = setup();
        let t0 = Instant::now();
        body(&mut s);
        if time {
            times.push(t0.elapsed().as_secs_f64());
        }
        black_box(&s);
    }
    if time && !times.is_empty() {
        times.sort_by(f64::total_cmp);
        println!(
            "shortest {:.3} us, median {:.3} us over {n} runs",
            times[0] * 1e6,
            times[n / 2] * 1e6
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kernel = args.get(1).map(String::as_str).unwrap_or("ukf_step");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let time = args.iter().any(|a| a == "--time");
    let m = CableRobot::new(CableRobotParams::default());
    let (q, r) = weights();
    match kernel {
        "ukf_step" | "ukf_predict" | "ukf_update" | "ukf_clone" => {
            let (obs, u, z) = observer();
            run(
                n,
                time,
                || black_box(&obs).clone(),
                |o| match kernel {
                    "ukf_step" => o.step(black_box(&u), black_box(&z)).unwrap(),
                    "ukf_predict" => o.predict(black_box(&u)).unwrap(),
                    "ukf_update" => o.update(black_box(&u), black_box(&z)).unwrap(),
                    _ => {}
                },
            );
        }
        "maggi_rhs" | "qr" | "kinematics" | "solve_tangent" => {
            let (obs, u, _) = observer();
            let (y, yd) = obs.estimate();
            let (c, _) = m.kinematics(&y, &yd);
            let qr = QrProjection::new(&c);
            let d = m.diagonal_mass(&y).unwrap();
            let f = m.forces(&y, &yd) + m.input_matrix(&y) * u;
            run(
                n,
                time,
                || (),
                |_| match kernel {
                    "maggi_rhs" => {
                        black_box(maggi::rhs(&m, black_box(&y), black_box(&yd), &u, 0.0));
                    }
                    "qr" => {
                        black_box(QrProjection::new(black_box(&c)));
                    }
                    "kinematics" => {
                        black_box(m.kinematics(black_box(&y), black_box(&yd)));
                    }
                    _ => {
                        black_box(qr.solve_tangent_diagonal(black_box(&d), black_box(&f)));
                    }
                },
            );
        }
        "cold_design" => {
            let u = SVector::<f64, 3>::new(0.0, -0.0046, -0.0046);
            let pose = StartPose {
                s: 16.0,
                x_p: 16.01,
                ..StartPose::default()
            };
            let (y, _) = consistent_state(&m, &pose).unwrap();
            run(
                n,
                time,
                || (),
                |_| {
                    black_box(
                        maggi_lti::<_, 6, 2, 3, 4, 12, 8, 15>(
                            &m,
                            black_box(&y),
                            &SVector::zeros(),
                            &u,
                            &q,
                            &r,
                        )
                        .unwrap(),
                    );
                },
            );
        }
        "warm_design" => {
            // As the `lqr` benchmark: the design 1 mm further along,
            // warm-started from the previous point's.
            let u = SVector::<f64, 3>::new(0.0, -0.0046, -0.0046);
            let point = |x: f64| {
                let pose = StartPose {
                    s: 16.0,
                    x_p: x,
                    ..StartPose::default()
                };
                consistent_state(&m, &pose).unwrap().0
            };
            let mut d = OnlineDesign::<6, 2, 3, 4, 12, 8, 15>::default();
            d.update(&m, &point(15.999), &SVector::zeros(), &u, &q, &r)
                .unwrap();
            let y = point(16.0);
            run(
                n,
                time,
                || d.clone(),
                |di| {
                    di.update(&m, black_box(&y), &SVector::zeros(), &u, &q, &r)
                        .unwrap();
                },
            );
        }
        "dre_step" | "linearise" => {
            // One interval of the S3 LTV sweep's kind: the tangent system at
            // a point of the move, and one backward DRE interval there.
            use mbs_numerics::linalg::CholeskyFactor;
            use mbs_numerics::linearise::{linearise_tangent, tangent_basis};
            use mbs_numerics::riccati::{care, dre_step_back};
            let pose = StartPose {
                s: 16.0,
                x_p: 16.01,
                v_x_p: 0.2,
                ..StartPose::default()
            };
            let (y, yd) = consistent_state(&m, &pose).unwrap();
            let u = SVector::<f64, 3>::new(0.01, -0.0046, -0.0046);
            let j = tangent_basis::<_, 6, 2, 3, 4>(&m, &y);
            let ts = linearise_tangent::<_, 6, 2, 3, 4, 12, 8>(&m, &y, &yd, &u, &j);
            let qt = ts.t.tr_mul(&(q * ts.t));
            let p = care(&ts.sys.a, &ts.sys.b, &qt, &r, None).unwrap().p;
            let rc = CholeskyFactor::new(&r).unwrap();
            run(
                n,
                time,
                || (),
                |_| {
                    if kernel == "dre_step" {
                        black_box(
                            dre_step_back(&ts.sys.a, &ts.sys.b, &qt, &rc, black_box(&p), 0.01, 1)
                                .unwrap(),
                        );
                    } else {
                        black_box(linearise_tangent::<_, 6, 2, 3, 4, 12, 8>(
                            &m,
                            black_box(&y),
                            &yd,
                            &u,
                            &j,
                        ));
                    }
                },
            );
        }
        "descriptor_design" | "descriptor_dyn" => {
            // The descriptor LQR at rest at the S3 end pose: on stack
            // matrices (the controller's) or run-time sized (the reference).
            use mbs_numerics::lqr::{descriptor_lti, PencilLqr};
            let z = SVector::<f64, 3>::new(6.0, 6.0, 0.0);
            let guess = SVector::<f64, 6>::new(6.0, 5.82, 5.82, 6.0, 6.0, 0.0);
            let eq = static_equilibrium(&m, &z, &guess).unwrap();
            let rest = SVector::<f64, 6>::zeros();
            run(
                n,
                time,
                || (),
                |_| {
                    let y = black_box(&eq.y);
                    black_box(if kernel == "descriptor_design" {
                        m.descriptor(y, &rest, &rest, &eq.lambda, &eq.u, &q, &r)
                            .unwrap()
                    } else {
                        descriptor_lti(&m, y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap()
                    });
                },
            );
        }
        "ltv_table" => {
            // S3's table as the controller makes it at initialisation: the
            // feedforward tabulated to one sample after the 10 s move and
            // held from there to `ltv_horizon` (20 s), 2001 points.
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
            let traj: Vec<_> = (0..2001)
                .map(|k| k.min(table.len() - 1))
                .map(|k| (table.y[k], table.yd[k], table.u[k]))
                .collect();
            run(
                n,
                time,
                || (),
                |_| {
                    black_box(
                        maggi_ltv::<_, 6, 2, 3, 4, 12, 8, 15>(&m, &traj, 0.0, 0.01, &q, &r)
                            .unwrap(),
                    );
                },
            );
        }
        other => panic!("unknown kernel {other}"),
    }
}
