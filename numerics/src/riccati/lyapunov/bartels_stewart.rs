//! Bartels and Stewart, "Solution of the matrix equation AX + XB = C",
//! Comm. ACM 15 (1972), for the Lyapunov equation `A^T X + X A + Q = 0`.
//!
//! With the real Schur form `A = U T U^T` and `Y = U^T X U` the equation
//! becomes `T^T Y + Y T = C`, `C = -U^T Q U`. For the diagonal blocks
//! `T_ii` (`1 x 1` or `2 x 2`) of the quasi-triangular `T`, block `(i, j)`
//! of it reads
//!
//! ```text
//! T_ii^T Y_ij + Y_ij T_jj = C_ij - sum_{k < i} T_ki^T Y_kj - sum_{l < j} Y_il T_lj,
//! ```
//!
//! so the blocks follow column block by column block, top to bottom, each
//! from a Sylvester equation of order at most `2 x 2` (a linear system of
//! order at most 4, by Gaussian elimination with partial pivoting). Then
//! `X = U Y U^T`. The cost is that of the Schur form plus `O(n^3)`; the
//! method is backward stable (Golub and Van Loan, "Matrix Computations",
//! 4th ed., Sec. 7.6.3).
//!
//! The solution is unique iff `lambda_i + lambda_j != 0` for all pairs of
//! eigenvalues of `A`; pairs closer to zero than rounding can resolve are
//! refused with [`RiccatiError::LyapunovSingular`].

use nalgebra::{DefaultAllocator, OMatrix};

use super::check_data;
use crate::linalg::{RealSchur, SquareAllocator, SquareDim};
use crate::riccati::dense::{check_finite, check_shape, is_finite, sym};
use crate::riccati::error::RiccatiError;

/// Solve `A^T X + X A + Q = 0` by Bartels-Stewart (see module docs). `Q`
/// symmetric gives symmetric `X` (the result is symmetrised).
pub fn solve_lyapunov<D: SquareDim>(
    a: &OMatrix<f64, D, D>,
    q: &OMatrix<f64, D, D>,
) -> Result<OMatrix<f64, D, D>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    check_data(a, q)?;
    let schur = RealSchur::new(a).ok_or(RiccatiError::EigenvalueFailure {
        what: "A of the Lyapunov equation",
    })?;
    lyapunov_from_schur(&schur, q)
}

/// Solve `A^T X + X A + Q = 0` given the real Schur form of `A` (for
/// callers that need the Schur form anyway, e.g. for the eigenvalues).
pub fn lyapunov_from_schur<D: SquareDim>(
    schur: &RealSchur<D>,
    q: &OMatrix<f64, D, D>,
) -> Result<OMatrix<f64, D, D>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let n = schur.t().nrows();
    check_shape("Q", q, n, n)?;
    check_finite("Q", q)?;
    check_separation(schur)?;
    let u = schur.u();
    let symmetric = q.transpose() == *q;
    let mut y = -(u.transpose() * q * u);
    solve_quasi_triangular(schur, &mut y, symmetric).ok_or(RiccatiError::LyapunovSingular)?;
    let x = u * y * u.transpose();
    if !is_finite(&x) {
        return Err(RiccatiError::LyapunovSingular);
    }
    Ok(if symmetric { sym(&x) } else { x })
}

/// Overwrite `C` (in `y`) with the solution `Y` of `T^T Y + Y T = C`, block
/// by block (see module docs). For symmetric `C` only the blocks on and
/// below the diagonal are solved for and mirrored, which halves the work.
/// `None` on a singular block system.
fn solve_quasi_triangular<D: SquareDim>(
    schur: &RealSchur<D>,
    y: &mut OMatrix<f64, D, D>,
    symmetric: bool,
) -> Option<()>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let t = schur.t();
    let n = t.nrows();
    let ts = t.as_slice();
    for (j0, qj) in schur.blocks() {
        for (i0, pi) in schur.blocks().skip_while(|&(i0, _)| symmetric && i0 < j0) {
            let ys = y.as_slice();
            let mut rhs = [0.0; 4];
            for c in 0..qj {
                for r in 0..pi {
                    let (row, col) = (i0 + r, j0 + c);
                    // Column-major storage: column `row` of T, column `col` of Y.
                    let t_row = &ts[row * n..row * n + i0];
                    let y_col = &ys[col * n..col * n + i0];
                    let above: f64 = t_row.iter().zip(y_col).map(|(a, b)| a * b).sum();
                    let t_col = &ts[col * n..col * n + j0];
                    // Row `row` of Y; for symmetric Y its (mirrored) column.
                    let left: f64 = if symmetric {
                        let y_row = &ys[row * n..row * n + j0];
                        y_row.iter().zip(t_col).map(|(a, b)| a * b).sum()
                    } else {
                        (0..j0).map(|l| ys[row + l * n] * t_col[l]).sum()
                    };
                    rhs[r + pi * c] = ys[row + col * n] - above - left;
                }
            }
            let mut block = solve_small_sylvester(t, (i0, pi), (j0, qj), rhs)?;
            if symmetric && i0 == j0 && pi == 2 {
                let off = 0.5 * (block[1] + block[2]);
                block[1] = off;
                block[2] = off;
            }
            for c in 0..qj {
                for r in 0..pi {
                    y[(i0 + r, j0 + c)] = block[r + pi * c];
                    if symmetric {
                        y[(j0 + c, i0 + r)] = block[r + pi * c];
                    }
                }
            }
        }
    }
    Some(())
}

/// Refuse `A` with an eigenvalue pair `lambda_i + lambda_j` within
/// rounding of zero (relative to `||A||_F`, the accuracy of the computed
/// eigenvalues).
fn check_separation<D: SquareDim>(schur: &RealSchur<D>) -> Result<(), RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let n = schur.t().nrows();
    let tol = 4.0 * n as f64 * f64::EPSILON * schur.t().norm();
    let tol_sq = tol * tol;
    let eigs = schur.eigenvalues();
    for i in 0..n {
        for j in i..n {
            if (eigs[i] + eigs[j]).norm_sqr() <= tol_sq {
                return Err(RiccatiError::LyapunovSingular);
            }
        }
    }
    Ok(())
}

/// `T_ii^T Y + Y T_jj = C` for one `p x q` block (`p, q <= 2`), with `Y`
/// and `C` stored column-major in `[f64; 4]`: the Kronecker system
/// `(I ⊗ T_ii^T + T_jj^T ⊗ I) vec Y = vec C` of order `p q`, by Gaussian
/// elimination with partial pivoting. `None` on a zero pivot.
fn solve_small_sylvester<D: SquareDim>(
    t: &OMatrix<f64, D, D>,
    (i0, p): (usize, usize),
    (j0, q): (usize, usize),
    mut rhs: [f64; 4],
) -> Option<[f64; 4]>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let m = p * q;
    if m == 1 {
        let d = t[(i0, i0)] + t[(j0, j0)];
        return (d != 0.0).then(|| [rhs[0] / d, 0.0, 0.0, 0.0]);
    }
    let mut k = [[0.0; 4]; 4];
    for c in 0..q {
        for r in 0..p {
            let row = r + p * c;
            for r2 in 0..p {
                k[row][r2 + p * c] += t[(i0 + r2, i0 + r)];
            }
            for c2 in 0..q {
                k[row][r + p * c2] += t[(j0 + c2, j0 + c)];
            }
        }
    }
    for col in 0..m {
        let mut piv = col;
        for row in col + 1..m {
            if k[row][col].abs() > k[piv][col].abs() {
                piv = row;
            }
        }
        if k[piv][col] == 0.0 {
            return None;
        }
        k.swap(col, piv);
        rhs.swap(col, piv);
        let (upper, lower) = k.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (i, row) in lower[..m - col - 1].iter_mut().enumerate() {
            let f = row[col] / pivot_row[col];
            for (x, p) in row[col..m].iter_mut().zip(&pivot_row[col..m]) {
                *x -= f * p;
            }
            rhs[col + 1 + i] -= f * rhs[col];
        }
    }
    for row in (0..m).rev() {
        let mut s = rhs[row];
        for c2 in row + 1..m {
            s -= k[row][c2] * rhs[c2];
        }
        rhs[row] = s / k[row][row];
    }
    Some(rhs)
}
