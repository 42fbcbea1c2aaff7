//! Householder QR with column pivoting (Businger and Golub 1965) on stack
//! matrices of any const size: `M P = Q R` with the full orthogonal `Q`,
//! `|R_00| >= |R_11| >= ...` (up to round-off), so the diagonal of `R`
//! reveals the numerical rank and the first columns of `Q` are an
//! orthonormal basis of the range. Written with const generics and index
//! loops (no nalgebra decomposition, whose generic use needs typenum
//! bounds), so size-generic code such as the fixed-size descriptor LQR can
//! factorise without allocating.

use nalgebra::SMatrix;

/// `M P = Q R` of an `R x C` matrix (see module docs).
#[derive(Clone, Debug)]
pub struct PivotedQr<const R: usize, const C: usize> {
    /// The full orthogonal factor.
    pub q: SMatrix<f64, R, R>,
    /// The upper-triangular factor (zero below the diagonal).
    pub r: SMatrix<f64, R, C>,
    /// Column `j` of `M P` is column `perm[j]` of `M`.
    pub perm: [usize; C],
}

impl<const R: usize, const C: usize> PivotedQr<R, C> {
    /// Factorise `m`.
    pub fn new(m: &SMatrix<f64, R, C>) -> Self {
        Self::factor(m, true)
    }

    /// `|R_min| / |R_00|` of `m` (see [`PivotedQr::rcond_estimate`])
    /// without forming `Q`.
    pub fn rcond_estimate_of(m: &SMatrix<f64, R, C>) -> f64 {
        Self::factor(m, false).rcond_estimate()
    }

    /// The factors; `Q` stays the identity unless `with_q`.
    fn factor(m: &SMatrix<f64, R, C>, with_q: bool) -> Self {
        let mut a = *m;
        let mut q = SMatrix::<f64, R, R>::identity();
        let mut perm = [0; C];
        for (j, p) in perm.iter_mut().enumerate() {
            *p = j;
        }
        let mut v = [0.0; R];
        let mut w = [0.0; R];
        for k in 0..R.min(C) {
            // The column of largest remaining norm leads.
            let tail_norm2 = |a: &SMatrix<f64, R, C>, j: usize| {
                a.column(j).as_slice()[k..]
                    .iter()
                    .map(|x| x * x)
                    .sum::<f64>()
            };
            let (mut best, mut best_n) = (k, tail_norm2(&a, k));
            for j in k + 1..C {
                let n = tail_norm2(&a, j);
                if n > best_n {
                    (best, best_n) = (j, n);
                }
            }
            if best != k {
                a.swap_columns(k, best);
                perm.swap(k, best);
            }
            let norm = best_n.sqrt();
            if norm == 0.0 {
                break; // the rest is zero
            }
            let alpha = if a[(k, k)] > 0.0 { -norm } else { norm };
            v[k..].copy_from_slice(&a.column(k).as_slice()[k..]);
            v[k] -= alpha;
            let vv: f64 = v[k..].iter().map(|x| x * x).sum();
            if vv == 0.0 {
                continue;
            }
            let scale = 2.0 / vv;
            // H = I - scale v v^T on the rows k.. of the columns k.. of A.
            for j in k + 1..C {
                let mut view = a.column_mut(j);
                let col = &mut view.as_mut_slice()[k..];
                let s = col.iter().zip(&v[k..]).map(|(x, y)| x * y).sum::<f64>() * scale;
                col.iter_mut().zip(&v[k..]).for_each(|(x, y)| *x -= s * y);
            }
            if with_q {
                // Q <- Q H: w = Q v, then Q -= scale w v^T, column by column.
                w.fill(0.0);
                for (l, &vl) in v.iter().enumerate().skip(k) {
                    let col = q.column(l);
                    w.iter_mut().zip(col.iter()).for_each(|(x, c)| *x += c * vl);
                }
                for (l, &vl) in v.iter().enumerate().skip(k) {
                    let f = scale * vl;
                    let mut col = q.column_mut(l);
                    col.iter_mut().zip(&w).for_each(|(x, y)| *x -= f * y);
                }
            }
            a[(k, k)] = alpha;
            for i in k + 1..R {
                a[(i, k)] = 0.0;
            }
        }
        PivotedQr { q, r: a, perm }
    }

    /// Numerical rank: the leading diagonal entries of `R` above
    /// `tol * |R_00|`.
    pub fn rank(&self, tol: f64) -> usize {
        let lead = self.r[(0, 0)].abs();
        (0..R.min(C))
            .take_while(|&k| {
                let d = self.r[(k, k)].abs();
                d > 0.0 && d > tol * lead
            })
            .count()
    }

    /// `|R_min| / |R_00|`: a cheap estimate of the reciprocal condition
    /// number (0 for a zero matrix).
    pub fn rcond_estimate(&self) -> f64 {
        let k = R.min(C);
        let lead = self.r[(0, 0)].abs();
        if k == 0 || lead == 0.0 {
            return 0.0;
        }
        self.r[(k - 1, k - 1)].abs() / lead
    }

    /// The least-squares solution of `M x = b` for full column rank
    /// (`R >= C`; the solution of a square system): `None` when a diagonal
    /// entry of `R` is at most `tol * |R_00|`.
    pub fn solve<const K: usize>(
        &self,
        b: &SMatrix<f64, R, K>,
        tol: f64,
    ) -> Option<SMatrix<f64, C, K>> {
        if R < C || self.rank(tol) < C {
            return None;
        }
        let y = self.q.tr_mul(b);
        let mut z = SMatrix::<f64, C, K>::zeros();
        for col in 0..K {
            for i in (0..C).rev() {
                let s: f64 = (i + 1..C).map(|j| self.r[(i, j)] * z[(j, col)]).sum();
                z[(i, col)] = (y[(i, col)] - s) / self.r[(i, i)];
            }
        }
        let mut x = SMatrix::<f64, C, K>::zeros();
        for (j, &p) in self.perm.iter().enumerate() {
            x.row_mut(p).copy_from(&z.row(j));
        }
        Some(x)
    }
}

impl<const N: usize> PivotedQr<N, N> {
    /// The solution of `M^T x = b` (`M = Q R P^T`, so
    /// `x = Q R^{-T} P^T b`); `None` as for [`PivotedQr::solve`].
    pub fn solve_transposed<const K: usize>(
        &self,
        b: &SMatrix<f64, N, K>,
        tol: f64,
    ) -> Option<SMatrix<f64, N, K>> {
        if self.rank(tol) < N {
            return None;
        }
        let mut z = SMatrix::<f64, N, K>::zeros();
        for col in 0..K {
            for i in 0..N {
                let s: f64 = (0..i).map(|j| self.r[(j, i)] * z[(j, col)]).sum();
                z[(i, col)] = (b[(self.perm[i], col)] - s) / self.r[(i, i)];
            }
        }
        Some(self.q * z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SMatrix<f64, 4, 4> {
        SMatrix::<f64, 4, 4>::from_row_slice(&[
            4.0, -2.0, 1.0, 0.5, //
            3.0, 6.0, -4.0, 2.0, //
            2.0, 1.0, 8.0, -1.0, //
            -1.0, 0.5, 2.0, 5.0,
        ])
    }

    #[test]
    fn factors_reproduce_the_matrix_with_orthogonal_q_and_falling_diagonal() {
        let m = sample();
        let f = PivotedQr::new(&m);
        let mut mp = SMatrix::<f64, 4, 4>::zeros();
        for (j, &p) in f.perm.iter().enumerate() {
            mp.set_column(j, &m.column(p));
        }
        assert!((f.q * f.r - mp).norm() < 1e-13 * m.norm());
        assert!((f.q.transpose() * f.q - SMatrix::<f64, 4, 4>::identity()).norm() < 1e-14);
        for k in 1..4 {
            assert!(f.r[(k, k)].abs() <= f.r[(k - 1, k - 1)].abs() * (1.0 + 1e-12));
            for i in k + 1..4 {
                assert_eq!(f.r[(i, k)], 0.0);
            }
        }
    }

    #[test]
    fn solves_against_lu() {
        let m = sample();
        let b = SMatrix::<f64, 4, 2>::from_row_slice(&[1.0, 0.0, -2.0, 1.0, 0.5, 3.0, 4.0, -1.0]);
        let f = PivotedQr::new(&m);
        let x = f.solve(&b, 1e-14).unwrap();
        let x_lu = m.lu().solve(&b).unwrap();
        assert!((x - x_lu).norm() < 1e-13 * x_lu.norm());
        let xt = f.solve_transposed(&b, 1e-14).unwrap();
        let xt_lu = m.transpose().lu().solve(&b).unwrap();
        assert!((xt - xt_lu).norm() < 1e-13 * xt_lu.norm());
    }

    #[test]
    fn the_rank_and_range_of_a_rank_deficient_matrix() {
        // Rank 2: the third column is a combination, the fourth zero.
        let a = SMatrix::<f64, 5, 2>::from_row_slice(&[
            1.0, 2.0, 0.0, 1.0, 3.0, -1.0, 1.0, 1.0, 2.0, 0.0,
        ]);
        let mut m = SMatrix::<f64, 5, 4>::zeros();
        m.set_column(0, &a.column(0));
        m.set_column(1, &a.column(1));
        m.set_column(2, &(a.column(0) * 2.0 - a.column(1) * 0.5));
        let f = PivotedQr::new(&m);
        assert_eq!(f.rank(1e-10), 2);
        assert!(f.rcond_estimate() < 1e-14);
        // The first two columns of Q span the columns of A.
        let q1 = f.q.fixed_columns::<2>(0);
        let resid = a - q1 * (q1.transpose() * a);
        assert!(resid.norm() < 1e-13 * a.norm());
        assert!(f.solve(&SMatrix::<f64, 5, 1>::zeros(), 1e-10).is_none());
    }

    #[test]
    fn least_squares_of_a_tall_matrix_against_the_normal_equations() {
        let a = SMatrix::<f64, 5, 2>::from_row_slice(&[
            1.0, 2.0, 0.0, 1.0, 3.0, -1.0, 1.0, 1.0, 2.0, 0.0,
        ]);
        let b = SMatrix::<f64, 5, 1>::from_column_slice(&[1.0, -1.0, 2.0, 0.5, 3.0]);
        let x = PivotedQr::new(&a).solve(&b, 1e-12).unwrap();
        let ne = (a.transpose() * a)
            .lu()
            .solve(&(a.transpose() * b))
            .unwrap();
        assert!((x - ne).norm() < 1e-12 * ne.norm());
    }
}
