//! Explicit Runge-Kutta integration with error control: the Dormand-Prince
//! 5(4) pair (Dormand and Prince 1980; Hairer, Nørsett, Wanner, "Solving
//! Ordinary Differential Equations I", sec. II.5), order 5 with a 4th-order
//! embedded error estimate, used for the Maggi ODE (Eq. 9).
//!
//! The state is any [`OdeState`], e.g. a stack `SVector`, so that a step
//! allocates nothing.

use nalgebra::SVector;

/// What the integrators need of a state: in-place linear combinations and
/// its components, for error norms.
pub trait OdeState: Clone {
    /// `self += a x`.
    fn axpy(&mut self, a: f64, x: &Self);
    /// `self *= a`.
    fn scale(&mut self, a: f64);
    /// The components, in a fixed order.
    fn values(&self) -> impl Iterator<Item = f64> + '_;
    /// Number of components.
    fn dim(&self) -> usize {
        self.values().count()
    }
    /// Whether every component is finite.
    fn all_finite(&self) -> bool {
        self.values().all(f64::is_finite)
    }
}

impl<const N: usize> OdeState for SVector<f64, N> {
    fn axpy(&mut self, a: f64, x: &Self) {
        nalgebra::Matrix::axpy(self, a, x, 1.0);
    }
    fn scale(&mut self, a: f64) {
        self.scale_mut(a);
    }
    fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.iter().copied()
    }
    fn dim(&self) -> usize {
        N
    }
}

/// Step-size controller settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerances {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: f64,
    /// Largest internal step (s).
    pub h_max: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-12,
            h_max: 0.01,
        }
    }
}

/// Why an integration failed.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    /// The step size fell below the round-off limit at time `t`.
    StepTooSmall { t: f64 },
    /// The right-hand side returned NaN or infinity at time `t`.
    NonFinite { t: f64 },
    /// More than the allowed number of steps.
    TooManySteps { t: f64 },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::StepTooSmall { t } => {
                write!(f, "integration step size underflow at t = {t} s")
            }
            IntegrationError::NonFinite { t } => {
                write!(f, "the equations of motion are not finite at t = {t} s")
            }
            IntegrationError::TooManySteps { t } => {
                write!(f, "too many integration steps before t = {t} s")
            }
        }
    }
}

/// Counters of one call, for benchmarks and diagnostics.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepStats {
    pub accepted: usize,
    pub rejected: usize,
    pub evaluations: usize,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights minus 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Dormand-Prince 5(4) integrator that remembers its step size between calls.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dopri5 {
    pub tol: Tolerances,
    /// Step size proposed for the next call (0 = choose automatically).
    pub h_next: f64,
}

impl Dopri5 {
    pub fn new(tol: Tolerances) -> Self {
        Self { tol, h_next: 0.0 }
    }

    /// Integrate `x' = f(t, x)` from `t0` to `t1`, landing exactly on `t1`.
    pub fn integrate<S, F>(
        &mut self,
        mut f: F,
        t0: f64,
        x0: &S,
        t1: f64,
    ) -> Result<(S, StepStats), IntegrationError>
    where
        S: OdeState,
        F: FnMut(f64, &S) -> S,
    {
        let mut stats = StepStats::default();
        let mut t = t0;
        let mut x = x0.clone();
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok((x, stats));
        }
        let mut k0 = f(t, &x);
        stats.evaluations += 1;
        if !k0.all_finite() {
            return Err(IntegrationError::NonFinite { t });
        }
        let mut h = if self.h_next > 0.0 {
            self.h_next
        } else {
            self.initial_step(&x, &k0, span)
        };
        h = h.min(self.tol.h_max);
        let mut last_rejected = false;
        let max_steps = 1_000_000;
        let n = x.dim() as f64;
        // Stage derivatives, reused from step to step.
        let mut k: [S; 7] = std::array::from_fn(|_| k0.clone());
        while t < t1 {
            if stats.accepted + stats.rejected > max_steps {
                return Err(IntegrationError::TooManySteps { t });
            }
            // Land exactly on t1 without leaving a sliver step.
            let remaining = t1 - t;
            let mut hs = h;
            let mut last = false;
            if hs >= remaining * (1.0 - 1e-12) {
                hs = remaining;
                last = true;
            } else if hs > 0.5 * remaining {
                hs = 0.5 * remaining;
            }
            if hs <= 1e-14 * t.abs().max(1.0) {
                return Err(IntegrationError::StepTooSmall { t });
            }
            k[0] = k0.clone();
            for s in 1..7 {
                let mut xs = x.clone();
                for (j, kj) in k.iter().enumerate().take(s) {
                    let a = A[s][j];
                    if a != 0.0 {
                        xs.axpy(hs * a, kj);
                    }
                }
                k[s] = f(t + C[s] * hs, &xs);
                stats.evaluations += 1;
            }
            // Stage 7 is evaluated at the 5th-order solution (FSAL).
            let mut x_new = x.clone();
            for (j, kj) in k.iter().enumerate().take(6) {
                let a = A[6][j];
                if a != 0.0 {
                    x_new.axpy(hs * a, kj);
                }
            }
            let mut e = k[0].clone();
            e.scale(E[0]);
            for (j, kj) in k.iter().enumerate().skip(1) {
                if E[j] != 0.0 {
                    e.axpy(E[j], kj);
                }
            }
            let mut err2 = 0.0;
            let mut finite = true;
            for ((ei, xi), xni) in e.values().zip(x.values()).zip(x_new.values()) {
                let sc = self.tol.atol + self.tol.rtol * xi.abs().max(xni.abs());
                let r = hs * ei / sc;
                if !r.is_finite() {
                    finite = false;
                }
                err2 += r * r;
            }
            let err = if finite {
                (err2 / n).sqrt()
            } else {
                f64::INFINITY
            };
            if err <= 1.0 {
                stats.accepted += 1;
                t = if last { t1 } else { t + hs };
                x = x_new;
                k0 = k[6].clone();
                let fac = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                };
                let fac = if last_rejected { fac.min(1.0) } else { fac };
                // Keep the proposal of the full step when the last one was cut.
                h = (if last { h.max(hs) } else { hs } * fac).min(self.tol.h_max);
                last_rejected = false;
            } else {
                stats.rejected += 1;
                let fac = if err.is_finite() {
                    (0.9 * err.powf(-0.2)).clamp(0.1, 1.0)
                } else {
                    0.1
                };
                h = hs * fac;
                last_rejected = true;
            }
        }
        self.h_next = h;
        if !x.all_finite() {
            return Err(IntegrationError::NonFinite { t });
        }
        Ok((x, stats))
    }

    /// Starting step after Hairer, Nørsett, Wanner (II.4), simplified.
    fn initial_step<S: OdeState>(&self, x: &S, k0: &S, span: f64) -> f64 {
        let mut d0 = 0.0;
        let mut d1 = 0.0;
        for (xi, ki) in x.values().zip(k0.values()) {
            let sc = self.tol.atol + self.tol.rtol * xi.abs();
            d0 += (xi / sc).powi(2);
            d1 += (ki / sc).powi(2);
        }
        let n = x.dim() as f64;
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let h = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h.min(span).min(self.tol.h_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_oscillator_matches_closed_form() {
        let mut rk = Dopri5::new(Tolerances {
            rtol: 1e-11,
            atol: 1e-13,
            h_max: 1.0,
        });
        let x0 = SVector::<f64, 2>::new(1.0, 0.0);
        let (x, stats) = rk
            .integrate(
                |_, x: &SVector<f64, 2>| SVector::<f64, 2>::new(x[1], -x[0]),
                0.0,
                &x0,
                10.0,
            )
            .unwrap();
        assert!((x[0] - 10f64.cos()).abs() < 1e-9, "{}", x[0] - 10f64.cos());
        assert!((x[1] + 10f64.sin()).abs() < 1e-9);
        assert!(stats.accepted > 10);
    }

    #[test]
    fn fifth_order_convergence_with_fixed_steps() {
        // y' = y cos t, y = exp(sin t); halving h must cut the error ~32x.
        let run = |h: f64| {
            let mut rk = Dopri5::new(Tolerances {
                rtol: 1.0,
                atol: 1.0,
                h_max: h,
            });
            rk.h_next = h;
            let x0 = SVector::<f64, 1>::new(1.0);
            let (x, _) = rk
                .integrate(|t, x: &SVector<f64, 1>| x * t.cos(), 0.0, &x0, 2.0)
                .unwrap();
            (x[0] - 2f64.sin().exp()).abs()
        };
        let (e1, e2) = (run(0.1), run(0.05));
        let order = (e1 / e2).log2();
        assert!(order > 4.5 && order < 6.5, "observed order {order}");
    }

    #[test]
    fn lands_exactly_on_end_point_and_reports_nan() {
        let mut rk = Dopri5::new(Tolerances::default());
        let x0 = SVector::<f64, 1>::new(0.0);
        let (x, _) = rk
            .integrate(|_, _| SVector::<f64, 1>::new(1.0), 0.0, &x0, 0.0137)
            .unwrap();
        assert!((x[0] - 0.0137).abs() < 1e-15);
        let err = rk
            .integrate(|_, _| SVector::<f64, 1>::new(f64::NAN), 0.0, &x0, 1.0)
            .unwrap_err();
        assert_eq!(err, IntegrationError::NonFinite { t: 0.0 });
    }
}
