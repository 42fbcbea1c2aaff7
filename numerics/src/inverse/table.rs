//! The inverse model's result on the controller's grid, with lookup by time.

use nalgebra::SVector;

use crate::maggi;

/// Desired state, multipliers and input at one instant, on the stack.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InverseSample<const NY: usize, const NC: usize, const NU: usize> {
    pub t: f64,
    /// `y_d`.
    pub y: SVector<f64, NY>,
    /// `y'_d`.
    pub yd: SVector<f64, NY>,
    /// `y''_d`.
    pub ydd: SVector<f64, NY>,
    /// `lambda_d` (for the cable robot: the cable tensions, N).
    pub lambda: SVector<f64, NC>,
    /// `u_d`, the feedforward input.
    pub u: SVector<f64, NU>,
}

impl<const NY: usize, const NC: usize, const NU: usize> InverseSample<NY, NC, NU> {
    /// `x_d = [y_d, y'_d]` (`NX = 2 NY`), the state the feedback of Eq. 30
    /// compares with.
    pub fn state<const NX: usize>(&self) -> SVector<f64, NX> {
        maggi::join(&self.y, &self.yd)
    }
}

/// `y_d, y'_d, y''_d, lambda_d, u_d` at `t_k = t0 + k dt`, `k = 0..len`.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseTable<const NY: usize, const NC: usize, const NU: usize> {
    pub t0: f64,
    pub dt: f64,
    pub y: Vec<SVector<f64, NY>>,
    pub yd: Vec<SVector<f64, NY>>,
    pub ydd: Vec<SVector<f64, NY>>,
    pub lambda: Vec<SVector<f64, NC>>,
    pub u: Vec<SVector<f64, NU>>,
}

impl<const NY: usize, const NC: usize, const NU: usize> InverseTable<NY, NC, NU> {
    /// An empty table on the grid `t0 + k dt` with room for `capacity`
    /// points.
    pub fn with_capacity(t0: f64, dt: f64, capacity: usize) -> Self {
        Self {
            t0,
            dt,
            y: Vec::with_capacity(capacity),
            yd: Vec::with_capacity(capacity),
            ydd: Vec::with_capacity(capacity),
            lambda: Vec::with_capacity(capacity),
            u: Vec::with_capacity(capacity),
        }
    }

    /// Append the next grid point.
    pub fn push(&mut self, s: &InverseSample<NY, NC, NU>) {
        self.y.push(s.y);
        self.yd.push(s.yd);
        self.ydd.push(s.ydd);
        self.lambda.push(s.lambda);
        self.u.push(s.u);
    }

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
    pub fn at_index(&self, k: usize) -> InverseSample<NY, NC, NU> {
        InverseSample {
            t: self.time(k),
            y: self.y[k],
            yd: self.yd[k],
            ydd: self.ydd[k],
            lambda: self.lambda[k],
            u: self.u[k],
        }
    }

    /// Zero-order hold: the grid point at or before `t` (what a controller
    /// sampled on this grid applies over `[t_k, t_k + dt)`).
    pub fn sample(&self, t: f64) -> InverseSample<NY, NC, NU> {
        self.at_index(self.index_at(t))
    }

    /// Linear interpolation between the neighbouring grid points (clamped).
    /// Between grid points the interpolated `y` lies off the constraint
    /// manifold by `O(dt^2)`; on the grid it is exact.
    pub fn interpolate(&self, t: f64) -> InverseSample<NY, NC, NU> {
        let k = self.index_at(t);
        if k + 1 >= self.len() || t <= self.t0 {
            let mut s = self.at_index(k);
            s.t = t;
            return s;
        }
        let f = ((t - self.time(k)) / self.dt).clamp(0.0, 1.0);
        let (a, b) = (self.at_index(k), self.at_index(k + 1));
        InverseSample {
            t,
            y: a.y * (1.0 - f) + b.y * f,
            yd: a.yd * (1.0 - f) + b.yd * f,
            ydd: a.ydd * (1.0 - f) + b.ydd * f,
            lambda: a.lambda * (1.0 - f) + b.lambda * f,
            u: a.u * (1.0 - f) + b.u * f,
        }
    }

    /// `x_d = [y_d, y'_d]` at grid point `k`.
    pub fn state<const NX: usize>(&self, k: usize) -> SVector<f64, NX> {
        maggi::join(&self.y[k], &self.yd[k])
    }
}
