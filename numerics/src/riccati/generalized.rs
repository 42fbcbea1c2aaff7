//! Generalised CARE for descriptor systems `E x' = A x + B u` with
//! **nonsingular** `E`:
//!
//! ```text
//! E^T P A + A^T P E - (E^T P B + S) R^{-1} (B^T P E + S^T) + Q = 0,
//! K = R^{-1} (B^T P E + S^T),   u = -K x.
//! ```
//!
//! # Reduction
//!
//! With `X = E^T P E`, `A_e = E^{-1} A`, `B_e = E^{-1} B`:
//! `E^T P A = X A_e`, `A^T P E = A_e^T X`, `E^T P B = X B_e`, so the
//! equation is the standard CARE
//! `A_e^T X + X A_e - (X B_e + S) R^{-1} (B_e^T X + S^T) + Q = 0`, and the
//! gain is the same, `K = R^{-1} (B_e^T X + S^T)`; `P = E^{-T} X E^{-1}`.
//! The closed loop `E x' = (A - B K) x` has the eigenvalues of
//! `A_e - B_e K`. The reduction costs accuracy proportional to `cond(E)`;
//! it is refused (with [`RiccatiError::Singular`]) when `E` is numerically
//! singular -- use [`super::descriptor::descriptor_lqr`] then.

use nalgebra::{Complex, DMatrix};

use super::care::{care_with_options, CareOptions};
use super::dense::{check_finite, check_shape, rcond, relative_residual, sym};
use super::error::RiccatiError;

/// Solution of the generalised CARE.
#[derive(Debug, Clone)]
pub struct GcareSolution {
    /// `P = P^T`, solution of the generalised CARE.
    pub p: DMatrix<f64>,
    /// `X = E^T P E`, the solution of the equivalent standard CARE.
    pub x: DMatrix<f64>,
    /// Gain `K = R^{-1} (B^T P E + S^T)`, `u = -K x`.
    pub k: DMatrix<f64>,
    /// Eigenvalues of the closed-loop pencil `(E, A - B K)`.
    pub closed_loop_eigs: Vec<Complex<f64>>,
    /// Relative residual of the generalised equation (same normalisation as
    /// [`super::care::care_residual`]).
    pub residual_rel: f64,
}

/// Residual of the generalised CARE and its relative size.
pub fn gcare_residual(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
    p: &DMatrix<f64>,
) -> (DMatrix<f64>, f64) {
    let etp = e.transpose() * p;
    let mut epbs = &etp * b;
    if let Some(s) = s {
        epbs += s;
    }
    let quad = &epbs
        * r.clone()
            .lu()
            .solve(&epbs.transpose())
            .unwrap_or_else(|| DMatrix::from_element(b.ncols(), b.nrows(), f64::NAN));
    let epa = &etp * a;
    let res = &epa + epa.transpose() - &quad + q;
    let scale = 2.0 * epa.norm() + quad.norm() + q.norm();
    let rel = relative_residual(&res, scale);
    (res, rel)
}

/// Solve the generalised CARE with nonsingular `E` (default CARE options).
pub fn gcare(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
) -> Result<GcareSolution, RiccatiError> {
    gcare_with_options(e, a, b, q, r, s, &CareOptions::default())
}

/// Solve the generalised CARE with nonsingular `E`.
pub fn gcare_with_options(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
    opts: &CareOptions,
) -> Result<GcareSolution, RiccatiError> {
    let n = a.nrows();
    check_shape("E", e, n, n)?;
    check_finite("E", e)?;
    check_shape("A", a, n, n)?;
    check_shape("B", b, n, b.ncols())?;
    if n == 0 {
        return Err(RiccatiError::EmptyProblem {
            what: "number of states",
        });
    }
    if rcond(e) < 1e2 * f64::EPSILON {
        return Err(RiccatiError::Singular {
            what: "E (use descriptor_lqr for singular E)",
        });
    }
    let lu = e.clone().lu();
    let a_e = lu.solve(a).ok_or(RiccatiError::Singular { what: "E" })?;
    let b_e = lu.solve(b).ok_or(RiccatiError::Singular { what: "E" })?;
    let sol = care_with_options(&a_e, &b_e, q, r, s, opts)?;
    let einv = lu
        .try_inverse()
        .ok_or(RiccatiError::Singular { what: "E" })?;
    let p = sym(&(einv.transpose() * &sol.p * &einv));
    let (_, residual_rel) = gcare_residual(e, a, b, q, r, s, &p);
    let closed_loop_eigs = sol.closed_loop_eigs()?.iter().cloned().collect();
    Ok(GcareSolution {
        p,
        x: sol.p,
        k: sol.k,
        closed_loop_eigs,
        residual_rel,
    })
}
