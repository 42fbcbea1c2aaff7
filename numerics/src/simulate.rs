//! Time integration of a multibody model through Maggi's formulation
//! (Eq. 9): an error-controlled Runge-Kutta step on `[y, y']`, then
//! projection of positions and velocities onto the constraint manifold.
//! The actuators' work is integrated alongside as a quadrature state so
//! energy balances can be checked.

use nalgebra::DVector;

use crate::integrate::{Dopri5, IntegrationError, StepStats, Tolerances};
use crate::maggi::{self, MaggiRhs, ProjectionError};
use crate::model::MultibodyModel;

/// Settings of the simulator.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimSettings {
    pub tol: Tolerances,
    /// Baumgarte rate (1/s); 0 switches it off.
    pub baumgarte: f64,
    /// Target of the end-of-step projection (m).
    pub projection_tol: f64,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            tol: Tolerances::default(),
            baumgarte: 0.0,
            projection_tol: 1e-12,
        }
    }
}

/// Why a step failed.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    Integration(IntegrationError),
    Projection(ProjectionError),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::Integration(e) => e.fmt(f),
            SimError::Projection(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SimError {}

/// State of a running simulation (serialisable when the model is).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Simulator<M: MultibodyModel> {
    pub model: M,
    pub settings: SimSettings,
    pub t: f64,
    pub y: DVector<f64>,
    pub yd: DVector<f64>,
    /// Work done by the actuators since the start (J).
    pub work: f64,
    pub integrator: Dopri5,
}

impl<M: MultibodyModel> Simulator<M> {
    /// Start at a consistent `(y, y')`.
    pub fn new(
        model: M,
        settings: SimSettings,
        t0: f64,
        y: DVector<f64>,
        yd: DVector<f64>,
    ) -> Self {
        Self {
            model,
            settings,
            t: t0,
            y,
            yd,
            work: 0.0,
            integrator: Dopri5::new(settings.tol),
        }
    }

    /// Advance by `h` with the input `u` held constant.
    pub fn advance(&mut self, u: &DVector<f64>, h: f64) -> Result<StepStats, SimError> {
        let n = self.y.len();
        let mut x = DVector::zeros(2 * n + 1);
        x.rows_mut(0, n).copy_from(&self.y);
        x.rows_mut(n, n).copy_from(&self.yd);
        x[2 * n] = self.work;
        let model = &self.model;
        let alpha = self.settings.baumgarte;
        let f = |_t: f64, x: &DVector<f64>| {
            let y = x.rows(0, n).into_owned();
            let yd = x.rows(n, n).into_owned();
            let r = maggi::rhs(model, &y, &yd, u, alpha);
            let mut dx = DVector::zeros(2 * n + 1);
            dx.rows_mut(0, n).copy_from(&r.yd);
            dx.rows_mut(n, n).copy_from(&r.ydd);
            dx[2 * n] = model.actuator_power(&y, &yd, u);
            dx
        };
        let (x1, stats) = self
            .integrator
            .integrate(f, self.t, &x, self.t + h)
            .map_err(SimError::Integration)?;
        let mut y = x1.rows(0, n).into_owned();
        let mut yd = x1.rows(n, n).into_owned();
        maggi::project_onto_manifold(&self.model, &mut y, &mut yd, self.settings.projection_tol)
            .map_err(SimError::Projection)?;
        self.y = y;
        self.yd = yd;
        self.work = x1[2 * n];
        self.t += h;
        Ok(stats)
    }

    /// Accelerations and reaction forces at the current state under `u`.
    pub fn evaluate(&self, u: &DVector<f64>) -> MaggiRhs<f64> {
        maggi::rhs(&self.model, &self.y, &self.yd, u, self.settings.baumgarte)
    }

    /// Largest `|c_i(y)|`.
    pub fn constraint_residual(&self) -> f64 {
        self.model.constraints(&self.y).amax()
    }
}
