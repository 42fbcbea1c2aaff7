//! The inverse model's result on the controller's grid, with lookup by time.

use nalgebra::DVector;

use crate::maggi::join;

/// Desired state, multipliers and input at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseSample {
    pub t: f64,
    /// `y_d`.
    pub y: DVector<f64>,
    /// `y'_d`.
    pub yd: DVector<f64>,
    /// `y''_d`.
    pub ydd: DVector<f64>,
    /// `lambda_d` (for the cable robot: the cable tensions, N).
    pub lambda: DVector<f64>,
    /// `u_d`, the feedforward input.
    pub u: DVector<f64>,
}

impl InverseSample {
    /// `x_d = [y_d, y'_d]`, the state the feedback of Eq. 30 compares with.
    pub fn state(&self) -> DVector<f64> {
        join(&self.y, &self.yd)
    }
}

/// `y_d, y'_d, y''_d, lambda_d, u_d` at `t_k = t0 + k dt`, `k = 0..len`.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseTable {
    pub t0: f64,
    pub dt: f64,
    pub y: Vec<DVector<f64>>,
    pub yd: Vec<DVector<f64>>,
    pub ydd: Vec<DVector<f64>>,
    pub lambda: Vec<DVector<f64>>,
    pub u: Vec<DVector<f64>>,
}

impl InverseTable {
    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.y.len()
    }

    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }

    /// `t_k`.
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// Time of the last grid point.
    pub fn t_end(&self) -> f64 {
        self.time(self.len().saturating_sub(1))
    }

    /// Index of the grid point at or before `t` (a time within 1e-9 of the
    /// step of a grid point counts as that point), clamped to the table:
    /// before `t0` the first point, after the end the last one (the
    /// reference is held there).
    pub fn index_at(&self, t: f64) -> usize {
        let x = (t - self.t0) / self.dt;
        if x.is_nan() || x <= 0.0 {
            return 0;
        }
        ((x + 1e-9).floor() as usize).min(self.len().saturating_sub(1))
    }

    /// Everything at grid point `k`.
    pub fn at_index(&self, k: usize) -> InverseSample {
        InverseSample {
            t: self.time(k),
            y: self.y[k].clone(),
            yd: self.yd[k].clone(),
            ydd: self.ydd[k].clone(),
            lambda: self.lambda[k].clone(),
            u: self.u[k].clone(),
        }
    }

    /// Zero-order hold: the grid point at or before `t` (what a controller
    /// sampled on this grid applies over `[t_k, t_k + dt)`).
    pub fn sample(&self, t: f64) -> InverseSample {
        self.at_index(self.index_at(t))
    }

    /// Linear interpolation between the neighbouring grid points (clamped).
    /// Between grid points the interpolated `y` lies off the constraint
    /// manifold by `O(dt^2)`; on the grid it is exact.
    pub fn interpolate(&self, t: f64) -> InverseSample {
        let k = self.index_at(t);
        if k + 1 >= self.len() || t <= self.t0 {
            let mut s = self.at_index(k);
            s.t = t;
            return s;
        }
        let f = ((t - self.time(k)) / self.dt).clamp(0.0, 1.0);
        let mix = |v: &[DVector<f64>]| &v[k] * (1.0 - f) + &v[k + 1] * f;
        InverseSample {
            t,
            y: mix(&self.y),
            yd: mix(&self.yd),
            ydd: mix(&self.ydd),
            lambda: mix(&self.lambda),
            u: mix(&self.u),
        }
    }

    /// `x_d = [y_d, y'_d]` at grid point `k`.
    pub fn state(&self, k: usize) -> DVector<f64> {
        join(&self.y[k], &self.yd[k])
    }
}
