//! The unscented filter against the linear Kalman filter, written out here
//! from the paper's Eqs. 13-17, and the unscented transform against the
//! exact moments of a linear map.

use mbs_numerics::ukf::{unscented_transform, Euclidean, SigmaParams, Ukf};
use nalgebra::{DMatrix, DVector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

fn randn(rng: &mut ChaCha8Rng, r: usize, c: usize) -> DMatrix<f64> {
    DMatrix::from_fn(r, c, |_, _| rng.sample::<f64, _>(StandardNormal))
}

fn spd(rng: &mut ChaCha8Rng, n: usize, scale: f64) -> DMatrix<f64> {
    let a = randn(rng, n, n);
    (&a * a.transpose() + DMatrix::identity(n, n)) * scale
}

fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm().max(1e-300)
}

#[test]
fn unscented_transform_is_exact_for_a_linear_map() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for params in [
        SigmaParams::default(),
        SigmaParams {
            alpha: 0.3,
            beta: 2.0,
            kappa: 1.0,
        },
        SigmaParams {
            alpha: 1.0,
            beta: 0.0,
            kappa: -2.0,
        },
    ] {
        let n = 5;
        let mean = randn(&mut rng, n, 1).column(0).into_owned();
        let cov = spd(&mut rng, n, 0.7);
        let a = randn(&mut rng, 3, n);
        let b = randn(&mut rng, 3, 1).column(0).into_owned();
        let ut = unscented_transform(&mean, &cov, &params, |x| &a * x + &b).unwrap();
        let (ym, yc, xy) = (ut.mean, ut.covariance, ut.cross_covariance);
        let m_exact = &a * &mean + &b;
        let c_exact = &a * &cov * a.transpose();
        let x_exact = &cov * a.transpose();
        let em = (&ym - &m_exact).norm() / m_exact.norm();
        let ec = rel(&yc, &c_exact);
        let ex = rel(&xy, &x_exact);
        println!("{params:?}: mean {em:.1e}, covariance {ec:.1e}, cross {ex:.1e}");
        assert!(em < 1e-12 && ec < 1e-12 && ex < 1e-12);
    }
}

/// The Kalman filter of Eqs. 13-17, written out.
struct Kalman {
    x: DVector<f64>,
    p: DMatrix<f64>,
}

impl Kalman {
    fn predict(&mut self, a: &DMatrix<f64>, b: &DMatrix<f64>, u: &DVector<f64>, q: &DMatrix<f64>) {
        self.x = a * &self.x + b * u; // Eq. 13
        self.p = a * &self.p * a.transpose() + q; // Eq. 14
    }
    fn update(&mut self, h: &DMatrix<f64>, r: &DMatrix<f64>, z: &DVector<f64>) {
        let s = h * &self.p * h.transpose() + r;
        let k = &self.p * h.transpose() * s.try_inverse().unwrap(); // Eq. 15
        self.x = &self.x + &k * (z - h * &self.x); // Eq. 16
        let n = self.x.len();
        self.p = (DMatrix::identity(n, n) - &k * h) * &self.p; // Eq. 17
    }
}

#[test]
fn on_a_linear_system_the_ukf_is_the_kalman_filter() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (n, m, nu) = (4, 2, 1);
    // A rotation plus a random perturbation, scaled to the 2-norm 0.98:
    // stable but not trivial.
    let mut a = DMatrix::identity(n, n) + randn(&mut rng, n, n) * 0.2;
    a[(0, 1)] += 0.3;
    a[(1, 0)] -= 0.3;
    let a = &a * (0.98 / a.clone().svd(false, false).singular_values.max());
    let b = randn(&mut rng, n, nu);
    let h = randn(&mut rng, m, n);
    let q = spd(&mut rng, n, 1e-3);
    let r = spd(&mut rng, m, 1e-2);
    let x0 = randn(&mut rng, n, 1).column(0).into_owned();
    let p0 = spd(&mut rng, n, 0.5);
    for params in [
        SigmaParams::default(),
        SigmaParams {
            alpha: 0.5,
            beta: 2.0,
            kappa: 3.0 - n as f64,
        },
    ] {
        let mut kf = Kalman {
            x: x0.clone(),
            p: p0.clone(),
        };
        let mut ukf = Ukf::new(Euclidean::new(n), params, x0.clone(), p0.clone()).unwrap();
        let mut truth = x0.clone();
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            let u = DVector::from_element(nu, (0.05 * k as f64).sin());
            truth = &a * &truth + &b * &u + randn(&mut rng, n, 1).column(0) * 0.03;
            let z = &h * &truth + randn(&mut rng, m, 1).column(0) * 0.1;
            kf.predict(&a, &b, &u, &q);
            ukf.predict(|x| Ok(&a * x + &b * &u), &q).unwrap();
            kf.update(&h, &r, &z);
            ukf.update(|x| Ok(&h * x), &z, &r).unwrap();
            let ex = (ukf.mean() - &kf.x).norm() / kf.x.norm().max(1.0);
            let ep = rel(ukf.covariance(), &kf.p);
            worst = worst.max(ex).max(ep);
        }
        println!("{params:?}: largest relative difference over 500 steps {worst:.2e}");
        assert!(worst < 1e-9, "UKF and KF differ by {worst:e}");
    }
}
