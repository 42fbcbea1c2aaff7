//! The plant's behaviour behind the FMI layer: read and check parameters,
//! integrate the Maggi ODE over each communication step, write the exact
//! and the noisy outputs.

use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, SensorNoise, SensorSigmas,
};
use fmi_export::{
    CoSimModel, InstanceContext, Logger, ModelError, ModelInfo, StateReader, StateWriter, Store,
    Variable,
};
use mbs_numerics::integrate::Tolerances;
use mbs_numerics::maggi::MaggiRhs;
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::DVector;

use crate::variables::*;

/// What exists once the plant is initialised.
#[derive(Clone, Debug)]
struct Running {
    sim: Simulator<CableRobot>,
    noise: SensorNoise,
    /// Noise of the current communication point: drawn once per point so
    /// that re-reading outputs gives the same values.
    noise_now: [f64; 8],
    tension_min: f64,
    /// Per cable: currently below `tension_min` (for one warning per episode).
    slack_now: [bool; 2],
    slack_ever: bool,
}

/// The CableRobotPlant model.
#[derive(Clone, Debug, Default)]
pub struct Plant {
    run: Option<Running>,
}

fn inputs(store: &Store) -> DVector<f64> {
    DVector::from_vec(vec![store.real(U_S), store.real(U_L1), store.real(U_L2)])
}

fn read_settings(store: &Store) -> Result<SimSettings, String> {
    let rtol = store.real(REL_TOL);
    let atol = store.real(ABS_TOL);
    let h_max = store.real(MAX_STEP);
    let alpha = store.real(BAUMGARTE);
    for (name, v) in [("rel_tol", rtol), ("abs_tol", atol), ("max_step", h_max)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!(
                "parameter '{name}' must be a positive finite number, got {v}"
            ));
        }
    }
    if rtol < 1e-14 {
        return Err(format!(
            "parameter 'rel_tol' = {rtol} is below what double precision can deliver (1e-14)"
        ));
    }
    if !(alpha.is_finite() && alpha >= 0.0) {
        return Err(format!(
            "parameter 'baumgarte_alpha' must be a finite number >= 0, got {alpha}"
        ));
    }
    Ok(SimSettings {
        tol: Tolerances { rtol, atol, h_max },
        baumgarte: alpha,
        projection_tol: 1e-12,
    })
}

/// Build the running plant from the parameters in the store.
fn start(store: &Store) -> Result<Running, String> {
    let params = MODEL.read(store)?;
    let pose = START.read(store)?;
    let sigmas = SIGMAS.read(store)?;
    let settings = read_settings(store)?;
    let tension_min = store.real(TENSION_MIN);
    if !tension_min.is_finite() {
        return Err(format!(
            "parameter 'tension_min' must be finite, got {tension_min}"
        ));
    }
    let model = CableRobot::new(params);
    let (y, yd) = consistent_state(&model, &pose)
        .map_err(|e| format!("start pose (s_start, x_p_start, z_p_start, delta_p_start): {e}"))?;
    let t0 = store.experiment().start_time;
    let sim = Simulator::new(model, settings, t0, y, yd);
    let lambda = sim.evaluate(&inputs(store)).lambda;
    for (i, &t) in lambda.iter().enumerate() {
        if !(t >= tension_min) {
            return Err(format!(
                "start pose (s_start, x_p_start, z_p_start, delta_p_start): cable {} would be slack, \
                 its tension {t:.3} N is below tension_min = {tension_min} N",
                i + 1
            ));
        }
    }
    let seed = store.integer(NOISE_SEED) as u32 as u64;
    let mut noise = SensorNoise::new(sigmas, seed);
    let noise_now = noise.sample();
    Ok(Running {
        sim,
        noise,
        noise_now,
        tension_min,
        slack_now: [false; 2],
        slack_ever: false,
    })
}

impl Running {
    /// Every output at the current state under the inputs in the store.
    fn write_outputs(&self, store: &mut Store) {
        let r = self.sim.evaluate(&inputs(store));
        self.write_with(store, &r);
    }

    /// Every output, with the accelerations and tensions `r` already
    /// evaluated at the current state and inputs.
    fn write_with(&self, store: &mut Store, r: &MaggiRhs<f64>) {
        let sim = &self.sim;
        let p = &sim.model.p;
        let exact = sensors::exact_readings(p, &sim.y, &sim.yd, &r.ydd, &r.lambda).to_array();
        for (i, (x, n)) in exact.iter().zip(self.noise_now).enumerate() {
            store.set_real(MEAS + i as u32, x + n);
        }
        for i in 0..6 {
            store.set_real(POS + i as u32, sim.y[i]);
            store.set_real(VEL + i as u32, sim.yd[i]);
        }
        store.set_real(F1, r.lambda[0]);
        store.set_real(F2, r.lambda[1]);
        store.set_real(PHI, sensors::sway_angle(p, &sim.y));
        store.set_real(CONSTRAINT_RESIDUAL, sim.constraint_residual());
        let cv = sim.model.constraint_jacobian(&sim.y) * &sim.yd;
        store.set_real(VELOCITY_RESIDUAL, cv.amax());
        store.set_real(ACC_X, exact[5]);
        store.set_real(ACC_Z, exact[6]);
        store.set_real(ENERGY, sim.model.energy(&sim.y, &sim.yd));
        store.set_real(DRIVE_WORK, sim.work);
        store.set_boolean(CABLE_SLACK, self.slack_ever);
    }

    /// Raise `cable_slack` and warn once per cable each time it goes slack.
    fn check_slack(&mut self, lambda: &DVector<f64>, log: &Logger) {
        for (i, &t) in lambda.iter().enumerate() {
            let slack = !(t >= self.tension_min);
            if slack && !self.slack_now[i] {
                log.warning(
                    "logStatusWarning",
                    format!(
                        "cable {} is slack at t = {:.4} s: tension {:.3} N below tension_min = {} N; \
                         the model is no longer valid (cable_slack stays true)",
                        i + 1,
                        self.sim.t,
                        t,
                        self.tension_min
                    ),
                );
            }
            self.slack_now[i] = slack;
            self.slack_ever |= slack;
        }
    }
}

impl CoSimModel for Plant {
    fn info() -> ModelInfo {
        fmu_common::model_info(
            "CableRobotPlant",
                "Planar cable robot (trolley, two winches, platform) as an index-3 DAE in redundant \
                 coordinates, integrated through Maggi's formulation with a QR decomposition of the \
                 constraint Jacobian; cable tensions from the reaction forces; noisy encoders, force \
                 sensors and IMU.",
        )
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn instantiate(_ctx: &InstanceContext) -> Self {
        Plant::default()
    }

    fn exit_initialization(&mut self, store: &mut Store, log: &Logger) -> Result<(), ModelError> {
        let mut run = start(store).map_err(ModelError::new)?;
        let r = run.sim.evaluate(&inputs(store));
        run.check_slack(&r.lambda, log);
        run.write_with(store, &r);
        self.run = Some(run);
        Ok(())
    }

    fn update_in_initialization(
        &mut self,
        store: &mut Store,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        // Show the initial outputs of the parameters set so far; a parameter
        // that cannot work is reported at fmi2ExitInitializationMode.
        if let Ok(run) = start(store) {
            run.write_outputs(store);
        }
        Ok(())
    }

    fn update_outputs(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        // Tensions and accelerations respond at once to new drive commands.
        if let Some(run) = &self.run {
            run.write_outputs(store);
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("fmi2DoStep: the plant is not initialised"))?;
        let u = inputs(store);
        // `advance` leaves the state untouched when it fails.
        if let Err(e) = run.sim.advance(&u, h) {
            return Err(ModelError::new(format!(
                "integration from t = {t} s over h = {h} s failed: {e}"
            )));
        }
        // Exact time bookkeeping: the layer's time is the reference.
        run.sim.t = t + h;
        run.noise_now = run.noise.sample();
        let r = run.sim.evaluate(&u);
        run.check_slack(&r.lambda, log);
        run.write_with(store, &r);
        Ok(())
    }

    fn reset(&mut self) {
        self.run = None;
    }

    fn save_state(&self, w: &mut StateWriter) {
        let Some(run) = &self.run else {
            w.put_bool(false);
            return;
        };
        w.put_bool(true);
        let sim = &run.sim;
        let p = &sim.model.p;
        w.put_f64s(&[
            p.m_p, p.i_p, p.m_s, p.m_w, p.k_s, p.k_w, p.a, p.b, p.h, p.g, p.d_x, p.d_z, p.d_delta,
        ]);
        let st = &sim.settings;
        w.put_f64s(&[
            st.tol.rtol,
            st.tol.atol,
            st.tol.h_max,
            st.baumgarte,
            st.projection_tol,
        ]);
        w.put_f64(sim.t);
        w.put_f64s(sim.y.as_slice());
        w.put_f64s(sim.yd.as_slice());
        w.put_f64(sim.work);
        w.put_f64(sim.integrator.h_next);
        let s = &run.noise.sigmas;
        w.put_f64s(&[s.encoder, s.force, s.acc, s.gyro]);
        let (seed, pos) = run.noise.position();
        w.put_u64(seed);
        w.put_u64((pos >> 64) as u64);
        w.put_u64(pos as u64);
        w.put_f64s(&run.noise_now);
        w.put_f64(run.tension_min);
        w.put_bool(run.slack_now[0]);
        w.put_bool(run.slack_now[1]);
        w.put_bool(run.slack_ever);
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), ModelError> {
        if !r.get_bool()? {
            self.run = None;
            return Ok(());
        }
        let exact = |v: Vec<f64>, n: usize, what: &str| -> Result<Vec<f64>, ModelError> {
            if v.len() == n {
                Ok(v)
            } else {
                Err(ModelError::new(format!(
                    "FMU state: {what} has {} values, expected {n}",
                    v.len()
                )))
            }
        };
        let pv = exact(r.get_f64s()?, 13, "the model parameters")?;
        let params = CableRobotParams {
            m_p: pv[0],
            i_p: pv[1],
            m_s: pv[2],
            m_w: pv[3],
            k_s: pv[4],
            k_w: pv[5],
            a: pv[6],
            b: pv[7],
            h: pv[8],
            g: pv[9],
            d_x: pv[10],
            d_z: pv[11],
            d_delta: pv[12],
        };
        params
            .validate()
            .map_err(|e| ModelError::new(format!("FMU state: {e}")))?;
        let sv = exact(r.get_f64s()?, 5, "the integrator settings")?;
        let settings = SimSettings {
            tol: Tolerances {
                rtol: sv[0],
                atol: sv[1],
                h_max: sv[2],
            },
            baumgarte: sv[3],
            projection_tol: sv[4],
        };
        let t = r.get_f64()?;
        let y = DVector::from_vec(exact(r.get_f64s()?, 6, "the coordinates")?);
        let yd = DVector::from_vec(exact(r.get_f64s()?, 6, "the velocities")?);
        let mut sim = Simulator::new(CableRobot::new(params), settings, t, y, yd);
        sim.work = r.get_f64()?;
        sim.integrator.h_next = r.get_f64()?;
        let sg = exact(r.get_f64s()?, 4, "the sensor sigmas")?;
        let sigmas = SensorSigmas {
            encoder: sg[0],
            force: sg[1],
            acc: sg[2],
            gyro: sg[3],
        };
        let seed = r.get_u64()?;
        let pos = ((r.get_u64()? as u128) << 64) | r.get_u64()? as u128;
        let mut noise = SensorNoise::new(sigmas, seed);
        noise.set_position(seed, pos);
        let nn = exact(r.get_f64s()?, 8, "the sensor noise")?;
        let mut noise_now = [0.0; 8];
        noise_now.copy_from_slice(&nn);
        let tension_min = r.get_f64()?;
        let slack_now = [r.get_bool()?, r.get_bool()?];
        let slack_ever = r.get_bool()?;
        let all_finite = sim.y.iter().chain(sim.yd.iter()).all(|v| v.is_finite())
            && t.is_finite()
            && sim.work.is_finite();
        if !all_finite {
            return Err(ModelError::new(
                "FMU state: the state holds non-finite values",
            ));
        }
        self.run = Some(Running {
            sim,
            noise,
            noise_now,
            tension_min,
            slack_now,
            slack_ever,
        });
        Ok(())
    }
}
