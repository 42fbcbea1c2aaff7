//! The inverse model advanced one grid step at a time: BDF on the projected
//! servo-constraint DAE ([`super::residual`]), Newton's method with exact
//! Jacobians and an equilibrated Newton matrix, started at rest in a static
//! equilibrium. Every vector and matrix is on the stack.

use nalgebra::SVector;
use num_dual::DualSVec64;
use serde::{Deserialize, Serialize};
use short_float::Short;

use super::bdf;
use super::newton::{flat, flat_mut, flat_square_mut, NewtonMatrix, Square, Vector};
use super::output_jets::{eps, seed};
use super::residual::{kinematics, residual, Residual, StepData};
use super::solver::{InverseError, InverseSettings, InverseStats};
use super::table::InverseSample;
use crate::equilibrium::{static_equilibrium, Equilibrium};
use crate::model::OutputModel;
use crate::reference::OutputTrajectory;

/// Corrections below this size that no longer shrink are round-off.
const ROUND_OFF_FLOOR: f64 = 1e-11;

/// The unknowns `w = [y, lambda, u]` of one step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Unknowns<const NY: usize, const NC: usize, const NU: usize> {
    y: SVector<f64, NY>,
    lambda: SVector<f64, NC>,
    u: SVector<f64, NU>,
}

impl<const NY: usize, const NC: usize, const NU: usize> Unknowns<NY, NC, NU> {
    fn zeros() -> Self {
        Self {
            y: SVector::zeros(),
            lambda: SVector::zeros(),
            u: SVector::zeros(),
        }
    }

    fn add_scaled(&mut self, other: &Self, s: f64) {
        self.y += other.y * s;
        self.lambda += other.lambda * s;
        self.u += other.u * s;
    }

    /// `w -= dw`, `dw` in the order `[y, lambda, u]`.
    fn subtract(&mut self, dw: &[f64]) {
        let (dy, rest) = dw.split_at(NY);
        let (dl, du) = rest.split_at(NC);
        self.y -= SVector::<f64, NY>::from_column_slice(dy);
        self.lambda -= SVector::<f64, NC>::from_column_slice(dl);
        self.u -= SVector::<f64, NU>::from_column_slice(&du[..NU]);
    }
}

/// The last `MAX_ORDER` solutions `(w, v)` in a ring buffer (the BDF needs
/// `order` of them, the predictor up to four).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct History<const NY: usize, const NC: usize, const NU: usize> {
    ring: [(Unknowns<NY, NC, NU>, SVector<f64, NY>); bdf::MAX_ORDER],
    /// Index of the most recent entry.
    head: usize,
}

impl<const NY: usize, const NC: usize, const NU: usize> History<NY, NC, NU> {
    /// The entry `j` steps back (`0`: the most recent).
    fn back(&self, j: usize) -> &(Unknowns<NY, NC, NU>, SVector<f64, NY>) {
        &self.ring[(self.head + j) % bdf::MAX_ORDER]
    }

    fn push(&mut self, w: Unknowns<NY, NC, NU>, v: SVector<f64, NY>) {
        self.head = (self.head + bdf::MAX_ORDER - 1) % bdf::MAX_ORDER;
        self.ring[self.head] = (w, v);
    }
}

/// The residual as one vector, rows `[c; h - z_d; Eq. 1]`.
fn stack<const NY: usize, const NC: usize, const NU: usize>(
    r: &Residual<f64, NY, NC, NU>,
) -> Vector<NY> {
    let mut out = [[0.0; NY]; 2];
    let o = flat_mut(&mut out);
    o[..NC].copy_from_slice(r.constraints.as_slice());
    o[NC..NC + NU].copy_from_slice(r.outputs.as_slice());
    o[NC + NU..NC + NU + NY].copy_from_slice(r.dynamics.as_slice());
    out
}

/// The inverse model of a model with `NY` coordinates, `NC` constraints and
/// `NU` inputs and outputs (paper Eq. 10, method in [`super`]), marched
/// along the controller's grid one step at a time.
///
/// Created at rest in a static equilibrium ([`InverseMarcher::at_rest`]),
/// then [`InverseMarcher::step`] advances it by one grid step `dt` (in
/// `substeps` BDF steps) along any desired output trajectory that is four
/// times continuously differentiable and continuous, with its first four
/// derivatives, with the part of the trajectory the marcher has already
/// used: the reference may be replaced between steps, e.g. by a
/// [`crate::reference::Move`] retargeted at the current grid time, and the
/// BDF history carries on (no restart from an equilibrium in mid-move).
///
/// The marcher holds no reference to the model or the trajectory (both are
/// passed to every step, and must be the same model each time) and is
/// `Copy`: a caller can run a copy ahead to tabulate a whole move. A step
/// allocates nothing.
/// Serialisable (serde) with everything it carries, so that a restored
/// copy continues bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InverseMarcher<const NY: usize, const NC: usize, const NU: usize> {
    settings: InverseSettings,
    /// Internal step `dt / substeps`.
    h: f64,
    /// Time of the start; internal step `n` is at `t_begin + n h`.
    t_begin: f64,
    /// Internal steps done.
    n: usize,
    /// The last grid point.
    sample: InverseSample<NY, NC, NU>,
    /// Unknowns and velocities of the last steps.
    history: History<NY, NC, NU>,
    newton: Option<NewtonMatrix<NY, NC, NU>>,
    stats: InverseStats,
}

impl<const NY: usize, const NC: usize, const NU: usize> InverseMarcher<NY, NC, NU> {
    /// Number of unknowns of a step, `NY + NC + NU`.
    const NW: usize = NY + NC + NU;

    /// At rest at time `t` in the static equilibrium for the output `z`
    /// (found from `y_guess`), the exact solution while the reference rests
    /// at `z` and a consistent BDF history (see [`super`], "Consistent
    /// start").
    pub fn at_rest<M>(
        model: &M,
        z: &SVector<f64, NU>,
        y_guess: &SVector<f64, NY>,
        t: f64,
        settings: &InverseSettings,
    ) -> Result<Self, InverseError>
    where
        M: OutputModel<NY, NC, NU>,
    {
        settings.check()?;
        let eq = static_equilibrium(model, z, y_guess).map_err(InverseError::Equilibrium)?;
        Self::from_equilibrium(&eq, t, settings)
    }

    /// At rest at time `t` in the static equilibrium `eq`.
    pub fn from_equilibrium(
        eq: &Equilibrium<NY, NC, NU>,
        t: f64,
        settings: &InverseSettings,
    ) -> Result<Self, InverseError> {
        const {
            assert!(
                NC + NU <= NY,
                "more constraints and outputs than coordinates"
            )
        };
        settings.check()?;
        if !t.is_finite() {
            return Err(InverseError::Settings(format!(
                "the start time must be finite, got {t}"
            )));
        }
        let s = *settings;
        let w = Unknowns {
            y: eq.y,
            lambda: eq.lambda,
            u: eq.u,
        };
        Ok(Self {
            settings: s,
            h: s.dt / s.substeps as f64,
            t_begin: t,
            n: 0,
            sample: InverseSample {
                t,
                y: eq.y,
                yd: SVector::zeros(),
                ydd: SVector::zeros(),
                lambda: eq.lambda,
                u: eq.u,
            },
            history: History {
                ring: [(w, SVector::zeros()); bdf::MAX_ORDER],
                head: 0,
            },
            newton: None,
            stats: InverseStats::default(),
        })
    }

    /// The last grid point reached (at creation, the equilibrium).
    pub fn sample(&self) -> &InverseSample<NY, NC, NU> {
        &self.sample
    }

    /// Time of the last grid point reached.
    pub fn time(&self) -> f64 {
        self.sample.t
    }

    pub fn settings(&self) -> &InverseSettings {
        &self.settings
    }

    /// Whether this is a marcher stepping leaves (for a restored state):
    /// valid settings, the internal step `dt / substeps`, the last grid
    /// point at `t_begin + n h` on a grid step, a finite start.
    pub fn check_consistent(&self) -> Result<(), String> {
        let s = &self.settings;
        s.check().map_err(|e| e.to_string())?;
        let t = self.t_begin + self.n as f64 * self.h;
        let consistent = self.h.to_bits() == (s.dt / s.substeps as f64).to_bits()
            && self.t_begin.is_finite()
            && self.n.is_multiple_of(s.substeps)
            && (t - self.sample.t).abs() <= 1e-9 * t.abs().max(1.0);
        if consistent {
            Ok(())
        } else {
            Err(format!(
                "the inverse model's steps (h = {} s, {} of them from t = {} s) do not lead to its last point at t = {} s",
                Short(self.h), self.n, Short(self.t_begin), Short(self.sample.t)))
        }
    }

    /// Work counters since creation.
    pub fn stats(&self) -> &InverseStats {
        &self.stats
    }

    /// Advance by one grid step `dt` along `reference` and return the new
    /// grid point. The reference is evaluated at the internal steps in
    /// `(t, t + dt]` only.
    ///
    /// After an error the marcher is left within the step and must not be
    /// stepped further; keep a copy to retry from.
    pub fn step<M, R>(
        &mut self,
        model: &M,
        reference: &R,
    ) -> Result<InverseSample<NY, NC, NU>, InverseError>
    where
        M: OutputModel<NY, NC, NU>,
        R: OutputTrajectory<NU> + ?Sized,
    {
        for _ in 0..self.settings.substeps {
            self.substep(model, reference)?;
        }
        Ok(self.sample)
    }

    /// One BDF step of size `h`.
    fn substep<M, R>(&mut self, model: &M, reference: &R) -> Result<(), InverseError>
    where
        M: OutputModel<NY, NC, NU>,
        R: OutputTrajectory<NU> + ?Sized,
    {
        let n = self.n + 1;
        let t = self.t_begin + n as f64 * self.h;
        let mut y_sum = SVector::<f64, NY>::zeros();
        let mut v_sum = SVector::<f64, NY>::zeros();
        let alpha = bdf::coefficients(self.settings.order);
        for (j, a) in alpha.iter().enumerate().skip(1) {
            let (wj, vj) = self.history.back(j - 1);
            y_sum += wj.y * *a;
            v_sum += vj * *a;
        }
        let data = StepData {
            h: self.h,
            alpha0: alpha[0],
            y_hist: y_sum,
            v_hist: v_sum,
            jet: reference.jet(t),
        };
        // Predictor: polynomial extrapolation of the last solutions.
        let mut w = Unknowns::zeros();
        for (j, g) in bdf::extrapolation(self.settings.order.min(3))
            .iter()
            .enumerate()
        {
            w.add_scaled(&self.history.back(j).0, *g);
        }
        self.newton_solve(model, &data, &mut w, t)?;
        self.stats.steps += 1;

        let k = kinematics::<M, f64, NY, NC, NU>(model, &data, &w.y);
        self.history.push(w, k.v);
        self.n = n;
        if n.is_multiple_of(self.settings.substeps) {
            self.sample = InverseSample {
                t,
                y: w.y,
                yd: k.v,
                ydd: k.a,
                lambda: w.lambda,
                u: w.u,
            };
        }
        Ok(())
    }

    /// Newton's matrix at `w`: the columns of `y` by one pass of vector
    /// dual numbers; `lambda` and `u` enter Eq. 1 linearly, with the
    /// columns `-C^T` and `-B`.
    fn newton_matrix<M>(
        &mut self,
        model: &M,
        data: &StepData<NY, NU>,
        w: &Unknowns<NY, NC, NU>,
        t: f64,
    ) -> Result<NewtonMatrix<NY, NC, NU>, InverseError>
    where
        M: OutputModel<NY, NC, NU>,
    {
        self.stats.jacobians += 1;
        let n = Self::NW;
        let (r, k) = residual::<M, DualSVec64<NY>, NY, NC, NU>(
            model,
            data,
            &seed(&w.y),
            &w.lambda.map(DualSVec64::from_re),
            &w.u.map(DualSVec64::from_re),
        );
        let b = model.input_matrix(&w.y);
        let mut j: Square<NY> = [[[0.0; NY]; NY]; 4];
        let a = flat_square_mut(&mut j);
        let mut set_row = |i: usize, d: &DualSVec64<NY>| {
            a[i * n..i * n + NY].copy_from_slice(eps(d).as_slice());
        };
        for (i, d) in r.constraints.iter().enumerate() {
            set_row(i, d);
        }
        for (i, d) in r.outputs.iter().enumerate() {
            set_row(NC + i, d);
        }
        for (i, d) in r.dynamics.iter().enumerate() {
            set_row(NC + NU + i, d);
        }
        for i in 0..NY {
            let row = (NC + NU + i) * n;
            for c in 0..NC {
                a[row + NY + c] = -k.c[(c, i)].re;
            }
            for c in 0..NU {
                a[row + NY + NC + c] = -b[(i, c)];
            }
        }
        NewtonMatrix::new(j).ok_or(InverseError::Singular { t })
    }

    /// Simplified Newton iteration: the factorised matrix is kept from step
    /// to step (the step size is constant and the trajectory smooth) and
    /// recomputed, exactly by dual numbers, when the iteration contracts
    /// slowly.
    fn newton_solve<M>(
        &mut self,
        model: &M,
        data: &StepData<NY, NU>,
        w: &mut Unknowns<NY, NC, NU>,
        t: f64,
    ) -> Result<(), InverseError>
    where
        M: OutputModel<NY, NC, NU>,
    {
        let s = self.settings;
        let mut fresh = false;
        if self.newton.is_none() {
            self.newton = Some(self.newton_matrix(model, data, w, t)?);
            fresh = true;
        }
        let mut prev = f64::INFINITY;
        let mut size = f64::INFINITY;
        let mut dw: Vector<NY> = [[0.0; NY]; 2];
        for _ in 0..s.max_iter {
            self.stats.newton_iterations += 1;
            let (r, _) = residual::<M, f64, NY, NC, NU>(model, data, &w.y, &w.lambda, &w.u);
            let r = stack(&r);
            if !flat(&r)[..Self::NW].iter().all(|x| x.is_finite()) {
                return Err(InverseError::NotConverged {
                    t,
                    correction: f64::NAN,
                });
            }
            let Some(newton) = &self.newton else {
                unreachable!("factorised above");
            };
            newton.solve(&r, &mut dw);
            let d = &flat(&dw)[..Self::NW];
            // The positions decide convergence: `lambda` and `u` enter Eq. 1
            // linearly and follow them within the same step.
            size = d[..NY]
                .iter()
                .zip(w.y.iter())
                .map(|(d, x)| d.abs() / (1.0 + x.abs()))
                .fold(0.0, f64::max);
            w.subtract(d);
            if size <= s.tol {
                return Ok(());
            }
            if size > 0.5 * prev {
                if size < ROUND_OFF_FLOOR && fresh {
                    // No more progress with an exact matrix: round-off reached.
                    return Ok(());
                }
                if !fresh {
                    self.newton = Some(self.newton_matrix(model, data, w, t)?);
                    fresh = true;
                    prev = f64::INFINITY;
                    continue;
                }
            }
            prev = size;
        }
        Err(InverseError::NotConverged {
            t,
            correction: size,
        })
    }
}
