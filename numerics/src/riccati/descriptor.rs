//! LQR for regular descriptor systems `E x' = A x + B u` with singular `E`
//! (the linearised multibody DAE of the paper's Eq. 5, `x = [y, y', lambda]`,
//! `E = blockdiag(I, M, 0)`, index 3), in the spirit of Bender and Laub,
//! "The linear-quadratic optimal regulator for descriptor systems",
//! IEEE TAC 32 (1987): the cost `∫ x^T Q x + u^T R u dt` (Eq. 12) is
//! weighted on the full descriptor state and the Riccati equation is
//! formulated for the descriptor system itself, after restricting it to its
//! finite dynamics.
//!
//! # Method
//!
//! 1. **Shift.** Pick a real `s0` for which `s0 E - A` is best conditioned
//!    among a few candidates scaled by `||A|| / ||E||` (refuse with
//!    [`RiccatiError::SingularPencil`] if all are singular: the pencil is
//!    not regular).
//! 2. **Deflating subspaces.** `W = (s0 E - A)^{-1} E` maps a finite
//!    generalised eigenvalue `mu` to `1 / (s0 - mu) != 0` and the infinite
//!    ones to a nilpotent part, so `range(W^nu)`, `nu` = the index, is the
//!    right deflating subspace of the finite dynamics. It is computed by the
//!    subspace sequence `V_k = orth(W V_{k-1})` (SVD, rank tolerance
//!    `rank_tol`) until the rank stops falling; its dimension is
//!    `d = deg det(s E - A)` and the number of steps is the index `nu`. The
//!    same with `(s0 E - A)^{-T} E^T` gives the left finite deflating
//!    subspace `Y`. The infinite right subspace is `V_inf = ker(Y^T E)`, the
//!    infinite left one `U_inf = span(E V)^perp`. All four bases are
//!    orthonormal.
//! 3. **Decoupling.** With `x = V xi + V_inf eta`:
//!    `E_f xi' = A_f xi + B_f u` (`E_f = Y^T E V` nonsingular,
//!    `A_f = Y^T A V`, `B_f = Y^T B`) and
//!    `E_inf eta' = A_inf eta + B_inf u` with `N = A_inf^{-1} E_inf`
//!    nilpotent, so `eta = -sum_k N^k A_inf^{-1} B_inf u^(k)`.
//! 4. **Impulse-freeness.** The fast part may depend on `u` but not on its
//!    derivatives: `N A_inf^{-1} B_inf = 0` (equivalently
//!    `E_inf A_inf^{-1} B_inf = 0`) is required and checked; otherwise
//!    [`RiccatiError::ImpulsiveInput`]. Mechanical systems satisfy it: the
//!    multipliers depend on `u` algebraically. Then consistent states are
//!    `x = V xi + F u` with `F = -V_inf A_inf^{-1} B_inf`.
//! 5. **Cost.** `x^T Q x + u^T R u = xi^T Q_r xi + 2 xi^T S_r u + u^T R_r u`
//!    with `Q_r = V^T Q V`, `S_r = V^T Q F`, `R_r = R + F^T Q F`.
//! 6. **Riccati.** Solve the generalised CARE of [`super::generalized`] for
//!    `(E_f, A_f, B_f, Q_r, R_r, S_r)`, gain `K_r`, `u = -K_r xi`.
//! 7. **Back to x.** `xi = L x` with `L = E_f^{-1} Y^T E` (`L V = I`,
//!    `L V_inf = 0`), so `K = K_r L`. Because `K F = 0` the law
//!    `u = -K x` has no algebraic loop through the `u`-dependent part of
//!    `x`, and `K` has zero columns for directions in `ker E` (for the
//!    multibody DAE: the `lambda` columns vanish, as in the paper's Eq. 11
//!    where `K` acts on `[y, y']` only). The closed-loop pencil
//!    `(E, A - B K)` has the finite eigenvalues `eig(E_f, A_f - B_f K_r)` and
//!    the unchanged (impulse-free) infinite structure.
//!
//! Conditions: regular pencil; `(E_f, A_f, B_f)` stabilisable and
//! detectable w.r.t. the reduced weights (checked by the CARE); impulse-free
//! input map (checked). The rank decisions use a relative tolerance, so
//! finite eigenvalues much larger than `||A|| / ||E||` times `1/rank_tol`
//! would be mistaken for infinite ones.

use nalgebra::{Complex, DMatrix};

use super::care::CareOptions;
use super::dense::{
    check_finite, check_shape, check_symmetric, eigenvalues, inverse, range_and_complement, rcond,
    sym, sym_min_eigenvalue,
};
use super::error::RiccatiError;
use super::generalized::{gcare_with_options, GcareSolution};

/// Options for [`descriptor_lqr_with_options`].
#[derive(Debug, Clone, PartialEq)]
pub struct DescriptorOptions {
    /// Shift `s0`; `None` chooses one automatically.
    pub shift: Option<f64>,
    /// Relative singular-value tolerance for the rank decisions.
    pub rank_tol: f64,
    /// Tolerance of the impulse-freeness test `||E_inf A_inf^{-1} B_inf||`
    /// relative to `||E|| ||A_inf^{-1}|| ||B||` (Frobenius norms).
    pub impulse_tol: f64,
    /// Options of the reduced (generalised) CARE.
    pub care: CareOptions,
}

impl Default for DescriptorOptions {
    fn default() -> Self {
        DescriptorOptions {
            shift: None,
            rank_tol: 1e-10,
            impulse_tol: 1e-8,
            care: CareOptions::default(),
        }
    }
}

/// Finite/infinite decomposition of a regular pencil `(E, A)`.
#[derive(Debug, Clone)]
pub struct DeflatingSubspaces {
    /// Shift used.
    pub shift: f64,
    /// Right finite deflating subspace, orthonormal `N x d`.
    pub v: DMatrix<f64>,
    /// Left finite deflating subspace, orthonormal `N x d`.
    pub y: DMatrix<f64>,
    /// Right infinite deflating subspace, orthonormal `N x (N - d)`.
    pub v_inf: DMatrix<f64>,
    /// Left infinite deflating subspace, orthonormal `N x (N - d)`.
    pub u_inf: DMatrix<f64>,
    /// Index of nilpotency `nu` of the infinite part (0 if `E` is nonsingular).
    pub index: usize,
}

/// LQR gain for a descriptor system, see module docs.
#[derive(Debug, Clone)]
pub struct DescriptorLqr {
    /// Gain on the full descriptor state, `u = -K x` (`m x N`).
    pub k: DMatrix<f64>,
    /// Orthonormal basis `V` of the finite right deflating subspace (`N x d`).
    pub finite_basis: DMatrix<f64>,
    /// `F` (`N x m`): consistent states are `x = V xi + F u`.
    pub feedthrough: DMatrix<f64>,
    /// `L` (`d x N`): `xi = L x`.
    pub coordinates: DMatrix<f64>,
    /// Reduced descriptor system and weights `(E_f, A_f, B_f, Q_r, S_r, R_r)`.
    pub reduced: ReducedSystem,
    /// Solution of the reduced generalised CARE (gain `K_r = reduced_care.k`).
    pub reduced_care: GcareSolution,
    /// Finite closed-loop eigenvalues (all with negative real part).
    pub closed_loop_eigs: Vec<Complex<f64>>,
    /// Index of the pencil (nilpotency index of the infinite part).
    pub index: usize,
    /// Shift used for the deflating subspaces.
    pub shift: f64,
}

/// The finite dynamics `E_f xi' = A_f xi + B_f u` with its cost weights.
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    /// `Y^T E V` (nonsingular).
    pub e: DMatrix<f64>,
    /// `Y^T A V`.
    pub a: DMatrix<f64>,
    /// `Y^T B`.
    pub b: DMatrix<f64>,
    /// `V^T Q V`.
    pub q: DMatrix<f64>,
    /// `V^T Q F`.
    pub s: DMatrix<f64>,
    /// `R + F^T Q F`.
    pub r: DMatrix<f64>,
}

/// Choose the shift: best conditioned `s0 E - A` among scaled candidates.
fn choose_shift(e: &DMatrix<f64>, a: &DMatrix<f64>) -> Result<(f64, f64), RiccatiError> {
    let scale = {
        let en = e.norm();
        let an = a.norm();
        if en > 0.0 && an > 0.0 {
            an / en
        } else {
            1.0
        }
    };
    let candidates = [
        0.7236, -1.3178, 2.4511, 0.3119, -0.5813, 5.1397, -3.0711, 0.1093,
    ];
    let mut best = (0.0, -1.0);
    for c in candidates {
        let s0 = c * scale;
        let rc = rcond(&(e * s0 - a));
        if rc > best.1 {
            best = (s0, rc);
        }
    }
    if best.1 < 1e3 * f64::EPSILON {
        return Err(RiccatiError::SingularPencil);
    }
    Ok(best)
}

/// `range(W^nu)` by the subspace sequence; returns (basis, nu).
fn finite_subspace(w: &DMatrix<f64>, tol: f64) -> (DMatrix<f64>, usize) {
    let n = w.nrows();
    let mut v = DMatrix::<f64>::identity(n, n);
    let mut k = 0;
    loop {
        let (vn, _, _) = range_and_complement(&(w * &v), tol);
        if vn.ncols() == v.ncols() {
            return (v, k);
        }
        v = vn;
        k += 1;
        if v.ncols() == 0 {
            return (v, k);
        }
    }
}

/// Compute the finite and infinite deflating subspaces of the regular
/// pencil `(E, A)` (see module docs).
pub fn deflating_subspaces(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    shift: Option<f64>,
    rank_tol: f64,
) -> Result<DeflatingSubspaces, RiccatiError> {
    let n = a.nrows();
    if n == 0 {
        return Err(RiccatiError::EmptyProblem {
            what: "number of states",
        });
    }
    check_shape("E", e, n, n)?;
    check_shape("A", a, n, n)?;
    check_finite("E", e)?;
    check_finite("A", a)?;
    let s0 = match shift {
        Some(s) => {
            if rcond(&(e * s - a)) < 1e3 * f64::EPSILON {
                return Err(RiccatiError::InvalidArgument {
                    detail: format!("shift {s} is (numerically) a generalised eigenvalue"),
                });
            }
            s
        }
        None => choose_shift(e, a)?.0,
    };
    let m = e * s0 - a;
    let lu = m.clone().lu();
    let w = lu.solve(e).ok_or(RiccatiError::SingularPencil)?;
    let wt = m
        .transpose()
        .lu()
        .solve(&e.transpose())
        .ok_or(RiccatiError::SingularPencil)?;
    let (v, nu) = finite_subspace(&w, rank_tol);
    let (y, nu_l) = finite_subspace(&wt, rank_tol);
    let d = v.ncols();
    if y.ncols() != d || nu != nu_l {
        return Err(RiccatiError::InvalidArgument {
            detail: format!(
                "inconsistent rank decisions for the left ({}) and right ({d}) deflating \
                 subspaces; try another rank_tol",
                y.ncols()
            ),
        });
    }
    // V_inf = ker(Y^T E): complement of the row space of Y^T E.
    let yte = y.transpose() * e;
    let (_, v_inf, _) = range_and_complement(&yte.transpose(), rank_tol);
    // U_inf = span(E V)^perp
    let (_, u_inf, _) = range_and_complement(&(e * &v), rank_tol);
    if v_inf.ncols() != n - d || u_inf.ncols() != n - d {
        return Err(RiccatiError::InvalidArgument {
            detail: "deflating subspaces do not have complementary dimensions; try another \
                     rank_tol"
                .into(),
        });
    }
    Ok(DeflatingSubspaces {
        shift: s0,
        v,
        y,
        v_inf,
        u_inf,
        index: nu,
    })
}

/// Finite generalised eigenvalues of the regular pencil `(E, A)`
/// (`det(mu E - A) = 0`), from the nonzero eigenvalues `omega` of
/// `W = (s0 E - A)^{-1} E` restricted to its finite invariant subspace:
/// `mu = s0 - 1 / omega`.
pub fn finite_eigenvalues(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
) -> Result<Vec<Complex<f64>>, RiccatiError> {
    let ds = deflating_subspaces(e, a, None, 1e-10)?;
    let w = (e * ds.shift - a)
        .lu()
        .solve(e)
        .ok_or(RiccatiError::SingularPencil)?;
    let wf = ds.v.transpose() * w * &ds.v;
    let om = eigenvalues("W restricted to the finite subspace", &wf)?;
    Ok(om
        .iter()
        .map(|o| Complex::new(ds.shift, 0.0) - Complex::new(1.0, 0.0) / *o)
        .collect())
}

/// Descriptor LQR with default options (see module docs).
pub fn descriptor_lqr(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DescriptorLqr, RiccatiError> {
    descriptor_lqr_with_options(e, a, b, q, r, &DescriptorOptions::default())
}

/// Descriptor LQR (see module docs).
pub fn descriptor_lqr_with_options(
    e: &DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    opts: &DescriptorOptions,
) -> Result<DescriptorLqr, RiccatiError> {
    let n = a.nrows();
    let m = b.ncols();
    if m == 0 {
        return Err(RiccatiError::EmptyProblem {
            what: "number of inputs",
        });
    }
    check_shape("B", b, n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    check_finite("B", b)?;
    check_finite("Q", q)?;
    check_finite("R", r)?;
    let q = check_symmetric("Q", q)?;
    let r = check_symmetric("R", r)?;
    let qmin = sym_min_eigenvalue(&q);
    if !opts.care.allow_indefinite_q && qmin < -1e3 * f64::EPSILON * q.norm() {
        return Err(RiccatiError::QNotPositiveSemidefinite {
            min_eigenvalue: qmin,
        });
    }
    let ds = deflating_subspaces(e, a, opts.shift, opts.rank_tol)?;
    let d = ds.v.ncols();
    if d == 0 {
        return Err(RiccatiError::InvalidArgument {
            detail: "the pencil has no finite dynamics (deg det(sE - A) = 0)".into(),
        });
    }
    // fast part
    let feedthrough = if d < n {
        let e_inf = ds.u_inf.transpose() * e * &ds.v_inf;
        let a_inf = ds.u_inf.transpose() * a * &ds.v_inf;
        let b_inf = ds.u_inf.transpose() * b;
        let a_inf_inv = inverse(&a_inf).ok_or(RiccatiError::SingularPencil)?;
        let d0 = &a_inf_inv * &b_inf;
        let denom = e.norm() * a_inf_inv.norm() * b.norm();
        if denom > 0.0 {
            let rel = (&e_inf * &d0).norm() / denom;
            if rel > opts.impulse_tol {
                return Err(RiccatiError::ImpulsiveInput { relative_size: rel });
            }
        }
        -(&ds.v_inf * d0)
    } else {
        DMatrix::zeros(n, m)
    };
    let e_f = ds.y.transpose() * e * &ds.v;
    let a_f = ds.y.transpose() * a * &ds.v;
    let b_f = ds.y.transpose() * b;
    let q_r = sym(&(ds.v.transpose() * &q * &ds.v));
    let s_r = ds.v.transpose() * &q * &feedthrough;
    let r_r = sym(&(&r + feedthrough.transpose() * &q * &feedthrough));
    let reduced_care = gcare_with_options(&e_f, &a_f, &b_f, &q_r, &r_r, Some(&s_r), &opts.care)?;
    let e_f_inv = inverse(&e_f).ok_or(RiccatiError::Singular { what: "E_f" })?;
    let coordinates = e_f_inv * ds.y.transpose() * e;
    let k = &reduced_care.k * &coordinates;
    // verify: finite closed-loop eigenvalues, directly from the reduced pencil
    let acl_f = &a_f - &b_f * &reduced_care.k;
    let eigs = eigenvalues(
        "E_f^{-1} (A_f - B_f K_r)",
        &e_f.clone()
            .lu()
            .solve(&acl_f)
            .ok_or(RiccatiError::Singular { what: "E_f" })?,
    )?;
    if eigs.iter().any(|z| z.re.is_nan() || z.re >= 0.0) {
        return Err(RiccatiError::NoStabilisingSolution {
            detail: "finite closed-loop eigenvalue with non-negative real part".into(),
        });
    }
    Ok(DescriptorLqr {
        k,
        finite_basis: ds.v.clone(),
        feedthrough,
        coordinates,
        reduced: ReducedSystem {
            e: e_f,
            a: a_f,
            b: b_f,
            q: q_r,
            s: s_r,
            r: r_r,
        },
        reduced_care,
        closed_loop_eigs: eigs.iter().cloned().collect(),
        index: ds.index,
        shift: ds.shift,
    })
}
