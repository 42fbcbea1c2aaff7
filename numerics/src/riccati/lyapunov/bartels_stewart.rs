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

/// Solve `T^T Y + Y T = C` in the Schur basis of `A` (`C = U^T (-Q) U`
/// given, overwritten with `Y`; `X = U Y U^T`): the step of
/// [`lyapunov_from_schur`] without its two changes of basis, for callers
/// that iterate in that basis (the chord steps of the CARE solver).
/// `C` must be symmetric; the caller checks the separation of the
/// eigenvalues once per Schur form ([`check_separation`]).
pub(crate) fn solve_in_schur_basis<D: SquareDim>(
    schur: &RealSchur<D>,
    c: &mut OMatrix<f64, D, D>,
) -> Result<(), RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    solve_quasi_triangular(schur, c, true).ok_or(RiccatiError::LyapunovSingular)?;
    if !is_finite(c) {
        return Err(RiccatiError::LyapunovSingular);
    }
    Ok(())
}

/// Overwrite `C` (in `y`) with the solution `Y` of `T^T Y + Y T = C`, block
/// by block (see module docs). For symmetric `C` only the blocks on and
/// below the diagonal are solved for and mirrored, which halves the work.
/// `None` on a singular block system. On raw column-major slices: at the
/// sizes of the designs (8 x 8) index checks and iterator adaptors would
/// cost more than the arithmetic.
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
    let (ts, ys) = (t.as_slice(), y.as_mut_slice());
    // The sizes of the designs with `n` a constant: the loops unrolled,
    // the index checks gone.
    macro_rules! sizes {
        ($($k:literal),*) => {
            match n {
                $($k => quasi_triangular_core(ts, ys, $k, symmetric),)*
                _ => quasi_triangular_core(ts, ys, n, symmetric),
            }
        };
    }
    sizes!(4, 6, 8, 12)
}

/// [`solve_quasi_triangular`] on the column-major `n x n` slices of `T`
/// and `Y`, column block by column block: the right-hand sides of a
/// column are updated in place with the finished columns (`Y_il T_lj`,
/// `l < j`) and, for symmetric `Y`, with the rows above the diagonal block
/// known by symmetry; then the blocks are solved top to bottom, each
/// subtracting `T_ki^T Y_kj` from the rows below it (forward
/// substitution on contiguous columns).
#[inline(always)]
fn quasi_triangular_core(ts: &[f64], ys: &mut [f64], n: usize, symmetric: bool) -> Option<()> {
    let (ts, ys) = (&ts[..n * n], &mut ys[..n * n]);
    // A nonzero subdiagonal entry `t[k+1, k]` starts a 2 x 2 block.
    let block = |k: usize| {
        if k + 1 < n && ts[k * n + k + 1] != 0.0 {
            2
        } else {
            1
        }
    };
    let mut j0 = 0;
    while j0 < n {
        let qj = block(j0);
        // For symmetric Y the rows above the column block are known.
        let first = if symmetric { j0 } else { 0 };
        for col in j0..j0 + qj {
            let (done, rest) = ys.split_at_mut(col * n);
            let w = &mut rest[first..n];
            for l in 0..j0 {
                let s = ts[l + col * n];
                if s != 0.0 {
                    for (wi, y) in w.iter_mut().zip(&done[l * n + first..l * n + n]) {
                        *wi -= y * s;
                    }
                }
            }
            if symmetric {
                for k in 0..j0 {
                    let yk = done[col + k * n];
                    if yk != 0.0 {
                        for (r, wi) in w.iter_mut().enumerate() {
                            *wi -= ts[k + (first + r) * n] * yk;
                        }
                    }
                }
            }
        }
        let mut i0 = first;
        while i0 < n {
            let pi = block(i0);
            let mut rhs = [0.0; 4];
            for c in 0..qj {
                for r in 0..pi {
                    rhs[r + pi * c] = ys[i0 + r + (j0 + c) * n];
                }
            }
            let mut block_y = solve_small_sylvester(ts, n, (i0, pi), (j0, qj), rhs)?;
            if symmetric && i0 == j0 && pi == 2 {
                let off = 0.5 * (block_y[1] + block_y[2]);
                block_y[1] = off;
                block_y[2] = off;
            }
            for c in 0..qj {
                let col = j0 + c;
                for r in 0..pi {
                    let (row, y) = (i0 + r, block_y[r + pi * c]);
                    ys[row + col * n] = y;
                    if symmetric {
                        ys[col + row * n] = y;
                    }
                    // The rows below: T(row, k) y for k > the block.
                    if y != 0.0 {
                        for k in i0 + pi..n {
                            ys[k + col * n] -= ts[row + k * n] * y;
                        }
                    }
                }
            }
            i0 += pi;
        }
        j0 += qj;
    }
    Some(())
}

/// Refuse `A` with an eigenvalue pair `lambda_i + lambda_j` within
/// rounding of zero (relative to `||A||_F`, the accuracy of the computed
/// eigenvalues).
pub(crate) fn check_separation<D: SquareDim>(schur: &RealSchur<D>) -> Result<(), RiccatiError>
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
#[inline(always)]
fn solve_small_sylvester(
    ts: &[f64],
    n: usize,
    (i0, p): (usize, usize),
    (j0, q): (usize, usize),
    mut rhs: [f64; 4],
) -> Option<[f64; 4]> {
    // Column-major `n x n` T.
    let t = |i: usize, j: usize| ts[i + j * n];
    let m = p * q;
    if m == 1 {
        let d = t(i0, i0) + t(j0, j0);
        return (d != 0.0).then(|| [rhs[0] / d, 0.0, 0.0, 0.0]);
    }
    let mut k = [[0.0; 4]; 4];
    for c in 0..q {
        for r in 0..p {
            let row = r + p * c;
            for r2 in 0..p {
                k[row][r2 + p * c] += t(i0 + r2, i0 + r);
            }
            for c2 in 0..q {
                k[row][r + p * c2] += t(j0 + c2, j0 + c);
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
