//! Forward-mode derivatives with dual numbers: exact Jacobians of any
//! function written generically over [`crate::model::Scalar`].

use nalgebra::{DMatrix, DVector};
use num_dual::Dual64;

/// Jacobian `df/dx` at `x`, one forward pass per column.
pub fn jacobian<F>(f: F, x: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>)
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
