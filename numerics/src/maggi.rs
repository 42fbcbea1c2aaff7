//! Maggi's formulation with a QR decomposition of the constraint Jacobian
//! (paper Eqs. 6-9, after Kim and Vanderploeg 1986) and the reaction forces
//! of Eq. 19, on stack matrices.
//!
//! `C^T = Q R = [Q_1 Q_2] [R_1; 0]`; `J = Q_2` spans the tangent space of the
//! constraint manifold, so `J^T C^T lambda = 0` and the multipliers drop out.
//!
//! The projected mass matrix `J^T M J` of Eq. 9 is the trailing block of
//! `Q^T M Q`. It is formed and factorised in place inside an `NY x NY`
//! matrix, so that no size derived from the model's (`N = NY - NC`)
//! appears in a type here.

use nalgebra::{SMatrix, SVector};
use short_float::Short;

use crate::linalg::cholesky::{factor_fixed, solve_fixed};
use crate::model::{cst, MultibodyModel, Scalar};

/// The QR split of `C^T` (Eq. 6), kept in compact form: the `NC`
/// Householder reflections whose product is `Q`, so that `Q^T v` and `Q v`
/// cost `O(NY NC)` and `Q` itself is formed only on request.
///
/// The algorithm is that of [`crate::linalg::HouseholderQr`], written out
/// for the fixed sizes so that the loops over the tiny `NY x NC` factors
/// unroll, with the norm of each reflection's axis in closed form (equal up
/// to rounding).
#[derive(Clone, Debug)]
pub struct QrProjection<T: Scalar, const NY: usize, const NC: usize> {
    /// The unit axes of the reflections on and below the diagonal, the
    /// strict upper triangle of `R_1` above it.
    f: SMatrix<T, NY, NC>,
    /// The diagonal of `R_1` (non-negative).
    d: SVector<T, NC>,
    /// Reflection `j` is `-H_j` (sign `s_j = -1`).
    neg: [bool; NC],
    /// `Q_1` formed once: Eq. 9, the reaction forces and the projections
    /// multiply by `Q_1` or `Q_1^T` several times per factorisation.
    q1: SMatrix<T, NY, NC>,
}

impl<T: Scalar, const NY: usize, const NC: usize> QrProjection<T, NY, NC> {
    /// Householder QR of `C^T`.
    #[inline]
    pub fn new(c: &SMatrix<T, NC, NY>) -> Self {
        let mut f = c.transpose();
        let mut d = SVector::<T, NC>::zeros();
        let mut neg = [false; NC];
        let two = T::one() + T::one();
        for j in 0..NC {
            let mut norm2 = T::zero();
            for i in j..NY {
                norm2 += f[(i, j)] * f[(i, j)];
            }
            let norm = norm2.sqrt();
            if norm == T::zero() {
                // Nothing to eliminate: identity (zero axis), zero pivot.
                continue;
            }
            let negative = f[(j, j)] < T::zero();
            let sigma = if negative { -T::one() } else { T::one() };
            // H x = -sigma ||x|| e_1; with s = -sigma the pivot is ||x|| >= 0.
            // The axis x + sigma ||x|| e_1 has the squared norm
            // 2 ||x|| (||x|| + |x_1|).
            let an2 = two * norm * (norm + f[(j, j)].abs());
            f[(j, j)] += sigma * norm;
            let inv = T::one() / an2.sqrt();
            for i in j..NY {
                f[(i, j)] *= inv;
            }
            d[j] = norm;
            neg[j] = !negative;
            for k in j + 1..NC {
                let mut dot = T::zero();
                for i in j..NY {
                    dot += f[(i, j)] * f[(i, k)];
                }
                let fk = two * dot;
                // -(x - fk f) is computed as fk f - x: the same rounding.
                if neg[j] {
                    for i in j..NY {
                        f[(i, k)] = fk * f[(i, j)] - f[(i, k)];
                    }
                } else {
                    for i in j..NY {
                        let y = f[(i, k)] + -fk * f[(i, j)];
                        f[(i, k)] = y;
                    }
                }
            }
        }
        let mut qr = Self {
            f,
            d,
            neg,
            q1: SMatrix::zeros(),
        };
        for i in 0..NC {
            // Q e_i: the reflections after the i-th leave e_i alone (they
            // act on rows i + 1.. only, where e_i is zero); the i-th one
            // gives e_i - 2 f_ii f_i on rows i.. (times its sign).
            let mut e = SVector::<T, NY>::zeros();
            let c = -(two * qr.f[(i, i)]);
            for r in i..NY {
                e[r] = c * qr.f[(r, i)];
            }
            e[i] += T::one();
            if qr.neg[i] {
                for r in i..NY {
                    e[r] = -e[r];
                }
            }
            for j in (0..i).rev() {
                qr.reflect(j, &mut e);
            }
            qr.q1.set_column(i, &e);
        }
        qr
    }

    /// `v <- s_j H_j v`.
    #[inline(always)]
    fn reflect(&self, j: usize, v: &mut SVector<T, NY>) {
        let two = T::one() + T::one();
        let mut dot = T::zero();
        for i in j..NY {
            dot += self.f[(i, j)] * v[i];
        }
        let fk = two * dot;
        // -(v - fk f) is computed as fk f - v: the same rounding.
        if self.neg[j] {
            for i in j..NY {
                v[i] = fk * self.f[(i, j)] - v[i];
            }
        } else {
            for i in j..NY {
                v[i] -= fk * self.f[(i, j)];
            }
        }
    }

    /// `v <- Q^T v`.
    #[inline]
    pub fn qt_mul(&self, v: &mut SVector<T, NY>) {
        for j in 0..NC {
            self.reflect(j, v);
        }
    }

    /// `v <- Q v`.
    #[inline]
    pub fn q_mul(&self, v: &mut SVector<T, NY>) {
        for j in (0..NC).rev() {
            self.reflect(j, v);
        }
    }

    /// The full orthogonal factor `Q = [Q_1 Q_2]`: `Q_1` (first `NC`
    /// columns) spans the constraint directions, `J = Q_2` the tangent space.
    pub fn q(&self) -> SMatrix<T, NY, NY> {
        let mut q = SMatrix::<T, NY, NY>::zeros();
        for i in 0..NY {
            let mut e = SVector::<T, NY>::zeros();
            e[i] = T::one();
            self.q_mul(&mut e);
            q.set_column(i, &e);
        }
        q
    }

    /// `Q_1`, an orthonormal basis of the constraint directions.
    pub fn q1(&self) -> SMatrix<T, NY, NC> {
        self.q1
    }

    /// `J = Q_2`, an orthonormal basis of the tangent space (`N = NY - NC`).
    pub fn j<const N: usize>(&self) -> SMatrix<T, NY, N> {
        const { assert!(N + NC == NY, "J has NY - NC columns") };
        let mut j = SMatrix::<T, NY, N>::zeros();
        for i in 0..N {
            let mut e = SVector::<T, NY>::zeros();
            e[NC + i] = T::one();
            self.q_mul(&mut e);
            j.set_column(i, &e);
        }
        j
    }

    /// `R_1` (upper triangular).
    pub fn r1(&self) -> SMatrix<T, NC, NC> {
        SMatrix::<T, NC, NC>::from_fn(|i, j| match i.cmp(&j) {
            std::cmp::Ordering::Less => self.f[(i, j)],
            std::cmp::Ordering::Equal => self.d[i],
            std::cmp::Ordering::Greater => T::zero(),
        })
    }

    /// Whether `R_1` has a zero on its diagonal (`C` has lost rank).
    #[inline]
    fn singular(&self) -> bool {
        self.d.iter().any(|&d| d == T::zero())
    }

    /// `Q [w; 0] = Q_1 w`.
    #[inline(always)]
    fn q1_mul(&self, w: &SVector<T, NC>) -> SVector<T, NY> {
        let mut x = SVector::<T, NY>::zeros();
        for k in 0..NC {
            for i in 0..NY {
                x[i] += self.q1[(i, k)] * w[k];
            }
        }
        x
    }

    /// `Q_1^T v`.
    #[inline(always)]
    fn q1t_mul(&self, v: &SVector<T, NY>) -> SVector<T, NC> {
        let mut w = SVector::<T, NC>::zeros();
        for k in 0..NC {
            let mut s = T::zero();
            for i in 0..NY {
                s += self.q1[(i, k)] * v[i];
            }
            w[k] = s;
        }
        w
    }

    /// `-Q_1 R_1^{-T} v`, the minimum-norm `x` with `C x = -v` (the `beta`,
    /// `gamma` of Eq. 9); NaN when `C` has lost rank.
    #[inline]
    pub fn min_norm(&self, v: &SVector<T, NC>) -> SVector<T, NY> {
        if self.singular() {
            return SVector::from_element(cst(f64::NAN));
        }
        let mut w = *v;
        for j in 0..NC {
            let mut x = w[j];
            for k in 0..j {
                x -= self.f[(k, j)] * w[k];
            }
            w[j] = x / self.d[j];
        }
        -self.q1_mul(&w)
    }

    /// `R_1^{-1} Q_1^T v` (the left inverse of `C^T` used in Eq. 19).
    #[inline]
    pub fn reaction(&self, v: &SVector<T, NY>) -> SVector<T, NC> {
        if self.singular() {
            return SVector::from_element(cst(f64::NAN));
        }
        let mut w = self.q1t_mul(v);
        for j in (0..NC).rev() {
            let mut x = w[j];
            for k in j + 1..NC {
                x -= self.f[(j, k)] * w[k];
            }
            w[j] = x / self.d[j];
        }
        w
    }

    /// `J J^T v = v - Q_1 Q_1^T v`, the tangent part of `v`.
    #[inline]
    pub fn tangent_part(&self, v: &SVector<T, NY>) -> SVector<T, NY> {
        v - self.q1_mul(&self.q1t_mul(v))
    }

    /// The lower triangle of the trailing block `J^T K J` of `Q^T K Q`
    /// (rows and columns `NC..`) in `k`, for the symmetric `k` of which
    /// only the lower triangle is read; the other entries are left in an
    /// unspecified state.
    ///
    /// Each reflection is applied from both sides at once as the symmetric
    /// rank-2 update `H K H = K - v w^T - w v^T`, `w = 2 (p - (v^T p) v)`,
    /// `p = K v` (the signs `s_j` cancel), on the rows and columns it acts
    /// on; what later reflections no longer touch is not updated.
    #[inline]
    fn congruence_trailing(&self, k: &mut SMatrix<T, NY, NY>) {
        let two = T::one() + T::one();
        for j in 0..NC {
            // p = K v over the block j.., from the lower triangle.
            let mut w = SVector::<T, NY>::zeros();
            for i in j..NY {
                let mut s = T::zero();
                for l in j..NY {
                    let (r, c) = if i >= l { (i, l) } else { (l, i) };
                    s += k[(r, c)] * self.f[(l, j)];
                }
                w[i] = s;
            }
            let mut kappa = T::zero();
            for i in j..NY {
                kappa += self.f[(i, j)] * w[i];
            }
            for i in j..NY {
                w[i] = two * (w[i] - kappa * self.f[(i, j)]);
            }
            // Rows and columns j + 1.. (lower triangle) are all later
            // reflections and the trailing block depend on.
            for c in j + 1..NY {
                let (vc, wc) = (self.f[(c, j)], w[c]);
                for r in c..NY {
                    k[(r, c)] -= self.f[(r, j)] * wc + w[r] * vc;
                }
            }
        }
    }

    /// The solution `a` of `J^T K J a = J^T r` as `J a`, for a symmetric
    /// positive definite `K` (Eq. 9 with `K = M`); NaN if `J^T K J` is not
    /// positive definite.
    ///
    /// Only the trailing `N x N` block `J^T K J` of `Q^T K Q` is formed
    /// (by the reflections from both sides) and factorised by Cholesky, in
    /// place in a copy of `K`.
    #[inline]
    pub fn solve_tangent(&self, k: &SMatrix<T, NY, NY>, r: &SVector<T, NY>) -> SVector<T, NY> {
        let mut z = *k;
        self.congruence_trailing(&mut z);
        if !factor_fixed(&mut z, NC) {
            return SVector::from_element(cst(f64::NAN));
        }
        let mut w = *r;
        self.qt_mul(&mut w);
        solve_fixed(&z, NC, &mut w);
        for wi in w.iter_mut().take(NC) {
            *wi = T::zero();
        }
        self.q_mul(&mut w);
        w
    }
}

impl<T: Scalar, const NY: usize, const NC: usize> QrProjection<T, NY, NC> {
    /// [`QrProjection::solve_tangent`] for the diagonal `K = diag(k)`,
    /// through the complement of the projected matrix: with `W = K^{-1}`,
    ///
    /// `J (J^T K J)^{-1} J^T = W - W Q_1 (Q_1^T W Q_1)^{-1} Q_1^T W`
    ///
    /// (both sides map `K J` to `J` and `K W Q_1` to 0, and `[J, W Q_1]`
    /// spans the space), so that the factorisation is of the `NC x NC`
    /// matrix `Q_1^T W Q_1` (by `L D L^T`) instead of the `N x N` `J^T K J`;
    /// equal up to rounding. NaN if an entry of `k` or a pivot is not
    /// positive.
    #[inline]
    pub fn solve_tangent_diagonal(&self, k: &SVector<T, NY>, r: &SVector<T, NY>) -> SVector<T, NY> {
        let nan = || SVector::from_element(cst(f64::NAN));
        let mut w = SVector::<T, NY>::zeros();
        for i in 0..NY {
            // `!(k > 0)` also refuses NaN (comparisons only: the generic
            // `is_finite` costs more than the rest of a row).
            if !(k[i] > T::zero()) {
                return nan();
            }
            w[i] = T::one() / k[i];
        }
        // S = Q_1^T W Q_1 (lower triangle), factorised in place as L D L^T
        // (L unit lower triangular below the diagonal, D on it).
        let mut s = SMatrix::<T, NC, NC>::zeros();
        for b in 0..NC {
            for a in b..NC {
                let mut x = T::zero();
                for i in 0..NY {
                    x += self.q1[(i, a)] * (w[i] * self.q1[(i, b)]);
                }
                s[(a, b)] = x;
            }
        }
        let mut inv_d = SVector::<T, NC>::zeros();
        for j in 0..NC {
            let d = s[(j, j)];
            if !(d > T::zero()) {
                return nan();
            }
            let id = T::one() / d;
            inv_d[j] = id;
            for c in j + 1..NC {
                // Column j of L times d_j is still in s: update the rest first.
                let lcj = s[(c, j)] * id;
                for i in c..NC {
                    let sij = s[(i, j)];
                    s[(i, c)] -= sij * lcj;
                }
            }
            for i in j + 1..NC {
                s[(i, j)] *= id;
            }
        }
        // z = S^{-1} Q_1^T W r, then W (r - Q_1 z).
        let mut z = self.q1t_mul(&w.component_mul(r));
        for j in 0..NC {
            let x = z[j];
            for i in j + 1..NC {
                z[i] -= s[(i, j)] * x;
            }
        }
        for j in (0..NC).rev() {
            let mut x = z[j] * inv_d[j];
            for i in j + 1..NC {
                x -= s[(i, j)] * z[i];
            }
            z[j] = x;
        }
        (r - self.q1_mul(&z)).component_mul(&w)
    }
}

/// Right-hand side of Eq. 9 with its by-products.
#[derive(Clone, Copy, Debug)]
pub struct MaggiRhs<T: Scalar, const NY: usize, const NC: usize> {
    /// `J J^T y' + beta`.
    pub yd: SVector<T, NY>,
    /// `y''`.
    pub ydd: SVector<T, NY>,
    /// Reaction forces `lambda` (Eq. 19), the cable tensions for the robot.
    pub lambda: SVector<T, NC>,
}

/// Evaluate Eq. 9 (and Eq. 19) at `(y, y', u)`.
///
/// `baumgarte` is the rate `alpha` (1/s) of an optional Baumgarte term: with
/// `alpha > 0` the position residual decays like `c' = -alpha c` and the
/// velocity residual like `(C y')' = -alpha C y'`; `alpha = 0` is plain Eq. 9.
pub fn rhs<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<T, NY>,
    yd: &SVector<T, NY>,
    u: &SVector<T, NU>,
    baumgarte: f64,
) -> MaggiRhs<T, NY, NC>
where
    M: MultibodyModel<NY, NC, NU>,
    T: Scalar,
{
    let (c, ctt) = model.kinematics(y, yd);
    let qr = QrProjection::new(&c);
    rhs_with(model, y, yd, u, baumgarte, &c, &qr, ctt)
}

/// [`rhs`] with `C(y)` and its QR split already at hand (`ctt` the
/// convective term at `(y, y')`).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn rhs_with<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<T, NY>,
    yd: &SVector<T, NY>,
    u: &SVector<T, NU>,
    baumgarte: f64,
    c: &SMatrix<T, NC, NY>,
    qr: &QrProjection<T, NY, NC>,
    ctt: SVector<T, NC>,
) -> MaggiRhs<T, NY, NC>
where
    M: MultibodyModel<NY, NC, NU>,
    T: Scalar,
{
    eq9(model, y, yd, u, baumgarte, c, qr, ctt, true)
}

/// Eq. 9, and Eq. 19 when `reaction` is set (`lambda` is zero otherwise).
/// A diagonal mass matrix takes [`QrProjection::solve_tangent_diagonal`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn eq9<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<T, NY>,
    yd: &SVector<T, NY>,
    u: &SVector<T, NU>,
    baumgarte: f64,
    c: &SMatrix<T, NC, NY>,
    qr: &QrProjection<T, NY, NC>,
    mut ctt: SVector<T, NC>,
    reaction: bool,
) -> MaggiRhs<T, NY, NC>
where
    M: MultibodyModel<NY, NC, NU>,
    T: Scalar,
{
    let mut ct = SVector::<T, NC>::zeros();
    if baumgarte > 0.0 {
        let alpha: T = cst(baumgarte);
        ctt += (c * yd) * alpha;
        ct += model.constraints(y) * alpha;
    }
    let gamma = qr.min_norm(&ctt);
    let f = model.forces(y, yd) + model.input_matrix(y) * u;
    let (ydd, lambda) = match model.diagonal_mass(y) {
        Some(d) => {
            let ydd = qr.solve_tangent_diagonal(&d, &(f - d.component_mul(&gamma))) + gamma;
            let lambda = if reaction {
                qr.reaction(&(d.component_mul(&ydd) - f))
            } else {
                SVector::zeros()
            };
            (ydd, lambda)
        }
        None => {
            let m = model.mass_matrix(y);
            let ydd = qr.solve_tangent(&m, &(f - m * gamma)) + gamma;
            let lambda = if reaction {
                qr.reaction(&(m * ydd - f))
            } else {
                SVector::zeros()
            };
            (ydd, lambda)
        }
    };
    // Without the Baumgarte term `beta = -Q_1 R_1^{-T} 0` is zero.
    let mut ydp = qr.tangent_part(yd);
    if baumgarte > 0.0 {
        ydp += qr.min_norm(&ct);
    }
    MaggiRhs {
        yd: ydp,
        ydd,
        lambda,
    }
}

/// Split a first-order state `x = [y, y']` (`NX = 2 NY`).
pub fn split<T: Scalar, const NY: usize, const NX: usize>(
    x: &SVector<T, NX>,
) -> (SVector<T, NY>, SVector<T, NY>) {
    const { assert!(NX == 2 * NY, "x = [y, y'] has 2 NY entries") };
    (
        x.fixed_rows::<NY>(0).into_owned(),
        x.fixed_rows::<NY>(NY).into_owned(),
    )
}

/// Join `[y, y']` into a first-order state (`NX = 2 NY`).
pub fn join<T: Scalar, const NY: usize, const NX: usize>(
    y: &SVector<T, NY>,
    yd: &SVector<T, NY>,
) -> SVector<T, NX> {
    const { assert!(NX == 2 * NY, "x = [y, y'] has 2 NY entries") };
    let mut x = SVector::<T, NX>::zeros();
    x.fixed_rows_mut::<NY>(0).copy_from(y);
    x.fixed_rows_mut::<NY>(NY).copy_from(yd);
    x
}

/// The first-order ODE `x' = f(x, u)` of Eq. 9 with `x = [y, y']`.
pub fn state_derivative<M, T, const NY: usize, const NC: usize, const NU: usize, const NX: usize>(
    model: &M,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
    baumgarte: f64,
) -> SVector<T, NX>
where
    M: MultibodyModel<NY, NC, NU>,
    T: Scalar,
{
    let (y, yd) = split::<T, NY, NX>(x);
    let (c, ctt) = model.kinematics(&y, &yd);
    let qr = QrProjection::new(&c);
    state_derivative_with(model, &y, &yd, u, baumgarte, &c, &qr, ctt)
}

/// [`state_derivative`] at `(y, y')` with `C(y)`, its QR split and the
/// convective term already at hand (the reaction forces are not formed).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn state_derivative_with<
    M,
    T,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const NX: usize,
>(
    model: &M,
    y: &SVector<T, NY>,
    yd: &SVector<T, NY>,
    u: &SVector<T, NU>,
    baumgarte: f64,
    c: &SMatrix<T, NC, NY>,
    qr: &QrProjection<T, NY, NC>,
    ctt: SVector<T, NC>,
) -> SVector<T, NX>
where
    M: MultibodyModel<NY, NC, NU>,
    T: Scalar,
{
    let r = eq9(model, y, yd, u, baumgarte, c, qr, ctt, false);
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
                "projection onto the constraints did not converge (|c| = {} m)",
                Short(*residual)
            ),
        }
    }
}

/// Project positions onto `c(y) = 0` (Gauss-Newton with the minimum-norm
/// correction) and velocities onto `C y' = 0`, as done at the end of every
/// integration step to remove drift.
pub fn project_onto_manifold<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &mut SVector<f64, NY>,
    yd: &mut SVector<f64, NY>,
    tol: f64,
) -> Result<(), ProjectionError>
where
    M: MultibodyModel<NY, NC, NU>,
{
    project_onto_manifold_with(model, y, yd, tol, |_, _| {})
}

/// [`project_onto_manifold`], handing the projected positions and the QR
/// split of `C(y)^T` there (the factors the velocities were projected with)
/// to `at_end`, for a caller that needs `J` there (Eq. 6).
pub fn project_onto_manifold_with<M, F, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &mut SVector<f64, NY>,
    yd: &mut SVector<f64, NY>,
    tol: f64,
    at_end: F,
) -> Result<(), ProjectionError>
where
    M: MultibodyModel<NY, NC, NU>,
    F: FnOnce(&SVector<f64, NY>, &QrProjection<f64, NY, NC>),
{
    let mut res = f64::INFINITY;
    for _ in 0..20 {
        let (c, jac) = model.constraints_and_jacobian(y);
        res = c.amax();
        if !res.is_finite() {
            break;
        }
        let qr = QrProjection::new(&jac);
        // Relative to the coordinates' size: round-off limits |c| to that.
        if res <= tol * (1.0 + y.amax()) {
            *yd = qr.tangent_part(yd);
            at_end(y, &qr);
            return Ok(());
        }
        *y += qr.min_norm(&c);
    }
    Err(ProjectionError::NotConverged { residual: res })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point mass on a rod of length 2 about the origin, y = [x, z].
    struct Rod;

    impl MultibodyModel<2, 1, 1> for Rod {
        fn mass_matrix<T: Scalar>(&self, _y: &SVector<T, 2>) -> SMatrix<T, 2, 2> {
            SMatrix::identity() * cst::<T>(3.0)
        }
        fn forces<T: Scalar>(&self, _y: &SVector<T, 2>, _yd: &SVector<T, 2>) -> SVector<T, 2> {
            SVector::<T, 2>::new(T::zero(), cst(3.0 * 9.81))
        }
        fn input_matrix<T: Scalar>(&self, _y: &SVector<T, 2>) -> SMatrix<T, 2, 1> {
            SMatrix::<T, 2, 1>::new(T::one(), T::zero())
        }
        fn constraints<T: Scalar>(&self, y: &SVector<T, 2>) -> SVector<T, 1> {
            SVector::<T, 1>::new((y[0] * y[0] + y[1] * y[1] - cst(4.0)) * cst(0.5))
        }
        fn constraint_jacobian<T: Scalar>(&self, y: &SVector<T, 2>) -> SMatrix<T, 1, 2> {
            SMatrix::<T, 1, 2>::new(y[0], y[1])
        }
        fn convective<T: Scalar>(&self, _y: &SVector<T, 2>, yd: &SVector<T, 2>) -> SVector<T, 1> {
            SVector::<T, 1>::new(yd[0] * yd[0] + yd[1] * yd[1])
        }
    }

    #[test]
    fn pendulum_acceleration_and_rod_force_in_closed_form() {
        // At angle phi from the vertical with rate w: tangential
        // acceleration -g sin(phi), centripetal w^2 l, rod force
        // m (g cos(phi) + w^2 l) along the rod (lambda = -that / l with
        // c = (x^2 + z^2 - l^2) / 2).
        let (l, phi, w, m, g) = (2.0_f64, 0.3_f64, 0.7_f64, 3.0, 9.81);
        let y = SVector::<f64, 2>::new(l * phi.sin(), l * phi.cos());
        let yd = SVector::<f64, 2>::new(l * w * phi.cos(), -l * w * phi.sin());
        let r = rhs(&Rod, &y, &yd, &SVector::<f64, 1>::zeros(), 0.0);
        let tangent = SVector::<f64, 2>::new(phi.cos(), -phi.sin());
        let radial = y / l;
        assert!((r.ydd.dot(&tangent) + g * phi.sin()).abs() < 1e-12);
        assert!((r.ydd.dot(&radial) + w * w * l).abs() < 1e-12);
        let tension = m * (g * phi.cos() + w * w * l);
        assert!((r.lambda[0] + tension / l).abs() < 1e-10, "{}", r.lambda[0]);
        // On the manifold the velocity is unchanged by the projection.
        assert!((r.yd - yd).amax() < 1e-14);
        let j = QrProjection::new(&Rod.constraint_jacobian(&y)).j::<1>();
        assert!((j.column(0).dot(&radial)).abs() < 1e-14);
    }

    /// A 5 x 2 constraint Jacobian with distinct masses (ratio 400, as the
    /// cable robot's winch and platform inertia).
    fn sample_system() -> (SMatrix<f64, 2, 5>, SVector<f64, 5>, SVector<f64, 5>) {
        let c = SMatrix::<f64, 2, 5>::new(
            0.6, 1.0, 0.0, -0.6, 0.31, //
            -0.8, 0.0, 1.0, 0.8, -0.27,
        );
        let k = SVector::<f64, 5>::new(1000.0, 1000.0, 18.9, 18.9, 2.5);
        let r = SVector::<f64, 5>::new(0.3, -185.4, 12.0, 7.5, -0.9);
        (c, k, r)
    }

    #[test]
    fn complement_solve_equals_the_projected_cholesky_solve() {
        let (c, k, r) = sample_system();
        let qr = QrProjection::new(&c);
        let direct = qr.solve_tangent(&SMatrix::from_diagonal(&k), &r);
        let complement = qr.solve_tangent_diagonal(&k, &r);
        assert!(
            (direct - complement).amax() <= 1e-14 * direct.amax(),
            "{direct} against {complement}"
        );
        // Tangent (C x = 0) and the projected equation J^T K x = J^T r.
        assert!((c * complement).amax() < 1e-13 * complement.amax());
        let j = qr.j::<3>();
        let defect = j.tr_mul(&(k.component_mul(&complement) - r));
        assert!(defect.amax() < 1e-12 * r.amax(), "{defect}");
        // A mass that is not positive gives NaN, as J^T K J not positive definite does.
        let mut bad = k;
        bad[2] = 0.0;
        assert!(qr
            .solve_tangent_diagonal(&bad, &r)
            .iter()
            .all(|v| v.is_nan()));
        bad[2] = f64::NAN;
        assert!(qr
            .solve_tangent_diagonal(&bad, &r)
            .iter()
            .all(|v| v.is_nan()));
    }

    #[test]
    fn explicit_q1_is_the_leading_block_of_q() {
        let (c, ..) = sample_system();
        let qr = QrProjection::new(&c);
        assert_eq!(qr.q1(), qr.q().fixed_columns::<2>(0).into_owned());
        let v = SVector::<f64, 5>::new(0.1, -0.2, 0.3, 0.7, -1.1);
        // Q_1 Q_1^T v by the explicit factor against Q^T, Q by reflections.
        let mut w = v;
        qr.qt_mul(&mut w);
        let mut lead = SVector::<f64, 5>::zeros();
        lead.fixed_rows_mut::<2>(0).copy_from(&w.fixed_rows::<2>(0));
        qr.q_mul(&mut lead);
        assert!((qr.tangent_part(&v) - (v - lead)).amax() < 1e-15);
    }

    #[test]
    fn projection_returns_to_the_constraints() {
        let mut y = SVector::<f64, 2>::new(1.3, 1.7);
        let mut yd = SVector::<f64, 2>::new(0.4, -0.2);
        project_onto_manifold(&Rod, &mut y, &mut yd, 1e-13).unwrap();
        assert!((y.norm() - 2.0).abs() < 1e-12);
        assert!(y.dot(&yd).abs() < 1e-14);
    }
}
