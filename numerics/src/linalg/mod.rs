//! Size-generic dense kernels: one implementation each, for stack matrices
//! (`SMatrix`, nalgebra `Const` dimensions, no heap allocation) and heap
//! matrices (`DMatrix`, `Dyn`) alike.
//!
//! * [`CholeskyFactor`]: `M = L L^T`, with solves;
//! * [`HouseholderQr`]: `M = Q [R1; 0]` of a tall matrix with the full
//!   orthogonal `Q = [Q1 Q2]` and the solves with `R1`, `R1^T`;
//! * [`dims`]: the dimension and allocator bounds the kernels share.

pub mod cholesky;
pub mod dims;
pub mod householder_qr;

pub use cholesky::CholeskyFactor;
pub use dims::{QrAllocator, SquareAllocator, SquareDim};
pub use householder_qr::HouseholderQr;
