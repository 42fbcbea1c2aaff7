//! CableRobotPlant: the planar cable robot of Otto, Rückwald and Seifried as
//! an FMI 2.0 co-simulation FMU. The physics lives in `mbs-numerics`, the
//! FMI machinery in `fmi-export`; this crate declares the variables
//! ([`variables`]) and maps them onto the model ([`plant`]).

// `!(x >= y)` refuses NaN along with a value out of range.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod plant;
pub mod variables;

fmi_export::export_fmu!(plant::Plant);
