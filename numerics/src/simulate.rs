//! Time integration of a multibody model through Maggi's formulation
//! (Eq. 9): an error-controlled Runge-Kutta step on `[y, y']`, then
//! projection of positions and velocities onto the constraint manifold.
//! The actuators' work is integrated alongside as a quadrature state so
//! energy balances can be checked. Everything lives on the stack.

use std::marker::PhantomData;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::integrate::{Dopri5, IntegrationError, OdeState, StepStats, Tolerances};
use crate::maggi::{self, MaggiRhs, ProjectionError};
use crate::model::MultibodyModel;

/// Settings of the simulator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

/// `[y, y', work]`, what the integrator advances.
#[derive(Clone, Copy, Debug)]
struct WithWork<const NY: usize> {
    y: SVector<f64, NY>,
    yd: SVector<f64, NY>,
    work: f64,
}

impl<const NY: usize> OdeState for WithWork<NY> {
    fn axpy(&mut self, a: f64, x: &Self) {
        self.y.axpy(a, &x.y, 1.0);
        self.yd.axpy(a, &x.yd, 1.0);
        self.work += a * x.work;
    }
    fn scale(&mut self, a: f64) {
        self.y.scale_mut(a);
        self.yd.scale_mut(a);
        self.work *= a;
    }
    fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.y
            .iter()
            .chain(self.yd.iter())
            .copied()
            .chain(std::iter::once(self.work))
    }
    fn dim(&self) -> usize {
        2 * NY + 1
    }
}

/// State of a running simulation (serialisable when the model is).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "M: Serialize", deserialize = "M: Deserialize<'de>"))]
pub struct Simulator<M, const NY: usize, const NC: usize, const NU: usize> {
    pub model: M,
    pub settings: SimSettings,
    pub t: f64,
    pub y: SVector<f64, NY>,
    pub yd: SVector<f64, NY>,
    /// Work done by the actuators since the start (J).
    pub work: f64,
    pub integrator: Dopri5,
    #[serde(skip)]
    sizes: PhantomData<([(); NC], [(); NU])>,
}

impl<M, const NY: usize, const NC: usize, const NU: usize> Simulator<M, NY, NC, NU>
where
    M: MultibodyModel<NY, NC, NU>,
{
    /// Start at a consistent `(y, y')`.
    pub fn new(
        model: M,
        settings: SimSettings,
        t0: f64,
        y: SVector<f64, NY>,
        yd: SVector<f64, NY>,
    ) -> Self {
        Self {
            model,
            settings,
            t: t0,
            y,
            yd,
            work: 0.0,
            integrator: Dopri5::new(settings.tol),
            sizes: PhantomData,
        }
    }

    /// Advance by `h` with the input `u` held constant; the state is left
    /// untouched when the step fails.
    pub fn advance(&mut self, u: &SVector<f64, NU>, h: f64) -> Result<StepStats, SimError> {
        let x = WithWork {
            y: self.y,
            yd: self.yd,
            work: self.work,
        };
        let model = &self.model;
        let alpha = self.settings.baumgarte;
        let f = |_t: f64, x: &WithWork<NY>| {
            let r = maggi::rhs(model, &x.y, &x.yd, u, alpha);
            WithWork {
                y: r.yd,
                yd: r.ydd,
                work: model.actuator_power(&x.y, &x.yd, u),
            }
        };
        let mut integrator = self.integrator.clone();
        let (x1, stats) = integrator
            .integrate(f, self.t, &x, self.t + h)
            .map_err(SimError::Integration)?;
        let (mut y, mut yd) = (x1.y, x1.yd);
        maggi::project_onto_manifold(&self.model, &mut y, &mut yd, self.settings.projection_tol)
            .map_err(SimError::Projection)?;
        self.integrator = integrator;
        self.y = y;
        self.yd = yd;
        self.work = x1.work;
        self.t += h;
        Ok(stats)
    }

    /// Accelerations and reaction forces at the current state under `u`.
    pub fn evaluate(&self, u: &SVector<f64, NU>) -> MaggiRhs<f64, NY, NC> {
        maggi::rhs(&self.model, &self.y, &self.yd, u, self.settings.baumgarte)
    }

    /// Largest `|c_i(y)|`.
    pub fn constraint_residual(&self) -> f64 {
        self.model.constraints(&self.y).amax()
    }

    /// Largest `|(C y')_i|`.
    pub fn velocity_residual(&self) -> f64 {
        (self.model.constraint_jacobian(&self.y) * self.yd).amax()
    }
}
