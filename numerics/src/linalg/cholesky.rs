//! Cholesky factorisation `M = L L^T` of a symmetric positive definite
//! matrix, size-generic (stack storage for `Const` sizes).
//!
//! Right-looking column algorithm (Golub and Van Loan, "Matrix
//! Computations", 4th ed., Alg. 4.2.2): column `j` of `L` is the scaled
//! column `j` of the updated trailing matrix. Only the lower triangle of `M`
//! is read.

use nalgebra::allocator::Allocator;
use nalgebra::storage::{Storage, StorageMut};
use nalgebra::{DefaultAllocator, Dim, Matrix, OMatrix, RealField, SMatrix};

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
        if !factor_in_place(l.as_mut_slice(), n, 0) {
            return None;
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
        let l = self.l.as_slice();
        for c in 0..b.ncols() {
            for j in 0..n {
                let x = b[(j, c)] / l[j * n + j];
                b[(j, c)] = x;
                for (i, &lij) in l[j * n + j + 1..(j + 1) * n].iter().enumerate() {
                    b[(j + 1 + i, c)] -= lij * x;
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
        let l = self.l.as_slice();
        for c in 0..b.ncols() {
            for j in (0..n).rev() {
                let mut x = b[(j, c)];
                for (i, &lij) in l[j * n + j + 1..(j + 1) * n].iter().enumerate() {
                    x -= lij * b[(j + 1 + i, c)];
                }
                b[(j, c)] = x / l[j * n + j];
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

/// Factorise in place the trailing block (rows and columns `from..`) of the
/// `n x n` column-major matrix `a`, reading and writing its lower triangle
/// only (the algorithm of [`CholeskyFactor::new`]); `false` if a pivot is
/// not positive or not finite. Lets a caller factorise a block of a larger
/// matrix without copying it out.
#[inline]
pub fn factor_in_place<T: RealField + Copy>(a: &mut [T], n: usize, from: usize) -> bool {
    assert_eq!(a.len(), n * n, "Cholesky: wrong storage size");
    for j in from..n {
        let (head, tail) = a.split_at_mut((j + 1) * n);
        let col = &mut head[j * n + j..];
        let d = col[0];
        // `!(d > 0)` also refuses NaN.
        if !(d > T::zero() && d.is_finite()) {
            return false;
        }
        let ljj = d.sqrt();
        col[0] = ljj;
        for v in col[1..].iter_mut() {
            *v /= ljj;
        }
        let col = &col[1..];
        for (kk, &lkj) in col.iter().enumerate() {
            // Column k = j + 1 + kk, rows k..n.
            let target = &mut tail[kk * n + j + 1 + kk..(kk + 1) * n];
            for (t, &lij) in target.iter_mut().zip(&col[kk..]) {
                *t -= lij * lkj;
            }
        }
    }
    true
}

/// Overwrite the rows `from..` of the column `b` with `M^{-1} b` for the
/// trailing block of `M` factorised by [`factor_in_place`] in `l`
/// (`n x n`, column-major).
#[inline]
pub fn solve_in_place<T: RealField + Copy>(l: &[T], n: usize, from: usize, b: &mut [T]) {
    assert!(
        l.len() == n * n && b.len() == n,
        "Cholesky solve: wrong sizes"
    );
    for j in from..n {
        let x = b[j] / l[j * n + j];
        b[j] = x;
        for (bi, &lij) in b[j + 1..].iter_mut().zip(&l[j * n + j + 1..(j + 1) * n]) {
            *bi -= lij * x;
        }
    }
    for j in (from..n).rev() {
        let mut x = b[j];
        for (&bi, &lij) in b[j + 1..].iter().zip(&l[j * n + j + 1..(j + 1) * n]) {
            x -= lij * bi;
        }
        b[j] = x / l[j * n + j];
    }
}

/// [`factor_in_place`] on stack storage of a size known at compile time
/// (the same operations in the same order, bit for bit), where the loops
/// unroll: in the UKF step the slice version costs 5 % more instructions.
#[inline]
pub fn factor_fixed<T: RealField + Copy, const N: usize>(
    a: &mut SMatrix<T, N, N>,
    from: usize,
) -> bool {
    for j in from..N {
        let d = a[(j, j)];
        // `!(d > 0)` also refuses NaN.
        if !(d > T::zero() && d.is_finite()) {
            return false;
        }
        let ljj = d.sqrt();
        a[(j, j)] = ljj;
        for i in j + 1..N {
            a[(i, j)] /= ljj;
        }
        for k in j + 1..N {
            let lkj = a[(k, j)];
            for i in k..N {
                let lij = a[(i, j)];
                a[(i, k)] -= lij * lkj;
            }
        }
    }
    true
}

/// [`solve_in_place`] on stack storage, column by column: the rows
/// `from..` of each column of `b` become `M^{-1} b` for the trailing block
/// of `M` factorised by [`factor_fixed`] in `l`.
#[inline]
pub fn solve_fixed<T: RealField + Copy, const N: usize, const C: usize>(
    l: &SMatrix<T, N, N>,
    from: usize,
    b: &mut SMatrix<T, N, C>,
) {
    for c in 0..C {
        for j in from..N {
            let v = b[(j, c)] / l[(j, j)];
            b[(j, c)] = v;
            for i in j + 1..N {
                b[(i, c)] -= l[(i, j)] * v;
            }
        }
        for j in (from..N).rev() {
            let mut v = b[(j, c)];
            for i in j + 1..N {
                v -= l[(i, j)] * b[(i, c)];
            }
            b[(j, c)] = v / l[(j, j)];
        }
    }
}
