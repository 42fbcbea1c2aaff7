//! The Newton matrix of an inverse-model step and its LU factorisation,
//! on the stack.
//!
//! The unknowns `w = [y, lambda, u]` number `NW = NY + NC + NU`, a size
//! stable Rust cannot name from the const parameters. Since `NC + NU <= NY`
//! (the servo and geometric constraints are independent rows of `[C; H]`),
//! `NW <= 2 NY`: the vectors live in `2 NY` and the matrices in `(2 NY)^2`
//! numbers of storage, used row-major with leading dimension `NW`; the
//! factorisation works on exactly `NW` rows and columns.

/// Storage for a vector of up to `2 NY` numbers.
pub(crate) type Vector<const NY: usize> = [[f64; NY]; 2];

/// Storage for a square matrix of order up to `2 NY`.
pub(crate) type Square<const NY: usize> = [[[f64; NY]; NY]; 4];

pub(crate) fn flat<const NY: usize>(v: &Vector<NY>) -> &[f64] {
    v.as_flattened()
}

pub(crate) fn flat_mut<const NY: usize>(v: &mut Vector<NY>) -> &mut [f64] {
    v.as_flattened_mut()
}

pub(crate) fn flat_square_mut<const NY: usize>(m: &mut Square<NY>) -> &mut [f64] {
    m.as_flattened_mut().as_flattened_mut()
}

fn flat_square<const NY: usize>(m: &Square<NY>) -> &[f64] {
    m.as_flattened().as_flattened()
}

/// The inverse of the Newton matrix `J`, from the LU factorisation with
/// partial pivoting of the row- and column-equilibrated `D_r J D_c`.
///
/// The rows of the residual have different units (m for the constraints,
/// N for Eq. 1) and the difference formula puts `1/h^2` into the dynamic
/// rows; equilibration brings every row and column to unit size before
/// the factorisation, so the corrections are accurate to machine precision.
/// The matrix is kept over many steps (simplified Newton), so its inverse
/// is formed once: a correction is then one matrix-vector product, without
/// the sequential dependencies of the triangular solves.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NewtonMatrix<const NY: usize, const NC: usize, const NU: usize> {
    /// `J^{-1} = D_c (D_r J D_c)^{-1} D_r`, row-major.
    inv: Square<NY>,
}

impl<const NY: usize, const NC: usize, const NU: usize> NewtonMatrix<NY, NC, NU> {
    /// Order of the matrix, the number of unknowns.
    pub(crate) const N: usize = NY + NC + NU;

    /// Equilibrate, factorise and invert the `N x N` matrix `j` (row-major,
    /// leading dimension `N`); `None` if it is singular or not finite.
    pub(crate) fn new(mut j: Square<NY>) -> Option<Self> {
        const {
            assert!(
                NC + NU <= NY,
                "more constraints and outputs than coordinates"
            )
        };
        let n = Self::N;
        let mut row: Vector<NY> = [[1.0; NY]; 2];
        let mut col: Vector<NY> = [[1.0; NY]; 2];
        let a = &mut flat_square_mut(&mut j)[..n * n];
        let (rs, cs) = (flat_mut(&mut row), flat_mut(&mut col));
        for i in 0..n {
            let s = a[i * n..(i + 1) * n]
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            if s > 0.0 {
                rs[i] = 1.0 / s;
                a[i * n..(i + 1) * n].iter_mut().for_each(|x| *x *= rs[i]);
            }
        }
        for k in 0..n {
            let s = (0..n).fold(0.0f64, |m, i| m.max(a[i * n + k].abs()));
            if s > 0.0 {
                cs[k] = 1.0 / s;
                (0..n).for_each(|i| a[i * n + k] *= cs[k]);
            }
        }
        let mut perm = [[0; NY]; 2];
        let p = perm.as_flattened_mut();
        for (i, pi) in p.iter_mut().enumerate() {
            *pi = i;
        }
        // Doolittle with the largest pivot of each column (Golub and Van
        // Loan, Alg. 3.4.1), rows swapped in place: P A = L U.
        for k in 0..n {
            let (piv, big) = (k..n)
                .map(|i| (i, a[i * n + k].abs()))
                .fold((k, -1.0), |best, c| if c.1 > best.1 { c } else { best });
            if !(big > 0.0 && big.is_finite()) {
                return None;
            }
            if piv != k {
                for c in 0..n {
                    a.swap(k * n + c, piv * n + c);
                }
                p.swap(k, piv);
            }
            let d = a[k * n + k];
            for i in k + 1..n {
                let l = a[i * n + k] / d;
                a[i * n + k] = l;
                if l != 0.0 {
                    for c in k + 1..n {
                        a[i * n + c] -= l * a[k * n + c];
                    }
                }
            }
        }
        // Column m of A^{-1} solves L U x = P e_m; row k of J^{-1} is then
        // c_k (A^{-1})_{k m} r_m.
        let mut inv: Square<NY> = [[[0.0; NY]; NY]; 4];
        let out = &mut flat_square_mut(&mut inv)[..n * n];
        let mut x: Vector<NY> = [[0.0; NY]; 2];
        let x = &mut flat_mut(&mut x)[..n];
        for m in 0..n {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = if p[i] == m { 1.0 } else { 0.0 };
            }
            for i in 1..n {
                let s: f64 = (0..i).map(|c| a[i * n + c] * x[c]).sum();
                x[i] -= s;
            }
            for i in (0..n).rev() {
                let s: f64 = (i + 1..n).map(|c| a[i * n + c] * x[c]).sum();
                x[i] = (x[i] - s) / a[i * n + i];
            }
            for k in 0..n {
                out[k * n + m] = cs[k] * x[k] * rs[m];
            }
        }
        if !out.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(Self { inv })
    }

    /// The correction `J^{-1} r`, into `x`.
    pub(crate) fn solve(&self, r: &Vector<NY>, x: &mut Vector<NY>) {
        let n = Self::N;
        let a = &flat_square(&self.inv)[..n * n];
        let r = &flat(r)[..n];
        for (xi, row) in flat_mut(x)[..n].iter_mut().zip(a.chunks_exact(n)) {
            *xi = row.iter().zip(r).map(|(a, b)| a * b).sum();
        }
    }
}
