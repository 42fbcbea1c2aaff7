//! The unscented Kalman filter (Julier and Uhlmann 2004; van der Merwe 2004)
//! and its DAE form with measurements of the algebraic variables (paper,
//! "Observer design", Eqs. 13-19).
//!
//! - [`unscented`]: scaled sigma points, weights and the unscented transform
//!   that replaces the linear propagation of Eqs. 13-14 and the covariances of
//!   Eq. 15;
//! - [`state_space`]: the space the filter works on, with a tangent
//!   parametrisation (`retract`, `difference`), and its Euclidean case;
//! - [`filter`]: predict (Eqs. 13-14) and update (Eqs. 15-17) in unscented
//!   form on any [`state_space::StateSpace`];
//! - [`manifold`]: the constraint manifold of a multibody model in tangent
//!   coordinates `J = Q_2` (Eq. 6), so the covariance stays positive definite;
//! - [`fixed_step`]: the classical Runge-Kutta step used to propagate sigma
//!   points through Maggi's ODE (Eq. 9);
//! - [`dae_observer`]: the DAE observer for any
//!   [`crate::model::MultibodyModel`]: prediction through Eq. 9, measurement
//!   functions of `(y, y', y'', lambda, u)` with `lambda` from Eq. 19.

pub mod dae_observer;
pub mod error;
pub mod filter;
pub mod fixed_step;
pub mod manifold;
pub mod state_space;
pub mod unscented;

pub use dae_observer::{DaeObserver, DaeObserverSettings, MeasurementPoint, ProcessNoise};
pub use error::UkfError;
pub use filter::{Innovation, MeasurementPrediction, Ukf};
pub use manifold::ConstraintManifold;
pub use state_space::{Euclidean, StateSpace};
pub use unscented::{unscented_transform, Moments, SigmaParams, SigmaWeights};
