//! Backward differential Riccati equation (DRE) for finite-horizon /
//! time-varying LQR (the paper's LTV case, Eq. 11-12 along `z_d(t)`):
//!
//! ```text
//! -P'(t) = A(t)^T P + P A(t) - P B(t) R^{-1} B(t)^T P + Q,   P(t_f) = P_f,
//! K(t) = R^{-1} B(t)^T P(t),   u = -K(t) x.
//! ```
//!
//! # Method
//!
//! On each (sub-)interval `[tau, tau + h]` the coefficients are frozen at
//! the interval midpoint; for constant coefficients the DRE is solved
//! *exactly* by the linear Hamiltonian system
//! `d/dt [X; Y] = H [X; Y]`, `H = [A, -G; -Q, -A^T]`, `G = B R^{-1} B^T`,
//! `P = Y X^{-1}` (Radon's lemma). Going backwards with re-initialisation
//! `X(tau + h) = I`, `Y(tau + h) = P(tau + h)` on every interval
//! (Davison and Maki 1973, "The numerical solution of the matrix Riccati
//! differential equation", IEEE TAC 18, in the re-initialised form of
//! Kenney and Leipnik 1985):
//!
//! ```text
//! [X; Y] = expm(-H h) [I; P(tau + h)],    P(tau) = sym(Y X^{-1}).
//! ```
//!
//! The matrix exponential is the diagonal Padé approximant of the lowest
//! degree (3 to 9) whose backward error is below the unit roundoff, chosen
//! from the norms of the powers of `H h` (Al-Mohy and Higham 2009); should
//! no degree up to 9 do (with
//! `h ||H||_1 <= 2` it always does), `nalgebra`'s scaling-and-squaring
//! `exp` (Al-Mohy and Higham 2009) is used.
//!
//! Properties: each step is the exact flow of a Riccati equation with
//! `Q >= 0`, `G >= 0`, so `P` stays symmetric positive semidefinite (up to
//! rounding; symmetrised each step), unlike explicit Runge-Kutta schemes
//! that can lose definiteness for stiff problems. For constant `A`, `B` the
//! result is exact up to rounding for any step size. For time-varying
//! coefficients, freezing at the midpoint is the exponential midpoint rule:
//! local error `O(h^3)`, global error **second order** `O(h^2)`, with
//! `h = dt / substeps`. With coefficients given only on the grid, the
//! midpoint value is the average of the two endpoint values (same order).
//! Sub-steps are also added automatically so that `h ||H||_1 <= 2`, which
//! keeps `X` well conditioned.
//!
//! The sweeps are generic over the sizes ([`super::dims`]): with `SMatrix`
//! coefficients no step allocates (only the returned tables do, once);
//! [`dre_step_back`] is the single interval for callers that march
//! themselves, e.g. with a weight that changes from interval to interval.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, Dyn, OMatrix};
use short_float::Short;

use super::dense::{
    check_finite, check_nonempty, check_shape, check_symmetric, is_finite,
    min_eigenvalue_unless_above, norm1, sym, sym_min_eigenvalue,
};
use super::dims::{RiccatiAllocator, StateDim};
use super::dre_fixed;
use super::error::RiccatiError;
use crate::linalg::{CholeskyFactor, SquareAllocator, SquareDim};

/// Options for the DRE integrators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DreOptions {
    /// Sub-steps per grid interval (at least 1; more may be added
    /// automatically to keep `h ||H||_1 <= 2`).
    pub substeps: usize,
    /// Also return `P(t_k)` (always computed; this only controls storage).
    pub store_p: bool,
}

impl Default for DreOptions {
    fn default() -> Self {
        DreOptions {
            substeps: 1,
            store_p: true,
        }
    }
}

/// Gain table of a backward DRE on `t_k = t0 + k dt`, `k = 0..=n_steps`
/// (`DMatrix` by default, `SMatrix` for `Const` sizes).
#[derive(Debug, Clone)]
pub struct DreSolution<N: Dim = Dyn, M: Dim = Dyn>
where
    DefaultAllocator: Allocator<N, N> + Allocator<M, N>,
{
    /// Grid times.
    pub t: Vec<f64>,
    /// `K(t_k) = R^{-1} B(t_k)^T P(t_k)`, `u = -K(t_k) x`.
    pub k: Vec<OMatrix<f64, M, N>>,
    /// `P(t_k)` (empty if `store_p` was false).
    pub p: Vec<OMatrix<f64, N, N>>,
}

/// Validated weights.
struct Weights<N: Dim, M: Dim>
where
    DefaultAllocator: Allocator<N, N> + Allocator<M, M>,
{
    /// `Q` (symmetric part).
    q: OMatrix<f64, N, N>,
    /// Cholesky factor of `R`.
    r: CholeskyFactor<M>,
}

fn check_weights<N: StateDim, M: SquareDim>(
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    p_final: &OMatrix<f64, N, N>,
) -> Result<Weights<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let n = q.nrows();
    let m = r.nrows();
    check_nonempty(n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    check_shape("P_f", p_final, n, n)?;
    check_finite("Q", q)?;
    check_finite("R", r)?;
    check_finite("P_f", p_final)?;
    let q = check_symmetric("Q", q)?;
    let r = check_symmetric("R", r)?;
    check_symmetric("P_f", p_final)?;
    let r_chol = CholeskyFactor::new(&r).ok_or_else(|| RiccatiError::RNotPositiveDefinite {
        min_eigenvalue: sym_min_eigenvalue(&r),
    })?;
    let q_floor = -1e3 * f64::EPSILON * q.norm();
    if let Some(qmin) = min_eigenvalue_unless_above(&q, q_floor) {
        if qmin < q_floor {
            return Err(RiccatiError::QNotPositiveSemidefinite {
                min_eigenvalue: qmin,
            });
        }
    }
    let p_floor = -1e3 * f64::EPSILON * p_final.norm();
    if let Some(pmin) = min_eigenvalue_unless_above(p_final, p_floor) {
        if pmin < p_floor {
            return Err(RiccatiError::InvalidArgument {
                detail: format!(
                    "P_f must be positive semidefinite (smallest eigenvalue {})",
                    Short(pmin)
                ),
            });
        }
    }
    Ok(Weights { q, r: r_chol })
}

/// The most substeps [`dre_step_back`] takes: a step longer than this many
/// times `2 / ||H||_1` is refused rather than taking a time proportional to
/// its length.
pub const MAX_DRE_SUBSTEPS: usize = 100_000;

/// One backward interval of length `dt` with frozen `(A, B)` and weights
/// `(Q, R)` (`r` is the Cholesky factor of `R`): `P(tau)` from
/// `P(tau + dt) = p_next`, by `substeps` (or more, see module docs) exact
/// steps of the Hamiltonian flow. `q` and `p_next` are taken as given
/// (symmetric, positive semidefinite); only `A` and `B` are checked.
pub fn dre_step_back<N: StateDim, M: SquareDim>(
    a: &OMatrix<f64, N, N>,
    b: &OMatrix<f64, N, M>,
    q: &OMatrix<f64, N, N>,
    r: &CholeskyFactor<M>,
    p_next: &OMatrix<f64, N, N>,
    dt: f64,
    substeps: usize,
) -> Result<OMatrix<f64, N, N>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let n = q.nrows();
    check_shape("A(t)", a, n, n)?;
    check_shape("B(t)", b, n, r.l().nrows())?;
    check_finite("A(t)", a)?;
    check_finite("B(t)", b)?;
    let g = sym(&(b * r.solve(&b.transpose())));
    let mut out = p_next.clone_owned();
    if let Some(done) = dre_fixed::step(
        n,
        a.as_slice(),
        g.as_slice(),
        q.as_slice(),
        p_next.as_slice(),
        dt,
        substeps,
        out.as_mut_slice(),
    ) {
        return done.map(|()| out);
    }
    step_generic(a, &g, q, p_next, dt, substeps)
}

/// [`dre_step_back`] for any size, with `g = B R^{-1} B^T`: the matrix
/// code of nalgebra, and its scaling-and-squaring exponential when no
/// Padé degree up to 9 suffices.
fn step_generic<N: StateDim>(
    a: &OMatrix<f64, N, N>,
    g: &OMatrix<f64, N, N>,
    q: &OMatrix<f64, N, N>,
    p_next: &OMatrix<f64, N, N>,
    dt: f64,
    substeps: usize,
) -> Result<OMatrix<f64, N, N>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<N> + SquareAllocator<N::Double>,
{
    let n = a.nrows();
    let nd = a.shape_generic().0;
    let hd = nd.add(nd);
    let mut h = OMatrix::<f64, N::Double, N::Double>::zeros_generic(hd, hd);
    h.generic_view_mut((0, 0), (nd, nd)).copy_from(a);
    h.generic_view_mut((0, n), (nd, nd)).copy_from(&(-g));
    h.generic_view_mut((n, 0), (nd, nd)).copy_from(&(-q));
    h.generic_view_mut((n, n), (nd, nd))
        .copy_from(&(-a.transpose()));
    let hnorm = norm1(&h);
    let auto = (dt.abs() * hnorm / 2.0).ceil();
    if !(auto <= MAX_DRE_SUBSTEPS as f64) {
        return Err(RiccatiError::InvalidArgument {
            detail: format!(
                "a step of dt = {dt} over a Hamiltonian of norm {} needs {} substeps, at most {MAX_DRE_SUBSTEPS} are taken (a shorter step or smaller weights)",
            Short(hnorm), Short(auto)),
        });
    }
    let ns = substeps.max(auto as usize).max(1);
    let hs = dt / ns as f64;
    let m = h * (-hs);
    let mut p = p_next.clone_owned();
    let phi = match pade_factors(&m) {
        Some((mut phi, mut den)) => {
            if !gauss_solve(den.as_mut_slice(), 2 * n, phi.as_mut_slice()) {
                return Err(RiccatiError::Singular {
                    what: "denominator of the Pade approximant of the Hamiltonian flow",
                });
            }
            phi
        }
        None => m.exp(),
    };
    for _ in 0..ns {
        let x = phi.generic_view((0, 0), (nd, nd)) + phi.generic_view((0, n), (nd, nd)) * &p;
        let y = phi.generic_view((n, 0), (nd, nd)) + phi.generic_view((n, n), (nd, nd)) * &p;
        p = graph_solution(&x, &y)?;
    }
    Ok(p)
}

/// Overwrite the columns of `b` (column-major, `n` rows) with `A^{-1} b`
/// by Gaussian elimination with partial pivoting on the column-major
/// `n x n` `a` (overwritten); `false` if a pivot is zero or not finite.
/// (The sizes of the tangent systems take [`dre_fixed`] instead.)
fn gauss_solve(a: &mut [f64], n: usize, b: &mut [f64]) -> bool {
    assert!(
        a.len() == n * n && b.len().is_multiple_of(n.max(1)),
        "Gaussian elimination: wrong sizes"
    );
    let nrhs = b.len().checked_div(n).unwrap_or(0);
    for k in 0..n {
        let mut p = k;
        let mut best = a[k * n + k].abs();
        for i in k + 1..n {
            let v = a[k * n + i].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if !(best > 0.0 && best.is_finite()) {
            return false;
        }
        if p != k {
            for j in 0..n {
                a.swap(j * n + k, j * n + p);
            }
            for c in 0..nrhs {
                b.swap(c * n + k, c * n + p);
            }
        }
        let pivot = a[k * n + k];
        for i in k + 1..n {
            a[k * n + i] /= pivot;
        }
        let (head, tail) = a.split_at_mut((k + 1) * n);
        let lk = &head[k * n + k + 1..(k + 1) * n];
        for col in tail.chunks_exact_mut(n) {
            let akj = col[k];
            for (t, &l) in col[k + 1..].iter_mut().zip(lk) {
                *t -= l * akj;
            }
        }
        for col in b.chunks_exact_mut(n) {
            let bk = col[k];
            for (t, &l) in col[k + 1..].iter_mut().zip(lk) {
                *t -= l * bk;
            }
        }
    }
    for col in b.chunks_exact_mut(n.max(1)) {
        for k in (0..n).rev() {
            let x = col[k] / a[k * n + k];
            col[k] = x;
            for (t, &u) in col[..k].iter_mut().zip(&a[k * n..k * n + k]) {
                *t -= u * x;
            }
        }
    }
    true
}

/// `P = sym(Y X^{-1})` of the propagated graph basis `[X; Y]`.
fn graph_solution<N: StateDim>(
    x: &OMatrix<f64, N, N>,
    y: &OMatrix<f64, N, N>,
) -> Result<OMatrix<f64, N, N>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<N>,
{
    // P = Y X^{-1}  <=>  X^T P^T = Y^T, by the same plain Gaussian
    // elimination as the Pade denominator (nalgebra's LU costs more than
    // the arithmetic at these sizes).
    let mut xt = x.transpose();
    let mut pt = y.transpose();
    if !gauss_solve(xt.as_mut_slice(), x.nrows(), pt.as_mut_slice()) {
        return Err(RiccatiError::Singular {
            what: "X block of the Hamiltonian flow (finite escape time?)",
        });
    }
    let p = sym(&pt.transpose());
    if !is_finite(&p) {
        return Err(RiccatiError::NonFinite {
            what: "P(t) (finite escape time?)",
        });
    }
    Ok(p)
}

/// The degrees' thresholds `theta_m` (Higham 2005, Table 2.3) and the
/// coefficients `b_k` of the diagonal Padé approximants of degree 3 to 9.
pub(super) mod pade_table {
    pub const THETA3: f64 = 1.495585217958292e-2;
    pub const THETA5: f64 = 2.539_398_330_063_23e-1;
    pub const THETA7: f64 = 9.504178996162932e-1;
    pub const THETA9: f64 = 2.097847961257068e0;
    pub const B3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
    pub const B5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
    pub const B7: [f64; 8] = [
        17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0,
    ];
    pub const B9: [f64; 10] = [
        17643225600.0,
        8821612800.0,
        2075673600.0,
        302702400.0,
        30270240.0,
        2162160.0,
        110880.0,
        3960.0,
        90.0,
        1.0,
    ];
}

/// Numerator and denominator `(V + U, V - U)` of the diagonal Padé
/// approximant `r_m(A) = (V - U)^{-1} (V + U)` of `expm(A)`, of the lowest
/// degree `m` in 3, 5, 7, 9 whose backward error is below the unit
/// roundoff, chosen as in Al-Mohy and Higham 2009 ("A new scaling and
/// squaring algorithm for the matrix exponential", SIAM J. Matrix Anal.
/// Appl. 31, Alg. 5.1) from `d_k = ||A^k||_1^{1/k}` of the even powers the
/// approximant needs anyway (computed exactly, not estimated; their `ell`
/// refinement, which can only lower the degree, is left out). `None` if
/// no degree up to 9 suffices: scaling and squaring is needed.
#[allow(clippy::type_complexity)]
fn pade_factors<D: SquareDim>(
    a: &OMatrix<f64, D, D>,
) -> Option<(OMatrix<f64, D, D>, OMatrix<f64, D, D>)>
where
    DefaultAllocator: SquareAllocator<D>,
{
    use pade_table::*;
    let (rows, cols) = a.shape_generic();
    let eye = OMatrix::<f64, D, D>::identity_generic(rows, cols);
    let a2 = a * a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let d = |m: &OMatrix<f64, D, D>, k: i32| norm1(m).powf(1.0 / k as f64);
    let (d4, d6) = (d(&a4, 4), d(&a6, 6));
    let eta1 = d4.max(d6);
    if !eta1.is_finite() {
        return None;
    }
    // Even powers A^0, A^2, ..., A^(m-1) with the coefficients.
    let mut a8 = None;
    let b: &[f64] = if eta1 <= THETA3 {
        &B3
    } else if eta1 <= THETA5 {
        &B5
    } else {
        let p8 = &a4 * &a4;
        let eta3 = d6.max(d(&p8, 8));
        a8 = Some(p8);
        if eta3 <= THETA7 {
            &B7
        } else if eta3 <= THETA9 {
            &B9
        } else {
            return None;
        }
    };
    let mut u_sum = &eye * b[1];
    let mut v = &eye * b[0];
    for k in 1..b.len() / 2 {
        let power = match k {
            1 => &a2,
            2 => &a4,
            3 => &a6,
            _ => a8.as_ref()?,
        };
        u_sum += power * b[2 * k + 1];
        v += power * b[2 * k];
    }
    let u = a * u_sum;
    Some((&v + &u, v - u))
}

/// `K = R^{-1} B^T P`.
fn gain<N: StateDim, M: SquareDim>(
    r: &CholeskyFactor<M>,
    b: &OMatrix<f64, N, M>,
    p: &OMatrix<f64, N, N>,
) -> OMatrix<f64, M, N>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    r.solve(&(b.transpose() * p))
}

fn check_grid(dt: f64, n_steps: usize) -> Result<(), RiccatiError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(RiccatiError::InvalidArgument {
            detail: format!("dt must be positive and finite, got {dt}"),
        });
    }
    if n_steps == 0 {
        return Err(RiccatiError::InvalidArgument {
            detail: "n_steps must be at least 1".into(),
        });
    }
    Ok(())
}

/// The tables of a sweep of `n_steps` intervals, filled from the end.
struct Tables<N: Dim, M: Dim>
where
    DefaultAllocator: Allocator<N, N> + Allocator<M, N>,
{
    k: Vec<OMatrix<f64, M, N>>,
    p: Vec<OMatrix<f64, N, N>>,
    store_p: bool,
}

impl<N: StateDim, M: SquareDim> Tables<N, M>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    fn new(n_steps: usize, store_p: bool) -> Self {
        Self {
            k: Vec::with_capacity(n_steps + 1),
            p: Vec::with_capacity(if store_p { n_steps + 1 } else { 0 }),
            store_p,
        }
    }

    fn push(&mut self, k: OMatrix<f64, M, N>, p: &OMatrix<f64, N, N>) {
        self.k.push(k);
        if self.store_p {
            self.p.push(p.clone_owned());
        }
    }

    /// The solution in grid order (the sweep pushed `t_n` first).
    fn into_solution(mut self, t: Vec<f64>) -> DreSolution<N, M> {
        self.k.reverse();
        self.p.reverse();
        DreSolution {
            t,
            k: self.k,
            p: self.p,
        }
    }
}

/// Backward DRE with coefficients from a closure `coeffs(t) -> (A(t), B(t))`,
/// on the grid `t_k = t0 + k dt`, `k = 0..=n_steps`, from `P(t_{n_steps}) = P_f`.
/// The closure is evaluated at grid points (for the gains) and at
/// sub-interval midpoints (for the propagation).
#[allow(clippy::too_many_arguments)]
pub fn dre_backward<N, M, F>(
    mut coeffs: F,
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    p_final: &OMatrix<f64, N, N>,
    t0: f64,
    dt: f64,
    n_steps: usize,
    opts: &DreOptions,
) -> Result<DreSolution<N, M>, RiccatiError>
where
    N: StateDim,
    M: SquareDim,
    DefaultAllocator: RiccatiAllocator<N, M>,
    F: FnMut(f64) -> (OMatrix<f64, N, N>, OMatrix<f64, N, M>),
{
    let w = check_weights(q, r, p_final)?;
    check_grid(dt, n_steps)?;
    let (n, m) = (q.nrows(), r.nrows());
    let t: Vec<f64> = (0..=n_steps).map(|k| t0 + k as f64 * dt).collect();
    let mut tables = Tables::new(n_steps, opts.store_p);
    let mut p = sym(p_final);
    let (_, b_end) = coeffs(t[n_steps]);
    check_shape("B(t)", &b_end, n, m)?;
    tables.push(gain(&w.r, &b_end, &p), &p);
    let sub = opts.substeps.max(1);
    for k in (0..n_steps).rev() {
        let hs = dt / sub as f64;
        for j in (0..sub).rev() {
            let tm = t[k] + (j as f64 + 0.5) * hs;
            let (a, b) = coeffs(tm);
            p = dre_step_back(&a, &b, &w.q, &w.r, &p, hs, 1)?;
        }
        let (_, bk) = coeffs(t[k]);
        check_shape("B(t)", &bk, n, m)?;
        tables.push(gain(&w.r, &bk, &p), &p);
    }
    Ok(tables.into_solution(t))
}

/// Backward DRE with coefficients given on the grid: `a[k] = A(t_k)`,
/// `b[k] = B(t_k)`, `k = 0..=n_steps` (so `a.len() = n_steps + 1`). On each
/// interval the coefficients are the average of the endpoint values.
#[allow(clippy::too_many_arguments)]
pub fn dre_backward_grid<N: StateDim, M: SquareDim>(
    a: &[OMatrix<f64, N, N>],
    b: &[OMatrix<f64, N, M>],
    q: &OMatrix<f64, N, N>,
    r: &OMatrix<f64, M, M>,
    p_final: &OMatrix<f64, N, N>,
    t0: f64,
    dt: f64,
    opts: &DreOptions,
) -> Result<DreSolution<N, M>, RiccatiError>
where
    DefaultAllocator: RiccatiAllocator<N, M>,
{
    let w = check_weights(q, r, p_final)?;
    if a.len() != b.len() || a.len() < 2 {
        return Err(RiccatiError::InvalidArgument {
            detail: format!(
                "need the same number (>= 2) of A and B grid values, got {} and {}",
                a.len(),
                b.len()
            ),
        });
    }
    let n_steps = a.len() - 1;
    check_grid(dt, n_steps)?;
    let (n, m) = (q.nrows(), r.nrows());
    let t: Vec<f64> = (0..=n_steps).map(|k| t0 + k as f64 * dt).collect();
    let mut tables = Tables::new(n_steps, opts.store_p);
    let mut p = sym(p_final);
    check_shape("B(t)", &b[n_steps], n, m)?;
    tables.push(gain(&w.r, &b[n_steps], &p), &p);
    for k in (0..n_steps).rev() {
        check_shape("A(t)", &a[k], n, n)?;
        check_shape("B(t)", &b[k], n, m)?;
        let am = (&a[k] + &a[k + 1]) * 0.5;
        let bm = (&b[k] + &b[k + 1]) * 0.5;
        p = dre_step_back(&am, &bm, &w.q, &w.r, &p, dt, opts.substeps)?;
        tables.push(gain(&w.r, &b[k], &p), &p);
    }
    Ok(tables.into_solution(t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// Deterministic pseudo-random numbers in [-1, 1) (xorshift).
    fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    /// The fixed-size interval equals the generic one to rounding, for
    /// every size it takes and steps from a few sub-steps of degree 3 to
    /// one of degree 9.
    #[test]
    fn fixed_size_interval_equals_the_generic_one() {
        let mut rnd = rng(0x2545_f491_4f6c_dd1d);
        for n in [2usize, 4, 6, 8, 10, 12] {
            // The last case is nearly normal with ||H dt||_1 about 3.9: two
            // sub-steps with eta close to their norm, 1.95 (degree 9).
            for (scale, shift, dt) in [
                (1.0, 0.0, 1e-4),
                (1.0, 0.0, 0.01),
                (3.0, 0.0, 0.1),
                (0.3, 0.0, 0.5),
                (30.0, 0.0, 0.01),
                (0.01, 39.0, 0.1),
            ] {
                let a = DMatrix::from_fn(n, n, |i, j| {
                    scale * rnd() + if i == j { shift } else { 0.0 }
                });
                let bm = DMatrix::from_fn(n, 2, |_, _| scale * rnd());
                let g = sym(&(&bm * bm.transpose()));
                let c = DMatrix::from_fn(n, n, |_, _| rnd());
                let q = sym(&(c.transpose() * &c));
                let pc = DMatrix::from_fn(n, n, |_, _| rnd());
                let p = sym(&(pc.transpose() * &pc));
                let generic = step_generic(&a, &g, &q, &p, dt, 1).unwrap();
                let mut fixed = p.clone();
                dre_fixed::step(
                    n,
                    a.as_slice(),
                    g.as_slice(),
                    q.as_slice(),
                    p.as_slice(),
                    dt,
                    1,
                    fixed.as_mut_slice(),
                )
                .expect("a size of the fixed path")
                .unwrap();
                let diff = (&fixed - &generic).amax() / generic.amax();
                assert!(diff < 1e-12, "n = {n}, dt = {dt}: {diff:e}");
                assert_eq!(fixed, fixed.transpose());
            }
        }
    }
}
