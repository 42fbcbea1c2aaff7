//! Settings, errors and the tabulation of the inverse model on the
//! controller's grid, a loop over [`InverseMarcher`].

use nalgebra::SVector;
use short_float::Short;

use super::bdf;
use super::marcher::InverseMarcher;
use super::table::InverseTable;
use crate::equilibrium::EquilibriumError;
use crate::model::OutputModel;
use crate::reference::OutputTrajectory;

/// Settings of the inverse model.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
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
    /// The reference moves at the start of the table and never rests
    /// before it, so there is no consistent start at rest.
    MovingAtStart { t0: f64 },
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
            InverseError::MovingAtStart { t0 } => write!(
                f,
                "the reference moves at t = {t0} s and never rests before: \
                 the inverse model needs a start at rest"
            ),
            InverseError::Equilibrium(e) => write!(f, "inverse model start: {e}"),
            InverseError::Singular { t } => {
                write!(
                    f,
                    "the inverse model's Newton matrix is singular at t = {t} s"
                )
            }
            InverseError::NotConverged { t, correction } => write!(
                f,
                "the inverse model's Newton iteration did not converge at t = {t} s \
                 (last relative correction {})",
                Short(*correction)
            ),
        }
    }
}

impl std::error::Error for InverseError {}

/// Work counters of one solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct InverseStats {
    pub steps: usize,
    pub newton_iterations: usize,
    pub jacobians: usize,
}

impl InverseSettings {
    /// Refuse settings that cannot work.
    pub fn check(&self) -> Result<(), InverseError> {
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(InverseError::Settings(format!(
                "dt must be > 0, got {}",
                self.dt
            )));
        }
        if self.substeps == 0 {
            return Err(InverseError::Settings("substeps must be >= 1".into()));
        }
        if !(1..=bdf::MAX_ORDER).contains(&self.order) {
            return Err(InverseError::Settings(format!(
                "the BDF order must be 1 to {}, got {}",
                bdf::MAX_ORDER,
                self.order
            )));
        }
        Ok(())
    }
}

/// Solve the servo-constraint DAE (paper Eqs. 1, 2, 10) for the desired
/// trajectory `reference` and sample `y_d, y'_d, y''_d, lambda_d, u_d` on the
/// grid `t0, t0 + dt, ...` up to `t_end`.
///
/// `y_guess` is a starting guess for the static equilibrium in which the
/// system rests before the reference starts moving (see
/// [`OutputTrajectory::rest_until`]); if the reference is already moving at
/// `t0`, the integration starts earlier, at rest, and the samples before
/// `t0` are dropped. The table is that of an [`InverseMarcher`] started at
/// rest there and stepped along the grid, to the last bit.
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
    R: OutputTrajectory<NU>,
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
    R: OutputTrajectory<NU>,
{
    let s = settings;
    s.check()?;
    if !(t0.is_finite() && t_end.is_finite() && t_end >= t0) {
        return Err(InverseError::Settings(format!(
            "need finite t0 <= t_end, got {t0} and {t_end}"
        )));
    }
    // Start at rest: before the reference moves, the exact solution is the
    // static equilibrium, which is also a consistent BDF history.
    let rest = reference.rest_until();
    if rest == f64::NEG_INFINITY {
        return Err(InverseError::MovingAtStart { t0 });
    }
    let lead_in = if rest < t0 {
        ((t0 - rest) / s.dt - 1e-9).ceil().max(0.0) as usize
    } else {
        0
    };
    let t_begin = t0 - lead_in as f64 * s.dt;
    let n_grid = ((t_end - t0) / s.dt + 1e-9).floor() as usize;
    let z_begin = *reference.jet(t_begin).value();
    let mut marcher = InverseMarcher::at_rest(model, &z_begin, y_guess, t_begin, s)?;

    let mut table = InverseTable::with_capacity(t0, s.dt, n_grid + 1);
    if lead_in == 0 {
        table.push(marcher.sample());
    }
    for k in 1..=lead_in + n_grid {
        let sample = marcher.step(model, reference)?;
        if k >= lead_in {
            table.push(&sample);
        }
    }
    Ok((table, *marcher.stats()))
}
