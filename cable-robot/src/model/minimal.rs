//! Minimal-coordinate ODE model for the ODE-based comparison controller
//! (paper Eq. 25): `q = [s, l, phi]`, `x_p = s + l sin(phi)`,
//! `z_p = h + l cos(phi)`, synchronous cables, `delta_p = 0`.
//! It has no constraints, so Maggi's projection is the identity.

use nalgebra::{SMatrix, SVector};

use super::params::CableRobotParams;
use mbs_numerics::model::{cst, MultibodyModel, OutputModel, Scalar};

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MinimalSway {
    pub p: CableRobotParams,
}

// The sizes every design on this model is made at.
mbs_numerics::model_sizes!(MinimalSway: NY = 3, NC = 0, NU = 2);

impl MinimalSway {
    pub fn new(p: CableRobotParams) -> Self {
        Self { p }
    }

    /// Jacobian of the platform position `(x_p, z_p)` with respect to `q`.
    fn platform_jacobian<T: Scalar>(&self, q: &SVector<T, 3>) -> [[T; 3]; 2] {
        let (l, sp, cp) = (q[1], q[2].sin(), q[2].cos());
        [[T::one(), sp, l * cp], [T::zero(), cp, -l * sp]]
    }
}

impl MultibodyModel<3, 0, 2> for MinimalSway {
    fn mass_matrix<T: Scalar>(&self, q: &SVector<T, 3>) -> SMatrix<T, 3, 3> {
        let p = &self.p;
        let mp = cst::<T>(p.m_p);
        let (l, sp, cp) = (q[1], q[2].sin(), q[2].cos());
        SMatrix::<T, 3, 3>::from_row_slice(&[
            cst::<T>(p.m_s) + mp,
            mp * sp,
            mp * l * cp,
            mp * sp,
            cst::<T>(2.0 * p.m_w) + mp,
            T::zero(),
            mp * l * cp,
            T::zero(),
            mp * l * l,
        ])
    }
    fn forces<T: Scalar>(&self, q: &SVector<T, 3>, qd: &SVector<T, 3>) -> SVector<T, 3> {
        let p = &self.p;
        let (l, sp, cp) = (q[1], q[2].sin(), q[2].cos());
        let (ld, pd) = (qd[1], qd[2]);
        let jr = self.platform_jacobian(q);
        // Platform velocity and the velocity-dependent part of its acceleration.
        let v = [
            jr[0][0] * qd[0] + jr[0][1] * ld + jr[0][2] * pd,
            jr[1][1] * ld + jr[1][2] * pd,
        ];
        let two: T = cst(2.0);
        let conv = [
            two * ld * pd * cp - l * pd * pd * sp,
            -two * ld * pd * sp - l * pd * pd * cp,
        ];
        let mp = cst::<T>(p.m_p);
        let fx = -mp * conv[0] - cst::<T>(p.d_x) * v[0];
        let fz = cst::<T>(p.m_p * p.g) - mp * conv[1] - cst::<T>(p.d_z) * v[1];
        let mut f = SVector::<T, 3>::zeros();
        for i in 0..3 {
            f[i] = jr[0][i] * fx + jr[1][i] * fz;
        }
        f[0] -= cst::<T>(p.k_s) * qd[0];
        f[1] -= cst::<T>(2.0 * p.k_w) * ld;
        f
    }
    fn input_matrix<T: Scalar>(&self, _q: &SVector<T, 3>) -> SMatrix<T, 3, 2> {
        let mut b = SMatrix::<T, 3, 2>::zeros();
        b[(0, 0)] = cst(self.p.k_s);
        b[(1, 1)] = cst(2.0 * self.p.k_w);
        b
    }
    fn constraints<T: Scalar>(&self, _q: &SVector<T, 3>) -> SVector<T, 0> {
        SVector::zeros()
    }
    fn constraint_jacobian<T: Scalar>(&self, _q: &SVector<T, 3>) -> SMatrix<T, 0, 3> {
        SMatrix::zeros()
    }
    fn convective<T: Scalar>(&self, _q: &SVector<T, 3>, _qd: &SVector<T, 3>) -> SVector<T, 0> {
        SVector::zeros()
    }
    fn energy(&self, q: &SVector<f64, 3>, qd: &SVector<f64, 3>) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(q) * qd))
            - self.p.m_p * self.p.g * (self.p.h + q[1] * q[2].cos())
    }
}

impl OutputModel<3, 0, 2> for MinimalSway {
    /// `z = [x_p, z_p]`.
    fn outputs<T: Scalar>(&self, q: &SVector<T, 3>) -> SVector<T, 2> {
        let (l, p) = (q[1], q[2]);
        SVector::<T, 2>::new(q[0] + l * p.sin(), cst::<T>(self.p.h) + l * p.cos())
    }
}
