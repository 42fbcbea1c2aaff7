//! Small dense helpers used by the Riccati solvers: input checks,
//! symmetric parts, eigenvalue tests, residual norms; size-generic where
//! the generic solvers use them, `DMatrix` where only the descriptor
//! solvers do (orthonormal bases, condition numbers).

use nalgebra::allocator::Allocator;
use nalgebra::storage::Storage;
use nalgebra::{Complex, DMatrix, DefaultAllocator, Dim, Matrix, OMatrix, OVector, SymmetricEigen};

use super::error::RiccatiError;
use crate::linalg::{CholeskyFactor, RealSchur, SquareAllocator, SquareDim};

/// Check the shape of a matrix.
pub(crate) fn check_shape<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    what: &'static str,
    m: &Matrix<f64, R, C, S>,
    rows: usize,
    cols: usize,
) -> Result<(), RiccatiError> {
    if m.nrows() != rows || m.ncols() != cols {
        return Err(RiccatiError::DimensionMismatch {
            what,
            expected: (rows, cols),
            found: (m.nrows(), m.ncols()),
        });
    }
    Ok(())
}

/// Check that all entries are finite.
pub(crate) fn check_finite<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    what: &'static str,
    m: &Matrix<f64, R, C, S>,
) -> Result<(), RiccatiError> {
    if is_finite(m) {
        Ok(())
    } else {
        Err(RiccatiError::NonFinite { what })
    }
}

/// All entries finite.
pub(crate) fn is_finite<R: Dim, C: Dim, S: Storage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> bool {
    m.iter().all(|v| v.is_finite())
}

/// `(M + M^T) / 2`.
pub(crate) fn sym<D: Dim, S: Storage<f64, D, D>>(m: &Matrix<f64, D, D, S>) -> OMatrix<f64, D, D>
where
    DefaultAllocator: Allocator<D, D>,
{
    (m + m.transpose()) * 0.5
}

/// Relative asymmetry `||M - M^T||_F / ||M||_F` (0 for the zero matrix).
pub(crate) fn asymmetry<D: Dim, S: Storage<f64, D, D>>(m: &Matrix<f64, D, D, S>) -> f64
where
    DefaultAllocator: Allocator<D, D>,
{
    let nrm = m.norm();
    if nrm == 0.0 {
        0.0
    } else {
        (m - m.transpose()).norm() / nrm
    }
}

/// Tolerance on the relative asymmetry of user-supplied symmetric matrices.
pub(crate) const SYMMETRY_TOL: f64 = 1e-10;

/// Check symmetry (relative) and return the symmetric part.
pub(crate) fn check_symmetric<D: Dim, S: Storage<f64, D, D>>(
    what: &'static str,
    m: &Matrix<f64, D, D, S>,
) -> Result<OMatrix<f64, D, D>, RiccatiError>
where
    DefaultAllocator: Allocator<D, D>,
{
    let a = asymmetry(m);
    if a > SYMMETRY_TOL {
        return Err(RiccatiError::NotSymmetric { what, asymmetry: a });
    }
    Ok(sym(m))
}

/// Smallest eigenvalue of the symmetric part of `m`.
pub(crate) fn sym_min_eigenvalue<D: SquareDim>(m: &OMatrix<f64, D, D>) -> f64
where
    DefaultAllocator: SquareAllocator<D>,
{
    if m.nrows() == 0 {
        return 0.0;
    }
    SymmetricEigen::new(sym(m))
        .eigenvalues
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min)
}

/// A Cholesky factorisation of `sym(m) - shift I` exists, i.e.
/// `lambda_min(sym(m)) > shift` to working precision; a fraction of the
/// cost of the eigenvalues.
pub(crate) fn exceeds_shift<D: SquareDim>(m: &OMatrix<f64, D, D>, shift: f64) -> bool
where
    DefaultAllocator: SquareAllocator<D>,
{
    let mut shifted = sym(m);
    for i in 0..shifted.nrows() {
        shifted[(i, i)] -= shift;
    }
    CholeskyFactor::new(&shifted).is_some()
}

/// `None` if [`exceeds_shift`] proves `lambda_min(sym(m)) > shift`;
/// otherwise the smallest eigenvalue, for the caller's own test and error
/// message (computed only near or past the bound).
pub(crate) fn min_eigenvalue_unless_above<D: SquareDim>(
    m: &OMatrix<f64, D, D>,
    shift: f64,
) -> Option<f64>
where
    DefaultAllocator: SquareAllocator<D>,
{
    (!exceeds_shift(m, shift)).then(|| sym_min_eigenvalue(m))
}

/// Eigenvalues of a general real square matrix (real Schur form with a
/// bounded number of QR sweeps).
pub(crate) fn eigenvalues<D: SquareDim>(
    what: &'static str,
    m: &OMatrix<f64, D, D>,
) -> Result<OVector<Complex<f64>, D>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    Ok(RealSchur::new(m)
        .ok_or(RiccatiError::EigenvalueFailure { what })?
        .eigenvalues())
}

/// Largest real part of a set of eigenvalues (`-inf` for none).
pub(crate) fn max_real(eigs: &[Complex<f64>]) -> f64 {
    eigs.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// Maximum absolute column sum.
pub(crate) fn norm1<R: Dim, C: Dim, S: Storage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> f64 {
    m.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Orthonormal basis of the column space of `m` and of its orthogonal
/// complement, split at numerical rank with relative tolerance `tol`
/// (singular values `> tol * sigma_max`). Returns `(range, complement, singular values)`.
///
/// The rank comes from the singular values; the bases from a
/// column-pivoted Householder QR. nalgebra's SVD can return left singular
/// vectors whose range is off by far more than round-off when tiny nonzero
/// singular values are present (nalgebra issue 1172): for the descriptor
/// LQR of scenario S1 that moved the finite deflating subspace by 4e-5 rad
/// and the gain by 4e-6. The pivoted QR's range is accurate to round-off.
pub(crate) fn range_and_complement(
    m: &DMatrix<f64>,
    tol: f64,
) -> (DMatrix<f64>, DMatrix<f64>, Vec<f64>) {
    let rows = m.nrows();
    // Work with at least as many columns as rows so that Q is complete.
    let mut sq = DMatrix::<f64>::zeros(rows, rows.max(m.ncols()));
    sq.view_mut((0, 0), (rows, m.ncols())).copy_from(m);
    let mut sv: Vec<f64> = sq.clone().singular_values().iter().cloned().collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    let smax = sv.first().cloned().unwrap_or(0.0);
    let rank = sv.iter().filter(|&&s| s > tol * smax && s > 0.0).count();
    let q = sq.col_piv_qr().q();
    let range = q.columns(0, rank).into_owned();
    let comp = q.columns(rank, rows - rank).into_owned();
    (range, comp, sv)
}

/// Inverse via LU, `None` if singular.
pub(crate) fn inverse(m: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    m.clone().lu().try_inverse()
}

/// Reciprocal 2-norm condition number `sigma_min / sigma_max` of a square matrix.
pub(crate) fn rcond(m: &DMatrix<f64>) -> f64 {
    let sv = m.clone().singular_values();
    let smax = sv.iter().cloned().fold(0.0, f64::max);
    let smin = sv.iter().cloned().fold(f64::INFINITY, f64::min);
    if smax == 0.0 {
        0.0
    } else {
        smin / smax
    }
}

/// `||res|| / scale`, or `||res||` when the scale is zero (a trivial problem).
pub(crate) fn relative_residual<R: Dim, C: Dim, S: Storage<f64, R, C>>(
    res: &Matrix<f64, R, C, S>,
    scale: f64,
) -> f64 {
    if scale > 0.0 {
        res.norm() / scale
    } else {
        res.norm()
    }
}

/// Refuse a problem without states or without inputs.
pub(crate) fn check_nonempty(n: usize, m: usize) -> Result<(), RiccatiError> {
    if n == 0 {
        return Err(RiccatiError::EmptyProblem {
            what: "number of states",
        });
    }
    if m == 0 {
        return Err(RiccatiError::EmptyProblem {
            what: "number of inputs",
        });
    }
    Ok(())
}
