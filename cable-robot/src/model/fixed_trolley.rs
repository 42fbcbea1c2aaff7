//! Fixed-trolley variant (paper, "Control of Platform Orientation"):
//! `y = [l1, l2, x_p, z_p, delta_p]`, inputs `[u_l1, u_l2]`, the trolley
//! held at `s`. Its equations are the full model's with the trolley row and
//! column removed.

use nalgebra::{DMatrix, DVector};

use super::full::CableRobot;
use super::params::CableRobotParams;
use mbs_numerics::model::{cst, MultibodyModel, OutputModel, Scalar};

/// The cable robot with the trolley at rest at `s`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FixedTrolley {
    pub full: CableRobot,
    /// Trolley position (m).
    pub s: f64,
}

impl FixedTrolley {
    pub fn new(p: CableRobotParams, s: f64) -> Self {
        Self {
            full: CableRobot::new(p),
            s,
        }
    }

    /// Full coordinates with the trolley inserted (`s`, or 0 for a velocity).
    pub fn embed<T: Scalar>(v: &DVector<T>, s: T) -> DVector<T> {
        let mut out = DVector::zeros(6);
        out[0] = s;
        out.rows_mut(1, 5).copy_from(v);
        out
    }

    fn pos<T: Scalar>(&self, y: &DVector<T>) -> DVector<T> {
        Self::embed(y, cst(self.s))
    }
}

impl MultibodyModel for FixedTrolley {
    fn n_coords(&self) -> usize {
        5
    }
    fn n_constraints(&self) -> usize {
        2
    }
    fn n_inputs(&self) -> usize {
        2
    }
    fn mass_matrix<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T> {
        self.full
            .mass_matrix(&self.pos(y))
            .view((1, 1), (5, 5))
            .into_owned()
    }
    fn forces<T: Scalar>(&self, y: &DVector<T>, yd: &DVector<T>) -> DVector<T> {
        let f = self.full.forces(&self.pos(y), &Self::embed(yd, T::zero()));
        f.rows(1, 5).into_owned()
    }
    fn input_matrix<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T> {
        self.full
            .input_matrix(&self.pos(y))
            .view((1, 1), (5, 2))
            .into_owned()
    }
    fn constraints<T: Scalar>(&self, y: &DVector<T>) -> DVector<T> {
        self.full.constraints(&self.pos(y))
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T> {
        self.full
            .constraint_jacobian(&self.pos(y))
            .view((0, 1), (2, 5))
            .into_owned()
    }
    fn convective<T: Scalar>(&self, y: &DVector<T>, yd: &DVector<T>) -> DVector<T> {
        self.full
            .convective(&self.pos(y), &Self::embed(yd, T::zero()))
    }
    fn energy(&self, y: &DVector<f64>, yd: &DVector<f64>) -> f64 {
        self.full.energy(&self.pos(y), &Self::embed(yd, 0.0))
    }
}

impl OutputModel for FixedTrolley {
    fn n_outputs(&self) -> usize {
        2
    }
    /// `z = [z_p, delta_p]`.
    fn outputs<T: Scalar>(&self, y: &DVector<T>) -> DVector<T> {
        DVector::from_vec(vec![y[3], y[4]])
    }
}
