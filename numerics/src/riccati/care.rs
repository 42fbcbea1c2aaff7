//! Continuous algebraic Riccati equation (CARE)
//!
//! ```text
//! A^T P + P A - (P B + S) R^{-1} (B^T P + S^T) + Q = 0,     K = R^{-1} (B^T P + S^T),
//! ```
//!
//! whose stabilising solution gives the LQR law `u = -K x` minimising
//! `∫ x^T Q x + 2 x^T S u + u^T R u dt` (the paper's Eq. 12 with `S = 0`;
//! the factor 1/2 there does not change the gain). The paper writes the law
//! as `u = K (x - x_d)` (Eq. 11); its `K` is the negative of ours.
//!
//! # Method
//!
//! The textbook methods (Laub's Schur method, the QZ method of SLICOT
//! `SB02OD`, SciPy's `solve_continuous_are`) need an *ordered* real Schur
//! or QZ decomposition. Neither `nalgebra` nor `faer` provides eigenvalue
//! reordering, so we use instead
//!
//! 1. the cross term is removed: `A_s = A - B R^{-1} S^T`,
//!    `Q_s = Q - S R^{-1} S^T`, `G = B R^{-1} B^T`;
//! 2. the **matrix sign function** of the Hamiltonian
//!    `H = [A_s, -G; -Q_s, -A_s^T]` by Newton's iteration with determinant
//!    scaling (Byers 1987; Gardiner and Laub 1986, "A generalization of the
//!    matrix-sign-function solution for algebraic Riccati equations",
//!    Int. J. Control 44; the approach Drake uses in
//!    `ContinuousAlgebraicRiccatiEquation`). The stable invariant subspace
//!    `[I; P]` satisfies `(sign(H) + I) [I; P] = 0`, i.e. the over-determined
//!    system `[W12; W22 + I] P = -[W11 + I; W21]`, solved by least squares
//!    (Householder QR);
//! 3. **Newton-Kleinman refinement** in defect-correction form: with the
//!    residual `F(P)` and the closed loop `A_c = A_s - G P`, solve the
//!    Lyapunov equation `A_c^T D + D A_c + F(P) = 0` and set `P <- P + D`
//!    (Kleinman 1968; Benner and Byers 1998). Each step is a Lyapunov solve
//!    ([`super::lyapunov::solve_lyapunov`]); steps are taken while the
//!    residual decreases.
//!
//! The sign function is not backward stable in the strict sense, but with
//! determinant scaling it is accurate to roughly `eps * cond(sign(H))`
//! (Byers 1987; Bai and Demmel 1998), which is more than enough as a
//! stabilising starting guess; Newton's method converges quadratically from
//! there and recovers the accuracy allowed by the conditioning of the CARE
//! itself. The result is then verified (symmetric, positive semidefinite,
//! `Re eig(A - B K) < 0`) and refused with a [`RiccatiError`] otherwise.
//!
//! The relative residual reported is
//! `||Res||_F / (||A^T P||_F + ||P A||_F + ||(PB+S) R^{-1} (B^T P+S^T)||_F + ||Q||_F)`.

use nalgebra::{Complex, DMatrix};

use super::dense::{
    check_finite, check_nonempty, check_shape, check_symmetric, eigenvalues, lstsq, max_real,
    relative_residual, sym, sym_min_eigenvalue,
};
use super::error::RiccatiError;
use super::lyapunov::solve_lyapunov;
use super::sign::{matrix_sign, SignOptions};

/// Options for [`care_with_options`].
#[derive(Debug, Clone, PartialEq)]
pub struct CareOptions {
    /// Sign iteration options.
    pub sign: SignOptions,
    /// Maximum number of Newton-Kleinman refinement steps.
    pub max_newton_steps: usize,
    /// Accept an indefinite `Q - S R^{-1} S^T` (then `P` need not be
    /// positive semidefinite and that check is skipped). Default `false`.
    pub allow_indefinite_q: bool,
    /// Refuse the result if the final relative residual exceeds this.
    pub max_residual_rel: f64,
    /// Closed-loop eigenvalues must satisfy
    /// `Re(lambda) < -stability_margin_rel * max(1, ||A - B K||_F)`.
    /// Default `0`: strictly negative real parts. (CAREX 2.8 is a valid
    /// problem whose closed-loop eigenvalues are `-5e-13 +- i`.)
    pub stability_margin_rel: f64,
}

impl Default for CareOptions {
    fn default() -> Self {
        CareOptions {
            sign: SignOptions::default(),
            max_newton_steps: 30,
            allow_indefinite_q: false,
            max_residual_rel: 1e-6,
            stability_margin_rel: 0.0,
        }
    }
}

/// Stabilising solution of the CARE.
#[derive(Debug, Clone)]
pub struct CareSolution {
    /// Stabilising solution `P = P^T` (positive semidefinite).
    pub p: DMatrix<f64>,
    /// Gain `K = R^{-1} (B^T P + S^T)`, control law `u = -K x`.
    pub k: DMatrix<f64>,
    /// Eigenvalues of `A - B K` (all with negative real part).
    pub closed_loop_eigs: Vec<Complex<f64>>,
    /// Relative residual (see module docs).
    pub residual_rel: f64,
    /// Sign iteration steps.
    pub sign_iterations: usize,
    /// Newton-Kleinman steps accepted.
    pub newton_steps: usize,
}

/// Residual `A^T P + P A - (P B + S) R^{-1} (B^T P + S^T) + Q` and its
/// relative size (see module docs). `S = None` means `S = 0`.
pub fn care_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
    p: &DMatrix<f64>,
) -> (DMatrix<f64>, f64) {
    let mut pbs = p * b;
    if let Some(s) = s {
        pbs += s;
    }
    let rinv_pbs_t = r
        .clone()
        .lu()
        .solve(&pbs.transpose())
        .unwrap_or_else(|| DMatrix::from_element(b.ncols(), b.nrows(), f64::NAN));
    let atp = a.transpose() * p;
    let pa = p * a;
    let quad = &pbs * rinv_pbs_t;
    let res = &atp + &pa - &quad + q;
    let scale = atp.norm() + pa.norm() + quad.norm() + q.norm();
    let rel = relative_residual(&res, scale);
    (res, rel)
}

/// Validated and cross-term-free data.
pub(crate) struct Prepared {
    pub n: usize,
    pub q: DMatrix<f64>,
    pub r: DMatrix<f64>,
    pub s: Option<DMatrix<f64>>,
    /// `A - B R^{-1} S^T`
    pub a_s: DMatrix<f64>,
    /// `Q - S R^{-1} S^T`
    pub q_s: DMatrix<f64>,
    /// `B R^{-1} B^T`
    pub g: DMatrix<f64>,
    /// `R^{-1} S^T` (zero if no S)
    pub rinv_st: DMatrix<f64>,
}

pub(crate) fn prepare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
    allow_indefinite_q: bool,
) -> Result<Prepared, RiccatiError> {
    let n = a.nrows();
    let m = b.ncols();
    check_nonempty(n, m)?;
    check_shape("A", a, n, n)?;
    check_shape("B", b, n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    if let Some(s) = s {
        check_shape("S", s, n, m)?;
        check_finite("S", s)?;
    }
    check_finite("A", a)?;
    check_finite("B", b)?;
    check_finite("Q", q)?;
    check_finite("R", r)?;
    let q = check_symmetric("Q", q)?;
    let r = check_symmetric("R", r)?;
    let chol = r
        .clone()
        .cholesky()
        .ok_or_else(|| RiccatiError::RNotPositiveDefinite {
            min_eigenvalue: sym_min_eigenvalue(&r),
        })?;
    // Reject R that is positive definite only up to rounding.
    let rmin = sym_min_eigenvalue(&r);
    if rmin <= 1e2 * f64::EPSILON * r.norm() {
        return Err(RiccatiError::RNotPositiveDefinite {
            min_eigenvalue: rmin,
        });
    }
    let rinv_bt = chol.solve(&b.transpose());
    let g = sym(&(b * &rinv_bt));
    let (a_s, q_s, rinv_st) = match s {
        Some(s) => {
            let rinv_st = chol.solve(&s.transpose());
            (a - b * &rinv_st, sym(&(&q - s * &rinv_st)), rinv_st)
        }
        None => (a.clone(), q.clone(), DMatrix::zeros(m, n)),
    };
    if !allow_indefinite_q {
        let qmin = sym_min_eigenvalue(&q_s);
        let scale = q.norm() + s.map_or(0.0, |s| (s * &rinv_st).norm());
        if qmin < -1e3 * f64::EPSILON * scale.max(f64::MIN_POSITIVE) {
            return Err(RiccatiError::QNotPositiveSemidefinite {
                min_eigenvalue: qmin,
            });
        }
    }
    Ok(Prepared {
        n,
        q,
        r,
        s: s.cloned(),
        a_s,
        q_s,
        g,
        rinv_st,
    })
}

/// Solve the CARE with default options (see module docs).
///
/// `s = None` means no cross term. Returns the stabilising solution and the
/// gain `K` of `u = -K x`.
pub fn care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
) -> Result<CareSolution, RiccatiError> {
    care_with_options(a, b, q, r, s, &CareOptions::default())
}

/// Residual of the cross-term-free CARE `A_s^T P + P A_s - P G P + Q_s`.
fn reduced_residual(pr: &Prepared, p: &DMatrix<f64>) -> (DMatrix<f64>, f64) {
    let atp = pr.a_s.transpose() * p;
    let pgp = p * &pr.g * p;
    let res = sym(&(&atp + atp.transpose() - &pgp + &pr.q_s));
    let scale = 2.0 * atp.norm() + pgp.norm() + pr.q_s.norm();
    let rel = relative_residual(&res, scale);
    (res, rel)
}

/// Solve the CARE (see module docs) with explicit options.
pub fn care_with_options(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    s: Option<&DMatrix<f64>>,
    opts: &CareOptions,
) -> Result<CareSolution, RiccatiError> {
    let pr = prepare(a, b, q, r, s, opts.allow_indefinite_q)?;
    let n = pr.n;

    // Hamiltonian H = [A_s, -G; -Q_s, -A_s^T].
    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&pr.a_s);
    h.view_mut((0, n), (n, n)).copy_from(&(-&pr.g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&pr.q_s));
    h.view_mut((n, n), (n, n)).copy_from(&(-pr.a_s.transpose()));

    let imaginary_axis_error = |h: &DMatrix<f64>| -> RiccatiError {
        let hn = h.norm().max(f64::MIN_POSITIVE);
        match eigenvalues("Hamiltonian", h) {
            Ok(e) => RiccatiError::HamiltonianImaginaryAxis {
                min_abs_real_rel: e.iter().map(|z| z.re.abs()).fold(f64::INFINITY, f64::min) / hn,
            },
            Err(e) => e,
        }
    };

    let sign = match matrix_sign(&h, &opts.sign) {
        Ok(sres) => sres,
        Err(RiccatiError::Singular { .. }) => return Err(imaginary_axis_error(&h)),
        Err(RiccatiError::SignNotConverged {
            iterations,
            last_change,
        }) => {
            // Non-convergence is the typical symptom of eigenvalues near the axis.
            let err = imaginary_axis_error(&h);
            if let RiccatiError::HamiltonianImaginaryAxis { min_abs_real_rel } = err {
                if min_abs_real_rel < 1e-6 {
                    return Err(err);
                }
            }
            return Err(RiccatiError::SignNotConverged {
                iterations,
                last_change,
            });
        }
        Err(e) => return Err(e),
    };
    let w = &sign.sign;
    // sign(H) of a Hamiltonian without imaginary eigenvalues has trace 0 and
    // squares to I.
    let tr = w.trace();
    if tr.abs() > 0.5 {
        return Err(imaginary_axis_error(&h));
    }

    // [W12; W22 + I] P = -[W11 + I; W21]
    let mut lhs = DMatrix::<f64>::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(w.view((n, n), (n, n)) + DMatrix::<f64>::identity(n, n)));
    let mut rhs = DMatrix::<f64>::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(w.view((0, 0), (n, n)) + DMatrix::<f64>::identity(n, n))));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    let p0 = lstsq(&lhs, &rhs, 1e2 * f64::EPSILON * n as f64).ok_or_else(|| {
        RiccatiError::NoStabilisingSolution {
            detail: "the stable invariant subspace of the Hamiltonian is not of the form [I; P]"
                .into(),
        }
    })?;
    let mut p = sym(&p0);
    if !p.iter().all(|v| v.is_finite()) {
        return Err(RiccatiError::NoStabilisingSolution {
            detail: "non-finite initial solution".into(),
        });
    }

    // Newton-Kleinman refinement (defect correction).
    let (mut res, mut res_rel) = reduced_residual(&pr, &p);
    let mut newton_steps = 0;
    for _ in 0..opts.max_newton_steps {
        if res_rel <= 4.0 * f64::EPSILON {
            break;
        }
        let acl = &pr.a_s - &pr.g * &p;
        let d = match solve_lyapunov(&acl, &res) {
            Ok(d) => d,
            Err(_) => break,
        };
        let pn = sym(&(&p + d));
        if !pn.iter().all(|v| v.is_finite()) {
            break;
        }
        let (rn, rn_rel) = reduced_residual(&pr, &pn);
        if rn_rel >= res_rel {
            break;
        }
        p = pn;
        res = rn;
        res_rel = rn_rel;
        newton_steps += 1;
    }
    let _ = res;

    finish(a, b, &pr, p, opts, sign.iterations, newton_steps)
}

/// Final verification shared by the CARE front ends.
fn finish(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    pr: &Prepared,
    p: DMatrix<f64>,
    opts: &CareOptions,
    sign_iterations: usize,
    newton_steps: usize,
) -> Result<CareSolution, RiccatiError> {
    let n = pr.n;
    // K = R^{-1} (B^T P + S^T) = R^{-1} B^T P + R^{-1} S^T
    let k =
        pr.r.clone()
            .cholesky()
            .expect("R checked positive definite")
            .solve(&(b.transpose() * &p))
            + &pr.rinv_st;
    let (_, residual_rel) = care_residual(a, b, &pr.q, &pr.r, pr.s.as_ref(), &p);
    if residual_rel.is_nan() || residual_rel > opts.max_residual_rel {
        return Err(RiccatiError::ResidualTooLarge {
            residual_rel,
            bound: opts.max_residual_rel,
        });
    }
    let acl = a - b * &k;
    let eigs = eigenvalues("A - B K", &acl)?;
    let maxre = max_real(&eigs);
    let margin = opts.stability_margin_rel * acl.norm().max(1.0);
    if maxre.is_nan() || maxre >= -margin {
        return Err(RiccatiError::NoStabilisingSolution {
            detail: format!("closed loop A - B K has an eigenvalue with real part {maxre:.3e}"),
        });
    }
    if !opts.allow_indefinite_q {
        let pn = p.norm();
        if pn > 0.0 {
            let pmin = sym_min_eigenvalue(&p) / pn;
            if pmin < -1e-10 * (n as f64) {
                return Err(RiccatiError::SolutionNotPositiveSemidefinite {
                    min_eigenvalue_rel: pmin,
                });
            }
        }
    }
    Ok(CareSolution {
        p,
        k,
        closed_loop_eigs: eigs,
        residual_rel,
        sign_iterations,
        newton_steps,
    })
}
