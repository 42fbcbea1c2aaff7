//! Continuous Lyapunov equation `A^T X + X A + Q = 0`.
//!
//! * [`solve_lyapunov`] / [`lyapunov_from_schur`]: Bartels and Stewart
//!   (1972) on the real Schur form of `A`, `O(n^3)`, for every `A` with
//!   `lambda_i + lambda_j != 0`; the method of the Newton-Kleinman steps of
//!   the CARE solver, size-generic (no heap allocation for `SMatrix`);
//! * [`lyapunov_kronecker`]: the Kronecker form
//!   `(I ⊗ A^T + A^T ⊗ I) vec(X) = -vec(Q)` by LU, `O(n^6)`;
//! * [`lyapunov_sign`]: the scaled matrix sign iteration of Roberts
//!   (1971/1980), for Hurwitz `A` only.
//!
//! The last two are independent methods kept as cross-checks of the first
//! (and as the baseline of its benchmark); `DMatrix` only.

mod bartels_stewart;
mod kronecker;
mod sign_iteration;

pub(crate) use bartels_stewart::{check_separation, solve_in_schur_basis};
pub use bartels_stewart::{lyapunov_from_schur, solve_lyapunov};
pub use kronecker::lyapunov_kronecker;
pub use sign_iteration::lyapunov_sign;

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix};

use super::dense::{check_finite, check_shape};
use super::error::RiccatiError;

/// Shapes and finiteness of `(A, Q)`; returns `n`.
fn check_data<D: Dim>(a: &OMatrix<f64, D, D>, q: &OMatrix<f64, D, D>) -> Result<usize, RiccatiError>
where
    DefaultAllocator: Allocator<D, D>,
{
    let n = a.nrows();
    check_shape("A", a, n, n)?;
    check_shape("Q", q, n, n)?;
    check_finite("A", a)?;
    check_finite("Q", q)?;
    Ok(n)
}
