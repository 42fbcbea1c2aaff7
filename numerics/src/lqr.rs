//! LQR designs for multibody systems in DAE form (paper "Feedback
//! Control", Eqs. 11-12 and 30), all returning a gain on the redundant state
//! `x = [y, y']` for the law `u = u_d - K (x - x_d)`:
//!
//! * [`maggi_lti`]: linearise Eq. 9 at a reference point, restrict it to
//!   the tangent coordinates `xi = T^T x` (`T = blockdiag(J, J)`,
//!   `J = Q_2`), solve the algebraic Riccati equation with the weights
//!   `T^T Q T`, map back `K = K_t T^T`;
//! * [`maggi_ltv`]: the same along a trajectory with the differential
//!   Riccati equation solved backwards, on a tangent basis kept continuous
//!   along the trajectory (`linearise::align_basis`); the basis' rate enters
//!   the tangent dynamics as `T'^T T`;
//! * [`descriptor_lti`]: Bender and Laub (1987) on the linearised DAE of
//!   Eq. 5, `E x' = A x + B u` with `x = [y, y', lambda]`.

use nalgebra::{DMatrix, DVector};

use crate::linearise::{
    align_basis, linearise, linearise_dae, restrict, tangent_basis, tangent_map,
};
use crate::maggi;
use crate::model::MultibodyModel;
use crate::riccati::{self, DreOptions, RiccatiError};

/// Why a design failed.
#[derive(Clone, Debug, PartialEq)]
pub enum LqrError {
    /// A weight has the wrong size.
    WeightShape {
        name: &'static str,
        expected: usize,
        got: usize,
    },
    /// The Riccati solver refused the problem.
    Riccati(RiccatiError),
    /// A trajectory with fewer than two points.
    ShortTrajectory,
}

impl std::fmt::Display for LqrError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LqrError::WeightShape {
                name,
                expected,
                got,
            } => write!(
                f,
                "{name} must be {expected} x {expected}, got {got} x {got}"
            ),
            LqrError::Riccati(e) => write!(f, "{e}"),
            LqrError::ShortTrajectory => write!(f, "the trajectory needs at least two points"),
        }
    }
}

impl std::error::Error for LqrError {}

impl From<RiccatiError> for LqrError {
    fn from(e: RiccatiError) -> Self {
        LqrError::Riccati(e)
    }
}

fn check_weights<M: MultibodyModel>(
    model: &M,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<(), LqrError> {
    let nx = 2 * model.n_coords();
    if q.shape() != (nx, nx) {
        return Err(LqrError::WeightShape {
            name: "Q_LQR",
            expected: nx,
            got: q.nrows(),
        });
    }
    let nu = model.n_inputs();
    if r.shape() != (nu, nu) {
        return Err(LqrError::WeightShape {
            name: "R_LQR",
            expected: nu,
            got: r.nrows(),
        });
    }
    Ok(())
}

/// LTI LQR on the Maggi/QR projection at the reference `(y, y')`, `u`.
pub fn maggi_lti<M: MultibodyModel>(
    model: &M,
    y: &DVector<f64>,
    yd: &DVector<f64>,
    u: &DVector<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, LqrError> {
    check_weights(model, q, r)?;
    let lin = linearise(model, &maggi::join(y, yd), u, 0.0);
    let ts = restrict(&lin, &tangent_basis(model, y));
    let qt = ts.t.transpose() * q * &ts.t;
    let sol = riccati::care(&ts.sys.a, &ts.sys.b, &qt, r, None)?;
    Ok(sol.k * ts.t.transpose())
}

/// A gain table on a uniform grid.
#[derive(Clone, Debug, PartialEq)]
pub struct GainTable {
    pub t0: f64,
    pub dt: f64,
    /// `K(t_k)` on `[y, y']`.
    pub k: Vec<DMatrix<f64>>,
}

impl GainTable {
    /// The gain of the sample at or before `t` (held after the last one).
    pub fn at(&self, t: f64) -> &DMatrix<f64> {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.k[i.min(self.k.len() - 1)]
    }
}

/// LTV LQR along `(y_k, y'_k, u_k)` on the grid `t0 + k dt`; the terminal
/// weight is the algebraic solution at the last point.
pub fn maggi_ltv<M: MultibodyModel>(
    model: &M,
    traj: &[(DVector<f64>, DVector<f64>, DVector<f64>)],
    t0: f64,
    dt: f64,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<GainTable, LqrError> {
    check_weights(model, q, r)?;
    if traj.len() < 2 {
        return Err(LqrError::ShortTrajectory);
    }
    // A tangent basis that varies continuously along the trajectory.
    let mut bases: Vec<DMatrix<f64>> = Vec::with_capacity(traj.len());
    for (y, _, _) in traj {
        let j = tangent_basis(model, y);
        let j = match bases.last() {
            Some(prev) => align_basis(&j, prev),
            None => j,
        };
        bases.push(j);
    }
    let ts: Vec<_> = traj
        .iter()
        .zip(&bases)
        .map(|((y, yd, u), j)| restrict(&linearise(model, &maggi::join(y, yd), u, 0.0), j))
        .collect();
    let n = ts.len();
    // xi = T^T x, so xi' = (T^T A T + T'^T T) xi + T^T B u.
    let a: Vec<DMatrix<f64>> = (0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
            let tdot =
                (tangent_map(&bases[hi]) - tangent_map(&bases[lo])) / ((hi - lo) as f64 * dt);
            &ts[k].sys.a + tdot.transpose() * &ts[k].t
        })
        .collect();
    let qt: Vec<DMatrix<f64>> = ts.iter().map(|s| s.t.transpose() * q * &s.t).collect();
    let last = &ts[n - 1];
    let p_final = riccati::care(&last.sys.a, &last.sys.b, &qt[n - 1], r, None)?.p;
    // The tangent weight varies along the trajectory, so march interval by
    // interval, each with its mean weight.
    let opts = DreOptions {
        substeps: 1,
        store_p: true,
    };
    let mut p = p_final;
    let mut gains = vec![DMatrix::zeros(0, 0); n];
    gains[n - 1] = riccati_gain(&last.sys.b, r, &p) * last.t.transpose();
    for k in (0..n - 1).rev() {
        let qk = (&qt[k] + &qt[k + 1]) * 0.5;
        let sol = riccati::dre_backward_grid(
            &a[k..k + 2],
            &[ts[k].sys.b.clone(), ts[k + 1].sys.b.clone()],
            &qk,
            r,
            &p,
            t0 + k as f64 * dt,
            dt,
            &opts,
        )?;
        p = sol.p[0].clone();
        gains[k] = &sol.k[0] * ts[k].t.transpose();
    }
    Ok(GainTable { t0, dt, k: gains })
}

fn riccati_gain(b: &DMatrix<f64>, r: &DMatrix<f64>, p: &DMatrix<f64>) -> DMatrix<f64> {
    r.clone()
        .cholesky()
        .map(|c| c.solve(&(b.transpose() * p)))
        .unwrap_or_else(|| DMatrix::from_element(b.ncols(), p.ncols(), f64::NAN))
}

/// Descriptor LQR (Bender and Laub 1987) at a static or moving reference
/// `(y, y', y'', lambda, u)`, returned as a gain on `[y, y']`.
///
/// The design acts on the finite dynamics `xi` of the pencil, with
/// consistent states `x = V xi + F u`; restricted to the `[y, y']` rows,
/// `u = -K_r xi` becomes `u = -(I - G F_yv)^{-1} G x_yv`, `G = K_r V_yv^+`.
#[allow(clippy::too_many_arguments)] // the reference point is five vectors
pub fn descriptor_lti<M: MultibodyModel>(
    model: &M,
    y: &DVector<f64>,
    yd: &DVector<f64>,
    ydd: &DVector<f64>,
    lambda: &DVector<f64>,
    u: &DVector<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, LqrError> {
    check_weights(model, q, r)?;
    let sys = linearise_dae(model, y, yd, ydd, lambda, u);
    let nyv = 2 * model.n_coords();
    let nx = sys.a.nrows();
    let mut qx = DMatrix::zeros(nx, nx);
    qx.view_mut((0, 0), (nyv, nyv)).copy_from(q);
    let lqr = riccati::descriptor_lqr(&sys.e, &sys.a, &sys.b, &qx, r)?;
    let v_yv = lqr.finite_basis.rows(0, nyv).into_owned();
    let f_yv = lqr.feedthrough.rows(0, nyv).into_owned();
    let pinv = v_yv
        .pseudo_inverse(1e-12)
        .map_err(|e| RiccatiError::InvalidArgument {
            detail: format!("finite basis restricted to [y, y'] has no pseudo-inverse: {e}"),
        })?;
    let kr = &lqr.reduced_care.k;
    // xi = L x holds on consistent states; on [y, y'] rows use V_yv^+.
    let g = kr * pinv;
    let m = g.nrows();
    let lhs = DMatrix::identity(m, m) - &g * f_yv;
    let k = lhs
        .lu()
        .solve(&g)
        .ok_or_else(|| RiccatiError::InvalidArgument {
            detail: "the descriptor gain has no solution on [y, y']".into(),
        })?;
    Ok(k)
}
