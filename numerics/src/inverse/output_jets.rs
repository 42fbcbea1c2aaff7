//! Derivatives of a generic output map `z = h(y)` (paper Eq. 4) inside the
//! inverse model's residual: the output Jacobian `H = dh/dy` and the
//! curvature term `y'^T (d^2 h / dy^2) y'` of `z'' = H y'' + y'^T h_yy y'`.
//!
//! [`crate::model::OutputModel`] only provides `h` itself, written once over
//! the scalar. Its derivatives are taken exactly by evaluating `h` in
//! hyper-dual numbers. The residual is evaluated in `f64` and, for Newton's
//! Jacobian, in [`Dual64`]; on a `Dual64` argument each derivative of `h`
//! needs one more infinitesimal, so the `Dual64` implementation uses
//! hyper-dual (two) and hyper-hyper-dual (three) numbers and returns the
//! result as a `Dual64` that carries its own exact derivative.

use nalgebra::{DMatrix, DVector, SVector};
use num_dual::{Dual64, HyperDual64, HyperHyperDual64};

use crate::model::{OutputModel, Scalar};

/// `h(x)` of a run-time vector, through the model's fixed sizes.
fn outputs_of<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    x: &DVector<T>,
) -> SVector<T, NU>
where
    M: OutputModel<NY, NC, NU>,
    T: Scalar,
{
    model.outputs(&SVector::<T, NY>::from_column_slice(x.as_slice()))
}

/// A scalar in which the inverse model's residual can be evaluated.
pub trait JetScalar: Scalar {
    /// `H(y) = dh/dy`, `n_outputs x n_coords`.
    fn output_jacobian<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<Self>,
    ) -> DMatrix<Self>;
    /// `v^T (d^2 h / dy^2)(y) v`, one entry per output.
    fn output_curvature<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<Self>,
        v: &DVector<Self>,
    ) -> DVector<Self>;
}

impl JetScalar for f64 {
    fn output_jacobian<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<f64>,
    ) -> DMatrix<f64> {
        let n = y.len();
        let mut jac = DMatrix::zeros(NU, n);
        for j in 0..n {
            let x = DVector::from_fn(n, |i, _| Dual64::new(y[i], if i == j { 1.0 } else { 0.0 }));
            let z = outputs_of(model, &x);
            for (k, zk) in z.iter().enumerate() {
                jac[(k, j)] = zk.eps;
            }
        }
        jac
    }

    fn output_curvature<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<f64>,
        v: &DVector<f64>,
    ) -> DVector<f64> {
        let x = DVector::from_fn(y.len(), |i, _| HyperDual64::new(y[i], v[i], v[i], 0.0));
        let z = outputs_of(model, &x);
        DVector::from_iterator(NU, z.iter().map(|z| z.eps1eps2))
    }
}

impl JetScalar for Dual64 {
    fn output_jacobian<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<Dual64>,
    ) -> DMatrix<Dual64> {
        // eps1 carries the Newton direction, eps2 the coordinate direction j.
        let n = y.len();
        let mut jac = DMatrix::zeros(NU, n);
        for j in 0..n {
            let x = DVector::from_fn(n, |i, _| {
                HyperDual64::new(y[i].re, y[i].eps, if i == j { 1.0 } else { 0.0 }, 0.0)
            });
            let z = outputs_of(model, &x);
            for (k, zk) in z.iter().enumerate() {
                jac[(k, j)] = Dual64::new(zk.eps2, zk.eps1eps2);
            }
        }
        jac
    }

    fn output_curvature<
        M: OutputModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
    >(
        model: &M,
        y: &DVector<Dual64>,
        v: &DVector<Dual64>,
    ) -> DVector<Dual64> {
        // x(e1, e2, e3) = y(e1) + (e2 + e3) v(e1): the e2 e3 part of h(x) is
        // v^T h_yy v, the e1 e2 e3 part its derivative along the Newton direction.
        let x = DVector::from_fn(y.len(), |i, _| {
            HyperHyperDual64::new(
                y[i].re, y[i].eps, v[i].re, v[i].re, v[i].eps, v[i].eps, 0.0, 0.0,
            )
        });
        let z = outputs_of(model, &x);
        DVector::from_iterator(
            NU,
            z.iter().map(|z| Dual64::new(z.eps2eps3, z.eps1eps2eps3)),
        )
    }
}
