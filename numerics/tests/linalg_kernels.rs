//! The size-generic Cholesky and Householder QR against nalgebra's own
//! factorisations, on stack (`SMatrix`) and heap (`DMatrix`) matrices.

#[path = "riccati_common.rs"]
mod common;

use common::{rel_diff, XorShift};
use mbs_numerics::linalg::{CholeskyFactor, HouseholderQr, QrAllocator};
use nalgebra::{DMatrix, DefaultAllocator, Dim, OMatrix, SMatrix};

fn spd(rng: &mut XorShift, n: usize) -> DMatrix<f64> {
    let c = rng.matrix(n, n);
    c.transpose() * &c + DMatrix::<f64>::identity(n, n) * 0.1
}

#[test]
fn cholesky_against_nalgebra() {
    let mut rng = XorShift(0x1234_5678_9abc_def1);
    for n in [1usize, 2, 3, 5, 8, 12, 20] {
        let m = spd(&mut rng, n);
        let ch = CholeskyFactor::new(&m).unwrap();
        let l = ch.l();
        assert_eq!(l.upper_triangle(), DMatrix::from_diagonal(&l.diagonal()));
        let l_ref = m.clone().cholesky().unwrap().unpack();
        let d = rel_diff(l, &l_ref);
        assert!(d < 1e-13, "n = {n}: L differs from nalgebra's by {d:e}");
        assert!(rel_diff(&(l * l.transpose()), &m) < 1e-14);
        let b = rng.matrix(n, 3);
        let x = ch.solve(&b);
        assert!((&m * &x - &b).norm() <= 1e-12 * m.norm() * x.norm());
        let mut y = b.clone();
        ch.solve_lower_mut(&mut y);
        assert!(rel_diff(&(l * &y), &b) < 1e-13);
    }
}

#[test]
fn cholesky_fixed_size_equals_dynamic() {
    let mut rng = XorShift(99);
    let md = spd(&mut rng, 8);
    let ms = SMatrix::<f64, 8, 8>::from_fn(|i, j| md[(i, j)]);
    let ls = CholeskyFactor::new(&ms).unwrap().unpack();
    let ld = CholeskyFactor::new(&md).unwrap().unpack();
    // one implementation: the same operations, the same bits
    assert!(ls.iter().zip(ld.iter()).all(|(a, b)| a == b));
}

#[test]
fn cholesky_refuses_indefinite_and_non_finite() {
    let m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
    assert!(CholeskyFactor::new(&m).is_none());
    let m = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, 0.0);
    assert!(CholeskyFactor::new(&m).is_none());
    let m = SMatrix::<f64, 2, 2>::new(1.0, 0.0, f64::NAN, 1.0);
    assert!(CholeskyFactor::new(&m).is_none());
    let m = SMatrix::<f64, 2, 2>::new(f64::INFINITY, 0.0, 0.0, 1.0);
    assert!(CholeskyFactor::new(&m).is_none());
}

/// Checks of one QR against the definition and against nalgebra's QR.
fn check_qr(m: &DMatrix<f64>, label: &str) {
    let (ny, nc) = m.shape();
    let qr = HouseholderQr::new(m.clone());
    let q = qr.q();
    let r1 = qr.r1();
    let id = DMatrix::<f64>::identity(ny, ny);
    assert!(
        (q.transpose() * &q - &id).norm() < 1e-14,
        "{label}: Q not orthogonal"
    );
    let mut r = DMatrix::<f64>::zeros(ny, nc);
    r.view_mut((0, 0), (nc, nc)).copy_from(&r1);
    assert!(rel_diff(&(&q * &r), m) < 1e-14, "{label}: M != Q [R1; 0]");
    assert!(r1.diagonal().iter().all(|&d| d >= 0.0));
    assert_eq!(r1.lower_triangle(), DMatrix::from_diagonal(&r1.diagonal()));
    // Q1, Q2 are the column blocks of Q
    assert_eq!(qr.q1(), q.columns(0, nc));
    assert_eq!(qr.q2(), q.columns(nc, ny - nc));
    // nalgebra: the thin factors (positive diagonal of R in both), and the
    // full Q as the Maggi projection forms it (Q^T applied to I)
    let na = m.clone().qr();
    assert!(rel_diff(&r1, &na.r()) < 1e-13, "{label}: R1 vs nalgebra");
    assert!(
        rel_diff(&qr.q1(), &na.q()) < 1e-13,
        "{label}: Q1 vs nalgebra"
    );
    let mut qt = DMatrix::<f64>::identity(ny, ny);
    na.q_tr_mul(&mut qt);
    assert!(
        rel_diff(&q, &qt.transpose()) < 1e-13,
        "{label}: Q vs nalgebra"
    );
    // solves with R1 and R1^T
    let mut rng = XorShift(7 + ny as u64 * 31 + nc as u64);
    let b = rng.matrix(nc, 2);
    let mut x = b.clone();
    assert!(qr.solve_r1_mut(&mut x));
    assert!(rel_diff(&(&r1 * &x), &b) < 1e-13);
    let mut x = b.clone();
    assert!(qr.solve_r1_transpose_mut(&mut x));
    assert!(rel_diff(&(r1.transpose() * &x), &b) < 1e-13);
    // Q^T and Q
    let c = rng.matrix(ny, 3);
    let mut d = c.clone();
    qr.qt_mul_mut(&mut d);
    assert!(rel_diff(&d, &(q.transpose() * &c)) < 1e-14);
    qr.q_mul_mut(&mut d);
    assert!(rel_diff(&d, &c) < 1e-14);
    // least squares against the normal equations
    let x = qr.solve_least_squares(&c, 1e-12).unwrap();
    let xn = (m.transpose() * m)
        .lu()
        .solve(&(m.transpose() * &c))
        .unwrap();
    assert!(rel_diff(&x, &xn) < 1e-10, "{label}: least squares");
}

#[test]
fn qr_against_nalgebra() {
    let mut rng = XorShift(0xfeed_beef);
    for (ny, nc) in [
        (6usize, 2usize),
        (5, 2),
        (4, 1),
        (3, 3),
        (1, 1),
        (16, 8),
        (24, 12),
    ] {
        let m = rng.matrix(ny, nc);
        check_qr(&m, &format!("{ny}x{nc}"));
        // a negative leading entry takes the other branch of the shift
        let mut m2 = m.clone();
        m2[(0, 0)] = -m2[(0, 0)].abs() - 1.0;
        check_qr(&m2, &format!("{ny}x{nc}, negative pivot"));
    }
}

#[test]
fn qr_fixed_sizes_of_the_constraint_jacobian() {
    let mut rng = XorShift(2024);
    // C^T of the cable robot variants: 6 x 2, 5 x 2, 4 x 1
    let d62 = rng.matrix(6, 2);
    let s62 = SMatrix::<f64, 6, 2>::from_fn(|i, j| d62[(i, j)]);
    let qs = HouseholderQr::new(s62);
    let qd = HouseholderQr::new(d62.clone());
    let j: SMatrix<f64, 6, 4> = qs.q2();
    assert!(j.iter().zip(qd.q2().iter()).all(|(a, b)| a == b));
    assert!(
        (s62.transpose() * j).norm() < 1e-14,
        "Q2 spans the complement"
    );
    let r1: SMatrix<f64, 2, 2> = qs.r1();
    assert!(r1.iter().zip(qd.r1().iter()).all(|(a, b)| a == b));
    let d52 = rng.matrix(5, 2);
    check_qr(&d52, "5x2");
    let s52 = SMatrix::<f64, 5, 2>::from_fn(|i, j| d52[(i, j)]);
    let q2: SMatrix<f64, 5, 3> = HouseholderQr::new(s52).q2();
    assert!((s52.transpose() * q2).norm() < 1e-14);
    let s41 = SMatrix::<f64, 4, 1>::new(0.0, 3.0, 0.0, -4.0);
    let qr = HouseholderQr::new(s41);
    assert_eq!(qr.r1()[(0, 0)], 5.0);
    let q2: SMatrix<f64, 4, 3> = qr.q2();
    assert!((s41.transpose() * q2).norm() < 1e-15);
}

/// `||Q^T Q - I|| + ||Q1 R1 - M||`, written once for any sizes with the
/// one allocator bound of the QR.
fn qr_defect<R: Dim, C: Dim>(m: OMatrix<f64, R, C>) -> f64
where
    DefaultAllocator: QrAllocator<R, C>,
{
    let qr = HouseholderQr::new(m.clone());
    let q = qr.q();
    let (rows, _) = q.shape_generic();
    let id = OMatrix::<f64, R, R>::identity_generic(rows, rows);
    (q.transpose() * &q - id).norm() + (qr.q1() * qr.r1() - m).norm()
}

#[test]
fn qr_generic_caller() {
    let mut rng = XorShift(77);
    let d = rng.matrix(6, 2);
    assert!(qr_defect(SMatrix::<f64, 6, 2>::from_fn(|i, j| d[(i, j)])) < 1e-14);
    assert!(qr_defect(d) < 1e-14);
}

#[test]
fn qr_degenerate_cases() {
    // no constraints: Q = I, R1 empty
    let qr = HouseholderQr::new(DMatrix::<f64>::zeros(4, 0));
    assert_eq!(qr.q(), DMatrix::<f64>::identity(4, 4));
    assert_eq!(qr.q2(), DMatrix::<f64>::identity(4, 4));
    // a zero column: zero pivot, the solves refuse, Q stays orthogonal
    let m = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 2.0, 0.0, 2.0, 0.0]);
    let qr = HouseholderQr::new(m.clone());
    assert_eq!(qr.r1_diagonal()[1], 0.0);
    assert_eq!(qr.diagonal_ratio(), 0.0);
    let q = qr.q();
    assert!((q.transpose() * &q - DMatrix::<f64>::identity(3, 3)).norm() < 1e-14);
    let mut b = DMatrix::from_element(2, 1, 1.0);
    assert!(!qr.solve_r1_mut(&mut b));
    assert_eq!(b, DMatrix::from_element(2, 1, 1.0));
    assert!(qr.solve_least_squares(&m, 1e-12).is_none());
}

#[test]
fn real_schur_reconstructs_and_has_quasi_triangular_blocks() {
    use mbs_numerics::linalg::RealSchur;
    let mut rng = XorShift(31337);
    for n in [1usize, 2, 3, 5, 8, 12] {
        let a = rng.matrix(n, n);
        let s = RealSchur::new(&a).unwrap();
        let (u, t) = (s.u(), s.t());
        assert!((u.transpose() * u - DMatrix::<f64>::identity(n, n)).norm() < 1e-13);
        assert!(rel_diff(&(u * t * u.transpose()), &a) < 1e-13, "n = {n}");
        // blocks tile the diagonal, entries below them vanish
        let mut next = 0;
        for (k, size) in s.blocks() {
            assert_eq!(k, next);
            assert!(size == 1 || size == 2);
            next = k + size;
            for i in k + size..n {
                for j in k..k + size {
                    assert!(t[(i, j)].abs() <= 1e-14 * a.norm(), "T[{i}, {j}]");
                }
            }
        }
        assert_eq!(next, n);
        // eigenvalues against faer's
        let mut mine: Vec<(f64, f64)> = s.eigenvalues().iter().map(|z| (z.re, z.im)).collect();
        mine.sort_by(|x, y| x.partial_cmp(y).unwrap());
        let theirs = common::eigs_faer(&a);
        for (x, y) in mine.iter().zip(&theirs) {
            assert!(
                (x.0 - y.0).abs() + (x.1 - y.1).abs() < 1e-10,
                "{mine:?} vs {theirs:?}"
            );
        }
        let max_re = theirs.iter().map(|z| z.0).fold(f64::NEG_INFINITY, f64::max);
        assert!((s.max_real_eigenvalue() - max_re).abs() < 1e-10);
    }
}

#[test]
fn gauss_jordan_inverse_against_nalgebra() {
    use mbs_numerics::linalg::invert_in_place;
    let mut rng = XorShift(4242);
    for n in [1usize, 2, 4, 7, 16, 24] {
        let a = rng.matrix(n, n) + DMatrix::<f64>::identity(n, n) * 0.5;
        let mut inv = a.clone();
        let log_det = invert_in_place(&mut inv).unwrap();
        let reference = a.clone().try_inverse().unwrap();
        assert!(rel_diff(&inv, &reference) < 1e-12, "n = {n}");
        let det = a.clone().lu().determinant();
        assert!(
            (log_det - det.abs().ln()).abs() < 1e-12 * n as f64,
            "n = {n}"
        );
    }
    // a zero leading entry needs the row interchange
    let mut m = SMatrix::<f64, 2, 2>::new(0.0, 2.0, 4.0, 1.0);
    let log_det = invert_in_place(&mut m).unwrap();
    assert!((log_det - 8f64.ln()).abs() < 1e-15);
    assert!((m - SMatrix::<f64, 2, 2>::new(-0.125, 0.25, 0.5, 0.0)).norm() < 1e-15);
    let mut singular = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0);
    assert!(invert_in_place(&mut singular).is_none());
}
