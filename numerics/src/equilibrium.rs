//! Static equilibrium for a prescribed output: the reference point of the
//! LTI controllers and the result of the inverse model for a constant
//! reference. Unknowns `y, lambda, u`; equations `c(y) = 0`,
//! `q(y, 0) + C^T lambda + B u = 0` (Eq. 1 at rest), `h(y) = z_d` (Eq. 10).
//! The input found cancels the drives' droop under the static load.

use nalgebra::{SMatrix, SVector};
use num_dual::DualSVec64;
use short_float::Short;

use crate::inverse::newton::{flat, flat_mut, flat_square_mut, NewtonMatrix, Square, Vector};
use crate::inverse::output_jets::{eps, seed};
use crate::linalg::cholesky::CholeskyFactor;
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
                "no static equilibrium reaches the reference (residual {})",
                Short(*residual)
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {}

/// `[c(y); q(y, 0) + C^T lambda + B u; h(y) - z_d]` at `w = [y, lambda, u]`,
/// in three parts.
fn residual<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<T, NY>,
    lambda: &SVector<T, NC>,
    u: &SVector<T, NU>,
    z_d: &SVector<f64, NU>,
) -> (SVector<T, NC>, SVector<T, NY>, SVector<T, NU>)
where
    M: OutputModel<NY, NC, NU>,
    T: Scalar,
{
    let rest = SVector::<T, NY>::zeros();
    let c = model.constraints(y);
    let force = model.forces(y, &rest)
        + model.constraint_jacobian(y).transpose() * lambda
        + model.input_matrix(y) * u;
    let z = model.outputs(y) - z_d.map(nalgebra::convert::<f64, T>);
    (c, force, z)
}

/// The residual stacked as `[c; force; h - z_d]` into the Newton solver's
/// storage, and its largest entry.
fn stacked<const NY: usize, const NC: usize, const NU: usize>(
    r: &(SVector<f64, NC>, SVector<f64, NY>, SVector<f64, NU>),
) -> (Vector<NY>, f64) {
    let mut out: Vector<NY> = [[0.0; NY]; 2];
    let o = flat_mut(&mut out);
    o[..NC].copy_from_slice(r.0.as_slice());
    o[NC..NC + NY].copy_from_slice(r.1.as_slice());
    o[NC + NY..NC + NY + NU].copy_from_slice(r.2.as_slice());
    let amax = o[..NC + NY + NU].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    (out, amax)
}

/// Newton's matrix at `w = [y, lambda, u]`: the columns of `y` by one pass
/// of vector dual numbers; `lambda` and `u` enter the force balance
/// linearly, with the columns `C^T` and `B`.
fn newton_matrix<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    y: &SVector<f64, NY>,
    lambda: &SVector<f64, NC>,
    u: &SVector<f64, NU>,
    z_d: &SVector<f64, NU>,
) -> Option<NewtonMatrix<NY, NC, NU>>
where
    M: OutputModel<NY, NC, NU>,
{
    let n = NY + NC + NU;
    let (c, force, z) = residual::<M, DualSVec64<NY>, NY, NC, NU>(
        model,
        &seed(y),
        &lambda.map(DualSVec64::from_re),
        &u.map(DualSVec64::from_re),
        z_d,
    );
    let cj = model.constraint_jacobian(y);
    let b = model.input_matrix(y);
    let mut j: Square<NY> = [[[0.0; NY]; NY]; 4];
    let a = flat_square_mut(&mut j);
    let rows = c.iter().chain(force.iter()).chain(z.iter());
    for (i, d) in rows.enumerate() {
        a[i * n..i * n + NY].copy_from_slice(eps(d).as_slice());
    }
    for i in 0..NY {
        let row = (NC + i) * n;
        for k in 0..NC {
            a[row + NY + k] = cj[(k, i)];
        }
        for k in 0..NU {
            a[row + NY + NC + k] = b[(i, k)];
        }
    }
    NewtonMatrix::new(j)
}

/// Newton's method from `y_guess` (multipliers and inputs start from the
/// least-squares force balance at the guess). Every vector and matrix is
/// on the stack: a controller can find the equilibrium at a new target
/// inside a sample without allocating.
pub fn static_equilibrium<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    z_d: &SVector<f64, NU>,
    y_guess: &SVector<f64, NY>,
) -> Result<Equilibrium<NY, NC, NU>, EquilibriumError>
where
    M: OutputModel<NY, NC, NU>,
{
    const {
        assert!(
            NC + NU <= NY,
            "more constraints and outputs than coordinates"
        )
    };
    let mut y = *y_guess;
    let mut lambda = SVector::<f64, NC>::zeros();
    let mut u = SVector::<f64, NU>::zeros();
    // Start the multipliers and inputs from the least-squares force balance
    // at the guess: at lambda = 0 the Jacobian is singular (the pose only
    // enters the force balance through the tensions). The normal equations
    // of G = [C^T B], padded with an identity block to order NY; the
    // padding's unknowns come out zero. Only a start for Newton.
    let cj = model.constraint_jacobian(y_guess);
    let bm = model.input_matrix(y_guess);
    let g = SMatrix::<f64, NY, NY>::from_fn(|i, k| {
        if k < NC {
            cj[(k, i)]
        } else if k < NC + NU {
            bm[(i, k - NC)]
        } else {
            0.0
        }
    });
    let mut normal = g.tr_mul(&g);
    for k in NC + NU..NY {
        normal[(k, k)] = 1.0;
    }
    let q0 = -model.forces(y_guess, &SVector::zeros());
    if let Some(ch) = CholeskyFactor::new(&normal) {
        let x = ch.solve(&g.tr_mul(&q0));
        if x.iter().all(|v| v.is_finite()) {
            lambda = SVector::from_fn(|k, _| x[k]);
            u = SVector::from_fn(|k, _| x[NC + k]);
        }
    }
    let mut res = f64::INFINITY;
    let n = NY + NC + NU;
    for _ in 0..50 {
        let (r, amax) = stacked(&residual::<M, f64, NY, NC, NU>(model, &y, &lambda, &u, z_d));
        res = amax;
        if !res.is_finite() {
            break;
        }
        let Some(jac) = newton_matrix(model, &y, &lambda, &u, z_d) else {
            break;
        };
        let mut dw: Vector<NY> = [[0.0; NY]; 2];
        jac.solve(&r, &mut dw);
        let d = &flat(&dw)[..n];
        y -= SVector::<f64, NY>::from_column_slice(&d[..NY]);
        lambda -= SVector::<f64, NC>::from_column_slice(&d[NY..NY + NC]);
        u -= SVector::<f64, NU>::from_column_slice(&d[NY + NC..n]);
        let dmax = d.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let wmax = y.amax().max(lambda.amax()).max(u.amax());
        if !dmax.is_finite() {
            break;
        }
        if dmax < 1e-13 * (1.0 + wmax) {
            res = stacked(&residual::<M, f64, NY, NC, NU>(model, &y, &lambda, &u, z_d)).1;
            if res < 1e-8 {
                return Ok(Equilibrium { y, lambda, u });
            }
        }
    }
    Err(EquilibriumError::NotConverged { residual: res })
}
