//! The space a filter's state lives on, with a tangent parametrisation.
//!
//! The mean is a point `x` of the space; its covariance is a matrix in the
//! tangent coordinates at `x`. `retract(x, delta)` moves from `x` along the
//! tangent vector `delta`, `difference(x_ref, x)` is the tangent vector at
//! `x_ref` that leads to `x` (to first order the inverse of `retract`).
//! For a plain ODE state both are vector addition and subtraction
//! ([`Euclidean`]); for a multibody system in redundant coordinates they are
//! the chart of the constraint manifold ([`super::manifold`]).

use nalgebra::{DMatrix, DVector};

use super::error::UkfError;

/// A state space with a tangent parametrisation.
pub trait StateSpace {
    /// Length of the stored point `x`.
    fn point_dim(&self) -> usize;
    /// Dimension of the tangent space, the size of the covariance.
    fn tangent_dim(&self) -> usize;
    /// The point reached from `x` along `delta`.
    fn retract(&self, x: &DVector<f64>, delta: &DVector<f64>) -> Result<DVector<f64>, UkfError>;
    /// The tangent vector at `x_ref` pointing to `x`.
    fn difference(&self, x_ref: &DVector<f64>, x: &DVector<f64>) -> DVector<f64>;
    /// `difference(x_ref, x)` for many `x` (a space may share work).
    fn differences(&self, x_ref: &DVector<f64>, xs: &[DVector<f64>]) -> Vec<DVector<f64>> {
        xs.iter().map(|x| self.difference(x_ref, x)).collect()
    }
    /// Carry a covariance in tangent coordinates at `from` to the tangent
    /// coordinates at `to` (identity where the coordinates do not depend on
    /// the point).
    fn transport(&self, _from: &DVector<f64>, _to: &DVector<f64>, p: DMatrix<f64>) -> DMatrix<f64> {
        p
    }
}

/// `R^n` with `retract(x, d) = x + d` and `difference(x_ref, x) = x - x_ref`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Euclidean {
    pub dim: usize,
}

impl Euclidean {
    pub fn new(dim: usize) -> Self {
        Self { dim }
    }
}

impl StateSpace for Euclidean {
    fn point_dim(&self) -> usize {
        self.dim
    }
    fn tangent_dim(&self) -> usize {
        self.dim
    }
    fn retract(&self, x: &DVector<f64>, delta: &DVector<f64>) -> Result<DVector<f64>, UkfError> {
        Ok(x + delta)
    }
    fn difference(&self, x_ref: &DVector<f64>, x: &DVector<f64>) -> DVector<f64> {
        x - x_ref
    }
}
