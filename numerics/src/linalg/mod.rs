//! Size-generic dense kernels: one implementation each, for stack matrices
//! (`SMatrix`, nalgebra `Const` dimensions, no heap allocation) and heap
//! matrices (`DMatrix`, `Dyn`) alike.
//!
//! * [`CholeskyFactor`]: `M = L L^T`, with solves;
//! * [`HouseholderQr`]: `M = Q [R1; 0]` of a tall matrix with the full
//!   orthogonal `Q = [Q1 Q2]` and the solves with `R1`, `R1^T`;
//! * [`RealSchur`]: `A = U T U^T`, nalgebra's real Schur form with the
//!   `1 x 1` / `2 x 2` block structure of `T` and the eigenvalues;
//! * [`PivotedQr`]: `M P = Q R` with column pivoting, rank-revealing,
//!   on stack matrices of any const size;
//! * [`invert_in_place`]: Gauss-Jordan inverse with `ln |det|`;
//! * [`dims`]: the dimension and allocator bounds the kernels share.

pub mod cholesky;
pub mod dims;
pub mod gauss_jordan;
pub mod householder_qr;
pub mod pivoted_qr;
pub mod real_schur;
mod schur_fixed;

pub use cholesky::CholeskyFactor;
pub use dims::{QrAllocator, SquareAllocator, SquareDim};
pub use gauss_jordan::invert_in_place;
pub use householder_qr::HouseholderQr;
pub use pivoted_qr::PivotedQr;
pub use real_schur::RealSchur;
