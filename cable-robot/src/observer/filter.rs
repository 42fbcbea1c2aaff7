//! The cable robot's observer: the DAE unscented Kalman filter
//! ([`crate::ukf::DaeObserver`], paper Eqs. 13-19) on the full model with
//! the eight sensors of the model (docs/model.md).
//!
//! Measurement model, in [`SensorReadings`] order:
//! `z = [s, l1, l2, lambda_1, lambda_2, acc_x, acc_z, omega]`, with the
//! tensions from Eq. 19, `lambda = R_1^{-1} Q_1^T (M y'' - q - B u)`, and
//! the IMU's specific force from the accelerations of Eq. 9
//! ([`sensors::imu`]); `R = diag(sigma^2)` from [`SensorSigmas`]. The force
//! sensors can be left out (`use_force_sensors = false`) to show their value.
//!
//! Timing: `step(u, z)` predicts over one sample with the command `u` held
//! during it and then corrects with the readings taken at the end of the
//! sample, evaluated with the same `u` (the plant's outputs at that instant
//! are computed with the input held over the step that ends there).

use nalgebra::{SMatrix, SVector};
use short_float::Short;

use crate::model::CableRobot;
use crate::sensors::{self, SensorReadings, SensorSigmas};
use mbs_numerics::lqr::ModelSizes;
use mbs_numerics::maggi;
use mbs_numerics::ukf::{
    DaeObserver, DaeObserverSettings, Innovation, MeasurementPoint, MeasurementPrediction,
    ProcessNoise, SigmaParams, UkfError,
};

/// Number of tangent coordinates of the full model, `2 n` with `n = 4`.
pub const TANGENT_DIM: usize = <CableRobot as ModelSizes>::NT;
/// Length of `[y, y']`.
pub const STATE_DIM: usize = <CableRobot as ModelSizes>::NX;
/// Sensor signals, [`SensorReadings`] order.
pub const SENSOR_COUNT: usize = 8;
/// The force sensors in [`SensorReadings`] order.
pub const FORCE_SENSORS: [usize; 2] = [3, 4];

/// The DAE filter of the full model: 6 coordinates, 2 constraints, 3
/// inputs, 4 degrees of freedom, 12 states, 8 tangent coordinates and 17
/// sigma points.
pub type FullDaeObserver = DaeObserver<
    CableRobot,
    { <CableRobot as ModelSizes>::NY },
    { <CableRobot as ModelSizes>::NC },
    { <CableRobot as ModelSizes>::NU },
    { <CableRobot as ModelSizes>::N },
    STATE_DIM,
    TANGENT_DIM,
    { 2 * TANGENT_DIM + 1 },
>;
/// One correction's innovation, all eight sensors.
pub type SensorInnovation = Innovation<SENSOR_COUNT>;
/// One correction's predicted readings.
pub type SensorPrediction = MeasurementPrediction<TANGENT_DIM, SENSOR_COUNT>;

/// Tuning of the cable robot's observer.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObserverSettings {
    /// Sample time `Ts` (s).
    pub ts: f64,
    /// RK4 steps per sample.
    pub substeps: usize,
    /// Sigma-point spread (see [`SigmaParams`]).
    pub alpha: f64,
    /// Distribution parameter (2 for a Gaussian).
    pub beta: f64,
    /// Secondary scaling.
    pub kappa: f64,
    /// Spectral density `q` of the white acceleration noise in each tangent
    /// direction (m^2/s^3, [`ProcessNoise::WhiteAcceleration`]).
    pub process_noise: f64,
    /// The sensors' noise model.
    pub sigmas: SensorSigmas,
    /// Use the cable force sensors.
    pub use_force_sensors: bool,
    /// Initial standard deviation of each tangent position coordinate (m).
    pub init_sigma_position: f64,
    /// Initial standard deviation of each tangent velocity coordinate (m/s).
    pub init_sigma_velocity: f64,
}

impl Default for ObserverSettings {
    fn default() -> Self {
        let sigma = SigmaParams::default();
        Self {
            ts: 0.01,
            substeps: 1,
            alpha: sigma.alpha,
            beta: sigma.beta,
            kappa: sigma.kappa,
            process_noise: 1e-3,
            sigmas: SensorSigmas::default(),
            use_force_sensors: true,
            init_sigma_position: 0.1,
            init_sigma_velocity: 0.1,
        }
    }
}

impl ObserverSettings {
    /// Refuse settings that cannot work, naming the setting by its field.
    pub fn validate(&self) -> Result<(), UkfError> {
        let s = &self.sigmas;
        let positive: [(&'static str, f64); 7] = [
            ("ts", self.ts),
            ("sigmas.encoder", s.encoder),
            ("sigmas.acc", s.acc),
            ("sigmas.gyro", s.gyro),
            ("init_sigma_position", self.init_sigma_position),
            ("init_sigma_velocity", self.init_sigma_velocity),
            (
                "sigmas.force",
                if self.use_force_sensors { s.force } else { 1.0 },
            ),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(UkfError::InvalidSetting {
                    name,
                    reason: format!("must be a positive finite number, got {}", Short(v)),
                });
            }
        }
        if !(self.process_noise.is_finite() && self.process_noise >= 0.0) {
            return Err(UkfError::InvalidSetting {
                name: "process_noise",
                reason: format!("must be a finite number >= 0, got {}", self.process_noise),
            });
        }
        if self.substeps == 0 {
            return Err(UkfError::InvalidSetting {
                name: "substeps",
                reason: "must be at least 1".into(),
            });
        }
        Ok(())
    }

    /// The sigma-point parameters.
    pub fn sigma_params(&self) -> SigmaParams {
        SigmaParams {
            alpha: self.alpha,
            beta: self.beta,
            kappa: self.kappa,
        }
    }

    /// Which of the eight sensors ([`SensorReadings::to_array`] order) the
    /// filter never uses: the force sensors when `use_force_sensors` is
    /// off. They are left out of every correction exactly as if they were
    /// not measured ([`mbs_numerics::ukf::Ukf::correct`]).
    pub fn unused(&self) -> [bool; SENSOR_COUNT] {
        let mut m = [false; SENSOR_COUNT];
        if !self.use_force_sensors {
            m[FORCE_SENSORS[0]] = true;
            m[FORCE_SENSORS[1]] = true;
        }
        m
    }

    /// Measurement noise covariance `R = diag(sigma^2)`; an unused sensor
    /// gets variance 1 (it is masked out of every correction).
    pub fn measurement_noise(&self) -> SMatrix<f64, SENSOR_COUNT, SENSOR_COUNT> {
        let s = &self.sigmas;
        let all = [
            s.encoder, s.encoder, s.encoder, s.force, s.force, s.acc, s.acc, s.gyro,
        ];
        let unused = self.unused();
        SMatrix::from_fn(|i, j| match (i == j, unused[i]) {
            (false, _) => 0.0,
            (true, true) => 1.0,
            (true, false) => all[i] * all[i],
        })
    }

    /// Initial covariance, isotropic in the position and in the velocity
    /// tangent coordinates.
    pub fn initial_covariance(&self) -> SMatrix<f64, TANGENT_DIM, TANGENT_DIM> {
        let n = TANGENT_DIM / 2;
        let mut p = SMatrix::zeros();
        for i in 0..n {
            p[(i, i)] = self.init_sigma_position.powi(2);
            p[(n + i, n + i)] = self.init_sigma_velocity.powi(2);
        }
        p
    }
}

/// Everything that determines the observer's future.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObserverState {
    /// The estimate `[y, y']` (12).
    pub mean: Vec<f64>,
    /// The covariance in tangent coordinates, column major (8 x 8).
    pub covariance: Vec<f64>,
    /// The last command applied (3), used for the estimated tensions.
    pub u_last: Vec<f64>,
    /// Samples processed.
    pub steps: u64,
}

/// The DAE unscented Kalman filter of the full cable robot with its sensors.
#[derive(Clone, Debug)]
pub struct CableRobotObserver {
    settings: ObserverSettings,
    r: SMatrix<f64, SENSOR_COUNT, SENSOR_COUNT>,
    unused: [bool; SENSOR_COUNT],
    dae: FullDaeObserver,
    u_last: SVector<f64, 3>,
    steps: u64,
    last_innovation: Option<SensorInnovation>,
}

impl CableRobotObserver {
    /// Start at the estimate `(y0, y0')` (projected onto the constraints)
    /// with the initial covariance of `settings`.
    pub fn new(
        model: CableRobot,
        y0: &SVector<f64, 6>,
        yd0: &SVector<f64, 6>,
        settings: ObserverSettings,
    ) -> Result<Self, UkfError> {
        settings.validate()?;
        let dae_settings = DaeObserverSettings {
            ts: settings.ts,
            substeps: settings.substeps,
            sigma: settings.sigma_params(),
            process_noise: ProcessNoise::WhiteAcceleration(settings.process_noise),
            projection_tol: 1e-12,
        };
        let dae = DaeObserver::new(model, y0, yd0, settings.initial_covariance(), dae_settings)?;
        Ok(Self {
            r: settings.measurement_noise(),
            unused: settings.unused(),
            settings,
            dae,
            u_last: SVector::zeros(),
            steps: 0,
            last_innovation: None,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &ObserverSettings {
        &self.settings
    }

    /// The model the observer runs on.
    pub fn model(&self) -> &CableRobot {
        self.dae.model()
    }

    /// The underlying DAE observer.
    pub fn dae(&self) -> &FullDaeObserver {
        &self.dae
    }

    /// Measurement function: the eight sensors at one sigma point.
    fn measure(model: &CableRobot, pt: &MeasurementPoint<6, 2, 3>) -> SVector<f64, SENSOR_COUNT> {
        SVector::from(sensors::exact_readings(&model.p, pt.y, pt.yd, pt.ydd, pt.lambda).to_array())
    }

    /// The readings as the filter's measurement vector; a sensor the
    /// filter does not use reads 0 (whatever it sent).
    pub fn measurement_vector(&self, z: &SensorReadings) -> SVector<f64, SENSOR_COUNT> {
        let mut v = SVector::from(z.to_array());
        for (x, &off) in v.iter_mut().zip(&self.unused) {
            if off {
                *x = 0.0;
            }
        }
        v
    }

    /// Predict over one sample with the command `u_applied` held during it,
    /// then correct with the readings at its end.
    pub fn step(
        &mut self,
        u_applied: &SVector<f64, 3>,
        z: &SensorReadings,
    ) -> Result<(), UkfError> {
        self.predict(u_applied)?;
        self.update(u_applied, z)?;
        self.steps += 1;
        Ok(())
    }

    /// Prediction alone (Eqs. 13-14 in unscented form).
    pub fn predict(&mut self, u_applied: &SVector<f64, 3>) -> Result<(), UkfError> {
        self.dae.predict(u_applied)?;
        self.u_last = *u_applied;
        Ok(())
    }

    /// Correction alone (Eqs. 15-17) with the readings `z` taken while `u`
    /// acts.
    pub fn update(&mut self, u: &SVector<f64, 3>, z: &SensorReadings) -> Result<(), UkfError> {
        let mp = self.predict_measurement(u, z)?;
        self.correct(u, &mp, &[false; SENSOR_COUNT])
    }

    /// The readings the filter expects at its estimate under `u`, against
    /// the readings `z` (the first half of the correction, for gating).
    pub fn predict_measurement(
        &self,
        u: &SVector<f64, 3>,
        z: &SensorReadings,
    ) -> Result<SensorPrediction, UkfError> {
        let zv = self.measurement_vector(z);
        if !zv.iter().all(|v| v.is_finite()) {
            return Err(UkfError::NonFinite {
                what: "sensor reading",
            });
        }
        let model = self.dae.model();
        self.dae
            .predict_measurement(u, &zv, &self.r, |pt| Self::measure(model, pt))
    }

    /// Applies a measurement predicted by
    /// [`CableRobotObserver::predict_measurement`] under the same `u`,
    /// leaving out the sensors ([`SensorReadings`] order) marked in
    /// `ignore` and those the settings do not use.
    pub fn correct(
        &mut self,
        u: &SVector<f64, 3>,
        mp: &SensorPrediction,
        ignore: &[bool; SENSOR_COUNT],
    ) -> Result<(), UkfError> {
        let mask: [bool; SENSOR_COUNT] = std::array::from_fn(|i| ignore[i] || self.unused[i]);
        let inn = self
            .dae
            .correct(mp, mask.contains(&true).then_some(&mask))?;
        self.u_last = *u;
        self.last_innovation = Some(inn);
        Ok(())
    }

    /// The estimate `(y, y')`.
    pub fn estimate(&self) -> (SVector<f64, 6>, SVector<f64, 6>) {
        self.dae.estimate()
    }

    /// The covariance in tangent coordinates at the estimate (8 x 8).
    pub fn covariance(&self) -> &SMatrix<f64, TANGENT_DIM, TANGENT_DIM> {
        self.dae.covariance()
    }

    /// Estimated cable tensions (Eq. 19 at the estimate under the last
    /// command).
    pub fn tensions(&self) -> [f64; 2] {
        let (y, yd) = self.estimate();
        let r = maggi::rhs(self.dae.model(), &y, &yd, &self.u_last, 0.0);
        [r.lambda[0], r.lambda[1]]
    }

    /// Estimated sway angle (rad, [`sensors::sway_angle`]).
    pub fn sway(&self) -> f64 {
        sensors::sway_angle(&self.dae.model().p, &self.estimate().0)
    }

    /// The innovation of the last correction (zero for the sensors left
    /// out).
    pub fn last_innovation(&self) -> Option<&SensorInnovation> {
        self.last_innovation.as_ref()
    }

    /// Samples processed by [`CableRobotObserver::step`].
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The complete state, for saving.
    pub fn save_state(&self) -> ObserverState {
        ObserverState {
            mean: self.dae.mean().as_slice().to_vec(),
            covariance: self.dae.covariance().as_slice().to_vec(),
            u_last: self.u_last.as_slice().to_vec(),
            steps: self.steps,
        }
    }

    /// Restore a state saved by [`CableRobotObserver::save_state`]; the
    /// observer then continues bit for bit as the saved one would have.
    pub fn restore_state(&mut self, s: &ObserverState) -> Result<(), UkfError> {
        let sizes = [
            ("saved estimate", STATE_DIM, s.mean.len()),
            (
                "saved covariance",
                TANGENT_DIM * TANGENT_DIM,
                s.covariance.len(),
            ),
            ("saved command", 3, s.u_last.len()),
        ];
        for (what, expected, got) in sizes {
            if expected != got {
                return Err(UkfError::Dimension {
                    what,
                    expected,
                    got,
                });
            }
        }
        let x = SVector::from_column_slice(&s.mean);
        let p = SMatrix::from_column_slice(&s.covariance);
        self.dae.set_state(x, p)?;
        self.u_last = SVector::from_column_slice(&s.u_last);
        self.steps = s.steps;
        self.last_innovation = None;
        Ok(())
    }
}
