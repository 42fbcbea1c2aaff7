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
//! The matrix exponential is `nalgebra`'s scaling-and-squaring Padé
//! (`DMatrix::exp`, Al-Mohy and Higham 2009).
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

use super::dense::{
    check_finite, check_nonempty, check_shape, check_symmetric, is_finite,
    min_eigenvalue_unless_above, norm1, sym, sym_min_eigenvalue,
};
use super::dims::{RiccatiAllocator, StateDim};
use super::error::RiccatiError;
use crate::linalg::{CholeskyFactor, SquareDim};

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
                    "P_f must be positive semidefinite (smallest eigenvalue {pmin:.3e})"
                ),
            });
        }
    }
    Ok(Weights { q, r: r_chol })
}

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
    let nd = a.shape_generic().0;
    let hd = nd.add(nd);
    let mut h = OMatrix::<f64, N::Double, N::Double>::zeros_generic(hd, hd);
    h.generic_view_mut((0, 0), (nd, nd)).copy_from(a);
    h.generic_view_mut((0, n), (nd, nd)).copy_from(&(-&g));
    h.generic_view_mut((n, 0), (nd, nd)).copy_from(&(-q));
    h.generic_view_mut((n, n), (nd, nd))
        .copy_from(&(-a.transpose()));
    let auto = (dt.abs() * norm1(&h) / 2.0).ceil() as usize;
    let ns = substeps.max(auto).max(1);
    let hs = dt / ns as f64;
    let phi = (h * (-hs)).exp();
    let mut p = p_next.clone_owned();
    for _ in 0..ns {
        let x = phi.generic_view((0, 0), (nd, nd)) + phi.generic_view((0, n), (nd, nd)) * &p;
        let y = phi.generic_view((n, 0), (nd, nd)) + phi.generic_view((n, n), (nd, nd)) * &p;
        // P = Y X^{-1}  <=>  X^T P^T = Y^T
        let pt = x
            .transpose()
            .lu()
            .solve(&y.transpose())
            .ok_or(RiccatiError::Singular {
                what: "X block of the Hamiltonian flow (finite escape time?)",
            })?;
        p = sym(&pt.transpose());
        if !is_finite(&p) {
            return Err(RiccatiError::NonFinite {
                what: "P(t) (finite escape time?)",
            });
        }
    }
    Ok(p)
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
