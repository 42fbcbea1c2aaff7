//! The controller between samples: at each sample the supervised observer
//! takes the readings, and the command that holds until the next sample is
//! `u = u_d - K (x_hat - x_d)` (paper Eq. 30 with the paper's `K` negated)
//! while the estimate is valid, 0 (drives hold) while it is not (except
//! for feedforward alone, which needs no estimate), the manual command while
//! the controller is inactive; every command is clipped to the drives'
//! limits.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use short_float::Short;

use super::config::{ControllerConfig, ReferenceSource, MAX_GRID_SAMPLES};
use super::design::{Design, DesignState, TargetOutcome};
use super::error::{ConfigError, Problem, ReferenceNote, SampleError};
use super::outputs::ControllerOutputs;
use super::report::SampleReport;
use crate::model::{consistent_state, idx, CableRobot, Variant};
use crate::observer::readings::hanging_state;
use crate::observer::{Assessment, Estimator, EstimatorState, Restart};
use crate::sensors::{self, SensorReadings};

/// The fixed-trolley design is moved along the rail to the trolley's first
/// estimate when that differs from `s_start` by more than this many
/// encoder standard deviations.
pub const RAIL_SHIFT_SIGMAS: f64 = 10.0;

/// What evolves between samples (the tables follow from the
/// configuration).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RuntimeState {
    pub estimator: EstimatorState,
    pub samples: u64,
    pub latched: Option<[f64; 3]>,
    pub rail_offset: f64,
    pub out: ControllerOutputs,
    /// What of the design changes at run time (online design, reference
    /// from the inputs).
    pub design: Option<DesignState>,
    /// The command the plant applies now (with `command_delay = 1`).
    pub in_plant: [f64; 3],
}

/// The sampled two-degree-of-freedom controller.
#[derive(Clone, Debug)]
pub struct TwoDofController {
    config: ControllerConfig,
    design: Design,
    estimator: Estimator,
    /// Samples taken so far.
    samples: u64,
    /// Outputs latched at `t_on` (when `hold_at_on`).
    latched: Option<[f64; 3]>,
    /// Fixed trolley: where the trolley is along the rail relative to the
    /// `s_start` the design was made at (the design is invariant to the
    /// shift).
    rail_offset: f64,
    out: ControllerOutputs,
    /// The command the plant applies since the last communication point:
    /// with `command_delay = 1` the one of the sample before.
    in_plant: [f64; 3],
    report: SampleReport,
}

fn to_array<const N: usize>(v: &SVector<f64, N>) -> [f64; N] {
    (*v).into()
}

/// A full state moved by `ds` along the rail (trolley and platform).
fn along_rail(y: &SVector<f64, 6>, ds: f64) -> SVector<f64, 6> {
    let mut y = *y;
    y[idx::S] += ds;
    y[idx::XP] += ds;
    y
}

impl RuntimeState {
    /// A bound on what a state of `cfg` holds on the heap: the observer's
    /// estimate and covariance and, for moves to targets from the inputs
    /// with LTV gains, per sample of the longest table the configuration
    /// makes (without `cfg`: none) the table in progress (a tangent point:
    /// its linearisation, about 2.2 kB at the full robot's sizes, and the
    /// sweep's gain) and the finished and spare gains (288 B each).
    pub fn heap_bound(cfg: Option<&ControllerConfig>) -> usize {
        const PER_SAMPLE: usize = 4096 + 3 * std::mem::size_of::<[f64; 3 * 12]>();
        let samples = cfg.map_or(0.0, |c| c.grid_samples().samples);
        let samples = samples.min(MAX_GRID_SAMPLES as f64) as usize;
        4096 + samples * PER_SAMPLE
    }
}

impl TwoDofController {
    /// Check the configuration and compute the feedforward and gain tables.
    pub fn new(config: ControllerConfig) -> Result<Self, ConfigError> {
        config.check()?;
        let design = Design::new(&config, None)?;
        let model = CableRobot::new(config.params);
        let observer = |e| ConfigError::new([], Problem::Observer(e));
        let estimator = if config.init_from_readings {
            Estimator::from_readings(model, config.observer()).map_err(observer)?
        } else {
            let (y0, yd0) = consistent_state(&model, &config.start).map_err(|e| {
                ConfigError::new(ControllerConfig::START_POSE, Problem::StartState(e))
            })?;
            Estimator::at(model, config.observer(), &y0, &yd0).map_err(observer)?
        };
        let mut c = Self {
            config,
            design,
            estimator,
            samples: 0,
            latched: None,
            rail_offset: 0.0,
            out: ControllerOutputs::default(),
            in_plant: [0.0; 3],
            report: SampleReport::default(),
        };
        c.refresh_outputs(c.config.t0);
        Ok(c)
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    pub fn outputs(&self) -> &ControllerOutputs {
        &self.out
    }

    /// What the last sample met.
    pub fn report(&self) -> &SampleReport {
        &self.report
    }

    /// The supervised observer.
    pub fn estimator(&self) -> &Estimator {
        &self.estimator
    }

    /// Samples taken so far.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Time of the next sample.
    pub fn next_sample_time(&self) -> f64 {
        self.config.t0 + self.samples as f64 * self.config.ts
    }

    /// Time of the last sample (one `Ts` before the next; before the first
    /// sample, one `Ts` before `t0`).
    pub fn last_sample_time(&self) -> f64 {
        self.next_sample_time() - self.config.ts
    }

    /// The command before the first sample: the manual one, clipped.
    pub fn initial_command(&self, manual: [f64; 3]) -> [f64; 3] {
        self.config.limits.clip(manual).0
    }

    /// Sets the command that acts until the first sample.
    pub fn set_initial_command(&mut self, manual: [f64; 3]) {
        (self.out.u, self.out.saturated) = self.config.limits.clip(manual);
        self.in_plant = self.out.u;
    }

    /// The desired state of the full model and the feedforward at `t`.
    fn desired_full(&self, t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 3>) {
        let (y, yd, u) = self.design.desired(t);
        (along_rail(&y, self.rail_offset), yd, u)
    }

    fn refresh_outputs(&mut self, t: f64) {
        match self.estimator.filter() {
            Some(f) => {
                let (y, yd) = f.estimate();
                self.out.y_est = to_array(&y);
                self.out.yd_est = to_array(&yd);
                self.out.tensions_est = f.tensions();
                self.out.phi_est = f.sway();
            }
            None => {
                self.out.y_est = [0.0; 6];
                self.out.yd_est = [0.0; 6];
                self.out.tensions_est = [0.0; 2];
                self.out.phi_est = 0.0;
            }
        }
        let (y_d, yd_d, u_ff) = self.desired_full(t);
        self.out.y_d = to_array(&y_d);
        self.out.yd_d = to_array(&yd_d);
        self.out.u_ff = to_array(&u_ff);
    }

    /// Latch the estimated trolley position and cable length: the platform
    /// hanging at rest below them becomes the constant reference.
    fn latch(&mut self, y: &SVector<f64, 6>) -> Result<(), ConfigError> {
        let l = 0.5 * (y[1] + y[2]);
        let z = [y[0], l + self.config.params.h, 0.0];
        self.design = Design::new(&self.config, Some(&z))?;
        self.latched = Some(z);
        Ok(())
    }

    /// One sample at `t`: the observer takes the readings, then the command
    /// that holds until the next sample is set. `None`: no new readings and
    /// no new command (the master exchanges values less often than `Ts`);
    /// the filter only predicts with the command held, so a held reading is
    /// not counted twice.
    ///
    /// `target` is the platform pose `[x_p, z_p, delta_p]` the reference
    /// goes to when it comes from the inputs (ignored otherwise).
    pub fn sample(
        &mut self,
        t: f64,
        z: Option<&SensorReadings>,
        enable: bool,
        manual: [f64; 3],
        target: &[f64; 3],
    ) -> Result<(), SampleError> {
        // The command that acted since the last sample, and the one the
        // master has passed on to the plant at this communication point.
        let (applied, passed) = match self.config.command_delay {
            0 => (self.out.u, self.out.u),
            _ => (self.in_plant, self.out.u),
        };
        let applied = SVector::from(applied);
        if z.is_some() {
            self.in_plant = passed;
        }
        self.report = SampleReport::default();
        if self.samples > 0 {
            self.report.prediction_failed = self.estimator.predict(&applied);
        }
        self.samples += 1;
        let live = self.config.reference_source == ReferenceSource::Inputs;
        if live {
            self.report.reference_note = self.design.advance(t);
        }
        let Some(z) = z else {
            // The outputs stay those of the sample that set the command.
            return Ok(());
        };
        self.report.took_readings = true;
        // Every sensor input exactly 0 at the first sample: not set by the
        // master yet (one that exchanges only after the first step).
        self.report.unset = self.samples == 1 && z.to_array().iter().all(|&v| v == 0.0);
        self.report.assessment = self.correct(t, &applied, &SVector::from(passed), z);
        let first = matches!(self.report.assessment.restart, Some(Restart::FirstReadings));
        if first && self.config.variant == Variant::FixedTrolley {
            if let Some((y, _)) = self.estimator.estimate() {
                // The readings contradict s_start only beyond the encoders' noise.
                let shift = y[idx::S] - self.config.start.s;
                if shift.abs() > RAIL_SHIFT_SIGMAS * self.config.sigmas.encoder {
                    self.rail_offset = shift;
                }
            }
        }
        if live {
            self.follow_targets(t, z, target);
        }
        let active = enable && t >= self.config.t_on - 1e-9 * self.config.ts;
        let valid = self.estimator.valid(t);
        // Feedforward alone needs no estimate.
        let can_act = valid || !self.design.needs_estimate();
        if active && valid && self.config.hold_at_on && self.latched.is_none() {
            let (y, _) = self.estimator.estimate().expect("a valid estimate");
            self.latch(&y).map_err(|latch| SampleError { t, latch })?;
        }
        self.refresh_outputs(t);
        let wanted = match (active, can_act) {
            (true, true) => to_array(&self.command(t, valid)),
            (true, false) => [0.0; 3],
            (false, _) => manual,
        };
        let wanted = if wanted.iter().all(|v| v.is_finite()) {
            wanted
        } else {
            [0.0; 3]
        };
        (self.out.u, self.out.saturated) = self.config.limits.clip(wanted);
        self.out.active = active;
        self.out.estimate_valid = valid;
        self.out.moving = self.design.moving(&self.config, t);
        self.report.held = active && !can_act;
        self.report.saturated = self.out.saturated;
        Ok(())
    }

    /// The readings taken with the command that acted on the plant; with
    /// `command_delay = 1`, when some are outliers under it but fewer under
    /// the command just passed on, taken with that one: a master that reads
    /// the plant's outputs again after setting its new inputs (OMSimulator)
    /// hands over direct-feedthrough readings (forces, IMU) that belong to
    /// the new command, while the motion up to `t` belongs to the old one.
    fn correct(
        &mut self,
        t: f64,
        applied: &SVector<f64, 3>,
        passed: &SVector<f64, 3>,
        z: &SensorReadings,
    ) -> Assessment {
        let fallback = (applied != passed).then(|| self.estimator.clone());
        let a = self.estimator.correct(t, applied, z);
        let Some(mut other) = fallback.filter(|_| a.outliers != 0 || a.refused) else {
            return a;
        };
        let b = other.correct(t, passed, z);
        let misfit = |a: &Assessment| (a.refused, a.outliers.count_ones());
        if misfit(&b) < misfit(&a) {
            self.estimator = other;
            self.report.feedthrough_next = true;
            return b;
        }
        a
    }

    /// Reference from the inputs: started from the first estimate, then
    /// moved to each new target. When the observer starts from these
    /// readings, the reference starts at the pose they imply (the encoders
    /// as read, the platform hanging at rest below them): the same readings'
    /// IMU and forces also see the robot's motion, which a start at rest
    /// must not take for an offset.
    fn follow_targets(&mut self, t: f64, z: &SensorReadings, target: &[f64; 3]) {
        if self.design.waits_for_estimate() {
            self.start_reference(t, z);
        }
        let outcome = self.design.request(&self.config, t, target);
        if outcome != TargetOutcome::Unchanged {
            self.report.target = Some(outcome);
        }
    }

    /// Reference from the inputs: started at the estimate, if there is one.
    fn start_reference(&mut self, t: f64, z: &SensorReadings) {
        let started = matches!(self.report.assessment.restart, Some(Restart::FirstReadings));
        let hanging = started
            .then(|| hanging_state(&CableRobot::new(self.config.params), z).ok())
            .flatten()
            .map(|(y, _)| y);
        if let Some(y) = hanging.or_else(|| self.estimator.estimate().map(|(y, _)| y)) {
            let y = along_rail(&y, -self.rail_offset);
            match self.design.anchor(&self.config, t, &y) {
                Ok(started) => self.report.reference_started = started,
                Err(why) => {
                    self.report.reference_note = Some(ReferenceNote::In(
                        "the reference cannot start at the estimate",
                        Box::new(why),
                    ));
                }
            }
        }
    }

    /// `u = u_d - K (x_hat - x_d)` on the design's coordinates, with the
    /// estimate moved into the design's frame along the rail.
    fn command(&mut self, t: f64, valid: bool) -> SVector<f64, 3> {
        let estimate = self
            .estimator
            .estimate()
            .filter(|_| valid)
            .map(|(y, yd)| (along_rail(&y, -self.rail_offset), yd));
        let (u, failed) = self
            .design
            .command(t, estimate.as_ref().map(|(y, yd)| (y, yd)));
        self.report.design_failed = failed;
        u
    }

    /// The estimated sway angle of a full state (rad).
    pub fn sway_of(&self, y: &SVector<f64, 6>) -> f64 {
        sensors::sway_angle(&self.config.params, y)
    }

    /// The configuration and what evolves between samples: what
    /// [`TwoDofController::resume`] continues from.
    pub fn save(&self) -> (ControllerConfig, RuntimeState) {
        (self.config.clone(), self.save_state())
    }

    /// What evolves between samples.
    pub fn save_state(&self) -> RuntimeState {
        RuntimeState {
            estimator: self.estimator.save_state(),
            samples: self.samples,
            latched: self.latched,
            rail_offset: self.rail_offset,
            out: self.out.clone(),
            design: self.design.save(),
            in_plant: self.in_plant,
        }
    }

    /// Restore what [`TwoDofController::save_state`] wrote; the controller
    /// then continues bit for bit. A state this configuration cannot reach
    /// is refused (see [`TwoDofController::check_reachable`]); the
    /// controller is then left half-restored, to be restored again.
    pub fn restore_state(&mut self, s: &RuntimeState) -> Result<(), String> {
        if s.latched != self.latched {
            self.design =
                Design::new(&self.config, s.latched.as_ref()).map_err(|e| e.to_string())?;
        }
        if let Some(d) = &s.design {
            self.design.restore(d)?;
        }
        self.estimator
            .restore_state(&s.estimator)
            .map_err(|e| e.to_string())?;
        self.latched = s.latched;
        self.samples = s.samples;
        self.rail_offset = s.rail_offset;
        self.out = s.out.clone();
        self.in_plant = s.in_plant;
        self.report = SampleReport::default();
        self.check_reachable()
    }

    /// What samples of this configuration leave: a live reference marched
    /// to the last sample, an LTV gain table along a move on the sample
    /// grid and no longer than the configuration makes.
    fn check_reachable(&self) -> Result<(), String> {
        let ts = self.config.ts;
        let last = self.next_sample_time() - ts;
        let (marched, gains) = self.design.run_time_extent();
        if let Some(t) = marched {
            if !((t - last).abs() <= 1.5 * ts) {
                return Err(format!(
                    "the saved reference has marched to t = {} s, but the last sample was at t = {} s",
                Short(t), Short(last)));
            }
        }
        if let Some((n, dt)) = gains {
            let most = self.config.grid_samples().samples;
            if n == 0 || n as f64 > most || dt.to_bits() != ts.to_bits() {
                return Err(format!(
                    "the saved gain table ({n} gains {} s apart) is not one this configuration makes (at most {}, Ts = {} s apart)",
                Short(dt), Short(most), Short(ts)));
            }
        }
        Ok(())
    }
}
