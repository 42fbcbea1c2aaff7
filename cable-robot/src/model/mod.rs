//! The cable robot as a multibody model in redundant coordinates, its
//! parameters, consistent start states, and the variants of the paper's
//! experiments.

pub mod fixed_trolley;
pub mod full;
pub mod initial;
pub mod minimal;
pub mod params;
pub mod synchronous;
pub mod variant;

pub use fixed_trolley::FixedTrolley;
pub use full::{idx, CableRobot, COORDINATES, INPUTS, TENSIONS};
pub use initial::{consistent_state, StartPose, HOME};
pub use minimal::MinimalSway;
pub use params::CableRobotParams;
pub use synchronous::SynchronousCables;
pub use variant::{DesignModel, Variant};
