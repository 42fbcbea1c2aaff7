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
//! 2. a starting guess: either the caller's ([`care_warm`], e.g. the
//!    solution at the previous reference point; it must stabilise,
//!    `A_s - G P_0` Hurwitz, else the cold start is used), or (cold start)
//!    the **matrix sign function** of the Hamiltonian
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
//!    (Kleinman 1968; Benner and Byers 1998). After the cold start each
//!    step is one real Schur form of `A_c` and a Bartels-Stewart solve
//!    ([`super::lyapunov::lyapunov_from_schur`]), to working precision (a
//!    last step that quadratic convergence predicts to reach rounding
//!    level reuses the previous step's Schur form). From a warm start
//!    (`refine_warm`) the Schur form of the start's closed loop also tells
//!    whether it stabilises; one Newton step and then chord steps (the
//!    same Schur form, a simplified Newton method) run in its basis, until
//!    the next step is predicted below [`CareOptions::warm_tol`]; steps
//!    that contract slowly take a fresh form. Steps are taken while the
//!    residual decreases. From a stabilising start the iterates stay
//!    stabilising and converge quadratically (the chord steps linearly,
//!    at a rate of the distance of the closed loop from the Schur form's),
//!    so a start from a nearby problem needs two to four steps.
//!
//! The sign function is not backward stable in the strict sense, but with
//! determinant scaling it is accurate to roughly `eps * cond(sign(H))`
//! (Byers 1987; Bai and Demmel 1998), which is more than enough as a
//! stabilising starting guess; Newton's method converges quadratically from
//! there and recovers the accuracy allowed by the conditioning of the CARE
//! itself.
//!
//! # Verification
//!
//! The result is refused with a [`RiccatiError`] unless it has a small
//! relative residual, is positive semidefinite and stabilises,
//! `Re eig(A - B K) < 0`. Stability is first checked by Lyapunov's
//! theorem: `P > 0` and `-(A_c^T P + P A_c) > 0` (both by Cholesky, with a
//! margin above their rounding errors) prove `A_c` Hurwitz at the cost of
//! two small factorisations; when that is inconclusive (a semidefinite `Q`,
//! an indefinite `P`) the eigenvalues of `A - B K` decide.
//! [`CareSolution::closed_loop_eigs`] computes them on request.
//!
//! Everything is generic over the sizes ([`super::dims`]): `DMatrix`
//! arguments give a `CareSolution` of `DMatrix`, `SMatrix` arguments one of
//! `SMatrix` computed without heap allocation.
//!
//! The relative residual reported is
//! `||Res||_F / (||A^T P||_F + ||P A||_F + ||(PB+S) R^{-1} (B^T P+S^T)||_F + ||Q||_F)`.

use nalgebra::allocator::Allocator;
use nalgebra::{Complex, DefaultAllocator, Dim, Dyn, OMatrix, OVector};
use short_float::Short;

use super::dense::{
    check_finite, check_nonempty, check_shape, check_symmetric, eigenvalues, exceeds_shift,
    is_finite, max_real, min_eigenvalue_unless_above, relative_residual, sym, sym_min_eigenvalue,
};
use super::dims::{RiccatiAllocator, StateDim};
use super::error::RiccatiError;
use super::lyapunov::{check_separation, lyapunov_from_schur, solve_in_schur_basis};
use super::sign::{matrix_sign, SignOptions};
use crate::linalg::{CholeskyFactor, HouseholderQr, RealSchur, SquareAllocator, SquareDim};

/// Options for [`care_with_options`] and [`care_warm`].
#[derive(Debug, Clone, PartialEq)]
pub struct CareOptions {
    /// Sign iteration options.
    pub sign: SignOptions,
    /// Maximum number of Newton-Kleinman refinement steps.
    pub max_newton_steps: usize,
    /// The warm refinement ([`care_warm`]) stops once the next step is
    /// predicted to change `P` by less than this, relative to `||P||_F`
    /// (the error left in `P` is about that size). The cold start
    /// refines to working precision.
    pub warm_tol: f64,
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
            warm_tol: 1e-11,
            allow_indefinite_q: false,
            max_residual_rel: 1e-6,
            stability_margin_rel: 0.0,
        }
    }
}

/// Where the Newton-Kleinman iteration started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CareStart {
    /// From the sign function of the Hamiltonian (cold start).
    SignFunction,
    /// From the caller's stabilising guess ([`care_warm`]).
    Warm,
}

/// Stabilising solution of the CARE (`DMatrix` by default, `SMatrix` for
/// `Const` sizes).
#[derive(Debug, Clone)]
pub struct CareSolution<N: Dim = Dyn, M: Dim = Dyn>
where
    DefaultAllocator: Allocator<N, N> + Allocator<M, N>,
{
    /// Stabilising solution `P = P^T` (positive semidefinite).
    pub p: OMatrix<f64, N, N>,
    /// Gain `K = R^{-1} (B^T P + S^T)`, control law `u = -K x`.
    pub k: OMatrix<f64, M, N>,
    /// The closed loop `A - B K` (Hurwitz).
    pub closed_loop: OMatrix<f64, N, N>,
    /// Relative residual (see module docs).
    pub residual_rel: f64,
    /// Sign iteration steps (0 after a successful warm start).
    pub sign_iterations: usize,
    /// Newton-Kleinman steps accepted (chord steps on an earlier step's
    /// Schur form included).
    pub newton_steps: usize,
    /// Real Schur forms of a closed loop the refinement took.
    pub schur_forms: usize,
    /// Where the iteration started.
    pub start: CareStart,
}

impl<N: SquareDim, M: Dim> CareSolution<N, M>
where
    DefaultAllocator: SquareAllocator<N> + Allocator<M, N>,
{
    /// Eigenvalues of the closed loop `A - B K` (all with negative real part).
    pub fn closed_loop_eigs(&self) -> Result<OVector<Complex<f64>, N>, RiccatiError> {
        eigenvalues("A - B K", &self.closed_loop)
    }
}

/// Residual `A^T P + P A - (P B + S) R^{-1} (B^T P + S^T) + Q` and its
/// relative size (see module docs). `S = None` means `S = 0`.
pub fn care_residual<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    s: Option<&OMatrix<f64, N, M>>,
    p: &OMatrix<f64, N, N>,
) -> (OMatrix<f64, N, N>, f64)
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let mut pbs = p * b;
    if let Some(s) = s {
        pbs += s;
    }
    let (rows, cols) = b.shape_generic();
    let gain = r
        .clone_owned()
        .lu()
        .solve(&pbs.transpose())
        .unwrap_or_else(|| OMatrix::from_element_generic(cols, rows, f64::NAN));
    residual_with_gain(a, q, p, &pbs, &gain)
}

/// The residual of [`care_residual`] with `gain = R^{-1} (B^T P + S^T)`
/// and `pbs = P B + S` given.
fn residual_with_gain<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    q: &OMatrix<f64, N, N>,
    p: &OMatrix<f64, N, N>,
    pbs: &OMatrix<f64, N, M>,
    gain: &OMatrix<f64, M, N>,
) -> (OMatrix<f64, N, N>, f64)
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let atp = a.transpose() * p;
    let pa = p * a;
    let quad = pbs * gain;
    let res = &atp + &pa - &quad + q;
    let scale = atp.norm() + pa.norm() + quad.norm() + q.norm();
    let rel = relative_residual(&res, scale);
    (res, rel)
}

/// Validated and cross-term-free data.
struct Prepared<N: StateDim, M: SquareDim>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    /// `Q` (symmetric part).
    q: OMatrix<f64, N, N>,
    s: Option<OMatrix<f64, N, M>>,
    /// `R^{-1} B^T`
    rinv_bt: OMatrix<f64, M, N>,
    /// `R^{-1} S^T`
    rinv_st: Option<OMatrix<f64, M, N>>,
    /// `A - B R^{-1} S^T`
    a_s: OMatrix<f64, N, N>,
    /// `Q - S R^{-1} S^T`
    q_s: OMatrix<f64, N, N>,
    /// `B R^{-1} B^T`
    g: OMatrix<f64, N, N>,
}

fn prepare<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    s: Option<&OMatrix<f64, N, M>>,
    allow_indefinite_q: bool,
) -> Result<Prepared<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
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
    let r_chol = CholeskyFactor::new(&r).ok_or_else(|| RiccatiError::RNotPositiveDefinite {
        min_eigenvalue: sym_min_eigenvalue(&r),
    })?;
    // Reject R that is positive definite only up to rounding.
    let r_floor = 1e2 * f64::EPSILON * r.norm();
    if let Some(rmin) = min_eigenvalue_unless_above(&r, r_floor) {
        if rmin <= r_floor {
            return Err(RiccatiError::RNotPositiveDefinite {
                min_eigenvalue: rmin,
            });
        }
    }
    let rinv_bt = r_chol.solve(&b.transpose());
    let g = sym(&(b * &rinv_bt));
    let (a_s, q_s, rinv_st) = match s {
        Some(s) => {
            let rinv_st = r_chol.solve(&s.transpose());
            (a - b * &rinv_st, sym(&(&q - s * &rinv_st)), Some(rinv_st))
        }
        None => (a.clone_owned(), q.clone(), None),
    };
    if !allow_indefinite_q {
        let cross = match (s, &rinv_st) {
            (Some(s), Some(rinv_st)) => (s * rinv_st).norm(),
            _ => 0.0,
        };
        let q_floor = -1e3 * f64::EPSILON * (q.norm() + cross).max(f64::MIN_POSITIVE);
        if let Some(qmin) = min_eigenvalue_unless_above(&q_s, q_floor) {
            if qmin < q_floor {
                return Err(RiccatiError::QNotPositiveSemidefinite {
                    min_eigenvalue: qmin,
                });
            }
        }
    }
    Ok(Prepared {
        q,
        s: s.map(|s| s.clone_owned()),
        rinv_bt,
        rinv_st,
        a_s,
        q_s,
        g,
    })
}

/// Solve the CARE with default options (see module docs).
///
/// `s = None` means no cross term. Returns the stabilising solution and the
/// gain `K` of `u = -K x`.
pub fn care<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    s: Option<&OMatrix<f64, N, M>>,
) -> Result<CareSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    care_with_options(a, b, q, r, s, &CareOptions::default())
}

/// Solve the CARE (see module docs) with explicit options, from the sign
/// function of the Hamiltonian (cold start).
pub fn care_with_options<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    s: Option<&OMatrix<f64, N, M>>,
    opts: &CareOptions,
) -> Result<CareSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let pr = prepare(a, b, q, r, s, opts.allow_indefinite_q)?;
    solve_cold(a, b, &pr, opts)
}

/// Solve the CARE (see module docs) by Newton-Kleinman from `p0`, e.g. the
/// solution of a nearby problem (its symmetric part is used). `p0` must
/// stabilise (`A - B K(P_0)` Hurwitz); if it does not, or the refined solution fails verification,
/// the cold start of [`care_with_options`] is used instead
/// ([`CareSolution::start`] tells which).
pub fn care_warm<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    s: Option<&OMatrix<f64, N, M>>,
    p0: &OMatrix<f64, N, N>,
    opts: &CareOptions,
) -> Result<CareSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let pr = prepare(a, b, q, r, s, opts.allow_indefinite_q)?;
    let n = a.nrows();
    check_shape("P0", p0, n, n)?;
    check_finite("P0", p0)?;
    let refined = refine_warm(b, &pr, sym(p0), opts);
    if !refined.unstable_start {
        let warm = finish(a, b, &pr, refined, opts, 0, CareStart::Warm);
        if warm.is_ok() {
            return warm;
        }
    }
    solve_cold(a, b, &pr, opts)
}

/// Sign-function start, refinement and verification.
fn solve_cold<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    pr: &Prepared<N, M>,
    opts: &CareOptions,
) -> Result<CareSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let (p0, sign_iterations) = sign_start(pr, &opts.sign)?;
    let refined = newton_kleinman(pr, p0, opts.max_newton_steps);
    finish(
        a,
        b,
        pr,
        refined,
        opts,
        sign_iterations,
        CareStart::SignFunction,
    )
}

/// Initial solution from the stable invariant subspace of the Hamiltonian,
/// with the number of sign iterations.
fn sign_start<N: StateDim, M: SquareDim>(
    pr: &Prepared<N, M>,
    sign_opts: &SignOptions,
) -> Result<(OMatrix<f64, N, N>, usize), RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let nd = pr.a_s.shape_generic().0;
    let n = nd.value();
    let hd = nd.add(nd);
    // Hamiltonian H = [A_s, -G; -Q_s, -A_s^T].
    let mut h = OMatrix::<f64, N::Double, N::Double>::zeros_generic(hd, hd);
    h.generic_view_mut((0, 0), (nd, nd)).copy_from(&pr.a_s);
    h.generic_view_mut((0, n), (nd, nd)).copy_from(&(-&pr.g));
    h.generic_view_mut((n, 0), (nd, nd)).copy_from(&(-&pr.q_s));
    h.generic_view_mut((n, n), (nd, nd))
        .copy_from(&(-pr.a_s.transpose()));

    let imaginary_axis_error = |h: &OMatrix<f64, N::Double, N::Double>| -> RiccatiError {
        let hn = h.norm().max(f64::MIN_POSITIVE);
        match eigenvalues("Hamiltonian", h) {
            Ok(e) => RiccatiError::HamiltonianImaginaryAxis {
                min_abs_real_rel: e.iter().map(|z| z.re.abs()).fold(f64::INFINITY, f64::min) / hn,
            },
            Err(e) => e,
        }
    };

    let sign = match matrix_sign(&h, sign_opts) {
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
    if w.trace().abs() > 0.5 {
        return Err(imaginary_axis_error(&h));
    }

    // [W12; W22 + I] P = -[W11 + I; W21]
    let mut lhs = OMatrix::<f64, N::Double, N>::zeros_generic(hd, nd);
    lhs.generic_view_mut((0, 0), (nd, nd))
        .copy_from(&w.generic_view((0, n), (nd, nd)));
    lhs.generic_view_mut((n, 0), (nd, nd))
        .copy_from(&w.generic_view((n, n), (nd, nd)));
    let mut rhs = OMatrix::<f64, N::Double, N>::zeros_generic(hd, nd);
    rhs.generic_view_mut((0, 0), (nd, nd))
        .copy_from(&(-w.generic_view((0, 0), (nd, nd))));
    rhs.generic_view_mut((n, 0), (nd, nd))
        .copy_from(&(-w.generic_view((n, 0), (nd, nd))));
    for i in 0..n {
        lhs[(n + i, i)] += 1.0;
        rhs[(i, i)] -= 1.0;
    }
    let p0 = HouseholderQr::new(lhs)
        .solve_least_squares(&rhs, 1e2 * f64::EPSILON * n as f64)
        .ok_or_else(|| RiccatiError::NoStabilisingSolution {
            detail: "the stable invariant subspace of the Hamiltonian is not of the form [I; P]"
                .into(),
        })?;
    let p = sym(&p0);
    if !is_finite(&p) {
        return Err(RiccatiError::NoStabilisingSolution {
            detail: "non-finite initial solution".into(),
        });
    }
    Ok((p, sign.iterations))
}

/// Residual of the cross-term-free CARE `A_s^T P + P A_s - P G P + Q_s`.
fn reduced_residual<N: StateDim, M: SquareDim>(
    pr: &Prepared<N, M>,
    p: &OMatrix<f64, N, N>,
) -> (OMatrix<f64, N, N>, f64)
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let atp = pr.a_s.transpose() * p;
    let pgp = p * &pr.g * p;
    let res = sym(&(&atp + atp.transpose() - &pgp + &pr.q_s));
    let scale = 2.0 * atp.norm() + pgp.norm() + pr.q_s.norm();
    let rel = relative_residual(&res, scale);
    (res, rel)
}

/// Outcome of [`newton_kleinman`].
struct Refined<N: Dim>
where
    DefaultAllocator: Allocator<N, N>,
{
    /// The refined solution.
    p: OMatrix<f64, N, N>,
    /// Accepted steps.
    steps: usize,
    /// Real Schur forms taken.
    schur_forms: usize,
    /// The start was refused: its closed loop is not Hurwitz.
    unstable_start: bool,
}

/// Newton-Kleinman refinement (defect correction) from `p` (the cold
/// start's), to working precision.
///
/// Each step takes the real Schur form of the current closed loop, except
/// that a step whose residual ratio `rho` predicts the next one to finish
/// (`rho * ||F||` below the rounding level `4 n eps`) lends its Schur
/// form to that next step: near the solution the correction is so small
/// that the stale closed loop changes the result below rounding (a
/// Shamanskii step), and the most expensive part of the last step is
/// saved. Should that step not reduce the residual, it is repeated with a
/// fresh Schur form.
fn newton_kleinman<N: StateDim, M: SquareDim>(
    pr: &Prepared<N, M>,
    mut p: OMatrix<f64, N, N>,
    max_steps: usize,
) -> Refined<N>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    // Rounding in sums of n terms keeps the relative residual near n eps.
    let converged = 4.0 * p.nrows() as f64 * f64::EPSILON;
    let (mut res, mut res_rel) = reduced_residual(pr, &p);
    let mut steps = 0;
    let mut schur_forms = 0;
    let mut schur: Option<RealSchur<N>> = None;
    let mut reuse = false;
    for _ in 0..max_steps {
        if res_rel <= converged {
            break;
        }
        let fresh = !reuse;
        if fresh {
            let acl = &pr.a_s - &pr.g * &p;
            let Some(s) = RealSchur::new(&acl) else {
                break;
            };
            schur_forms += 1;
            schur = Some(s);
        }
        let Some(current) = schur.as_ref() else {
            break;
        };
        let Ok(d) = lyapunov_from_schur(current, &res) else {
            break;
        };
        let pn = sym(&(&p + d));
        let (rn, rn_rel) = reduced_residual(pr, &pn);
        if !is_finite(&pn) || !(rn_rel < res_rel) {
            if fresh {
                break;
            }
            reuse = false;
            continue;
        }
        reuse = fresh && rn_rel * (rn_rel / res_rel) <= converged;
        p = pn;
        res = rn;
        res_rel = rn_rel;
        steps += 1;
    }
    Refined {
        p,
        steps,
        schur_forms,
        unstable_start: false,
    }
}

/// Largest residual ratio `||F(P_{k+1})|| / ||F(P_k)||` of a chord step
/// on which [`refine_warm`] keeps the Schur form: a step that gains fewer
/// than 1.3 digits costs less than a fresh Schur form only while few are
/// left to gain.
const CHORD_RATIO: f64 = 0.05;

/// How a run of steps on one Schur form ended (`None`: no step reduced
/// the residual, or a solve failed, and the refinement stops there).
enum Chord {
    /// The predicted error is below the tolerance (or the residual at
    /// rounding level).
    Converged,
    /// The steps contract too slowly: take a fresh Schur form.
    Refresh,
}

/// The cross-term-free CARE in the Schur basis `U` of a closed loop:
/// `A_s`, `Q_s` and `R^{-1} B^T` transformed, and `U^T B`.
struct SchurBasis<N: StateDim, M: SquareDim>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    a: OMatrix<f64, N, N>,
    q: OMatrix<f64, N, N>,
    b: OMatrix<f64, N, M>,
    rinv_bt: OMatrix<f64, M, N>,
}

impl<N: StateDim, M: SquareDim> SchurBasis<N, M>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    fn new(b: &OMatrix<f64, N, M>, pr: &Prepared<N, M>, u: &OMatrix<f64, N, N>) -> Self {
        SchurBasis {
            a: u.tr_mul(&(&pr.a_s * u)),
            q: sym(&u.tr_mul(&(&pr.q_s * u))),
            b: u.tr_mul(b),
            rinv_bt: &pr.rinv_bt * u,
        }
    }

    /// `A^T P + P A - P G P + Q` with `P G P = (P B) (R^{-1} B^T P)`, its
    /// norm and its norm relative to the terms' (see [`reduced_residual`]).
    fn residual(&self, p: &OMatrix<f64, N, N>) -> (OMatrix<f64, N, N>, f64, f64) {
        let pa = p * &self.a;
        let pgp = sym(&((p * &self.b) * (&self.rinv_bt * p)));
        let res = &pa + pa.transpose() - &pgp + &self.q;
        let norm = res.norm();
        let scale = 2.0 * pa.norm() + pgp.norm() + self.q.norm();
        let rel = if scale > 0.0 { norm / scale } else { norm };
        (res, norm, rel)
    }
}

/// Newton-Kleinman from a nearby solution `p` (the warm start): a Newton
/// step on the real Schur form `U T U^T` of the start's closed loop
/// `A_s - G P` (whose eigenvalues also decide whether the start
/// stabilises), then chord steps on the same form, all in the basis `U`
/// (each step a residual and the triangular solve `T^T D + D T = -F`,
/// no change of basis). From a start `delta` away the Newton step leaves
/// an error of order `delta^2` and each chord step multiplies it by the
/// distance of the current closed loop from `U T U^T`, of order `delta`.
///
/// Stopping test: the next step would solve with the residual `F_k`, so
/// its size is predicted as `||D_k|| ||F_k|| / ||F_{k-1}||` (the last
/// step scaled by the residual's reduction); the refinement stops once
/// that is below `opts.warm_tol ||P||`, or the residual at rounding level.
/// Steps that contract by less than [`CHORD_RATIO`] take a fresh Schur
/// form (a full Newton step) next.
fn refine_warm<N: StateDim, M: SquareDim>(
    b: &OMatrix<f64, N, M>,
    pr: &Prepared<N, M>,
    mut p: OMatrix<f64, N, N>,
    opts: &CareOptions,
) -> Refined<N>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let rounding = 4.0 * p.nrows() as f64 * f64::EPSILON;
    let mut steps = 0;
    let mut schur_forms = 0;
    while steps < opts.max_newton_steps {
        let acl = &pr.a_s - &pr.g * &p;
        let Some(schur) = RealSchur::new(&acl) else {
            break;
        };
        if schur_forms == 0 && !(schur.max_real_eigenvalue() < 0.0) {
            return Refined {
                p,
                steps,
                schur_forms,
                unstable_start: true,
            };
        }
        schur_forms += 1;
        if check_separation(&schur).is_err() {
            break;
        }
        let u = schur.u();
        let basis = SchurBasis::new(b, pr, u);
        let mut pt = sym(&u.tr_mul(&(&p * u)));
        let (mut res, mut res_norm, rel) = basis.residual(&pt);
        let mut end = (rel <= rounding).then_some(Chord::Converged);
        let mut taken = 0;
        while end.is_none() && steps < opts.max_newton_steps {
            let mut d = -&res;
            if solve_in_schur_basis(&schur, &mut d).is_err() {
                break;
            }
            let next = &pt + &d;
            let (next_res, next_norm, next_rel) = basis.residual(&next);
            if !(next_norm < res_norm) {
                // A stale form: try a fresh one, unless this one was fresh.
                if taken > 0 {
                    end = Some(Chord::Refresh);
                }
                break;
            }
            let ratio = next_norm / res_norm;
            let predicted = d.norm() * ratio;
            pt = next;
            res = next_res;
            res_norm = next_norm;
            steps += 1;
            taken += 1;
            if next_rel <= rounding || predicted <= opts.warm_tol * pt.norm() {
                end = Some(Chord::Converged);
            } else if ratio > CHORD_RATIO {
                end = Some(Chord::Refresh);
            }
        }
        p = sym(&(u * pt * u.transpose()));
        if !matches!(end, Some(Chord::Refresh)) {
            break;
        }
    }
    Refined {
        p,
        steps,
        schur_forms,
        unstable_start: false,
    }
}

/// `A_c` is Hurwitz with `Re lambda < -alpha` by Lyapunov's theorem if
/// `P > 0` and `W = -(A_c^T P + P A_c) - 2 alpha P > 0`; both are tested by
/// Cholesky after subtracting a bound on their rounding errors (Higham,
/// "Accuracy and Stability of Numerical Algorithms", Thm. 10.5: a computed
/// factor is exact for a perturbation of relative size `(n + 1) eps`).
/// `(P > 0, certificate holds)`.
fn lyapunov_certificate<N: SquareDim>(
    acl: &OMatrix<f64, N, N>,
    p: &OMatrix<f64, N, N>,
    alpha: f64,
) -> (bool, bool)
where
    DefaultAllocator: SquareAllocator<N>,
{
    let n = p.nrows();
    let gamma = 8.0 * (n + 1) as f64 * f64::EPSILON;
    let pn = p.norm();
    if !exceeds_shift(p, gamma * pn) {
        return (false, false);
    }
    let atp = acl.transpose() * p;
    let w = -(&atp + atp.transpose()) - p * (2.0 * alpha);
    let w_floor = gamma * (2.0 * acl.norm() * pn + w.norm());
    (true, exceeds_shift(&w, w_floor))
}

/// Final verification shared by the CARE front ends.
#[allow(clippy::too_many_arguments)]
fn finish<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    pr: &Prepared<N, M>,
    refined: Refined<N>,
    opts: &CareOptions,
    sign_iterations: usize,
    start: CareStart,
) -> Result<CareSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let Refined {
        p,
        steps: newton_steps,
        schur_forms,
        ..
    } = refined;
    let n = p.nrows();
    // K = R^{-1} (B^T P + S^T) = R^{-1} B^T P + R^{-1} S^T
    let mut k = &pr.rinv_bt * &p;
    if let Some(rinv_st) = &pr.rinv_st {
        k += rinv_st;
    }
    let mut pbs = &p * b;
    if let Some(s) = &pr.s {
        pbs += s;
    }
    let (_, residual_rel) = residual_with_gain(a, &pr.q, &p, &pbs, &k);
    if residual_rel.is_nan() || residual_rel > opts.max_residual_rel {
        return Err(RiccatiError::ResidualTooLarge {
            residual_rel,
            bound: opts.max_residual_rel,
        });
    }
    let acl = a - b * &k;
    let margin = opts.stability_margin_rel * acl.norm().max(1.0);
    let (p_positive, stable) = lyapunov_certificate(&acl, &p, margin);
    if !stable {
        let eigs = eigenvalues("A - B K", &acl)?;
        let maxre = max_real(eigs.as_slice());
        if maxre.is_nan() || maxre >= -margin {
            return Err(RiccatiError::NoStabilisingSolution {
                detail: format!(
                    "closed loop A - B K has an eigenvalue with real part {}",
                    Short(maxre)
                ),
            });
        }
    }
    if !opts.allow_indefinite_q && !p_positive {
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
        closed_loop: acl,
        residual_rel,
        sign_iterations,
        newton_steps,
        schur_forms,
        start,
    })
}
