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

use nalgebra::{SMatrix, SVector};

use super::error::UkfError;
use super::filter::{Innovation, MeasurementPrediction, Ukf};
use super::fixed_step::rk4;
use super::manifold::ConstraintManifold;
use super::unscented::SigmaParams;
use crate::maggi::{self, project_onto_manifold, project_onto_manifold_with, QrProjection};
use crate::model::{check_sizes, MultibodyModel};

/// A restored mean may be off the constraints by this much of its
/// coordinates and velocities (the projections leave about 1e-15 of them).
pub const RESTORED_RESIDUAL: f64 = 1e-9;

/// The process-noise model, in the tangent coordinates `[xi, eta]`.
#[derive(Clone, Debug, PartialEq)]
pub enum ProcessNoise<const NT: usize> {
    /// White acceleration noise of spectral density `q` (units of the
    /// coordinates squared per s^3) in each of the `n` tangent directions,
    /// integrated exactly over one sample:
    /// `Q = q [[Ts^3/3, Ts^2/2], [Ts^2/2, Ts]] (x) I_n`.
    /// Isotropic in the tangent space, so it does not depend on which
    /// orthonormal basis `J` the QR decomposition returns.
    WhiteAcceleration(f64),
    /// A fixed covariance in the tangent coordinates.
    Covariance(SMatrix<f64, NT, NT>),
}

impl<const NT: usize> ProcessNoise<NT> {
    /// The covariance `Q` added per sample of length `ts`.
    pub fn covariance(&self, ts: f64) -> SMatrix<f64, NT, NT> {
        match self {
            ProcessNoise::WhiteAcceleration(q) => {
                let n = NT / 2;
                let mut m = SMatrix::<f64, NT, NT>::zeros();
                for i in 0..n {
                    m[(i, i)] = q * ts.powi(3) / 3.0;
                    m[(i, n + i)] = q * ts.powi(2) / 2.0;
                    m[(n + i, i)] = q * ts.powi(2) / 2.0;
                    m[(n + i, n + i)] = q * ts;
                }
                m
            }
            ProcessNoise::Covariance(m) => *m,
        }
    }
}

/// Settings of the DAE observer.
#[derive(Clone, Debug, PartialEq)]
pub struct DaeObserverSettings<const NT: usize> {
    /// Sample time `Ts` (s).
    pub ts: f64,
    /// Runge-Kutta steps per sample.
    pub substeps: usize,
    /// Sigma-point parameters.
    pub sigma: SigmaParams,
    /// Process noise.
    pub process_noise: ProcessNoise<NT>,
    /// Target of the projection onto the constraints (m).
    pub projection_tol: f64,
}

impl<const NT: usize> Default for DaeObserverSettings<NT> {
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
pub struct MeasurementPoint<'a, const NY: usize, const NC: usize, const NU: usize> {
    /// Positions `y`.
    pub y: &'a SVector<f64, NY>,
    /// Velocities `y'`.
    pub yd: &'a SVector<f64, NY>,
    /// Accelerations `y''` (Eq. 9).
    pub ydd: &'a SVector<f64, NY>,
    /// Reaction forces `lambda` (Eq. 19).
    pub lambda: &'a SVector<f64, NC>,
    /// The input acting at the instant of the measurement.
    pub u: &'a SVector<f64, NU>,
}

/// The DAE unscented Kalman filter of a multibody model with `NY`
/// coordinates, `NC` constraints and `NU` inputs: `N = NY - NC`,
/// `NX = 2 NY`, `NT = 2 N` tangent coordinates and `NS = 2 NT + 1` sigma
/// points, all on the stack.
#[derive(Clone, Debug)]
pub struct DaeObserver<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NS: usize,
> {
    model: M,
    settings: DaeObserverSettings<NT>,
    q: SMatrix<f64, NT, NT>,
    ukf: Ukf<ConstraintManifold<M, NY, NC, NU, N, NX, NT>, NX, NT, NS>,
}

impl<
        M: MultibodyModel<NY, NC, NU> + Clone,
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NS: usize,
    > DaeObserver<M, NY, NC, NU, N, NX, NT, NS>
{
    /// Start at `(y0, y0')` (projected onto the constraints) with the
    /// covariance `p0` in tangent coordinates.
    pub fn new(
        model: M,
        y0: &SVector<f64, NY>,
        yd0: &SVector<f64, NY>,
        p0: SMatrix<f64, NT, NT>,
        settings: DaeObserverSettings<NT>,
    ) -> Result<Self, UkfError> {
        const { check_sizes(NY, NC, N, NX, NT) };
        if !(settings.ts.is_finite() && settings.ts > 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "ts",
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
        let (mut y, mut yd) = (*y0, *yd0);
        project_onto_manifold(&model, &mut y, &mut yd, settings.projection_tol)?;
        let q = settings.process_noise.covariance(settings.ts);
        let space = ConstraintManifold::new(model.clone(), settings.projection_tol);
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
    pub fn settings(&self) -> &DaeObserverSettings<NT> {
        &self.settings
    }

    /// The filter (mean, covariance, weights).
    pub fn filter(&self) -> &Ukf<ConstraintManifold<M, NY, NC, NU, N, NX, NT>, NX, NT, NS> {
        &self.ukf
    }

    /// The process-noise covariance added per sample.
    pub fn process_noise_covariance(&self) -> &SMatrix<f64, NT, NT> {
        &self.q
    }

    /// The estimate `[y, y']`.
    pub fn mean(&self) -> &SVector<f64, NX> {
        self.ukf.mean()
    }

    /// The covariance in tangent coordinates at the estimate.
    pub fn covariance(&self) -> &SMatrix<f64, NT, NT> {
        self.ukf.covariance()
    }

    /// The estimate split into `(y, y')`.
    pub fn estimate(&self) -> (SVector<f64, NY>, SVector<f64, NY>) {
        maggi::split(self.ukf.mean())
    }

    /// Replace mean and covariance (restoring a saved state; no projection,
    /// so a saved state comes back bit for bit). The mean must satisfy the
    /// constraints as the filter leaves it: residuals on position and
    /// velocity level within [`RESTORED_RESIDUAL`] of `|y|` and `|y'|`.
    pub fn set_state(
        &mut self,
        x: SVector<f64, NX>,
        p: SMatrix<f64, NT, NT>,
    ) -> Result<(), UkfError> {
        let (y, yd) = maggi::split(&x);
        let position = self.model.constraints(&y).amax();
        let velocity = (self.model.constraint_jacobian(&y) * yd).amax();
        let scale = |v: &SVector<f64, NY>| RESTORED_RESIDUAL * v.amax().max(1.0);
        if !(position <= scale(&y) && velocity <= scale(&yd)) {
            return Err(UkfError::OffConstraints { position, velocity });
        }
        self.ukf.set_state(x, p)
    }

    /// One sample of the model from `x = [y, y']` under the held input `u`:
    /// fixed-step RK4 on Eq. 9, then projection onto the constraints.
    pub fn propagate(
        &self,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> Result<SVector<f64, NX>, UkfError> {
        propagate(&self.model, &self.settings, x, u, None, |_, _| {})
    }

    /// Prediction over one sample with the command `u` that is actually
    /// applied during it.
    pub fn predict(&mut self, u: &SVector<f64, NU>) -> Result<(), UkfError> {
        let (model, settings) = (&self.model, &self.settings);
        let mean = *self.ukf.mean();
        self.ukf.predict_on(
            |space, x| {
                let y = x.fixed_rows::<NY>(0).into_owned();
                // The propagated mean is where the predicted mean's
                // iteration starts: its tangent basis is asked for first.
                let keep = |y1: &SVector<f64, NY>, qr: &QrProjection<f64, NY, NC>| {
                    if x == &mean {
                        space.keep_basis(y1, qr);
                    }
                };
                space.with_retracted(&y, |f| propagate(model, settings, x, u, f, keep))
            },
            &self.q,
        )
    }

    /// Correction with the measurement `z`, its noise covariance `r` and
    /// the measurement function `h`; `u` is the input acting at the instant
    /// of the measurement (it enters `y''` and `lambda`).
    pub fn update<H, const NZ: usize>(
        &mut self,
        u: &SVector<f64, NU>,
        z: &SVector<f64, NZ>,
        r: &SMatrix<f64, NZ, NZ>,
        h: H,
    ) -> Result<Innovation<NZ>, UkfError>
    where
        H: FnMut(&MeasurementPoint<NY, NC, NU>) -> SVector<f64, NZ>,
    {
        let mp = self.predict_measurement(u, z, r, h)?;
        self.ukf.correct(&mp, None)
    }

    /// The measurement predicted at the current estimate (see
    /// [`Ukf::predict_measurement`]), to be gated and then applied by
    /// [`DaeObserver::correct`].
    pub fn predict_measurement<H, const NZ: usize>(
        &self,
        u: &SVector<f64, NU>,
        z: &SVector<f64, NZ>,
        r: &SMatrix<f64, NZ, NZ>,
        mut h: H,
    ) -> Result<MeasurementPrediction<NT, NZ>, UkfError>
    where
        H: FnMut(&MeasurementPoint<NY, NC, NU>) -> SVector<f64, NZ>,
    {
        let model = &self.model;
        self.ukf.predict_measurement_on(
            |space, x| {
                let (y, yd) = maggi::split::<f64, NY, NX>(x);
                let r = space.with_retracted(&y, |f| match f {
                    Some((c, qr)) => {
                        let ctt = model.convective(&y, &yd);
                        maggi::rhs_with(model, &y, &yd, u, 0.0, c, qr, ctt)
                    }
                    None => maggi::rhs(model, &y, &yd, u, 0.0),
                });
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
    pub fn correct<const NZ: usize>(
        &mut self,
        mp: &MeasurementPrediction<NT, NZ>,
        ignore: Option<&[bool; NZ]>,
    ) -> Result<Innovation<NZ>, UkfError> {
        self.ukf.correct(mp, ignore)
    }
}

fn propagate<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const NX: usize,
    const NT: usize,
>(
    model: &M,
    settings: &DaeObserverSettings<NT>,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
    factors: Option<(&SMatrix<f64, NC, NY>, &QrProjection<f64, NY, NC>)>,
    at_end: impl FnOnce(&SVector<f64, NY>, &QrProjection<f64, NY, NC>),
) -> Result<SVector<f64, NX>, UkfError>
where
    M: MultibodyModel<NY, NC, NU>,
{
    // The first stage is at `x` itself, where the factors (if given) are.
    let mut first = factors;
    let x1 = rk4(
        |xs| match first.take() {
            Some((c, qr)) => {
                let (y, yd) = maggi::split::<f64, NY, NX>(xs);
                let ctt = model.convective(&y, &yd);
                maggi::state_derivative_with(model, &y, &yd, u, 0.0, c, qr, ctt)
            }
            None => maggi::state_derivative(model, xs, u, 0.0),
        },
        x,
        settings.ts,
        settings.substeps,
    );
    if !x1.iter().all(|v| v.is_finite()) {
        return Err(UkfError::NonFinite {
            what: "propagated sigma point",
        });
    }
    let (mut y, mut yd) = maggi::split::<f64, NY, NX>(&x1);
    project_onto_manifold_with(model, &mut y, &mut yd, settings.projection_tol, at_end)?;
    Ok(maggi::join(&y, &yd))
}
