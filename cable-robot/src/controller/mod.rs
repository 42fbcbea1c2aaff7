//! The sampled two-degree-of-freedom controller of the paper (Eq. 30):
//! `u = u_d + K(t) (x_hat - x_d(t))` in the paper's sign, here
//! `u = u_d - K (x_hat - x_d)`, with the servo-constraint feedforward
//! `(x_d, u_d)`, one of the LQR designs, and the DAE unscented Kalman filter
//! for `x_hat` on the full model.
//!
//! - [`config`]: what the controller is built from and the checks that
//!   refuse a configuration that cannot work;
//! - [`design`]: the feedforward and gain tables, computed once in
//!   [`TwoDofController::new`];
//! - [`runtime`]: the samples; each costs one filter step and one
//!   matrix-vector product.

pub mod config;
pub mod design;
pub mod runtime;

pub use config::{
    CommandLimits, ConfigError, ControllerConfig, Mode, ReferenceSource, ReferenceSpec,
    MAX_GRID_SAMPLES,
};
pub use design::{DesignState, TargetOutcome};
pub use runtime::{ControllerOutputs, RuntimeState, SampleReport, TwoDofController};
