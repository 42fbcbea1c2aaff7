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
/// weight is the algebraic solution at the last point. A trajectory held
/// at its end (trailing points that repeat the last one) takes the
/// algebraic solution's gain on the hold and the differential equation
/// from where the hold begins (see [`LtvSweep`]).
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
///
/// A hold at the end: points that repeat the one before them bit for bit
/// (`y`, `y'`, `u`) have the same tangent system, so along a trailing run
/// of them the coefficients of the differential equation are constant and
/// its solution from the terminal weight, the algebraic solution there, is
/// that solution at every point of the run (the equation's fixed point).
/// Such a run is linearised once (the tangent point of its first point),
/// its points all take the algebraic solution's gain, and the differential
/// equation starts at the run's first point: the table is that of the
/// trajectory up to there, bit for bit, with its last gain held on to the
/// end of the grid (the table keeps its length). A held run that moving
/// points follow is linearised point by point when they arrive, as any
/// other (the differential equation there does not start at an algebraic
/// solution).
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
    /// The tangent points up to the first point of the trailing hold.
    pts: Vec<TangentPoint<NY, N, NX, NT, NU>>,
    /// The last point pushed, to recognise a repetition of it.
    last: Option<Point<NY, NU>>,
    /// Points pushed after the last tangent point that repeat it.
    held: usize,
    k: Vec<SMatrix<f64, NU, NX>>,
    back: Option<Backward<NT>>,
}

/// A trajectory point `(y, y', u)`.
type Point<const NY: usize, const NU: usize> =
    (SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>);

/// The same bits (a repeated point has the same tangent system; `0.0` and
/// `-0.0` count as different, like anything that could tell them apart).
fn same_bits<const R: usize>(a: &SVector<f64, R>, b: &SVector<f64, R>) -> bool {
    a.iter()
        .zip(b.iter())
        .all(|(x, y)| x.to_bits() == y.to_bits())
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
            last: None,
            held: 0,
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
        (self.last, self.held) = (None, 0);
        self.k.clear();
        self.back = None;
    }

    /// Points pushed so far.
    pub fn len(&self) -> usize {
        self.pts.len() + self.held
    }

    /// No point pushed yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Gains still to compute backwards (0 once done, or before
    /// [`LtvSweep::begin_back`]).
    pub fn left(&self) -> usize {
        self.back.as_ref().map_or(0, |b| b.next)
    }

    /// The next point of the trajectory: its tangent system, on a basis
    /// aligned with the previous point's. A repetition of the previous
    /// point is only counted (a hold, linearised when moving points follow
    /// it: then this call linearises the held points first).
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
        if let Some((ly, lyd, lu)) = &self.last {
            if same_bits(ly, y) && same_bits(lyd, yd) && same_bits(lu, u) {
                self.held += 1;
                return;
            }
        }
        // A hold that a moving point ends: its points first, one by one.
        let held = std::mem::take(&mut self.held);
        let repeats = self
            .last
            .into_iter()
            .flat_map(|p| std::iter::repeat_n(p, held));
        for (y, yd, u) in repeats.chain(std::iter::once((*y, *yd, *u))) {
            let j_ref = self.pts.last().map(|p| p.j);
            self.pts.push(tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(
                model,
                &y,
                &yd,
                &u,
                q,
                j_ref.as_ref(),
            ));
        }
        self.last = Some((*y, *yd, *u));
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
    /// there, and its gain (on the trailing hold too, whose first point
    /// the differential equation starts from).
    pub fn begin_back<M: TangentRiccati<NT, NU>>(
        &mut self,
        r: &SMatrix<f64, NU, NU>,
    ) -> Result<(), LqrError> {
        let (m, n) = (self.pts.len(), self.len());
        if m == 0 || n < 2 {
            return Err(LqrError::ShortTrajectory);
        }
        let r_chol = Self::r_chol(r)?;
        let last = &self.pts[m - 1];
        let (_, p, _, _) = M::care(&last.a, &last.b, &last.q, r, None)?;
        let k_last = r_chol.solve(&last.b.tr_mul(&p)) * last.t.transpose();
        self.k.clear();
        self.k.resize(m - 1, SMatrix::zeros());
        self.k.resize(n, k_last);
        // A single tangent point (all of it a hold) has no interval.
        let a_hi = if m > 1 { self.a(m - 1) } else { last.a };
        self.back = Some(Backward {
            p,
            a_hi,
            next: m - 1,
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
