//! Scenario S3 of docs/scenarios.md (paper Fig. 7): where the robot
//! starts and the move of the platform, for the tests and benchmarks that
//! use them (each as a `#[path]` module; not every one uses every item).
#![allow(dead_code)]

use nalgebra::{SVector, Vector3};

use mbs_numerics::reference::RestToRest;

use cable_robot::{consistent_state, CableRobot, StartPose};

/// Trolley and platform at `(4, 4)` m, at rest.
pub fn start() -> StartPose {
    StartPose {
        s: 4.0,
        x_p: 4.0,
        z_p: 4.0,
        ..StartPose::default()
    }
}

/// The straight line `[4, 4, 0] -> [6, 6, 0]` in 10 s from t = 0.
pub fn reference() -> RestToRest<3> {
    RestToRest::new(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    )
}

/// The coordinates `y` at the start pose (a guess for the inverse model).
pub fn start_coordinates(model: &CableRobot) -> SVector<f64, 6> {
    consistent_state(model, &start())
        .expect("the S3 start pose is consistent")
        .0
}
