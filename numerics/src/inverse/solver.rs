//! Time stepping of the inverse model: BDF on the projected servo-constraint
//! DAE ([`super::residual`]), Newton's method with exact Jacobians and an
//! equilibrated Newton matrix, started from the static equilibrium.

use std::collections::VecDeque;

use nalgebra::{DMatrix, DVector, Dyn, SVector, LU};
use num_dual::Dual64;

use super::bdf;
use super::residual::{kinematics, residual, split, StepData};
use super::table::{InverseSample, InverseTable};
use crate::dual::jacobian_dyn;
use crate::equilibrium::{static_equilibrium, EquilibriumError};
use crate::model::OutputModel;
use crate::reference::OutputTrajectory;

/// Settings of the inverse model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseSettings {
    /// Grid of the table (s): the controller's sample time.
    pub dt: f64,
    /// Internal BDF steps per grid step.
    pub substeps: usize,
    /// BDF order (1 to 6).
    pub order: usize,
    /// Newton stops when every position correction is below `tol (1 + |y_i|)`.
    pub tol: f64,
    /// Newton iterations per step.
    pub max_iter: usize,
}

impl Default for InverseSettings {
    fn default() -> Self {
        Self {
            dt: 0.01,
            substeps: 4,
            order: 4,
            tol: 2e-15,
            max_iter: 25,
        }
    }
}

/// Why the inverse model could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum InverseError {
    /// Settings that cannot work, with the reason.
    Settings(String),
    /// The model's outputs, its inputs and the reference do not match in size.
    NotSquare {
        outputs: usize,
        inputs: usize,
        reference: usize,
    },
    /// No static equilibrium for the reference at the start.
    Equilibrium(EquilibriumError),
    /// The Newton matrix is singular at `t` (the output is not reachable
    /// there, or the servo constraints and the geometric ones are dependent).
    Singular { t: f64 },
    /// Newton's method did not converge at `t`.
    NotConverged { t: f64, correction: f64 },
}

impl std::fmt::Display for InverseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InverseError::Settings(s) => write!(f, "inverse model settings: {s}"),
            InverseError::NotSquare {
                outputs,
                inputs,
                reference,
            } => write!(
                f,
                "the model has {outputs} outputs and {inputs} inputs, the reference {reference} outputs; \
                 the servo constraints need as many outputs as inputs"
            ),
            InverseError::Equilibrium(e) => write!(f, "inverse model start: {e}"),
            InverseError::Singular { t } => {
                write!(f, "the inverse model's Newton matrix is singular at t = {t} s")
            }
            InverseError::NotConverged { t, correction } => write!(
                f,
                "the inverse model's Newton iteration did not converge at t = {t} s \
                 (last relative correction {correction:e})"
            ),
        }
    }
}

impl std::error::Error for InverseError {}

/// Work counters of one solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct InverseStats {
    pub steps: usize,
    pub newton_iterations: usize,
    pub jacobians: usize,
}

/// LU of the row- and column-equilibrated Newton matrix `D_r J D_c`.
///
/// The rows of the residual have different units (m for the constraints,
/// N for Eq. 1) and the difference formula puts `1/h^2` into the dynamic
/// rows; equilibration brings every row and column to unit size before
/// the factorisation, so the corrections are accurate to machine precision.
struct NewtonMatrix {
    lu: LU<f64, Dyn, Dyn>,
    row: DVector<f64>,
    col: DVector<f64>,
}

impl NewtonMatrix {
    fn new(mut j: DMatrix<f64>) -> Option<Self> {
        let (nr, nc) = j.shape();
        let mut row = DVector::from_element(nr, 1.0);
        let mut col = DVector::from_element(nc, 1.0);
        for i in 0..nr {
            let s = j.row(i).amax();
            if s > 0.0 {
                row[i] = 1.0 / s;
                j.row_mut(i).scale_mut(row[i]);
            }
        }
        for k in 0..nc {
            let s = j.column(k).amax();
            if s > 0.0 {
                col[k] = 1.0 / s;
                j.column_mut(k).scale_mut(col[k]);
            }
        }
        let lu = j.lu();
        if !lu.is_invertible() {
            return None;
        }
        Some(Self { lu, row, col })
    }

    fn solve(&self, r: &DVector<f64>) -> Option<DVector<f64>> {
        let x = self.lu.solve(&r.component_mul(&self.row))?;
        Some(x.component_mul(&self.col))
    }
}

/// Corrections below this size that no longer shrink are round-off.
const ROUND_OFF_FLOOR: f64 = 1e-11;

/// Largest `|dw_i| / (1 + |w_i|)`.
fn relative_size(dw: &DVector<f64>, w: &DVector<f64>) -> f64 {
    dw.iter()
        .zip(w.iter())
        .map(|(d, x)| d.abs() / (1.0 + x.abs()))
        .fold(0.0, f64::max)
}

/// Solve the servo-constraint DAE (paper Eqs. 1, 2, 10) for the desired
/// trajectory `reference` and sample `y_d, y'_d, y''_d, lambda_d, u_d` on the
/// grid `t0, t0 + dt, ...` up to `t_end`.
///
/// `y_guess` is a starting guess for the static equilibrium in which the
/// system rests before the reference starts moving (see
/// [`OutputTrajectory::rest_until`]); if the reference is already moving at
/// `t0`, the integration starts earlier, at rest, and the samples before
/// `t0` are dropped.
pub fn solve_inverse<M, R, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    reference: &R,
    y_guess: &SVector<f64, NY>,
    t0: f64,
    t_end: f64,
    settings: &InverseSettings,
) -> Result<InverseTable<NY, NC, NU>, InverseError>
where
    M: OutputModel<NY, NC, NU>,
    R: OutputTrajectory,
{
    solve_inverse_with_stats(model, reference, y_guess, t0, t_end, settings).map(|(t, _)| t)
}

/// [`solve_inverse`] with its work counters.
pub fn solve_inverse_with_stats<M, R, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    reference: &R,
    y_guess: &SVector<f64, NY>,
    t0: f64,
    t_end: f64,
    settings: &InverseSettings,
) -> Result<(InverseTable<NY, NC, NU>, InverseStats), InverseError>
where
    M: OutputModel<NY, NC, NU>,
    R: OutputTrajectory,
{
    let s = settings;
    if !(s.dt.is_finite() && s.dt > 0.0) {
        return Err(InverseError::Settings(format!(
            "dt must be > 0, got {}",
            s.dt
        )));
    }
    if s.substeps == 0 {
        return Err(InverseError::Settings("substeps must be >= 1".into()));
    }
    if !(1..=bdf::MAX_ORDER).contains(&s.order) {
        return Err(InverseError::Settings(format!(
            "the BDF order must be 1 to {}, got {}",
            bdf::MAX_ORDER,
            s.order
        )));
    }
    if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
        return Err(InverseError::Settings(format!(
            "need finite t0 <= t_end, got {t0} and {t_end}"
        )));
    }
    let (ny, nc, nu) = (NY, NC, NU);
    if reference.n_outputs() != nu {
        return Err(InverseError::NotSquare {
            outputs: NU,
            inputs: nu,
            reference: reference.n_outputs(),
        });
    }

    // Start at rest: before the reference moves, the exact solution is the
    // static equilibrium, which is also a consistent BDF history.
    let rest = reference.rest_until();
    let lead_in = if rest < t0 {
        ((t0 - rest) / s.dt - 1e-9).ceil().max(0.0) as usize
    } else {
        0
    };
    let t_begin = t0 - lead_in as f64 * s.dt;
    let n_grid = ((t_end - t0) / s.dt + 1e-9).floor() as usize;
    let z_begin = SVector::<f64, NU>::from_column_slice(reference.jet(t_begin).value().as_slice());
    let eq = static_equilibrium(model, &z_begin, y_guess).map_err(InverseError::Equilibrium)?;
    let eq_y = DVector::from_column_slice(eq.y.as_slice());
    let eq_lambda = DVector::from_column_slice(eq.lambda.as_slice());
    let eq_u = DVector::from_column_slice(eq.u.as_slice());

    let mut table = InverseTable::with_capacity(t0, s.dt, n_grid + 1);
    let zero = DVector::<f64>::zeros(ny);
    if lead_in == 0 {
        table.push(&InverseSample {
            t: t0,
            y: eq.y,
            yd: SVector::zeros(),
            ydd: SVector::zeros(),
            lambda: eq.lambda,
            u: eq.u,
        });
    }

    let h = s.dt / s.substeps as f64;
    let alpha = bdf::coefficients(s.order);
    let predictor = bdf::extrapolation(s.order.min(3));
    let mut w = DVector::zeros(ny + nc + nu);
    w.rows_mut(0, ny).copy_from(&eq_y);
    w.rows_mut(ny, nc).copy_from(&eq_lambda);
    w.rows_mut(ny + nc, nu).copy_from(&eq_u);
    // Most recent first.
    let mut y_hist: VecDeque<DVector<f64>> = std::iter::repeat_n(eq_y.clone(), s.order).collect();
    let mut v_hist: VecDeque<DVector<f64>> = std::iter::repeat_n(zero.clone(), s.order).collect();
    let mut w_hist: VecDeque<DVector<f64>> =
        std::iter::repeat_n(w.clone(), predictor.len()).collect();

    let mut stats = InverseStats::default();
    let mut newton: Option<NewtonMatrix> = None;
    let n_steps = (lead_in + n_grid) * s.substeps;
    for n in 1..=n_steps {
        let t = t_begin + n as f64 * h;
        let mut y_sum = DVector::zeros(ny);
        let mut v_sum = DVector::zeros(ny);
        for (j, a) in alpha.iter().enumerate().skip(1) {
            y_sum += &y_hist[j - 1] * *a;
            v_sum += &v_hist[j - 1] * *a;
        }
        let data = StepData {
            h,
            alpha0: alpha[0],
            y_hist: y_sum,
            v_hist: v_sum,
            jet: reference.jet(t),
        };
        // Predictor: polynomial extrapolation of the last solutions.
        w.fill(0.0);
        for (g, wj) in predictor.iter().zip(w_hist.iter()) {
            w += wj * *g;
        }
        newton_step(model, &data, &mut w, &mut newton, s, t, &mut stats)?;
        stats.steps += 1;

        let (y, lambda, u) = split::<f64, NY, NC, NU>(&w);
        let k = kinematics::<M, f64, NY, NC, NU>(model, &data, &y);
        y_hist.pop_back();
        y_hist.push_front(y.clone());
        v_hist.pop_back();
        v_hist.push_front(k.v.clone());
        w_hist.pop_back();
        w_hist.push_front(w.clone());
        if n % s.substeps == 0 && n / s.substeps >= lead_in {
            table.push(&InverseSample {
                t,
                y: SVector::from_column_slice(y.as_slice()),
                yd: SVector::from_column_slice(k.v.as_slice()),
                ydd: SVector::from_column_slice(k.a.as_slice()),
                lambda: SVector::from_column_slice(lambda.as_slice()),
                u: SVector::from_column_slice(u.as_slice()),
            });
        }
    }
    Ok((table, stats))
}

/// Simplified Newton iteration: the factorised matrix is kept from step to
/// step (the step size is constant and the trajectory smooth) and
/// recomputed, exactly by dual numbers, when the iteration contracts slowly.
#[allow(clippy::too_many_arguments)]
fn newton_step<M, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    data: &StepData,
    w: &mut DVector<f64>,
    newton: &mut Option<NewtonMatrix>,
    s: &InverseSettings,
    t: f64,
    stats: &mut InverseStats,
) -> Result<(), InverseError>
where
    M: OutputModel<NY, NC, NU>,
{
    let refresh = |w: &DVector<f64>, stats: &mut InverseStats| {
        stats.jacobians += 1;
        let (_, j) = jacobian_dyn(|x: &DVector<Dual64>| residual(model, data, x), w);
        NewtonMatrix::new(j).ok_or(InverseError::Singular { t })
    };
    let ny = NY;
    let mut fresh = false;
    if newton.is_none() {
        *newton = Some(refresh(w, stats)?);
        fresh = true;
    }
    let mut prev = f64::INFINITY;
    let mut size = f64::INFINITY;
    for _ in 0..s.max_iter {
        stats.newton_iterations += 1;
        let r = residual::<M, f64, NY, NC, NU>(model, data, w);
        if !r.iter().all(|x| x.is_finite()) {
            return Err(InverseError::NotConverged {
                t,
                correction: f64::NAN,
            });
        }
        let nm = newton.as_ref().expect("factorised above");
        let dw = nm.solve(&r).ok_or(InverseError::Singular { t })?;
        // The positions decide convergence: `lambda` and `u` enter Eq. 1
        // linearly and follow them within the same step.
        size = relative_size(&dw.rows(0, ny).into_owned(), &w.rows(0, ny).into_owned());
        *w -= &dw;
        if size <= s.tol {
            return Ok(());
        }
        if size > 0.5 * prev {
            if size < ROUND_OFF_FLOOR && fresh {
                // No more progress with an exact matrix: round-off reached.
                return Ok(());
            }
            if !fresh {
                *newton = Some(refresh(w, stats)?);
                fresh = true;
                prev = f64::INFINITY;
                continue;
            }
        }
        prev = size;
    }
    Err(InverseError::NotConverged {
        t,
        correction: size,
    })
}
