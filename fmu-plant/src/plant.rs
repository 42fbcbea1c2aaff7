//! What is cable-robot specific in the plant FMU: the names of its inputs,
//! coordinates and tensions, its sensors with seeded noise, the sway angle
//! and the IMU outputs, and its parameters.

use serde::{Deserialize, Serialize};

use cable_robot::model::{COORDINATES, INPUTS, TENSIONS};
use cable_robot::sensors::{self, SensorNoise, SensorSigmas, SENSORS};
use cable_robot::{consistent_state, CableRobot, CableRobotParams, StartPose};
use fmi_export::inspect::first_difference;
use fmi_export::{real, time_tolerance, ModelInfo, Real, Reals, Store, Table, Terminal};
use mbs_fmu::plant::{Coordinate, Plant, PlantView, Quantity, Start};
use mbs_fmu::{model_info, quantity, FieldBlock};
use mbs_numerics::params::{Fields, Names};

/// The plant's own variables.
#[derive(Clone, Debug)]
pub struct Vars {
    sensors: Reals,
    phi: Real,
    acc_x: Real,
    acc_z: Real,
    model: FieldBlock<CableRobotParams>,
    start: FieldBlock<StartPose>,
    sigmas: FieldBlock<SensorSigmas>,
    noise: FieldBlock<SensorSampling>,
}

mbs_numerics::parameters! {
    /// Where the sensor noise starts and how often the sensors sample.
    #[derive(Copy)]
    pub struct SensorSampling {
        /// Any value; the bits are the seed.
        seed: i32 = seed("noise_seed", 1, "Seed of the sensor noise: the same seed gives the same run");
        /// The sensors' sample period (s).
        period: "sensor_period", "s", Positive, 0.01, "Sample period of the sensors: the noise is drawn once per sample (from noise_seed and the sample's index) and held until the next, whatever the communication step", range(1e-4, 1.0);
    }
}

/// The sensor noise: the source, the sample period and start time, and
/// the noise of the current sample `k` (a function of the seed and `k`, so
/// the readings at an instant do not depend on the communication steps
/// that led there; re-reading outputs gives the same values).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Noise {
    source: SensorNoise,
    period: f64,
    t0: f64,
    k: u64,
    now: [f64; 8],
}

impl Noise {
    /// The index of the sample that holds at `t`.
    fn index(&self, t: f64) -> u64 {
        let x = (t - self.t0) / self.period;
        (x + time_tolerance(t) / self.period).floor().max(0.0) as u64
    }
}

/// The cable robot as a [`Plant`].
pub struct CableRobotPlant;

impl Plant<6, 2, 3> for CableRobotPlant {
    type Model = CableRobot;
    type Vars = Vars;
    type Extra = Noise;

    const INPUTS: [Quantity; 3] = INPUTS;
    const COORDINATES: [Coordinate; 6] = COORDINATES;
    const REACTIONS: [Quantity; 2] = TENSIONS;
    const CABLES: bool = true;
    /// Well above the controller's command limits (2 and 1 m/s), as real
    /// drives are.
    const DRIVE_LIMITS: Option<[f64; 3]> = Some([10.0, 5.0, 5.0]);
    /// 2: the noise is drawn per sensor sample.
    const STATE_LAYOUT: u32 = 2;

    fn info() -> ModelInfo {
        model_info(
            "CableRobotPlant",
            "Planar cable robot (trolley, two winches, platform) as an index-3 DAE in redundant \
             coordinates, integrated through Maggi's formulation with a QR decomposition of the \
             constraint Jacobian; cable tensions from the reaction forces; noisy encoders, force \
             sensors and IMU.",
            env!("CARGO_PKG_VERSION"),
        )
        // FMI 3.0 terminals, which plug into the controller's.
        .terminal(
            Terminal::new(
                "drives",
                "_CableRobot.Drives",
                "The drive commands: setpoint velocities of trolley and winches",
            )
            .members(INPUTS.iter().map(|q| q.name)),
        )
        .terminal(
            Terminal::new(
                "sensors",
                "_CableRobot.Sensors",
                "The sensor signals: encoders, cable forces, IMU",
            )
            .members(SENSORS.iter().map(|s| s.name)),
        )
    }

    fn declare(t: &mut Table, inputs: &[&'static str]) -> Vars {
        let sensors = t.reals(SENSORS.iter().map(|s| {
            let v = real(s.name)
                .output()
                .describe(format!("{}, with noise", s.description));
            let v = if s.feedthrough {
                v.depends_on(inputs)
            } else {
                v
            };
            quantity(v, s.unit)
        }));
        let phi = t.real(quantity(
            real("phi").output().describe(
                "Sway angle: trolley midpoint to attachment midpoint, from the vertical, positive towards +x",
            ),
            "rad",
        ));
        let exact = |t: &mut Table, name: &str, text: &str| {
            t.real(quantity(
                real(name).output().depends_on(inputs).describe(text),
                "m/s2",
            ))
        };
        let acc_x = exact(t, "acc_x", "Exact IMU specific force along the platform");
        let acc_z = exact(
            t,
            "acc_z",
            "Exact IMU specific force normal to the platform (up)",
        );
        Vars {
            sensors,
            phi,
            acc_x,
            acc_z,
            model: FieldBlock::declare(t, &CableRobotParams::default(), ""),
            start: FieldBlock::declare(t, &StartPose::default(), ""),
            sigmas: FieldBlock::declare(t, &SensorSigmas::default(), "plant sensor noise"),
            noise: FieldBlock::declare(t, &SensorSampling::default(), ""),
        }
    }

    fn start(store: &Store, vars: &Vars) -> Result<Start<Self, 6, 2, 3>, String> {
        let params = vars.model.read(store, CableRobotParams::default())?;
        let pose = vars.start.read(store, StartPose::default())?;
        let sigmas = vars.sigmas.read(store, SensorSigmas::default())?;
        params
            .check_rates()
            .map_err(|(field, why)| format!("parameter '{}' {why}", vars.model.field(field)))?;
        let model = CableRobot::new(params);
        let (y, yd) = consistent_state(&model, &pose).map_err(|e| {
            format!("start pose (s_start, x_p_start, z_p_start, delta_p_start): {e}")
        })?;
        let sampling = vars.noise.read(store, SensorSampling::default())?;
        let source = SensorNoise::new(sigmas, sampling.seed as u32 as u64);
        let now = source.at(0);
        let extra = Noise {
            source,
            period: sampling.period,
            t0: store.experiment().start_time,
            k: 0,
            now,
        };
        Ok(Start {
            model,
            y,
            yd,
            extra,
        })
    }

    fn start_parameters() -> String {
        let names: Vec<_> = StartPose::leaves().iter().map(|l| l.meta.name).collect();
        names.join(", ")
    }

    fn write_outputs(store: &mut Store, vars: &Vars, v: &PlantView<Self, 6, 2, 3>) {
        let p = &v.model.p;
        let exact = sensors::exact_readings(p, v.y, v.yd, &v.rhs.ydd, &v.rhs.lambda);
        store.set_reals(vars.sensors, &exact.with_noise(&v.extra.now));
        store.set_real(vars.phi, sensors::sway_angle(p, v.y));
        store.set_real(vars.acc_x, exact.acc_x);
        store.set_real(vars.acc_z, exact.acc_z);
    }

    fn next_point(extra: &mut Noise, t: f64) {
        let k = extra.index(t);
        if k != extra.k {
            extra.k = k;
            extra.now = extra.source.at(k);
        }
    }

    fn check_extra(restored: &Noise, start: &Noise) -> Result<(), String> {
        if let Some(d) = first_difference(&start.source.sigmas, &restored.source.sigmas) {
            return Err(format!(
                "the sensor noise it holds does not follow from its parameters ({d})"
            ));
        }
        if restored.period.to_bits() != start.period.to_bits() {
            return Err(format!(
                "its sensor sample period {} s is not the parameter sensor_period = {} s",
                restored.period, start.period
            ));
        }
        Ok(())
    }
}
