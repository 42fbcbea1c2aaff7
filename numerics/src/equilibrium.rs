//! Static equilibrium for a prescribed output: the reference point of the
//! LTI controllers and the result of the inverse model for a constant
//! reference. Unknowns `y, lambda, u`; equations `c(y) = 0`,
//! `q(y, 0) + C^T lambda + B u = 0` (Eq. 1 at rest), `h(y) = z_d` (Eq. 10).
//! The input found cancels the drives' droop under the static load.

use nalgebra::{DMatrix, DVector};
use num_dual::Dual64;

use crate::dual::jacobian;
use crate::model::{OutputModel, Scalar};

/// A static equilibrium of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    pub y: DVector<f64>,
    pub lambda: DVector<f64>,
    pub u: DVector<f64>,
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq)]
pub enum EquilibriumError {
    /// The number of outputs differs from the number of inputs.
    NotSquare { outputs: usize, inputs: usize },
    /// Newton's method did not converge (the output may be unreachable).
    NotConverged { residual: f64 },
}

impl std::fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EquilibriumError::NotSquare { outputs, inputs } => write!(
                f,
                "{outputs} prescribed outputs but {inputs} inputs: the static problem is not square"
            ),
            EquilibriumError::NotConverged { residual } => write!(
                f,
                "no static equilibrium reaches the reference (residual {residual:e})"
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {}

fn residual<M: OutputModel, T: Scalar>(
    model: &M,
    w: &DVector<T>,
    z_d: &DVector<f64>,
) -> DVector<T> {
    let (ny, nc, nu) = (model.n_coords(), model.n_constraints(), model.n_inputs());
    let y = w.rows(0, ny).into_owned();
    let lambda = w.rows(ny, nc).into_owned();
    let u = w.rows(ny + nc, nu).into_owned();
    let rest = DVector::zeros(ny);
    let c = model.constraints(&y);
    let force = model.forces(&y, &rest)
        + model.constraint_jacobian(&y).transpose() * lambda
        + model.input_matrix(&y) * u;
    let z = model.outputs(&y) - z_d.map(nalgebra::convert::<f64, T>);
    let mut r = DVector::zeros(nc + ny + z.len());
    r.rows_mut(0, nc).copy_from(&c);
    r.rows_mut(nc, ny).copy_from(&force);
    r.rows_mut(nc + ny, z.len()).copy_from(&z);
    r
}

/// Newton's method from `y_guess` (multipliers and inputs start at zero).
pub fn static_equilibrium<M: OutputModel>(
    model: &M,
    z_d: &DVector<f64>,
    y_guess: &DVector<f64>,
) -> Result<Equilibrium, EquilibriumError> {
    let (ny, nc, nu) = (model.n_coords(), model.n_constraints(), model.n_inputs());
    if model.n_outputs() != nu || z_d.len() != nu {
        return Err(EquilibriumError::NotSquare {
            outputs: z_d.len(),
            inputs: nu,
        });
    }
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
    let q0 = -model.forces(y_guess, &DVector::zeros(ny));
    if let Ok(lu) = g.svd(true, true).solve(&q0, 1e-12) {
        w.rows_mut(ny, nc + nu).copy_from(&lu);
    }
    let mut res = f64::INFINITY;
    for _ in 0..50 {
        let (r, jac): (DVector<f64>, DMatrix<f64>) =
            jacobian(|w: &DVector<Dual64>| residual(model, w, z_d), &w);
        res = r.amax();
        if !res.is_finite() {
            break;
        }
        let Some(dw) = jac.lu().solve(&r) else {
            break;
        };
        w -= &dw;
        if dw.amax() < 1e-13 * (1.0 + w.amax()) {
            res = residual::<M, f64>(model, &w, z_d).amax();
            if res < 1e-8 {
                return Ok(Equilibrium {
                    y: w.rows(0, ny).into_owned(),
                    lambda: w.rows(ny, nc).into_owned(),
                    u: w.rows(ny + nc, nu).into_owned(),
                });
            }
        }
    }
    Err(EquilibriumError::NotConverged { residual: res })
}
