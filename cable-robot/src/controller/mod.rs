//! The sampled two-degree-of-freedom controller of the paper (Eq. 30):
//! `u = u_d + K(t) (x_hat - x_d(t))` in the paper's sign, here
//! `u = u_d - K (x_hat - x_d)`, with the servo-constraint feedforward
//! `(x_d, u_d)`, one of the LQR designs, and the DAE unscented Kalman filter
//! for `x_hat` on the full model.
//!
//! - [`config`]: what the controller is built from, declared once as a
//!   parameter table, and the rules across its fields;
//! - [`error`]: why a configuration cannot work and what the reference
//!   from the inputs meets, naming the configuration's fields by id;
//! - [`design`]: the feedforward and gain tables, computed once in
//!   [`TwoDofController::new`];
//! - [`runtime`]: the samples; each costs one filter step and one
//!   matrix-vector product;
//! - [`outputs`]: what the controller reports after each sample, declared
//!   once as a table;
//! - [`report`]: what the last sample met, for the log;
//! - [`stepping`]: the samples of a communication step, and the controller
//!   continued from a saved state.

pub mod config;
pub mod design;
pub mod error;
pub mod outputs;
pub mod report;
pub mod runtime;
pub mod stepping;

pub use config::{
    CommandLimits, ControllerConfig, GridLength, Mode, ReferenceSource, ReferenceSpec,
    MAX_GRID_SAMPLES, Q_DEFAULT, TARGETS,
};
pub use design::{DesignState, TargetOutcome};
pub use error::{
    ConfigError, ModelCheck, ModelFault, Problem, ReachError, ReferenceNote, SampleError,
};
pub use outputs::{ControllerOutputs, OUTPUTS, REFERENCE_OUTPUTS};
pub use report::{Event, Finding, SampleReport, Topic};
pub use runtime::{RuntimeState, TwoDofController};
pub use stepping::{ResumeError, StepError, StepInputs};
