//! The controller behind the FMI layer: build it from the parameters at
//! initialisation, take the samples that fall into each communication
//! step, write the held command and the estimates, and log what the
//! samples meet ([`crate::conditions`]).

use serde::{Deserialize, Serialize};

use cable_robot::controller::{ControllerConfig, RuntimeState, StepInputs, TwoDofController};
use cable_robot::model::INPUTS;
use cable_robot::sensors::{SensorReadings, SENSORS};
use fmi_export::inspect::{first_difference, first_non_finite};
use fmi_export::{
    time_tolerance, CoSimModel, InstanceContext, Logger, ModelError, ModelInfo, Restored,
    StateReader, StateWriter, Store, Table, Terminal,
};

use crate::conditions::{reference_events, Conditions};
use crate::conditions::{LOG_DESIGN, LOG_LIMITS, LOG_OBSERVER, LOG_READINGS, LOG_TIMING};
use crate::variables::{declare, Vars};

/// The CableRobotController model.
#[derive(Clone, Debug)]
pub struct Controller {
    vars: Vars,
    ctrl: Option<TwoDofController>,
    conditions: Conditions,
}

/// What the FMU state holds.
#[derive(Serialize, Deserialize)]
struct Saved {
    conditions: Conditions,
    controller: Option<(ControllerConfig, RuntimeState)>,
}

impl CoSimModel for Controller {
    type Vars = Vars;
    /// 4: command_delay in the configuration, the command in the plant in the state;
    /// 5: the LTV sweep under way keeps its last point and its trailing hold.
    const STATE_LAYOUT: u32 = 5;

    fn info() -> ModelInfo {
        let info = mbs_fmu::model_info(
            "CableRobotController",
            "Two-degree-of-freedom controller of the planar cable robot: servo-constraint \
             feedforward, LQR on the Maggi/QR projection (LTI, LTV, or designed online at every sample), descriptor LQR after \
             Bender and Laub, ODE LQR in minimal coordinates, and the DAE unscented Kalman \
             filter that uses the cable-force measurements. Samples at t = k Ts, \
             zero-order hold, no direct feedthrough.",
            env!("CARGO_PKG_VERSION"),
        );
        mbs_fmu::with_enumerations::<ControllerConfig>(info)
        .log_category(LOG_READINGS, "Readings refused as implausible or surprising, or left out as outliers: when it starts and when it ends")
        .log_category(LOG_OBSERVER, "Observer start, restarts and losses, and while the estimate is not valid")
        .log_category(LOG_LIMITS, "Commands clipped to u_s_max or u_l_max: when it starts and when it ends")
        .log_category(LOG_TIMING, "Communication steps that are neither multiples nor divisors of Ts")
        // FMI 3.0 terminals, which plug into the plant's.
        .terminal(
            Terminal::new("commands", "_CableRobot.Drives", "The drive commands to the plant")
                .members(INPUTS.iter().map(|q| q.name)),
        )
        .terminal(
            Terminal::new("measurements", "_CableRobot.Sensors", "The plant's sensor signals")
                .members(SENSORS.iter().map(|s| s.name)),
        )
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
        let v = &self.vars;
        let cfg = self.config(store)?;
        let mut ctrl =
            TwoDofController::new(cfg).map_err(|e| ModelError::new(v.config.message(&e)))?;
        // Before the first sample the manual command is what is applied.
        ctrl.set_initial_command(store.reals_array(v.manual));
        v.outputs.write(store, ctrl.outputs());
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
        let Some(ctrl) = self.ctrl.as_mut() else {
            return Err(ModelError::new("the controller is not initialised"));
        };
        if !ctrl.fits(h) && !self.conditions.warned_step {
            self.conditions.warned_step = true;
            let ts = ctrl.config().ts;
            log.warning(
                LOG_TIMING,
                format!(
                    "fmi2DoStep: communicationStepSize = {h} s is neither a multiple nor a divisor of Ts = {ts} s; \
                     a sample inside a step uses the inputs set at the step's start t = {t} s"
                ),
            );
        }
        let inputs = StepInputs {
            readings: SensorReadings::from_array(store.reals_array(v.meas)),
            enable: store.boolean(v.enable),
            manual: store.reals_array(v.manual),
            target: store.reals_array(v.target),
        };
        let conditions = &mut self.conditions;
        let names = &v.config;
        ctrl.step(t, h, time_tolerance(t + h), &inputs, |tk, first, c| {
            if first {
                conditions.observe(tk, c.report(), c.config(), names, log);
            }
            reference_events(tk, c.report(), names, log);
        })
        .map_err(|e| ModelError::new(names.explain(&e)))?; // the layer names the call
        v.outputs.write(store, ctrl.outputs());
        Ok(())
    }

    fn terminate(&mut self, _store: &mut Store, log: &Logger) {
        if let Some(c) = &self.ctrl {
            self.conditions.finish(c.last_sample_time(), log);
        }
    }

    fn reset(&mut self) {
        self.ctrl = None;
        self.conditions = Conditions::default();
    }

    fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError> {
        let saved = Saved {
            conditions: self.conditions.clone(),
            controller: self.ctrl.as_ref().map(TwoDofController::save),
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
        if !saved.conditions.is_consistent() {
            return Err(refuse("its log bookkeeping is damaged".into()));
        }
        // The configuration must be the one the state's parameters give at
        // initialisation (with its checks), the run-time state one its
        // samples reach by the instance's time.
        self.ctrl = match saved.controller {
            None => None,
            Some((cfg, state)) => {
                let held = self.config(restored.store).map_err(refuse)?;
                if let Some(d) = first_difference(&held, &cfg) {
                    return Err(refuse(format!(
                        "the controller's configuration does not follow from the parameters it holds ({d})"
                    )));
                }
                let ctrl = TwoDofController::resume(&mut self.ctrl, cfg, &state, restored.time);
                Some(ctrl.map_err(|e| refuse(self.vars.config.message(&e)))?)
            }
        };
        self.conditions = saved.conditions;
        Ok(())
    }

    /// What [`RuntimeState::heap_bound`] says.
    fn state_budget(&self, restored: &Restored) -> usize {
        RuntimeState::heap_bound(self.config(restored.store).ok().as_ref())
    }
}

impl Controller {
    /// The configuration the parameters in `store` give (the experiment's
    /// start included), before the checks of [`TwoDofController::new`].
    fn config(&self, store: &Store) -> Result<ControllerConfig, String> {
        let mut cfg = self.vars.config.read(store, ControllerConfig::default())?;
        cfg.t0 = store.experiment().start_time;
        Ok(cfg)
    }
}
