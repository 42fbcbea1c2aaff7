//! Synchronous-cables variant (paper, "Damping of Load Platform Sway",
//! Eq. 24): `y = [s, l, x_p, z_p]`, one virtual cable from `(s, 0)` to
//! `(x_p, z_p - h)`, `delta_p = 0`, winch mass `2 m_w` and gain `2 k_w`,
//! inputs `[u_s, u_l]` with `u_l1 = u_l2 = u_l`.

use nalgebra::{SMatrix, SVector};

use super::params::CableRobotParams;
use mbs_numerics::model::{cst, MultibodyModel, OutputModel, Scalar};

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SynchronousCables {
    pub p: CableRobotParams,
}

// The sizes every design on this model is made at.
mbs_numerics::model_sizes!(SynchronousCables: NY = 4, NC = 1, NU = 2);

impl SynchronousCables {
    pub fn new(p: CableRobotParams) -> Self {
        Self { p }
    }

    /// `d = (x_p - s, z_p - h)` and its length.
    fn cable<T: Scalar>(&self, y: &SVector<T, 4>) -> ([T; 2], T) {
        let d = [y[2] - y[0], y[3] - cst::<T>(self.p.h)];
        let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
        (d, len)
    }
}

impl MultibodyModel<4, 1, 2> for SynchronousCables {
    fn mass_matrix<T: Scalar>(&self, _y: &SVector<T, 4>) -> SMatrix<T, 4, 4> {
        let p = &self.p;
        SMatrix::from_diagonal(&SVector::<T, 4>::new(
            cst(p.m_s),
            cst(2.0 * p.m_w),
            cst(p.m_p),
            cst(p.m_p),
        ))
    }
    fn forces<T: Scalar>(&self, _y: &SVector<T, 4>, yd: &SVector<T, 4>) -> SVector<T, 4> {
        let p = &self.p;
        SVector::<T, 4>::new(
            -cst::<T>(p.k_s) * yd[0],
            -cst::<T>(2.0 * p.k_w) * yd[1],
            -cst::<T>(p.d_x) * yd[2],
            cst::<T>(p.m_p * p.g) - cst::<T>(p.d_z) * yd[3],
        )
    }
    fn input_matrix<T: Scalar>(&self, _y: &SVector<T, 4>) -> SMatrix<T, 4, 2> {
        let mut b = SMatrix::<T, 4, 2>::zeros();
        b[(0, 0)] = cst(self.p.k_s);
        b[(1, 1)] = cst(2.0 * self.p.k_w);
        b
    }
    fn constraints<T: Scalar>(&self, y: &SVector<T, 4>) -> SVector<T, 1> {
        let (_, len) = self.cable(y);
        SVector::<T, 1>::new(y[1] - len)
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 4>) -> SMatrix<T, 1, 4> {
        let (d, len) = self.cable(y);
        let e = [d[0] / len, d[1] / len];
        SMatrix::<T, 1, 4>::new(e[0], T::one(), -e[0], -e[1])
    }
    fn convective<T: Scalar>(&self, y: &SVector<T, 4>, yd: &SVector<T, 4>) -> SVector<T, 1> {
        let (d, len) = self.cable(y);
        let e = [d[0] / len, d[1] / len];
        let dd = [yd[2] - yd[0], yd[3]];
        let ed = e[0] * dd[0] + e[1] * dd[1];
        SVector::<T, 1>::new(-(dd[0] * dd[0] + dd[1] * dd[1] - ed * ed) / len)
    }
    fn energy(&self, y: &SVector<f64, 4>, yd: &SVector<f64, 4>) -> f64 {
        0.5 * yd.dot(&(self.mass_matrix(y) * yd)) - self.p.m_p * self.p.g * y[3]
    }
}

impl OutputModel<4, 1, 2> for SynchronousCables {
    /// `z = [x_p, z_p]`.
    fn outputs<T: Scalar>(&self, y: &SVector<T, 4>) -> SVector<T, 2> {
        SVector::<T, 2>::new(y[2], y[3])
    }
}
