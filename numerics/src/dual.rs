//! Forward-mode derivatives with dual numbers: exact Jacobians of any
//! function written generically over [`crate::model::Scalar`].
//!
//! - [`jacobian`]: fixed sizes, one pass with a vector dual number
//!   ([`DualSVec64`], its derivative part on the stack) carrying all `N`
//!   directions at once;
//! - [`jacobian_dyn`]: sizes known only at run time (the unknowns of a
//!   static equilibrium or of an inverse-model step), one pass of a scalar
//!   dual number per column.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use num_dual::{Dual64, DualSVec64};

/// `f(x)` and `df/dx` at `x`, in one pass.
pub fn jacobian<F, const N: usize, const M: usize>(
    f: F,
    x: &SVector<f64, N>,
) -> (SVector<f64, M>, SMatrix<f64, M, N>)
where
    F: Fn(&SVector<DualSVec64<N>, N>) -> SVector<DualSVec64<N>, M>,
{
    let xd = SVector::<DualSVec64<N>, N>::from_fn(|i, _| DualSVec64::from_re(x[i]).derivative(i));
    let fx = f(&xd);
    let value = fx.map(|d| d.re);
    let mut jac = SMatrix::<f64, M, N>::zeros();
    for (i, d) in fx.iter().enumerate() {
        if let Some(eps) = d.eps.0.as_ref() {
            jac.row_mut(i).copy_from(&eps.transpose());
        }
    }
    (value, jac)
}

/// `f(x)` and `df/dx` at `x` for run-time sizes, one forward pass per column.
pub fn jacobian_dyn<F>(f: F, x: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>)
where
    F: Fn(&DVector<Dual64>) -> DVector<Dual64>,
{
    let n = x.len();
    let mut value = DVector::zeros(0);
    let mut jac = DMatrix::zeros(0, n);
    for k in 0..n {
        let xd = DVector::from_iterator(
            n,
            x.iter().enumerate().map(|(i, &v)| {
                if i == k {
                    Dual64::from_re(v).derivative()
                } else {
                    Dual64::from_re(v)
                }
            }),
        );
        let fx = f(&xd);
        if k == 0 {
            value = fx.map(|d| d.re);
            jac = DMatrix::zeros(fx.len(), n);
        }
        for (i, d) in fx.iter().enumerate() {
            jac[(i, k)] = d.eps;
        }
    }
    if n == 0 {
        let fx = f(&DVector::zeros(0));
        value = fx.map(|d| d.re);
        jac = DMatrix::zeros(fx.len(), 0);
    }
    (value, jac)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scalar;

    fn f<T: Scalar>(x: &SVector<T, 2>) -> SVector<T, 3> {
        SVector::<T, 3>::new(x[0] * x[1], x[0].sin(), x[1] * x[1] * x[1])
    }

    #[test]
    fn one_pass_and_per_column_jacobians_agree_with_the_closed_form() {
        let x = SVector::<f64, 2>::new(0.7, -1.3);
        let (v, j) = jacobian(f, &x);
        let exact = SMatrix::<f64, 3, 2>::new(x[1], x[0], x[0].cos(), 0.0, 0.0, 3.0 * x[1] * x[1]);
        assert!((j - exact).amax() < 1e-15);
        assert!((v - f(&x)).amax() == 0.0);
        let (vd, jd) = jacobian_dyn(
            |w: &DVector<Dual64>| {
                let r = f(&SVector::<Dual64, 2>::new(w[0], w[1]));
                DVector::from_column_slice(r.as_slice())
            },
            &DVector::from_column_slice(x.as_slice()),
        );
        assert!((jd - DMatrix::from_column_slice(3, 2, j.as_slice())).amax() < 1e-15);
        assert_eq!(vd.as_slice(), v.as_slice());
    }
}
