//! The planar cable robot of the paper (Fig. 2) as one implementation of
//! [`crate::model::MultibodyModel`].

pub mod fixed_trolley;
pub mod full;
pub mod initial;
pub mod measure;
pub mod minimal;
pub mod observer;
pub mod params;
pub mod synchronous;
pub mod variant;

pub use fixed_trolley::FixedTrolley;
pub use full::CableRobot;
pub use initial::{consistent_state, StartPose};
pub use measure::{SensorNoise, SensorReadings, SensorSigmas};
pub use minimal::MinimalSway;
pub use params::{CableRobotParams, ParamError};
pub use synchronous::SynchronousCables;
pub use variant::Variant;
