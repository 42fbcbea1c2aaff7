//! `A^T X + X A + Q = 0` for Hurwitz `A` by the matrix sign iteration of
//! Roberts (1971/1980),
//! `A_{k+1} = (A_k/c + c A_k^{-1})/2`,
//! `Q_{k+1} = (Q_k/c + c A_k^{-T} Q_k A_k^{-1})/2`, `X = Q_inf / 2`, with
//! determinant scaling; `O(n^3)` per step.

use nalgebra::DMatrix;

use super::check_data;
use crate::riccati::dense::{inverse, sym};
use crate::riccati::error::RiccatiError;

/// Solve `A^T X + X A + Q = 0` for Hurwitz `A` by the scaled sign iteration.
pub fn lyapunov_sign(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = check_data(a, q)?;
    let mut ak = a.clone();
    let mut qk = q.clone();
    let mut scaling = true;
    for _ in 0..100 {
        let lu = ak.clone().lu();
        let logdet: f64 = (0..n).map(|i| lu.u()[(i, i)].abs().ln()).sum();
        let inv = inverse(&ak).ok_or(RiccatiError::LyapunovSingular)?;
        let c = if scaling {
            (logdet / n as f64).exp()
        } else {
            1.0
        };
        let anew = (&ak / c + &inv * c) * 0.5;
        let qnew = (&qk / c + inv.transpose() * &qk * &inv * c) * 0.5;
        let change = (&anew - &ak).norm() / anew.norm();
        ak = anew;
        qk = sym(&qnew);
        if !change.is_finite() {
            return Err(RiccatiError::LyapunovSingular);
        }
        if change < 1e-2 {
            scaling = false;
        }
        if change < 1e-14 {
            break;
        }
    }
    // A_k must have converged to -I (A Hurwitz).
    let dev = (&ak + DMatrix::<f64>::identity(n, n)).norm() / (n as f64).sqrt();
    if dev > 1e-8 {
        return Err(RiccatiError::LyapunovSingular);
    }
    Ok(qk * 0.5)
}
