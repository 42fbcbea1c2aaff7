//! The controller behind the FMI layer: build it from the parameters at
//! initialisation, take the samples that fall into each communication
//! step, write the held command and the estimates, and log what the
//! samples meet as quiet conditions (when they start and when they end).

use serde::{Deserialize, Serialize};

use cable_robot::controller::{
    CommandLimits, ControllerConfig, Mode, ReferenceSource, ReferenceSpec, RuntimeState,
    SampleReport, TargetOutcome, TwoDofController, MAX_GRID_SAMPLES,
};
use cable_robot::observer::{ObserverSettings, Restart};
use cable_robot::sensors::SensorReadings;
use cable_robot::{CableRobotParams, SensorSigmas, StartPose, Variant};
use fmi_export::conditions::{Condition, Report};
use fmi_export::inspect::{first_difference, first_non_finite};
use fmi_export::{
    CoSimModel, InstanceContext, Logger, ModelError, ModelInfo, Restored, StateReader, StateWriter,
    Status, Store, Table,
};

use crate::variables::{declare, enumeration_types, Vars};

/// Log categories of the controller's conditions.
pub const LOG_READINGS: &str = "logReadings";
pub const LOG_OBSERVER: &str = "logObserver";
pub const LOG_LIMITS: &str = "logLimits";
/// Category of the design made at run time.
pub const LOG_DESIGN: &str = "logDesign";
pub const LOG_TIMING: &str = "logTiming";

/// The conditions logged when they start and end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Conditions {
    implausible: Condition,
    outliers: Condition,
    refused: Condition,
    restarted: Condition,
    lost: Condition,
    held: Condition,
    saturated: Condition,
    design_failed: Condition,
    /// A step that is neither a multiple nor a divisor of `Ts` was reported.
    warned_step: bool,
}

impl Default for Conditions {
    fn default() -> Self {
        let c = Condition::new(1.0);
        Conditions {
            implausible: c.clone(),
            outliers: c.clone(),
            refused: c.clone(),
            restarted: c.clone(),
            lost: c.clone(),
            held: c.clone(),
            saturated: c.clone(),
            design_failed: c,
            warned_step: false,
        }
    }
}

/// The CableRobotController model.
#[derive(Clone, Debug)]
pub struct Controller {
    vars: Vars,
    ctrl: Option<TwoDofController>,
    conditions: Conditions,
}

/// The controller's configuration from the parameters in the store.
fn config(store: &Store, v: &Vars) -> Result<ControllerConfig, String> {
    let mode = Mode::from_index(store.integer(v.controller)).ok_or_else(|| {
        format!(
            "parameter 'controller' = {} is not a choice",
            store.integer(v.controller)
        )
    })?;
    let variant = Variant::from_index(store.integer(v.model_variant)).ok_or_else(|| {
        format!(
            "parameter 'model_variant' = {} must be 0, 1 or 2",
            store.integer(v.model_variant)
        )
    })?;
    let ts = store.real(v.ts);
    let reference_source = ReferenceSource::from_index(store.integer(v.reference_source))
        .ok_or_else(|| {
            format!(
                "parameter 'reference_source' = {} must be 0 (parameters) or 1 (inputs)",
                store.integer(v.reference_source)
            )
        })?;
    let substeps = store.integer(v.ukf_substeps);
    if substeps < 1 {
        return Err(format!(
            "parameter 'ukf_substeps' = {substeps} must be at least 1"
        ));
    }
    Ok(ControllerConfig {
        mode,
        variant,
        params: v.model.read(store, CableRobotParams::default())?,
        ts,
        t0: store.experiment().start_time,
        t_on: store.real(v.t_on),
        reference: ReferenceSpec {
            z_start: store.reals_array(v.z_start),
            z_end: store.reals_array(v.z_end),
            t_start: store.real(v.t_ref_start),
            duration: store.real(v.t_ref_duration),
        },
        reference_source,
        hold_at_on: store.boolean(v.hold_at_on),
        q: store.reals_array(v.q_lqr),
        r: store.reals_array(v.r_lqr),
        ltv_horizon: store.real(v.ltv_horizon),
        observer: ObserverSettings {
            ts,
            substeps: substeps as usize,
            alpha: store.real(v.ukf_alpha),
            beta: store.real(v.ukf_beta),
            kappa: store.real(v.ukf_kappa),
            process_noise: store.real(v.process_noise),
            sigmas: v.sigmas.read(store, SensorSigmas::default())?,
            use_force_sensors: store.boolean(v.use_force_sensors),
            init_sigma_position: store.real(v.init_sigma_position),
            init_sigma_velocity: store.real(v.init_sigma_velocity),
        },
        init_from_readings: store.boolean(v.init_from_readings),
        start: v.start.read(store, StartPose::default())?,
        limits: CommandLimits {
            u_s_max: store.real(v.u_s_max),
            u_l_max: store.real(v.u_l_max),
        },
    })
}

fn write_outputs(ctrl: &TwoDofController, store: &mut Store, v: &Vars) {
    let o = ctrl.outputs();
    store.set_reals(v.u, &o.u);
    store.set_reals(v.u_ff, &o.u_ff);
    store.set_reals(v.y_est, &o.y_est);
    store.set_reals(v.yd_est, &o.yd_est);
    store.set_reals(v.tensions_est, &o.tensions_est);
    store.set_real(v.phi_est, o.phi_est);
    store.set_reals(v.y_d, &o.y_d);
    store.set_reals(v.yd_d, &o.yd_d);
    store.set_boolean(v.active, o.active);
    store.set_boolean(v.estimate_valid, o.estimate_valid);
    store.set_boolean(v.saturated, o.saturated);
    store.set_boolean(v.moving, o.moving);
}

/// How a condition is logged.
struct Cause {
    category: &'static str,
    what: &'static str,
    /// Logged as a warning (otherwise as information, shown with debug
    /// logging on).
    warning: bool,
}

const IMPLAUSIBLE: Cause = Cause {
    category: LOG_READINGS,
    what: "readings refused as implausible",
    warning: true,
};
const OUTLIERS: Cause = Cause {
    category: LOG_READINGS,
    what: "readings left out as outliers",
    warning: true,
};
const REFUSED: Cause = Cause {
    category: LOG_READINGS,
    what: "readings refused as surprising",
    warning: true,
};
const RESTARTED: Cause = Cause {
    category: LOG_OBSERVER,
    what: "observer restarted from the readings",
    warning: true,
};
const LOST: Cause = Cause {
    category: LOG_OBSERVER,
    what: "observer lost",
    warning: true,
};
const HELD: Cause = Cause {
    category: LOG_OBSERVER,
    what: "estimate not valid, drives held",
    warning: false,
};
const SATURATED: Cause = Cause {
    category: LOG_LIMITS,
    what: "command at its limit",
    warning: true,
};
const DESIGN_FAILED: Cause = Cause {
    category: LOG_DESIGN,
    what: "online design failed, previous gain kept",
    warning: true,
};

fn emit(log: &Logger, cause: &Cause, text: String) {
    if cause.warning {
        log.warning(cause.category, text);
    } else {
        log.info(cause.category, text);
    }
}

/// Logs a condition's report at `t`, if any.
fn note(
    log: &Logger,
    cause: &Cause,
    c: &mut Condition,
    t: f64,
    present: bool,
    detail: impl FnOnce() -> String,
) {
    if let Some(rep) = c.update(t, present) {
        let status = if cause.warning {
            Status::Warning
        } else {
            Status::Ok
        };
        if !log.shown(status, cause.category) {
            // Nobody listens: build no message.
            return;
        }
        let detail = match rep {
            Report::Started { .. } | Report::Repeated { active: true, .. } => detail(),
            _ => String::new(),
        };
        let text = Condition::describe(&rep, cause.what, &detail);
        emit(log, cause, format!("fmi2DoStep: {text}"));
    }
}

impl Conditions {
    /// Logs what the sample at `t` met.
    fn observe(&mut self, t: f64, r: &SampleReport, limits: &CommandLimits, log: &Logger) {
        let a = &r.assessment;
        note(
            log,
            &IMPLAUSIBLE,
            &mut self.implausible,
            t,
            a.implausible.is_some(),
            || {
                format!(
                    "{}; no state of the robot gives them, they are never taken",
                    a.implausible.as_deref().unwrap_or("")
                )
            },
        );
        note(
            log,
            &OUTLIERS,
            &mut self.outliers,
            t,
            a.outliers != 0,
            || {
                format!(
                    "{} beyond {} standard deviations of the prediction",
                    a.outlier_names(),
                    cable_robot::observer::estimator::COMPONENT_GATE
                )
            },
        );
        note(log, &REFUSED, &mut self.refused, t, a.refused, || {
            "more than half of the sensors disagree with the prediction; the estimate is predicted"
                .into()
        });
        let restarted = matches!(a.restart, Some(Restart::Refused | Restart::Failure(_)));
        note(
            log,
            &RESTARTED,
            &mut self.restarted,
            t,
            restarted,
            || match &a.restart {
                Some(Restart::Refused) => "the readings were refused too often in a row".into(),
                Some(Restart::Failure(why)) => format!("the filter failed ({why})"),
                _ => String::new(),
            },
        );
        let lost = a.lost.is_some() || (r.prediction_failed.is_some() && a.restart.is_none());
        note(log, &LOST, &mut self.lost, t, lost, || {
            format!(
                "{}; waiting for plausible readings",
                a.lost
                    .as_deref()
                    .or(r.prediction_failed.as_deref())
                    .unwrap_or("")
            )
        });
        if matches!(a.restart, Some(Restart::FirstReadings)) {
            log.info(
                LOG_OBSERVER,
                format!("fmi2DoStep: observer started from the readings at t = {t:.3} s"),
            );
        }
        note(log, &HELD, &mut self.held, t, r.held, || {
            "the controller commands 0 until the observer has settled".into()
        });
        note(log, &SATURATED, &mut self.saturated, t, r.saturated, || {
            format!(
                "clipped to u_s_max = {} m/s, u_l_max = {} m/s",
                limits.u_s_max, limits.u_l_max
            )
        });
        note(
            log,
            &DESIGN_FAILED,
            &mut self.design_failed,
            t,
            r.design_failed.is_some(),
            || r.design_failed.clone().unwrap_or_default(),
        );
    }

    /// Whether every condition is bookkeeping that samples can leave.
    fn are_consistent(&self) -> bool {
        let fresh = Conditions::default().implausible.min_interval();
        [
            &self.implausible,
            &self.outliers,
            &self.refused,
            &self.restarted,
            &self.lost,
            &self.held,
            &self.saturated,
            &self.design_failed,
        ]
        .iter()
        .all(|c| c.is_consistent() && c.min_interval() == fresh)
    }

    /// At the end of the run: what is still going on.
    fn finish(&mut self, t: f64, log: &Logger) {
        for (c, cause) in [
            (&mut self.implausible, &IMPLAUSIBLE),
            (&mut self.outliers, &OUTLIERS),
            (&mut self.refused, &REFUSED),
            (&mut self.restarted, &RESTARTED),
            (&mut self.lost, &LOST),
            (&mut self.held, &HELD),
            (&mut self.saturated, &SATURATED),
            (&mut self.design_failed, &DESIGN_FAILED),
        ] {
            for rep in c.finish(t) {
                let text = Condition::describe(&rep, cause.what, "");
                emit(log, cause, format!("fmi2Terminate: {text}"));
            }
        }
    }
}

/// Logs what the reference from the inputs met at the sample at `t`: each
/// is a single event (a target, a move), logged when it happens.
fn reference_events(t: f64, r: &SampleReport, log: &Logger) {
    if r.reference_started {
        log.info(
            LOG_DESIGN,
            format!(
                "fmi2DoStep: the reference starts at rest at the estimated pose at t = {t:.3} s"
            ),
        );
    }
    match &r.target {
        Some(TargetOutcome::Refused(why)) => log.warning(
            LOG_DESIGN,
            format!(
                "fmi2DoStep: target (x_p_target, z_p_target, delta_p_target) refused at t = {t:.3} s: {why}; the current target is kept"
            ),
        ),
        // Nobody listening: build no message (no allocation in the sample).
        Some(TargetOutcome::Started { design_seconds }) if log.shown(Status::Ok, LOG_DESIGN) => {
            log.info(
                LOG_DESIGN,
                format!(
                    "fmi2DoStep: a move to the new target starts at t = {t:.3} s (designed in {:.3} ms)",
                    design_seconds * 1e3
                ),
            );
        }
        _ => {}
    }
    if let Some(note) = &r.reference_note {
        log.warning(LOG_DESIGN, format!("fmi2DoStep: {note}"));
    }
}

/// What the FMU state holds.
#[derive(Serialize, Deserialize)]
struct Saved {
    conditions: Conditions,
    controller: Option<(ControllerConfig, RuntimeState)>,
}

impl CoSimModel for Controller {
    type Vars = Vars;
    /// 2: the run-time design (online gain, reference from the inputs).
    const STATE_LAYOUT: u32 = 2;

    fn info() -> ModelInfo {
        let [controller, variant, source] = enumeration_types();
        mbs_fmu::model_info(
            "CableRobotController",
            "Two-degree-of-freedom controller of the planar cable robot: servo-constraint \
             feedforward, LQR on the Maggi/QR projection (LTI, LTV, or designed online at every sample), descriptor LQR after \
             Bender and Laub, ODE LQR in minimal coordinates, and the DAE unscented Kalman \
             filter that uses the cable-force measurements. Samples at t = k Ts, \
             zero-order hold, no direct feedthrough.",
            env!("CARGO_PKG_VERSION"),
        )
        .enumeration_type(controller)
        .enumeration_type(variant)
        .enumeration_type(source)
        .log_category(LOG_READINGS, "Readings refused as implausible or surprising, or left out as outliers: when it starts and when it ends")
        .log_category(LOG_OBSERVER, "Observer start, restarts and losses, and while the estimate is not valid")
        .log_category(LOG_LIMITS, "Commands clipped to u_s_max or u_l_max: when it starts and when it ends")
        .log_category(LOG_TIMING, "Communication steps that are neither multiples nor divisors of Ts")
        .log_category(LOG_DESIGN, "The design at run time: the online design (controller = 5) failing at a sample (when it starts and when it ends); with reference_source = 1 the reference's start, each move to a new target, refused targets and what the inverse model meets on a move")
    }

    fn declare(t: &mut Table) -> Vars {
        declare(t)
    }

    fn instantiate(_ctx: &InstanceContext, vars: &Vars) -> Self {
        Controller {
            vars: vars.clone(),
            ctrl: None,
            conditions: Conditions::default(),
        }
    }

    fn exit_initialization(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        let cfg = config(store, &self.vars).map_err(ModelError::new)?;
        let mut ctrl = TwoDofController::new(cfg).map_err(|e| ModelError::new(e.to_string()))?;
        // Before the first sample the manual command is what is applied.
        ctrl.set_initial_command(store.reals_array(self.vars.manual));
        write_outputs(&ctrl, store, &self.vars);
        self.ctrl = Some(ctrl);
        self.conditions = Conditions::default();
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let v = &self.vars;
        let ctrl = self
            .ctrl
            .as_mut()
            .ok_or_else(|| ModelError::new("fmi2DoStep: the controller is not initialised"))?;
        let ts = ctrl.config().ts;
        let ratio = if h >= ts { h / ts } else { ts / h };
        if (ratio - ratio.round()).abs() > 1e-6 * ratio && !self.conditions.warned_step {
            self.conditions.warned_step = true;
            log.warning(
                LOG_TIMING,
                format!(
                    "fmi2DoStep: communicationStepSize = {h} s is neither a multiple nor a divisor of Ts = {ts} s; \
                     a sample inside a step uses the inputs set at the step's start t = {t} s"
                ),
            );
        }
        let z = SensorReadings::from_array(store.reals_array(v.meas));
        let enable = store.boolean(v.enable);
        let manual = store.reals_array(v.manual);
        let target = store.reals_array(v.target);
        let limits = ctrl.config().limits;
        // Every sample instant t_k in [t, t + h). The plant receives one
        // command per communication step, so only the first sample of a
        // step takes the readings and sets the command; later ones inside
        // the same step advance the filter with that command held.
        let eps = 1e-9 * ts;
        let mut fresh = true;
        while ctrl.next_sample_time() < t + h - eps {
            let tk = ctrl.next_sample_time();
            if tk < t - eps {
                return Err(ModelError::new(format!(
                    "fmi2DoStep: the sample at t = {tk} s was skipped (the step started at t = {t} s)"
                )));
            }
            let readings = fresh.then_some(&z);
            ctrl.sample(tk, readings, enable, manual, &target)
                .map_err(ModelError::new)?;
            if fresh {
                self.conditions.observe(tk, ctrl.report(), &limits, log);
            }
            reference_events(tk, ctrl.report(), log);
            fresh = false;
        }
        write_outputs(ctrl, store, v);
        Ok(())
    }

    fn terminate(&mut self, _store: &mut Store, log: &Logger) {
        if let Some(c) = &self.ctrl {
            let t = c.next_sample_time() - c.config().ts;
            self.conditions.finish(t, log);
        }
    }

    fn reset(&mut self) {
        self.ctrl = None;
        self.conditions = Conditions::default();
    }

    fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError> {
        let saved = Saved {
            conditions: self.conditions.clone(),
            controller: self
                .ctrl
                .as_ref()
                .map(|c| (c.config().clone(), c.save_state())),
        };
        w.put(&saved)
    }

    fn load_state(&mut self, r: &mut StateReader, restored: &Restored) -> Result<(), ModelError> {
        let refuse = |m: String| ModelError::new(format!("FMU state: {m}"));
        let saved: Saved = r.get()?;
        r.finish()?;
        if let Some(bad) = first_non_finite(&saved) {
            return Err(refuse(format!(
                "a non-finite number in the controller's state: {bad}"
            )));
        }
        if !saved.conditions.are_consistent() {
            return Err(refuse("its log bookkeeping is damaged".into()));
        }
        let ctrl = match saved.controller {
            None => None,
            Some((cfg, state)) => Some(self.restored(cfg, &state, restored).map_err(refuse)?),
        };
        self.ctrl = ctrl;
        self.conditions = saved.conditions;
        Ok(())
    }

    /// On the heap the state holds the observer's estimate and covariance
    /// and, for moves to targets from the inputs with LTV gains, the gains
    /// along a move: at most one per sample of the longest table the
    /// configuration makes.
    fn state_budget(&self, restored: &Restored) -> usize {
        let gains = config(restored.store, &self.vars).map_or(0.0, |c| c.grid_samples().0);
        let gains = gains.min(MAX_GRID_SAMPLES as f64) as usize;
        4096 + gains * std::mem::size_of::<[f64; 3 * 12]>()
    }
}

impl Controller {
    /// The controller of a restored state: its configuration the one the
    /// parameters of the state give at initialisation (with the checks made
    /// there), its run-time state one its samples reach by the instance's
    /// time. Refused, this instance's controller stays in place (restored
    /// half-way: the layer restores it again).
    fn restored(
        &mut self,
        cfg: ControllerConfig,
        state: &RuntimeState,
        restored: &Restored,
    ) -> Result<TwoDofController, String> {
        let from_parameters = config(restored.store, &self.vars)?;
        if let Some(d) = first_difference(&from_parameters, &cfg) {
            return Err(format!(
                "the controller's configuration does not follow from the parameters it holds ({d})"
            ));
        }
        // The tables follow from the configuration: rebuild them only when
        // this instance holds another one.
        let reuse = self.ctrl.as_ref().is_some_and(|c| *c.config() == cfg);
        let mut ctrl = match self.ctrl.take() {
            Some(c) if reuse => c,
            other => {
                self.ctrl = other;
                TwoDofController::new(cfg).map_err(|e| e.to_string())?
            }
        };
        let t = restored.time;
        let result = ctrl.restore_state(state).and_then(|()| {
            let (next, ts) = (ctrl.next_sample_time(), ctrl.config().ts);
            if next >= t - 1e-6 * ts && next <= t + ts * (1.0 + 1e-6) {
                Ok(())
            } else {
                Err(format!(
                    "its next sample at t = {next} s does not follow the instance's time t = {t} s"
                ))
            }
        });
        match result {
            Ok(()) => Ok(ctrl),
            Err(e) => {
                if reuse {
                    self.ctrl = Some(ctrl);
                }
                Err(e)
            }
        }
    }
}
