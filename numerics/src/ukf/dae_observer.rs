//! The DAE unscented Kalman filter for any [`MultibodyModel`], with
//! measurements of the algebraic variables (paper, "Observer design").
//!
//! - State: `x = [y, y']` on the constraint manifold, covariance in its
//!   tangent coordinates ([`ConstraintManifold`], `J = Q_2` of Eq. 6).
//! - Prediction (unscented Eqs. 13-14): every sigma point is integrated
//!   through Maggi's ODE (Eq. 9) over one sample `Ts` with the command
//!   actually applied held constant (zero-order hold), by a fixed number of
//!   classical Runge-Kutta steps ([`super::fixed_step::rk4`]), and projected
//!   onto the constraints; so every sigma point satisfies the constraints on
//!   position and velocity level.
//! - Process noise ([`ProcessNoise`]).
//! - Correction (unscented Eqs. 15-17): the measurement function sees
//!   `(y, y', y'', lambda, u)` of each sigma point ([`MeasurementPoint`]),
//!   with `y''` from Eq. 9 and the reaction forces `lambda` from Eq. 19,
//!   `lambda = R_1^{-1} Q_1^T (M y'' - q - B u)`, so measured reaction forces
//!   (the cable tensions of the robot) enter like any other sensor.

use nalgebra::{DMatrix, DVector};

use super::error::UkfError;
use super::filter::{Innovation, MeasurementPrediction, Ukf};
use super::fixed_step::rk4;
use super::manifold::ConstraintManifold;
use super::state_space::StateSpace;
use super::unscented::SigmaParams;
use crate::maggi::{self, project_onto_manifold};
use crate::model::MultibodyModel;

/// The process-noise model, in the tangent coordinates `[xi, eta]`.
#[derive(Clone, Debug, PartialEq)]
pub enum ProcessNoise {
    /// White acceleration noise of spectral density `q` (units of the
    /// coordinates squared per s^3) in each of the `n` tangent directions,
    /// integrated exactly over one sample:
    /// `Q = q [[Ts^3/3, Ts^2/2], [Ts^2/2, Ts]] (x) I_n`.
    /// Isotropic in the tangent space, so it does not depend on which
    /// orthonormal basis `J` the QR decomposition returns.
    WhiteAcceleration(f64),
    /// A fixed covariance (`2n x 2n`) in the tangent coordinates.
    Covariance(DMatrix<f64>),
}

impl ProcessNoise {
    /// The covariance `Q` added per sample of length `ts` for `n` degrees
    /// of freedom.
    pub fn covariance(&self, ts: f64, n: usize) -> DMatrix<f64> {
        match self {
            ProcessNoise::WhiteAcceleration(q) => {
                let mut m = DMatrix::zeros(2 * n, 2 * n);
                for i in 0..n {
                    m[(i, i)] = q * ts.powi(3) / 3.0;
                    m[(i, n + i)] = q * ts.powi(2) / 2.0;
                    m[(n + i, i)] = q * ts.powi(2) / 2.0;
                    m[(n + i, n + i)] = q * ts;
                }
                m
            }
            ProcessNoise::Covariance(m) => m.clone(),
        }
    }
}

/// Settings of the DAE observer.
#[derive(Clone, Debug, PartialEq)]
pub struct DaeObserverSettings {
    /// Sample time `Ts` (s).
    pub ts: f64,
    /// Runge-Kutta steps per sample.
    pub substeps: usize,
    /// Sigma-point parameters.
    pub sigma: SigmaParams,
    /// Process noise.
    pub process_noise: ProcessNoise,
    /// Target of the projection onto the constraints (m).
    pub projection_tol: f64,
}

impl Default for DaeObserverSettings {
    fn default() -> Self {
        Self {
            ts: 0.01,
            substeps: 1,
            sigma: SigmaParams::default(),
            process_noise: ProcessNoise::WhiteAcceleration(1e-3),
            projection_tol: 1e-12,
        }
    }
}

/// What a measurement function sees at one sigma point.
#[derive(Clone, Copy, Debug)]
pub struct MeasurementPoint<'a> {
    /// Positions `y`.
    pub y: &'a DVector<f64>,
    /// Velocities `y'`.
    pub yd: &'a DVector<f64>,
    /// Accelerations `y''` (Eq. 9).
    pub ydd: &'a DVector<f64>,
    /// Reaction forces `lambda` (Eq. 19).
    pub lambda: &'a DVector<f64>,
    /// The input acting at the instant of the measurement.
    pub u: &'a DVector<f64>,
}

/// The DAE unscented Kalman filter of a multibody model.
#[derive(Clone, Debug)]
pub struct DaeObserver<M: MultibodyModel + Clone> {
    model: M,
    settings: DaeObserverSettings,
    q: DMatrix<f64>,
    ukf: Ukf<ConstraintManifold<M>>,
}

impl<M: MultibodyModel + Clone> DaeObserver<M> {
    /// Start at `(y0, y0')` (projected onto the constraints) with the
    /// covariance `p0` in tangent coordinates (`2n x 2n`).
    pub fn new(
        model: M,
        y0: &DVector<f64>,
        yd0: &DVector<f64>,
        p0: DMatrix<f64>,
        settings: DaeObserverSettings,
    ) -> Result<Self, UkfError> {
        if !(settings.ts.is_finite() && settings.ts > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "Ts",
                reason: format!("must be a positive finite time, got {}", settings.ts),
            });
        }
        if !(settings.projection_tol.is_finite() && settings.projection_tol > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "projection_tol",
                reason: format!("must be positive, got {}", settings.projection_tol),
            });
        }
        if let ProcessNoise::WhiteAcceleration(q) = settings.process_noise {
            if !(q.is_finite() && q >= 0.0) {
                return Err(UkfError::InvalidSetting {
                    name: "process_noise",
                    reason: format!("must be a finite number >= 0, got {q}"),
                });
            }
        }
        let ny = model.n_coords();
        for (what, v) in [("initial positions", y0), ("initial velocities", yd0)] {
            if v.len() != ny {
                return Err(UkfError::Dimension {
                    what,
                    expected: ny,
                    got: v.len(),
                });
            }
        }
        let (mut y, mut yd) = (y0.clone(), yd0.clone());
        project_onto_manifold(&model, &mut y, &mut yd, settings.projection_tol)?;
        let q = settings.process_noise.covariance(settings.ts, model.dof());
        let space = ConstraintManifold::new(model.clone(), settings.projection_tol);
        if q.nrows() != space.tangent_dim() || q.ncols() != space.tangent_dim() {
            return Err(UkfError::Dimension {
                what: "process noise covariance",
                expected: space.tangent_dim(),
                got: q.nrows(),
            });
        }
        let ukf = Ukf::new(space, settings.sigma, maggi::join(&y, &yd), p0)?;
        Ok(Self {
            model,
            settings,
            q,
            ukf,
        })
    }

    /// The model.
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The settings.
    pub fn settings(&self) -> &DaeObserverSettings {
        &self.settings
    }

    /// The filter (mean, covariance, weights).
    pub fn filter(&self) -> &Ukf<ConstraintManifold<M>> {
        &self.ukf
    }

    /// The process-noise covariance added per sample.
    pub fn process_noise_covariance(&self) -> &DMatrix<f64> {
        &self.q
    }

    /// The estimate `[y, y']`.
    pub fn mean(&self) -> &DVector<f64> {
        self.ukf.mean()
    }

    /// The covariance in tangent coordinates at the estimate.
    pub fn covariance(&self) -> &DMatrix<f64> {
        self.ukf.covariance()
    }

    /// The estimate split into `(y, y')`.
    pub fn estimate(&self) -> (DVector<f64>, DVector<f64>) {
        maggi::split(self.ukf.mean())
    }

    /// Replace mean and covariance (restoring a saved state; no projection,
    /// so a saved state comes back bit for bit).
    pub fn set_state(&mut self, x: DVector<f64>, p: DMatrix<f64>) -> Result<(), UkfError> {
        self.ukf.set_state(x, p)
    }

    /// One sample of the model from `x = [y, y']` under the held input `u`:
    /// fixed-step RK4 on Eq. 9, then projection onto the constraints.
    pub fn propagate(&self, x: &DVector<f64>, u: &DVector<f64>) -> Result<DVector<f64>, UkfError> {
        propagate(&self.model, &self.settings, x, u)
    }

    /// Prediction over one sample with the command `u` that is actually
    /// applied during it.
    pub fn predict(&mut self, u: &DVector<f64>) -> Result<(), UkfError> {
        if u.len() != self.model.n_inputs() {
            return Err(UkfError::Dimension {
                what: "input",
                expected: self.model.n_inputs(),
                got: u.len(),
            });
        }
        let (model, settings) = (&self.model, &self.settings);
        self.ukf
            .predict(|x| propagate(model, settings, x, u), &self.q)
    }

    /// Correction with the measurement `z`, its noise covariance `r` and
    /// the measurement function `h`; `u` is the input acting at the instant
    /// of the measurement (it enters `y''` and `lambda`).
    pub fn update<H>(
        &mut self,
        u: &DVector<f64>,
        z: &DVector<f64>,
        r: &DMatrix<f64>,
        h: H,
    ) -> Result<Innovation, UkfError>
    where
        H: FnMut(&MeasurementPoint) -> DVector<f64>,
    {
        let mp = self.predict_measurement(u, z, r, h)?;
        self.ukf.correct(&mp, None)
    }

    /// The measurement predicted at the current estimate (see
    /// [`Ukf::predict_measurement`]), to be gated and then applied by
    /// [`DaeObserver::correct`].
    pub fn predict_measurement<H>(
        &self,
        u: &DVector<f64>,
        z: &DVector<f64>,
        r: &DMatrix<f64>,
        mut h: H,
    ) -> Result<MeasurementPrediction, UkfError>
    where
        H: FnMut(&MeasurementPoint) -> DVector<f64>,
    {
        let model = &self.model;
        let ny = model.n_coords();
        self.ukf.predict_measurement(
            |x| {
                let y = x.rows(0, ny).into_owned();
                let yd = x.rows(ny, ny).into_owned();
                let r = maggi::rhs(model, &y, &yd, u, 0.0);
                Ok(h(&MeasurementPoint {
                    y: &y,
                    yd: &yd,
                    ydd: &r.ydd,
                    lambda: &r.lambda,
                    u,
                }))
            },
            z,
            r,
        )
    }

    /// Applies a measurement predicted by [`DaeObserver::predict_measurement`],
    /// leaving out the components marked in `ignore`.
    pub fn correct(
        &mut self,
        mp: &MeasurementPrediction,
        ignore: Option<&[bool]>,
    ) -> Result<Innovation, UkfError> {
        self.ukf.correct(mp, ignore)
    }
}

fn propagate<M: MultibodyModel>(
    model: &M,
    settings: &DaeObserverSettings,
    x: &DVector<f64>,
    u: &DVector<f64>,
) -> Result<DVector<f64>, UkfError> {
    let x1 = rk4(
        |x| maggi::state_derivative(model, x, u, 0.0),
        x,
        settings.ts,
        settings.substeps,
    );
    if !x1.iter().all(|v| v.is_finite()) {
        return Err(UkfError::NonFinite {
            what: "propagated sigma point",
        });
    }
    let (mut y, mut yd) = maggi::split(&x1);
    project_onto_manifold(model, &mut y, &mut yd, settings.projection_tol)?;
    Ok(maggi::join(&y, &yd))
}
