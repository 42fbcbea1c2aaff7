//! Real Schur form `A = U T U^T` (the implicit double-shift QR iteration:
//! on arrays for sizes up to 12, [`super::schur_fixed`], nalgebra's
//! otherwise) with the block structure of `T` made explicit.
//!
//! `T` is upper quasi-triangular: its diagonal blocks are `1 x 1` (real
//! eigenvalues) or `2 x 2` (a complex conjugate pair); both iterations set
//! the negligible subdiagonal entries to exact zeros, so a nonzero
//! `t[k+1, k]` marks the start of a `2 x 2` block.

use nalgebra::storage::Storage;
use nalgebra::{Complex, DefaultAllocator, Matrix, OMatrix, OVector, Schur, U1};

use super::dims::{SquareAllocator, SquareDim};
use super::schur_fixed;

/// `A = U T U^T` with `U` orthogonal and `T` upper quasi-triangular.
#[derive(Clone, Debug)]
pub struct RealSchur<D: SquareDim>
where
    DefaultAllocator: SquareAllocator<D>,
{
    u: OMatrix<f64, D, D>,
    t: OMatrix<f64, D, D>,
}

impl<D: SquareDim> RealSchur<D>
where
    DefaultAllocator: SquareAllocator<D>,
{
    /// Schur form of `a`; `None` if the QR iteration does not converge
    /// within `1000 max(n, 10)` sweeps or the result is not quasi-triangular.
    pub fn new<S: Storage<f64, D, D>>(a: &Matrix<f64, D, D, S>) -> Option<Self> {
        let n = a.nrows();
        let a = a.clone_owned();
        // Sizes up to 12 on arrays ([`super::schur_fixed`]); nalgebra's
        // iteration for the others, and should that one not converge.
        let (mut u, mut t) = (a.clone(), a.clone());
        let (u, t) =
            match schur_fixed::real_schur(n, a.as_slice(), u.as_mut_slice(), t.as_mut_slice()) {
                Some(true) => (u, t),
                _ => Schur::try_new(a, f64::EPSILON, 1000 * n.max(10))?.unpack(),
            };
        // Two consecutive nonzero subdiagonal entries: an unreduced 3 x 3 block.
        if (0..n.saturating_sub(2)).any(|k| t[(k + 1, k)] != 0.0 && t[(k + 2, k + 1)] != 0.0) {
            return None;
        }
        Some(Self { u, t })
    }

    /// The orthogonal factor `U`.
    pub fn u(&self) -> &OMatrix<f64, D, D> {
        &self.u
    }

    /// The quasi-triangular factor `T`.
    pub fn t(&self) -> &OMatrix<f64, D, D> {
        &self.t
    }

    /// Size (1 or 2) of the diagonal block of `T` that starts at row `k`.
    pub fn block_size(&self, k: usize) -> usize {
        if k + 1 < self.t.nrows() && self.t[(k + 1, k)] != 0.0 {
            2
        } else {
            1
        }
    }

    /// The diagonal blocks of `T` as `(first row, size)`, top to bottom.
    pub fn blocks(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let n = self.t.nrows();
        let mut k = 0;
        std::iter::from_fn(move || {
            (k < n).then(|| {
                let size = self.block_size(k);
                let block = (k, size);
                k += size;
                block
            })
        })
    }

    /// Eigenvalues of the block at `k` (the second is unused for a `1 x 1` block).
    fn block_eigenvalues(&self, k: usize, size: usize) -> [Complex<f64>; 2] {
        let t = &self.t;
        if size == 1 {
            return [Complex::new(t[(k, k)], 0.0); 2];
        }
        let (a, b, c, d) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
        let half_trace = 0.5 * (a + d);
        let p = 0.5 * (a - d);
        let disc = p * p + b * c;
        if disc < 0.0 {
            let im = (-disc).sqrt();
            [Complex::new(half_trace, im), Complex::new(half_trace, -im)]
        } else {
            let s = disc.sqrt();
            [
                Complex::new(half_trace + s, 0.0),
                Complex::new(half_trace - s, 0.0),
            ]
        }
    }

    /// The eigenvalues of `A`, in the order of the blocks of `T`.
    pub fn eigenvalues(&self) -> OVector<Complex<f64>, D> {
        let rows = self.t.shape_generic().0;
        let mut eigs =
            OVector::<Complex<f64>, D>::from_element_generic(rows, U1, Complex::new(0.0, 0.0));
        for (k, size) in self.blocks() {
            let e = self.block_eigenvalues(k, size);
            eigs[k] = e[0];
            if size == 2 {
                eigs[k + 1] = e[1];
            }
        }
        eigs
    }

    /// Largest real part of the eigenvalues (`-inf` for an empty matrix).
    pub fn max_real_eigenvalue(&self) -> f64 {
        self.blocks()
            .map(|(k, size)| {
                let e = self.block_eigenvalues(k, size);
                e[0].re.max(e[1].re)
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }
}
