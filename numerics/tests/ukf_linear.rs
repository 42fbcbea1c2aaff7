//! The unscented filter against the linear Kalman filter, written out here
//! from the paper's Eqs. 13-17, and the unscented transform against the
//! exact moments of a linear map.

use mbs_numerics::ukf::{unscented_transform, Euclidean, SigmaParams, Ukf};
use nalgebra::{SMatrix, SVector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

fn randn<const R: usize, const C: usize>(rng: &mut ChaCha8Rng) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal))
}

fn spd<const N: usize>(rng: &mut ChaCha8Rng, scale: f64) -> SMatrix<f64, N, N> {
    let a = randn::<N, N>(rng);
    (a * a.transpose() + SMatrix::identity()) * scale
}

fn rel<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>) -> f64 {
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
        let mean: SVector<f64, 5> = randn(&mut rng);
        let cov = spd::<5>(&mut rng, 0.7);
        let a: SMatrix<f64, 3, 5> = randn(&mut rng);
        let b: SVector<f64, 3> = randn(&mut rng);
        let ut = unscented_transform::<_, 5, 3, 11>(&mean, &cov, &params, |x| a * x + b).unwrap();
        let (ym, yc, xy) = (ut.mean, ut.covariance, ut.cross_covariance);
        let m_exact = a * mean + b;
        let c_exact = a * cov * a.transpose();
        let x_exact = cov * a.transpose();
        let em = (ym - m_exact).norm() / m_exact.norm();
        let ec = rel(&yc, &c_exact);
        let ex = rel(&xy, &x_exact);
        println!("{params:?}: mean {em:.1e}, covariance {ec:.1e}, cross {ex:.1e}");
        assert!(em < 1e-12 && ec < 1e-12 && ex < 1e-12);
    }
}

/// The Kalman filter of Eqs. 13-17, written out.
struct Kalman<const N: usize> {
    x: SVector<f64, N>,
    p: SMatrix<f64, N, N>,
}

impl<const N: usize> Kalman<N> {
    fn predict(&mut self, a: &SMatrix<f64, N, N>, bu: &SVector<f64, N>, q: &SMatrix<f64, N, N>) {
        self.x = a * self.x + bu; // Eq. 13
        self.p = a * self.p * a.transpose() + q; // Eq. 14
    }
    fn update<const M: usize>(
        &mut self,
        h: &SMatrix<f64, M, N>,
        r: &SMatrix<f64, M, M>,
        z: &SVector<f64, M>,
    ) {
        let s = h * self.p * h.transpose() + r;
        let k = self.p * h.transpose() * s.try_inverse().unwrap(); // Eq. 15
        self.x += k * (z - h * self.x); // Eq. 16
        self.p = (SMatrix::<f64, N, N>::identity() - k * h) * self.p; // Eq. 17
    }
}

/// A stable, not trivial system matrix: a rotation plus a random
/// perturbation, scaled to the 2-norm 0.98.
fn system(rng: &mut ChaCha8Rng) -> SMatrix<f64, 4, 4> {
    let mut a = SMatrix::<f64, 4, 4>::identity() + randn::<4, 4>(rng) * 0.2;
    a[(0, 1)] += 0.3;
    a[(1, 0)] -= 0.3;
    a * (0.98 / a.svd(false, false).singular_values.max())
}

#[test]
fn on_a_linear_system_the_ukf_is_the_kalman_filter() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let a = system(&mut rng);
    let b: SVector<f64, 4> = randn(&mut rng);
    let h: SMatrix<f64, 2, 4> = randn(&mut rng);
    let q = spd::<4>(&mut rng, 1e-3);
    let r = spd::<2>(&mut rng, 1e-2);
    let x0: SVector<f64, 4> = randn(&mut rng);
    let p0 = spd::<4>(&mut rng, 0.5);
    for params in [
        SigmaParams::default(),
        SigmaParams {
            alpha: 0.5,
            beta: 2.0,
            kappa: -1.0,
        },
    ] {
        let mut kf = Kalman { x: x0, p: p0 };
        let mut ukf = Ukf::<_, 4, 4, 9>::new(Euclidean, params, x0, p0).unwrap();
        let mut truth = x0;
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            let bu = b * (0.05 * k as f64).sin();
            truth = a * truth + bu + randn::<4, 1>(&mut rng) * 0.03;
            let z = h * truth + randn::<2, 1>(&mut rng) * 0.1;
            kf.predict(&a, &bu, &q);
            ukf.predict(|x| Ok(a * x + bu), &q).unwrap();
            kf.update(&h, &r, &z);
            ukf.update(|x| Ok(h * x), &z, &r).unwrap();
            let ex = (ukf.mean() - kf.x).norm() / kf.x.norm().max(1.0);
            let ep = rel(ukf.covariance(), &kf.p);
            worst = worst.max(ex).max(ep);
        }
        println!("{params:?}: largest relative difference over 500 steps {worst:.2e}");
        assert!(worst < 1e-9, "UKF and KF differ by {worst:e}");
    }
}

/// Leaving components out through the mask of `correct` is the update
/// with only the other components measured (rows dropped from `h`, `z`
/// and `r`), which is how the controller ignores a sensor it distrusts.
#[test]
fn a_masked_correction_is_the_reduced_correction() {
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let a = system(&mut rng);
    let h: SMatrix<f64, 3, 4> = randn(&mut rng);
    let q = spd::<4>(&mut rng, 1e-3);
    let r = spd::<3>(&mut rng, 1e-2);
    let x0: SVector<f64, 4> = randn(&mut rng);
    let p0 = spd::<4>(&mut rng, 0.5);
    // The reduced problem keeps components 0 and 2.
    let keep = [0usize, 2];
    let hr = SMatrix::<f64, 2, 4>::from_fn(|i, j| h[(keep[i], j)]);
    let rr = SMatrix::<f64, 2, 2>::from_fn(|i, j| r[(keep[i], keep[j])]);
    let mut full = Ukf::<_, 4, 4, 9>::new(Euclidean, SigmaParams::default(), x0, p0).unwrap();
    let mut reduced = full.clone();
    let mut truth = x0;
    let mut worst: f64 = 0.0;
    let mut moved: f64 = 0.0;
    for _ in 0..200 {
        truth = a * truth + randn::<4, 1>(&mut rng) * 0.03;
        // The ignored component reads nonsense: it must not matter.
        let mut z = h * truth + randn::<3, 1>(&mut rng) * 0.1;
        z[1] = 1e6;
        let zr = SVector::<f64, 2>::new(z[0], z[2]);
        full.predict(|x| Ok(a * x), &q).unwrap();
        reduced.predict(|x| Ok(a * x), &q).unwrap();
        let before = *full.mean();
        let mp = full.predict_measurement(|x| Ok(h * x), &z, &r).unwrap();
        let inn = full.correct(&mp, Some(&[false, true, false])).unwrap();
        assert_eq!(inn.residual[1], 0.0);
        reduced.update(|x| Ok(hr * x), &zr, &rr).unwrap();
        moved = moved.max((full.mean() - before).norm());
        let ex = (full.mean() - reduced.mean()).norm() / reduced.mean().norm().max(1.0);
        worst = worst
            .max(ex)
            .max(rel(full.covariance(), reduced.covariance()));
    }
    println!("masked against reduced over 200 steps: {worst:.2e}, largest correction {moved:.2e}");
    assert!(moved > 1e-3, "the corrections did something");
    assert!(
        worst < 1e-12,
        "masked and reduced updates differ by {worst:e}"
    );
}
