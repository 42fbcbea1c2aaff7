//! The Kronecker (vectorised) form of `A^T X + X A + Q = 0`,
//! `(I ⊗ A^T + A^T ⊗ I) vec(X) = -vec(Q)`, solved by LU with partial
//! pivoting: `O(n^6)` work (a 144 x 144 system for `n = 12`), for any `A`
//! with `lambda_i + lambda_j != 0`.

use nalgebra::DMatrix;

use super::check_data;
use crate::riccati::dense::sym;
use crate::riccati::error::RiccatiError;

/// Solve `A^T X + X A + Q = 0` via the Kronecker (vectorised) form.
pub fn lyapunov_kronecker(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let n = check_data(a, q)?;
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
