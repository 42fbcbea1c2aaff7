//! Dimension and allocator bounds shared by the size-generic kernels.
//!
//! Every kernel is written once, generic over nalgebra's dimension types:
//! `Const<K>` gives stack matrices (`SMatrix`, no heap allocation) and `Dyn`
//! gives heap matrices (`DMatrix`) of any size. Each kernel needs a handful
//! of `DefaultAllocator: Allocator<..>` bounds; they are bundled here into
//! traits with a blanket implementation for `DefaultAllocator`, so a caller
//! states one bound per role instead of the whole list.
//!
//! The dimension traits are supertrait bundles on the dimension itself, so
//! that `D: SquareDim` also brings `D: DimSub<U1>` (nalgebra's Hessenberg and
//! Schur forms need it) and `DimMinimum<D, D> = D` (its LU needs it) into
//! scope. Rust does not carry where-clauses of a trait over to its users,
//! only supertraits and bounds on associated types, hence two kinds of
//! traits: one on the dimension and one on `DefaultAllocator`.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, DimDiff, DimMin, DimSub, U1};

/// A dimension of square matrices the kernels factorise (LU, Cholesky,
/// Schur, symmetric eigenvalues): `Const<K>` for `K <= 127` or `Dyn`.
pub trait SquareDim: Dim + DimSub<U1> + DimMin<Self, Output = Self> {}

impl<D: Dim + DimSub<U1> + DimMin<D, Output = D>> SquareDim for D {}

/// Allocator bounds for `D x D` factorisations: the matrix, a vector, and
/// the Hessenberg workspace (`D x (D - 1)`, `D - 1`) of the Schur form.
pub trait SquareAllocator<D: SquareDim>:
    Allocator<D, D> + Allocator<D> + Allocator<D, DimDiff<D, U1>> + Allocator<DimDiff<D, U1>>
{
}

impl<D: SquareDim> SquareAllocator<D> for DefaultAllocator where
    DefaultAllocator:
        Allocator<D, D> + Allocator<D> + Allocator<D, DimDiff<D, U1>> + Allocator<DimDiff<D, U1>>
{
}

/// Allocator bounds for the QR of a tall `R x C` matrix: the matrix, its
/// `C` reflector signs, the triangular factor `C x C` and the full
/// orthogonal factor `R x R`.
pub trait QrAllocator<R: Dim, C: Dim>:
    Allocator<R, C> + Allocator<C> + Allocator<C, C> + Allocator<R, R> + Allocator<R>
{
}

impl<R: Dim, C: Dim> QrAllocator<R, C> for DefaultAllocator where
    DefaultAllocator:
        Allocator<R, C> + Allocator<C> + Allocator<C, C> + Allocator<R, R> + Allocator<R>
{
}
