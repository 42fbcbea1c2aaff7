//! Maggi's formulation with a QR decomposition of the constraint Jacobian
//! (paper Eqs. 6-9, after Kim and Vanderploeg 1986) and the reaction forces
//! of Eq. 19.
//!
//! `C^T = Q R = [Q_1 Q_2] [R_1; 0]`; `J = Q_2` spans the tangent space of the
//! constraint manifold, so `J^T C^T lambda = 0` and the multipliers drop out.

use nalgebra::{DMatrix, DVector};

use crate::model::{cst, MultibodyModel, Scalar};

/// The QR split of `C^T` (Eq. 6).
#[derive(Clone, Debug)]
pub struct QrProjection<T: Scalar> {
    /// Orthonormal basis of the column space of `C^T` ((n + n_c) x n_c).
    pub q1: DMatrix<T>,
    /// Upper triangular factor (n_c x n_c).
    pub r1: DMatrix<T>,
    /// `J = Q_2`, orthonormal basis of the tangent space ((n + n_c) x n).
    pub j: DMatrix<T>,
}

impl<T: Scalar> QrProjection<T> {
    /// Householder QR of `C^T`; the full `Q` comes from applying the
    /// reflectors to the identity, since nalgebra returns only the thin factor.
    pub fn new(c: &DMatrix<T>) -> Self {
        let (nc, ny) = c.shape();
        if nc == 0 {
            // An ODE model: the whole space is tangent.
            return Self {
                q1: DMatrix::zeros(ny, 0),
                r1: DMatrix::zeros(0, 0),
                j: DMatrix::identity(ny, ny),
            };
        }
        let qr = c.transpose().qr();
        let mut qt = DMatrix::<T>::identity(ny, ny);
        qr.q_tr_mul(&mut qt);
        let q = qt.transpose();
        let r1 = qr.r();
        Self {
            q1: q.columns(0, nc).into_owned(),
            r1,
            j: q.columns(nc, ny - nc).into_owned(),
        }
    }

    /// `-Q_1 R_1^{-T} v`, the minimum-norm `x` with `C x = -v` (the `beta`,
    /// `gamma` of Eq. 9).
    pub fn min_norm(&self, v: &DVector<T>) -> DVector<T> {
        let w = self
            .r1
            .transpose()
            .solve_lower_triangular(v)
            .unwrap_or_else(|| DVector::from_element(v.len(), cst(f64::NAN)));
        -(&self.q1 * w)
    }

    /// `R_1^{-1} Q_1^T v` (the left inverse of `C^T` used in Eq. 19).
    pub fn reaction(&self, v: &DVector<T>) -> DVector<T> {
        let w = self.q1.transpose() * v;
        self.r1
            .solve_upper_triangular(&w)
            .unwrap_or_else(|| DVector::from_element(w.len(), cst(f64::NAN)))
    }
}

/// Right-hand side of Eq. 9 with its by-products.
#[derive(Clone, Debug)]
pub struct MaggiRhs<T: Scalar> {
    /// `J J^T y' + beta`.
    pub yd: DVector<T>,
    /// `y''`.
    pub ydd: DVector<T>,
    /// Reaction forces `lambda` (Eq. 19), the cable tensions for the robot.
    pub lambda: DVector<T>,
}

/// Evaluate Eq. 9 (and Eq. 19) at `(y, y', u)`.
///
/// `baumgarte` is the rate `alpha` (1/s) of an optional Baumgarte term: with
/// `alpha > 0` the position residual decays like `c' = -alpha c` and the
/// velocity residual like `(C y')' = -alpha C y'`; `alpha = 0` is plain Eq. 9.
pub fn rhs<M: MultibodyModel, T: Scalar>(
    model: &M,
    y: &DVector<T>,
    yd: &DVector<T>,
    u: &DVector<T>,
    baumgarte: f64,
) -> MaggiRhs<T> {
    let c = model.constraint_jacobian(y);
    let qr = QrProjection::new(&c);
    let mut ctt = model.convective(y, yd);
    let mut ct = DVector::<T>::zeros(model.n_constraints());
    if baumgarte > 0.0 {
        let alpha: T = cst(baumgarte);
        ctt += (&c * yd) * alpha;
        ct += model.constraints(y) * alpha;
    }
    let beta = qr.min_norm(&ct);
    let gamma = qr.min_norm(&ctt);
    let m = model.mass_matrix(y);
    let f = model.forces(y, yd) + model.input_matrix(y) * u;
    let jt = qr.j.transpose();
    let jmj = &jt * &m * &qr.j;
    let rhs_t = &jt * (&f - &m * &gamma);
    let acc_t = jmj
        .lu()
        .solve(&rhs_t)
        .unwrap_or_else(|| DVector::from_element(rhs_t.len(), cst(f64::NAN)));
    let ydd = &qr.j * acc_t + gamma;
    let lambda = qr.reaction(&(&m * &ydd - &f));
    let yd_proj = &qr.j * (&jt * yd) + beta;
    MaggiRhs {
        yd: yd_proj,
        ydd,
        lambda,
    }
}

/// Split a first-order state `x = [y, y']`.
pub fn split<T: Scalar>(x: &DVector<T>) -> (DVector<T>, DVector<T>) {
    let n = x.len() / 2;
    (x.rows(0, n).into_owned(), x.rows(n, n).into_owned())
}

/// Join `[y, y']` into a first-order state.
pub fn join<T: Scalar>(y: &DVector<T>, yd: &DVector<T>) -> DVector<T> {
    let mut x = DVector::zeros(y.len() + yd.len());
    x.rows_mut(0, y.len()).copy_from(y);
    x.rows_mut(y.len(), yd.len()).copy_from(yd);
    x
}

/// The first-order ODE `x' = f(x, u)` of Eq. 9 with `x = [y, y']`.
pub fn state_derivative<M: MultibodyModel, T: Scalar>(
    model: &M,
    x: &DVector<T>,
    u: &DVector<T>,
    baumgarte: f64,
) -> DVector<T> {
    let (y, yd) = split(x);
    let r = rhs(model, &y, &yd, u, baumgarte);
    join(&r.yd, &r.ydd)
}

/// Why a projection onto the constraint manifold failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ProjectionError {
    /// Newton's iteration did not bring `|c|` below the tolerance.
    NotConverged { residual: f64 },
}

impl std::fmt::Display for ProjectionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ProjectionError::NotConverged { residual } => write!(
                f,
                "projection onto the constraints did not converge (|c| = {residual:e} m)"
            ),
        }
    }
}

/// Project positions onto `c(y) = 0` (Gauss-Newton with the minimum-norm
/// correction) and velocities onto `C y' = 0`, as done at the end of every
/// integration step to remove drift.
pub fn project_onto_manifold<M: MultibodyModel>(
    model: &M,
    y: &mut DVector<f64>,
    yd: &mut DVector<f64>,
    tol: f64,
) -> Result<(), ProjectionError> {
    let mut res = f64::INFINITY;
    for _ in 0..20 {
        let c = model.constraints(y);
        res = c.amax();
        if !res.is_finite() {
            break;
        }
        // Relative to the coordinates' size: round-off limits |c| to that.
        if res <= tol * (1.0 + y.amax()) {
            let qr = QrProjection::new(&model.constraint_jacobian(y));
            let v = &qr.q1.transpose() * &*yd;
            *yd -= &qr.q1 * v;
            return Ok(());
        }
        let qr = QrProjection::new(&model.constraint_jacobian(y));
        *y += qr.min_norm(&c);
    }
    Err(ProjectionError::NotConverged { residual: res })
}
