//! The classical fourth-order Runge-Kutta method with fixed steps (Kutta
//! 1901; Hairer, Nørsett, Wanner, "Solving Ordinary Differential Equations
//! I", sec. II.1). The observer propagates every sigma point through
//! Maggi's ODE (Eq. 9) over one sample with a fixed number of these steps:
//! no error control, so the cost per sample is fixed and known.

use nalgebra::SVector;

/// Integrate the autonomous `x' = f(x)` over `h` in `steps` equal RK4 steps.
pub fn rk4<F, const N: usize>(
    mut f: F,
    x0: &SVector<f64, N>,
    h: f64,
    steps: usize,
) -> SVector<f64, N>
where
    F: FnMut(&SVector<f64, N>) -> SVector<f64, N>,
{
    let steps = steps.max(1);
    let dt = h / steps as f64;
    let mut x = *x0;
    for _ in 0..steps {
        let k1 = f(&x);
        let mut xs = x;
        xs.axpy(0.5 * dt, &k1, 1.0);
        let k2 = f(&xs);
        xs.copy_from(&x);
        xs.axpy(0.5 * dt, &k2, 1.0);
        let k3 = f(&xs);
        xs.copy_from(&x);
        xs.axpy(dt, &k3, 1.0);
        let k4 = f(&xs);
        x.axpy(dt / 6.0, &k1, 1.0);
        x.axpy(dt / 3.0, &k2, 1.0);
        x.axpy(dt / 3.0, &k3, 1.0);
        x.axpy(dt / 6.0, &k4, 1.0);
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fourth_order_convergence() {
        // x1' = -x2, x2' = x1 from (1, 0): 20 steps against 40.
        let f = |x: &SVector<f64, 2>| SVector::<f64, 2>::new(-x[1], x[0]);
        let x0 = SVector::<f64, 2>::new(1.0, 0.0);
        let err = |steps: usize| {
            let x = rk4(f, &x0, 2.0, steps);
            ((x[0] - 2f64.cos()).powi(2) + (x[1] - 2f64.sin()).powi(2)).sqrt()
        };
        let order = (err(20) / err(40)).log2();
        assert!(order > 3.8 && order < 4.2, "observed order {order}");
    }
}
