//! The controller's behaviour behind the FMI layer: build the controller
//! from the parameters at initialisation, take the samples that fall into
//! each communication step, write the held command and the estimates.

use cable_robot::controller::{ControllerConfig, Mode, ReferenceSpec, TwoDofController};
use cable_robot::observer::ObserverSettings;
use cable_robot::{SensorReadings, Variant};
use fmi_export::{
    CoSimModel, InstanceContext, Logger, ModelError, ModelInfo, StateReader, StateWriter, Store,
    Variable,
};

use crate::variables::*;

/// The CableRobotController model.
#[derive(Clone, Debug, Default)]
pub struct Controller {
    ctrl: Option<TwoDofController>,
    /// A step that is neither a multiple nor a divisor of `Ts` was reported.
    warned_step: bool,
}

fn three(store: &Store, base: u32) -> [f64; 3] {
    [store.real(base), store.real(base + 1), store.real(base + 2)]
}

/// The controller's configuration from the parameters in the store.
fn config(store: &Store) -> Result<ControllerConfig, String> {
    let mode = Mode::from_index(store.integer(CONTROLLER)).ok_or_else(|| {
        format!(
            "parameter 'controller' = {} must be 0 to 4",
            store.integer(CONTROLLER)
        )
    })?;
    let variant = match store.integer(MODEL_VARIANT) {
        0 => Variant::Full,
        1 => Variant::FixedTrolley,
        2 => Variant::Synchronous,
        v => return Err(format!("parameter 'model_variant' = {v} must be 0, 1 or 2")),
    };
    let params = MODEL.read(store)?;
    let sigmas = SIGMAS.read(store)?;
    let start = START.read(store)?;
    let ts = store.real(TS);
    let mut q = [0.0; 12];
    for (i, x) in q.iter_mut().enumerate() {
        *x = store.real(Q_LQR + i as u32);
    }
    let substeps = store.integer(UKF_SUBSTEPS);
    if substeps < 1 {
        return Err(format!(
            "parameter 'ukf_substeps' = {substeps} must be at least 1"
        ));
    }
    Ok(ControllerConfig {
        mode,
        variant,
        params,
        ts,
        t0: store.experiment().start_time,
        t_on: store.real(T_ON),
        reference: ReferenceSpec {
            z_start: three(store, Z_START),
            z_end: three(store, Z_END),
            t_start: store.real(T_REF_START),
            duration: store.real(T_REF_DURATION),
        },
        hold_at_on: store.boolean(HOLD_AT_ON),
        q,
        r: three(store, R_LQR),
        ltv_horizon: store.real(LTV_HORIZON),
        observer: ObserverSettings {
            ts,
            substeps: substeps as usize,
            alpha: store.real(UKF_ALPHA),
            beta: store.real(UKF_BETA),
            kappa: store.real(UKF_KAPPA),
            process_noise: store.real(PROCESS_NOISE),
            sigmas,
            use_force_sensors: store.boolean(USE_FORCE_SENSORS),
            init_sigma_position: store.real(INIT_SIGMA_POSITION),
            init_sigma_velocity: store.real(INIT_SIGMA_VELOCITY),
        },
        start,
    })
}

fn build(store: &Store) -> Result<TwoDofController, String> {
    let cfg = config(store)?;
    TwoDofController::new(cfg).map_err(|e| e.to_string())
}

fn write_outputs(ctrl: &TwoDofController, store: &mut Store) {
    let o = ctrl.outputs();
    for i in 0..3 {
        store.set_real(U + i as u32, o.u[i]);
        store.set_real(U_FF + i as u32, o.u_ff[i]);
    }
    for i in 0..6 {
        store.set_real(Y_EST + i as u32, o.y_est[i]);
        store.set_real(YD_EST + i as u32, o.yd_est[i]);
        store.set_real(Y_D + i as u32, o.y_d[i]);
        store.set_real(YD_D + i as u32, o.yd_d[i]);
    }
    store.set_real(F1_EST, o.tensions_est[0]);
    store.set_real(F2_EST, o.tensions_est[1]);
    store.set_real(PHI_EST, o.phi_est);
    store.set_boolean(ACTIVE, o.active);
}

impl CoSimModel for Controller {
    fn info() -> ModelInfo {
        fmu_common::model_info(
            "CableRobotController",
            "Two-degree-of-freedom controller of the planar cable robot: servo-constraint \
                 feedforward, LQR on the Maggi/QR projection (LTI or LTV), descriptor LQR after \
                 Bender and Laub, ODE LQR in minimal coordinates, and the DAE unscented Kalman \
                 filter that uses the cable-force measurements. Samples at t = k Ts, \
                 zero-order hold, no direct feedthrough.",
        )
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn instantiate(_ctx: &InstanceContext) -> Self {
        Controller::default()
    }

    fn exit_initialization(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        let ctrl = build(store).map_err(ModelError::new)?;
        write_outputs(&ctrl, store);
        // Before the first sample the manual command is what is applied.
        for i in 0..3 {
            store.set_real(U + i as u32, store.real(MANUAL + i as u32));
        }
        self.ctrl = Some(ctrl);
        self.warned_step = false;
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let ctrl = self
            .ctrl
            .as_mut()
            .ok_or_else(|| ModelError::new("fmi2DoStep: the controller is not initialised"))?;
        let ts = ctrl.config().ts;
        let ratio = if h >= ts { h / ts } else { ts / h };
        if (ratio - ratio.round()).abs() > 1e-6 * ratio && !self.warned_step {
            self.warned_step = true;
            log.warning(
                "logStatusWarning",
                format!(
                    "fmi2DoStep: communicationStepSize = {h} s is neither a multiple nor a divisor of Ts = {ts} s; \
                     a sample inside a step uses the inputs set at the step's start t = {t} s"
                ),
            );
        }
        let z = SensorReadings::from_array(std::array::from_fn(|i| store.real(MEAS + i as u32)));
        let enable = store.boolean(ENABLE);
        let manual = three(store, MANUAL);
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
            ctrl.sample(tk, readings, enable, manual)
                .map_err(ModelError::new)?;
            fresh = false;
            if let Some(why) = ctrl.take_rejection() {
                log.warning("logStatusWarning", format!("fmi2DoStep: {why}"));
            }
        }
        write_outputs(ctrl, store);
        Ok(())
    }

    fn reset(&mut self) {
        self.ctrl = None;
        self.warned_step = false;
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.put_bool(self.warned_step);
        match &self.ctrl {
            None => w.put_bool(false),
            Some(c) => {
                w.put_bool(true);
                w.put_f64s(&c.config().to_vec());
                w.put_f64s(&c.save_state());
            }
        }
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), ModelError> {
        let warned = r.get_bool()?;
        if !r.get_bool()? {
            self.ctrl = None;
            self.warned_step = warned;
            return Ok(());
        }
        let cfg = ControllerConfig::from_slice(&r.get_f64s()?)
            .map_err(|e| ModelError::new(format!("FMU state: {e}")))?;
        let state = r.get_f64s()?;
        // The tables follow from the configuration: rebuild them only when
        // this instance holds another one.
        let mut ctrl = match self.ctrl.take() {
            Some(c) if *c.config() == cfg => c,
            _ => TwoDofController::new(cfg)
                .map_err(|e| ModelError::new(format!("FMU state: {e}")))?,
        };
        ctrl.restore_state(&state)
            .map_err(|e| ModelError::new(format!("FMU state: {e}")))?;
        self.ctrl = Some(ctrl);
        self.warned_step = warned;
        Ok(())
    }
}
