//! Small dense linear-algebra helpers used by the Riccati solvers
//! (input checks, symmetric parts, eigenvalues with a bounded iteration
//! count, least squares, orthonormal bases).

use nalgebra::{Complex, DMatrix, Schur, SymmetricEigen};

use super::error::RiccatiError;

/// Check the shape of a matrix.
pub(crate) fn check_shape(
    what: &'static str,
    m: &DMatrix<f64>,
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
pub(crate) fn check_finite(what: &'static str, m: &DMatrix<f64>) -> Result<(), RiccatiError> {
    if m.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(RiccatiError::NonFinite { what })
    }
}

/// `(M + M^T) / 2`.
pub(crate) fn sym(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}

/// Relative asymmetry `||M - M^T||_F / ||M||_F` (0 for the zero matrix).
pub(crate) fn asymmetry(m: &DMatrix<f64>) -> f64 {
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
pub(crate) fn check_symmetric(
    what: &'static str,
    m: &DMatrix<f64>,
) -> Result<DMatrix<f64>, RiccatiError> {
    let a = asymmetry(m);
    if a > SYMMETRY_TOL {
        return Err(RiccatiError::NotSymmetric { what, asymmetry: a });
    }
    Ok(sym(m))
}

/// Smallest eigenvalue of a symmetric matrix.
pub(crate) fn sym_min_eigenvalue(m: &DMatrix<f64>) -> f64 {
    if m.nrows() == 0 {
        return 0.0;
    }
    SymmetricEigen::new(sym(m))
        .eigenvalues
        .iter()
        .cloned()
        .fold(f64::INFINITY, f64::min)
}

/// Eigenvalues of a general real square matrix (real Schur form with a
/// bounded number of QR sweeps).
pub(crate) fn eigenvalues(
    what: &'static str,
    m: &DMatrix<f64>,
) -> Result<Vec<Complex<f64>>, RiccatiError> {
    let n = m.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    let schur = Schur::try_new(m.clone(), f64::EPSILON, 1000 * n.max(10))
        .ok_or(RiccatiError::EigenvalueFailure { what })?;
    Ok(schur.complex_eigenvalues().iter().cloned().collect())
}

/// Largest real part of a set of eigenvalues (`-inf` for none).
pub(crate) fn max_real(eigs: &[Complex<f64>]) -> f64 {
    eigs.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// Least-squares solution of an over-determined, full-column-rank system
/// `M X = R` by Householder QR. Returns `None` if `M` is numerically
/// rank deficient (`|r_ii| <= rank_tol * max |r_jj|`).
pub(crate) fn lstsq(m: &DMatrix<f64>, rhs: &DMatrix<f64>, rank_tol: f64) -> Option<DMatrix<f64>> {
    let n = m.ncols();
    let qr = m.clone().qr();
    let r = qr.r();
    let dmax = (0..n).map(|i| r[(i, i)].abs()).fold(0.0, f64::max);
    let dmin = (0..n)
        .map(|i| r[(i, i)].abs())
        .fold(f64::INFINITY, f64::min);
    if dmax == 0.0 || dmin <= rank_tol * dmax {
        return None;
    }
    let qtb = qr.q().transpose() * rhs;
    r.solve_upper_triangular(&qtb)
}

/// Orthonormal basis of the column space of `m` and of its orthogonal
/// complement, split at numerical rank with relative tolerance `tol`
/// (singular values `> tol * sigma_max`). Returns `(range, complement, singular values)`.
pub(crate) fn range_and_complement(
    m: &DMatrix<f64>,
    tol: f64,
) -> (DMatrix<f64>, DMatrix<f64>, Vec<f64>) {
    let rows = m.nrows();
    // Work with a square (rows x rows) matrix so that U is complete.
    let mut sq = DMatrix::<f64>::zeros(rows, rows.max(m.ncols()));
    sq.view_mut((0, 0), (rows, m.ncols())).copy_from(m);
    let mut svd = sq.svd(true, false);
    svd.sort_by_singular_values();
    let u = svd.u.expect("U requested");
    let sv: Vec<f64> = svd.singular_values.iter().cloned().collect();
    let smax = sv.first().cloned().unwrap_or(0.0);
    let rank = sv.iter().filter(|&&s| s > tol * smax && s > 0.0).count();
    let range = u.columns(0, rank).into_owned();
    let comp = u.columns(rank, rows - rank).into_owned();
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
pub(crate) fn relative_residual(res: &DMatrix<f64>, scale: f64) -> f64 {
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
