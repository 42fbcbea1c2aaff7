//! Blocks of parameters declared identically in both FMUs. Each block
//! occupies consecutive Real value references from its `base`.

use cable_robot::{CableRobotParams, SensorSigmas, StartPose};
use fmi_export::{real, Store, Variable};

/// Fixed Real parameters `rows` with `defaults` from `base` on; angles get
/// a degree display unit.
fn declare(base: u32, rows: &[(&str, &str, &str)], defaults: &[f64]) -> Vec<Variable> {
    rows.iter()
        .zip(defaults)
        .enumerate()
        .map(|(i, ((name, unit, text), &start))| {
            let v = real(*name, base + i as u32)
                .parameter()
                .unit(*unit)
                .start(start)
                .describe(*text);
            match *unit {
                "rad" => v.display_unit("deg"),
                "rad/s" => v.display_unit("deg/s"),
                _ => v,
            }
        })
        .collect()
}

/// The physical parameters of `cable-robot.md`, `COUNT` Reals from `base`.
#[derive(Clone, Copy, Debug)]
pub struct ModelParameterBlock {
    pub base: u32,
}

/// `(name, unit, description)` in value-reference order.
const MODEL_PARAMETERS: [(&str, &str, &str); 13] = [
    ("m_p", "kg", "Platform mass"),
    (
        "I_p",
        "kg.m2",
        "Platform inertia about its centre of gravity",
    ),
    (
        "m_s",
        "kg",
        "Trolley equivalent mass (reflected inertia of motor and gearbox)",
    ),
    ("m_w", "kg", "Equivalent mass of one winch at its cable"),
    ("k_s", "N.s/m", "Trolley velocity-loop gain"),
    ("k_w", "N.s/m", "Winch velocity-loop gain"),
    ("a", "m", "Half spacing of the cable exits on the trolley"),
    (
        "b",
        "m",
        "Half spacing of the attachment points on the platform",
    ),
    (
        "h",
        "m",
        "Height of the attachment points above the platform's centre of gravity",
    ),
    ("g", "m/s2", "Gravity (acts in +z, z points down)"),
    ("d_x", "N.s/m", "Viscous damping of the platform in x"),
    ("d_z", "N.s/m", "Viscous damping of the platform in z"),
    (
        "d_delta",
        "N.m.s/rad",
        "Viscous damping of the platform rotation",
    ),
];

fn params_to_array(p: &CableRobotParams) -> [f64; 13] {
    [
        p.m_p, p.i_p, p.m_s, p.m_w, p.k_s, p.k_w, p.a, p.b, p.h, p.g, p.d_x, p.d_z, p.d_delta,
    ]
}

impl ModelParameterBlock {
    pub const COUNT: u32 = 13;

    /// Fixed parameters with the defaults of `cable-robot.md`.
    pub fn variables(&self) -> Vec<Variable> {
        let defaults = params_to_array(&CableRobotParams::default());
        declare(self.base, &MODEL_PARAMETERS, &defaults)
    }

    /// Read and check the parameters; the error names the parameter.
    pub fn read(&self, store: &Store) -> Result<CableRobotParams, String> {
        let v = |i: u32| store.real(self.base + i);
        let p = CableRobotParams {
            m_p: v(0),
            i_p: v(1),
            m_s: v(2),
            m_w: v(3),
            k_s: v(4),
            k_w: v(5),
            a: v(6),
            b: v(7),
            h: v(8),
            g: v(9),
            d_x: v(10),
            d_z: v(11),
            d_delta: v(12),
        };
        p.validate().map_err(|e| e.to_string())?;
        Ok(p)
    }
}

/// The start pose and velocities, `COUNT` Reals from `base`.
#[derive(Clone, Copy, Debug)]
pub struct StartPoseBlock {
    pub base: u32,
}

const START_POSE: [(&str, &str, &str); 8] = [
    ("s_start", "m", "Initial trolley position"),
    ("x_p_start", "m", "Initial platform x (centre of gravity)"),
    (
        "z_p_start",
        "m",
        "Initial platform z (centre of gravity, z down)",
    ),
    ("delta_p_start", "rad", "Initial platform rotation"),
    ("v_s_start", "m/s", "Initial trolley velocity"),
    ("v_x_p_start", "m/s", "Initial platform velocity in x"),
    ("v_z_p_start", "m/s", "Initial platform velocity in z"),
    ("omega_p_start", "rad/s", "Initial platform rotation rate"),
];

impl StartPoseBlock {
    pub const COUNT: u32 = 8;

    pub fn variables(&self) -> Vec<Variable> {
        let d = StartPose::default();
        let defaults = [
            d.s, d.x_p, d.z_p, d.delta_p, d.v_s, d.v_x_p, d.v_z_p, d.omega_p,
        ];
        declare(self.base, &START_POSE, &defaults)
    }

    pub fn read(&self, store: &Store) -> Result<StartPose, String> {
        let v = |i: u32| store.real(self.base + i);
        for (i, (name, _, _)) in START_POSE.iter().enumerate() {
            if !v(i as u32).is_finite() {
                return Err(format!("parameter '{name}' must be finite"));
            }
        }
        Ok(StartPose {
            s: v(0),
            x_p: v(1),
            z_p: v(2),
            delta_p: v(3),
            v_s: v(4),
            v_x_p: v(5),
            v_z_p: v(6),
            omega_p: v(7),
        })
    }
}

/// The sensor noise standard deviations, `COUNT` Reals from `base`.
#[derive(Clone, Copy, Debug)]
pub struct SigmaBlock {
    pub base: u32,
}

const SIGMAS: [(&str, &str, &str); 4] = [
    (
        "sigma_encoder",
        "m",
        "Standard deviation of the trolley and winch encoders",
    ),
    (
        "sigma_force",
        "N",
        "Standard deviation of the cable force sensors",
    ),
    (
        "sigma_acc",
        "m/s2",
        "Standard deviation of the IMU specific force",
    ),
    ("sigma_gyro", "rad/s", "Standard deviation of the IMU rate"),
];

impl SigmaBlock {
    pub const COUNT: u32 = 4;

    pub fn variables(&self, what: &str) -> Vec<Variable> {
        let d = SensorSigmas::default();
        declare(self.base, &SIGMAS, &[d.encoder, d.force, d.acc, d.gyro])
            .into_iter()
            .map(|v| {
                let text = v.description.clone().unwrap_or_default();
                v.min(0.0).describe(format!("{text} ({what})"))
            })
            .collect()
    }

    pub fn read(&self, store: &Store) -> Result<SensorSigmas, String> {
        let v = |i: u32| store.real(self.base + i);
        for (i, (name, _, _)) in SIGMAS.iter().enumerate() {
            let x = v(i as u32);
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!(
                    "parameter '{name}' must be a finite number >= 0, got {x}"
                ));
            }
        }
        Ok(SensorSigmas {
            encoder: v(0),
            force: v(1),
            acc: v(2),
            gyro: v(3),
        })
    }
}
