//! The inverse model for constant references (static equilibrium and its
//! holding input) and for the reduced variants of the cable robot: fixed
//! trolley (outputs `[z_p, delta_p]`) and synchronous cables (`[x_p, z_p]`).

use cable_robot::{
    consistent_state, CableRobot, CableRobotParams, FixedTrolley, StartPose, SynchronousCables,
};
use mbs_numerics::dual::jacobian;
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseError, InverseSettings, InverseTable};
use mbs_numerics::model::OutputModel;
use mbs_numerics::reference::{OutputTrajectory, RestToRest};
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::{SVector, Vector2, Vector3, Vector4, Vector5};
use num_dual::DualSVec64;

/// Constraints on position and velocity level, outputs on both levels,
/// and Eq. 1 with the tabulated multipliers and inputs, at every grid point.
fn check_consistency<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    table: &InverseTable<NY, NC, NU>,
    r: &RestToRest<NU>,
) where
    M: OutputModel<NY, NC, NU>,
{
    for k in 0..table.len() {
        let (y, yd, ydd) = (&table.y[k], &table.yd[k], &table.ydd[k]);
        let t = table.time(k);
        let jet = r.jet(t);
        let cj = model.constraint_jacobian(y);
        assert!(model.constraints(y).amax() < 1e-9, "c at {t}");
        assert!((cj * yd).amax() < 1e-9, "C y' at {t}");
        assert!((model.outputs(y) - jet.d[0]).amax() < 1e-9, "h at {t}");
        let (_, hj) = jacobian(|x: &SVector<DualSVec64<NY>, NY>| model.outputs(x), y);
        assert!((hj * yd - jet.d[1]).amax() < 1e-9, "H y' at {t}");
        let res = model.mass_matrix(y) * ydd
            - model.forces(y, yd)
            - cj.transpose() * table.lambda[k]
            - model.input_matrix(y) * table.u[k];
        assert!(res.amax() < 1e-5, "Eq. 1 at {t}: {}", res.amax());
        assert!(table.lambda[k].min() > 0.0, "cables stay taut at {t}");
    }
}

/// Largest output error of the model driven open loop by the table's input
/// held over each grid step.
fn open_loop_error<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    table: &InverseTable<NY, NC, NU>,
    r: &RestToRest<NU>,
) -> f64
where
    M: OutputModel<NY, NC, NU> + Clone,
{
    let mut sim = Simulator::new(
        model.clone(),
        SimSettings::default(),
        table.t0,
        table.y[0],
        table.yd[0],
    );
    let mut worst: f64 = 0.0;
    for k in 0..table.len() - 1 {
        sim.advance(&table.u[k], table.dt).unwrap();
        let z = r.jet(table.time(k + 1)).d[0];
        worst = worst.max((model.outputs(&sim.y) - z).amax());
    }
    worst
}

/// Holding `u_d(t_k)` over `[t_k, t_k + dt)` delays the input by `dt / 2` on
/// average, so the outputs lag by about `dt / 2` times their speed.
fn hold_lag<const NY: usize, const NC: usize, const NU: usize>(
    table: &InverseTable<NY, NC, NU>,
    r: &RestToRest<NU>,
) -> f64 {
    let v = (0..table.len())
        .map(|k| r.jet(table.time(k)).d[1].amax())
        .fold(0.0, f64::max);
    0.5 * table.dt * v
}

#[test]
fn constant_reference_gives_the_static_equilibrium_and_its_holding_input() {
    let p = CableRobotParams::default();
    let model = CableRobot::new(p);
    let (guess, _) = consistent_state(&model, &StartPose::default()).unwrap();
    // A tilted platform, so that both tensions and both winch inputs differ.
    let z = Vector3::new(16.0, 5.53, 3f64.to_radians());
    let r = RestToRest::constant(z);
    let table = solve_inverse(&model, &r, &guess, 0.0, 2.0, &InverseSettings::default()).unwrap();
    let eq = static_equilibrium(&model, &z, &guess).unwrap();
    assert_eq!(table.len(), 201);
    for k in 0..table.len() {
        assert!((table.y[k] - eq.y).amax() < 1e-10, "y at {}", table.time(k));
        assert!(table.yd[k].amax() < 1e-10);
        assert!(table.ydd[k].amax() < 1e-8);
        assert!((table.lambda[k] - eq.lambda).amax() < 1e-8);
        // 1e-16 m of position round-off is 1e-11 m/s of input through the
        // difference formula.
        assert!(
            (table.u[k] - eq.u).amax() < 1e-9,
            "{}",
            (table.u[k] - eq.u).amax()
        );
        // The holding input cancels the droop of each loaded winch.
        for i in 0..2 {
            assert!((table.u[k][1 + i] + table.lambda[k][i] / p.k_w).abs() < 1e-12);
        }
    }
    assert!((table.lambda[0][0] - table.lambda[0][1]).abs() > 1.0);
}

#[test]
fn fixed_trolley_orientation_reference_of_s1() {
    // docs/scenarios.md, S1: x_p,d = 15.98424, l1,d = 5.30711, l2,d = 5.39426.
    let model = FixedTrolley::new(CableRobotParams::default(), 16.0);
    let guess = Vector5::new(5.35, 5.35, 16.0, 5.53, 0.0);
    let r = RestToRest::constant(Vector2::new(5.53, 5f64.to_radians()));
    let table = solve_inverse(&model, &r, &guess, 0.0, 1.0, &InverseSettings::default()).unwrap();
    let y = &table.y[100];
    assert!((y[2] - 15.98424).abs() < 5e-6, "x_p = {}", y[2]);
    assert!((y[0] - 5.30711).abs() < 5e-6, "l1 = {}", y[0]);
    assert!((y[1] - 5.39426).abs() < 5e-6, "l2 = {}", y[1]);
}

#[test]
fn fixed_trolley_rest_to_rest_move() {
    let model = FixedTrolley::new(CableRobotParams::default(), 16.0);
    let guess = Vector5::new(5.35, 5.35, 16.0, 5.53, 0.0);
    // Lift the platform by 0.4 m and tilt it by 3 degrees in 4 s.
    let r = RestToRest::new(
        Vector2::new(5.53, 0.0),
        Vector2::new(5.13, 3f64.to_radians()),
        0.5,
        4.0,
    );
    let table = solve_inverse(&model, &r, &guess, 0.0, 14.0, &InverseSettings::default()).unwrap();
    check_consistency(&model, &table, &r);
    // With z_p and delta_p prescribed and the trolley fixed, the platform can
    // still swing sideways (x_p with both cables paying in and out): an
    // undamped internal dynamics, which the move excites and the BDF
    // integrates. It stays a small oscillation about the end equilibrium.
    let eq_end = static_equilibrium(&model, &r.zf, &guess).unwrap();
    let amplitude = |from: f64, to: f64| {
        (0..table.len())
            .filter(|&k| (from..to).contains(&table.time(k)))
            .map(|k| (table.y[k][2] - eq_end.y[2]).abs())
            .fold(0.0, f64::max)
    };
    // Windows longer than the swing period 2 pi sqrt(l / g) = 4.5 s.
    let first = amplitude(r.t_end(), r.t_end() + 4.7);
    let second = amplitude(r.t_end() + 4.7, r.t_end() + 9.4);
    let travel = (eq_end.y[2] - table.y[0][2]).abs();
    println!(
        "fixed trolley: x_p travels {:.2} mm, then swings by {:.3} mm and {:.3} mm",
        travel * 1e3,
        first * 1e3,
        second * 1e3
    );
    assert!(first < travel, "swing {first} against travel {travel}");
    assert!(
        second <= 1.001 * first,
        "the swing grows: {first} -> {second}"
    );
    assert!(second > 0.5 * first, "BDF must not damp the swing away");
    // Tilting shifts the centre of gravity sideways, as in S1.
    assert!(travel > 1e-3);
    let e = open_loop_error(&model, &table, &r);
    let lag = hold_lag(&table, &r);
    println!("fixed trolley, open loop on u_d: largest output error {e:e} (hold lag {lag:e})");
    assert!(e < 1.2 * lag, "open-loop error {e}");
}

#[test]
fn synchronous_cables_rest_to_rest_move() {
    let p = CableRobotParams::default();
    let model = SynchronousCables::new(p);
    let guess = Vector4::new(16.0, 5.35, 16.0, 5.53);
    // One metre sideways and 0.3 m up in 5 s.
    let r = RestToRest::new(Vector2::new(16.0, 5.53), Vector2::new(17.0, 5.23), 0.0, 5.0);
    let table = solve_inverse(&model, &r, &guess, 0.0, 7.0, &InverseSettings::default()).unwrap();
    check_consistency(&model, &table, &r);
    let eq_end = static_equilibrium(&model, &r.zf, &guess).unwrap();
    let last = table.len() - 1;
    assert!((table.y[last] - eq_end.y).amax() < 1e-9);
    assert!((table.u[last] - eq_end.u).amax() < 1e-9);
    // The trolley leads the platform while it accelerates.
    let k = 100; // t = 1 s, accelerating towards +x
    assert!(r.jet(1.0).d[2][0] > 0.0 && table.y[k][0] > table.y[k][2]);
    let e = open_loop_error(&model, &table, &r);
    let lag = hold_lag(&table, &r);
    println!("synchronous cables, open loop on u_d: largest output error {e:e} (hold lag {lag:e})");
    assert!(e < 1.2 * lag, "open-loop error {e}");
}

#[test]
fn settings_that_cannot_work_are_refused() {
    // A reference with another number of outputs than the model's inputs
    // is a type error now (`RestToRest<2>` is no `OutputTrajectory<3>`),
    // no longer a run-time refusal.
    let model = CableRobot::new(CableRobotParams::default());
    let (guess, _) = consistent_state(&model, &StartPose::default()).unwrap();
    let s = InverseSettings::default();
    let bad = InverseSettings { order: 7, ..s };
    assert!(matches!(
        solve_inverse(
            &model,
            &RestToRest::constant(Vector3::new(16.0, 5.53, 0.0)),
            &guess,
            0.0,
            1.0,
            &bad
        ),
        Err(InverseError::Settings(_))
    ));
}

#[test]
fn a_reference_already_moving_at_t0_starts_from_its_rest_before() {
    let model = CableRobot::new(CableRobotParams::default());
    let (guess, _) = consistent_state(&model, &StartPose::default()).unwrap();
    let r = RestToRest::new(
        Vector3::new(16.0, 5.53, 0.0),
        Vector3::new(16.5, 5.53, 0.0),
        0.0,
        3.0,
    );
    let s = InverseSettings::default();
    let whole = solve_inverse(&model, &r, &guess, 0.0, 4.0, &s).unwrap();
    let late = solve_inverse(&model, &r, &guess, 1.0, 4.0, &s).unwrap();
    assert_eq!(late.len(), 301);
    assert!((late.t0 - 1.0).abs() < 1e-15);
    for k in 0..late.len() {
        assert!((late.y[k] - whole.y[k + 100]).amax() < 1e-12);
        assert!((late.u[k] - whole.u[k + 100]).amax() < 1e-9);
    }
}
