//! The cable robot's observer on its constraint manifold: the fixed-step
//! propagation against the error-controlled simulator, and 10^4 samples
//! with a symmetric positive definite covariance on the constraints.

use cable_robot::observer::{CableRobotObserver, FullDaeObserver, ObserverSettings};
use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, SensorNoise, SensorReadings, StartPose,
};
use mbs_numerics::maggi;
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::{SimSettings, Simulator};
use mbs_numerics::ukf::DaeObserverSettings;
use nalgebra::{SMatrix, SVector};

fn is_spd(p: &SMatrix<f64, 8, 8>) -> bool {
    p.cholesky().is_some()
}

fn asymmetry(p: &SMatrix<f64, 8, 8>) -> f64 {
    (p - p.transpose()).amax()
}

/// The observer's fixed-step propagation (one RK4 step per 10 ms) against
/// the error-controlled simulator over 2 s of a swinging cable robot.
#[test]
fn rk4_propagation_matches_the_simulator() {
    let model = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        s: 16.0,
        x_p: 16.4,
        z_p: 5.5,
        delta_p: 0.05,
        v_s: 0.2,
        v_x_p: 0.3,
        v_z_p: 0.0,
        omega_p: 0.1,
    };
    let (y0, yd0) = consistent_state(&model, &pose).unwrap();
    for substeps in [1, 2] {
        let settings = DaeObserverSettings {
            substeps,
            ..DaeObserverSettings::default()
        };
        let obs =
            FullDaeObserver::new(model, &y0, &yd0, SMatrix::identity() * 1e-4, settings).unwrap();
        let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y0, yd0);
        let mut x = maggi::join(&y0, &yd0);
        let mut worst_y: f64 = 0.0;
        let mut worst_v: f64 = 0.0;
        for k in 0..200 {
            let t = k as f64 * 0.01;
            let u = SVector::<f64, 3>::new(0.5 * (2.0 * t).sin(), 0.1 * t.cos(), -0.1 * t.sin());
            x = obs.propagate(&x, &u).unwrap();
            sim.advance(&u, 0.01).unwrap();
            let ey = (x.fixed_rows::<6>(0) - sim.y).amax();
            let ev = (x.fixed_rows::<6>(6) - sim.yd).amax();
            worst_y = worst_y.max(ey);
            worst_v = worst_v.max(ev);
        }
        println!("RK4 with {substeps} step(s) per 10 ms: over 2 s |dy| <= {worst_y:.2e} m, |dy'| <= {worst_v:.2e} m/s");
        // Far below the encoders' 1e-4 m and the filter's process noise.
        assert!(worst_y < 1e-6 && worst_v < 1e-5);
    }
}

/// 10^4 samples (100 s) of the cable robot's observer on a moving plant
/// with sensor noise: SPD covariance, estimate on the constraints.
#[test]
fn ten_thousand_samples_of_the_cable_robot_stay_spd_and_consistent() {
    let model = CableRobot::new(CableRobotParams::default());
    let (y0, yd0) = consistent_state(&model, &StartPose::default()).unwrap();
    let mut obs = CableRobotObserver::new(model, &y0, &yd0, ObserverSettings::default()).unwrap();
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y0, yd0);
    let mut noise = SensorNoise::new(obs.settings().sigmas, 5);
    let (mut worst_c, mut worst_v, mut worst_rel_asym): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut min_eig = f64::INFINITY;
    for k in 0..10_000 {
        let t = k as f64 * 0.01;
        let u = SVector::<f64, 3>::new(
            0.3 * (0.4 * t).sin(),
            0.05 * (0.3 * t).sin(),
            0.05 * (0.25 * t).cos(),
        );
        sim.advance(&u, 0.01).unwrap();
        let r = sim.evaluate(&u);
        let z = sensors::noisy_readings(&model.p, &sim.y, &sim.yd, &r.ydd, &r.lambda, &mut noise);
        obs.step(&u, &SensorReadings::from_array(z)).unwrap();
        let (ye, yde) = obs.estimate();
        worst_c = worst_c.max(model.constraints(&ye).amax());
        worst_v = worst_v.max((model.constraint_jacobian(&ye) * yde).amax());
        let p = obs.covariance();
        worst_rel_asym = worst_rel_asym.max(asymmetry(p) / p.amax());
        if k % 10 == 0 {
            assert!(is_spd(p), "covariance not positive definite at sample {k}");
            min_eig = min_eig.min(p.symmetric_eigen().eigenvalues.min());
        }
    }
    println!(
        "10^4 samples: max |c| = {worst_c:.1e} m, max |C y'| = {worst_v:.1e} m/s, \
         asymmetry {worst_rel_asym:.1e}, smallest eigenvalue {min_eig:.2e}"
    );
    assert!(worst_c < 1e-9 && worst_v < 1e-9);
    assert!(worst_rel_asym == 0.0);
    assert!(min_eig > 0.0);
}

/// The factors the filter keeps between its evaluations (the QR split of
/// `C^T` at retracted points, the tangent bases at the means) change no
/// bit: every sample taken by an observer restored into a fresh instance,
/// whose caches are empty, equals the sample of the observer that has
/// run all along.
#[test]
fn kept_factors_change_no_bit() {
    let model = CableRobot::new(CableRobotParams::default());
    let pose = StartPose {
        x_p: 16.2,
        v_x_p: 0.1,
        ..StartPose::default()
    };
    let (y, yd) = consistent_state(&model, &pose).unwrap();
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y, yd);
    let mut noise = SensorNoise::new(Default::default(), 21);
    let y0 = y + SVector::<f64, 6>::new(0.0, 0.0, 0.0, 0.05, -0.03, 0.02);
    let settings = ObserverSettings::default();
    let mut warm = CableRobotObserver::new(model, &y0, &yd, settings).unwrap();
    for k in 0..200 {
        let t = k as f64 * 0.01;
        let u = SVector::<f64, 3>::new(0.2 * (0.7 * t).sin(), 0.05 * (1.3 * t).cos(), -0.04);
        sim.advance(&u, 0.01).unwrap();
        let r = sim.evaluate(&u);
        let z = sensors::noisy_readings(&model.p, &sim.y, &sim.yd, &r.ydd, &r.lambda, &mut noise);
        let z = SensorReadings::from_array(z);
        let mut cold = CableRobotObserver::new(model, &y0, &yd, settings).unwrap();
        cold.restore_state(&warm.save_state()).unwrap();
        warm.step(&u, &z).unwrap();
        cold.step(&u, &z).unwrap();
        let bits = |o: &CableRobotObserver| {
            let s = o.save_state();
            let v: Vec<u64> = s
                .mean
                .iter()
                .chain(&s.covariance)
                .map(|x| x.to_bits())
                .collect();
            v
        };
        assert_eq!(bits(&cold), bits(&warm), "sample {k}");
    }
}
