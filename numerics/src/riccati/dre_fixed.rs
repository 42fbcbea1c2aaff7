//! One backward interval of the DRE ([`super::dre::dre_step_back`]) for
//! the state sizes of tangent systems (`n` = 2, 4, ..., 12), on arrays
//! whose size is known at compile time: the same steps (the Hamiltonian,
//! its Padé approximant of the degree [`super::dre`] chooses, the
//! re-initialised graph basis per sub-step), with every loop over whole
//! columns of fixed length, so that the compiler unrolls and vectorises
//! them. At these sizes the loop overhead of the generic matrix code costs
//! more than the arithmetic.
//!
//! Matrices are column-major arrays, `m[j][i]` the entry in row `i` and
//! column `j`.

// Index loops over rows and columns, as in the algorithms' matrix notation.
#![allow(clippy::needless_range_loop)]

use super::error::RiccatiError;

/// A `K x K` matrix, column-major.
type Sq<const K: usize> = [[f64; K]; K];

/// `P(tau)` from `P(tau + dt) = p_next` as in [`super::dre::dre_step_back`]
/// for the `n x n` column-major `a`, `g = B R^{-1} B^T`, `q`, `p_next`,
/// written to `out`; `None` for a size not handled here or an exponential
/// that needs scaling and squaring (the generic path takes those).
#[allow(clippy::too_many_arguments)]
pub(super) fn step(
    n: usize,
    a: &[f64],
    g: &[f64],
    q: &[f64],
    p_next: &[f64],
    dt: f64,
    substeps: usize,
    out: &mut [f64],
) -> Option<Result<(), RiccatiError>> {
    macro_rules! sizes {
        ($(($k:literal, $k2:literal)),*) => {
            match n {
                $($k => step_sized::<$k, $k2>(a, g, q, p_next, dt, substeps, out),)*
                _ => None,
            }
        };
    }
    sizes!((2, 4), (4, 8), (6, 12), (8, 16), (10, 20), (12, 24))
}

/// A column-major slice as a `K x K` array.
fn load<const K: usize>(m: &[f64]) -> Sq<K> {
    std::array::from_fn(|j| std::array::from_fn(|i| m[j * K + i]))
}

#[inline(never)]
fn step_sized<const K: usize, const K2: usize>(
    a: &[f64],
    g: &[f64],
    q: &[f64],
    p_next: &[f64],
    dt: f64,
    substeps: usize,
    out: &mut [f64],
) -> Option<Result<(), RiccatiError>> {
    const { assert!(K2 == 2 * K, "the Hamiltonian is 2n x 2n") };
    let (a, g, q) = (load::<K>(a), load::<K>(g), load::<K>(q));
    // ||H||_1 of H = [A, -G; -Q, -A^T]: column j < K holds A and -Q,
    // column K + j holds -G and row j of A.
    let hnorm = (0..K)
        .map(|j| {
            let left: f64 = (0..K).map(|i| a[j][i].abs() + q[j][i].abs()).sum();
            let right: f64 = (0..K).map(|i| g[j][i].abs() + a[i][j].abs()).sum();
            left.max(right)
        })
        .fold(0.0, f64::max);
    let auto = (dt.abs() * hnorm / 2.0).ceil() as usize;
    let ns = substeps.max(auto).max(1);
    let hs = dt / ns as f64;
    // -hs H = [E, F; G, -E^T] with E = -hs A, F = hs G, G = hs Q.
    let m = Ham {
        e: scaled(&a, -hs),
        f: scaled(&g, hs),
        g: scaled(&q, hs),
    };
    let (mut phi, mut den) = pade::<K, K2>(&m)?;
    if !gauss_jordan::<K2>(&mut den, &mut phi) {
        return Some(Err(RiccatiError::Singular {
            what: "denominator of the Pade approximant of the Hamiltonian flow",
        }));
    }
    let mut p = load::<K>(p_next);
    for _ in 0..ns {
        // Column i of [X; Y] = Phi [I; P] is row i of [X^T, Y^T], the
        // augmented matrix of X^T P^T = Y^T.
        let mut rows: [[f64; K2]; K] = [[0.0; K2]; K];
        for (i, (row, pi)) in rows.iter_mut().zip(&p).enumerate() {
            let mut acc = phi[i];
            for (k, &s) in pi.iter().enumerate() {
                let col = &phi[K + k];
                acc = std::array::from_fn(|r| acc[r] + col[r] * s);
            }
            *row = acc;
        }
        if !gauss_jordan_rows::<K, K2>(&mut rows) {
            return Some(Err(RiccatiError::Singular {
                what: "X block of the Hamiltonian flow (finite escape time?)",
            }));
        }
        // Row i is now [e_i^T, P(:, i)^T].
        p = std::array::from_fn(|j| {
            std::array::from_fn(|i| 0.5 * (rows[j][K + i] + rows[i][K + j]))
        });
        if !p.iter().flatten().all(|v| v.is_finite()) {
            return Some(Err(RiccatiError::NonFinite {
                what: "P(t) (finite escape time?)",
            }));
        }
    }
    for (j, pj) in p.iter().enumerate() {
        out[j * K..(j + 1) * K].copy_from_slice(pj);
    }
    Some(Ok(()))
}

/// `c m`.
fn scaled<const K: usize>(m: &Sq<K>, c: f64) -> Sq<K> {
    std::array::from_fn(|j| std::array::from_fn(|i| m[j][i] * c))
}

/// `m^T`.
fn transposed<const K: usize>(m: &Sq<K>) -> Sq<K> {
    std::array::from_fn(|j| std::array::from_fn(|i| m[i][j]))
}

/// `x - x^T`.
fn skew_part<const K: usize>(x: &Sq<K>) -> Sq<K> {
    std::array::from_fn(|j| std::array::from_fn(|i| x[j][i] - x[i][j]))
}

/// `sum_k c_k m_k`.
fn lincomb<const K: usize>(terms: &[(f64, &Sq<K>)]) -> Sq<K> {
    let mut out: Sq<K> = [[0.0; K]; K];
    for (c, m) in terms {
        for (o, col) in out.iter_mut().zip(m.iter()) {
            *o = std::array::from_fn(|i| o[i] + col[i] * c);
        }
    }
    out
}

/// `a b + c d`.
fn mul2<const K: usize>(a: &Sq<K>, b: &Sq<K>, c: &Sq<K>, d: &Sq<K>) -> Sq<K> {
    let (x, y) = (mul(a, b), mul(c, d));
    std::array::from_fn(|j| std::array::from_fn(|i| x[j][i] + y[j][i]))
}

/// `a b`, each entry summed over `k` in order; for `K` a multiple of 4 in
/// blocks of four rows by two columns held in registers.
fn mul<const K: usize>(a: &Sq<K>, b: &Sq<K>) -> Sq<K> {
    let mut c: Sq<K> = [[0.0; K]; K];
    if K.is_multiple_of(4) {
        for j in (0..K).step_by(2) {
            for r in (0..K).step_by(4) {
                let (mut c0, mut c1) = ([0.0; 4], [0.0; 4]);
                for (k, ak) in a.iter().enumerate() {
                    let (s0, s1) = (b[j][k], b[j + 1][k]);
                    for i in 0..4 {
                        c0[i] += ak[r + i] * s0;
                        c1[i] += ak[r + i] * s1;
                    }
                }
                c[j][r..r + 4].copy_from_slice(&c0);
                c[j + 1][r..r + 4].copy_from_slice(&c1);
            }
        }
    } else {
        for (cj, bj) in c.iter_mut().zip(b) {
            for (ak, &s) in a.iter().zip(bj) {
                *cj = std::array::from_fn(|i| cj[i] + ak[i] * s);
            }
        }
    }
    c
}

/// A Hamiltonian `[E, F; G, -E^T]` (`F`, `G` symmetric), `2K x 2K`.
struct Ham<const K: usize> {
    e: Sq<K>,
    f: Sq<K>,
    g: Sq<K>,
}

/// A skew-Hamiltonian `[W, Z1; Z2, W^T]` (`Z1`, `Z2` skew-symmetric),
/// `2K x 2K`: the even powers of a Hamiltonian, and polynomials in them.
///
/// Products of such matrices that commute (powers of one Hamiltonian)
/// keep the structure, so only three of the four blocks are formed: a
/// power costs four or six `K x K` products instead of eight.
struct SkewHam<const K: usize> {
    w: Sq<K>,
    z1: Sq<K>,
    z2: Sq<K>,
}

impl<const K: usize> Ham<K> {
    /// `H^2 = [E^2 + F G, E F - F E^T; G E - E^T G, (E^2 + F G)^T]`.
    fn square(&self) -> SkewHam<K> {
        SkewHam {
            w: mul2(&self.e, &self.e, &self.f, &self.g),
            z1: skew_part(&mul(&self.e, &self.f)),
            z2: skew_part(&mul(&self.g, &self.e)),
        }
    }

    /// `H S` for a skew-Hamiltonian `S` that commutes with `H` (a
    /// polynomial in `H^2`): Hamiltonian, `[E W + F Z2, E Z1 + F W^T;
    /// G W - E^T Z2, -(E W + F Z2)^T]`.
    fn times(&self, s: &SkewHam<K>) -> Ham<K> {
        let et = transposed(&self.e);
        let wt = transposed(&s.w);
        let neg_et = scaled(&et, -1.0);
        Ham {
            e: mul2(&self.e, &s.w, &self.f, &s.z2),
            f: mul2(&self.e, &s.z1, &self.f, &wt),
            g: mul2(&self.g, &s.w, &neg_et, &s.z2),
        }
    }
}

impl<const K: usize> SkewHam<K> {
    /// `S^2 = [W^2 + Z1 Z2, W Z1 - (W Z1)^T; Z2 W - (Z2 W)^T, ..]`
    /// (`Z1 W^T = -(W Z1)^T` for a skew `Z1`).
    fn square(&self) -> SkewHam<K> {
        SkewHam {
            w: mul2(&self.w, &self.w, &self.z1, &self.z2),
            z1: skew_part(&mul(&self.w, &self.z1)),
            z2: skew_part(&mul(&self.z2, &self.w)),
        }
    }

    /// `S T` for a `T` that commutes with `S`: `[W_s W_t + Z1_s Z2_t,
    /// W_s Z1_t + Z1_s W_t^T; Z2_s W_t + W_s^T Z2_t, ..]`.
    fn times(&self, t: &SkewHam<K>) -> SkewHam<K> {
        SkewHam {
            w: mul2(&self.w, &t.w, &self.z1, &t.z2),
            z1: mul2(&self.w, &t.z1, &self.z1, &transposed(&t.w)),
            z2: mul2(&self.z2, &t.w, &transposed(&self.w), &t.z2),
        }
    }

    /// `||S||_1`: column `j` holds `W(:, j)` and `Z2(:, j)`, column
    /// `K + j` holds `Z1(:, j)` and row `j` of `W`.
    fn norm1(&self) -> f64 {
        (0..K)
            .map(|j| {
                let left: f64 = (0..K)
                    .map(|i| self.w[j][i].abs() + self.z2[j][i].abs())
                    .sum();
                let right: f64 = (0..K)
                    .map(|i| self.z1[j][i].abs() + self.w[i][j].abs())
                    .sum();
                left.max(right)
            })
            .fold(0.0, f64::max)
    }

    /// `c0 I + sum_k c_k S_k`.
    fn combine(c0: f64, terms: &[(f64, &SkewHam<K>)]) -> SkewHam<K> {
        let block = |f: fn(&SkewHam<K>) -> &Sq<K>| {
            let parts: [(f64, &Sq<K>); 4] = std::array::from_fn(|k| match terms.get(k) {
                Some((c, s)) => (*c, f(s)),
                None => (0.0, f(terms[0].1)),
            });
            lincomb(&parts[..terms.len()])
        };
        let mut w = block(|s| &s.w);
        for (i, col) in w.iter_mut().enumerate() {
            col[i] += c0;
        }
        SkewHam {
            w,
            z1: block(|s| &s.z1),
            z2: block(|s| &s.z2),
        }
    }
}

/// Numerator and denominator `(V + U, V - U)` of the diagonal Padé
/// approximant of `expm(m)`, of the degree [`super::dre`]'s `pade_factors`
/// chooses (Al-Mohy and Higham 2009, from the norms of the even powers),
/// formed with the Hamiltonian structure of `m`: the even powers and `V`
/// are skew-Hamiltonian, `U = m (b_1 I + b_3 m^2 + ..)` Hamiltonian.
/// `None` if no degree up to 9 suffices.
#[allow(clippy::type_complexity)]
fn pade<const K: usize, const K2: usize>(m: &Ham<K>) -> Option<(Sq<K2>, Sq<K2>)> {
    use super::dre::pade_table as t;
    let a2 = m.square();
    let a4 = a2.square();
    let d = |s: &SkewHam<K>, k: i32| s.norm1().powf(1.0 / k as f64);
    let d4 = d(&a4, 4);
    // The choice of the degree needs eta_1 = max(d_4, d_6). Between
    // d_4 and max(d_4, (||A^4||_1 ||A^2||_1)^(1/6)) >= eta_1 it is often
    // settled without forming A^6 (degree 3 or 5), which then is not
    // needed; otherwise A^6 is formed and eta_1 taken exactly, so the
    // degree is always the one of the exact rule.
    let bound = d4.max((a4.norm1() * a2.norm1()).powf(1.0 / 6.0));
    if !bound.is_finite() {
        return None;
    }
    let (a6, a8);
    let (b, powers): (&[f64], [&SkewHam<K>; 4]) = if bound <= t::THETA3 {
        (&t::B3, [&a2, &a4, &a4, &a4])
    } else if d4 > t::THETA3 && bound <= t::THETA5 {
        (&t::B5, [&a2, &a4, &a4, &a4])
    } else {
        a6 = a4.times(&a2);
        let d6 = d(&a6, 6);
        let eta1 = d4.max(d6);
        if eta1 <= t::THETA3 {
            (&t::B3, [&a2, &a4, &a6, &a6])
        } else if eta1 <= t::THETA5 {
            (&t::B5, [&a2, &a4, &a6, &a6])
        } else {
            a8 = a4.square();
            let eta3 = d6.max(d(&a8, 8));
            if eta3 <= t::THETA7 {
                (&t::B7, [&a2, &a4, &a6, &a8])
            } else if eta3 <= t::THETA9 {
                (&t::B9, [&a2, &a4, &a6, &a8])
            } else {
                return None;
            }
        }
    };
    let pairs = b.len() / 2;
    let u_terms: [(f64, &SkewHam<K>); 4] = std::array::from_fn(|k| match k + 1 < pairs {
        true => (b[2 * k + 3], powers[k]),
        false => (0.0, powers[0]),
    });
    let v_terms: [(f64, &SkewHam<K>); 4] = std::array::from_fn(|k| match k + 1 < pairs {
        true => (b[2 * k + 2], powers[k]),
        false => (0.0, powers[0]),
    });
    let u = m.times(&SkewHam::combine(b[1], &u_terms[..pairs - 1]));
    let v = SkewHam::combine(b[0], &v_terms[..pairs - 1]);
    // V +- U blockwise: [W +- E, Z1 +- F; Z2 +- G, W^T -+ E^T].
    let full = |sign: f64| -> Sq<K2> {
        let mut out: Sq<K2> = [[0.0; K2]; K2];
        for j in 0..K {
            for i in 0..K {
                out[j][i] = v.w[j][i] + sign * u.e[j][i];
                out[K + j][i] = v.z1[j][i] + sign * u.f[j][i];
                out[j][K + i] = v.z2[j][i] + sign * u.g[j][i];
                out[K + j][K + i] = v.w[i][j] - sign * u.e[i][j];
            }
        }
        out
    };
    Some((full(1.0), full(-1.0)))
}

/// Overwrite the columns of `b` with `A^{-1} b` by Gauss-Jordan elimination
/// with partial pivoting on the `K x K` `a` (`a.len() == K` columns,
/// overwritten); `false` if a pivot is zero or not finite.
///
/// Every row operation runs over whole columns of `K` entries (the
/// multiplier of the pivot row set to zero), so the loops have a length
/// known at compile time and no remainders. It costs `K^3 / 6` more
/// operations on `a` than Gaussian elimination and the same on `b` (`K^2`
/// per right-hand side, like forward and back substitution together); with
/// partial pivoting it is as accurate for the well-conditioned systems here
/// (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed.,
/// Sec. 14.4).
pub(super) fn gauss_jordan<const K: usize>(a: &mut [[f64; K]], b: &mut [[f64; K]]) -> bool {
    assert_eq!(a.len(), K, "Gauss-Jordan elimination: a is not square");
    for k in 0..K {
        let mut p = k;
        let mut best = a[k][k].abs();
        for i in k + 1..K {
            let v = a[k][i].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if !(best > 0.0 && best.is_finite()) {
            return false;
        }
        if p != k {
            // Columns before k are reduced already (zero in rows k, p).
            for col in a[k..].iter_mut().chain(b.iter_mut()) {
                col.swap(k, p);
            }
        }
        let inv = 1.0 / a[k][k];
        let mut l = a[k];
        for v in l.iter_mut() {
            *v *= inv;
        }
        l[k] = 0.0;
        eliminate(&mut a[k + 1..], l, k, inv);
        eliminate(b, l, k, inv);
    }
    true
}

/// The augmented matrix `[A, B]` (`K` rows of `K2` entries) reduced to
/// `[I, A^{-1} B]` by Gauss-Jordan elimination with partial pivoting on
/// the columns of `A`; `false` if a pivot is zero or not finite. Row
/// storage: each row operation is one pass over a contiguous row.
fn gauss_jordan_rows<const K: usize, const K2: usize>(rows: &mut [[f64; K2]; K]) -> bool {
    for k in 0..K {
        let mut p = k;
        let mut best = rows[k][k].abs();
        for (i, row) in rows.iter().enumerate().skip(k + 1) {
            let v = row[k].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if !(best > 0.0 && best.is_finite()) {
            return false;
        }
        rows.swap(k, p);
        let inv = 1.0 / rows[k][k];
        let pivot: [f64; K2] = std::array::from_fn(|j| rows[k][j] * inv);
        for (i, row) in rows.iter_mut().enumerate() {
            if i == k {
                *row = pivot;
            } else {
                // Columns before k are zero in the pivot row.
                let l = row[k];
                *row = std::array::from_fn(|j| row[j] - l * pivot[j]);
            }
        }
    }
    true
}

/// One Gauss-Jordan step on the columns `cols`: row `k` (the pivot row)
/// scaled by `inv`, every other row `i` less `l_i` times it.
#[inline(always)]
fn eliminate<const K: usize>(cols: &mut [[f64; K]], l: [f64; K], k: usize, inv: f64) {
    for col in cols.iter_mut() {
        let x = col[k];
        for i in 0..K {
            col[i] -= l[i] * x;
        }
        col[k] = x * inv;
    }
}
