//! The degree-9 [`Move`] from an arbitrary jet to a target at rest: its ten
//! boundary conditions in closed form, its agreement with [`RestToRest`]
//! from rest, its derivatives against finite differences, and a retarget in
//! mid-move that keeps the reference four times continuously
//! differentiable.

use mbs_numerics::reference::{Move, OutputJet, OutputTrajectory, RestToRest, Switch};
use nalgebra::{SVector, Vector3};

fn uniform(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// A moving jet with every derivative of every output nonzero.
fn moving_jet(seed: u64) -> OutputJet<3> {
    let mut s = seed;
    let d = std::array::from_fn(|k| {
        SVector::<f64, 3>::from_fn(|_, _| {
            let x = uniform(&mut s);
            // Keep clear of zero: |x| in [0.2, 1], scaled per order.
            let x = x.signum() * (0.2 + 0.8 * x.abs());
            if k == 0 {
                3.0 * x
            } else {
                x
            }
        })
    });
    OutputJet { d }
}

/// The natural size of the `n`-th time derivative of a move from `start` to
/// `target` in `duration`: `|z_f - z_0| / T^n + sum_k |z^(k)| T^(k - n)`.
fn scale(start: &OutputJet<3>, target: &Vector3<f64>, duration: f64, n: usize) -> f64 {
    let span = (target - start.d[0]).amax() / duration.powi(n as i32);
    span + (1..=4)
        .map(|k| start.d[k].amax() * duration.powi(k as i32 - n as i32))
        .sum::<f64>()
}

#[test]
fn move_from_a_moving_jet_meets_its_ten_boundary_conditions() {
    let start = moving_jet(0x9e37_79b9_7f4a_7c15);
    let target = Vector3::new(-0.4, 1.9, 0.6);
    let (t_start, duration) = (1.7, 2.5);
    let m = Move::new(&start, t_start, target, duration);
    assert!(start.d[1..]
        .iter()
        .all(|d| d.iter().all(|x| x.abs() >= 0.2)));
    assert_eq!(
        m.rest_until(),
        f64::NEG_INFINITY,
        "a moving start never rests"
    );

    // At the start: the start jet, all five orders.
    let j = m.jet(t_start);
    let mut worst_start: f64 = 0.0;
    for n in 0..=4 {
        let err = (j.d[n] - start.d[n]).amax() / scale(&start, &target, duration, n);
        worst_start = worst_start.max(err);
        assert!(
            err <= 1e-12,
            "order {n} at the start: relative error {err:e}"
        );
    }
    // At the end and after it: the target, at rest.
    let mut worst_end: f64 = 0.0;
    for t in [
        m.t_end(),
        m.t_end() + 1e-9,
        m.t_end() + 0.3,
        m.t_end() + 100.0,
    ] {
        let j = m.jet(t);
        for n in 0..=4 {
            let off = if n == 0 { target } else { SVector::zeros() };
            let err = (j.d[n] - off).amax() / scale(&start, &target, duration, n);
            worst_end = worst_end.max(err);
            assert!(err <= 1e-12, "order {n} at t = {t}: relative error {err:e}");
        }
    }
    println!("boundary conditions: start {worst_start:e}, end {worst_end:e} (relative)");
    // The start is really moving, and the move really gets somewhere.
    assert!((m.jet(t_start + 0.5 * duration).d[0] - start.d[0]).amax() > 0.1);
}

#[test]
fn move_from_rest_is_the_rest_to_rest_law_to_the_last_bit() {
    let z0 = Vector3::new(4.0, 4.0, 0.0);
    let zf = Vector3::new(6.0, 6.0, 0.0);
    for (t_start, duration) in [(0.0, 10.0), (1.3, 2.7), (-0.25, 0.7), (5.0, 0.0)] {
        let m = Move::rest_to_rest(z0, zf, t_start, duration);
        let r = RestToRest::new(z0, zf, t_start, duration);
        assert_eq!(m.rest_until().to_bits(), r.rest_until().to_bits());
        let mut points = 0;
        for i in -200..=1400 {
            let t = t_start + i as f64 * 0.01;
            let (a, b) = (m.jet(t), r.jet(t));
            for n in 0..=4 {
                for (x, y) in a.d[n].iter().zip(b.d[n].iter()) {
                    assert_eq!(x.to_bits(), y.to_bits(), "order {n} at t = {t}");
                }
            }
            points += 1;
        }
        assert_eq!(points, 1601);
    }
    let (a, b) = (Move::constant(zf), RestToRest::constant(zf));
    assert_eq!(a.jet(3.0), b.jet(3.0));
    assert_eq!(a.rest_until(), b.rest_until());
}

#[test]
fn move_derivatives_agree_with_central_differences() {
    // d^n z / dt^n against (d^(n-1) z(t + e) - d^(n-1) z(t - e)) / 2e for
    // n = 1..4, relative to the scale of order n. The formula's error is
    // e^2 / 6 |z^(n+2)|, and the high derivatives of the degree-9
    // polynomial are large (the law alone has sigma^(6)(0) = -302400, so
    // |z^(6)| ~ 3e5 |z_f - z_0| / T^6): for the 0.8 s move and e = 1e-5 s
    // this is ~1e-5 of the scale of order 4 and ~3e-7 of order 3. Round-off
    // of the jet, ~1e-12 of its scale, divided by e, is ~1e-7 of order n.
    // Tolerances, by order 1..4: 1e-8, 1e-7, 2e-6, 5e-5 (a mis-scaled
    // derivative, e.g. a missing power of T, is off by O(1)).
    let e = 1e-5;
    let tol = [0.0, 1e-8, 1e-7, 2e-6, 5e-5];
    let mut worst = [0.0f64; 5];
    for (seed, t_start, duration) in [(1u64, 0.0, 2.5), (0xdead_beef, 3.0, 0.8), (77, -1.0, 7.0)] {
        let start = moving_jet(seed);
        let target = Vector3::new(0.3, -1.2, 2.2);
        let moving = Move::new(&start, t_start, target, duration);
        let at_rest = Move::rest_to_rest(start.d[0], target, t_start, duration);
        for m in [moving, at_rest] {
            for i in 0..=40 {
                // Inside the move, and after it (held at rest).
                let tau = 0.01 + 0.98 * i as f64 / 40.0;
                let t = t_start + tau * duration * if i == 40 { 1.2 } else { 1.0 };
                let (j, jp, jm) = (m.jet(t), m.jet(t + e), m.jet(t - e));
                for n in 1..=4 {
                    let fd = (jp.d[n - 1] - jm.d[n - 1]) / (2.0 * e);
                    let err = (fd - j.d[n]).amax() / scale(m.start(), &target, duration, n);
                    worst[n] = worst[n].max(err);
                    assert!(
                        err < tol[n],
                        "order {n} at tau = {tau}: fd {fd} analytic {}",
                        j.d[n]
                    );
                }
            }
        }
    }
    println!(
        "central differences, worst relative error by order 1..4: {:e} {:e} {:e} {:e}",
        worst[1], worst[2], worst[3], worst[4]
    );
}

/// `|d^k z(t_s + h) - d^k z(t_s - h)|` for `k = 0..=4`.
fn jumps<R: OutputTrajectory<3>>(r: &R, t_s: f64, h: f64) -> [f64; 5] {
    let (a, b) = (r.jet(t_s + h), r.jet(t_s - h));
    std::array::from_fn(|k| (a.d[k] - b.d[k]).amax())
}

/// Whether orders `0..=4` of `r` are continuous at `t_s`, judged by finite
/// differences on the grids `h = 1e-2 .. 1e-5`: across `t_s` each order
/// changes by no more than the grid size times the largest next-higher
/// derivative near `t_s` (mean value theorem; for order 4 the fifth
/// derivative is estimated by one-sided difference quotients on either
/// side), and the change shrinks in proportion to `h` (a jump would not).
struct Continuity {
    /// The first order that fails.
    first_jump: Option<usize>,
    /// Largest change across `t_s` over its mean-value bound (1 at most).
    bound_used: f64,
    /// Largest ratio of the changes on successive grids (0.1 for a
    /// continuous order, 1 for a jump; 0.2 at most).
    shrink: f64,
}

fn continuity<R: OutputTrajectory<3>>(r: &R, t_s: f64) -> Continuity {
    let hs = [1e-2, 1e-3, 1e-4, 1e-5];
    let mut c = Continuity {
        first_jump: None,
        bound_used: 0.0,
        shrink: 0.0,
    };
    for k in 0..=4 {
        let mut last: Option<f64> = None;
        for &h in &hs {
            let jump = jumps(r, t_s, h)[k];
            let sup = if k < 4 {
                // sup |d^(k+1) z| over [t_s - h, t_s + h], sampled.
                (-20..=20)
                    .map(|i| r.jet(t_s + h * i as f64 / 20.0).d[k + 1].amax())
                    .fold(0.0, f64::max)
            } else {
                let d4 = |t: f64| r.jet(t).d[4];
                let left = (d4(t_s - h) - d4(t_s - 2.0 * h)).amax() / h;
                let right = (d4(t_s + 2.0 * h) - d4(t_s + h)).amax() / h;
                1.5 * left.max(right)
            };
            let bound = 2.0 * h * sup * 1.05 + 1e-13;
            c.bound_used = c.bound_used.max(jump / bound);
            let mut ok = jump <= bound;
            if let Some(prev) = last {
                c.shrink = c.shrink.max(jump / (prev + 1e-13));
                ok &= jump <= 0.2 * prev + 1e-13;
            }
            if !ok && c.first_jump.is_none() {
                c.first_jump = Some(k);
            }
            last = Some(jump);
        }
        if c.first_jump.is_some() {
            break;
        }
    }
    c
}

#[test]
fn retarget_in_mid_move_keeps_four_derivatives_continuous() {
    let s3 = Move::rest_to_rest(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    );
    let moving = Move::new(&moving_jet(5), 0.0, Vector3::new(1.0, 2.0, -0.5), 4.0);
    for (m1, t_s, z2, t2) in [
        (s3, 6.0, Vector3::new(5.0, 4.5, 0.0), 10.0),
        (s3, 2.5, Vector3::new(4.0, 4.0, 0.0), 3.0),
        (moving, 1.3, Vector3::new(-1.0, 0.5, 0.5), 2.0),
    ] {
        let m2 = m1.retarget(t_s, z2, t2);
        assert_eq!(m2.t_start(), t_s);
        assert_eq!(m2.target(), &z2);
        // At the switch both moves have the same jet, all five orders.
        let (a, b) = (m1.jet(t_s), m2.jet(t_s));
        for n in 0..=4 {
            let err = (a.d[n] - b.d[n]).amax() / scale(&a, &z2, t2, n);
            assert!(err <= 1e-12, "order {n} at the switch: {err:e}");
        }
        assert!(!a.is_at_rest(), "the switch is in mid-move");

        // The reference that follows m1 until t_s and m2 from there.
        let combined = Switch::retarget(m1, t_s, z2, t2);
        assert_eq!(combined.after, m2);
        assert_eq!(combined.jet(t_s - 0.01), m1.jet(t_s - 0.01));
        assert_eq!(combined.jet(t_s + 0.01), m2.jet(t_s + 0.01));
        assert_eq!(combined.rest_until(), m1.rest_until());
        let c = continuity(&combined, t_s);
        println!(
            "switch at {t_s} s: changes across it at most {:.2} of the mean-value bound, \
             shrinking by at most {:.3} per tenfold finer grid",
            c.bound_used, c.shrink
        );
        assert_eq!(
            c.first_jump,
            None,
            "switch at {t_s}: jumps {:?} (h = 1e-5)",
            jumps(&combined, t_s, 1e-5)
        );
        // The fifth derivative may jump: one-sided quotients of z''''.
        let h = 1e-5;
        let d4 = |t: f64| combined.jet(t).d[4];
        let left = (d4(t_s) - d4(t_s - h)) / h;
        let right = (d4(t_s + h) - d4(t_s)) / h;
        println!(
            "switch at {t_s} s: jumps of orders 0..4 over 2e-5 s {:?}, fifth derivative {:.3e} -> {:.3e}",
            jumps(&combined, t_s, h),
            left.amax(),
            right.amax()
        );
        assert!(
            (right - left).amax() > 1e-3 * scale(&a, &z2, t2, 5),
            "the new target changes the fifth derivative"
        );

        // The check sees a switch that drops a derivative: from the jet of
        // m1 with z'''' (then z''') set to zero.
        for dropped in [4, 3] {
            let mut jet = m1.jet(t_s);
            jet.d[dropped] = SVector::zeros();
            let bad = Switch {
                before: m1,
                after: Move::new(&jet, t_s, z2, t2),
            };
            assert_eq!(
                continuity(&bad, t_s).first_jump,
                Some(dropped),
                "dropping order {dropped}"
            );
        }
    }
}
