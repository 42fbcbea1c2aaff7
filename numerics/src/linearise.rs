//! Linearisation of the Maggi ODE (paper Eq. 9) around a point or along a
//! trajectory, and its restriction to the tangent space of the constraint
//! manifold.
//!
//! The linearised Maggi ODE in the `2(n + n_c)` redundant coordinates has
//! marginal, uncontrollable modes normal to the manifold, so a Riccati
//! solver finds no stabilising solution for it. On the `2n` tangent
//! coordinates `x = T xi`, `T = blockdiag(J, J)`, `J = Q_2` (Eq. 6), the
//! system is `xi' = T^T A T xi + T^T B u`; a gain `K_t` found there acts on
//! the redundant state as `K = K_t T^T`, so the weights stay physical.
//!
//! Sizes: `NY` coordinates, `NC` constraints, `NU` inputs of the model;
//! `N = NY - NC`, `NX = 2 NY`, `NT = 2 N`, `NW = NX + NU` (the arguments of
//! `f(x, u)`), checked at compile time.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use num_dual::{Derivative, Dual64, DualSVec64};

use crate::dual::{jacobian, jacobian_dyn};
use crate::maggi::{self, QrProjection};
use crate::model::MultibodyModel;

/// `x' = A x + B u` (deviations from the linearisation point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearSystem<const NX: usize, const NU: usize> {
    pub a: SMatrix<f64, NX, NX>,
    pub b: SMatrix<f64, NX, NU>,
}

/// Exact `A = df/dx`, `B = df/du` of Eq. 9 at `x = [y, y']`, `u`, by one
/// pass of vector dual numbers through the QR decomposition.
pub fn linearise<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const NX: usize,
    const NW: usize,
>(
    model: &M,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
    baumgarte: f64,
) -> LinearSystem<NX, NU>
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { assert!(NX == 2 * NY && NW == NX + NU, "NX = 2 NY, NW = NX + NU") };
    let mut w = SVector::<f64, NW>::zeros();
    w.fixed_rows_mut::<NX>(0).copy_from(x);
    w.fixed_rows_mut::<NU>(NX).copy_from(u);
    let (_, jac) = jacobian(
        |w| {
            let xd = w.fixed_rows::<NX>(0).into_owned();
            let ud = w.fixed_rows::<NU>(NX).into_owned();
            maggi::state_derivative(model, &xd, &ud, baumgarte)
        },
        &w,
    );
    LinearSystem {
        a: jac.fixed_columns::<NX>(0).into_owned(),
        b: jac.fixed_columns::<NU>(NX).into_owned(),
    }
}

/// Tangent basis `J = Q_2` at `y`.
pub fn tangent_basis<M, const NY: usize, const NC: usize, const NU: usize, const N: usize>(
    model: &M,
    y: &SVector<f64, NY>,
) -> SMatrix<f64, NY, N>
where
    M: MultibodyModel<NY, NC, NU>,
{
    QrProjection::new(&model.constraint_jacobian(y)).j::<N>()
}

/// The orthogonal matrix nearest to the nearly orthogonal `m` (its polar
/// factor), by the Newton-Schulz iteration `X <- X (3 I - X^T X) / 2`,
/// which converges quadratically when the singular values of `m` are near 1.
pub fn polar_factor<const N: usize>(m: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let eye = SMatrix::<f64, N, N>::identity();
    let mut x = *m;
    for _ in 0..20 {
        let defect = x.tr_mul(&x) - eye;
        if defect.amax() < 1e-15 {
            break;
        }
        x = x * (eye * 1.5 - x.tr_mul(&x) * 0.5);
    }
    x
}

/// Rotate the basis `j` of the tangent space so it is as close as possible
/// to `j_ref` (orthogonal Procrustes): QR fixes the null-space basis only up
/// to signs and rotations, and an LTV gain must not jump with it.
pub fn align_basis<const NY: usize, const N: usize>(
    j: &SMatrix<f64, NY, N>,
    j_ref: &SMatrix<f64, NY, N>,
) -> SMatrix<f64, NY, N> {
    j * polar_factor(&j.tr_mul(j_ref))
}

/// `T = blockdiag(J, J)`.
pub fn tangent_map<const NY: usize, const N: usize, const NX: usize, const NT: usize>(
    j: &SMatrix<f64, NY, N>,
) -> SMatrix<f64, NX, NT> {
    const { assert!(NX == 2 * NY && NT == 2 * N, "T is 2 NY x 2 N") };
    let mut t = SMatrix::<f64, NX, NT>::zeros();
    t.fixed_view_mut::<NY, N>(0, 0).copy_from(j);
    t.fixed_view_mut::<NY, N>(NY, N).copy_from(j);
    t
}

/// The linear system in tangent coordinates, `T^T A T`, `T^T B`, with `T`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentSystem<const NX: usize, const NT: usize, const NU: usize> {
    pub sys: LinearSystem<NT, NU>,
    pub t: SMatrix<f64, NX, NT>,
}

/// Restrict `lin` to the tangent space spanned by `j`.
pub fn restrict<
    const NY: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NU: usize,
>(
    lin: &LinearSystem<NX, NU>,
    j: &SMatrix<f64, NY, N>,
) -> TangentSystem<NX, NT, NU> {
    let t = tangent_map::<NY, N, NX, NT>(j);
    TangentSystem {
        sys: LinearSystem {
            a: t.tr_mul(&(lin.a * t)),
            b: t.tr_mul(&lin.b),
        },
        t,
    }
}

/// [`restrict`]`(`[`linearise`]`(x, u), J)` computed directly: `A T` by one
/// pass of dual numbers with the `NT` columns of `T = blockdiag(J, J)` as
/// directions (instead of all `NX + NU` unit vectors), `T^T B` in closed
/// form, since Eq. 9 is affine in `u`: `d y''/du = J (J^T M J)^{-1} J^T B(y)`
/// and `y'` does not depend on `u`. The same derivatives, with fewer
/// operations (so equal up to rounding).
pub fn linearise_tangent<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    u: &SVector<f64, NU>,
    j: &SMatrix<f64, NY, N>,
) -> TangentSystem<NX, NT, NU>
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { assert!(NX == 2 * NY && NT == 2 * N, "T is 2 NY x 2 N") };
    // y + J xi, y' + J eta with the directions [xi, eta].
    let yv = SVector::<DualSVec64<NT>, NY>::from_fn(|i, _| {
        let mut eps = SVector::<f64, NT>::zeros();
        for k in 0..N {
            eps[k] = j[(i, k)];
        }
        DualSVec64::new(y[i], Derivative::some(eps))
    });
    let ydv = SVector::<DualSVec64<NT>, NY>::from_fn(|i, _| {
        let mut eps = SVector::<f64, NT>::zeros();
        for k in 0..N {
            eps[N + k] = j[(i, k)];
        }
        DualSVec64::new(yd[i], Derivative::some(eps))
    });
    let uv = u.map(DualSVec64::<NT>::from_re);
    let r = maggi::rhs(model, &yv, &ydv, &uv, 0.0);
    // A T, rows [y'; y''].
    let mut at = SMatrix::<f64, NX, NT>::zeros();
    for i in 0..NY {
        if let Some(e) = r.yd[i].eps.0.as_ref() {
            at.row_mut(i).copy_from(&e.transpose());
        }
        if let Some(e) = r.ydd[i].eps.0.as_ref() {
            at.row_mut(NY + i).copy_from(&e.transpose());
        }
    }
    let t = tangent_map::<NY, N, NX, NT>(j);
    // d y''/du, column by column, with the factors at y.
    let qr = QrProjection::new(&model.constraint_jacobian(y));
    let diagonal = model.diagonal_mass(y);
    let mm = model.mass_matrix(y);
    let bin = model.input_matrix(y);
    let mut b = SMatrix::<f64, NT, NU>::zeros();
    for k in 0..NU {
        let col = bin.column(k).into_owned();
        let dydd = match &diagonal {
            Some(d) => qr.solve_tangent_diagonal(d, &col),
            None => qr.solve_tangent(&mm, &col),
        };
        b.fixed_view_mut::<N, 1>(N, k).copy_from(&j.tr_mul(&dydd));
    }
    TangentSystem {
        sys: LinearSystem {
            a: t.tr_mul(&at),
            b,
        },
        t,
    }
}

/// The linearised DAE of paper Eq. 5, `E x' = A x + B u`, with
/// `x = [y, y', lambda]` (deviations), `E = blockdiag(I, M, 0)`. Its size
/// `2 NY + NC` is a run-time one: the descriptor design is made once.
#[derive(Clone, Debug, PartialEq)]
pub struct DescriptorSystem {
    pub e: DMatrix<f64>,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
}

/// Linearise Eqs. 1-2 at `(y, y', y'', lambda, u)` by dual numbers:
/// `y' = v`, `M(y) v' = q(y, v) + C(y)^T lambda + B(y) u`, `0 = c(y)`.
pub fn linearise_dae<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    ydd: &SVector<f64, NY>,
    lambda: &SVector<f64, NC>,
    u: &SVector<f64, NU>,
) -> DescriptorSystem
where
    M: MultibodyModel<NY, NC, NU>,
{
    let (ny, nc, nu) = (NY, NC, NU);
    let nx = 2 * ny + nc;
    let mut w = DVector::zeros(nx + nu);
    w.rows_mut(0, ny).copy_from(y);
    w.rows_mut(ny, ny).copy_from(yd);
    w.rows_mut(2 * ny, nc).copy_from(lambda);
    w.rows_mut(nx, nu).copy_from(u);
    let acc = ydd.map(Dual64::from_re);
    // Residual of the dynamics, M v' - q - C^T lambda - B u, and of c.
    let f = |w: &DVector<Dual64>| {
        let yy = SVector::<Dual64, NY>::from_column_slice(w.rows(0, ny).as_slice());
        let vv = SVector::<Dual64, NY>::from_column_slice(w.rows(ny, ny).as_slice());
        let ll = SVector::<Dual64, NC>::from_column_slice(w.rows(2 * ny, nc).as_slice());
        let uu = SVector::<Dual64, NU>::from_column_slice(w.rows(nx, nu).as_slice());
        let dyn_res = model.mass_matrix(&yy) * acc
            - model.forces(&yy, &vv)
            - model.constraint_jacobian(&yy).transpose() * ll
            - model.input_matrix(&yy) * uu;
        let mut r = DVector::zeros(ny + nc);
        r.rows_mut(0, ny).copy_from(&dyn_res);
        r.rows_mut(ny, nc).copy_from(&model.constraints(&yy));
        r
    };
    let (_, jac) = jacobian_dyn(f, &w);
    let mut e = DMatrix::zeros(nx, nx);
    let mut a = DMatrix::zeros(nx, nx);
    let mut b = DMatrix::zeros(nx, nu);
    for i in 0..ny {
        e[(i, i)] = 1.0;
        a[(i, ny + i)] = 1.0;
    }
    e.view_mut((ny, ny), (ny, ny))
        .copy_from(&model.mass_matrix(y));
    // M v' = -(dF/dx) x - (dF/du) u for the dynamics rows; 0 = dc/dy y.
    a.view_mut((ny, 0), (ny, nx))
        .copy_from(&(-jac.view((0, 0), (ny, nx))));
    b.view_mut((ny, 0), (ny, nu))
        .copy_from(&(-jac.view((0, nx), (ny, nu))));
    a.view_mut((2 * ny, 0), (nc, nx))
        .copy_from(&jac.view((ny, 0), (nc, nx)));
    DescriptorSystem { e, a, b }
}
