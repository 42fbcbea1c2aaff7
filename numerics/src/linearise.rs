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

use nalgebra::{DMatrix, DVector};
use num_dual::Dual64;

use crate::dual::jacobian;
use crate::maggi::{self, QrProjection};
use crate::model::MultibodyModel;

/// `x' = A x + B u` (deviations from the linearisation point).
#[derive(Clone, Debug, PartialEq)]
pub struct LinearSystem {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
}

/// Exact `A = df/dx`, `B = df/du` of Eq. 9 at `x = [y, y']`, `u`, by dual
/// numbers through the QR decomposition.
pub fn linearise<M: MultibodyModel>(
    model: &M,
    x: &DVector<f64>,
    u: &DVector<f64>,
    baumgarte: f64,
) -> LinearSystem {
    let nx = x.len();
    let nu = u.len();
    let mut w = DVector::zeros(nx + nu);
    w.rows_mut(0, nx).copy_from(x);
    w.rows_mut(nx, nu).copy_from(u);
    let f = |w: &DVector<Dual64>| {
        let xd = w.rows(0, nx).into_owned();
        let ud = w.rows(nx, nu).into_owned();
        maggi::state_derivative(model, &xd, &ud, baumgarte)
    };
    let (_, jac) = jacobian(f, &w);
    LinearSystem {
        a: jac.columns(0, nx).into_owned(),
        b: jac.columns(nx, nu).into_owned(),
    }
}

/// Tangent basis `J = Q_2` at `y`.
pub fn tangent_basis<M: MultibodyModel>(model: &M, y: &DVector<f64>) -> DMatrix<f64> {
    QrProjection::new(&model.constraint_jacobian(y)).j
}

/// Rotate the basis `j` of the tangent space so it is as close as possible
/// to `j_ref` (orthogonal Procrustes): QR fixes the null-space basis only up
/// to signs and rotations, and an LTV gain must not jump with it.
pub fn align_basis(j: &DMatrix<f64>, j_ref: &DMatrix<f64>) -> DMatrix<f64> {
    let m = j.transpose() * j_ref;
    let svd = m.svd(true, true);
    match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => j * (u * v_t),
        _ => j.clone(),
    }
}

/// `T = blockdiag(J, J)`.
pub fn tangent_map(j: &DMatrix<f64>) -> DMatrix<f64> {
    let (ny, n) = j.shape();
    let mut t = DMatrix::zeros(2 * ny, 2 * n);
    t.view_mut((0, 0), (ny, n)).copy_from(j);
    t.view_mut((ny, n), (ny, n)).copy_from(j);
    t
}

/// The linear system in tangent coordinates, `T^T A T`, `T^T B`, with `T`.
#[derive(Clone, Debug, PartialEq)]
pub struct TangentSystem {
    pub sys: LinearSystem,
    pub t: DMatrix<f64>,
}

/// Restrict `lin` to the tangent space spanned by `j`.
pub fn restrict(lin: &LinearSystem, j: &DMatrix<f64>) -> TangentSystem {
    let t = tangent_map(j);
    let tt = t.transpose();
    TangentSystem {
        sys: LinearSystem {
            a: &tt * &lin.a * &t,
            b: &tt * &lin.b,
        },
        t,
    }
}

/// The linearised DAE of paper Eq. 5, `E x' = A x + B u`, with
/// `x = [y, y', lambda]` (deviations), `E = blockdiag(I, M, 0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct DescriptorSystem {
    pub e: DMatrix<f64>,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
}

/// Linearise Eqs. 1-2 at `(y, y', y'', lambda, u)` by dual numbers:
/// `y' = v`, `M(y) v' = q(y, v) + C(y)^T lambda + B(y) u`, `0 = c(y)`.
pub fn linearise_dae<M: MultibodyModel>(
    model: &M,
    y: &DVector<f64>,
    yd: &DVector<f64>,
    ydd: &DVector<f64>,
    lambda: &DVector<f64>,
    u: &DVector<f64>,
) -> DescriptorSystem {
    let (ny, nc, nu) = (model.n_coords(), model.n_constraints(), model.n_inputs());
    let nx = 2 * ny + nc;
    let mut w = DVector::zeros(nx + nu);
    w.rows_mut(0, ny).copy_from(y);
    w.rows_mut(ny, ny).copy_from(yd);
    w.rows_mut(2 * ny, nc).copy_from(lambda);
    w.rows_mut(nx, nu).copy_from(u);
    let acc = ydd.map(Dual64::from_re);
    // Residual of the dynamics, M v' - q - C^T lambda - B u, and of c.
    let f = |w: &DVector<Dual64>| {
        let yy = w.rows(0, ny).into_owned();
        let vv = w.rows(ny, ny).into_owned();
        let ll = w.rows(2 * ny, nc).into_owned();
        let uu = w.rows(nx, nu).into_owned();
        let dyn_res = model.mass_matrix(&yy) * &acc
            - model.forces(&yy, &vv)
            - model.constraint_jacobian(&yy).transpose() * ll
            - model.input_matrix(&yy) * uu;
        let mut r = DVector::zeros(ny + nc);
        r.rows_mut(0, ny).copy_from(&dyn_res);
        r.rows_mut(ny, nc).copy_from(&model.constraints(&yy));
        r
    };
    let (_, jac) = jacobian(f, &w);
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
