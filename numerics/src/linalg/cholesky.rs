//! Cholesky factorisation `M = L L^T` of a symmetric positive definite
//! matrix, size-generic (stack storage for `Const` sizes).
//!
//! Right-looking column algorithm (Golub and Van Loan, "Matrix
//! Computations", 4th ed., Alg. 4.2.2): column `j` of `L` is the scaled
//! column `j` of the updated trailing matrix. Only the lower triangle of `M`
//! is read.

use nalgebra::allocator::Allocator;
use nalgebra::storage::{Storage, StorageMut};
use nalgebra::{DefaultAllocator, Dim, Matrix, OMatrix, RealField};

/// The lower triangular factor `L` of `M = L L^T` (strict upper triangle
/// zero), with entries of type `T` (`f64`, or dual numbers).
#[derive(Clone, Debug, PartialEq)]
pub struct CholeskyFactor<D: Dim, T: RealField + Copy = f64>
where
    DefaultAllocator: Allocator<D, D>,
{
    l: OMatrix<T, D, D>,
}

impl<D: Dim, T: RealField + Copy> CholeskyFactor<D, T>
where
    DefaultAllocator: Allocator<D, D>,
{
    /// Factorise the symmetric matrix whose lower triangle is that of `m`.
    ///
    /// `None` if a pivot is not positive (`m` not positive definite to
    /// working precision) or an entry is not finite.
    pub fn new<S: Storage<T, D, D>>(m: &Matrix<T, D, D, S>) -> Option<Self> {
        let n = m.nrows();
        assert_eq!(n, m.ncols(), "Cholesky of a non-square matrix");
        let (rows, cols) = m.shape_generic();
        let mut l = OMatrix::<T, D, D>::zeros_generic(rows, cols);
        for j in 0..n {
            for i in j..n {
                l[(i, j)] = m[(i, j)];
            }
        }
        for j in 0..n {
            let d = l[(j, j)];
            // `!(d > 0)` also refuses NaN.
            if !(d > T::zero() && d.is_finite()) {
                return None;
            }
            let ljj = d.sqrt();
            l[(j, j)] = ljj;
            for i in j + 1..n {
                l[(i, j)] /= ljj;
            }
            for k in j + 1..n {
                let lkj = l[(k, j)];
                for i in k..n {
                    let lij = l[(i, j)];
                    l[(i, k)] -= lij * lkj;
                }
            }
        }
        if l.iter().all(|v| v.is_finite()) {
            Some(Self { l })
        } else {
            None
        }
    }

    /// The lower triangular factor `L`.
    pub fn l(&self) -> &OMatrix<T, D, D> {
        &self.l
    }

    /// The lower triangular factor `L`, by value.
    pub fn unpack(self) -> OMatrix<T, D, D> {
        self.l
    }

    /// Overwrite `b` with `L^{-1} b`.
    pub fn solve_lower_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        let n = self.l.nrows();
        assert_eq!(b.nrows(), n, "Cholesky solve: wrong number of rows");
        for c in 0..b.ncols() {
            for j in 0..n {
                let x = b[(j, c)] / self.l[(j, j)];
                b[(j, c)] = x;
                for i in j + 1..n {
                    b[(i, c)] -= self.l[(i, j)] * x;
                }
            }
        }
    }

    /// Overwrite `b` with `L^{-T} b`.
    pub fn solve_upper_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        let n = self.l.nrows();
        assert_eq!(b.nrows(), n, "Cholesky solve: wrong number of rows");
        for c in 0..b.ncols() {
            for j in (0..n).rev() {
                let mut x = b[(j, c)];
                for i in j + 1..n {
                    x -= self.l[(i, j)] * b[(i, c)];
                }
                b[(j, c)] = x / self.l[(j, j)];
            }
        }
    }

    /// Overwrite `b` with `M^{-1} b = L^{-T} L^{-1} b`.
    pub fn solve_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        self.solve_lower_mut(b);
        self.solve_upper_mut(b);
    }

    /// `M^{-1} b`.
    pub fn solve<C2: Dim, S2: Storage<T, D, C2>>(
        &self,
        b: &Matrix<T, D, C2, S2>,
    ) -> OMatrix<T, D, C2>
    where
        DefaultAllocator: Allocator<D, C2>,
    {
        let mut x = b.clone_owned();
        self.solve_mut(&mut x);
        x
    }
}
