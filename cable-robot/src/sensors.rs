//! What the robot's instruments and the user see: the sway angle, the IMU's
//! specific force in platform axes, and seeded sensor noise.

use nalgebra::SVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::model::idx;
use crate::model::CableRobotParams;
use mbs_numerics::parameters;

/// Sway angle `phi`: from the vertical to the line from the trolley midpoint
/// `(s, 0)` to the attachment midpoint `(x_p, z_p) + R(delta)(0, -h)`,
/// positive towards `+x` (z points down).
pub fn sway_angle(p: &CableRobotParams, y: &SVector<f64, 6>) -> f64 {
    let d = y[idx::DELTA];
    let mx = y[idx::XP] + p.h * d.sin();
    let mz = y[idx::ZP] - p.h * d.cos();
    (mx - y[idx::S]).atan2(mz)
}

/// IMU at the platform centre of gravity: specific force in IMU axes
/// (`x` along the platform, `z` up out of it) and the rate.
/// At rest `acc_z = g cos(delta)`, `acc_x = -g sin(delta)`.
pub fn imu(p: &CableRobotParams, y: &SVector<f64, 6>, ydd: &SVector<f64, 6>) -> (f64, f64) {
    let d = y[idx::DELTA];
    // Specific force in the world frame (z down): a - g_vec, g_vec = (0, g).
    let f = [ydd[idx::XP], ydd[idx::ZP] - p.g];
    let acc_x = f[0] * d.cos() + f[1] * d.sin();
    let acc_z = f[0] * d.sin() - f[1] * d.cos();
    (acc_x, acc_z)
}

parameters! {
    /// Standard deviations of the sensors' zero-mean Gaussian noise.
    #[derive(Copy)]
    pub struct SensorSigmas {
        /// Trolley and winch encoders (m).
        encoder: "sigma_encoder", "m", NonNegative, 1e-4, "Standard deviation of the trolley and winch encoders", range(0.0, 1.0);
        /// Cable force sensors (N).
        force: "sigma_force", "N", NonNegative, 0.5, "Standard deviation of the cable force sensors", range(0.0, 1e4);
        /// IMU specific force (m/s^2).
        acc: "sigma_acc", "m/s2", NonNegative, 0.02, "Standard deviation of the IMU specific force", range(0.0, 100.0);
        /// IMU rate (rad/s).
        gyro: "sigma_gyro", "rad/s", NonNegative, 0.002, "Standard deviation of the IMU rate", range(0.0, 10.0);
    }
}

/// What one sensor signal is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SensorInfo {
    /// The name of the signal (the FMUs' variable name).
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// The reading follows a new drive command at once (the drive force
    /// enters the accelerations and the reaction forces directly).
    pub feedthrough: bool,
}

/// The eight sensor signals, in [`SensorReadings`] order.
pub const SENSORS: [SensorInfo; 8] = [
    SensorInfo {
        name: "s_meas",
        unit: "m",
        description: "Trolley encoder",
        feedthrough: false,
    },
    SensorInfo {
        name: "l1_meas",
        unit: "m",
        description: "Winch 1 encoder (cable length)",
        feedthrough: false,
    },
    SensorInfo {
        name: "l2_meas",
        unit: "m",
        description: "Winch 2 encoder (cable length)",
        feedthrough: false,
    },
    SensorInfo {
        name: "F1_meas",
        unit: "N",
        description: "Force sensor of cable 1",
        feedthrough: true,
    },
    SensorInfo {
        name: "F2_meas",
        unit: "N",
        description: "Force sensor of cable 2",
        feedthrough: true,
    },
    SensorInfo {
        name: "acc_x_meas",
        unit: "m/s2",
        description: "IMU specific force along the platform",
        feedthrough: true,
    },
    SensorInfo {
        name: "acc_z_meas",
        unit: "m/s2",
        description: "IMU specific force normal to the platform (up)",
        feedthrough: true,
    },
    SensorInfo {
        name: "omega_meas",
        unit: "rad/s",
        description: "IMU rate (gyro)",
        feedthrough: false,
    },
];

/// The eight sensor signals, in the order of the FMUs' `*_meas` variables.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensorReadings {
    pub s: f64,
    pub l1: f64,
    pub l2: f64,
    pub f1: f64,
    pub f2: f64,
    pub acc_x: f64,
    pub acc_z: f64,
    pub omega: f64,
}

impl SensorReadings {
    pub fn to_array(&self) -> [f64; 8] {
        [
            self.s, self.l1, self.l2, self.f1, self.f2, self.acc_x, self.acc_z, self.omega,
        ]
    }
    pub fn from_array(a: [f64; 8]) -> Self {
        Self {
            s: a[0],
            l1: a[1],
            l2: a[2],
            f1: a[3],
            f2: a[4],
            acc_x: a[5],
            acc_z: a[6],
            omega: a[7],
        }
    }
}

/// Exact sensor values at a state with its accelerations and tensions.
pub fn exact_readings(
    p: &CableRobotParams,
    y: &SVector<f64, 6>,
    yd: &SVector<f64, 6>,
    ydd: &SVector<f64, 6>,
    lambda: &SVector<f64, 2>,
) -> SensorReadings {
    let (acc_x, acc_z) = imu(p, y, ydd);
    SensorReadings {
        s: y[idx::S],
        l1: y[idx::L1],
        l2: y[idx::L2],
        f1: lambda[0],
        f2: lambda[1],
        acc_x,
        acc_z,
        omega: yd[idx::DELTA],
    }
}

impl SensorReadings {
    /// These readings with `noise` (in the same order) added.
    pub fn with_noise(&self, noise: &[f64; 8]) -> [f64; 8] {
        let exact = self.to_array();
        std::array::from_fn(|i| exact[i] + noise[i])
    }
}

/// The readings a simulated robot's sensors give: exact at the state plus
/// one sample of `noise`.
pub fn noisy_readings(
    p: &CableRobotParams,
    y: &SVector<f64, 6>,
    yd: &SVector<f64, 6>,
    ydd: &SVector<f64, 6>,
    lambda: &SVector<f64, 2>,
    noise: &mut SensorNoise,
) -> [f64; 8] {
    exact_readings(p, y, yd, ydd, lambda).with_noise(&noise.sample())
}

/// Seeded noise source: the noise of sample `k` is a function of the seed
/// and `k` alone (its own ChaCha8 stream), so it does not depend on how
/// many samples were drawn before or how the time was stepped; the
/// sequential [`SensorNoise::sample`] draws `k = 0, 1, 2, ...`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensorNoise {
    pub sigmas: SensorSigmas,
    seed: u64,
    next: u64,
}

impl SensorNoise {
    pub fn new(sigmas: SensorSigmas, seed: u64) -> Self {
        Self {
            sigmas,
            seed,
            next: 0,
        }
    }

    /// The noise of sample `k`, one value per sensor in `SensorReadings`
    /// order. Draws even for zero sigmas so the values do not depend on
    /// which are zero.
    pub fn at(&self, k: u64) -> [f64; 8] {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(k);
        let s = &self.sigmas;
        let sig = [
            s.encoder, s.encoder, s.encoder, s.force, s.force, s.acc, s.acc, s.gyro,
        ];
        sig.map(|sd| {
            let z: f64 = rng.sample(StandardNormal);
            sd * z
        })
    }

    /// The next sample's noise.
    pub fn sample(&mut self) -> [f64; 8] {
        self.next += 1;
        self.at(self.next - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_noise_of_a_sample_is_its_index_s_alone() {
        let a = SensorNoise::new(SensorSigmas::default(), 7);
        let mut b = a.clone();
        let drawn: Vec<_> = (0..5).map(|_| b.sample()).collect();
        assert_eq!(drawn[3], a.at(3));
        assert_ne!(a.at(3), a.at(4));
        assert_ne!(a.at(3), SensorNoise::new(SensorSigmas::default(), 8).at(3));
        // Roughly the declared spread: the encoder's of 1e-4 m over 2000 samples.
        let var = (0..2000).map(|k| a.at(k)[0].powi(2)).sum::<f64>() / 2000.0;
        assert!((var.sqrt() / 1e-4 - 1.0).abs() < 0.1, "{}", var.sqrt());
    }

    #[test]
    fn a_restored_generator_continues_the_sequence() {
        let mut a = SensorNoise::new(SensorSigmas::default(), 7);
        a.sample();
        let bytes = postcard::to_stdvec(&a).unwrap();
        let mut b: SensorNoise = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(a.sample(), b.sample());
        assert_ne!(
            a.sample(),
            SensorNoise::new(SensorSigmas::default(), 7).sample()
        );
    }
}
