//! Static equilibrium for a prescribed output: the reference point of the
//! LTI controllers and the result of the inverse model for a constant
//! reference. Unknowns `y, lambda, u`; equations `c(y) = 0`,
//! `q(y, 0) + C^T lambda + B u = 0` (Eq. 1 at rest), `h(y) = z_d` (Eq. 10).
//! The input found cancels the drives' droop under the static load.

use nalgebra::{DMatrix, DVector, SVector};
use num_dual::Dual64;

use crate::dual::jacobian_dyn;
use crate::model::{OutputModel, Scalar};

/// A static equilibrium of the model.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Equilibrium<const NY: usize, const NC: usize, const NU: usize> {
    pub y: SVector<f64, NY>,
    pub lambda: SVector<f64, NC>,
    pub u: SVector<f64, NU>,
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq)]
pub enum EquilibriumError {
    /// Newton's method did not converge (the output may be unreachable).
    NotConverged { residual: f64 },
}

impl std::fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EquilibriumError::NotConverged { residual } => write!(
                f,
                "no static equilibrium reaches the reference (residual {residual:e})"
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {}

/// `[c(y); q(y, 0) + C^T lambda + B u; h(y) - z_d]` at `w = [y, lambda, u]`
/// (whose size `NY + NC + NU` is a run-time one here).
fn residual<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    w: &DVector<T>,
    z_d: &SVector<f64, NU>,
) -> DVector<T>
where
    M: OutputModel<NY, NC, NU>,
    T: Scalar,
{
    let y = SVector::<T, NY>::from_column_slice(w.rows(0, NY).as_slice());
    let lambda = SVector::<T, NC>::from_column_slice(w.rows(NY, NC).as_slice());
    let u = SVector::<T, NU>::from_column_slice(w.rows(NY + NC, NU).as_slice());
    let rest = SVector::<T, NY>::zeros();
    let c = model.constraints(&y);
    let force = model.forces(&y, &rest)
        + model.constraint_jacobian(&y).transpose() * lambda
        + model.input_matrix(&y) * u;
    let z = model.outputs(&y) - z_d.map(nalgebra::convert::<f64, T>);
    let mut r = DVector::zeros(NC + NY + NU);
    r.rows_mut(0, NC).copy_from(&c);
    r.rows_mut(NC, NY).copy_from(&force);
    r.rows_mut(NC + NY, NU).copy_from(&z);
    r
}

/// Newton's method from `y_guess` (multipliers and inputs start from the
/// least-squares force balance at the guess).
pub fn static_equilibrium<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    z_d: &SVector<f64, NU>,
    y_guess: &SVector<f64, NY>,
) -> Result<Equilibrium<NY, NC, NU>, EquilibriumError>
where
    M: OutputModel<NY, NC, NU>,
{
    let (ny, nc, nu) = (NY, NC, NU);
    let mut w = DVector::zeros(ny + nc + nu);
    w.rows_mut(0, ny).copy_from(y_guess);
    // Start the multipliers and inputs from the least-squares force balance
    // at the guess: at lambda = 0 the Jacobian is singular (the pose only
    // enters the force balance through the tensions).
    let mut g = DMatrix::zeros(ny, nc + nu);
    g.view_mut((0, 0), (ny, nc))
        .copy_from(&model.constraint_jacobian(y_guess).transpose());
    g.view_mut((0, nc), (ny, nu))
        .copy_from(&model.input_matrix(y_guess));
    let q0 = -DVector::from_column_slice(model.forces(y_guess, &SVector::zeros()).as_slice());
    if let Ok(lu) = g.svd(true, true).solve(&q0, 1e-12) {
        w.rows_mut(ny, nc + nu).copy_from(&lu);
    }
    let mut res = f64::INFINITY;
    for _ in 0..50 {
        let (r, jac): (DVector<f64>, DMatrix<f64>) =
            jacobian_dyn(|w: &DVector<Dual64>| residual(model, w, z_d), &w);
        res = r.amax();
        if !res.is_finite() {
            break;
        }
        let Some(dw) = jac.lu().solve(&r) else {
            break;
        };
        w -= &dw;
        if dw.amax() < 1e-13 * (1.0 + w.amax()) {
            res = residual::<M, f64, NY, NC, NU>(model, &w, z_d).amax();
            if res < 1e-8 {
                return Ok(Equilibrium {
                    y: SVector::from_column_slice(w.rows(0, ny).as_slice()),
                    lambda: SVector::from_column_slice(w.rows(ny, nc).as_slice()),
                    u: SVector::from_column_slice(w.rows(ny + nc, nu).as_slice()),
                });
            }
        }
    }
    Err(EquilibriumError::NotConverged { residual: res })
}
