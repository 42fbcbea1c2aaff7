//! The observer as a controller needs it, wherever it is wired: started
//! from the first plausible readings, never fed readings no robot can
//! produce, re-started instead of failing, and saying whether its estimate
//! can be acted on.
//!
//! At every sample with readings:
//!
//! 1. Readings no state of the robot can produce ([`implausibility`]) are
//!    never taken: the filter only predicts.
//! 2. Before the first plausible readings (with `init_from_readings`) or
//!    after a filter failure there is no estimate; the first plausible
//!    readings start the filter at the state they imply
//!    ([`hanging_state`]: encoders as read, the platform at rest in the
//!    static equilibrium below them, velocities zero with
//!    `init_sigma_velocity`), and the same readings then correct it through
//!    the regular update, so the IMU and force readings refine the start.
//! 3. Plausible but surprising readings are gated per sensor: a component
//!    whose innovation exceeds [`COMPONENT_GATE`] standard deviations of
//!    its predicted spread is left out of this update (a single wrong
//!    reading is ignored, a sensor that disagrees for good, as force
//!    sensors do when the platform is heavier than the model, is ignored
//!    while it does). When more than half of the sensors in use are left
//!    out, or an encoder has been left out for more than [`MAX_REFUSED`]
//!    samples in a row (the encoders fix the pose; an estimate that keeps
//!    disagreeing with them has drifted), the readings are refused as a
//!    whole; after [`MAX_REFUSED`] refusals in a row the filter is
//!    restarted from the readings instead (the robot is not where the
//!    estimate thinks). The first correction after a (re)start leaves the
//!    force sensors out: the start's wide covariance would let tensions the
//!    model cannot explain (a platform heavier than the model) bend the pose
//!    that the encoders fix.
//! 4. A failure of the filter (lost definiteness, projection not
//!    converging) restarts it from the current readings; with implausible
//!    readings there is then no estimate until plausible ones arrive.
//!
//! The estimate is *valid* when the filter has taken [`SETTLE_SAMPLES`]
//! corrections since it was (re)started from the readings (one, when it
//! started at a state the user gave) and the last correction is at most
//! [`MAX_PREDICTION_TIME`] old (a dropout of the sensors is bridged by the
//! model's prediction for that long).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use mbs_numerics::ukf::UkfError;

use super::filter::{
    CableRobotObserver, ObserverSettings, ObserverState, FORCE_SENSORS, SENSOR_COUNT,
};
use super::readings::{hanging_state, implausibility};
use crate::model::CableRobot;
use crate::sensors::{SensorReadings, SENSORS};

/// Innovation (in standard deviations of its predicted spread) beyond
/// which one sensor's reading is left out of an update.
pub const COMPONENT_GATE: f64 = 5.0;
/// Refusals in a row after which the filter restarts from the readings.
pub const MAX_REFUSED: u32 = 10;
/// Corrections after a (re)start before the estimate counts as valid.
pub const SETTLE_SAMPLES: u32 = 5;
/// Longest time the model's prediction stands in for readings (s).
pub const MAX_PREDICTION_TIME: f64 = 2.0;

/// The encoders (trolley and winches) as outlier bits.
const ENCODER_BITS: u8 = 0b111;

/// Why the filter was (re)started.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Restart {
    /// The first plausible readings.
    FirstReadings,
    /// The readings were refused [`MAX_REFUSED`] times in a row.
    Refused,
    /// The filter failed.
    Failure(String),
}

/// What happened to one sample's readings.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Assessment {
    /// Why no state can produce the readings (they were not taken).
    pub implausible: Option<String>,
    /// Sensors left out of this update as outliers (bit `i`: sensor `i` in
    /// [`SensorReadings`] order).
    pub outliers: u8,
    /// The readings were refused as a whole.
    pub refused: bool,
    /// The filter was (re)started at this sample, and why.
    pub restart: Option<Restart>,
    /// A filter failure at this sample, after which no estimate is left.
    pub lost: Option<String>,
}

impl Assessment {
    /// The names of the sensors left out, `"F1_meas, F2_meas"`.
    pub fn outlier_names(&self) -> String {
        SENSORS
            .iter()
            .enumerate()
            .filter(|(i, _)| self.outliers & (1 << i) != 0)
            .map(|(_, s)| s.name)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The lifecycle of the estimate, serialisable with the FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EstimatorState {
    pub filter: Option<ObserverState>,
    pub corrections: u32,
    pub settle: u32,
    pub refused: u32,
    pub encoders_out: u32,
    pub last_correction: Option<f64>,
}

/// The supervised observer.
#[derive(Clone, Debug)]
pub struct Estimator {
    model: CableRobot,
    settings: ObserverSettings,
    filter: Option<CableRobotObserver>,
    /// Corrections since the last (re)start.
    corrections: u32,
    /// Corrections needed before the estimate is valid: [`SETTLE_SAMPLES`]
    /// after a start from the readings, 1 at the user's start state.
    settle: u32,
    /// Refusals in a row.
    refused: u32,
    /// Samples in a row with an encoder left out as an outlier.
    encoders_out: u32,
    last_correction: Option<f64>,
}

impl Estimator {
    /// Without an estimate until the first plausible readings.
    pub fn from_readings(model: CableRobot, settings: ObserverSettings) -> Result<Self, UkfError> {
        settings.validate()?;
        Ok(Self {
            model,
            settings,
            filter: None,
            corrections: 0,
            settle: SETTLE_SAMPLES,
            refused: 0,
            encoders_out: 0,
            last_correction: None,
        })
    }

    /// Started at a given state (the user's start pose).
    pub fn at(
        model: CableRobot,
        settings: ObserverSettings,
        y0: &SVector<f64, 6>,
        yd0: &SVector<f64, 6>,
    ) -> Result<Self, UkfError> {
        let mut e = Self::from_readings(model, settings)?;
        e.filter = Some(CableRobotObserver::new(model, y0, yd0, settings)?);
        // The user vouches for the start: valid from its first correction.
        e.settle = 1;
        Ok(e)
    }

    /// The filter, when there is an estimate.
    pub fn filter(&self) -> Option<&CableRobotObserver> {
        self.filter.as_ref()
    }

    /// The estimate `(y, y')`, when there is one.
    pub fn estimate(&self) -> Option<(SVector<f64, 6>, SVector<f64, 6>)> {
        self.filter.as_ref().map(|f| f.estimate())
    }

    /// Whether the estimate can be acted on at `t` (see the module
    /// documentation).
    pub fn valid(&self, t: f64) -> bool {
        self.filter.is_some()
            && self.corrections >= self.settle
            && self
                .last_correction
                .is_some_and(|tc| t - tc <= MAX_PREDICTION_TIME + 1e-9)
    }

    /// The prediction over one sample with the command held during it. A
    /// failure leaves no estimate (returned, for the log).
    pub fn predict(&mut self, u_applied: &SVector<f64, 3>) -> Option<String> {
        let f = self.filter.as_mut()?;
        match f.predict(u_applied) {
            Ok(()) => None,
            Err(e) => {
                self.filter = None;
                Some(format!("the prediction failed ({e})"))
            }
        }
    }

    /// The readings `z` at `t`, taken while `u` acts.
    pub fn correct(&mut self, t: f64, u: &SVector<f64, 3>, z: &SensorReadings) -> Assessment {
        let mut a = Assessment::default();
        let s = &self.settings;
        if let Some(why) = implausibility(&self.model.p, &s.sigmas, s.use_force_sensors, z) {
            a.implausible = Some(why);
            return a;
        }
        if self.filter.is_none() {
            let cause = if self.last_correction.is_none() {
                Restart::FirstReadings
            } else {
                Restart::Failure("no estimate after a failure".into())
            };
            if let Err(why) = self.restart(z) {
                a.implausible = Some(why);
                return a;
            }
            a.restart = Some(cause);
        }
        match self.gated_correction(t, u, z) {
            Ok(Gate::Taken(outliers)) => a.outliers = outliers,
            Ok(Gate::Refused(outliers)) => {
                a.outliers = outliers;
                a.refused = true;
                self.refused += 1;
                if self.refused > MAX_REFUSED {
                    a.restart = Some(Restart::Refused);
                    self.restart_and_correct(t, u, z, &mut a);
                }
            }
            Err(e) => {
                a.restart = Some(Restart::Failure(e.to_string()));
                self.restart_and_correct(t, u, z, &mut a);
            }
        }
        a
    }

    fn restart_and_correct(
        &mut self,
        t: f64,
        u: &SVector<f64, 3>,
        z: &SensorReadings,
        a: &mut Assessment,
    ) {
        if let Err(why) = self.restart(z) {
            self.filter = None;
            a.lost = Some(why);
            return;
        }
        // Fresh from the readings, the filter agrees with them.
        match self.gated_correction(t, u, z) {
            Ok(Gate::Taken(outliers)) => a.outliers = outliers,
            Ok(Gate::Refused(outliers)) => {
                a.outliers = outliers;
                a.refused = true;
            }
            Err(e) => {
                self.filter = None;
                a.lost = Some(e.to_string());
            }
        }
    }

    /// The filter at the state the readings imply.
    fn restart(&mut self, z: &SensorReadings) -> Result<(), String> {
        let (y, yd) = hanging_state(&self.model, z)?;
        let f = CableRobotObserver::new(self.model, &y, &yd, self.settings)
            .map_err(|e| format!("the observer cannot start there: {e}"))?;
        self.filter = Some(f);
        self.corrections = 0;
        self.settle = SETTLE_SAMPLES;
        self.refused = 0;
        self.encoders_out = 0;
        Ok(())
    }

    fn gated_correction(
        &mut self,
        t: f64,
        u: &SVector<f64, 3>,
        z: &SensorReadings,
    ) -> Result<Gate, UkfError> {
        let fresh = self.corrections == 0 && self.settle > 1;
        let f = self.filter.as_mut().expect("a filter to correct");
        let mp = f.predict_measurement(u, z)?;
        let unused = f.settings().unused();
        let mut ignore = [false; SENSOR_COUNT];
        let mut outliers = 0u8;
        for sensor in (0..SENSOR_COUNT).filter(|&i| !unused[i]) {
            if fresh && FORCE_SENSORS.contains(&sensor) {
                // The start's wide covariance would let tensions that the
                // model cannot explain (a wrong mass) bend the pose the
                // encoders fix; they join from the next sample, gated.
                ignore[sensor] = true;
                continue;
            }
            let n = mp.normalised(sensor);
            if !(n <= COMPONENT_GATE) {
                ignore[sensor] = true;
                outliers |= 1 << sensor;
            }
        }
        if outliers & ENCODER_BITS != 0 {
            self.encoders_out = self.encoders_out.saturating_add(1);
        } else {
            self.encoders_out = 0;
        }
        let used = unused.iter().filter(|&&x| !x).count();
        let left_out = ignore.iter().filter(|&&x| x).count();
        if 2 * left_out > used || self.encoders_out > MAX_REFUSED {
            return Ok(Gate::Refused(outliers));
        }
        f.correct(u, &mp, &ignore)?;
        self.corrections = self.corrections.saturating_add(1);
        self.refused = 0;
        self.last_correction = Some(t);
        Ok(Gate::Taken(outliers))
    }

    /// Everything that evolves, for saving.
    pub fn save_state(&self) -> EstimatorState {
        EstimatorState {
            filter: self.filter.as_ref().map(|f| f.save_state()),
            corrections: self.corrections,
            settle: self.settle,
            refused: self.refused,
            encoders_out: self.encoders_out,
            last_correction: self.last_correction,
        }
    }

    /// Restores what [`Estimator::save_state`] wrote; the estimator then
    /// continues bit for bit.
    pub fn restore_state(&mut self, s: &EstimatorState) -> Result<(), UkfError> {
        self.filter = match &s.filter {
            None => None,
            Some(fs) => {
                let mut f = match self.filter.take() {
                    Some(f) => f,
                    None => {
                        let y = SVector::from_column_slice(fs.mean.get(..6).unwrap_or(&[0.0; 6]));
                        let yd =
                            SVector::from_column_slice(fs.mean.get(6..12).unwrap_or(&[0.0; 6]));
                        CableRobotObserver::new(self.model, &y, &yd, self.settings)?
                    }
                };
                f.restore_state(fs)?;
                Some(f)
            }
        };
        self.corrections = s.corrections;
        self.settle = s.settle;
        self.refused = s.refused;
        self.encoders_out = s.encoders_out;
        self.last_correction = s.last_correction;
        Ok(())
    }
}

/// The outcome of a gated correction.
enum Gate {
    Taken(u8),
    Refused(u8),
}
