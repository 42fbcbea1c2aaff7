//! Desired output trajectories `z_d(t)` for the servo constraints of paper
//! Eq. 10, with their time derivatives.
//!
//! The rest-to-rest law of the trajectory experiment (paper, "Trajectory
//! Control"; scenario S3) is the degree-9 polynomial
//!
//! `sigma(tau) = 126 tau^5 - 420 tau^6 + 540 tau^7 - 315 tau^8 + 70 tau^9`,
//!
//! `tau = (t - t_start) / T` clamped to `[0, 1]`, so that
//! `z_d(t) = z_0 + (z_f - z_0) sigma(tau)`. Its derivative
//! `sigma'(tau) = 630 tau^4 (1 - tau)^4` is non-negative (the law is
//! monotone) and `sigma^(k)(0) = sigma^(k)(1) = 0` for `k = 1..4`: the
//! inverse model of an underactuated crane-like system needs the fourth
//! derivative of the output (its relative degree), and these vanish at both
//! ends, so the motion starts and ends in a static equilibrium.

use nalgebra::DVector;

/// Highest time derivative a trajectory provides.
pub const MAX_ORDER: usize = 4;

/// Coefficients of `sigma`, by ascending power of `tau`.
const SIGMA: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.0, 126.0, -420.0, 540.0, -315.0, 70.0];

/// `sigma(tau)` and its first four derivatives with respect to `tau`,
/// `[sigma, sigma', sigma'', sigma''', sigma'''']`, for `tau` in `[0, 1]`.
/// Outside that interval the law is held: `sigma = 0` before, `1` after,
/// all derivatives zero.
pub fn sigma(tau: f64) -> [f64; MAX_ORDER + 1] {
    let mut out = [0.0; MAX_ORDER + 1];
    if tau < 0.0 {
        return out;
    }
    if tau > 1.0 {
        out[0] = 1.0;
        return out;
    }
    // The law is point-symmetric, sigma(tau) = 1 - sigma(1 - tau): evaluate
    // near 0 only, where the polynomial is small and accurate, so the law
    // stays monotone and its derivatives vanish at both ends to round-off.
    let (x, mirrored) = if tau > 0.5 {
        (1.0 - tau, true)
    } else {
        (tau, false)
    };
    let mut coeffs = SIGMA.to_vec();
    for (k, o) in out.iter_mut().enumerate() {
        // Horner for the current derivative, then differentiate the coefficients.
        let v = coeffs.iter().rev().fold(0.0, |acc, &c| acc * x + c);
        *o = match (mirrored, k) {
            (false, _) => v,
            (true, 0) => 1.0 - v,
            // d^k/dtau^k sigma(1 - tau) = (-1)^k sigma^(k)(1 - tau), with a minus in front.
            (true, k) if k % 2 == 1 => v,
            (true, _) => -v,
        };
        coeffs = coeffs
            .iter()
            .enumerate()
            .skip(1)
            .map(|(k, &c)| k as f64 * c)
            .collect();
    }
    out
}

/// An output and its time derivatives at one instant:
/// `d[k] = d^k z_d / dt^k`, `k = 0..=4`.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputJet {
    pub d: [DVector<f64>; MAX_ORDER + 1],
}

impl OutputJet {
    /// `z_d`.
    pub fn value(&self) -> &DVector<f64> {
        &self.d[0]
    }
}

/// A desired output trajectory for the inverse model.
pub trait OutputTrajectory {
    /// Number of outputs.
    fn n_outputs(&self) -> usize;
    /// `z_d(t)` and its first four time derivatives.
    fn jet(&self, t: f64) -> OutputJet;
    /// Up to this time the output is constant, so the system can rest in a
    /// static equilibrium there (the consistent history of the inverse model).
    fn rest_until(&self) -> f64;
}

/// Rest-to-rest motion from `z0` to `zf` with the degree-9 law, starting at
/// `t_start` and lasting `duration`; constant before and after.
#[derive(Clone, Debug, PartialEq)]
pub struct RestToRest {
    pub z0: DVector<f64>,
    pub zf: DVector<f64>,
    pub t_start: f64,
    pub duration: f64,
}

impl RestToRest {
    /// A move from `z0` to `zf`. A duration of 0 gives the constant `zf`.
    ///
    /// # Panics
    /// If the two ends differ in size or the duration is negative or not finite.
    pub fn new(z0: DVector<f64>, zf: DVector<f64>, t_start: f64, duration: f64) -> Self {
        assert_eq!(z0.len(), zf.len(), "start and end outputs differ in size");
        assert!(
            duration.is_finite() && duration >= 0.0,
            "the duration must be finite and >= 0, got {duration}"
        );
        Self {
            z0,
            zf,
            t_start,
            duration,
        }
    }

    /// A constant reference `z`.
    pub fn constant(z: DVector<f64>) -> Self {
        Self::new(z.clone(), z, 0.0, 0.0)
    }

    /// Time at which the end value is reached.
    pub fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }
}

impl OutputTrajectory for RestToRest {
    fn n_outputs(&self) -> usize {
        self.z0.len()
    }

    fn jet(&self, t: f64) -> OutputJet {
        let n = self.z0.len();
        if self.duration == 0.0 {
            let mut d: [DVector<f64>; MAX_ORDER + 1] = std::array::from_fn(|_| DVector::zeros(n));
            d[0] = self.zf.clone();
            return OutputJet { d };
        }
        let tau = (t - self.t_start) / self.duration;
        let s = sigma(tau);
        let span = &self.zf - &self.z0;
        let d = std::array::from_fn(|k| {
            if k == 0 {
                &self.z0 + &span * s[0]
            } else {
                &span * (s[k] / self.duration.powi(k as i32))
            }
        });
        OutputJet { d }
    }

    fn rest_until(&self) -> f64 {
        if self.duration == 0.0 {
            f64::INFINITY
        } else {
            self.t_start
        }
    }
}
