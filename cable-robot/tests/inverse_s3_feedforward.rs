//! Scenario S3 (paper Fig. 7): the inverse model of the full cable robot for
//! the straight line from `[4, 4, 0]` to `[6, 6, 0]` in 10 s, checked for
//! consistency, smoothness and physics, and validated by driving the exact
//! model open loop with the feedforward.

use cable_robot::sensors::sway_angle;
use cable_robot::{CableRobot, CableRobotParams};
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse_with_stats, InverseSettings, InverseTable};
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::reference::{OutputTrajectory, RestToRest};
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;

#[path = "support/s3.rs"]
mod s3;

fn s3_reference() -> RestToRest<3> {
    s3::reference()
}

fn start_guess(model: &CableRobot) -> SVector<f64, 6> {
    s3::start_coordinates(model)
}

fn s3_table(settings: &InverseSettings) -> InverseTable<6, 2, 3> {
    let model = CableRobot::new(CableRobotParams::default());
    let t = std::time::Instant::now();
    let (table, stats) = solve_inverse_with_stats(
        &model,
        &s3_reference(),
        &start_guess(&model),
        0.0,
        20.0,
        settings,
    )
    .unwrap();
    println!("S3 table in {:?}: {stats:?}", t.elapsed());
    table
}

fn second_difference(v: &[SVector<f64, 3>], k: usize) -> f64 {
    (v[k + 1] - v[k] * 2.0 + v[k - 1]).amax()
}

fn fourth_difference(v: &[SVector<f64, 3>], k: usize) -> f64 {
    (v[k + 2] - v[k + 1] * 4.0 + v[k] * 6.0 - v[k - 1] * 4.0 + v[k - 2]).amax()
}

#[test]
fn table_covers_the_grid_and_starts_and_ends_in_equilibrium() {
    let model = CableRobot::new(CableRobotParams::default());
    let table = s3_table(&InverseSettings::default());
    assert_eq!(table.len(), 2001);
    assert!((table.t_end() - 20.0).abs() < 1e-12);
    let r = s3_reference();
    for (t, k0) in [(0.0, 0), (10.0, 1000)] {
        let eq = static_equilibrium(&model, r.jet(t).value(), &start_guess(&model)).unwrap();
        // Before the move and from its end on, the desired trajectory rests
        // in the static equilibrium with the input that holds it.
        for k in (k0..table.len())
            .step_by(100)
            .take(if k0 == 0 { 1 } else { 11 })
        {
            assert!((table.y[k] - eq.y).amax() < 1e-9, "y at {}", table.time(k));
            assert!(table.yd[k].amax() < 1e-9, "y' at {}", table.time(k));
            assert!((table.lambda[k] - eq.lambda).amax() < 1e-7);
            assert!((table.u[k] - eq.u).amax() < 1e-9, "u at {}", table.time(k));
        }
    }
    // Lookup by time: zero-order hold on the grid.
    let s = table.sample(5.004);
    assert_eq!(s.y, table.y[500]);
    assert_eq!(table.sample(5.01).u, table.u[501]);
    assert_eq!(table.sample(99.0).u, table.u[2000]);
    assert_eq!(
        table.state::<12>(500).fixed_rows::<6>(6).into_owned(),
        table.yd[500]
    );
}

#[test]
fn desired_trajectory_is_consistent() {
    let model = CableRobot::new(CableRobotParams::default());
    let table = s3_table(&InverseSettings::default());
    let r = s3_reference();
    let (mut c_max, mut cv_max, mut h_max, mut hv_max, mut ca_max, mut dyn_max) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..table.len() {
        let (y, yd, ydd) = (&table.y[k], &table.yd[k], &table.ydd[k]);
        let jet = r.jet(table.time(k));
        let cj = model.constraint_jacobian(y);
        c_max = c_max.max(model.constraints(y).amax());
        cv_max = cv_max.max((cj * yd).amax());
        // Outputs x_p, z_p, delta_p are y[3..6].
        h_max = h_max.max((y.fixed_rows::<3>(3) - jet.d[0]).amax());
        hv_max = hv_max.max((yd.fixed_rows::<3>(3) - jet.d[1]).amax());
        ca_max = ca_max.max((cj * ydd + model.convective(y, yd)).amax());
        // Eq. 1 with the tabulated multipliers and input.
        let res = model.mass_matrix(y) * ydd
            - model.forces(y, yd)
            - cj.transpose() * table.lambda[k]
            - model.input_matrix(y) * table.u[k];
        dyn_max = dyn_max.max(res.amax());
    }
    println!("|c| {c_max:e} |C y'| {cv_max:e} |h - z_d| {h_max:e} |H y' - z_d'| {hv_max:e}");
    println!("|C y'' + Cdot y'| {ca_max:e} |Eq. 1| {dyn_max:e} N");
    assert!(c_max < 1e-9, "constraints {c_max:e} m");
    assert!(cv_max < 1e-9, "velocity constraints {cv_max:e} m/s");
    assert!(h_max < 1e-9, "outputs {h_max:e}");
    assert!(hv_max < 1e-9, "output velocities {hv_max:e}");
    assert!(ca_max < 1e-7, "acceleration constraints {ca_max:e}");
    // The drive rows carry k u ~ 1e4 N, and the difference formula turns
    // 1e-15 m of position round-off into m alpha_0^2 / h^2 * 1e-15 m ~ 1e-6 N
    // there (3e-11 m/s of input).
    assert!(dyn_max < 1e-5, "equations of motion {dyn_max:e} N");
}

#[test]
fn feedforward_is_smooth_and_converged() {
    let table = s3_table(&InverseSettings::default());
    let n = table.len();
    // The exact u_d is C^infinity inside the move, and its first derivative
    // jumps at t = 0 and t = 10 s (the law is C^4; u_s ~ s' + (m_s/k_s) s''
    // with s ~ x_p + (l/g) x_p'' needs the fifth derivative of z_d there,
    // which jumps by 2 m * 15120 / (10 s)^5 = 0.30 m/s^5; (m_s/k_s)(l/g) is at
    // most 0.05 s * 0.6 s^2, so u' jumps by at most 0.009 m/s^2). The second
    // difference is then bounded by dt^2 max|u''| + dt * 0.009 m/s^2, about
    // 1e-4 m/s; chattering from the Newton iteration would exceed it.
    let d2: f64 = (1..n - 1)
        .map(|k| second_difference(&table.u, k))
        .fold(0.0, f64::max);
    println!("largest second difference of u_d: {d2:e} m/s");
    assert!(d2 < 2e-4, "second difference of u_d {d2:e}");
    // Away from the two kinks the fourth difference is dt^4 |u''''| ~ 1e-8;
    // noise of the Newton iteration at the 1e-7 level would show here.
    let d4: f64 = (2..n - 2)
        .filter(|&k| {
            let t = table.time(k);
            t.abs() > 0.05 && (t - 10.0).abs() > 0.05
        })
        .map(|k| fourth_difference(&table.u, k))
        .fold(0.0, f64::max);
    println!("largest fourth difference of u_d away from the ends: {d4:e} m/s");
    assert!(d4 < 1e-7, "fourth difference of u_d {d4:e}");
    // Halving the internal step leaves the result where it is.
    let fine = s3_table(&InverseSettings {
        substeps: 8,
        ..InverseSettings::default()
    });
    let du = (0..n)
        .map(|k| (table.u[k] - fine.u[k]).amax())
        .fold(0.0, f64::max);
    let dv = (0..n)
        .map(|k| (table.yd[k] - fine.yd[k]).amax())
        .fold(0.0, f64::max);
    println!("change with half the step: u_d {du:e} m/s, y'_d {dv:e}");
    assert!(du < 1e-5 && dv < 1e-6);
}

#[test]
fn trolley_leads_and_the_cables_sway_while_the_platform_stays_level() {
    let p = CableRobotParams::default();
    let table = s3_table(&InverseSettings::default());
    let r = s3_reference();
    let x_acc_max = (0..table.len())
        .map(|k| r.jet(table.time(k)).d[2][0].abs())
        .fold(0.0, f64::max);
    let mut sway_max: f64 = 0.0;
    let mut tilt_max: f64 = 0.0;
    let mut lead_checked = 0;
    for k in 0..table.len() {
        let t = table.time(k);
        let y = &table.y[k];
        let jet = r.jet(t);
        let (xdd, zdd) = (jet.d[2][0], jet.d[2][1]);
        // delta_p is a prescribed output here (z_d = [x_p, z_p, 0]).
        tilt_max = tilt_max.max(y[5].abs());
        // Horizontal balance of the level platform on two cables of equal
        // length L: m_p x_p'' = (lambda_1 + lambda_2) (s - x_p) / L, so the
        // trolley is ahead of the platform exactly when it accelerates.
        let lead = y[0] - y[3];
        if xdd.abs() > 0.01 * x_acc_max {
            assert_eq!(lead.signum(), xdd.signum(), "trolley lead at t = {t}");
            lead_checked += 1;
        }
        let l = y[1];
        let lhs = p.m_p * xdd;
        let rhs = (table.lambda[k][0] + table.lambda[k][1]) * lead / l;
        assert!(
            (lhs - rhs).abs() < 1e-6,
            "horizontal balance at {t}: {lhs} vs {rhs}"
        );
        // The parallel cables pull the platform along m_p (a - g) (z down),
        // so the line from the trolley down to the platform points along
        // (-x_p'', g - z_p''): tan(phi) = -x_p'' / (g - z_p'').
        let phi = sway_angle(&p, y);
        let expected = (-xdd).atan2(p.g - zdd);
        assert!(
            (phi - expected).abs() < 1e-9,
            "sway at {t}: {phi} vs {expected}"
        );
        sway_max = sway_max.max(phi.abs());
        if t >= 10.0 {
            assert!(
                phi.abs() < 1e-9,
                "at rest the cables hang vertically (t = {t})"
            );
        }
    }
    println!(
        "largest sway of the cables {:.3} deg, largest tilt of the platform {:.2e} deg",
        sway_max.to_degrees(),
        tilt_max.to_degrees()
    );
    // Most of the 1000 grid points of the move have a clear acceleration.
    assert!(lead_checked > 800, "{lead_checked} points checked");
    assert!(tilt_max < 1e-12);
    assert!(sway_max.to_degrees() > 0.3);
}

#[test]
fn exact_model_driven_open_loop_follows_the_line() {
    let table = s3_table(&InverseSettings::default());
    let model = CableRobot::new(CableRobotParams::default());
    // The consistent start state is the table's first point, at rest.
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, table.y[0], table.yd[0]);
    let reference = s3_reference();
    let (mut worst, mut worst_t, mut tilt): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 0..table.len() - 1 {
        // Zero-order hold over each 10 ms step.
        sim.advance(&table.u[k], table.dt).unwrap();
        let t = table.time(k + 1);
        let z = reference.jet(t).d[0];
        let e = ((sim.y[3] - z[0]).powi(2) + (sim.y[4] - z[1]).powi(2)).sqrt();
        if e > worst {
            worst = e;
            worst_t = t;
        }
        tilt = tilt.max(sim.y[5].abs());
    }
    println!(
        "open loop on u_d: largest platform position error {:.3} mm at t = {worst_t:.2} s, \
         largest tilt {:.2e} deg",
        worst * 1e3,
        tilt.to_degrees()
    );
    assert!(worst < 5e-3, "open-loop tracking error {worst} m");
    // What remains is the hold: u_d(t_k) held over [t_k, t_k + dt) acts dt/2
    // late on average, so the platform lags by dt/2 times its speed, at most
    // 0.005 s * sqrt(2) * 2 m * 630 / 256 / 10 s = 3.48 mm at mid-move.
    let speed = 2f64.sqrt() * 2.0 * 630.0 / 256.0 / 10.0;
    assert!(
        worst < 1.05 * 0.5 * table.dt * speed,
        "more than the hold lag: {worst}"
    );
}
