//! Continuous Lyapunov equation `A^T X + X A + Q = 0`.
//!
//! Neither `nalgebra` nor `faer` offers Bartels-Stewart (it needs a real
//! Schur form and a quasi-triangular Sylvester solve), so two methods are
//! provided:
//!
//! * [`lyapunov_kronecker`]: the Kronecker form
//!   `(I ⊗ A^T + A^T ⊗ I) vec(X) = -vec(Q)` solved by LU with partial
//!   pivoting; `O(n^6)` work (a 144 x 144 system for `n = 12`). It works
//!   for any `A` with `lambda_i + lambda_j != 0`.
//! * [`lyapunov_sign`]: the matrix sign iteration of Roberts (1971/1980),
//!   `A_{k+1} = (A_k/c + c A_k^{-1})/2`,
//!   `Q_{k+1} = (Q_k/c + c A_k^{-T} Q_k A_k^{-1})/2`, `X = Q_inf / 2`, with
//!   determinant scaling; `O(n^3)` per step, requires `A` Hurwitz (which
//!   holds in Newton-Kleinman, where `A` is the current closed loop).
//!
//! [`solve_lyapunov`] uses the Kronecker form for `n <= 6` and the sign
//! iteration above, falling back to the Kronecker form for `n <= 12` if the
//! sign iteration fails (non-Hurwitz `A`). The crossover is a timing
//! choice: at `n = 12` the sign iteration makes a whole CARE solve about
//! 2.5 times faster than with the Kronecker form.

use nalgebra::DMatrix;

use super::dense::{check_finite, check_shape, inverse, sym};
use super::error::RiccatiError;

/// Largest `n` for which [`solve_lyapunov`] uses the Kronecker form first.
pub const KRONECKER_MAX_N: usize = 6;

/// Largest `n` for which [`solve_lyapunov`] falls back to the Kronecker form.
pub const KRONECKER_FALLBACK_MAX_N: usize = 12;

/// Solve `A^T X + X A + Q = 0` (choosing the method by size, see module docs).
/// `Q` symmetric gives symmetric `X`; the result is symmetrised.
pub fn solve_lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    if a.nrows() <= KRONECKER_MAX_N {
        return lyapunov_kronecker(a, q);
    }
    match lyapunov_sign(a, q) {
        Err(RiccatiError::LyapunovSingular) if a.nrows() <= KRONECKER_FALLBACK_MAX_N => {
            lyapunov_kronecker(a, q)
        }
        other => other,
    }
}

fn check(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<usize, RiccatiError> {
    let n = a.nrows();
    check_shape("A", a, n, n)?;
    check_shape("Q", q, n, n)?;
    check_finite("A", a)?;
    check_finite("Q", q)?;
    Ok(n)
}

/// Solve `A^T X + X A + Q = 0` via the Kronecker (vectorised) form.
pub fn lyapunov_kronecker(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let n = check(a, q)?;
    let nn = n * n;
    // Column-major vec: vec(A^T X) = (I ⊗ A^T) vec X, vec(X A) = (A^T ⊗ I) vec X.
    let mut k = DMatrix::<f64>::zeros(nn, nn);
    for j in 0..n {
        for i in 0..n {
            let row = i + j * n;
            // (A^T X)_{ij} = sum_l A_{li} X_{lj}
            for l in 0..n {
                k[(row, l + j * n)] += a[(l, i)];
            }
            // (X A)_{ij} = sum_l X_{il} A_{lj}
            for l in 0..n {
                k[(row, i + l * n)] += a[(l, j)];
            }
        }
    }
    let rhs = DMatrix::from_iterator(nn, 1, q.iter().map(|v| -v));
    let lu = k.lu();
    let x = lu.solve(&rhs).ok_or(RiccatiError::LyapunovSingular)?;
    if !x.iter().all(|v| v.is_finite()) {
        return Err(RiccatiError::LyapunovSingular);
    }
    let xm = DMatrix::from_iterator(n, n, x.iter().cloned());
    Ok(if q.transpose() == *q { sym(&xm) } else { xm })
}

/// Solve `A^T X + X A + Q = 0` for Hurwitz `A` by the scaled sign iteration.
pub fn lyapunov_sign(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = check(a, q)?;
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
