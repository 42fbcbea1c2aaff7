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
    let mut sweep = LtvSweep::<NY, N, NX, NT, NU>::with_capacity(traj.len());
    sweep.start(t0, dt);
    for (y, yd, u) in traj {
        sweep.push::<M, NC, NW>(model, y, yd, u, q);
    }
    sweep.begin_back::<M>(r)?;
    sweep.step_back::<M>(r, usize::MAX)?;
    let mut table = GainTable {
        t0,
        dt,
        k: Vec::new(),
    };
    sweep.hand_over(&mut table);
    Ok(table)
}

/// The backward march of an [`LtvSweep`] under way.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Backward<const NT: usize> {
    /// The Riccati solution at point `next`.
    p: SMatrix<f64, NT, NT>,
    /// The tangent system matrix at point `next`.
    a_hi: SMatrix<f64, NT, NT>,
    /// The point whose gain is known last (0: done).
    next: usize,
}

/// The LTV design of [`maggi_ltv`] in pieces, so that a sampled controller
/// can spread it over samples: the tangent points pushed one by one along
/// the trajectory ([`LtvSweep::push`]), then the differential Riccati
/// equation backwards a few intervals at a time ([`LtvSweep::step_back`]);
/// the same operations in the same order as one call, so the table is the
/// same bit for bit. The buffers are kept from one sweep to the next (no
/// allocation within the capacity reserved).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LtvSweep<
    const NY: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NU: usize,
> {
    t0: f64,
    dt: f64,
    pts: Vec<TangentPoint<NY, N, NX, NT, NU>>,
    k: Vec<SMatrix<f64, NU, NX>>,
    back: Option<Backward<NT>>,
}

impl<const NY: usize, const N: usize, const NX: usize, const NT: usize, const NU: usize>
    LtvSweep<NY, N, NX, NT, NU>
{
    /// An empty sweep with room for `n` points.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            t0: 0.0,
            dt: 1.0,
            pts: Vec::with_capacity(n),
            k: Vec::with_capacity(n),
            back: None,
        }
    }

    /// Room for `n` points (allocates only when there is less).
    pub fn reserve(&mut self, n: usize) {
        self.pts.reserve(n.saturating_sub(self.pts.len()));
        self.k.reserve(n.saturating_sub(self.k.len()));
    }

    /// A new sweep on the grid `t0 + k dt` (the buffers kept).
    pub fn start(&mut self, t0: f64, dt: f64) {
        (self.t0, self.dt) = (t0, dt);
        self.pts.clear();
        self.k.clear();
        self.back = None;
    }

    /// Points pushed so far.
    pub fn len(&self) -> usize {
        self.pts.len()
    }

    /// No point pushed yet.
    pub fn is_empty(&self) -> bool {
        self.pts.is_empty()
    }

    /// Gains still to compute backwards (0 once done, or before
    /// [`LtvSweep::begin_back`]).
    pub fn left(&self) -> usize {
        self.back.as_ref().map_or(0, |b| b.next)
    }

    /// The next point of the trajectory: its tangent system, on a basis
    /// aligned with the previous point's.
    pub fn push<M, const NC: usize, const NW: usize>(
        &mut self,
        model: &M,
        y: &SVector<f64, NY>,
        yd: &SVector<f64, NY>,
        u: &SVector<f64, NU>,
        q: &SMatrix<f64, NX, NX>,
    ) where
        M: MultibodyModel<NY, NC, NU>,
    {
        let j_ref = self.pts.last().map(|p| p.j);
        self.pts.push(tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(
            model,
            y,
            yd,
            u,
            q,
            j_ref.as_ref(),
        ));
    }

    /// `xi = T^T x`, so `xi' = (T^T A T + T'^T T) xi + T^T B u` at point `k`.
    fn a(&self, k: usize) -> SMatrix<f64, NT, NT> {
        let (pts, n) = (&self.pts, self.pts.len());
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let tdot = (tangent_map::<NY, N, NX, NT>(&pts[hi].j)
            - tangent_map::<NY, N, NX, NT>(&pts[lo].j))
            / ((hi - lo) as f64 * self.dt);
        pts[k].a + tdot.tr_mul(&pts[k].t)
    }

    fn r_chol(r: &SMatrix<f64, NU, NU>) -> Result<CholeskyFactor<Const<NU>>, LqrError> {
        Ok(
            CholeskyFactor::<Const<NU>>::new(r).ok_or(RiccatiError::RNotPositiveDefinite {
                min_eigenvalue: f64::NAN,
            })?,
        )
    }

    /// After the last point: the terminal weight, the algebraic solution
    /// there, and its gain.
    pub fn begin_back<M: TangentRiccati<NT, NU>>(
        &mut self,
        r: &SMatrix<f64, NU, NU>,
    ) -> Result<(), LqrError> {
        let n = self.pts.len();
        if n < 2 {
            return Err(LqrError::ShortTrajectory);
        }
        let r_chol = Self::r_chol(r)?;
        let last = &self.pts[n - 1];
        let (_, p, _, _) = M::care(&last.a, &last.b, &last.q, r, None)?;
        let k_last = r_chol.solve(&last.b.tr_mul(&p)) * last.t.transpose();
        self.k.clear();
        self.k.resize(n, SMatrix::zeros());
        self.k[n - 1] = k_last;
        let a_hi = self.a(n - 1);
        self.back = Some(Backward {
            p,
            a_hi,
            next: n - 1,
        });
        Ok(())
    }

    /// Up to `intervals` intervals of the differential Riccati equation
    /// backwards (the tangent weight and system vary along the trajectory:
    /// each interval with the mean of its end points). `Ok(true)` when the
    /// first point's gain is known.
    pub fn step_back<M: TangentRiccati<NT, NU>>(
        &mut self,
        r: &SMatrix<f64, NU, NU>,
        intervals: usize,
    ) -> Result<bool, LqrError> {
        let r_chol = Self::r_chol(r)?;
        let Some(mut b) = self.back.take() else {
            return Ok(false);
        };
        let mut done = 0;
        while b.next > 0 && done < intervals {
            let k = b.next - 1;
            let a_lo = self.a(k);
            let (lo, hi) = (&self.pts[k], &self.pts[k + 1]);
            let ak = (a_lo + b.a_hi) * 0.5;
            let bk = (lo.b + hi.b) * 0.5;
            let qk = (lo.q + hi.q) * 0.5;
            let p_sym = (b.p + b.p.transpose()) * 0.5;
            b.p = M::dre_step_back(&ak, &bk, &qk, &r_chol, &p_sym, self.dt)?;
            self.k[k] = r_chol.solve(&lo.b.tr_mul(&b.p)) * lo.t.transpose();
            b.a_hi = a_lo;
            b.next = k;
            done += 1;
        }
        let finished = b.next == 0;
        self.back = Some(b);
        Ok(finished)
    }

    /// The finished table into `table` (its old gains become this sweep's
    /// buffer, so nothing is allocated).
    pub fn hand_over(&mut self, table: &mut GainTable<NU, NX>) {
        std::mem::swap(&mut table.k, &mut self.k);
        (table.t0, table.dt) = (self.t0, self.dt);
        self.back = None;
    }
}
