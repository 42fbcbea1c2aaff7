//! The inverse model of the full cable robot marched one grid step at a
//! time: the marcher reproduces the tabulated S3 feedforward to the last
//! bit, and carries on consistently when the move is retargeted in
//! mid-course.

use cable_robot::{CableRobot, CableRobotParams};
use mbs_numerics::dual::jacobian;
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseMarcher, InverseSample, InverseSettings};
use mbs_numerics::model::{MultibodyModel, OutputModel};
use mbs_numerics::reference::{Move, OutputTrajectory, RestToRest};
use nalgebra::{SVector, Vector3};
use num_dual::DualSVec64;

#[path = "support/s3.rs"]
mod s3;

fn s3_reference() -> RestToRest<3> {
    s3::reference()
}

fn start_guess(model: &CableRobot) -> SVector<f64, 6> {
    s3::start_coordinates(model)
}

fn same_bits<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>) -> bool {
    a.iter()
        .zip(b.iter())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn marcher_reproduces_the_s3_table_bit_for_bit() {
    let model = CableRobot::new(CableRobotParams::default());
    let r = s3_reference();
    let guess = start_guess(&model);
    let s = InverseSettings::default();
    let table = solve_inverse(&model, &r, &guess, 0.0, 20.0, &s).unwrap();
    assert_eq!(table.len(), 2001);

    let mut marcher = InverseMarcher::at_rest(&model, r.jet(0.0).value(), &guess, 0.0, &s).unwrap();
    let mut compared = 0;
    for k in 0..table.len() {
        let sample = if k == 0 {
            *marcher.sample()
        } else {
            marcher.step(&model, &r).unwrap()
        };
        let row = table.at_index(k);
        assert!((sample.t - row.t).abs() < 1e-9, "time at {k}");
        assert!(same_bits(&sample.y, &row.y), "y at {}", row.t);
        assert!(same_bits(&sample.yd, &row.yd), "y' at {}", row.t);
        assert!(same_bits(&sample.ydd, &row.ydd), "y'' at {}", row.t);
        assert!(
            same_bits(&sample.lambda, &row.lambda),
            "lambda at {}",
            row.t
        );
        assert!(same_bits(&sample.u, &row.u), "u at {}", row.t);
        compared += 1;
    }
    assert_eq!(compared, 2001);
    assert!((marcher.time() - 20.0).abs() < 1e-9);
    // The same law as a `Move` (equal to `RestToRest` to the bit) gives the
    // same march.
    let m = Move::rest_to_rest(r.z0, r.zf, r.t_start, r.duration);
    let mut again = InverseMarcher::at_rest(&model, &r.z0, &guess, 0.0, &s).unwrap();
    for k in 1..table.len() {
        let sample = again.step(&model, &m).unwrap();
        assert!(
            same_bits(&sample.u, &table.u[k]),
            "u along the Move at {}",
            sample.t
        );
    }
}

/// Marches `marcher` along `first` up to the grid point at `t_switch`, then
/// along `first` retargeted there by `retarget`, up to `t_end`; returns the
/// grid points (from the start) with the reference each was computed for.
fn march_with_switch(
    model: &CableRobot,
    mut marcher: InverseMarcher<6, 2, 3>,
    first: Move<3>,
    t_switch: f64,
    t_end: f64,
    retarget: impl Fn(&Move<3>, f64) -> Move<3>,
) -> (Vec<InverseSample<6, 2, 3>>, Move<3>) {
    let mut reference = first;
    let mut switched = false;
    let mut out = vec![*marcher.sample()];
    while marcher.time() < t_end - 1e-9 {
        if !switched && marcher.time() > t_switch - 1e-9 {
            // Retargeted at the current grid time, from the move's jet
            // there; the marcher carries on with its history.
            reference = retarget(&reference, marcher.time());
            switched = true;
        }
        out.push(marcher.step(model, &reference).unwrap());
    }
    assert!(switched);
    (out, reference)
}

#[test]
fn a_move_retargeted_in_mid_course_stays_consistent_and_ends_in_equilibrium() {
    let model = CableRobot::new(CableRobotParams::default());
    let guess = start_guess(&model);
    let s = InverseSettings::default();
    let first = Move::rest_to_rest(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    );
    let target = Vector3::new(5.0, 4.5, 0.0);
    let marcher = InverseMarcher::at_rest(&model, first.start().value(), &guess, 0.0, &s).unwrap();
    let (samples, second) = march_with_switch(&model, marcher, first, 6.0, 20.0, |m, t| {
        m.retarget(t, target, 10.0)
    });
    assert_eq!(samples.len(), 2001);
    assert!((second.t_start() - 6.0).abs() < 1e-9);
    assert!((second.t_end() - 16.0).abs() < 1e-9);
    // The reference actually used at each grid point.
    let reference = |t: f64| {
        if t < second.t_start() {
            first.jet(t)
        } else {
            second.jet(t)
        }
    };

    let (mut c_max, mut cv_max, mut h_max, mut hv_max, mut dyn_max, mut l_min) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, f64::INFINITY);
    for p in &samples {
        let (y, yd, ydd) = (&p.y, &p.yd, &p.ydd);
        let jet = reference(p.t);
        let cj = model.constraint_jacobian(y);
        let (h, hj) = jacobian(|x: &SVector<DualSVec64<6>, 6>| model.outputs(x), y);
        let res = model.mass_matrix(y) * ydd
            - model.forces(y, yd)
            - cj.transpose() * p.lambda
            - model.input_matrix(y) * p.u;
        let errs = [
            model.constraints(y).amax(),
            (cj * yd).amax(),
            (h - jet.d[0]).amax(),
            (hj * yd - jet.d[1]).amax(),
            res.amax(),
        ];
        assert!(errs[0] < 1e-9, "c at {}: {:e}", p.t, errs[0]);
        assert!(errs[1] < 1e-9, "C y' at {}: {:e}", p.t, errs[1]);
        assert!(errs[2] < 1e-9, "h at {}: {:e}", p.t, errs[2]);
        assert!(errs[3] < 1e-9, "H y' at {}: {:e}", p.t, errs[3]);
        assert!(errs[4] < 1e-5, "Eq. 1 at {}: {:e} N", p.t, errs[4]);
        assert!(p.lambda.min() > 0.0, "cables stay taut at {}", p.t);
        c_max = c_max.max(errs[0]);
        cv_max = cv_max.max(errs[1]);
        h_max = h_max.max(errs[2]);
        hv_max = hv_max.max(errs[3]);
        dyn_max = dyn_max.max(errs[4]);
        l_min = l_min.min(p.lambda.min());
    }
    println!(
        "retargeted at 6 s: |c| {c_max:e} |C y'| {cv_max:e} |h - z_d| {h_max:e} \
         |H y' - z_d'| {hv_max:e} |Eq. 1| {dyn_max:e} N, smallest tension {l_min:.1} N"
    );

    // No jump in u_d at the switch: the steps near 6 s are no larger than
    // three times the largest step in the second before.
    let (before, near) = step_sizes(&samples, 600);
    println!("u_d steps: largest in [5, 6) s {before:e}, largest in [5.95, 6.1] s {near:e} m/s");
    assert!(
        near <= 3.0 * before,
        "u_d jumps at the switch: {near:e} against {before:e}"
    );

    // At the end the robot rests in the static equilibrium at the new target.
    let eq = static_equilibrium(&model, &target, &guess).unwrap();
    let last = samples.last().unwrap();
    assert!((last.t - 20.0).abs() < 1e-9);
    let (ey, eu) = ((last.y - eq.y).amax(), (last.u - eq.u).amax());
    println!("at 20 s: |y - y_eq| {ey:e} m, |u - u_eq| {eu:e} m/s");
    assert!(ey < 1e-9, "y at the end: {ey:e}");
    assert!(eu < 1e-9, "u at the end: {eu:e}");
    assert!(last.yd.amax() < 1e-9);
}

/// Largest `|u(k+1) - u(k)|` over the second before grid point `k_s`, and
/// over `k_s - 5 ..= k_s + 10`.
fn step_sizes(samples: &[InverseSample<6, 2, 3>], k_s: usize) -> (f64, f64) {
    let step = |k: usize| (samples[k + 1].u - samples[k].u).amax();
    let before = (k_s - 100..k_s).map(step).fold(0.0, f64::max);
    let near = (k_s - 5..=k_s + 10).map(step).fold(0.0, f64::max);
    (before, near)
}

#[test]
fn the_jump_check_sees_a_switch_that_drops_the_fourth_derivative() {
    // The same switch from the jet with z'''' set to zero: the fourth
    // derivative of z_d, on which u_d depends directly, jumps.
    let model = CableRobot::new(CableRobotParams::default());
    let guess = start_guess(&model);
    let s = InverseSettings::default();
    let first = Move::rest_to_rest(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    );
    let marcher = InverseMarcher::at_rest(&model, first.start().value(), &guess, 0.0, &s).unwrap();
    let (samples, _) = march_with_switch(&model, marcher, first, 6.0, 6.5, |m, t| {
        let mut jet = m.jet(t);
        jet.d[4] = SVector::zeros();
        Move::new(&jet, t, Vector3::new(5.0, 4.5, 0.0), 10.0)
    });
    let (before, near) = step_sizes(&samples, 600);
    println!("dropped z'''': u_d steps, largest in [5, 6) s {before:e}, near 6 s {near:e} m/s");
    assert!(near > 3.0 * before);
}
