//! The constraint manifold of a multibody model in tangent coordinates.
//!
//! In redundant coordinates `x = [y, y']` a covariance has no spread normal
//! to the constraints `c(y) = 0`, `C(y) y' = 0`: it is singular, and a plain
//! Cholesky factorisation of it fails or, worse, produces sigma points off
//! the constraints. The filter therefore works in the tangent coordinates of
//! the manifold: with `J = Q_2` of the QR decomposition of `C^T` at a point
//! (paper Eq. 6; `C J = 0`, `J^T J = I`) a tangent vector `[xi, eta]` of
//! dimension `2n` (`n` degrees of freedom) stands for the displacement
//! `[J xi, J eta]`.
//!
//! - `retract(x, [xi, eta])`: `y + J xi`, `y' + J eta`, then projection of
//!   the positions onto `c(y) = 0` and of the velocities onto `C y' = 0`
//!   ([`crate::maggi::project_onto_manifold`]);
//! - `difference(x_ref, x)`: `[J^T (y - y_ref), J^T (y' - y'_ref)]` with `J`
//!   at the reference;
//! - `transport(from, to, P)`: `T P T^T` with `T = diag(G, G)`, `G` the
//!   rotation nearest to `J_to^T J_from`, which re-expresses a covariance in the basis of a
//!   new mean (the Householder basis `J` is only determined up to a rotation
//!   and may change sign between nearby points).
//!
//! The positions are first brought back by chord iterations with the QR
//! factors of the base point (cheap: no new factorisation), then
//! `project_onto_manifold` finishes (usually with the velocity projection
//! alone). The QR factors of the last few points are kept, since the
//! filter asks for the basis at its mean many times per step.
//!
//! The covariance is `2n x 2n` and positive definite, and every point the
//! filter produces satisfies the constraints to the projection tolerance.

use std::cell::{Cell, Ref, RefCell};
use std::marker::PhantomData;

use nalgebra::{SMatrix, SVector};

use super::error::UkfError;
use super::state_space::StateSpace;
use crate::maggi::{project_onto_manifold, QrProjection};
use crate::model::{check_sizes, MultibodyModel};

/// Number of QR factorisations kept.
const CACHE: usize = 4;

/// Chord iterations before the full projection.
const CHORD_ITERATIONS: usize = 12;

/// A position with its QR factors and tangent basis.
type CacheEntry<const NY: usize, const NC: usize, const N: usize> = (
    SVector<f64, NY>,
    QrProjection<f64, NY, NC>,
    SMatrix<f64, NY, N>,
);

/// Retracted points whose constraint Jacobian and QR factors are kept
/// (one batch of sigma points).
const RETRACTED: usize = 20;

/// A retracted position with `C(y)` and its QR factors.
type RetractedEntry<const NY: usize, const NC: usize> = (
    SVector<f64, NY>,
    SMatrix<f64, NC, NY>,
    QrProjection<f64, NY, NC>,
);

/// A key no position equals (NaN compares unequal to everything), for the
/// slots not filled yet.
fn no_position<const NY: usize>() -> SVector<f64, NY> {
    SVector::from_element(f64::NAN)
}

/// The factors of the last retracted points, in the order they were made.
#[derive(Clone, Debug)]
struct RetractedCache<const NY: usize, const NC: usize> {
    entries: [RetractedEntry<NY, NC>; RETRACTED],
    /// Slot written next.
    next: usize,
    /// Slot looked at first (after the last hit: points are usually asked
    /// for in the order they were made).
    cursor: Cell<usize>,
}

impl<const NY: usize, const NC: usize> RetractedCache<NY, NC> {
    fn new() -> Self {
        let empty = (
            no_position(),
            SMatrix::zeros(),
            QrProjection::new(&SMatrix::zeros()),
        );
        Self {
            entries: std::array::from_fn(|_| empty.clone()),
            next: 0,
            cursor: Cell::new(0),
        }
    }

    /// The slot holding `y`, searched from the cursor on.
    fn find(&self, y: &SVector<f64, NY>) -> Option<usize> {
        let start = self.cursor.get();
        let slot = (0..RETRACTED)
            .map(|k| (start + k) % RETRACTED)
            .find(|&slot| &self.entries[slot].0 == y)?;
        self.cursor.set((slot + 1) % RETRACTED);
        Some(slot)
    }
}

/// Recently used positions with their QR factors, newest last.
#[derive(Clone, Debug)]
struct QrCache<const NY: usize, const NC: usize, const N: usize> {
    entries: [CacheEntry<NY, NC, N>; CACHE],
    /// Slot written next.
    next: usize,
}

/// `[y, y']` on the constraint manifold of `model`: `NX = 2 NY` numbers a
/// point, `NT = 2 N` tangent coordinates (`N = NY - NC`).
#[derive(Clone, Debug)]
pub struct ConstraintManifold<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
> {
    pub model: M,
    /// Target of the position projection, `max |c_i(y)|` (m).
    pub projection_tol: f64,
    /// QR factors at recently used positions.
    cache: RefCell<QrCache<NY, NC, N>>,
    /// `C(y)` and QR factors at the last retracted points.
    retracted: RefCell<RetractedCache<NY, NC>>,
    sizes: PhantomData<[(); NU]>,
}

impl<
        M: MultibodyModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
    > ConstraintManifold<M, NY, NC, NU, N, NX, NT>
{
    /// The manifold of `model`, projecting to `projection_tol`.
    pub fn new(model: M, projection_tol: f64) -> Self {
        const { check_sizes(NY, NC, N, NX, NT) };
        let empty = (
            no_position(),
            QrProjection::new(&SMatrix::zeros()),
            SMatrix::zeros(),
        );
        Self {
            model,
            projection_tol,
            cache: RefCell::new(QrCache {
                entries: std::array::from_fn(|_| empty.clone()),
                next: 0,
            }),
            retracted: RefCell::new(RetractedCache::new()),
            sizes: PhantomData,
        }
    }

    /// `f` of `C(y)` and its QR split (Eq. 6) if `y` is one of the last
    /// points [`StateSpace::retract`] returned (bit-identical positions
    /// give bit-identical factors), so that the first evaluation of Eq. 9
    /// at a fresh sigma point need not factorise again. The factors are
    /// lent from the cache, so `f` must not retract on this space.
    pub fn with_retracted<R>(
        &self,
        y: &SVector<f64, NY>,
        f: impl FnOnce(Option<(&SMatrix<f64, NC, NY>, &QrProjection<f64, NY, NC>)>) -> R,
    ) -> R {
        let cache = self.retracted.borrow();
        let hit = cache.find(y).map(|slot| {
            let (_, c, qr) = &cache.entries[slot];
            (c, qr)
        });
        f(hit)
    }

    /// Keep `C(y)` and its QR split at a retracted point.
    fn remember(
        &self,
        y: &SVector<f64, NY>,
        c: &SMatrix<f64, NC, NY>,
        qr: &QrProjection<f64, NY, NC>,
    ) {
        let mut cache = self.retracted.borrow_mut();
        let slot = cache.next;
        let e = &mut cache.entries[slot];
        e.0.copy_from(y);
        e.1.copy_from(c);
        e.2.clone_from(qr);
        cache.next = (slot + 1) % RETRACTED;
    }

    /// Keep the QR split `qr` of `C(y)^T` at a point whose tangent basis
    /// will be asked for (`qr` must be the split of `C(y)^T` as the model
    /// computes it, which the projections leave at their end).
    pub fn keep_basis(&self, y: &SVector<f64, NY>, qr: &QrProjection<f64, NY, NC>) {
        if self.cache.borrow().entries.iter().any(|(k, ..)| k == y) {
            return;
        }
        self.insert(y, qr.clone());
    }

    /// Put `y` with its QR factors and tangent basis in the next slot.
    fn insert(&self, y: &SVector<f64, NY>, qr: QrProjection<f64, NY, NC>) -> usize {
        let j = qr.j::<N>();
        let mut cache = self.cache.borrow_mut();
        let slot = cache.next;
        cache.entries[slot] = (*y, qr, j);
        cache.next = (slot + 1) % CACHE;
        slot
    }

    /// The QR split of `C(y)^T` (Eq. 6) with its `J = Q_2`, from the cache
    /// when `y` was seen recently (bit-identical positions give
    /// bit-identical factors), else from the factors of a retracted point
    /// there, else computed.
    fn factors_at(&self, y: &SVector<f64, NY>) -> Ref<'_, CacheEntry<NY, NC, N>> {
        let found = self
            .cache
            .borrow()
            .entries
            .iter()
            .position(|(k, ..)| k == y);
        let slot = match found {
            Some(slot) => slot,
            None => {
                let qr = self
                    .with_retracted(y, |f| f.map(|(_, qr)| qr.clone()))
                    .unwrap_or_else(|| QrProjection::new(&self.model.constraint_jacobian(y)));
                self.insert(y, qr)
            }
        };
        Ref::map(self.cache.borrow(), |c| &c.entries[slot])
    }

    /// The QR split of `C(y)^T` (Eq. 6), from the cache when `y` was seen
    /// recently (bit-identical positions give bit-identical factors).
    pub fn qr_at(&self, y: &SVector<f64, NY>) -> QrProjection<f64, NY, NC> {
        self.factors_at(y).1.clone()
    }

    /// `J = Q_2` at the positions `y` (Eq. 6).
    pub fn tangent_basis(&self, y: &SVector<f64, NY>) -> SMatrix<f64, NY, N> {
        self.factors_at(y).2
    }

    /// Tangent vector at `x_ref` (basis `j`) towards `x`.
    fn difference_with(
        j: &SMatrix<f64, NY, N>,
        x_ref: &SVector<f64, NX>,
        x: &SVector<f64, NX>,
    ) -> SVector<f64, NT> {
        let mut d = SVector::<f64, NT>::zeros();
        let dy = x.fixed_rows::<NY>(0) - x_ref.fixed_rows::<NY>(0);
        let dv = x.fixed_rows::<NY>(NY) - x_ref.fixed_rows::<NY>(NY);
        d.fixed_rows_mut::<N>(0).copy_from(&j.tr_mul(&dy));
        d.fixed_rows_mut::<N>(N).copy_from(&j.tr_mul(&dv));
        d
    }

    fn positions(x: &SVector<f64, NX>) -> SVector<f64, NY> {
        x.fixed_rows::<NY>(0).into_owned()
    }
}

impl<
        M: MultibodyModel<NY, NC, NU>,
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
    > StateSpace<NX, NT> for ConstraintManifold<M, NY, NC, NU, N, NX, NT>
{
    fn retract(
        &self,
        x: &SVector<f64, NX>,
        delta: &SVector<f64, NT>,
    ) -> Result<SVector<f64, NX>, UkfError> {
        let mut y = Self::positions(x);
        let mut yd = x.fixed_rows::<NY>(NY).into_owned();
        let converged = {
            let base = self.factors_at(&y);
            let (qr, j) = (&base.1, &base.2);
            y += j * delta.fixed_rows::<N>(0);
            yd += j * delta.fixed_rows::<N>(N);
            // Chord iterations: Newton's minimum-norm step with the factors
            // of the base point.
            let mut converged = None;
            for _ in 0..CHORD_ITERATIONS {
                let (c, jac) = self.model.constraints_and_jacobian(&y);
                let res = c.amax();
                if res <= self.projection_tol {
                    converged = Some(jac);
                    break;
                }
                if !res.is_finite() {
                    break;
                }
                y += qr.min_norm(&c);
            }
            converged
        };
        if let Some(jac) = converged {
            // What `project_onto_manifold` would do from here: the
            // positions already satisfy its (looser) test, so only the
            // velocities are projected.
            let qr = QrProjection::new(&jac);
            yd = qr.tangent_part(&yd);
            self.remember(&y, &jac, &qr);
        } else {
            project_onto_manifold(&self.model, &mut y, &mut yd, self.projection_tol)?;
        }
        Ok(crate::maggi::join(&y, &yd))
    }

    fn difference(&self, x_ref: &SVector<f64, NX>, x: &SVector<f64, NX>) -> SVector<f64, NT> {
        let j = self.tangent_basis(&Self::positions(x_ref));
        Self::difference_with(&j, x_ref, x)
    }

    fn differences<const S: usize>(
        &self,
        x_ref: &SVector<f64, NX>,
        xs: &[SVector<f64, NX>; S],
    ) -> [SVector<f64, NT>; S] {
        let j = self.tangent_basis(&Self::positions(x_ref));
        std::array::from_fn(|i| Self::difference_with(&j, x_ref, &xs[i]))
    }

    fn transport(
        &self,
        from: &SVector<f64, NX>,
        to: &SVector<f64, NX>,
        p: SMatrix<f64, NT, NT>,
    ) -> SMatrix<f64, NT, NT> {
        let j_from = self.tangent_basis(&Self::positions(from));
        let j_to = self.tangent_basis(&Self::positions(to));
        // The rotation nearest to J_to^T J_from (its polar factor), so
        // the transport neither adds nor removes spread.
        let g = crate::linearise::polar_factor(&j_to.tr_mul(&j_from));
        let mut t = SMatrix::<f64, NT, NT>::zeros();
        t.fixed_view_mut::<N, N>(0, 0).copy_from(&g);
        t.fixed_view_mut::<N, N>(N, N).copy_from(&g);
        t * p * t.transpose()
    }
}
