//! CableRobotController: the two-degree-of-freedom controller of Otto,
//! Rückwald and Seifried (servo-constraint feedforward, LQR feedback, DAE
//! unscented Kalman filter) as an FMI 2.0 co-simulation FMU. The controller
//! lives in `cable-robot` (`controller::TwoDofController`); this crate
//! declares the variables ([`variables`]), maps them ([`controller`]) and
//! logs what the samples meet ([`conditions`]).

pub mod conditions;
pub mod controller;
pub mod variables;

fmi_export::export_fmu!(controller::Controller);
