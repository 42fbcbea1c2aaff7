//! The multibody model in DAE form (paper Eqs. 1-3).
//!
//! `M(y) y'' = q(y, y') + C(y)^T lambda + B(y) u`, `c(y) = 0`, `C = dc/dy`.
//!
//! Every method is generic over the scalar so that the same equations run in
//! `f64` for simulation and in dual numbers for exact derivatives
//! (linearisation, Jacobian checks). Constraints are scleronomic (no explicit
//! time), so in Eqs. 7-8 `c_t = 0` and `c_tt = Cdot y'`, the convective term.

use nalgebra::{DMatrix, DVector, RealField};

/// Scalar the model equations are written in: `f64`, or a dual number.
pub trait Scalar: RealField + Copy {}
impl<T: RealField + Copy> Scalar for T {}

/// A model constant as a scalar of the equations' type.
#[inline]
pub fn cst<T: Scalar>(v: f64) -> T {
    nalgebra::convert(v)
}

/// A holonomic multibody system in redundant coordinates.
pub trait MultibodyModel {
    /// Number of redundant coordinates, `n + n_c`.
    fn n_coords(&self) -> usize;
    /// Number of constraints `n_c`.
    fn n_constraints(&self) -> usize;
    /// Number of inputs `m`.
    fn n_inputs(&self) -> usize;
    /// Degrees of freedom `n`.
    fn dof(&self) -> usize {
        self.n_coords() - self.n_constraints()
    }

    /// Mass matrix `M(y)`.
    fn mass_matrix<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T>;
    /// Generalised applied forces `q(y, y')` (gravity, damping, drive loops).
    fn forces<T: Scalar>(&self, y: &DVector<T>, yd: &DVector<T>) -> DVector<T>;
    /// Input map `B(y)`.
    fn input_matrix<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T>;
    /// Constraints `c(y)` (Eq. 2).
    fn constraints<T: Scalar>(&self, y: &DVector<T>) -> DVector<T>;
    /// Constraint Jacobian `C(y) = dc/dy` (Eq. 3).
    fn constraint_jacobian<T: Scalar>(&self, y: &DVector<T>) -> DMatrix<T>;
    /// Convective term `Cdot(y, y') y'` (the `c_tt` of Eq. 8).
    fn convective<T: Scalar>(&self, y: &DVector<T>, yd: &DVector<T>) -> DVector<T>;

    /// Kinetic plus potential energy; used for energy-balance checks.
    fn energy(&self, y: &DVector<f64>, yd: &DVector<f64>) -> f64 {
        0.5 * yd.dot(&(self.mass_matrix(y) * yd))
    }
    /// Power the actuators feed into the system at `(y, y', u)`.
    fn actuator_power(&self, _y: &DVector<f64>, _yd: &DVector<f64>, _u: &DVector<f64>) -> f64 {
        0.0
    }
}

/// A model with a controlled output `z = h(y)` (paper Eq. 4).
pub trait OutputModel: MultibodyModel {
    /// Number of outputs (equal to the number of inputs for the inverse model).
    fn n_outputs(&self) -> usize;
    /// `z = h(y)`.
    fn outputs<T: Scalar>(&self, y: &DVector<T>) -> DVector<T>;
}
