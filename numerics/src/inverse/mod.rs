//! The inverse model of an underactuated multibody system by servo
//! constraints (paper, "Feedforward Control", Eq. 10): the feedforward
//! `u_d` and the desired trajectories `y_d, y'_d, lambda_d` of the
//! two-degree-of-freedom law of Eq. 30, computed for any model behind
//! [`crate::model::OutputModel`].
//!
//! # The problem
//!
//! `M y'' = q(y, y') + C^T lambda + B u` (Eq. 1), `c(y) = 0` (Eq. 2),
//! `h(y) = z_d(t)` (Eq. 10), unknowns `y, lambda, u`. When the inputs act on
//! the outputs only through the constraints and the passive bodies
//! ("tangential realisation", as for cranes and this cable robot, where
//! `H M^{-1} B = 0`), the DAE has differentiation index 5 (Blajer and
//! Kołodziejczyk, "A geometric approach to solving problems of control
//! constraints: theory and a DAE framework", Multibody Syst. Dyn. 11, 2004;
//! Otto and Seifried 2018): `u` follows from the fourth derivative of
//! `z_d`. The full cable robot and the synchronous-cables variant have no
//! internal dynamics: `s, lambda` follow algebraically from the platform's
//! pose and acceleration. The fixed-trolley variant (outputs `z_p, delta_p`)
//! has one: the platform can swing sideways at fixed height and tilt, an
//! undamped oscillation that a move excites.
//!
//! # Method: index reduction by projection, then BDF with Newton
//!
//! Applied directly to the index-5 system, BDF differentiates the reference
//! four times numerically; the Newton matrix then grows like `h^-4` and
//! round-off in `y_n` is amplified by `h^-4` into `u_d` (chattering). The
//! literature therefore reduces the index first, by projection onto the
//! constraint manifold (Blajer and Kołodziejczyk 2004, 2011) or by the
//! minimal extension (Altmann, Betsch and Yang, "Index reduction by minimal
//! extension for the inverse dynamics simulation of cranes", Multibody Syst.
//! Dyn. 36, 2016), and then integrates with an implicit scheme. Here
//! ([`residual`]):
//!
//! - positions `y_n` satisfy `c(y_n) = 0` and `h(y_n) = z_d(t_n)` exactly;
//! - the velocity is the BDF difference of the positions, projected onto
//!   the velocity level of both constraints, `C y' = 0`, `H y' = z_d'`;
//! - the acceleration is the BDF difference of the velocities, projected
//!   onto the acceleration level, `C y'' + Cdot y' = 0`,
//!   `H y'' + y'^T h_yy y' = z_d''`;
//! - Eq. 1 holds with these, and determines `lambda_n, u_n` and the
//!   remaining tangential position component.
//!
//! This is Gear-Gupta-Leimkuhler stabilisation on both levels with the
//! multipliers eliminated, i.e. the minimal extension in a projected form:
//! only the tangent space of `{c = 0, h = z_d}` (of dimension `n - m`, here
//! 1: the trolley with the cables paying out) is left to the difference
//! formula; the normal components use the exact derivatives of the
//! reference. The derivatives of `z_d` are used up to order 2, so `u_d`
//! needs only two numerical differentiations (of the one tangential
//! coordinate), and the Newton matrix, once its rows and columns are
//! equilibrated, stays well conditioned. The scheme is also valid for
//! models with stable or marginally stable internal dynamics: the
//! tangential part is then a genuine ODE, integrated by BDF (zero-stable up
//! to order 6; order 4 at 2.5 ms damps the fixed trolley's 4.5 s swing by
//! far less than 0.1 % per period). Unstable internal dynamics (non-minimum
//! phase outputs) would need a boundary-value formulation instead.
//!
//! Defaults ([`InverseSettings`]): BDF order 4, four internal steps per
//! 10 ms grid step. At the ends of a move the fifth derivative of the law
//! jumps; the backward formula smears that over `order` internal steps, and
//! with the finer step this stays below 1e-5 m/s in `u_d` without the
//! alternating ringing a 10 ms BDF step shows.
//!
//! Newton uses exact Jacobians (dual numbers through the whole residual,
//! hyper-dual numbers for the output map's derivatives, [`output_jets`]),
//! kept over steps while the iteration contracts fast (simplified Newton).
//!
//! # Consistent start
//!
//! A high-index problem needs a consistent history. The degree-9 law of
//! [`crate::reference`] starts at rest with vanishing derivatives up to
//! order 4, so before it starts the exact solution is the static equilibrium
//! ([`crate::equilibrium::static_equilibrium`]): the BDF history is that
//! equilibrium with zero velocities, exactly consistent, and constant-order
//! BDF applies from the first step.
//!
//! # Result
//!
//! [`InverseTable`]: `y_d, y'_d, y''_d, lambda_d, u_d` on the controller's
//! grid (10 ms by default, with internal substeps). On the grid
//! `c(y_d) = 0`, `h(y_d) = z_d`, `C y'_d = 0`, `H y'_d = z_d'` hold to the
//! Newton tolerance.

pub mod bdf;
pub mod marcher;
pub(crate) mod newton;
pub mod output_jets;
pub mod residual;
pub mod solver;
pub mod table;

pub use marcher::InverseMarcher;
pub use solver::{
    solve_inverse, solve_inverse_with_stats, InverseError, InverseSettings, InverseStats,
};
pub use table::{InverseSample, InverseTable};
