//! The planar cable robot of the paper (Fig. 2) as one implementation of
//! [`crate::model::MultibodyModel`].

pub mod full;
pub mod initial;
pub mod measure;
pub mod params;

pub use full::CableRobot;
pub use initial::{consistent_state, StartPose};
pub use measure::{SensorNoise, SensorReadings, SensorSigmas};
pub use params::{CableRobotParams, ParamError};
