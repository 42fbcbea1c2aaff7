//! The space a filter's state lives on, with a tangent parametrisation.
//!
//! The mean is a point `x` of the space (`NP` numbers); its covariance is a
//! matrix in the `NT` tangent coordinates at `x`. `retract(x, delta)` moves
//! from `x` along the tangent vector `delta`, `difference(x_ref, x)` is the
//! tangent vector at `x_ref` that leads to `x` (to first order the inverse
//! of `retract`). For a plain ODE state both are vector addition and
//! subtraction ([`Euclidean`]); for a multibody system in redundant
//! coordinates they are the chart of the constraint manifold
//! ([`super::manifold`]).

use nalgebra::{SMatrix, SVector};

use super::error::UkfError;

/// A state space with points of `NP` numbers and `NT` tangent coordinates.
pub trait StateSpace<const NP: usize, const NT: usize> {
    /// The point reached from `x` along `delta`.
    fn retract(
        &self,
        x: &SVector<f64, NP>,
        delta: &SVector<f64, NT>,
    ) -> Result<SVector<f64, NP>, UkfError>;
    /// The tangent vector at `x_ref` pointing to `x`.
    fn difference(&self, x_ref: &SVector<f64, NP>, x: &SVector<f64, NP>) -> SVector<f64, NT>;
    /// `difference(x_ref, x)` for many `x` (a space may share work).
    fn differences<const S: usize>(
        &self,
        x_ref: &SVector<f64, NP>,
        xs: &[SVector<f64, NP>; S],
    ) -> [SVector<f64, NT>; S] {
        std::array::from_fn(|i| self.difference(x_ref, &xs[i]))
    }
    /// Carry a covariance in tangent coordinates at `from` to the tangent
    /// coordinates at `to` (identity where the coordinates do not depend on
    /// the point).
    fn transport(
        &self,
        _from: &SVector<f64, NP>,
        _to: &SVector<f64, NP>,
        p: SMatrix<f64, NT, NT>,
    ) -> SMatrix<f64, NT, NT> {
        p
    }
}

/// `R^N` with `retract(x, d) = x + d` and `difference(x_ref, x) = x - x_ref`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Euclidean;

impl<const N: usize> StateSpace<N, N> for Euclidean {
    fn retract(
        &self,
        x: &SVector<f64, N>,
        delta: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, UkfError> {
        Ok(x + delta)
    }
    fn difference(&self, x_ref: &SVector<f64, N>, x: &SVector<f64, N>) -> SVector<f64, N> {
        x - x_ref
    }
}
