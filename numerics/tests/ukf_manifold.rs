//! Numerical robustness of the filter on the constraint manifold: the
//! covariance in tangent coordinates stays symmetric positive definite and
//! the estimate stays on the constraints, over 10^6 steps of a planar
//! pendulum in Cartesian coordinates.

use mbs_numerics::model::{cst, MultibodyModel, Scalar};
use mbs_numerics::ukf::{ConstraintManifold, ProcessNoise, SigmaParams, StateSpace, Ukf};
use nalgebra::{SMatrix, SVector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// A point mass on a massless rod of length `l` about the origin,
/// `y = [x, z]` (z down), `c = (x^2 + z^2 - l^2) / 2`, a horizontal force.
#[derive(Clone, Copy, Debug)]
struct Pendulum {
    m: f64,
    l: f64,
    g: f64,
}

impl MultibodyModel<2, 1, 1> for Pendulum {
    fn mass_matrix<T: Scalar>(&self, _y: &SVector<T, 2>) -> SMatrix<T, 2, 2> {
        SMatrix::<T, 2, 2>::identity() * cst::<T>(self.m)
    }
    fn forces<T: Scalar>(&self, _y: &SVector<T, 2>, _yd: &SVector<T, 2>) -> SVector<T, 2> {
        SVector::<T, 2>::new(T::zero(), cst(self.m * self.g))
    }
    fn input_matrix<T: Scalar>(&self, _y: &SVector<T, 2>) -> SMatrix<T, 2, 1> {
        SMatrix::<T, 2, 1>::new(T::one(), T::zero())
    }
    fn constraints<T: Scalar>(&self, y: &SVector<T, 2>) -> SVector<T, 1> {
        let half: T = cst(0.5);
        SVector::<T, 1>::new(half * (y[0] * y[0] + y[1] * y[1] - cst(self.l * self.l)))
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 2>) -> SMatrix<T, 1, 2> {
        SMatrix::<T, 1, 2>::new(y[0], y[1])
    }
    fn convective<T: Scalar>(&self, _y: &SVector<T, 2>, yd: &SVector<T, 2>) -> SVector<T, 1> {
        SVector::<T, 1>::new(yd[0] * yd[0] + yd[1] * yd[1])
    }
}

fn is_spd(p: &SMatrix<f64, 2, 2>) -> bool {
    p.cholesky().is_some()
}

fn asymmetry(p: &SMatrix<f64, 2, 2>) -> f64 {
    (p - p.transpose()).amax()
}

/// 10^6 predict-and-update steps of the generic filter on the pendulum's
/// manifold. The propagation is the exact motion of a uniform rotation (the
/// pendulum without gravity), so the steps are cheap and the manifold is
/// curved; the measurement is the horizontal position. The covariance must
/// stay symmetric positive definite, the estimate on `c = 0` and
/// `C y' = 0`, and the filter must keep tracking.
#[test]
fn a_million_steps_on_the_pendulum_manifold_stay_spd_and_consistent() {
    let model = Pendulum {
        m: 1.0,
        l: 1.0,
        g: 0.0,
    };
    let space: ConstraintManifold<Pendulum, 2, 1, 1, 1, 4, 2> =
        ConstraintManifold::new(model, 1e-12);
    let dt = 0.01;
    // Rotation about the origin by omega dt: positions and velocities.
    let rotate = |x: &SVector<f64, 4>| {
        let (x0, z0, vx, vz) = (x[0], x[1], x[2], x[3]);
        let om = (x0 * vz - z0 * vx) / (x0 * x0 + z0 * z0);
        let (s, c) = (om * dt).sin_cos();
        SVector::<f64, 4>::new(
            c * x0 - s * z0,
            s * x0 + c * z0,
            c * vx - s * vz,
            s * vx + c * vz,
        )
    };
    let x0 = SVector::<f64, 4>::new(0.0, 1.0, -1.0, 0.0);
    let p0 = SMatrix::<f64, 2, 2>::from_diagonal(&SVector::<f64, 2>::new(0.05, 0.05));
    let mut ukf: Ukf<_, 4, 2, 5> = Ukf::new(space.clone(), SigmaParams::default(), x0, p0).unwrap();
    let q = ProcessNoise::<2>::WhiteAcceleration(1e-4).covariance(dt);
    let r = SMatrix::<f64, 1, 1>::new(1e-4);
    let mut truth = x0;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut worst_c, mut worst_v, mut worst_asym): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let (mut min_eig, mut max_eig) = (f64::INFINITY, 0.0f64);
    let mut err_sum = 0.0;
    let steps = 1_000_000;
    for k in 0..steps {
        truth = rotate(&truth);
        let z = SVector::<f64, 1>::new(truth[0] + 1e-2 * rng.sample::<f64, _>(StandardNormal));
        ukf.predict(|x| Ok(rotate(x)), &q).unwrap();
        ukf.update(|x| Ok(SVector::<f64, 1>::new(x[0])), &z, &r)
            .unwrap();
        if k % 97 == 0 || k == steps - 1 {
            let x = ukf.mean();
            let y = x.fixed_rows::<2>(0).into_owned();
            let yd = x.fixed_rows::<2>(2).into_owned();
            worst_c = worst_c.max(model.constraints(&y).amax());
            worst_v = worst_v.max((model.constraint_jacobian(&y) * yd).amax());
            let p = ukf.covariance();
            worst_asym = worst_asym.max(asymmetry(p) / p.amax());
            assert!(
                is_spd(p),
                "covariance not positive definite at step {k}: {p}"
            );
            let e = p.symmetric_eigen().eigenvalues;
            min_eig = min_eig.min(e.min());
            max_eig = max_eig.max(e.max());
            err_sum += space.difference(x, &truth).norm();
        }
    }
    let checks = (steps / 97 + 1) as f64;
    println!(
        "10^6 steps: max |c| = {worst_c:.1e} m^2, max |C y'| = {worst_v:.1e}, \
         relative asymmetry {worst_asym:.1e}, eigenvalues in [{min_eig:.2e}, {max_eig:.2e}], \
         mean tangent error {:.2e}",
        err_sum / checks
    );
    assert!(worst_c < 1e-9 && worst_v < 1e-9);
    assert!(worst_asym == 0.0);
    assert!(min_eig > 0.0);
    assert!(err_sum / checks < 0.05, "the filter lost track");
}
