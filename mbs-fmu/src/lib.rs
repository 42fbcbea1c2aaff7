//! The bridge between the generic multibody numerics (`mbs-numerics`) and
//! the FMI layer (`fmi-export`), so that a multibody FMU is its model plus
//! a short variable table:
//!
//! - [`units`]: the SI units of mechanics with their display units, and the
//!   one rule that gives angles a degree display unit;
//! - [`fields`]: a block of FMU parameters declared from a model's
//!   [`mbs_numerics::params::Fields`] table (reals, arrays, integers,
//!   Booleans, enumerations), read back into the struct, and the names
//!   errors about its fields are told with;
//! - [`findings`]: lasting findings logged as quiet conditions, each kind
//!   in its category;
//! - [`outputs`]: outputs declared with where their values live in a
//!   model's report, written in one loop;
//! - [`plant`]: [`plant::MultibodyPlant`], a complete co-simulation model
//!   for any [`mbs_numerics::model::MultibodyModel`]: inputs, coordinates,
//!   velocities and reaction forces as variables, integrator settings,
//!   stepping through Maggi's formulation with projection, time
//!   bookkeeping, residual and energy outputs, cable-slack reporting, and
//!   the FMU state.

// `!(x >= y)` refuses NaN along with a value out of range.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod fields;
pub mod findings;
pub mod outputs;
pub mod plant;
pub mod units;

pub use fields::{enumeration_types, with_enumerations, FieldBlock};
pub use findings::{tell, Cause, Findings};
pub use outputs::Outputs;
pub use plant::{Coordinate, MultibodyPlant, Plant, PlantView, Quantity, Start};
pub use units::{model_info, quantity, si_units};
