//! What the robot's instruments and the user see: the sway angle, the IMU's
//! specific force in platform axes, and seeded sensor noise.

use nalgebra::DVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::model::idx;
use crate::model::CableRobotParams;

/// Sway angle `phi`: from the vertical to the line from the trolley midpoint
/// `(s, 0)` to the attachment midpoint `(x_p, z_p) + R(delta)(0, -h)`,
/// positive towards `+x` (z points down).
pub fn sway_angle(p: &CableRobotParams, y: &DVector<f64>) -> f64 {
    let d = y[idx::DELTA];
    let mx = y[idx::XP] + p.h * d.sin();
    let mz = y[idx::ZP] - p.h * d.cos();
    (mx - y[idx::S]).atan2(mz)
}

/// IMU at the platform centre of gravity: specific force in IMU axes
/// (`x` along the platform, `z` up out of it) and the rate.
/// At rest `acc_z = g cos(delta)`, `acc_x = -g sin(delta)`.
pub fn imu(p: &CableRobotParams, y: &DVector<f64>, ydd: &DVector<f64>) -> (f64, f64) {
    let d = y[idx::DELTA];
    // Specific force in the world frame (z down): a - g_vec, g_vec = (0, g).
    let f = [ydd[idx::XP], ydd[idx::ZP] - p.g];
    let acc_x = f[0] * d.cos() + f[1] * d.sin();
    let acc_z = f[0] * d.sin() - f[1] * d.cos();
    (acc_x, acc_z)
}

/// Standard deviations of the sensors' zero-mean Gaussian noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorSigmas {
    /// Trolley and winch encoders (m).
    pub encoder: f64,
    /// Cable force sensors (N).
    pub force: f64,
    /// IMU specific force (m/s^2).
    pub acc: f64,
    /// IMU rate (rad/s).
    pub gyro: f64,
}

impl Default for SensorSigmas {
    fn default() -> Self {
        Self {
            encoder: 1e-4,
            force: 0.5,
            acc: 0.02,
            gyro: 0.002,
        }
    }
}

/// The eight sensor signals, in the order of the FMUs' `*_meas` variables.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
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
    y: &DVector<f64>,
    yd: &DVector<f64>,
    ydd: &DVector<f64>,
    lambda: &DVector<f64>,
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

/// Seeded noise source: the same seed gives the same sequence, and its
/// position can be saved and restored exactly (for FMU state rollback).
#[derive(Clone, Debug)]
pub struct SensorNoise {
    pub sigmas: SensorSigmas,
    seed: u64,
    rng: ChaCha8Rng,
}

impl SensorNoise {
    pub fn new(sigmas: SensorSigmas, seed: u64) -> Self {
        Self {
            sigmas,
            seed,
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    /// One noise sample per sensor, in `SensorReadings` order. Draws even
    /// for zero sigmas so the sequence does not depend on which are zero.
    pub fn sample(&mut self) -> [f64; 8] {
        let s = &self.sigmas;
        let sig = [
            s.encoder, s.encoder, s.encoder, s.force, s.force, s.acc, s.acc, s.gyro,
        ];
        let mut out = [0.0; 8];
        for (o, sd) in out.iter_mut().zip(sig) {
            let z: f64 = self.rng.sample(StandardNormal);
            *o = sd * z;
        }
        out
    }

    /// Seed and position in the stream, for serialisation.
    pub fn position(&self) -> (u64, u128) {
        (self.seed, self.rng.get_word_pos())
    }

    /// Restore a position saved by [`SensorNoise::position`].
    pub fn set_position(&mut self, seed: u64, word_pos: u128) {
        self.seed = seed;
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.rng.set_word_pos(word_pos);
    }
}
