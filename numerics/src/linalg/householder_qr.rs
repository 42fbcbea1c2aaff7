//! Householder QR of a tall matrix, `M = Q [R1; 0]`, size-generic (stack
//! storage for `Const` sizes), with the full orthogonal `Q = [Q1 Q2]`.
//!
//! Column `j` is reduced by the reflection `s_j H_j`,
//! `H_j = I - 2 v_j v_j^T` with the unit axis `v_j` of Golub and Van Loan
//! ("Matrix Computations", 4th ed., Sec. 5.1.2; the sign of the shift
//! avoids cancellation), and `s_j = +-1` chosen so that the diagonal of
//! `R1` is non-negative: then `Q1` and `R1` are unique for a matrix of full
//! column rank, and `Q` is the one nalgebra's `QR` gives. The axes are kept
//! below the diagonal, so `Q^T b` and `Q b` cost `O(R C)` per column of `b`
//! and `Q` itself is formed only on request.
//!
//! For the constraint Jacobian (Maggi's formulation, paper Eq. 6) `M = C^T`
//! is `n_y x n_c`: `Q1` spans the constraint directions, `Q2` the tangent
//! space, and the solves with `R1` and `R1^T` give minimum-norm corrections
//! and reaction forces.

use nalgebra::allocator::Allocator;
use nalgebra::storage::{Storage, StorageMut};
use nalgebra::{DefaultAllocator, Dim, DimDiff, DimSub, Matrix, OMatrix, OVector, RealField, U1};

/// Compact Householder QR of a tall `R x C` matrix (`R >= C`), with entries
/// of type `T` (`f64`, or dual numbers for exact derivatives).
#[derive(Clone, Debug, PartialEq)]
pub struct HouseholderQr<R: Dim, C: Dim, T: RealField + Copy = f64>
where
    DefaultAllocator: Allocator<R, C> + Allocator<C>,
{
    /// Strict upper triangle: that of `R1`; on and below the diagonal of
    /// column `j`: the unit reflector axis `v_j` (zero for a zero column).
    factors: OMatrix<T, R, C>,
    /// Diagonal of `R1` (non-negative).
    r1_diagonal: OVector<T, C>,
    /// `s_j`, the sign applied with reflection `j`.
    signs: OVector<T, C>,
}

impl<R: Dim, C: Dim, T: RealField + Copy> HouseholderQr<R, C, T>
where
    DefaultAllocator: Allocator<R, C> + Allocator<C>,
{
    /// Factorise a tall matrix. Panics if it has more columns than rows.
    pub fn new(mut m: OMatrix<T, R, C>) -> Self {
        let (rows, cols) = m.shape_generic();
        let (nr, nc) = (rows.value(), cols.value());
        assert!(
            nr >= nc,
            "HouseholderQr needs rows >= columns, got {nr} x {nc}"
        );
        let mut r1_diagonal = OVector::<T, C>::zeros_generic(cols, U1);
        let mut signs = OVector::<T, C>::from_element_generic(cols, U1, T::one());
        let two = T::one() + T::one();
        for j in 0..nc {
            let norm = m.view_range(j.., j).norm();
            if norm == T::zero() {
                // Nothing to eliminate: identity (zero axis), zero pivot.
                continue;
            }
            let sigma = if m[(j, j)] >= T::zero() {
                T::one()
            } else {
                -T::one()
            };
            // H x = -sigma ||x|| e_1; with s = -sigma the pivot is ||x|| >= 0.
            m[(j, j)] += sigma * norm;
            let axis_norm = m.view_range(j.., j).norm();
            m.view_range_mut(j.., j).unscale_mut(axis_norm);
            r1_diagonal[j] = norm;
            signs[j] = -sigma;
            let (axis, mut rest) = m.columns_range_pair_mut(j, j + 1..);
            let axis = axis.rows_range(j..);
            for k in 0..rest.ncols() {
                let mut y = rest.view_range_mut(j.., k);
                let f = two * axis.dot(&y);
                y.axpy(-f, &axis, T::one());
                y.scale_mut(-sigma);
            }
        }
        Self {
            factors: m,
            r1_diagonal,
            signs,
        }
    }

    /// Number of rows of the factorised matrix.
    pub fn nrows(&self) -> usize {
        self.factors.nrows()
    }

    /// Number of columns of the factorised matrix.
    pub fn ncols(&self) -> usize {
        self.factors.ncols()
    }

    /// Diagonal of `R1` (non-negative; a zero means rank deficiency).
    pub fn r1_diagonal(&self) -> &OVector<T, C> {
        &self.r1_diagonal
    }

    /// `min_j r_jj / max_j r_jj`, a cheap rank indicator (0 for a zero matrix).
    pub fn diagonal_ratio(&self) -> T {
        let mut max = T::zero();
        let mut min = self.r1_diagonal.iter().copied().next().unwrap_or(T::zero());
        for &d in self.r1_diagonal.iter() {
            max = max.max(d);
            min = min.min(d);
        }
        if max > T::zero() {
            min / max
        } else {
            T::zero()
        }
    }

    /// Apply reflection `j` to the rows `j..` of every column of `b`.
    fn reflect<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        j: usize,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        let axis = self.factors.view_range(j.., j);
        let s = self.signs[j];
        let two = T::one() + T::one();
        for k in 0..b.ncols() {
            let mut y = b.view_range_mut(j.., k);
            let f = two * axis.dot(&y);
            y.axpy(-f, &axis, T::one());
            if s < T::zero() {
                y.neg_mut();
            }
        }
    }

    /// Overwrite `b` (`R` rows) with `Q^T b`.
    pub fn qt_mul_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        assert_eq!(b.nrows(), self.nrows(), "Q^T b: wrong number of rows");
        for j in 0..self.ncols() {
            self.reflect(j, b);
        }
    }

    /// Overwrite `b` (`R` rows) with `Q b`.
    pub fn q_mul_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) {
        assert_eq!(b.nrows(), self.nrows(), "Q b: wrong number of rows");
        for j in (0..self.ncols()).rev() {
            self.reflect(j, b);
        }
    }

    /// The triangular factor `R1` (`C x C`, upper triangular).
    pub fn r1(&self) -> OMatrix<T, C, C>
    where
        DefaultAllocator: Allocator<C, C>,
    {
        let cols = self.factors.shape_generic().1;
        OMatrix::<T, C, C>::from_fn_generic(cols, cols, |i, j| match i.cmp(&j) {
            std::cmp::Ordering::Less => self.factors[(i, j)],
            std::cmp::Ordering::Equal => self.r1_diagonal[i],
            std::cmp::Ordering::Greater => T::zero(),
        })
    }

    /// The full orthogonal factor `Q = [Q1 Q2]` (`R x R`).
    pub fn q(&self) -> OMatrix<T, R, R>
    where
        DefaultAllocator: Allocator<R, R>,
    {
        let rows = self.factors.shape_generic().0;
        let mut q = OMatrix::<T, R, R>::identity_generic(rows, rows);
        self.q_mul_mut(&mut q);
        q
    }

    /// `Q1` (`R x C`): orthonormal basis of the column space.
    pub fn q1(&self) -> OMatrix<T, R, C> {
        let (rows, cols) = self.factors.shape_generic();
        let mut q1 = OMatrix::<T, R, C>::identity_generic(rows, cols);
        self.q_mul_mut(&mut q1);
        q1
    }

    /// `Q2` (`R x (R - C)`): orthonormal basis of the orthogonal complement
    /// of the column space.
    pub fn q2(&self) -> OMatrix<T, R, DimDiff<R, C>>
    where
        R: DimSub<C>,
        DefaultAllocator: Allocator<R, DimDiff<R, C>>,
    {
        let (rows, cols) = self.factors.shape_generic();
        let rest = rows.sub(cols);
        let nc = cols.value();
        let mut q2 = OMatrix::<T, R, DimDiff<R, C>>::zeros_generic(rows, rest);
        for i in 0..rest.value() {
            q2[(nc + i, i)] = T::one();
        }
        self.q_mul_mut(&mut q2);
        q2
    }

    /// Overwrite `b` (`C` rows) with `R1^{-1} b`; `false` (and `b` left
    /// unchanged) if `R1` has a zero on its diagonal.
    pub fn solve_r1_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) -> bool {
        let n = self.ncols();
        assert_eq!(b.nrows(), n, "R1 solve: wrong number of rows");
        if self.r1_diagonal.iter().any(|&d| d == T::zero()) {
            return false;
        }
        for c in 0..b.ncols() {
            for j in (0..n).rev() {
                let mut x = b[(j, c)];
                for k in j + 1..n {
                    x -= self.factors[(j, k)] * b[(k, c)];
                }
                b[(j, c)] = x / self.r1_diagonal[j];
            }
        }
        true
    }

    /// Overwrite `b` (`C` rows) with `R1^{-T} b`; `false` (and `b` left
    /// unchanged) if `R1` has a zero on its diagonal.
    pub fn solve_r1_transpose_mut<R2: Dim, C2: Dim, S2: StorageMut<T, R2, C2>>(
        &self,
        b: &mut Matrix<T, R2, C2, S2>,
    ) -> bool {
        let n = self.ncols();
        assert_eq!(b.nrows(), n, "R1^T solve: wrong number of rows");
        if self.r1_diagonal.iter().any(|&d| d == T::zero()) {
            return false;
        }
        for c in 0..b.ncols() {
            for j in 0..n {
                let mut x = b[(j, c)];
                for k in 0..j {
                    x -= self.factors[(k, j)] * b[(k, c)];
                }
                b[(j, c)] = x / self.r1_diagonal[j];
            }
        }
        true
    }

    /// Least-squares solution of `M X = B` (`B` with `R` rows): the first
    /// `C` rows of `Q^T B`, solved with `R1`. `None` if `M` is numerically
    /// rank deficient, `min r_jj <= rank_tol * max r_jj`.
    pub fn solve_least_squares<C2: Dim, S2: Storage<T, R, C2>>(
        &self,
        b: &Matrix<T, R, C2, S2>,
        rank_tol: T,
    ) -> Option<OMatrix<T, C, C2>>
    where
        DefaultAllocator: Allocator<R, C2> + Allocator<C, C2>,
    {
        let ratio = self.diagonal_ratio();
        if !(ratio > rank_tol) {
            return None;
        }
        let mut qtb = b.clone_owned();
        self.qt_mul_mut(&mut qtb);
        let cols = self.factors.shape_generic().1;
        let k = qtb.shape_generic().1;
        let mut x = qtb.generic_view((0, 0), (cols, k)).into_owned();
        self.solve_r1_mut(&mut x).then_some(x)
    }
}
