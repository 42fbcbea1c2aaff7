//! Declarations the two cable-robot FMUs share, so that a model parameter
//! has the same name, unit, default and check in the plant and in the
//! controller's internal model (a model error is one changed parameter).

// `!(x >= y)` refuses NaN along with a value out of range.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod blocks;
pub mod units;

pub use blocks::{ModelParameterBlock, SigmaBlock, StartPoseBlock};
pub use units::{model_info, units};
