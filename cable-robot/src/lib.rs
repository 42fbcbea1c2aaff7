//! The planar cable robot of Otto, Rückwald and Seifried, "Control of
//! Multibody Systems in DAE Form Applied to a Cable Robot" (Fig. 2), built
//! on the generic numerics of `mbs-numerics`:
//!
//! - [`model`]: the robot in redundant coordinates (paper Eq. 20) as a
//!   [`mbs_numerics::model::MultibodyModel`], its parameters, consistent
//!   start states and the reduced variants the controller is designed on;
//! - [`sensors`]: the encoders, force sensors and IMU, with seeded noise;
//! - [`observer`]: the DAE unscented Kalman filter with these sensors;
//! - [`controller`]: the sampled two-degree-of-freedom controller (Eq. 30).
//!
//! Nothing in this crate knows about FMI.

// `!(x > 0.0)` is how this crate refuses NaN along with the wrong sign.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod controller;
pub mod model;
pub mod observer;
pub mod sensors;

pub use model::{
    consistent_state, CableRobot, CableRobotParams, FixedTrolley, MinimalSway, StartPose,
    SynchronousCables, Variant,
};
pub use sensors::{SensorNoise, SensorReadings, SensorSigmas};
