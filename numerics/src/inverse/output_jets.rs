//! Derivatives of a generic output map `z = h(y)` (paper Eq. 4) inside the
//! inverse model's residual: the output Jacobian `H = dh/dy` and the
//! curvature term `y'^T (d^2 h / dy^2) y'` of `z'' = H y'' + y'^T h_yy y'`.
//!
//! [`crate::model::OutputModel`] only provides `h` itself, written once over
//! the scalar. Its derivatives are taken exactly by evaluating `h` in
//! hyper-dual numbers. The residual is evaluated in `f64` and, for Newton's
//! Jacobian, in the vector dual number [`DualSVec64<N>`] (one derivative
//! direction per coordinate); on such an argument each derivative of `h`
//! needs one more infinitesimal, so that implementation uses vector
//! hyper-dual and hyper-hyper-dual numbers and returns results that carry
//! their own exact derivatives. Everything is on the stack.

use nalgebra::{SMatrix, SVector};
use num_dual::{Derivative, DualSVec64, HyperDual64, HyperDualSVec64, HyperHyperDual64};

use crate::model::{OutputModel, Scalar};

/// A scalar in which the inverse model's residual can be evaluated.
pub trait JetScalar: Scalar {
    /// `H(y) = dh/dy`, `NU x NY`.
    fn output_jacobian<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<Self, NY>,
    ) -> SMatrix<Self, NU, NY>
    where
        M: OutputModel<NY, NC, NU>;
    /// `v^T (d^2 h / dy^2)(y) v`, one entry per output.
    fn output_curvature<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<Self, NY>,
        v: &SVector<Self, NY>,
    ) -> SVector<Self, NU>
    where
        M: OutputModel<NY, NC, NU>;
}

impl JetScalar for f64 {
    fn output_jacobian<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<f64, NY>,
    ) -> SMatrix<f64, NU, NY>
    where
        M: OutputModel<NY, NC, NU>,
    {
        let z = model.outputs(&seed(y));
        SMatrix::from_fn(|k, j| z[k].eps.0.as_ref().map_or(0.0, |e| e[j]))
    }

    fn output_curvature<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<f64, NY>,
        v: &SVector<f64, NY>,
    ) -> SVector<f64, NU>
    where
        M: OutputModel<NY, NC, NU>,
    {
        let x = SVector::<HyperDual64, NY>::from_fn(|i, _| HyperDual64::new(y[i], v[i], v[i], 0.0));
        model.outputs(&x).map(|z| z.eps1eps2)
    }
}

/// The derivative part of a vector dual number (zero when it has none).
pub(crate) fn eps<const N: usize>(x: &DualSVec64<N>) -> SVector<f64, N> {
    x.eps.0.unwrap_or_else(SVector::zeros)
}

impl<const N: usize> JetScalar for DualSVec64<N> {
    fn output_jacobian<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<Self, NY>,
    ) -> SMatrix<Self, NU, NY>
    where
        M: OutputModel<NY, NC, NU>,
    {
        // eps1 carries the Newton directions, eps2 the coordinate direction j.
        let x = SVector::<HyperDualSVec64<N, NY>, NY>::from_fn(|i, _| {
            HyperDualSVec64::new(y[i].re, y[i].eps, Derivative::none(), Derivative::none())
                .derivative2(i)
        });
        let z = model.outputs(&x);
        SMatrix::from_fn(|k, j| {
            let d2 = z[k].eps2.0.map_or(0.0, |e| e[j]);
            let d12 = z[k]
                .eps1eps2
                .0
                .map_or_else(SVector::zeros, |e| e.column(j).into_owned());
            DualSVec64::new(d2, Derivative::some(d12))
        })
    }

    fn output_curvature<M, const NY: usize, const NC: usize, const NU: usize>(
        model: &M,
        y: &SVector<Self, NY>,
        v: &SVector<Self, NY>,
    ) -> SVector<Self, NU>
    where
        M: OutputModel<NY, NC, NU>,
    {
        // One pass per Newton direction l: x(e1, e2, e3) = y(e1) + (e2 + e3) v(e1),
        // whose e2 e3 part of h(x) is v^T h_yy v and e1 e2 e3 part its derivative.
        let (ye, ve) = (y.map(|x| eps(&x)), v.map(|x| eps(&x)));
        let mut re = SVector::<f64, NU>::zeros();
        let mut d = SMatrix::<f64, N, NU>::zeros();
        for l in 0..N {
            let x = SVector::<HyperHyperDual64, NY>::from_fn(|i, _| {
                HyperHyperDual64::new(
                    y[i].re, ye[i][l], v[i].re, v[i].re, ve[i][l], ve[i][l], 0.0, 0.0,
                )
            });
            let z = model.outputs(&x);
            for k in 0..NU {
                re[k] = z[k].eps2eps3;
                d[(l, k)] = z[k].eps1eps2eps3;
            }
        }
        SVector::from_fn(|k, _| DualSVec64::new(re[k], Derivative::some(d.column(k).into_owned())))
    }
}

/// `x` with unit derivative parts: the seed of a one-pass Jacobian in `x`.
pub(crate) fn seed<const N: usize>(x: &SVector<f64, N>) -> SVector<DualSVec64<N>, N> {
    SVector::from_fn(|i, _| DualSVec64::from_re(x[i]).derivative(i))
}
