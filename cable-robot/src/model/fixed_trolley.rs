//! Fixed-trolley variant (paper, "Control of Platform Orientation"):
//! `y = [l1, l2, x_p, z_p, delta_p]`, inputs `[u_l1, u_l2]`, the trolley
//! held at `s`. Its equations are the full model's with the trolley row and
//! column removed.

use nalgebra::{SMatrix, SVector};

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

// The sizes every design on this model is made at.
mbs_numerics::model_sizes!(FixedTrolley: NY = 5, NC = 2, NU = 2);

impl FixedTrolley {
    pub fn new(p: CableRobotParams, s: f64) -> Self {
        Self {
            full: CableRobot::new(p),
            s,
        }
    }

    /// Full coordinates with the trolley inserted (`s`, or 0 for a velocity).
    pub fn embed<T: Scalar>(v: &SVector<T, 5>, s: T) -> SVector<T, 6> {
        let mut out = SVector::<T, 6>::zeros();
        out[0] = s;
        out.fixed_rows_mut::<5>(1).copy_from(v);
        out
    }

    fn pos<T: Scalar>(&self, y: &SVector<T, 5>) -> SVector<T, 6> {
        Self::embed(y, cst(self.s))
    }
}

impl MultibodyModel<5, 2, 2> for FixedTrolley {
    fn mass_matrix<T: Scalar>(&self, y: &SVector<T, 5>) -> SMatrix<T, 5, 5> {
        self.full
            .mass_matrix(&self.pos(y))
            .fixed_view::<5, 5>(1, 1)
            .into_owned()
    }
    fn forces<T: Scalar>(&self, y: &SVector<T, 5>, yd: &SVector<T, 5>) -> SVector<T, 5> {
        let f = self.full.forces(&self.pos(y), &Self::embed(yd, T::zero()));
        f.fixed_rows::<5>(1).into_owned()
    }
    fn input_matrix<T: Scalar>(&self, y: &SVector<T, 5>) -> SMatrix<T, 5, 2> {
        self.full
            .input_matrix(&self.pos(y))
            .fixed_view::<5, 2>(1, 1)
            .into_owned()
    }
    fn constraints<T: Scalar>(&self, y: &SVector<T, 5>) -> SVector<T, 2> {
        self.full.constraints(&self.pos(y))
    }
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 5>) -> SMatrix<T, 2, 5> {
        self.full
            .constraint_jacobian(&self.pos(y))
            .fixed_view::<2, 5>(0, 1)
            .into_owned()
    }
    fn convective<T: Scalar>(&self, y: &SVector<T, 5>, yd: &SVector<T, 5>) -> SVector<T, 2> {
        self.full
            .convective(&self.pos(y), &Self::embed(yd, T::zero()))
    }
    fn energy(&self, y: &SVector<f64, 5>, yd: &SVector<f64, 5>) -> f64 {
        self.full.energy(&self.pos(y), &Self::embed(yd, 0.0))
    }
}

impl OutputModel<5, 2, 2> for FixedTrolley {
    /// `z = [z_p, delta_p]`.
    fn outputs<T: Scalar>(&self, y: &SVector<T, 5>) -> SVector<T, 2> {
        SVector::<T, 2>::new(y[3], y[4])
    }
}
