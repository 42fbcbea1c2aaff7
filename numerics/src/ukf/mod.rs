//! Unscented Kalman filter (under construction).
