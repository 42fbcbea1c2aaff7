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

use nalgebra::{DMatrix, DVector, SMatrix, SVector};

use super::output_jets::JetScalar;
use crate::model::{cst, OutputModel, Scalar};
use crate::reference::OutputJet;

/// A run-time vector as the model's fixed-size one.
fn fixed<T: Scalar, const K: usize>(v: &DVector<T>) -> SVector<T, K> {
    SVector::from_column_slice(v.as_slice())
}

/// A fixed-size matrix as a run-time one.
fn dynamic<T: Scalar, const R: usize, const C: usize>(m: &SMatrix<T, R, C>) -> DMatrix<T> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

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
fn stacked_jacobian<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &DVector<T>,
) -> DMatrix<T>
where
    M: OutputModel<NY, NC, NU>,
    T: JetScalar,
{
    let c = dynamic(&model.constraint_jacobian(&fixed::<T, NY>(y)));
    let hj = T::output_jacobian(model, y);
    let (nc, ny) = c.shape();
    let m = hj.nrows();
    let mut g = DMatrix::zeros(nc + m, ny);
    g.view_mut((0, 0), (nc, ny)).copy_from(&c);
    g.view_mut((nc, 0), (m, ny)).copy_from(&hj);
    g
}

/// Velocity and acceleration at `t_n` for positions `y` (steps 1 and 2 above).
pub fn kinematics<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    d: &StepData,
    y: &DVector<T>,
) -> Kinematics<T>
where
    M: OutputModel<NY, NC, NU>,
    T: JetScalar,
{
    let nc = NC;
    let m = NU;
    let inv_h: T = cst(1.0 / d.h);
    let alpha0: T = cst(d.alpha0);
    let g = stacked_jacobian(model, y);

    let v_hat = (y * alpha0 + lift::<T>(&d.y_hist)) * inv_h;
    let mut b_v = DVector::zeros(nc + m);
    b_v.rows_mut(nc, m).copy_from(&lift::<T>(&d.jet.d[1]));
    let v = project(&g, v_hat, &b_v);

    let a_hat = (&v * alpha0 + lift::<T>(&d.v_hist)) * inv_h;
    let mut b_a = DVector::zeros(nc + m);
    b_a.rows_mut(0, nc)
        .copy_from(&(-model.convective(&fixed::<T, NY>(y), &fixed::<T, NY>(&v))));
    let curv = T::output_curvature(model, y, &v);
    b_a.rows_mut(nc, m)
        .copy_from(&(lift::<T>(&d.jet.d[2]) - curv));
    let a = project(&g, a_hat, &b_a);
    Kinematics { v, a }
}

/// Split `w = [y, lambda, u]`.
pub fn split<T: JetScalar, const NY: usize, const NC: usize, const NU: usize>(
    w: &DVector<T>,
) -> (DVector<T>, DVector<T>, DVector<T>) {
    let (ny, nc, nu) = (NY, NC, NU);
    (
        w.rows(0, ny).into_owned(),
        w.rows(ny, nc).into_owned(),
        w.rows(ny + nc, nu).into_owned(),
    )
}

/// `[c(y); h(y) - z_d; M a - q(y, v) - C^T lambda - B u]`.
pub fn residual<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    d: &StepData,
    w: &DVector<T>,
) -> DVector<T>
where
    M: OutputModel<NY, NC, NU>,
    T: JetScalar,
{
    let (y, lambda, u) = split::<T, NY, NC, NU>(w);
    let (ny, nc, m) = (NY, NC, NU);
    let k = kinematics(model, d, &y);
    let ys = fixed::<T, NY>(&y);
    let dyn_res = model.mass_matrix(&ys) * fixed::<T, NY>(&k.a)
        - model.forces(&ys, &fixed::<T, NY>(&k.v))
        - model.constraint_jacobian(&ys).transpose() * fixed::<T, NC>(&lambda)
        - model.input_matrix(&ys) * fixed::<T, NU>(&u);
    let mut r = DVector::zeros(nc + m + ny);
    r.rows_mut(0, nc).copy_from(&model.constraints(&ys));
    r.rows_mut(nc, m)
        .copy_from(&(model.outputs(&ys) - fixed::<T, NU>(&lift::<T>(&d.jet.d[0]))));
    r.rows_mut(nc + m, ny).copy_from(&dyn_res);
    r
}
