//! Synchronous-cables variant (paper, "Damping of Load Platform Sway",
//! Eq. 24): `y = [s, l, x_p, z_p]`, one virtual cable from `(s, 0)` to
//! `(x_p, z_p - h)`, `delta_p = 0`, winch mass `2 m_w` and gain `2 k_w`,
//! inputs `[u_s, u_l]` with `u_l1 = u_l2 = u_l`.

use nalgebra::{DMatrix, DVector};

use super::params::CableRobotParams;
use mbs_numerics::model::{cst, MultibodyModel, OutputModel, Scalar};

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SynchronousCables {
    pub p: CableRobotParams,
}

impl SynchronousCables {
    pub fn new(p: CableRobotParams) -> Self {
        Self { p }
    }

    /// `d = (x_p - s, z_p - h)` and its length.
    fn cable<T: Scalar>(&self, y: &DVector<T>) -> ([T; 2], T) {
        let d = [y[2] - y[0], y[3] - cst::<T>(self.p.h)];
        let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
        (d, len)
    }
}

impl MultibodyModel for SynchronousCables {
    fn n_coords(&self) -> usize {
        4
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn n_inputs(&self) -> usize {
        2
    }
    fn mass_matrix<T: Scalar>(&self, _y: &DVector<T>) -> DMatrix<T> {
        let p = &self.p;
        DMatrix::from_diagonal(&DVector::from_vec(vec![
            cst(p.m_s),
            cst(2.0 * p.m_w),
            cst(p.m_p),
            cst(p.m_p),
        ]))
    }
    fn forces<T: Scalar>(&self, _y: &DVector<T>, yd: &DVector<T>) -> DVector<T> {
        let p = &self.p;
        DVector::from_vec(vec![
            -cst::<T>(p.k_s) * yd[0],
            -cst::<T>(2.0 * p.k_w) * yd[1],
            -cst::<T>(p.d_x) * yd[2],
            cst::<T>(p.m_p * p.g) - cst::<T>(p.d_z) * yd[3],
        ])
    }
    fn input_matrix<T: Scalar>(&self, _y: &DVector<T>) -> DMatrix<T> {
        let mut b = DMatrix::zeros(4, 2);
        b[(0, 0)] = cst(self.p.k_s);
        b[(1, 1)] = cst(2.0 * self.p.k_w);
        b
    }
    fn constraints<T: Scalar>(&self, y: &DVector<T>) -> DVector<T> {
        let (_, len) = self.cable(y);
        DVector::from_vec(vec![y[1] - len])
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T> {
        let (d, len) = self.cable(y);
        let e = [d[0] / len, d[1] / len];
        DMatrix::from_row_slice(1, 4, &[e[0], T::one(), -e[0], -e[1]])
    }
    fn convective<T: Scalar>(&self, y: &DVector<T>, yd: &DVector<T>) -> DVector<T> {
        let (d, len) = self.cable(y);
        let e = [d[0] / len, d[1] / len];
        let dd = [yd[2] - yd[0], yd[3]];
        let ed = e[0] * dd[0] + e[1] * dd[1];
        DVector::from_vec(vec![-(dd[0] * dd[0] + dd[1] * dd[1] - ed * ed) / len])
    }
    fn energy(&self, y: &DVector<f64>, yd: &DVector<f64>) -> f64 {
        0.5 * yd.dot(&(self.mass_matrix(y) * yd)) - self.p.m_p * self.p.g * y[3]
    }
}

impl OutputModel for SynchronousCables {
    fn n_outputs(&self) -> usize {
        2
    }
    /// `z = [x_p, z_p]`.
    fn outputs<T: Scalar>(&self, y: &DVector<T>) -> DVector<T> {
        DVector::from_vec(vec![y[2], y[3]])
    }
}
