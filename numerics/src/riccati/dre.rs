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

use nalgebra::DMatrix;

use super::dense::{
    check_finite, check_nonempty, check_shape, check_symmetric, sym, sym_min_eigenvalue,
};
use super::error::RiccatiError;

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

/// Gain table of a backward DRE on `t_k = t0 + k dt`, `k = 0..=n_steps`.
#[derive(Debug, Clone)]
pub struct DreSolution {
    /// Grid times.
    pub t: Vec<f64>,
    /// `K(t_k) = R^{-1} B(t_k)^T P(t_k)`, `u = -K(t_k) x`.
    pub k: Vec<DMatrix<f64>>,
    /// `P(t_k)` (empty if `store_p` was false).
    pub p: Vec<DMatrix<f64>>,
}

struct Weights {
    q: DMatrix<f64>,
    r: DMatrix<f64>,
    n: usize,
    m: usize,
}

fn check_weights(
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p_final: &DMatrix<f64>,
) -> Result<Weights, RiccatiError> {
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
    if r.clone().cholesky().is_none() {
        return Err(RiccatiError::RNotPositiveDefinite {
            min_eigenvalue: sym_min_eigenvalue(&r),
        });
    }
    let qmin = sym_min_eigenvalue(&q);
    if qmin < -1e3 * f64::EPSILON * q.norm() {
        return Err(RiccatiError::QNotPositiveSemidefinite {
            min_eigenvalue: qmin,
        });
    }
    let pmin = sym_min_eigenvalue(p_final);
    if pmin < -1e3 * f64::EPSILON * p_final.norm() {
        return Err(RiccatiError::InvalidArgument {
            detail: format!("P_f must be positive semidefinite (smallest eigenvalue {pmin:.3e})"),
        });
    }
    Ok(Weights { q, r, n, m })
}

fn norm1(m: &DMatrix<f64>) -> f64 {
    m.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// One backward interval of length `dt` with frozen `(A, B)`, split into
/// `substeps` (or more) exact steps.
fn step_back(
    w: &Weights,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    p_next: &DMatrix<f64>,
    dt: f64,
    substeps: usize,
) -> Result<DMatrix<f64>, RiccatiError> {
    let n = w.n;
    check_shape("A(t)", a, n, n)?;
    check_shape("B(t)", b, n, w.m)?;
    check_finite("A(t)", a)?;
    check_finite("B(t)", b)?;
    let chol = w.r.clone().cholesky().expect("R checked");
    let g = sym(&(b * chol.solve(&b.transpose())));
    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&w.q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let auto = (dt.abs() * norm1(&h) / 2.0).ceil() as usize;
    let ns = substeps.max(auto).max(1);
    let hs = dt / ns as f64;
    let phi = (h * (-hs)).exp();
    let mut p = p_next.clone();
    let ident = DMatrix::<f64>::identity(n, n);
    for _ in 0..ns {
        let x = phi.view((0, 0), (n, n)) * &ident + phi.view((0, n), (n, n)) * &p;
        let y = phi.view((n, 0), (n, n)) * &ident + phi.view((n, n), (n, n)) * &p;
        // P = Y X^{-1}  <=>  X^T P^T = Y^T
        let pt = x
            .transpose()
            .lu()
            .solve(&y.transpose())
            .ok_or(RiccatiError::Singular {
                what: "X block of the Hamiltonian flow (finite escape time?)",
            })?;
        p = sym(&pt.transpose());
        if !p.iter().all(|v| v.is_finite()) {
            return Err(RiccatiError::NonFinite {
                what: "P(t) (finite escape time?)",
            });
        }
    }
    Ok(p)
}

fn gain(w: &Weights, b: &DMatrix<f64>, p: &DMatrix<f64>) -> DMatrix<f64> {
    w.r.clone()
        .cholesky()
        .expect("R checked")
        .solve(&(b.transpose() * p))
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

/// Backward DRE with coefficients from a closure `coeffs(t) -> (A(t), B(t))`,
/// on the grid `t_k = t0 + k dt`, `k = 0..=n_steps`, from `P(t_{n_steps}) = P_f`.
/// The closure is evaluated at grid points (for the gains) and at
/// sub-interval midpoints (for the propagation).
#[allow(clippy::too_many_arguments)]
pub fn dre_backward<F>(
    mut coeffs: F,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p_final: &DMatrix<f64>,
    t0: f64,
    dt: f64,
    n_steps: usize,
    opts: &DreOptions,
) -> Result<DreSolution, RiccatiError>
where
    F: FnMut(f64) -> (DMatrix<f64>, DMatrix<f64>),
{
    let w = check_weights(q, r, p_final)?;
    check_grid(dt, n_steps)?;
    let t: Vec<f64> = (0..=n_steps).map(|k| t0 + k as f64 * dt).collect();
    let mut ks = vec![DMatrix::zeros(w.m, w.n); n_steps + 1];
    let mut ps = Vec::new();
    if opts.store_p {
        ps = vec![DMatrix::zeros(w.n, w.n); n_steps + 1];
    }
    let mut p = sym(p_final);
    let (_, b_end) = coeffs(t[n_steps]);
    check_shape("B(t)", &b_end, w.n, w.m)?;
    ks[n_steps] = gain(&w, &b_end, &p);
    if opts.store_p {
        ps[n_steps] = p.clone();
    }
    let sub = opts.substeps.max(1);
    for k in (0..n_steps).rev() {
        let hs = dt / sub as f64;
        for j in (0..sub).rev() {
            let tm = t[k] + (j as f64 + 0.5) * hs;
            let (a, b) = coeffs(tm);
            p = step_back(&w, &a, &b, &p, hs, 1)?;
        }
        let (_, bk) = coeffs(t[k]);
        check_shape("B(t)", &bk, w.n, w.m)?;
        ks[k] = gain(&w, &bk, &p);
        if opts.store_p {
            ps[k] = p.clone();
        }
    }
    Ok(DreSolution { t, k: ks, p: ps })
}

/// Backward DRE with coefficients given on the grid: `a[k] = A(t_k)`,
/// `b[k] = B(t_k)`, `k = 0..=n_steps` (so `a.len() = n_steps + 1`). On each
/// interval the coefficients are the average of the endpoint values.
#[allow(clippy::too_many_arguments)]
pub fn dre_backward_grid(
    a: &[DMatrix<f64>],
    b: &[DMatrix<f64>],
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p_final: &DMatrix<f64>,
    t0: f64,
    dt: f64,
    opts: &DreOptions,
) -> Result<DreSolution, RiccatiError> {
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
    let t: Vec<f64> = (0..=n_steps).map(|k| t0 + k as f64 * dt).collect();
    let mut ks = vec![DMatrix::zeros(w.m, w.n); n_steps + 1];
    let mut ps = Vec::new();
    if opts.store_p {
        ps = vec![DMatrix::zeros(w.n, w.n); n_steps + 1];
    }
    let mut p = sym(p_final);
    check_shape("B(t)", &b[n_steps], w.n, w.m)?;
    ks[n_steps] = gain(&w, &b[n_steps], &p);
    if opts.store_p {
        ps[n_steps] = p.clone();
    }
    for k in (0..n_steps).rev() {
        check_shape("A(t)", &a[k], w.n, w.n)?;
        check_shape("B(t)", &b[k], w.n, w.m)?;
        let am = (&a[k] + &a[k + 1]) * 0.5;
        let bm = (&b[k] + &b[k + 1]) * 0.5;
        p = step_back(&w, &am, &bm, &p, dt, opts.substeps)?;
        ks[k] = gain(&w, &b[k], &p);
        if opts.store_p {
            ps[k] = p.clone();
        }
    }
    Ok(DreSolution { t, k: ks, p: ps })
}
