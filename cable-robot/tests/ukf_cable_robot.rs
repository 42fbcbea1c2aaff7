//! The DAE unscented Kalman filter on the cable robot with simulated noisy
//! sensors: consistency of the normalised estimation error squared (NEES)
//! over Monte-Carlo runs, convergence from a wrong initial estimate, the
//! value of the cable force sensors for the sway angle, and bit-exact
//! save/restore.
//!
//! The truth is the error-controlled [`Simulator`] on the plant model. So
//! that a consistent filter can be recognised, the truth receives the
//! random disturbance the filter's process-noise model describes: after
//! every sample a tangent kick `[xi, eta] ~ N(0, Q)`,
//! `Q = q [[Ts^3/3, Ts^2/2], [Ts^2/2, Ts]] (x) I_4`, applied as
//! `y + J xi`, `y' + J eta` with `J` from the QR decomposition of `C^T` and
//! projected back onto the constraints.

use cable_robot::observer::{CableRobotObserver, ObserverSettings};
use cable_robot::{
    consistent_state, sensors, CableRobot, CableRobotParams, SensorNoise, SensorReadings, StartPose,
};
use mbs_numerics::maggi::{self, QrProjection};
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

const TS: f64 = 0.01;

fn robot() -> CableRobot {
    CableRobot::new(CableRobotParams::default())
}

/// The plant with sensor noise and, if `q > 0`, the tangent disturbance.
struct Truth {
    sim: Simulator<CableRobot, 6, 2, 3>,
    noise: SensorNoise,
    rng: ChaCha8Rng,
    q: f64,
}

impl Truth {
    fn new(pose: &StartPose, q: f64, seed: u64) -> Self {
        let model = robot();
        let (y, yd) = consistent_state(&model, pose).unwrap();
        Self {
            sim: Simulator::new(model, SimSettings::default(), 0.0, y, yd),
            noise: SensorNoise::new(Default::default(), 1000 + seed),
            rng: ChaCha8Rng::seed_from_u64(seed),
            q,
        }
    }

    /// One sample under `u`; returns the noisy readings at its end.
    fn advance(&mut self, u: &SVector<f64, 3>) -> SensorReadings {
        self.sim.advance(u, TS).unwrap();
        if self.q > 0.0 {
            // (xi_i, eta_i) ~ N(0, q [[Ts^3/3, Ts^2/2], [Ts^2/2, Ts]]):
            // its Cholesky factor [[a, 0], [b, c]].
            let a = (self.q * TS.powi(3) / 3.0).sqrt();
            let b = self.q * TS.powi(2) / 2.0 / a;
            let c = (self.q * TS - b * b).sqrt();
            let j = QrProjection::new(&self.sim.model.constraint_jacobian(&self.sim.y)).j::<4>();
            let mut xi = SVector::<f64, 4>::zeros();
            let mut eta = SVector::<f64, 4>::zeros();
            for i in 0..4 {
                let n1: f64 = self.rng.sample(StandardNormal);
                let n2: f64 = self.rng.sample(StandardNormal);
                xi[i] = a * n1;
                eta[i] = b * n1 + c * n2;
            }
            self.sim.y += j * xi;
            self.sim.yd += j * eta;
            maggi::project_onto_manifold(&self.sim.model, &mut self.sim.y, &mut self.sim.yd, 1e-12)
                .unwrap();
        }
        let r = self.sim.evaluate(u);
        let s = &self.sim;
        let z =
            sensors::noisy_readings(&s.model.p, &s.y, &s.yd, &r.ydd, &r.lambda, &mut self.noise);
        SensorReadings::from_array(z)
    }

    fn sway(&self) -> f64 {
        sensors::sway_angle(&self.sim.model.p, &self.sim.y)
    }
}

/// Tangent error at the estimate and the NEES `e^T P^{-1} e`.
fn nees(obs: &CableRobotObserver, truth: &Truth) -> f64 {
    let (ye, yde) = obs.estimate();
    let j = QrProjection::new(&obs.model().constraint_jacobian(&ye)).j::<4>();
    let mut e = SVector::<f64, 8>::zeros();
    e.fixed_rows_mut::<4>(0)
        .copy_from(&(j.transpose() * (truth.sim.y - ye)));
    e.fixed_rows_mut::<4>(4)
        .copy_from(&(j.transpose() * (truth.sim.yd - yde)));
    let p = *obs.covariance();
    e.dot(&p.cholesky().expect("covariance SPD").solve(&e))
}

/// `p`-quantile of chi-square with `nu` degrees of freedom (Wilson and
/// Hilferty 1931), given the standard normal quantile `z`.
fn chi2_quantile(nu: f64, z: f64) -> f64 {
    let c = 2.0 / (9.0 * nu);
    nu * (1.0 - c + z * c.sqrt()).powi(3)
}

/// A start estimate: the truth moved along a random tangent vector drawn
/// from the observer's initial covariance.
fn perturbed_start(
    pose: &StartPose,
    settings: &ObserverSettings,
    rng: &mut ChaCha8Rng,
) -> (SVector<f64, 6>, SVector<f64, 6>) {
    let model = robot();
    let (mut y, mut yd) = consistent_state(&model, pose).unwrap();
    let j = QrProjection::new(&model.constraint_jacobian(&y)).j::<4>();
    let xi = SVector::<f64, 4>::from_fn(|_, _| {
        settings.init_sigma_position * rng.sample::<f64, _>(StandardNormal)
    });
    let eta = SVector::<f64, 4>::from_fn(|_, _| {
        settings.init_sigma_velocity * rng.sample::<f64, _>(StandardNormal)
    });
    y += j * xi;
    yd += j * eta;
    maggi::project_onto_manifold(&model, &mut y, &mut yd, 1e-12).unwrap();
    (y, yd)
}

/// The commands of the Monte-Carlo runs: a trolley motion that makes the
/// platform sway and a small differential winch motion that tilts it.
fn command(k: usize) -> SVector<f64, 3> {
    let t = k as f64 * TS;
    SVector::<f64, 3>::new(
        0.4 * (0.8 * t).sin(),
        0.03 * (0.5 * t).sin(),
        -0.03 * (0.5 * t).sin(),
    )
}

#[test]
fn nees_is_consistent_over_monte_carlo_runs() {
    let runs = 20;
    let samples = 400;
    let settings = ObserverSettings {
        init_sigma_position: 0.01,
        init_sigma_velocity: 0.01,
        ..ObserverSettings::default()
    };
    let pose = StartPose::default();
    let mut sum = vec![0.0; samples];
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    for run in 0..runs {
        let mut truth = Truth::new(&pose, settings.process_noise, run as u64);
        let (y0, yd0) = perturbed_start(&pose, &settings, &mut rng);
        let mut obs = CableRobotObserver::new(robot(), &y0, &yd0, settings).unwrap();
        for (k, s) in sum.iter_mut().enumerate() {
            let u = command(k);
            let z = truth.advance(&u);
            obs.step(&u, &z).unwrap();
            *s += nees(&obs, &truth);
        }
    }
    let dim = 8.0;
    let nu = runs as f64 * dim;
    let (lo, hi) = (
        chi2_quantile(nu, -1.959964) / runs as f64,
        chi2_quantile(nu, 1.959964) / runs as f64,
    );
    let avg: Vec<f64> = sum.iter().map(|s| s / runs as f64).collect();
    let inside = avg.iter().filter(|&&a| a >= lo && a <= hi).count();
    let mean_all = avg.iter().sum::<f64>() / samples as f64;
    let max = avg.iter().cloned().fold(0.0, f64::max);
    let min = avg.iter().cloned().fold(f64::INFINITY, f64::min);
    println!(
        "NEES over {runs} runs, {samples} samples: 95% band for the average [{lo:.2}, {hi:.2}] \
         (dim 8); time-averaged {mean_all:.2}, range [{min:.2}, {max:.2}], {inside}/{samples} \
         samples inside ({:.1} %)",
        100.0 * inside as f64 / samples as f64
    );
    // Each sample's average lies in the band with probability 0.95 for a
    // consistent filter; allow for the correlation between samples.
    assert!(inside as f64 >= 0.85 * samples as f64, "NEES inconsistent");
    assert!(mean_all > 0.85 * dim && mean_all < 1.15 * dim);
}

#[test]
fn wrong_initial_estimate_converges() {
    let settings = ObserverSettings {
        init_sigma_position: 0.2,
        init_sigma_velocity: 0.1,
        ..ObserverSettings::default()
    };
    let pose = StartPose::default();
    let mut truth = Truth::new(&pose, 0.0, 1);
    // Estimate: x_p 10 cm off and the sway angle 3 deg off (the trolley
    // position chosen to give that sway; the encoders then pull it back).
    let l = 5.35;
    let x_p = pose.x_p + 0.1;
    let wrong = StartPose {
        x_p,
        s: x_p - l * 3f64.to_radians().sin(),
        z_p: pose.z_p - l * (1.0 - 3f64.to_radians().cos()),
        ..pose
    };
    let model = robot();
    let (y0, yd0) = consistent_state(&model, &wrong).unwrap();
    let phi0 = sensors::sway_angle(&model.p, &y0) - truth.sway();
    println!(
        "initial error: x_p {:+.3} m, sway {:+.2} deg",
        y0[3] - truth.sim.y[3],
        phi0.to_degrees()
    );
    let mut obs = CableRobotObserver::new(model, &y0, &yd0, settings).unwrap();
    let samples = 2000;
    let mut last_bad = None;
    let mut errs = Vec::new();
    let (mut tail_x, mut tail_phi) = (0.0, 0.0);
    for k in 0..samples {
        let u = SVector::<f64, 3>::zeros();
        let z = truth.advance(&u);
        obs.step(&u, &z).unwrap();
        let (ye, _) = obs.estimate();
        let ex = (ye[3] - truth.sim.y[3]).abs();
        let ephi = (obs.sway() - truth.sway()).abs();
        if ex > 0.01 || ephi > 0.1f64.to_radians() {
            last_bad = Some(k);
        }
        if k >= samples / 2 {
            tail_x += ex * ex;
            tail_phi += ephi * ephi;
        }
        if k == 0 || k == 9 || k == 49 || k == 99 || k == 499 || k == samples - 1 {
            errs.push((k + 1, ex, ephi.to_degrees()));
        }
    }
    for (k, ex, ephi) in &errs {
        println!(
            "after {:5.2} s: |x_p error| {ex:.2e} m, |sway error| {ephi:.3} deg",
            *k as f64 * TS
        );
    }
    // First instant from which the errors stay within 1 cm and 0.1 deg.
    let settle = last_bad.map_or(1, |k| k + 2) as f64 * TS;
    println!(
        "within 1 cm and 0.1 deg for good from t = {settle:.2} s; RMS error over the last 10 s: \
         x_p {:.2e} m, sway {:.3} deg",
        (tail_x / (samples / 2) as f64).sqrt(),
        (tail_phi / (samples / 2) as f64).sqrt().to_degrees()
    );
    assert!(settle < 10.0, "no convergence within 10 s ({settle} s)");
}

#[test]
fn force_sensors_reduce_the_sway_error() {
    let pose = StartPose::default();
    let (mut se_with, mut se_without, mut count) = (0.0, 0.0, 0usize);
    let with = ObserverSettings {
        init_sigma_position: 0.01,
        init_sigma_velocity: 0.01,
        ..ObserverSettings::default()
    };
    let without = ObserverSettings {
        use_force_sensors: false,
        ..with
    };
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for seed in 0..4u64 {
        let (w0, wo0) = (se_with, se_without);
        let mut truth = Truth::new(&pose, with.process_noise, 50 + seed);
        let (y0, yd0) = perturbed_start(&pose, &with, &mut rng);
        let mut a = CableRobotObserver::new(robot(), &y0, &yd0, with).unwrap();
        let mut b = CableRobotObserver::new(robot(), &y0, &yd0, without).unwrap();
        // The sway excitation of the paper's second experiment.
        for k in 0..1000 {
            let u_s = if k < 200 { -0.5 } else { 0.0 };
            let u = SVector::<f64, 3>::new(u_s, 0.0, 0.0);
            let z = truth.advance(&u);
            a.step(&u, &z).unwrap();
            b.step(&u, &z).unwrap();
            let phi = truth.sway();
            se_with += (a.sway() - phi).powi(2);
            se_without += (b.sway() - phi).powi(2);
            count += 1;
        }
        println!(
            "run {seed}: sway RMS error with force sensors {:.4} deg, without {:.4} deg",
            ((se_with - w0) / 1000.0).sqrt().to_degrees(),
            ((se_without - wo0) / 1000.0).sqrt().to_degrees()
        );
    }
    let rms_with = (se_with / count as f64).sqrt().to_degrees();
    let rms_without = (se_without / count as f64).sqrt().to_degrees();
    println!(
        "sway RMS error over 4 x 10 s: with force sensors {rms_with:.4} deg, \
         without {rms_without:.4} deg (ratio {:.2})",
        rms_without / rms_with
    );
    assert!(rms_with < rms_without);
}

#[test]
fn saved_state_restores_bit_for_bit() {
    let pose = StartPose::default();
    let settings = ObserverSettings::default();
    let mut truth = Truth::new(&pose, 0.0, 8);
    let (y0, yd0) = consistent_state(&robot(), &pose).unwrap();
    let mut obs = CableRobotObserver::new(robot(), &y0, &yd0, settings).unwrap();
    let inputs: Vec<(SVector<f64, 3>, SensorReadings)> = (0..100)
        .map(|k| {
            let u = command(k);
            let z = truth.advance(&u);
            (u, z)
        })
        .collect();
    for (u, z) in &inputs[..50] {
        obs.step(u, z).unwrap();
    }
    let saved = obs.save_state();
    let bytes = postcard::to_stdvec(&saved).unwrap();
    for (u, z) in &inputs[50..] {
        obs.step(u, z).unwrap();
    }
    let mut other = CableRobotObserver::new(robot(), &y0, &yd0, settings).unwrap();
    other
        .restore_state(&postcard::from_bytes(&bytes).unwrap())
        .unwrap();
    assert_eq!(other.steps(), 50);
    for (u, z) in &inputs[50..] {
        other.step(u, z).unwrap();
    }
    assert_eq!(obs.save_state(), other.save_state());
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let (a, b) = (obs.save_state(), other.save_state());
    assert_eq!(bits(&a.mean), bits(&b.mean));
    assert_eq!(bits(&a.covariance), bits(&b.covariance));
    assert_eq!(
        obs.tensions().map(f64::to_bits),
        other.tensions().map(f64::to_bits)
    );
    // A state of the wrong size is refused, not misread.
    let mut short = saved.clone();
    short.covariance.pop();
    assert!(other.restore_state(&short).is_err());
    assert!(
        postcard::from_bytes::<cable_robot::observer::ObserverState>(&bytes[..bytes.len() - 3])
            .is_err()
    );
}
