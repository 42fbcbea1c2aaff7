//! The equations of one step of the inverse model.
//!
//! Unknowns at `t_n`: `w = [y_n, lambda_n, u_n]`. Velocities and
//! accelerations are not unknowns; they follow from `y_n` and the history:
//!
//! 1. `v^ = (alpha_0 y_n + sum_j alpha_j y_{n-j}) / h` (BDF),
//!    `v = v^ + G^T (G G^T)^{-1} (b_v - G v^)`, with `G = [C; H](y_n)`,
//!    `b_v = [0; z_d']`: the BDF velocity projected onto the velocity level
//!    of the geometric constraints (Eq. 7 with `c_t = 0`) and of the servo
//!    constraints (Eq. 10 differentiated once);
//! 2. `a^ = (alpha_0 v + sum_j alpha_j v_{n-j}) / h`,
//!    `a = a^ + G^T (G G^T)^{-1} (b_a - G a^)`, `b_a = [-Cdot v; z_d'' - v^T h_yy v]`
//!    (Eq. 8 and Eq. 10 differentiated twice).
//!
//! The residual is then `[c(y_n); h(y_n) - z_d; M a - q(y_n, v) - C^T lambda - B u]`
//! (Eqs. 2, 10, 1). Only the tangential components of `v` and `a` (the null
//! space of `G`) come from the difference formula; this is the
//! Gear-Gupta-Leimkuhler stabilisation (1985) applied on both levels with
//! the multipliers eliminated, i.e. a minimal extension in projected form.

use nalgebra::{DMatrix, DVector};

use super::output_jets::JetScalar;
use crate::model::{cst, OutputModel};
use crate::reference::OutputJet;

/// The data of one step that do not depend on the unknowns.
#[derive(Clone, Debug)]
pub struct StepData {
    /// Step size (s).
    pub h: f64,
    /// `alpha_0` of the difference formula.
    pub alpha0: f64,
    /// `sum_{j >= 1} alpha_j y_{n-j}`.
    pub y_hist: DVector<f64>,
    /// `sum_{j >= 1} alpha_j v_{n-j}`.
    pub v_hist: DVector<f64>,
    /// The desired output and its derivatives at `t_n`.
    pub jet: OutputJet,
}

/// Velocities and accelerations implied by `y_n`.
#[derive(Clone, Debug)]
pub struct Kinematics<T> {
    pub v: DVector<T>,
    pub a: DVector<T>,
}

fn lift<T: JetScalar>(x: &DVector<f64>) -> DVector<T> {
    x.map(cst::<T>)
}

/// `x^ + G^T (G G^T)^{-1} (b - G x^)`: the point of `{x : G x = b}` closest
/// to `x^`.
fn project<T: JetScalar>(g: &DMatrix<T>, x_hat: DVector<T>, b: &DVector<T>) -> DVector<T> {
    let gram = g * g.transpose();
    let defect = b - g * &x_hat;
    let mu = gram
        .lu()
        .solve(&defect)
        .unwrap_or_else(|| DVector::from_element(defect.len(), cst(f64::NAN)));
    x_hat + g.transpose() * mu
}

/// `G = [C; H]` at `y`.
fn stacked_jacobian<M: OutputModel, T: JetScalar>(model: &M, y: &DVector<T>) -> DMatrix<T> {
    let c = model.constraint_jacobian(y);
    let hj = T::output_jacobian(model, y);
    let (nc, ny) = c.shape();
    let m = hj.nrows();
    let mut g = DMatrix::zeros(nc + m, ny);
    g.view_mut((0, 0), (nc, ny)).copy_from(&c);
    g.view_mut((nc, 0), (m, ny)).copy_from(&hj);
    g
}

/// Velocity and acceleration at `t_n` for positions `y` (steps 1 and 2 above).
pub fn kinematics<M: OutputModel, T: JetScalar>(
    model: &M,
    d: &StepData,
    y: &DVector<T>,
) -> Kinematics<T> {
    let nc = model.n_constraints();
    let m = model.n_outputs();
    let inv_h: T = cst(1.0 / d.h);
    let alpha0: T = cst(d.alpha0);
    let g = stacked_jacobian(model, y);

    let v_hat = (y * alpha0 + lift::<T>(&d.y_hist)) * inv_h;
    let mut b_v = DVector::zeros(nc + m);
    b_v.rows_mut(nc, m).copy_from(&lift::<T>(&d.jet.d[1]));
    let v = project(&g, v_hat, &b_v);

    let a_hat = (&v * alpha0 + lift::<T>(&d.v_hist)) * inv_h;
    let mut b_a = DVector::zeros(nc + m);
    b_a.rows_mut(0, nc).copy_from(&(-model.convective(y, &v)));
    let curv = T::output_curvature(model, y, &v);
    b_a.rows_mut(nc, m)
        .copy_from(&(lift::<T>(&d.jet.d[2]) - curv));
    let a = project(&g, a_hat, &b_a);
    Kinematics { v, a }
}

/// Split `w = [y, lambda, u]`.
pub fn split<M: OutputModel, T: JetScalar>(
    model: &M,
    w: &DVector<T>,
) -> (DVector<T>, DVector<T>, DVector<T>) {
    let (ny, nc, nu) = (model.n_coords(), model.n_constraints(), model.n_inputs());
    (
        w.rows(0, ny).into_owned(),
        w.rows(ny, nc).into_owned(),
        w.rows(ny + nc, nu).into_owned(),
    )
}

/// `[c(y); h(y) - z_d; M a - q(y, v) - C^T lambda - B u]`.
pub fn residual<M: OutputModel, T: JetScalar>(
    model: &M,
    d: &StepData,
    w: &DVector<T>,
) -> DVector<T> {
    let (y, lambda, u) = split(model, w);
    let (ny, nc, m) = (model.n_coords(), model.n_constraints(), model.n_outputs());
    let k = kinematics(model, d, &y);
    let dyn_res = model.mass_matrix(&y) * &k.a
        - model.forces(&y, &k.v)
        - model.constraint_jacobian(&y).transpose() * lambda
        - model.input_matrix(&y) * u;
    let mut r = DVector::zeros(nc + m + ny);
    r.rows_mut(0, nc).copy_from(&model.constraints(&y));
    r.rows_mut(nc, m)
        .copy_from(&(model.outputs(&y) - lift::<T>(&d.jet.d[0])));
    r.rows_mut(nc + m, ny).copy_from(&dyn_res);
    r
}
