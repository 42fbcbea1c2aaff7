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
//!
//! # Moves from any state
//!
//! A [`Move`] starts from the desired output's current jet (value and first
//! four derivatives at `t_start`) instead of from rest, and reaches a target
//! at rest after `T`: per output the degree-9 polynomial in `tau` with
//! these ten boundary conditions (five at each end). The desired output of a
//! reference that switches to a new move at `t_s` from the jet of the old
//! one at `t_s` is then still four times continuously differentiable, which
//! is what the inverse model needs to stay consistent in mid-move. From rest
//! the move is the law above.
//!
//! In the Hermite basis of the two-point problem the polynomial is
//!
//! `p(tau) = z_0 + (z_f - z_0) sigma(tau) + sum_{k=1}^{4} T^k z^(k)(t_start) phi_k(tau)`,
//!
//! `phi_k(tau) = tau^k / k! (1 - tau)^5 sum_{j=0}^{4-k} binom(4 + j, j) tau^j`:
//! `phi_k^(j)(0) = delta_jk` and `phi_k^(j)(1) = 0` for `j = 0..4`, because
//! the sum is `(1 - tau)^-5` truncated after `tau^(4-k)`. (For `k = 0` the
//! same construction gives `1 - sigma`.) Each `phi_k` is evaluated as the
//! product of the two factors with Leibniz' rule, so that its derivatives
//! vanish exactly at `tau = 1` and the target is reached at rest without
//! round-off.

use nalgebra::SVector;

/// Highest time derivative a trajectory provides.
pub const MAX_ORDER: usize = 4;

/// Coefficients of `sigma`, by ascending power of `tau`.
const SIGMA: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.0, 126.0, -420.0, 540.0, -315.0, 70.0];

/// `d^k/dtau^k` of `sum c_i tau^i` for `k = 0..=4` (Horner, then the
/// coefficients of the derivative).
fn polynomial_jet<const L: usize>(mut coeffs: [f64; L], x: f64) -> [f64; MAX_ORDER + 1] {
    let mut out = [0.0; MAX_ORDER + 1];
    for o in out.iter_mut() {
        *o = coeffs.iter().rev().fold(0.0, |acc, &c| acc * x + c);
        for i in 1..L {
            coeffs[i - 1] = i as f64 * coeffs[i];
        }
        coeffs[L - 1] = 0.0;
    }
    out
}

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
    let v = polynomial_jet(SIGMA, x);
    for (k, o) in out.iter_mut().enumerate() {
        *o = match (mirrored, k) {
            (false, _) => v[k],
            (true, 0) => 1.0 - v[0],
            // d^k/dtau^k sigma(1 - tau) = (-1)^k sigma^(k)(1 - tau), with a minus in front.
            (true, k) if k % 2 == 1 => v[k],
            (true, _) => -v[k],
        };
    }
    out
}

/// `phi_k(tau)` of the module docs and its first four derivatives, for
/// `k = 1..=4` (index `k - 1`), at `tau` in `[0, 1]`.
fn hermite_basis(tau: f64) -> [[f64; MAX_ORDER + 1]; MAX_ORDER] {
    // tau^k / k! sum_{j=0}^{4-k} binom(4 + j, j) tau^j, by ascending power.
    const A: [[f64; 5]; MAX_ORDER] = [
        [0.0, 1.0, 5.0, 15.0, 35.0],
        [0.0, 0.0, 0.5, 2.5, 7.5],
        [0.0, 0.0, 0.0, 1.0 / 6.0, 5.0 / 6.0],
        [0.0, 0.0, 0.0, 0.0, 1.0 / 24.0],
    ];
    const BINOM: [[f64; MAX_ORDER + 1]; MAX_ORDER + 1] = [
        [1.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 2.0, 1.0, 0.0, 0.0],
        [1.0, 3.0, 3.0, 1.0, 0.0],
        [1.0, 4.0, 6.0, 4.0, 1.0],
    ];
    // (1 - tau)^5 and its derivatives, (-1)^m 5! / (5 - m)! (1 - tau)^(5 - m):
    // each carries a factor (1 - tau), exactly zero at tau = 1.
    let s = 1.0 - tau;
    let b = [
        s * s * s * s * s,
        -5.0 * s * s * s * s,
        20.0 * s * s * s,
        -60.0 * s * s,
        120.0 * s,
    ];
    std::array::from_fn(|k| {
        let a = polynomial_jet(A[k], tau);
        std::array::from_fn(|n| (0..=n).map(|i| BINOM[n][i] * a[i] * b[n - i]).sum())
    })
}

/// An output and its time derivatives at one instant:
/// `d[k] = d^k z_d / dt^k`, `k = 0..=4`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputJet<const NU: usize> {
    pub d: [SVector<f64, NU>; MAX_ORDER + 1],
}

impl<const NU: usize> OutputJet<NU> {
    /// The jet of a constant output `z` (all derivatives zero).
    pub fn at_rest(z: SVector<f64, NU>) -> Self {
        let mut d = [SVector::zeros(); MAX_ORDER + 1];
        d[0] = z;
        Self { d }
    }

    /// `z_d`.
    pub fn value(&self) -> &SVector<f64, NU> {
        &self.d[0]
    }

    /// Whether all four derivatives are zero.
    pub fn is_at_rest(&self) -> bool {
        self.d[1..].iter().all(|d| d.iter().all(|&x| x == 0.0))
    }
}

/// A desired output trajectory `z_d(t)` of `NU` outputs for the inverse
/// model (paper Eq. 10), at least four times continuously differentiable.
pub trait OutputTrajectory<const NU: usize> {
    /// `z_d(t)` and its first four time derivatives.
    fn jet(&self, t: f64) -> OutputJet<NU>;
    /// Up to this time the output is constant, so the system can rest in a
    /// static equilibrium there (the consistent history of the inverse
    /// model); `-inf` if it never rests.
    fn rest_until(&self) -> f64;
}

/// Rest-to-rest motion from `z0` to `zf` with the degree-9 law, starting at
/// `t_start` and lasting `duration`; constant before and after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RestToRest<const NU: usize> {
    pub z0: SVector<f64, NU>,
    pub zf: SVector<f64, NU>,
    pub t_start: f64,
    pub duration: f64,
}

impl<const NU: usize> RestToRest<NU> {
    /// A move from `z0` to `zf`. A duration of 0 gives the constant `zf`.
    ///
    /// # Panics
    /// If the duration is negative or not finite.
    pub fn new(z0: SVector<f64, NU>, zf: SVector<f64, NU>, t_start: f64, duration: f64) -> Self {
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
    pub fn constant(z: SVector<f64, NU>) -> Self {
        Self::new(z, z, 0.0, 0.0)
    }

    /// Time at which the end value is reached.
    pub fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }
}

impl<const NU: usize> OutputTrajectory<NU> for RestToRest<NU> {
    fn jet(&self, t: f64) -> OutputJet<NU> {
        if self.duration == 0.0 {
            return OutputJet::at_rest(self.zf);
        }
        let s = sigma((t - self.t_start) / self.duration);
        let span = self.zf - self.z0;
        let d = std::array::from_fn(|k| {
            if k == 0 {
                self.z0 + span * s[0]
            } else {
                span * (s[k] / self.duration.powi(k as i32))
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

/// A move from the jet `start` at `t_start` (value and first four
/// derivatives, e.g. of the move under way) to `target` at rest after
/// `duration`: the degree-9 polynomial of the module docs, ten boundary
/// conditions per output. Held at `target` after the move; before
/// `t_start` it returns the start jet (the held start value for a start at
/// rest; a move from a moving start is not meant to be evaluated there).
/// `Copy`, and built without allocation, so a controller can hold the
/// current move and replace it by [`Move::retarget`] when a new target
/// arrives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Move<const NU: usize> {
    start: OutputJet<NU>,
    target: SVector<f64, NU>,
    t_start: f64,
    duration: f64,
}

impl<const NU: usize> Move<NU> {
    /// The move from `start` at `t_start` to `target` at rest in
    /// `duration`. A duration of 0 gives the constant `target`.
    ///
    /// # Panics
    /// If the duration is negative or not finite.
    pub fn new(
        start: &OutputJet<NU>,
        t_start: f64,
        target: SVector<f64, NU>,
        duration: f64,
    ) -> Self {
        assert!(
            duration.is_finite() && duration >= 0.0,
            "the duration must be finite and >= 0, got {duration}"
        );
        Self {
            start: *start,
            target,
            t_start,
            duration,
        }
    }

    /// The move from rest at `z0` to rest at `zf`: the law of [`RestToRest`]
    /// (equal to it to the last bit).
    pub fn rest_to_rest(
        z0: SVector<f64, NU>,
        zf: SVector<f64, NU>,
        t_start: f64,
        duration: f64,
    ) -> Self {
        Self::new(&OutputJet::at_rest(z0), t_start, zf, duration)
    }

    /// Resting at `z` for all times.
    pub fn constant(z: SVector<f64, NU>) -> Self {
        Self::new(&OutputJet::at_rest(z), 0.0, z, 0.0)
    }

    /// The move to `target` in `duration` that starts at `t` from this one's
    /// jet there: the continuation of a reference whose target changes at
    /// `t`, four times continuously differentiable across `t`.
    pub fn retarget(&self, t: f64, target: SVector<f64, NU>, duration: f64) -> Self {
        Self::new(&self.jet(t), t, target, duration)
    }

    /// The jet the move starts from.
    pub fn start(&self) -> &OutputJet<NU> {
        &self.start
    }

    /// The output the move comes to rest at.
    pub fn target(&self) -> &SVector<f64, NU> {
        &self.target
    }

    pub fn t_start(&self) -> f64 {
        self.t_start
    }

    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Time from which the target is held.
    pub fn t_end(&self) -> f64 {
        self.t_start + self.duration
    }
}

impl<const NU: usize> OutputTrajectory<NU> for Move<NU> {
    fn jet(&self, t: f64) -> OutputJet<NU> {
        if self.duration == 0.0 {
            return OutputJet::at_rest(self.target);
        }
        let big_t = self.duration;
        let tau = (t - self.t_start) / big_t;
        // The part from rest to rest, evaluated as RestToRest does.
        let s = sigma(tau);
        let z0 = self.start.d[0];
        let span = self.target - z0;
        let mut d: [SVector<f64, NU>; MAX_ORDER + 1] = std::array::from_fn(|n| {
            if n == 0 {
                z0 + span * s[0]
            } else {
                span * (s[n] / big_t.powi(n as i32))
            }
        });
        if self.start.is_at_rest() {
            return OutputJet { d };
        }
        // The start derivatives, T^k z^(k) phi_k(tau); d^n/dt^n = T^-n d^n/dtau^n.
        // Clamping holds the start jet before the move and rest after it
        // (phi_k^(n)(0) = delta_kn, phi_k^(n)(1) = 0).
        let phi = hermite_basis(tau.clamp(0.0, 1.0));
        for (n, dn) in d.iter_mut().enumerate() {
            for k in 1..=MAX_ORDER {
                let scale = big_t.powi(k as i32 - n as i32) * phi[k - 1][n];
                *dn += self.start.d[k] * scale;
            }
        }
        OutputJet { d }
    }

    fn rest_until(&self) -> f64 {
        if self.duration == 0.0 {
            f64::INFINITY
        } else if self.start.is_at_rest() {
            self.t_start
        } else {
            f64::NEG_INFINITY
        }
    }
}

/// `before` up to `after.t_start()`, then `after`: a reference whose move
/// is replaced in mid-course. Built by [`Switch::retarget`] from the jet of
/// `before` at the switch, it is four times continuously differentiable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Switch<R, const NU: usize> {
    pub before: R,
    pub after: Move<NU>,
}

impl<R: OutputTrajectory<NU>, const NU: usize> Switch<R, NU> {
    /// `before` until `t`, from there the move to `target` in `duration`
    /// that starts from the jet of `before` at `t`.
    pub fn retarget(before: R, t: f64, target: SVector<f64, NU>, duration: f64) -> Self {
        let after = Move::new(&before.jet(t), t, target, duration);
        Self { before, after }
    }
}

impl<R: OutputTrajectory<NU>, const NU: usize> OutputTrajectory<NU> for Switch<R, NU> {
    fn jet(&self, t: f64) -> OutputJet<NU> {
        if t < self.after.t_start {
            self.before.jet(t)
        } else {
            self.after.jet(t)
        }
    }

    fn rest_until(&self) -> f64 {
        let switch = self.after.t_start;
        let rest = self.before.rest_until();
        if rest < switch {
            rest
        } else {
            self.after.rest_until().max(switch)
        }
    }
}
