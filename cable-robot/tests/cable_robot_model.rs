//! The cable robot's equations against independent checks: finite
//! differences in the test, exact derivatives by dual numbers, statics by
//! hand, and the parallelogram's kinematics.

use cable_robot::{consistent_state, CableRobot, CableRobotParams, StartPose};
use mbs_numerics::maggi::{self, QrProjection};
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::{SMatrix, SVector};
use num_dual::Dual64;

fn robot() -> CableRobot {
    CableRobot::new(CableRobotParams::default())
}

fn generic_state() -> (SVector<f64, 6>, SVector<f64, 6>) {
    let y = SVector::<f64, 6>::from([15.7, 5.2, 5.45, 16.3, 5.4, 0.07]);
    let yd = SVector::<f64, 6>::from([0.21, -0.03, 0.05, -0.4, 0.12, 0.3]);
    (y, yd)
}

#[test]
fn jacobian_matches_central_differences_and_dual_numbers() {
    let m = robot();
    let (y, _) = generic_state();
    let c = m.constraint_jacobian(&y);
    let h = 1e-6;
    for j in 0..6 {
        let mut yp = y;
        let mut ym = y;
        yp[j] += h;
        ym[j] -= h;
        let fd = (m.constraints(&yp) - m.constraints(&ym)) / (2.0 * h);
        // Dual numbers give the exact column.
        let yj: SVector<Dual64, 6> = SVector::from_iterator(y.iter().enumerate().map(|(k, &v)| {
            if k == j {
                Dual64::from_re(v).derivative()
            } else {
                Dual64::from_re(v)
            }
        }));
        let ad = m.constraints(&yj).map(|d| d.eps);
        for i in 0..2 {
            assert!((c[(i, j)] - fd[i]).abs() < 1e-8, "C[{i},{j}] vs FD");
            assert!((c[(i, j)] - ad[i]).abs() < 1e-13, "C[{i},{j}] vs AD");
        }
    }
}

#[test]
fn convective_term_is_the_time_derivative_of_the_jacobian() {
    let m = robot();
    let (y, yd) = generic_state();
    // d/de [C(y + e y') y'] at e = 0, by dual numbers and by differences.
    let yy: SVector<Dual64, 6> =
        SVector::from_iterator(y.iter().zip(yd.iter()).map(|(&a, &b)| Dual64::new(a, b)));
    let ydd: SVector<Dual64, 6> = yd.map(Dual64::from_re);
    let ad = (m.constraint_jacobian(&yy) * ydd).map(|d| d.eps);
    let h = 1e-6;
    let fd = (m.constraint_jacobian(&(y + yd * h)) * yd
        - m.constraint_jacobian(&(y - yd * h)) * yd)
        / (2.0 * h);
    let conv = m.convective(&y, &yd);
    for i in 0..2 {
        assert!((conv[i] - ad[i]).abs() < 1e-12, "{} vs {}", conv[i], ad[i]);
        assert!((conv[i] - fd[i]).abs() < 1e-7);
    }
}

#[test]
fn default_pose_has_the_papers_cable_lengths() {
    let m = robot();
    let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
    // Cable from (16 -+ 0.5, 0) to (16 -+ 0.5, 5.53 - 0.18): vertical, 5.35 m.
    assert!((y[1] - 5.35).abs() < 1e-12);
    assert!((y[2] - 5.35).abs() < 1e-12);
    assert_eq!(yd.amax(), 0.0);
    assert!(m.constraints(&y).amax() < 1e-14);
}

#[test]
fn static_tensions_carry_half_the_weight_each() {
    let p = CableRobotParams::default();
    let m = CableRobot::new(p);
    let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
    let t = p.m_p * p.g / 2.0;
    // The winch commands that cancel the droop T / k_w hold the platform.
    let u = SVector::<f64, 3>::new(0.0, -t / p.k_w, -t / p.k_w);
    let r = maggi::rhs(&m, &y, &yd, &u, 0.0);
    assert!((r.lambda[0] - t).abs() < 1e-9, "{}", r.lambda[0]);
    assert!((r.lambda[1] - t).abs() < 1e-9);
    assert!(r.ydd.amax() < 1e-12, "not at rest: {}", r.ydd);
}

#[test]
fn qr_projection_spans_the_tangent_space() {
    let m = robot();
    let (y, _) = generic_state();
    let c = m.constraint_jacobian(&y);
    let qr = QrProjection::new(&c);
    let j = qr.j::<4>();
    assert!((c * j).amax() < 1e-14, "C J = 0");
    let jtj = j.transpose() * j;
    assert!((jtj - SMatrix::<f64, 4, 4>::identity()).amax() < 1e-14);
    let rec = qr.q1() * qr.r1();
    assert!((rec - c.transpose()).amax() < 1e-14, "C^T = Q1 R1");
}

#[test]
fn maggi_accelerations_equal_the_index_one_solution() {
    // [M -C^T; C 0][y''; lambda] = [q + B u; -Cdot y'] solved directly.
    let m = robot();
    let (y, mut yd) = generic_state();
    let j = QrProjection::new(&m.constraint_jacobian(&y)).j::<4>();
    yd = j * (j.transpose() * yd);
    let u = SVector::<f64, 3>::new(0.1, -0.02, 0.03);
    let r = maggi::rhs(&m, &y, &yd, &u, 0.0);
    let c = m.constraint_jacobian(&y);
    let mut k = SMatrix::<f64, 8, 8>::zeros();
    k.fixed_view_mut::<6, 6>(0, 0).copy_from(&m.mass_matrix(&y));
    k.fixed_view_mut::<6, 2>(0, 6).copy_from(&(-c.transpose()));
    k.fixed_view_mut::<2, 6>(6, 0).copy_from(&c);
    let mut rhs = SVector::<f64, 8>::zeros();
    rhs.fixed_rows_mut::<6>(0)
        .copy_from(&(m.forces(&y, &yd) + m.input_matrix(&y) * u));
    rhs.fixed_rows_mut::<2>(6)
        .copy_from(&(-m.convective(&y, &yd)));
    let sol = k.lu().solve(&rhs).unwrap();
    for i in 0..6 {
        assert!((sol[i] - r.ydd[i]).abs() < 1e-10);
    }
    assert!((sol[6] - r.lambda[0]).abs() < 1e-9);
    assert!((sol[7] - r.lambda[1]).abs() < 1e-9);
}

/// Largest `|delta_p|` while the trolley and both winches move together.
fn largest_tilt(p: CableRobotParams) -> (f64, f64) {
    let m = CableRobot::new(p);
    let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
    let mut sim = Simulator::new(m, SimSettings::default(), 0.0, y, yd);
    let mut worst: f64 = 0.0;
    for k in 0..500 {
        let t = k as f64 * 0.01;
        let ul = 0.05 * (0.5 * t).sin();
        let u = SVector::<f64, 3>::new(0.3 * (0.7 * t).sin(), ul, ul);
        sim.advance(&u, 0.01).unwrap();
        worst = worst.max(sim.y[5].abs());
    }
    (worst, (sim.y[3] - sim.y[0]).abs())
}

#[test]
fn parallelogram_keeps_the_platform_level() {
    // Kinematics: with a = b and delta_p = 0 both cables have equal length
    // wherever the platform hangs.
    let m = robot();
    for (s, xp, zp) in [(16.0, 16.0, 5.53), (3.0, 4.2, 2.0), (10.0, 7.5, 6.1)] {
        let pose = StartPose {
            s,
            x_p: xp,
            z_p: zp,
            ..StartPose::default()
        };
        let (y, _) = consistent_state(&m, &pose).unwrap();
        assert!((y[1] - y[2]).abs() < 1e-13);
    }
    // Dynamics: with the attachment points level with the centre of gravity
    // (h = 0) the swinging platform needs no tension difference, the winches
    // yield equally and the platform translates without rotating.
    let (tilt, sway) = largest_tilt(CableRobotParams {
        h: 0.0,
        ..CableRobotParams::default()
    });
    assert!(sway > 1e-3, "the platform swung");
    assert!(tilt < 1e-9, "delta_p reached {tilt}");
    // With h > 0 a swing needs unequal tensions, which the compliant drives
    // turn into a small tilt: present, but small.
    let (tilt, _) = largest_tilt(CableRobotParams::default());
    assert!(tilt > 1e-7 && tilt < 1e-2, "delta_p reached {tilt}");
}

#[test]
fn energy_changes_by_the_drive_work() {
    let m = robot();
    let (y, yd) = consistent_state(&m, &StartPose::default()).unwrap();
    let e0 = m.energy(&y, &yd);
    let mut sim = Simulator::new(m, SimSettings::default(), 0.0, y, yd);
    for k in 0..300 {
        let t = k as f64 * 0.01;
        let u = SVector::<f64, 3>::new(
            0.3 * (0.7 * t).sin(),
            0.05 * (0.5 * t).sin(),
            -0.04 * (0.9 * t + 0.3).sin(),
        );
        sim.advance(&u, 0.01).unwrap();
        assert!(sim.constraint_residual() < 1e-9);
    }
    let de = m.energy(&sim.y, &sim.yd) - e0;
    assert!(sim.work.abs() > 1.0, "the drives did work");
    assert!(
        (de - sim.work).abs() < 1e-6 * sim.work.abs(),
        "dE = {de}, W = {}",
        sim.work
    );
}
