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

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::error::UkfError;
use super::state_space::StateSpace;
use crate::maggi::{project_onto_manifold, QrProjection};
use crate::model::MultibodyModel;

/// Number of QR factorisations kept.
const CACHE: usize = 4;

/// Chord iterations before the full projection.
const CHORD_ITERATIONS: usize = 12;

/// Recently used positions with their QR factors.
type QrCache = Vec<(DVector<f64>, Arc<QrProjection<f64>>)>;

/// `[y, y']` on the constraint manifold of `model`.
#[derive(Clone, Debug)]
pub struct ConstraintManifold<M> {
    pub model: M,
    /// Target of the position projection, `max |c_i(y)|` (m).
    pub projection_tol: f64,
    /// QR factors at recently used positions, newest last.
    cache: RefCell<QrCache>,
}

impl<M: MultibodyModel> ConstraintManifold<M> {
    /// The manifold of `model`, projecting to `projection_tol`.
    pub fn new(model: M, projection_tol: f64) -> Self {
        Self {
            model,
            projection_tol,
            cache: RefCell::new(Vec::with_capacity(CACHE)),
        }
    }

    /// The QR split of `C(y)^T` (Eq. 6), from the cache when `y` was seen
    /// recently (bit-identical positions give bit-identical factors).
    pub fn qr_at(&self, y: &DVector<f64>) -> Arc<QrProjection<f64>> {
        let mut cache = self.cache.borrow_mut();
        if let Some(i) = cache.iter().position(|(k, _)| k == y) {
            let qr = cache[i].1.clone();
            if i + 1 != cache.len() {
                let hit = cache.remove(i);
                cache.push(hit);
            }
            return qr;
        }
        let qr = Arc::new(QrProjection::new(&self.model.constraint_jacobian(y)));
        if cache.len() == CACHE {
            cache.remove(0);
        }
        cache.push((y.clone(), qr.clone()));
        qr
    }

    /// `J = Q_2` at the positions `y` (Eq. 6).
    pub fn tangent_basis(&self, y: &DVector<f64>) -> DMatrix<f64> {
        self.qr_at(y).j.clone()
    }

    fn n_coords(&self) -> usize {
        self.model.n_coords()
    }

    /// Tangent vector at `x_ref` (basis `j`) towards `x`.
    fn difference_with(
        &self,
        j: &DMatrix<f64>,
        x_ref: &DVector<f64>,
        x: &DVector<f64>,
    ) -> DVector<f64> {
        let ny = self.n_coords();
        let n = j.ncols();
        let mut d = DVector::zeros(2 * n);
        let dy = x.rows(0, ny) - x_ref.rows(0, ny);
        let dv = x.rows(ny, ny) - x_ref.rows(ny, ny);
        d.rows_mut(0, n).gemv_tr(1.0, j, &dy, 0.0);
        d.rows_mut(n, n).gemv_tr(1.0, j, &dv, 0.0);
        d
    }
}

impl<M: MultibodyModel> StateSpace for ConstraintManifold<M> {
    fn point_dim(&self) -> usize {
        2 * self.n_coords()
    }

    fn tangent_dim(&self) -> usize {
        2 * self.model.dof()
    }

    fn retract(&self, x: &DVector<f64>, delta: &DVector<f64>) -> Result<DVector<f64>, UkfError> {
        let ny = self.n_coords();
        let n = self.model.dof();
        let mut y = x.rows(0, ny).into_owned();
        let mut yd = x.rows(ny, ny).into_owned();
        let qr = self.qr_at(&y);
        y.gemv(1.0, &qr.j, &delta.rows(0, n), 1.0);
        yd.gemv(1.0, &qr.j, &delta.rows(n, n), 1.0);
        // Chord iterations: Newton's minimum-norm step with the factors of
        // the base point.
        for _ in 0..CHORD_ITERATIONS {
            let c = self.model.constraints(&y);
            let res = c.amax();
            if res <= self.projection_tol || !res.is_finite() {
                break;
            }
            y += qr.min_norm(&c);
        }
        project_onto_manifold(&self.model, &mut y, &mut yd, self.projection_tol)?;
        let mut out = DVector::zeros(2 * ny);
        out.rows_mut(0, ny).copy_from(&y);
        out.rows_mut(ny, ny).copy_from(&yd);
        Ok(out)
    }

    fn difference(&self, x_ref: &DVector<f64>, x: &DVector<f64>) -> DVector<f64> {
        let j_qr = self.qr_at(&x_ref.rows(0, self.n_coords()).into_owned());
        let j = &j_qr.j;
        self.difference_with(j, x_ref, x)
    }

    fn differences(&self, x_ref: &DVector<f64>, xs: &[DVector<f64>]) -> Vec<DVector<f64>> {
        let j_qr = self.qr_at(&x_ref.rows(0, self.n_coords()).into_owned());
        let j = &j_qr.j;
        xs.iter()
            .map(|x| self.difference_with(j, x_ref, x))
            .collect()
    }

    fn transport(&self, from: &DVector<f64>, to: &DVector<f64>, p: DMatrix<f64>) -> DMatrix<f64> {
        let ny = self.n_coords();
        let n = self.model.dof();
        let j_from_qr = self.qr_at(&from.rows(0, ny).into_owned());
        let j_from = &j_from_qr.j;
        let j_to_qr = self.qr_at(&to.rows(0, ny).into_owned());
        let j_to = &j_to_qr.j;
        // The rotation nearest to J_to^T J_from (its polar factor), so
        // the transport neither adds nor removes spread.
        let svd = (j_to.transpose() * j_from).svd(true, true);
        let g = match (svd.u, svd.v_t) {
            (Some(u), Some(v_t)) => u * v_t,
            _ => return p,
        };
        let mut t = DMatrix::zeros(2 * n, 2 * n);
        t.view_mut((0, 0), (n, n)).copy_from(&g);
        t.view_mut((n, n), (n, n)).copy_from(&g);
        &t * p * t.transpose()
    }
}
