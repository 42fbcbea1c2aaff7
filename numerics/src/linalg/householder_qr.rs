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

/// `sum_i a_i b_i`, summed in order.
#[inline(always)]
fn dot<T: RealField + Copy>(a: &[T], b: &[T]) -> T {
    let mut s = T::zero();
    for (&x, &y) in a.iter().zip(b) {
        s += x * y;
    }
    s
}

/// `y <- s (y - 2 (v . y) v)`, the reflection `s H` with the unit axis `v`
/// applied to the rows of `y` it acts on.
#[inline(always)]
fn reflect_slice<T: RealField + Copy>(v: &[T], y: &mut [T], negate: bool) {
    let two = T::one() + T::one();
    let f = two * dot(v, y);
    if negate {
        for (yi, &vi) in y.iter_mut().zip(v) {
            *yi = -(*yi + -f * vi);
        }
    } else {
        for (yi, &vi) in y.iter_mut().zip(v) {
            *yi += -f * vi;
        }
    }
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
        // Column-major slices with plain index arithmetic: the sizes are
        // tiny (6 x 2 for the cable robot), where views with run-time
        // ranges cost more than the arithmetic.
        let a = m.as_mut_slice();
        for j in 0..nc {
            let (head, tail) = a.split_at_mut((j + 1) * nr);
            let axis = &mut head[j * nr + j..];
            let norm = dot(axis, axis).sqrt();
            if norm == T::zero() {
                // Nothing to eliminate: identity (zero axis), zero pivot.
                continue;
            }
            let negative = axis[0] < T::zero();
            let sigma = if negative { -T::one() } else { T::one() };
            // H x = -sigma ||x|| e_1; with s = -sigma the pivot is ||x|| >= 0.
            axis[0] += sigma * norm;
            let axis_norm = dot(axis, axis).sqrt();
            for v in axis.iter_mut() {
                *v /= axis_norm;
            }
            r1_diagonal[j] = norm;
            signs[j] = -sigma;
            for k in 0..nc - j - 1 {
                let y = &mut tail[k * nr + j..(k + 1) * nr];
                reflect_slice(axis, y, !negative);
            }
        }
        Self {
            factors: m,
            r1_diagonal,
            signs,
        }
    }

    /// The unit axis of reflection `j` (rows `j..`).
    #[inline(always)]
    fn axis(&self, j: usize) -> &[T] {
        let nr = self.factors.nrows();
        &self.factors.as_slice()[j * nr + j..(j + 1) * nr]
    }

    /// Overwrite the column `v` (all `R` rows, contiguous) with `Q^T v`.
    #[inline]
    pub fn qt_mul_slice(&self, v: &mut [T]) {
        assert_eq!(v.len(), self.nrows(), "Q^T v: wrong number of rows");
        for j in 0..self.ncols() {
            reflect_slice(self.axis(j), &mut v[j..], self.signs[j] < T::zero());
        }
    }

    /// Overwrite the column `v` (all `R` rows, contiguous) with `Q v`.
    #[inline]
    pub fn q_mul_slice(&self, v: &mut [T]) {
        assert_eq!(v.len(), self.nrows(), "Q v: wrong number of rows");
        for j in (0..self.ncols()).rev() {
            reflect_slice(self.axis(j), &mut v[j..], self.signs[j] < T::zero());
        }
    }

    /// `Q` applied to every column of an owned matrix with `R` rows.
    fn q_mul_columns<C2: Dim>(&self, b: &mut OMatrix<T, R, C2>)
    where
        DefaultAllocator: Allocator<R, C2>,
    {
        let nr = self.nrows();
        if nr == 0 {
            return;
        }
        for col in b.as_mut_slice().chunks_exact_mut(nr) {
            self.q_mul_slice(col);
        }
    }

    /// Overwrite the lower triangle of rows and columns `C..` of the
    /// symmetric `k` (`R x R`, only its lower triangle is read) with that
    /// of `Q^T K Q`, the trailing block `Q2^T K Q2`; the other entries are
    /// left in an unspecified state.
    ///
    /// Each reflection is applied from both sides at once as the symmetric
    /// rank-2 update `H K H = K - v w^T - w v^T`, `w = 2 (p - (v^T p) v)`,
    /// `p = K v` (the signs `s_j` cancel), on the rows and columns it acts
    /// on; what later reflections no longer touch is not updated.
    pub fn congruence_trailing_mut(&self, k: &mut OMatrix<T, R, R>)
    where
        DefaultAllocator: Allocator<R, R> + Allocator<R>,
    {
        let n = self.nrows();
        let rows = self.factors.shape_generic().0;
        let two = T::one() + T::one();
        let mut w = OVector::<T, R>::zeros_generic(rows, U1);
        let ks = k.as_mut_slice();
        for j in 0..self.ncols() {
            let v = self.axis(j);
            let m = n - j;
            let w = &mut w.as_mut_slice()[..m];
            // p = K v over the block j.., from the lower triangle.
            for (i, wi) in w.iter_mut().enumerate() {
                let mut s = T::zero();
                for (l, &vl) in v.iter().enumerate() {
                    let (r, c) = if i >= l { (i, l) } else { (l, i) };
                    s += ks[(j + c) * n + j + r] * vl;
                }
                *wi = s;
            }
            let kappa = dot(v, w);
            for (wi, &vi) in w.iter_mut().zip(v) {
                *wi = two * (*wi - kappa * vi);
            }
            // Rows and columns j + 1.. (lower triangle) are all later
            // reflections and the trailing block depend on.
            for c in 1..m {
                let (vc, wc) = (v[c], w[c]);
                let col = &mut ks[(j + c) * n + j..(j + c + 1) * n];
                for r in c..m {
                    col[r] -= v[r] * wc + w[r] * vc;
                }
            }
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
        let axis = self.axis(j);
        let negate = self.signs[j] < T::zero();
        let two = T::one() + T::one();
        for k in 0..b.ncols() {
            let mut f = T::zero();
            for (i, &v) in axis.iter().enumerate() {
                f += v * b[(j + i, k)];
            }
            let f = two * f;
            for (i, &v) in axis.iter().enumerate() {
                let y = b[(j + i, k)] + -f * v;
                b[(j + i, k)] = if negate { -y } else { y };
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
        self.q_mul_columns(&mut q);
        q
    }

    /// `Q1` (`R x C`): orthonormal basis of the column space.
    pub fn q1(&self) -> OMatrix<T, R, C> {
        let (rows, cols) = self.factors.shape_generic();
        let mut q1 = OMatrix::<T, R, C>::identity_generic(rows, cols);
        self.q_mul_columns(&mut q1);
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
        self.q_mul_columns(&mut q2);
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
