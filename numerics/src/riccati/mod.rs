//! Riccati solvers for the LQR designs of Otto, Rückwald and Seifried,
//! "Control of Multibody Systems in DAE Form Applied to a Cable Robot":
//! the feedback law `u = -K x` (the paper's Eq. 11 writes `u = K (x - x_d)`,
//! i.e. its `K` is our `-K`) minimising the quadratic cost of Eq. 12.
//!
//! * [`care`](care::care): continuous algebraic Riccati equation for the LTI
//!   case (Maggi-projected ODE, Eq. 9, at a stationary reference point), by
//!   the scaled matrix sign function of the Hamiltonian plus Newton-Kleinman
//!   refinement, or by Newton-Kleinman alone from the solution at a nearby
//!   point ([`care_warm`]);
//! * [`lyapunov`]: `A^T X + X A + Q = 0` by Bartels-Stewart (the
//!   Newton-Kleinman steps);
//! * [`dre`]: backward differential Riccati equation for the LTV case
//!   (linearisation along `z_d(t)`), exact per step for piecewise-constant
//!   coefficients via the Hamiltonian exponential;
//! * [`generalized`]: CARE for descriptor systems with nonsingular `E`;
//! * [`descriptor`]: LQR for regular descriptor systems with singular `E`
//!   (the linearised DAE of Eq. 5), after Bender and Laub (1987), by
//!   restriction to the finite deflating subspace.
//!
//! All solvers check their inputs and their results and return a
//! [`RiccatiError`] rather than a gain that fails verification.
//!
//! The CARE, Lyapunov, sign-function and DRE solvers are written once,
//! generic over nalgebra's dimensions ([`dims`]): called with `DMatrix`
//! they work on the heap for any size, called with `SMatrix` (the cable
//! robot's 8 states and 3 inputs) they run without heap allocation. The
//! descriptor solvers, which decide ranks at run time, are `DMatrix` only.

pub mod care;
mod dense;
pub mod descriptor;
pub mod dims;
pub mod dre;
mod dre_fixed;
pub mod error;
pub mod generalized;
pub mod lyapunov;
pub mod sign;

pub use care::{
    care, care_residual, care_warm, care_with_options, CareOptions, CareSolution, CareStart,
};
pub use descriptor::{
    deflating_subspaces, descriptor_lqr, descriptor_lqr_with_options, finite_eigenvalues,
    DeflatingSubspaces, DescriptorLqr, DescriptorOptions, ReducedSystem,
};
pub use dims::{RiccatiAllocator, StateDim};
pub use dre::{dre_backward, dre_backward_grid, dre_step_back, DreOptions, DreSolution};
pub use error::RiccatiError;
pub use generalized::{gcare, gcare_residual, gcare_with_options, GcareSolution};
pub use lyapunov::{lyapunov_from_schur, lyapunov_kronecker, lyapunov_sign, solve_lyapunov};
pub use sign::{matrix_sign, SignOptions, SignResult};
