//! Lyapunov solvers (Kronecker form and sign iteration) against SciPy's
//! `solve_continuous_lyapunov`, and the matrix sign function against a
//! matrix with known eigen-decomposition.

#[path = "riccati_common.rs"]
mod common;

use common::{parse_cases, rel_diff, XorShift};
use mbs_numerics::riccati::{
    lyapunov_kronecker, lyapunov_sign, matrix_sign, solve_lyapunov, RiccatiError, SignOptions,
};
use nalgebra::{dmatrix, DMatrix};

const LYAP: &str = include_str!("../testdata/riccati/lyapunov.txt");

#[test]
fn lyapunov_against_scipy() {
    let cases = parse_cases(LYAP);
    assert!(cases.len() >= 7);
    for c in &cases {
        let (a, q, x) = (c.m("A"), c.m("Q"), c.m("X_scipy"));
        let n = a.nrows();
        let xs = lyapunov_sign(a, q).unwrap();
        let ds = rel_diff(&xs, x);
        let res =
            (a.transpose() * &xs + &xs * a + q).norm() / (2.0 * (a.norm() * xs.norm()) + q.norm());
        println!("{}: sign rel.diff {ds:.2e}, residual {res:.2e}", c.name);
        assert!(ds < 1e-10, "{}: sign {ds:e}", c.name);
        assert!(res < 1e-13);
        if n <= 12 {
            let xk = lyapunov_kronecker(a, q).unwrap();
            let dk = rel_diff(&xk, x);
            println!("{}: kronecker rel.diff {dk:.2e}", c.name);
            assert!(dk < 1e-10, "{}: kronecker {dk:e}", c.name);
        }
        let xa = solve_lyapunov(a, q).unwrap();
        assert!(rel_diff(&xa, x) < 1e-10);
    }
}

#[test]
fn kronecker_handles_unstable_a_and_sign_refuses() {
    // A with eigenvalues 1 and -3: lambda_i + lambda_j != 0, unique solution
    let a = dmatrix![1.0, 2.0; 0.0, -3.0];
    let q = dmatrix![1.0, 0.0; 0.0, 1.0];
    let x = lyapunov_kronecker(&a, &q).unwrap();
    assert!((a.transpose() * &x + &x * &a + &q).norm() < 1e-14);
    assert!(matches!(
        lyapunov_sign(&a, &q),
        Err(RiccatiError::LyapunovSingular)
    ));
    // eigenvalues 1 and -1: singular
    let a = dmatrix![1.0, 0.0; 0.0, -1.0];
    assert!(matches!(
        lyapunov_kronecker(&a, &q),
        Err(RiccatiError::LyapunovSingular)
    ));
}

#[test]
fn sign_of_known_decomposition() {
    let mut rng = XorShift(0x9e3779b97f4a7c15);
    let n = 7;
    let t = rng.matrix(n, n) + DMatrix::<f64>::identity(n, n) * 3.0;
    let tinv = t.clone().try_inverse().unwrap();
    let lam: [f64; 7] = [-1e-3, -0.5, -20.0, -300.0, 0.01, 4.0, 1e3];
    let d = DMatrix::from_fn(n, n, |i, j| if i == j { lam[i] } else { 0.0 });
    let s_exact = DMatrix::from_fn(n, n, |i, j| if i == j { lam[i].signum() } else { 0.0 });
    let z = &t * d * &tinv;
    let s = matrix_sign(&z, &SignOptions::default()).unwrap();
    let expect = &t * s_exact * &tinv;
    let err = rel_diff(&s.sign, &expect);
    println!("sign: {} iterations, rel. error {err:.2e}", s.iterations);
    assert!(err < 1e-10);
    assert!(s.iterations < 30);
    // eigenvalues exactly on the imaginary axis: +-i
    let j = dmatrix![0.0, 1.0; -1.0, 0.0];
    assert!(matrix_sign(&j, &SignOptions::default()).is_err());
}
