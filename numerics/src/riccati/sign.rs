//! Matrix sign function by the scaled Newton iteration.
//!
//! `sign(Z)` for a matrix without eigenvalues on the imaginary axis is the
//! matrix function that maps every eigenvalue to `-1` (left half plane) or
//! `+1` (right half plane) while keeping the invariant subspaces. It is the
//! limit of Newton's iteration for `Z^2 = I`,
//!
//! ```text
//! Z_{k+1} = ( Z_k / c_k + c_k Z_k^{-1} ) / 2,   Z_0 = Z,
//! ```
//!
//! with the *determinant scaling* `c_k = |det Z_k|^{1/n}` (Byers 1987,
//! "Solving the algebraic Riccati equation with the matrix sign function",
//! Linear Algebra Appl. 85; Kenney and Laub 1991), which makes the initial
//! phase converge quickly when eigenvalues differ widely in magnitude. Once
//! the iteration is close to convergence the scaling is switched off to keep
//! the quadratic terminal convergence. `det` is taken from the LU factors in
//! logarithmic form so it neither overflows nor underflows.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, Dyn, OMatrix};

use super::dense::norm1;
use super::error::RiccatiError;
use crate::linalg::{invert_in_place, SquareAllocator, SquareDim};

/// Options of the sign iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignOptions {
    /// Maximum number of Newton steps.
    pub max_iterations: usize,
    /// Stop when `||Z_{k+1} - Z_k||_1 <= tol * ||Z_{k+1}||_1`.
    pub tolerance: f64,
}

impl Default for SignOptions {
    fn default() -> Self {
        SignOptions {
            max_iterations: 100,
            tolerance: 1e-13,
        }
    }
}

/// Result of [`matrix_sign`] (`DMatrix` by default, `SMatrix` for `Const` sizes).
#[derive(Debug, Clone)]
pub struct SignResult<D: Dim = Dyn>
where
    DefaultAllocator: Allocator<D, D>,
{
    /// The computed sign `sign(Z)`.
    pub sign: OMatrix<f64, D, D>,
    /// Newton steps performed.
    pub iterations: usize,
    /// Last relative change.
    pub last_change: f64,
}

/// Matrix sign function of a square matrix.
///
/// Errors: [`RiccatiError::Singular`] if an iterate is exactly singular (an
/// eigenvalue on, or numerically at, the imaginary axis), and
/// [`RiccatiError::SignNotConverged`] if the iteration does not settle.
pub fn matrix_sign<D: SquareDim>(
    z: &OMatrix<f64, D, D>,
    opts: &SignOptions,
) -> Result<SignResult<D>, RiccatiError>
where
    DefaultAllocator: SquareAllocator<D>,
{
    let n = z.nrows();
    if z.ncols() != n {
        return Err(RiccatiError::DimensionMismatch {
            what: "sign function argument",
            expected: (n, n),
            found: (z.nrows(), z.ncols()),
        });
    }
    let mut zk = z.clone();
    let mut last_change = f64::INFINITY;
    let mut scaling = true;
    let mut converged_once = false;
    for it in 1..=opts.max_iterations {
        let mut inv = zk.clone();
        let logdet = invert_in_place(&mut inv).ok_or(RiccatiError::Singular {
            what: "sign iterate",
        })?;
        let c = if scaling {
            (logdet / n as f64).exp()
        } else {
            1.0
        };
        let znew = (&zk / c + inv * c) * 0.5;
        let change = norm1(&(&znew - &zk)) / norm1(&znew).max(f64::MIN_POSITIVE);
        zk = znew;
        if !change.is_finite() {
            return Err(RiccatiError::SignNotConverged {
                iterations: it,
                last_change: change,
            });
        }
        if change < 1e-2 {
            scaling = false;
        }
        // Converged: small change, or stagnation at rounding level.
        let stagnated = change < 1e-8 && change >= last_change;
        if change <= opts.tolerance || stagnated {
            if converged_once || stagnated {
                return Ok(SignResult {
                    sign: zk,
                    iterations: it,
                    last_change: change,
                });
            }
            // one extra step to make the last correction count
            converged_once = true;
        }
        last_change = change;
    }
    Err(RiccatiError::SignNotConverged {
        iterations: opts.max_iterations,
        last_change,
    })
}
