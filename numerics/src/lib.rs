//! Numerics for multibody systems in DAE form, after Otto, Rückwald and
//! Seifried, "Control of Multibody Systems in DAE Form Applied to a Cable
//! Robot". Everything here works for any model behind
//! [`model::MultibodyModel`]; nothing in this crate knows about FMI or about
//! a particular machine.

// `!(x > 0.0)` is how this crate refuses NaN along with the wrong sign.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod dual;
pub mod equilibrium;
pub mod integrate;
pub mod inverse;
pub mod linalg;
pub mod linearise;
pub mod lqr;
pub mod maggi;
pub mod model;
pub mod params;
pub mod quantity;
pub mod reference;
pub mod riccati;
pub mod simulate;
pub mod ukf;
