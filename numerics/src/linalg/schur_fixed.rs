//! The real Schur form `A = U T U^T` of a matrix of a size known at
//! compile time (`n <= 12`), on arrays: Householder reduction to
//! Hessenberg form, then Francis' implicit double-shift QR iteration with
//! deflation at negligible subdiagonal entries and the exceptional shifts
//! of LAPACK's `dlahqr` after 10 and 20 sweeps without one (Golub and Van
//! Loan, "Matrix Computations", 4th ed., Algs. 7.4.2, 7.5.1, 7.5.2). A
//! converged `2 x 2` block with real eigenvalues is split by a rotation
//! (as LAPACK's `dlanv2`), so that the `2 x 2` blocks left are complex
//! conjugate pairs.
//!
//! Arrays are column-major, `m[j][i]` the entry in row `i`, column `j`.
//! At these sizes the generic matrix code costs more in loop and view
//! overhead than in arithmetic.

// Index loops over rows and columns, as in the algorithms' matrix notation.
#![allow(clippy::needless_range_loop)]

/// `(U, T)` of the column-major `n x n` `a`, written to `u` and `t`;
/// `None` for a size not handled here; `Some(false)` if the iteration does
/// not converge.
pub(super) fn real_schur(n: usize, a: &[f64], u: &mut [f64], t: &mut [f64]) -> Option<bool> {
    macro_rules! sizes {
        ($($k:literal),*) => {
            match n {
                $($k => Some(schur_sized::<$k>(a, u, t)),)*
                _ => None,
            }
        };
    }
    sizes!(2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
}

type Sq<const K: usize> = [[f64; K]; K];

/// Sweeps allowed per eigenvalue (nalgebra's and LAPACK's 30, times the
/// block sizes).
const SWEEPS_PER_EIGENVALUE: usize = 30;

#[inline(never)]
fn schur_sized<const K: usize>(a: &[f64], u_out: &mut [f64], t_out: &mut [f64]) -> bool {
    let mut h: Sq<K> = std::array::from_fn(|j| std::array::from_fn(|i| a[j * K + i]));
    let mut u: Sq<K> = std::array::from_fn(|j| std::array::from_fn(|i| f64::from(i == j)));
    hessenberg(&mut h, &mut u);
    let ok = francis(&mut h, &mut u);
    for j in 0..K {
        u_out[j * K..(j + 1) * K].copy_from_slice(&u[j]);
        t_out[j * K..(j + 1) * K].copy_from_slice(&h[j]);
    }
    ok
}

/// The Householder vector `v` (`v_0 = 1`) and `beta` with
/// `(I - beta v v^T) x = -+||x|| e_1`; `beta = 0` when `x` is already a
/// multiple of `e_1`.
fn householder<const L: usize>(x: &[f64; L]) -> ([f64; L], f64) {
    let mut v = *x;
    let tail: f64 = x[1..].iter().map(|t| t * t).sum();
    if tail == 0.0 {
        return (v, 0.0);
    }
    let norm = (x[0] * x[0] + tail).sqrt();
    // x_0 + sign(x_0) ||x||: no cancellation.
    let v0 = if x[0] < 0.0 { x[0] - norm } else { x[0] + norm };
    for vi in v[1..].iter_mut() {
        *vi /= v0;
    }
    v[0] = 1.0;
    let vv = 1.0 + tail / (v0 * v0);
    (v, 2.0 / vv)
}

/// `rows r..r+L` of `h`, columns `c0..K`: `(I - beta v v^T) H`.
#[inline(always)]
fn reflect_rows<const K: usize, const L: usize>(
    h: &mut Sq<K>,
    v: &[f64; L],
    beta: f64,
    r: usize,
    c0: usize,
) {
    for col in h[c0..].iter_mut() {
        let mut s = 0.0;
        for (k, vk) in v.iter().enumerate() {
            s += vk * col[r + k];
        }
        let s = beta * s;
        for (k, vk) in v.iter().enumerate() {
            col[r + k] -= s * vk;
        }
    }
}

/// columns `c..c+L` of `m`, rows `0..r_end`: `M (I - beta v v^T)`.
#[inline(always)]
fn reflect_cols<const K: usize, const L: usize>(
    m: &mut Sq<K>,
    v: &[f64; L],
    beta: f64,
    c: usize,
    r_end: usize,
) {
    for i in 0..r_end {
        let mut s = 0.0;
        for (k, vk) in v.iter().enumerate() {
            s += m[c + k][i] * vk;
        }
        let s = beta * s;
        for (k, vk) in v.iter().enumerate() {
            m[c + k][i] -= s * vk;
        }
    }
}

/// Reduce `h` to upper Hessenberg form by reflections from both sides,
/// accumulated in `u`.
fn hessenberg<const K: usize>(h: &mut Sq<K>, u: &mut Sq<K>) {
    for k in 0..K.saturating_sub(2) {
        let len = K - k - 1;
        // The reflection acts on rows and columns k + 1..K.
        let mut x = [0.0; K];
        x[..len].copy_from_slice(&h[k][k + 1..]);
        let mut tail = 0.0;
        for t in &x[1..len] {
            tail += t * t;
        }
        if tail == 0.0 {
            continue;
        }
        let norm = (x[0] * x[0] + tail).sqrt();
        let v0 = if x[0] < 0.0 { x[0] - norm } else { x[0] + norm };
        let mut v = [0.0; K];
        v[0] = 1.0;
        for i in 1..len {
            v[i] = x[i] / v0;
        }
        let beta = 2.0 / (1.0 + tail / (v0 * v0));
        // Rows k + 1.., columns k..: (I - beta v v^T) H.
        for col in h[k..].iter_mut() {
            let mut s = 0.0;
            for i in 0..len {
                s += v[i] * col[k + 1 + i];
            }
            let s = beta * s;
            for i in 0..len {
                col[k + 1 + i] -= s * v[i];
            }
        }
        // Columns k + 1.., all rows: H (I - beta v v^T); likewise U.
        for m in [&mut *h, &mut *u] {
            let mut s = [0.0; K];
            for i in 0..len {
                let (col, vi) = (&m[k + 1 + i], v[i]);
                for r in 0..K {
                    s[r] += col[r] * vi;
                }
            }
            for i in 0..len {
                let (col, f) = (&mut m[k + 1 + i], beta * v[i]);
                for r in 0..K {
                    col[r] -= s[r] * f;
                }
            }
        }
        for r in k + 2..K {
            h[k][r] = 0.0;
        }
    }
}

/// Francis' double-shift QR iteration on the Hessenberg `h`, accumulated
/// in `u`; `false` if it does not converge.
fn francis<const K: usize>(h: &mut Sq<K>, u: &mut Sq<K>) -> bool {
    if K < 2 {
        return true;
    }
    let mut hi = K - 1;
    let mut its = 0;
    let mut total = 0;
    loop {
        // The unreduced block at the bottom, [lo, hi].
        let mut lo = hi;
        while lo > 0 {
            let sub = h[lo - 1][lo].abs();
            let diag = h[lo - 1][lo - 1].abs() + h[lo][lo].abs();
            if sub <= f64::EPSILON * diag || sub == 0.0 {
                h[lo - 1][lo] = 0.0;
                break;
            }
            lo -= 1;
        }
        if lo == hi {
            // 1 x 1 block converged.
            if hi == 0 {
                return true;
            }
            hi -= 1;
            its = 0;
            continue;
        }
        if lo + 1 == hi {
            // 2 x 2 block converged: split it if its eigenvalues are real.
            split_2x2(h, u, lo);
            if lo == 0 {
                return true;
            }
            hi = lo - 1;
            its = 0;
            if hi == 0 {
                return true;
            }
            continue;
        }
        total += 1;
        if total > SWEEPS_PER_EIGENVALUE * K {
            return false;
        }
        its += 1;
        // Shifts: the eigenvalues of the trailing 2 x 2 block, or the
        // exceptional ones of dlahqr after 10 and 20 sweeps.
        let (h11, h12, h21, h22) = if its == 10 {
            let s = h[lo][lo + 1].abs() + h[lo + 1][lo + 2].abs();
            let h11 = 0.75 * s + h[lo][lo];
            (h11, -0.4375 * s, s, h11)
        } else if its == 20 {
            let s = h[hi - 1][hi].abs() + h[hi - 2][hi - 1].abs();
            let h11 = 0.75 * s + h[hi][hi];
            (h11, -0.4375 * s, s, h11)
        } else {
            (h[hi - 1][hi - 1], h[hi][hi - 1], h[hi - 1][hi], h[hi][hi])
        };
        if its >= 30 {
            its = 0;
        }
        let s = h11 + h22;
        let t = h11 * h22 - h12 * h21;
        double_shift_sweep(h, u, lo, hi, s, t);
    }
}

/// One implicit double-shift sweep on rows and columns `lo..=hi` with the
/// shifts' sum `s` and product `t` (GVL Alg. 7.5.1), applied to the whole
/// of `h` (for the Schur form, not only the eigenvalues) and to `u`.
fn double_shift_sweep<const K: usize>(
    h: &mut Sq<K>,
    u: &mut Sq<K>,
    lo: usize,
    hi: usize,
    s: f64,
    t: f64,
) {
    let (h00, h10) = (h[lo][lo], h[lo][lo + 1]);
    let mut x = h00 * h00 + h[lo + 1][lo] * h10 - s * h00 + t;
    let mut y = h10 * (h00 + h[lo + 1][lo + 1] - s);
    let mut z = h10 * h[lo + 1][lo + 2];
    for k in lo..hi - 1 {
        let (v, beta) = householder(&[x, y, z]);
        if beta != 0.0 {
            let q = if k > lo { k - 1 } else { lo };
            reflect_rows(h, &v, beta, k, q);
            let r = (k + 4).min(hi + 1);
            reflect_cols(h, &v, beta, k, r);
            reflect_cols(u, &v, beta, k, K);
        }
        x = h[k][k + 1];
        y = h[k][k + 2];
        if k + 3 <= hi {
            z = h[k][k + 3];
        }
    }
    let (v, beta) = householder(&[x, y]);
    if beta != 0.0 {
        reflect_rows(h, &v, beta, hi - 1, hi - 2);
        reflect_cols(h, &v, beta, hi - 1, hi + 1);
        reflect_cols(u, &v, beta, hi - 1, K);
    }
    // The sweep's bulge is chased out: exact zeros below the subdiagonal.
    for k in lo..hi.saturating_sub(1) {
        for r in k + 2..=hi {
            h[k][r] = 0.0;
        }
    }
}

/// Split the converged `2 x 2` block at rows and columns `k, k + 1` by a
/// rotation into an upper triangular one if its eigenvalues are real (the
/// real case of LAPACK's `dlanv2`); a complex pair is left as it is.
fn split_2x2<const K: usize>(h: &mut Sq<K>, u: &mut Sq<K>, k: usize) {
    let (a, b, c, d) = (h[k][k], h[k + 1][k], h[k][k + 1], h[k + 1][k + 1]);
    if c == 0.0 {
        return;
    }
    let (cs, sn) = if b == 0.0 {
        // Swap the rows and columns.
        (0.0, 1.0)
    } else {
        let p = 0.5 * (a - d);
        let bcmax = b.abs().max(c.abs());
        let bcmis = b.abs().min(c.abs()) * b.signum() * c.signum();
        let scale = p.abs().max(bcmax);
        let zz = p / scale * p + bcmax / scale * bcmis;
        if zz < 4.0 * f64::EPSILON {
            // Complex (or nearly equal real) eigenvalues: the block stays.
            return;
        }
        // The eigenvector [z, c] of the eigenvalue d + z.
        let z = p + p.signum() * scale.sqrt() * zz.sqrt();
        let tau = z.hypot(c);
        (z / tau, c / tau)
    };
    // G = [cs, -sn; sn, cs]: rows k, k + 1 by G^T, columns by G.
    for col in h[k..].iter_mut() {
        let (x, y) = (col[k], col[k + 1]);
        col[k] = cs * x + sn * y;
        col[k + 1] = -sn * x + cs * y;
    }
    for m in [&mut *h, &mut *u] {
        let rows = K;
        let (left, right) = m.split_at_mut(k + 1);
        let (ck, ck1) = (&mut left[k], &mut right[0]);
        for r in 0..rows {
            let (x, y) = (ck[r], ck1[r]);
            ck[r] = cs * x + sn * y;
            ck1[r] = -sn * x + cs * y;
        }
    }
    h[k][k + 1] = 0.0;
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn rng(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    /// Eigenvalues of a quasi-triangular `t` by its blocks, sorted.
    fn block_eigenvalues(t: &DMatrix<f64>) -> Vec<(f64, f64)> {
        let n = t.nrows();
        let mut out = Vec::new();
        let mut k = 0;
        while k < n {
            if k + 1 < n && t[(k + 1, k)] != 0.0 {
                let (a, b, c, d) = (t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)]);
                let (m, p) = (0.5 * (a + d), 0.5 * (a - d));
                let disc = p * p + b * c;
                assert!(disc < 0.0, "a 2 x 2 block with real eigenvalues at {k}");
                out.push((m, (-disc).sqrt()));
                out.push((m, -(-disc).sqrt()));
                k += 2;
            } else {
                out.push((t[(k, k)], 0.0));
                k += 1;
            }
        }
        out
    }

    fn check(a: &DMatrix<f64>, label: &str) {
        let n = a.nrows();
        let (mut u, mut t) = (a.clone(), a.clone());
        let done = real_schur(n, a.as_slice(), u.as_mut_slice(), t.as_mut_slice());
        assert_eq!(done, Some(true), "{label}: did not converge");
        let scale = a.norm().max(f64::MIN_POSITIVE);
        let eye = DMatrix::<f64>::identity(n, n);
        assert!((u.transpose() * &u - eye).amax() < 1e-14, "{label}: U");
        let rec = (&u * &t * u.transpose() - a).amax() / scale;
        assert!(rec < 1e-14, "{label}: U T U^T - A = {rec:e}");
        for j in 0..n {
            for i in j + 2..n {
                assert_eq!(t[(i, j)], 0.0, "{label}: T[{i}, {j}]");
            }
            if j + 2 < n {
                assert!(
                    t[(j + 1, j)] == 0.0 || t[(j + 2, j + 1)] == 0.0,
                    "{label}: unreduced 3 x 3 block at {j}"
                );
            }
        }
        // Eigenvalues against faer's (a different code).
        let fm = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
        let theirs = fm.eigenvalues().expect("faer eigenvalues");
        let mut theirs: Vec<(f64, f64)> = theirs.iter().map(|z| (z.re, z.im)).collect();
        let mine = block_eigenvalues(&t);
        assert_eq!(mine.len(), theirs.len());
        // Each of ours against the nearest of theirs not matched yet.
        for x in &mine {
            let dist = |y: &(f64, f64)| (x.0 - y.0).abs() + (x.1 - y.1).abs();
            let (k, d) = theirs
                .iter()
                .enumerate()
                .map(|(k, y)| (k, dist(y)))
                .min_by(|p, q| p.1.total_cmp(&q.1))
                .unwrap();
            assert!(d < 1e-8 * scale.max(1.0), "{label}: {x:?} vs {theirs:?}");
            theirs.swap_remove(k);
        }
    }

    #[test]
    fn schur_forms_of_generic_and_hard_matrices() {
        let mut rnd = rng(0x9e37_79b9_7f4a_7c15);
        for n in 2..=12 {
            for trial in 0..20 {
                let a = DMatrix::from_fn(n, n, |_, _| rnd());
                check(&a, &format!("random n = {n}, trial {trial}"));
            }
            // Symmetric (real eigenvalues, 2 x 2 blocks must split).
            let b = DMatrix::from_fn(n, n, |_, _| rnd());
            check(&(&b + b.transpose()), &format!("symmetric n = {n}"));
            // A rotation generator: purely imaginary pairs.
            let skew = &b - b.transpose();
            check(&skew, &format!("skew n = {n}"));
            // Companion matrix of a polynomial with roots 1..n (graded).
            let mut comp = DMatrix::<f64>::zeros(n, n);
            let mut coeffs = vec![1.0];
            for r in 1..=n {
                let mut next = vec![0.0; coeffs.len() + 1];
                for (i, c) in coeffs.iter().enumerate() {
                    next[i + 1] += c;
                    next[i] -= c * r as f64;
                }
                coeffs = next;
            }
            for i in 1..n {
                comp[(i, i - 1)] = 1.0;
            }
            for i in 0..n {
                comp[(i, n - 1)] = -coeffs[i];
            }
            check(&comp, &format!("companion n = {n}"));
            // Already triangular, the zero matrix, a Jordan block, a
            // permutation (all eigenvalues on the unit circle).
            check(
                &DMatrix::from_fn(n, n, |i, j| if i <= j { rnd() } else { 0.0 }),
                &format!("triangular n = {n}"),
            );
            check(&DMatrix::zeros(n, n), &format!("zero n = {n}"));
            check(
                &DMatrix::from_fn(n, n, |i, j| match j as isize - i as isize {
                    0 => 2.0,
                    1 => 1.0,
                    _ => 0.0,
                }),
                &format!("Jordan n = {n}"),
            );
            check(
                &DMatrix::from_fn(n, n, |i, j| f64::from((i + 1) % n == j)),
                &format!("cyclic permutation n = {n}"),
            );
        }
    }
}
