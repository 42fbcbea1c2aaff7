//! The LTV design along a trajectory: the differential Riccati equation
//! solved backwards on a tangent basis kept continuous along it.

use nalgebra::{Const, SMatrix, SVector};

use super::tangent::{tangent_point, TangentPoint};
use super::{LqrError, TangentRiccati};
use crate::linalg::CholeskyFactor;
use crate::linearise::tangent_map;
use crate::model::MultibodyModel;
use crate::riccati::RiccatiError;

/// A gain table on a uniform grid.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GainTable<const NU: usize, const NX: usize> {
    pub t0: f64,
    pub dt: f64,
    /// `K(t_k)` on `[y, y']`.
    pub k: Vec<SMatrix<f64, NU, NX>>,
}

impl<const NU: usize, const NX: usize> GainTable<NU, NX> {
    /// The gain of the sample at or before `t` (held after the last one).
    pub fn at(&self, t: f64) -> &SMatrix<f64, NU, NX> {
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
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn maggi_ltv<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    traj: &[(SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>)],
    t0: f64,
    dt: f64,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<GainTable<NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU>,
    M: TangentRiccati<NT, NU>,
{
    if traj.len() < 2 {
        return Err(LqrError::ShortTrajectory);
    }
    // Tangent systems on a basis that varies continuously along the trajectory.
    let mut pts: Vec<TangentPoint<NY, N, NX, NT, NU>> = Vec::with_capacity(traj.len());
    for (y, yd, u) in traj {
        let j_ref = pts.last().map(|p| p.j);
        pts.push(tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(
            model,
            y,
            yd,
            u,
            q,
            j_ref.as_ref(),
        ));
    }
    let n = pts.len();
    // xi = T^T x, so xi' = (T^T A T + T'^T T) xi + T^T B u.
    let a = |k: usize| -> SMatrix<f64, NT, NT> {
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let tdot = (tangent_map::<NY, N, NX, NT>(&pts[hi].j)
            - tangent_map::<NY, N, NX, NT>(&pts[lo].j))
            / ((hi - lo) as f64 * dt);
        pts[k].a + tdot.tr_mul(&pts[k].t)
    };
    let r_chol = CholeskyFactor::<Const<NU>>::new(r).ok_or(RiccatiError::RNotPositiveDefinite {
        min_eigenvalue: f64::NAN,
    })?;
    let last = &pts[n - 1];
    let (_, mut p, _, _) = M::care(&last.a, &last.b, &last.q, r, None)?;
    let gain = |b: &SMatrix<f64, NT, NU>, p: &SMatrix<f64, NT, NT>| -> SMatrix<f64, NU, NT> {
        r_chol.solve(&b.tr_mul(p))
    };
    let mut gains = vec![SMatrix::<f64, NU, NX>::zeros(); n];
    gains[n - 1] = gain(&last.b, &p) * last.t.transpose();
    // The tangent weight and system vary along the trajectory: march
    // interval by interval with the mean of its end points.
    let mut a_hi = a(n - 1);
    for k in (0..n - 1).rev() {
        let a_lo = a(k);
        let ak = (a_lo + a_hi) * 0.5;
        let bk = (pts[k].b + pts[k + 1].b) * 0.5;
        let qk = (pts[k].q + pts[k + 1].q) * 0.5;
        let p_sym = (p + p.transpose()) * 0.5;
        p = M::dre_step_back(&ak, &bk, &qk, &r_chol, &p_sym, dt)?;
        gains[k] = gain(&pts[k].b, &p) * pts[k].t.transpose();
        a_hi = a_lo;
    }
    Ok(GainTable { t0, dt, k: gains })
}
