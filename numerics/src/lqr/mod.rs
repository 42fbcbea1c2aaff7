//! LQR designs for multibody systems in DAE form (paper "Feedback
//! Control", Eqs. 11-12 and 30), all returning a gain on the redundant state
//! `x = [y, y']` for the law `u = u_d - K (x - x_d)`:
//!
//! * [`maggi_lti`] ([`tangent`]): linearise Eq. 9 at a reference point,
//!   restrict it to the tangent coordinates `xi = T^T x`
//!   (`T = blockdiag(J, J)`, `J = Q_2`), solve the algebraic Riccati
//!   equation with the weights `T^T Q T`, map back `K = K_t T^T`;
//! * [`OnlineDesign`] ([`online`]): the same at every sample along a moving
//!   reference, with the tangent basis kept continuous and Newton-Kleinman
//!   warm-started from the previous sample's solution (the paper's
//!   real-time scheme);
//! * [`maggi_ltv`] ([`ltv`]): the same along a trajectory with the
//!   differential Riccati equation solved backwards, on a tangent basis kept
//!   continuous along the trajectory (`linearise::align_basis`); the basis'
//!   rate enters the tangent dynamics as `T'^T T`;
//! * [`descriptor_lti`] ([`descriptor`]): Bender and Laub (1987) on the
//!   linearised DAE of Eq. 5, `E x' = A x + B u` with `x = [y, y', lambda]`;
//!   [`pencil`]: the same on stack matrices of the pencil's size (no
//!   allocation), as the controller makes it.
//!
//! Sizes ([`sizes`]): the model's `NY`, `NC`, `NU`; `N = NY - NC`,
//! `NX = 2 NY`, `NT = 2 N`, `NW = NX + NU`, always in this order, declared
//! once per model with [`model_sizes!`](crate::model_sizes), which also
//! gives the model the Riccati solvers of its tangent size on stack
//! matrices.

pub mod descriptor;
pub mod ltv;
pub mod online;
pub mod pencil;
pub mod sizes;
pub mod tangent;

pub use descriptor::descriptor_lti;
pub use ltv::{maggi_ltv, GainTable, LtvSweep};
pub use online::OnlineDesign;
pub use sizes::{CareOut, ModelSizes, PencilLqr, TangentRiccati};
pub use tangent::maggi_lti;

use crate::riccati::RiccatiError;

/// Why a design failed.
#[derive(Clone, Debug, PartialEq)]
pub enum LqrError {
    /// The Riccati solver refused the problem.
    Riccati(RiccatiError),
    /// A trajectory with fewer than two points.
    ShortTrajectory,
}

impl std::fmt::Display for LqrError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LqrError::Riccati(e) => write!(f, "{e}"),
            LqrError::ShortTrajectory => write!(f, "the trajectory needs at least two points"),
        }
    }
}

impl std::error::Error for LqrError {}

impl From<RiccatiError> for LqrError {
    fn from(e: RiccatiError) -> Self {
        LqrError::Riccati(e)
    }
}
