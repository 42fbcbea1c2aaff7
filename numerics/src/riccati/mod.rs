//! Riccati solvers (under construction).
