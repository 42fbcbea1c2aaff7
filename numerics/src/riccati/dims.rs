//! Dimension and allocator bounds of the size-generic Riccati solvers.
//!
//! A problem with `N` states and `M` inputs is solved for stack matrices
//! (`N = Const<8>`, `M = Const<3>`: `SMatrix`, no heap allocation) and heap
//! matrices (`N = M = Dyn`: `DMatrix`) by the same code. The callers of the
//! generic functions state three bounds,
//!
//! ```text
//! N: StateDim, M: SquareDim, DefaultAllocator: RiccatiAllocator<N, M>
//! ```
//!
//! which concrete types (`SMatrix`, `DMatrix`) satisfy without any writing.
//! (Why three and not one: Rust carries the supertraits of a trait over to
//! its users, but not its where-clauses; so the dimension facts, e.g.
//! `N: DimSub<U1>` for nalgebra's Schur form, are supertraits of traits on
//! the dimension, and the allocator facts supertraits of a trait on
//! `DefaultAllocator`.)
//!
//! Code that is itself generic over `const N: usize` with these bounds must
//! name its matrices `OMatrix<f64, Const<N>, Const<N>>` rather than
//! `SMatrix<f64, N, N>` (under the where-clauses the compiler does not
//! reduce the allocator's buffer to `SMatrix`'s `ArrayStorage`), and calls
//! on `DMatrix` from such code need the sizes spelled out, `care::<Dyn,
//! Dyn>(..)`, or inference follows the where-clauses to `Const<N>`.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, DimAdd, DimSum};

use crate::linalg::{SquareAllocator, SquareDim};

/// A state dimension `N`: square, and so is its double `2N`, the size of
/// the Hamiltonian `[A, -G; -Q, -A^T]`.
pub trait StateDim: SquareDim + DimAdd<Self, Output = <Self as StateDim>::Double> {
    /// `2N` (`Const<2K>` for `Const<K>`, `Dyn` for `Dyn`).
    type Double: SquareDim;
}

impl<D> StateDim for D
where
    D: SquareDim + DimAdd<D>,
    DimSum<D, D>: SquareDim,
{
    type Double = DimSum<D, D>;
}

/// Allocator bounds for the Riccati solvers with `N` states and `M`
/// inputs: square factorisations of sizes `N`, `M` and `2N`, the
/// rectangular `N x M`, `M x N` and the `2N x N` graph basis `[I; P]`.
pub trait RiccatiAllocator<N: StateDim, M: SquareDim>:
    SquareAllocator<N>
    + SquareAllocator<M>
    + SquareAllocator<N::Double>
    + Allocator<N, M>
    + Allocator<M, N>
    + Allocator<N::Double, N>
{
}

impl<N: StateDim, M: SquareDim> RiccatiAllocator<N, M> for DefaultAllocator where
    DefaultAllocator: SquareAllocator<N>
        + SquareAllocator<M>
        + SquareAllocator<N::Double>
        + Allocator<N, M>
        + Allocator<M, N>
        + Allocator<N::Double, N>
{
}
