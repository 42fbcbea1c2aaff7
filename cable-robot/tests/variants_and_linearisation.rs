//! Reduced model variants, static equilibria and the linearisation of
//! Eq. 9, each against an independent result.

use cable_robot::{
    consistent_state, CableRobot, CableRobotParams, FixedTrolley, MinimalSway, StartPose,
    SynchronousCables,
};
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::linearise::{align_basis, linearise, restrict, tangent_basis};
use mbs_numerics::maggi::{self, join, QrProjection};
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::{SMatrix, SVector};

#[test]
fn orientation_reference_of_scenario_s1() {
    // docs/scenarios.md, S1: x_p,d = 15.98424, l1,d = 5.30711, l2,d = 5.39426.
    let m = FixedTrolley::new(CableRobotParams::default(), 16.0);
    let guess = SVector::<f64, 5>::new(5.35, 5.35, 16.0, 5.53, 0.0);
    let z = SVector::<f64, 2>::new(5.53, 5f64.to_radians());
    let eq = static_equilibrium(&m, &z, &guess).unwrap();
    assert!((eq.y[2] - 15.98424).abs() < 5e-6, "x_p = {}", eq.y[2]);
    assert!((eq.y[0] - 5.30711).abs() < 5e-6, "l1 = {}", eq.y[0]);
    assert!((eq.y[1] - 5.39426).abs() < 5e-6, "l2 = {}", eq.y[1]);
    // The holding input cancels the droop of each winch, T_i / k_w.
    let k_w = CableRobotParams::default().k_w;
    for i in 0..2 {
        assert!((eq.u[i] + eq.lambda[i] / k_w).abs() < 1e-12);
        assert!(eq.lambda[i] > 0.0);
    }
    assert!(m.constraints(&eq.y).amax() < 1e-12);
}

#[test]
fn full_model_equilibrium_at_the_default_pose() {
    let p = CableRobotParams::default();
    let m = CableRobot::new(p);
    let (y0, _) = consistent_state(&m, &StartPose::default()).unwrap();
    let z = SVector::<f64, 3>::new(16.0, 5.53, 0.0);
    let eq = static_equilibrium(&m, &z, &y0).unwrap();
    assert!((eq.y[0] - 16.0).abs() < 1e-10, "trolley above the platform");
    for i in 0..2 {
        assert!((eq.lambda[i] - p.m_p * p.g / 2.0).abs() < 1e-9);
        assert!((eq.u[i + 1] + p.m_p * p.g / 2.0 / p.k_w).abs() < 1e-12);
    }
    assert!(eq.u[0].abs() < 1e-12);
}

#[test]
fn unreachable_output_is_refused() {
    // With two cables of a fixed trolley the platform cannot be held at a
    // height above the trolley (z points down: z_p < 0).
    //
    // (A reference with more outputs than the variant has inputs, which the
    // heap API refused at run time, no longer compiles: the output count is
    // the model's const parameter `NU`.) The equilibrium equations do not
    // know that cables only pull: above the trolley Newton may find a
    // balance with the cables in compression, which holds nothing.
    let m = FixedTrolley::new(CableRobotParams::default(), 16.0);
    let guess = SVector::<f64, 5>::new(5.35, 5.35, 16.0, 5.53, 0.0);
    let z = SVector::<f64, 2>::new(-1.0, 5f64.to_radians());
    match static_equilibrium(&m, &z, &guess) {
        Err(_) => {}
        Ok(eq) => assert!(
            eq.lambda.iter().any(|&t| t <= 0.0),
            "both cables taut above the trolley: {}",
            eq.lambda
        ),
    }
}

fn sway_run<M, const NY: usize, const NC: usize, const NU: usize>(
    m: M,
    y: SVector<f64, NY>,
    yd: SVector<f64, NY>,
    us: impl Fn(f64) -> SVector<f64, NU>,
) -> Vec<SVector<f64, NY>>
where
    M: MultibodyModel<NY, NC, NU>,
{
    let mut sim = Simulator::new(m, SimSettings::default(), 0.0, y, yd);
    let mut out = Vec::new();
    for k in 0..500 {
        let t = k as f64 * 0.01;
        sim.advance(&us(t), 0.01).unwrap();
        out.push(sim.y);
    }
    out
}

#[test]
fn minimal_ode_and_synchronous_dae_describe_the_same_motion() {
    let p = CableRobotParams::default();
    let exc = |t: f64| SVector::<f64, 2>::new(if t < 2.0 { -0.5 } else { 0.0 }, 0.01);
    let dae = sway_run(
        SynchronousCables::new(p),
        SVector::<f64, 4>::new(16.0, 5.35, 16.0, 5.53),
        SVector::zeros(),
        exc,
    );
    let ode = sway_run(
        MinimalSway::new(p),
        SVector::<f64, 3>::new(16.0, 5.35, 0.0),
        SVector::zeros(),
        exc,
    );
    let mut largest: f64 = 0.0;
    for (a, b) in dae.iter().zip(&ode) {
        let phi = (a[2] - a[0]).atan2(a[3] - p.h);
        assert!((a[0] - b[0]).abs() < 1e-7, "trolley");
        assert!((a[1] - b[1]).abs() < 1e-7, "cable");
        assert!((phi - b[2]).abs() < 1e-7, "sway");
        largest = largest.max(phi.abs());
    }
    assert!(largest > 5f64.to_radians(), "the excitation made it sway");
}

#[test]
fn full_model_with_level_attachments_is_the_synchronous_model() {
    // With h = 0 and equal winch commands the two cables share the load
    // equally and the full model reduces to one virtual cable.
    let p = CableRobotParams {
        h: 0.0,
        ..CableRobotParams::default()
    };
    let full = CableRobot::new(p);
    let pose = StartPose {
        z_p: 5.35,
        ..StartPose::default()
    };
    let (y, yd) = consistent_state(&full, &pose).unwrap();
    let exc = |t: f64| (if t < 2.0 { -0.5 } else { 0.0 }, 0.02 * (t).sin());
    let a = sway_run(full, y, yd, |t| {
        let (us, ul) = exc(t);
        SVector::<f64, 3>::new(us, ul, ul)
    });
    let b = sway_run(
        SynchronousCables::new(p),
        SVector::<f64, 4>::new(16.0, 5.35, 16.0, 5.35),
        SVector::zeros(),
        |t| {
            let (us, ul) = exc(t);
            SVector::<f64, 2>::new(us, ul)
        },
    );
    for (fa, sb) in a.iter().zip(&b) {
        assert!((fa[0] - sb[0]).abs() < 1e-8);
        assert!((fa[1] - sb[1]).abs() < 1e-8);
        assert!((fa[3] - sb[2]).abs() < 1e-8);
        assert!((fa[4] - sb[3]).abs() < 1e-8);
    }
}

fn moving_state() -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
    let m = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        s: 15.8,
        x_p: 16.2,
        z_p: 5.4,
        delta_p: 0.05,
        v_s: 0.2,
        v_x_p: -0.3,
        v_z_p: 0.1,
        omega_p: 0.2,
    };
    let (y, yd) = consistent_state(&m, &pose).unwrap();
    (y, yd, SVector::<f64, 3>::new(0.1, -0.01, 0.02))
}

#[test]
fn linearisation_matches_central_differences() {
    let m = CableRobot::new(CableRobotParams::default());
    let (y, yd, u) = moving_state();
    let x: SVector<f64, 12> = join(&y, &yd);
    let lin = linearise::<_, 6, 2, 3, 12, 15>(&m, &x, &u, 0.0);
    let f = |x: &SVector<f64, 12>, u: &SVector<f64, 3>| {
        maggi::state_derivative::<_, f64, 6, 2, 3, 12>(&m, x, u, 0.0)
    };
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for k in 0..12 {
        let mut xp = x;
        let mut xm = x;
        xp[k] += h;
        xm[k] -= h;
        let col = (f(&xp, &u) - f(&xm, &u)) / (2.0 * h);
        let scale = 1.0 + col.amax();
        worst = worst.max((col - lin.a.column(k)).amax() / scale);
    }
    for k in 0..3 {
        let mut up = u;
        let mut um = u;
        up[k] += h;
        um[k] -= h;
        let col = (f(&x, &up) - f(&x, &um)) / (2.0 * h);
        let scale = 1.0 + col.amax();
        worst = worst.max((col - lin.b.column(k)).amax() / scale);
    }
    assert!(worst < 1e-6, "relative difference {worst}");
}

#[test]
fn tangent_restriction_keeps_the_tangent_dynamics() {
    // For a tangent deviation, the tangent system predicts the same
    // derivative as the full linearisation projected onto the tangent space.
    let m = CableRobot::new(CableRobotParams::default());
    let (y, yd, u) = moving_state();
    let lin = linearise::<_, 6, 2, 3, 12, 15>(&m, &join(&y, &yd), &u, 0.0);
    let j = tangent_basis::<_, 6, 2, 3, 4>(&m, &y);
    let ts = restrict::<6, 4, 12, 8, 3>(&lin, &j);
    assert_eq!(ts.sys.a.shape(), (8, 8));
    assert_eq!(ts.sys.b.shape(), (8, 3));
    let xi = SVector::<f64, 8>::from([0.1, -0.2, 0.05, 0.3, -0.1, 0.2, 0.0, 0.4]);
    let dx = lin.a * (ts.t * xi);
    let lhs = ts.sys.a * xi;
    let rhs = ts.t.transpose() * dx;
    assert!((lhs - rhs).amax() < 1e-12);
    // T^T T = I: the gain map K = K_t T^T is well defined.
    assert!((ts.t.transpose() * ts.t - SMatrix::<f64, 8, 8>::identity()).amax() < 1e-13);
}

#[test]
fn aligned_basis_varies_continuously() {
    let m = CableRobot::new(CableRobotParams::default());
    let (y, yd, _) = moving_state();
    let mut j_prev = tangent_basis::<_, 6, 2, 3, 4>(&m, &y);
    let mut worst: f64 = 0.0;
    for k in 1..=100 {
        let yk = y + yd * (0.01 * k as f64);
        let c = m.constraint_jacobian(&yk);
        // A basis from another QR (of a permuted, sign-flipped C^T) spans
        // the same space but is not continuous with the last one.
        let mut flipped = QrProjection::new(&c).j::<4>();
        flipped.column_mut(0).neg_mut();
        flipped.swap_columns(1, 2);
        let j = align_basis(&flipped, &j_prev);
        assert!((c * j).amax() < 1e-12, "still a tangent basis");
        worst = worst.max((j - j_prev).amax());
        j_prev = j;
    }
    assert!(worst < 0.05, "largest jump {worst}");
}
