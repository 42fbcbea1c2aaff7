//! The cable robot's observer: the DAE unscented Kalman filter with the
//! robot's sensors ([`filter`], paper Eqs. 13-19), the plausibility of the
//! readings and the state they imply ([`readings`]), and the supervision
//! that starts, gates and restarts the filter ([`estimator`]).

pub mod estimator;
pub mod filter;
pub mod readings;

pub use estimator::{Assessment, Estimator, EstimatorState, Restart};
pub use filter::{
    CableRobotObserver, FullDaeObserver, ObserverSettings, ObserverState, SensorInnovation,
    SensorPrediction, FORCE_SENSORS, SENSOR_COUNT, STATE_DIM, TANGENT_DIM,
};
pub use readings::{hanging_state, implausibility};
