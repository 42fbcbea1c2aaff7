//! The multibody model in DAE form (paper Eqs. 1-3).
//!
//! `M(y) y'' = q(y, y') + C(y)^T lambda + B(y) u`, `c(y) = 0`, `C = dc/dy`.
//!
//! A model has a fixed number of coordinates `NY = n + n_c`, constraints
//! `NC` and inputs `NU`, the const parameters of the trait, so that every
//! vector and matrix of the numerics is a stack `SVector`/`SMatrix`: no heap
//! allocation in a simulation or filter step. Sizes derived from them (the
//! `N = NY - NC` degrees of freedom, the `2 NY` first-order state, the `2 N`
//! tangent coordinates) are further const parameters of the routines that
//! need them, checked at compile time ([`check_sizes`]).
//!
//! Every method is generic over the scalar so that the same equations run
//! in `f64` for simulation and in dual numbers for exact derivatives
//! (linearisation, Jacobian checks). Constraints are scleronomic (no
//! explicit time), so in Eqs. 7-8 `c_t = 0` and `c_tt = Cdot y'`, the
//! convective term.

use nalgebra::{RealField, SMatrix, SVector};

/// Scalar the model equations are written in: `f64`, or a dual number.
pub trait Scalar: RealField + Copy {}
impl<T: RealField + Copy> Scalar for T {}

/// A model constant as a scalar of the equations' type.
#[inline]
pub fn cst<T: Scalar>(v: f64) -> T {
    nalgebra::convert(v)
}

/// A holonomic multibody system with `NY` redundant coordinates, `NC`
/// constraints and `NU` inputs.
pub trait MultibodyModel<const NY: usize, const NC: usize, const NU: usize> {
    /// Mass matrix `M(y)`.
    fn mass_matrix<T: Scalar>(&self, y: &SVector<T, NY>) -> SMatrix<T, NY, NY>;
    /// Generalised applied forces `q(y, y')` (gravity, damping, drive loops).
    fn forces<T: Scalar>(&self, y: &SVector<T, NY>, yd: &SVector<T, NY>) -> SVector<T, NY>;
    /// Input map `B(y)`.
    fn input_matrix<T: Scalar>(&self, y: &SVector<T, NY>) -> SMatrix<T, NY, NU>;
    /// Constraints `c(y)` (Eq. 2).
    fn constraints<T: Scalar>(&self, y: &SVector<T, NY>) -> SVector<T, NC>;
    /// Constraint Jacobian `C(y) = dc/dy` (Eq. 3).
    fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, NY>) -> SMatrix<T, NC, NY>;
    /// Convective term `Cdot(y, y') y'` (the `c_tt` of Eq. 8).
    fn convective<T: Scalar>(&self, y: &SVector<T, NY>, yd: &SVector<T, NY>) -> SVector<T, NC>;

    /// The diagonal of `M(y)` when the mass matrix is diagonal (`None`
    /// otherwise), so that Eq. 9 can skip the products with its zeros;
    /// must agree with [`MultibodyModel::mass_matrix`].
    fn diagonal_mass<T: Scalar>(&self, _y: &SVector<T, NY>) -> Option<SVector<T, NY>> {
        None
    }
    /// `(C(y), Cdot(y, y') y')` together, for models whose Jacobian and
    /// convective term share work (trigonometric functions of the
    /// coordinates); must equal the two separate calls.
    fn kinematics<T: Scalar>(
        &self,
        y: &SVector<T, NY>,
        yd: &SVector<T, NY>,
    ) -> (SMatrix<T, NC, NY>, SVector<T, NC>) {
        (self.constraint_jacobian(y), self.convective(y, yd))
    }
    /// `(c(y), C(y))` together, as [`MultibodyModel::kinematics`] for the
    /// positions; must equal the two separate calls.
    fn constraints_and_jacobian<T: Scalar>(
        &self,
        y: &SVector<T, NY>,
    ) -> (SVector<T, NC>, SMatrix<T, NC, NY>) {
        (self.constraints(y), self.constraint_jacobian(y))
    }

    /// Kinetic plus potential energy; used for energy-balance checks.
    fn energy(&self, y: &SVector<f64, NY>, yd: &SVector<f64, NY>) -> f64 {
        0.5 * yd.dot(&(self.mass_matrix(y) * yd))
    }
    /// Power the actuators feed into the system at `(y, y', u)`.
    fn actuator_power(
        &self,
        _y: &SVector<f64, NY>,
        _yd: &SVector<f64, NY>,
        _u: &SVector<f64, NU>,
    ) -> f64 {
        0.0
    }
}

/// A model with as many controlled outputs `z = h(y)` (paper Eq. 4) as
/// inputs, the square case of the inverse model and the static equilibria.
pub trait OutputModel<const NY: usize, const NC: usize, const NU: usize>:
    MultibodyModel<NY, NC, NU>
{
    /// `z = h(y)`.
    fn outputs<T: Scalar>(&self, y: &SVector<T, NY>) -> SVector<T, NU>;
}

/// Compile-time check of the sizes a routine derives from a model's: `N`
/// degrees of freedom, `NX = 2 NY` first-order states, `NT = 2 N` tangent
/// coordinates. Used as `const { check_sizes(NY, NC, N, NX, NT) }`.
pub const fn check_sizes(ny: usize, nc: usize, n: usize, nx: usize, nt: usize) {
    assert!(nc <= ny, "more constraints than coordinates");
    assert!(n + nc == ny, "N must be NY - NC");
    assert!(nx == 2 * ny, "NX must be 2 NY");
    assert!(nt == 2 * n, "NT must be 2 N");
}
