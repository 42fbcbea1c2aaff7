//! Error type shared by all Riccati solvers.

use short_float::Short;
use std::fmt;

/// Why a Riccati solver refused to return a gain.
///
/// The solvers never return a gain they could not verify; every failed check
/// maps to one of these variants, and `Display` says what is wrong with the
/// problem (or with the numerics) in words.
#[derive(Debug, Clone, PartialEq)]
pub enum RiccatiError {
    /// A matrix has the wrong shape.
    DimensionMismatch {
        /// Which matrix.
        what: &'static str,
        /// Expected `(rows, cols)`.
        expected: (usize, usize),
        /// Actual `(rows, cols)`.
        found: (usize, usize),
    },
    /// A dimension is zero where at least one is needed (e.g. no states or no inputs).
    EmptyProblem {
        /// Which dimension.
        what: &'static str,
    },
    /// A matrix contains NaN or an infinity.
    NonFinite {
        /// Which matrix.
        what: &'static str,
    },
    /// A matrix that must be symmetric is not (relative asymmetry
    /// `||M - M^T||_F / ||M||_F`).
    NotSymmetric {
        /// Which matrix.
        what: &'static str,
        /// Relative asymmetry.
        asymmetry: f64,
    },
    /// `R` is not symmetric positive definite.
    RNotPositiveDefinite {
        /// Smallest eigenvalue of the symmetric part of `R`.
        min_eigenvalue: f64,
    },
    /// `Q - S R^{-1} S^T` is not symmetric positive semidefinite.
    QNotPositiveSemidefinite {
        /// Smallest eigenvalue of `Q - S R^{-1} S^T`.
        min_eigenvalue: f64,
    },
    /// A matrix that has to be inverted is (numerically) singular.
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// The Hamiltonian matrix has eigenvalues on, or numerically near, the
    /// imaginary axis: there is no stabilising solution.
    HamiltonianImaginaryAxis {
        /// Smallest `|Re(lambda)|` over the Hamiltonian's eigenvalues, relative to `||H||_F`.
        min_abs_real_rel: f64,
    },
    /// No stabilising solution was found: the stable invariant subspace of
    /// the Hamiltonian is not a graph subspace `[I; P]`, or the computed
    /// closed loop is not asymptotically stable.
    NoStabilisingSolution {
        /// What was observed.
        detail: String,
    },
    /// The computed solution is not positive semidefinite.
    SolutionNotPositiveSemidefinite {
        /// Smallest eigenvalue of `P`, relative to `||P||_F`.
        min_eigenvalue_rel: f64,
    },
    /// The matrix sign iteration did not converge.
    SignNotConverged {
        /// Iterations performed.
        iterations: usize,
        /// Last relative change `||Z_{k+1} - Z_k||_1 / ||Z_{k+1}||_1`.
        last_change: f64,
    },
    /// The final relative residual is too large to trust the result.
    ResidualTooLarge {
        /// Relative residual reached.
        residual_rel: f64,
        /// Accepted bound.
        bound: f64,
    },
    /// An eigenvalue computation (real Schur form) did not converge.
    EigenvalueFailure {
        /// Which matrix.
        what: &'static str,
    },
    /// The Lyapunov equation has no unique solution (`lambda_i + lambda_j = 0`
    /// for eigenvalues of `A`), or its sign iteration needs a stable `A`.
    LyapunovSingular,
    /// The pencil `s E - A` is singular (`det(s E - A)` vanishes identically).
    SingularPencil,
    /// The descriptor system has impulsive modes excited by the input: the
    /// algebraic part depends on derivatives of `u`.
    ImpulsiveInput {
        /// `||E_inf A_inf^{-1} B_inf|| / (||E|| ||A_inf^{-1}|| ||B||)` (zero when impulse free).
        relative_size: f64,
    },
    /// An argument is out of its admissible range.
    InvalidArgument {
        /// What is wrong.
        detail: String,
    },
}

impl fmt::Display for RiccatiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use RiccatiError::*;
        match self {
            DimensionMismatch {
                what,
                expected,
                found,
            } => write!(
                f,
                "dimension mismatch: {what} must be {}x{}, got {}x{}",
                expected.0, expected.1, found.0, found.1
            ),
            EmptyProblem { what } => write!(f, "empty problem: {what} must be at least 1"),
            NonFinite { what } => write!(f, "{what} contains NaN or infinite entries"),
            NotSymmetric { what, asymmetry } => write!(
                f,
                "{what} is not symmetric (relative asymmetry {})",
            Short(*asymmetry)),
            RNotPositiveDefinite { min_eigenvalue } => write!(
                f,
                "R is not symmetric positive definite (smallest eigenvalue {})",
            Short(*min_eigenvalue)),
            QNotPositiveSemidefinite { min_eigenvalue } => write!(
                f,
                "Q - S R^-1 S^T is not positive semidefinite (smallest eigenvalue {})",
            Short(*min_eigenvalue)),
            Singular { what } => write!(f, "{what} is numerically singular"),
            HamiltonianImaginaryAxis { min_abs_real_rel } => write!(
                f,
                "the Hamiltonian matrix has eigenvalues on or near the imaginary axis \
                 (min |Re| / ||H|| = {}): no stabilising solution; \
                 (A, B) is not stabilisable or (A, Q) is not detectable \
                 (an uncontrollable or unobservable mode lies on the imaginary axis)",
            Short(*min_abs_real_rel)),
            NoStabilisingSolution { detail } => write!(
                f,
                "no stabilising solution: (A, B) not stabilisable or (A, Q) not detectable ({detail})"
            ),
            SolutionNotPositiveSemidefinite { min_eigenvalue_rel } => write!(
                f,
                "computed Riccati solution is not positive semidefinite \
                 (smallest eigenvalue / ||P|| = {})",
            Short(*min_eigenvalue_rel)),
            SignNotConverged {
                iterations,
                last_change,
            } => write!(
                f,
                "matrix sign iteration did not converge in {iterations} iterations \
                 (last relative change {})",
            Short(*last_change)),
            ResidualTooLarge {
                residual_rel,
                bound,
            } => write!(
                f,
                "Riccati residual too large: relative residual {} exceeds {}",
            Short(*residual_rel), Short(*bound)),
            EigenvalueFailure { what } => {
                write!(f, "eigenvalue computation for {what} did not converge")
            }
            LyapunovSingular => write!(
                f,
                "Lyapunov equation A^T X + X A + Q = 0 has no unique solution \
                 (A has eigenvalues with lambda_i + lambda_j = 0, or is not stable)"
            ),
            SingularPencil => write!(
                f,
                "the pencil s E - A is singular (det(s E - A) = 0 for all s): the descriptor \
                 system is not regular"
            ),
            ImpulsiveInput { relative_size } => write!(
                f,
                "the descriptor system's algebraic part depends on derivatives of u \
                 (impulsive modes excited by the input, relative size {}); \
                 this LQR needs an impulse-free input-to-state map",
            Short(*relative_size)),
            InvalidArgument { detail } => write!(f, "invalid argument: {detail}"),
        }
    }
}

impl std::error::Error for RiccatiError {}
