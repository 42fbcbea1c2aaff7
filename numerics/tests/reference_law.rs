//! The degree-9 rest-to-rest law of scenario S3 and its time derivatives.

use mbs_numerics::reference::{sigma, OutputTrajectory, RestToRest};
use nalgebra::{Vector2, Vector3};

/// `d^k/dtau^k` of `sum c_p tau^p`, written out independently of the library.
fn poly_derivative(coeffs: &[f64], k: usize, tau: f64) -> f64 {
    coeffs
        .iter()
        .enumerate()
        .filter(|(p, _)| *p >= k)
        .map(|(p, c)| {
            let falling: f64 = (0..k).map(|i| (p - i) as f64).product();
            c * falling * tau.powi((p - k) as i32)
        })
        .sum()
}

const LAW: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.0, 126.0, -420.0, 540.0, -315.0, 70.0];

#[test]
fn ends_are_zero_and_one() {
    assert_eq!(sigma(0.0)[0], 0.0);
    assert!((sigma(1.0)[0] - 1.0).abs() < 1e-12);
    assert!(
        (sigma(0.5)[0] - 0.5).abs() < 1e-12,
        "the law is point-symmetric about 1/2"
    );
}

#[test]
fn derivatives_one_to_four_vanish_at_both_ends() {
    for k in 1..=4 {
        // Analytic: the polynomial's own derivatives at tau = 0 and 1.
        assert_eq!(poly_derivative(&LAW, k, 0.0), 0.0, "order {k} at 0");
        assert!(poly_derivative(&LAW, k, 1.0).abs() < 1e-9, "order {k} at 1");
        // The library's evaluation of them.
        assert!(sigma(0.0)[k].abs() < 1e-12, "library, order {k} at 0");
        assert!(sigma(1.0)[k].abs() < 1e-9, "library, order {k} at 1");
    }
    // The fifth derivative does not vanish: the law is exactly C^4 at its ends.
    assert!(poly_derivative(&LAW, 5, 0.0).abs() > 1e3);
}

#[test]
fn library_matches_the_polynomial_inside() {
    for i in 1..100 {
        let tau = i as f64 / 100.0;
        let s = sigma(tau);
        for (k, sk) in s.iter().enumerate() {
            let exact = poly_derivative(&LAW, k, tau);
            assert!(
                (sk - exact).abs() < 1e-9 * (1.0 + exact.abs()),
                "order {k} at {tau}"
            );
        }
    }
}

#[test]
fn law_is_monotone() {
    let mut last = -1.0;
    for i in 0..=10_000 {
        let tau = i as f64 / 10_000.0;
        let s = sigma(tau);
        assert!(s[1] >= -1e-12, "sigma' < 0 at {tau}");
        assert!(s[0] >= last, "sigma decreases at {tau}");
        last = s[0];
    }
}

fn s3() -> RestToRest<3> {
    RestToRest::new(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        1.0,
        10.0,
    )
}

#[test]
fn time_derivatives_agree_with_finite_differences() {
    let r = s3();
    let eps = 1e-4;
    for &t in &[1.3, 2.7, 5.0, 6.1, 8.9, 10.6] {
        let j = r.jet(t);
        let jp = r.jet(t + eps);
        let jm = r.jet(t - eps);
        for k in 0..4 {
            let fd = (jp.d[k] - jm.d[k]) / (2.0 * eps);
            let err = (fd - j.d[k + 1]).amax();
            // Central differences: error ~ eps^2 |z^(k+3)| / 6.
            assert!(
                err < 1e-6 * (1.0 + j.d[k + 1].amax()),
                "derivative {} at t = {t}: fd {fd} analytic {}",
                k + 1,
                j.d[k + 1]
            );
        }
    }
}

#[test]
fn held_before_and_after_the_move() {
    let r = s3();
    for &(t, end) in &[(-5.0, &r.z0), (0.999, &r.z0), (11.0, &r.zf), (100.0, &r.zf)] {
        let j = r.jet(t);
        assert_eq!(&j.d[0], end, "value at {t}");
        for k in 1..=4 {
            assert!(j.d[k].amax() == 0.0, "derivative {k} at {t}");
        }
    }
    assert_eq!(r.rest_until(), 1.0);
    // Midway the platform is halfway along the straight line.
    let mid = r.jet(6.0);
    assert!((mid.d[0] - Vector3::new(5.0, 5.0, 0.0)).amax() < 1e-12);
}

#[test]
fn zero_duration_is_a_constant_at_the_end_value() {
    let z0 = Vector2::new(1.0, 2.0);
    let zf = Vector2::new(3.0, -1.0);
    let r = RestToRest::new(z0, zf, 2.0, 0.0);
    for &t in &[-1.0, 0.0, 2.0, 50.0] {
        let j = r.jet(t);
        assert_eq!(j.d[0], zf);
        assert!((1..=4).all(|k| j.d[k].amax() == 0.0));
    }
    let c = RestToRest::constant(zf);
    assert_eq!(c.jet(3.0).d[0], zf);
    assert!(c.rest_until().is_infinite());
}
