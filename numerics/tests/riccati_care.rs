//! CARE solver tests: CAREX benchmark examples (analytic solutions where
//! known, SciPy otherwise), seeded random problems with cross terms
//! against SciPy, and the refusals for problems without a stabilising
//! solution or with invalid data.

#[path = "riccati_common.rs"]
mod common;

use common::{max_real_eig_faer, min_sym_eig, parse_cases, rel_diff, Case};
use mbs_numerics::riccati::{care, care_residual, care_with_options, CareOptions, RiccatiError};
use nalgebra::{dmatrix, DMatrix};

const CAREX: &str = include_str!("../testdata/riccati/carex.txt");
const RANDOM: &str = include_str!("../testdata/riccati/random_care.txt");

/// Checks every solution must pass: symmetric, PSD (unless Q indefinite),
/// closed-loop stable (eigenvalues by faer, independent of the solver).
fn check_solution(name: &str, c: &Case, p: &DMatrix<f64>, k: &DMatrix<f64>, psd: bool) {
    let a = c.m("A");
    let b = c.m("B");
    assert!(
        (p - p.transpose()).norm() <= 1e-14 * p.norm(),
        "{name}: P not symmetric"
    );
    if psd {
        assert!(
            min_sym_eig(p) >= -1e-9 * p.norm(),
            "{name}: P not PSD, min eig {}",
            min_sym_eig(p)
        );
    }
    let acl = a - b * k;
    let mr = max_real_eig_faer(&acl);
    assert!(mr < 0.0, "{name}: closed loop not stable, max Re = {mr}");
}

/// Per-example accepted bounds (relative residual, relative distance to
/// SciPy's X). All examples get 1e-10 / 1e-8 (relative to the
/// norms, which hides the poor relative accuracy of small entries in
/// badly scaled examples such as 2.1), except:
/// * 2.2: R nearly singular (cond(R) ~ 4e8): R^{-1}, hence the quadratic
///   term and the residual itself, are only accurate to cond(R) eps ~ 1e-8;
/// * 2.8: closed-loop eigenvalues -5e-13 +- i (Hamiltonian eigenvalues that
///   close to the imaginary axis): the CARE condition number is ~1e12, so
///   two solutions with residual 1e-16 may differ by ~1e-4; only the
///   residual is a meaningful check here;
fn bounds(name: &str) -> (f64, f64) {
    match name {
        "2.2" => (1e-7, 1e-6),
        "2.8" => (1e-10, 1e-3),
        _ => (1e-10, 1e-8),
    }
}

fn indefinite_q(name: &str) -> bool {
    matches!(name, "1.3" | "1.4" | "2.5")
}

#[test]
fn carex_against_scipy() {
    let cases = parse_cases(CAREX);
    assert!(cases.len() >= 17);
    let mut worst_wellcond: f64 = 0.0;
    let mut worst_all: f64 = 0.0;
    println!("example  n   rel.residual  rel.diff(scipy)  sign-it  newton  scipy-res");
    for c in &cases {
        let opts = CareOptions {
            // CAREX 1.3, 1.4 (data as published) and 2.5 (on purpose) have an
            // indefinite Q.
            allow_indefinite_q: indefinite_q(&c.name),
            ..Default::default()
        };
        let sol = care_with_options(c.m("A"), c.m("B"), c.m("Q"), c.m("R"), None, &opts)
            .unwrap_or_else(|e| panic!("CAREX {}: {e}", c.name));
        let (_, res) = care_residual(c.m("A"), c.m("B"), c.m("Q"), c.m("R"), None, &sol.p);
        let d = rel_diff(&sol.p, c.m("X_scipy"));
        println!(
            "{:6} {:3}   {:10.2e}   {:10.2e}      {:3}     {:3}    {:9.2e}",
            c.name,
            c.m("A").nrows(),
            res,
            d,
            sol.sign_iterations,
            sol.newton_steps,
            c.s("scipy_rel_residual")
        );
        let (rb, db) = bounds(&c.name);
        assert!(res <= rb, "CAREX {}: residual {res:e} > {rb:e}", c.name);
        assert!(
            d <= db,
            "CAREX {}: distance to SciPy {d:e} > {db:e}",
            c.name
        );
        check_solution(&c.name, c, &sol.p, &sol.k, !indefinite_q(&c.name));
        worst_all = worst_all.max(res);
        if rb <= 1e-10 {
            worst_wellcond = worst_wellcond.max(res);
        }
    }
    println!("worst CAREX relative residual: {worst_all:.2e} (well-conditioned set: {worst_wellcond:.2e})");
}

fn carex_case(name: &str) -> Case {
    parse_cases(CAREX)
        .into_iter()
        .find(|c| c.name == name)
        .unwrap()
}

fn solve_case(c: &Case) -> DMatrix<f64> {
    let opts = CareOptions {
        allow_indefinite_q: indefinite_q(&c.name),
        ..Default::default()
    };
    care_with_options(c.m("A"), c.m("B"), c.m("Q"), c.m("R"), None, &opts)
        .unwrap()
        .p
}

#[test]
fn carex_analytic_solutions() {
    let s2 = 2f64.sqrt();
    let mut exact: Vec<(&str, DMatrix<f64>, f64)> = vec![
        ("1.1", dmatrix![2.0, 1.0; 1.0, 2.0], 1e-14),
        ("1.2", dmatrix![9.0, 6.0; 6.0, 4.0] * (1.0 + s2), 1e-13),
        ("2.5", dmatrix![2.0, 1.0; 1.0, 1.0], 1e-13),
    ];
    // 2.1, d = 1e-6
    let d: f64 = 1e-6;
    let s = (1.0 + d * d).sqrt();
    let t = 2.0 + s;
    exact.push((
        "2.1",
        dmatrix![(1.0 + s) / (d * d), 1.0 / t; 1.0 / t, (1.0 - d * d / (t * t)) / 4.0],
        1e-12,
    ));
    // 2.3, d = 1e6
    let d: f64 = 1e6;
    let s = (1.0 + 2.0 * d).sqrt();
    exact.push(("2.3", dmatrix![s / d, 1.0; 1.0, s], 1e-12));
    // 2.4, d = 1e-7
    let d: f64 = 1e-7;
    let d1 = d + 1.0;
    let x1 = (2.0 * d1 + (2.0 * d1 * d1 + 2.0).sqrt() + s2 * d) / 2.0;
    let x2 = x1 / (x1 - d1);
    // closed-loop eigenvalue -sqrt(2) d: CARE condition ~ 1/d, so only
    // ~ 1e7 eps is attainable (SciPy: 5e-11)
    exact.push(("2.4", dmatrix![x1, x2; x2, x1], 1e-9));
    // 2.6, d = 1e3: C = I - 2/3 ones is orthogonal and symmetric and
    // diagonalises A = d C diag(1,2,3) C, G = I/d, Q = C diag(1/d,1,d) C;
    // each scalar CARE 2 a x - g x^2 + q = 0 has x = (a + sqrt(a^2 + g q)) / g.
    let d: f64 = 1e3;
    let c = DMatrix::<f64>::identity(3, 3) - DMatrix::from_element(3, 3, 2.0 / 3.0);
    let (av, qv) = ([d, 2.0 * d, 3.0 * d], [1.0 / d, 1.0, d]);
    let g = 1.0 / d;
    let xd = DMatrix::from_fn(3, 3, |i, j| {
        if i == j {
            (av[i] + (av[i] * av[i] + g * qv[i]).sqrt()) / g
        } else {
            0.0
        }
    });
    // eigenvalues of X from 1e-3 to 6e6 (SciPy: 7e-10)
    exact.push(("2.6", &c * xd * &c, 1e-8));
    // 3.2, n = 12: symmetric circulant A (eigenvalues -2 + 2 cos(2 pi k/n)),
    // G = Q = I: X is circulant with eigenvalues a_k + sqrt(a_k^2 + 1).
    let n = 12;
    let xk: Vec<f64> = (0..n)
        .map(|k| {
            let ak = -2.0 + 2.0 * (2.0 * std::f64::consts::PI * k as f64 / n as f64).cos();
            ak + (ak * ak + 1.0).sqrt()
        })
        .collect();
    let x32 = DMatrix::from_fn(n, n, |i, j| {
        (0..n)
            .map(|k| {
                xk[k]
                    * (2.0 * std::f64::consts::PI * k as f64 * (i as f64 - j as f64) / n as f64)
                        .cos()
            })
            .sum::<f64>()
            / n as f64
    });
    exact.push(("3.2", x32, 1e-13));

    for (name, x, tol) in &exact {
        let p = solve_case(&carex_case(name));
        let d = rel_diff(&p, x);
        println!("CAREX {name}: ||P - X_exact|| / ||X_exact|| = {d:.2e}");
        assert!(d <= *tol, "CAREX {name}: {d:e} > {tol:e}");
    }

    // 4.1 (chain of 12 integrators, Q0 = R = 1): only X(1, n) = sqrt(Q0 R)
    // is known in closed form.
    let p = solve_case(&carex_case("4.1"));
    let e = (p[(0, 11)] - 1.0).abs();
    println!("CAREX 4.1: |X(1,n) - 1| = {e:.2e}");
    assert!(e < 1e-8);
    assert!((p[(11, 0)] - 1.0).abs() < 1e-8);
}

#[test]
fn carex_2_5_boundary_case_is_refused() {
    // CAREX 2.5 at eps = 0: X = [2 1; 1 1] solves the CARE but A - G X has
    // eigenvalues +-i, so there is no stabilising solution.
    let a = dmatrix![3.0, 1.0; 4.0, 2.0];
    let b = dmatrix![1.0; 1.0];
    let q = dmatrix![-11.0, -5.0; -5.0, -2.0];
    let opts = CareOptions {
        allow_indefinite_q: true,
        ..Default::default()
    };
    expect_no_stabilising(care_with_options(&a, &b, &q, &dmatrix![1.0], None, &opts));
    // and without the option the indefinite Q is refused first
    assert!(matches!(
        care(&a, &b, &q, &dmatrix![1.0], None),
        Err(RiccatiError::QNotPositiveSemidefinite { .. })
    ));
}

#[test]
fn random_cases_against_scipy() {
    let cases = parse_cases(RANDOM);
    assert!(cases.len() >= 16);
    let mut worst: f64 = 0.0;
    for c in &cases {
        let sol = care(c.m("A"), c.m("B"), c.m("Q"), c.m("R"), c.opt("S"))
            .unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let d = rel_diff(&sol.p, c.m("X_scipy"));
        println!(
            "{:18} residual {:9.2e}  rel.diff(scipy) {:9.2e}",
            c.name, sol.residual_rel, d
        );
        assert!(sol.residual_rel < 1e-10, "{}", c.name);
        assert!(d < 1e-8, "{}: {d:e}", c.name);
        // gain K = R^{-1}(B^T P + S^T) from SciPy's X
        let mut bps = c.m("B").transpose() * c.m("X_scipy");
        if let Some(s) = c.opt("S") {
            bps += s.transpose();
        }
        let k_ref = c.m("R").clone().lu().solve(&bps).unwrap();
        assert!(rel_diff(&sol.k, &k_ref) < 1e-8, "{}: gain", c.name);
        check_solution(&c.name, c, &sol.p, &sol.k, true);
        worst = worst.max(sol.residual_rel);
    }
    println!("worst random-case relative residual: {worst:.2e}");
}

#[test]
fn scalar_closed_form() {
    // a p 2 - b^2 p^2 / r + q = 0  ->  p = r (a + sqrt(a^2 + b^2 q / r)) / b^2
    for &(a, b, q, r) in &[
        (1.0, 1.0, 1.0, 1.0),
        (-3.0, 0.5, 2.0, 0.1),
        (10.0, 2.0, 0.0, 3.0),
    ] {
        let sol = care(&dmatrix![a], &dmatrix![b], &dmatrix![q], &dmatrix![r], None).unwrap();
        let p = r * (a + (a * a + b * b * q / r).sqrt()) / (b * b);
        assert!(
            ((sol.p[(0, 0)] - p) / p.abs().max(1e-300)).abs() < 1e-13
                || (p == 0.0 && sol.p[(0, 0)].abs() < 1e-13)
        );
        assert!(
            (sol.closed_loop_eigs().unwrap()[0].re + (a * a + b * b * q / r).sqrt()).abs() < 1e-12
        );
    }
}

#[test]
fn cross_term_equals_transformed_problem() {
    // A CARE with S equals the S-free CARE for (A - B R^{-1} S^T, Q - S R^{-1} S^T),
    // with K = K_0 + R^{-1} S^T.
    let a = dmatrix![0.0, 1.0, 0.0; -2.0, 0.1, 1.0; 0.5, 0.0, -0.3];
    let b = dmatrix![0.0, 1.0; 1.0, 0.0; 0.3, 0.4];
    let q = dmatrix![3.0, 0.5, 0.0; 0.5, 2.0, 0.1; 0.0, 0.1, 1.0];
    let r = dmatrix![2.0, 0.3; 0.3, 1.0];
    let s = dmatrix![0.2, 0.1; -0.1, 0.3; 0.0, 0.2];
    let sol = care(&a, &b, &q, &r, Some(&s)).unwrap();
    let rinv_st = r.clone().lu().solve(&s.transpose()).unwrap();
    let sol0 = care(&(&a - &b * &rinv_st), &b, &(&q - &s * &rinv_st), &r, None).unwrap();
    assert!(rel_diff(&sol.p, &sol0.p) < 1e-12);
    assert!(rel_diff(&sol.k, &(&sol0.k + &rinv_st)) < 1e-12);
}

fn expect_no_stabilising(res: Result<mbs_numerics::riccati::CareSolution, RiccatiError>) {
    match res {
        Err(RiccatiError::HamiltonianImaginaryAxis { .. })
        | Err(RiccatiError::NoStabilisingSolution { .. }) => {}
        Err(e) => panic!("unexpected error kind: {e}"),
        Ok(s) => panic!(
            "expected a refusal, got P = {} with closed-loop eigenvalues {:?}",
            s.p,
            s.closed_loop_eigs()
        ),
    }
}

#[test]
fn refuses_uncontrollable_unstable_mode() {
    // mode x1' = x1 is not reachable from u
    let a = dmatrix![1.0, 0.0; 0.0, -1.0];
    let b = dmatrix![0.0; 1.0];
    let q = DMatrix::<f64>::identity(2, 2);
    let r = dmatrix![1.0];
    let err = care(&a, &b, &q, &r, None);
    expect_no_stabilising(err.clone());
    println!("{}", err.unwrap_err());
    // with a coupling the same mode becomes controllable and it works
    let a2 = dmatrix![1.0, 1.0; 0.0, -1.0];
    assert!(care(&a2, &b, &q, &r, None).is_ok());
}

#[test]
fn refuses_uncontrollable_marginal_modes() {
    // double integrator that the input does not reach (as the constraint
    // directions of the redundant-coordinate Maggi ODE)
    let a = dmatrix![0.0, 1.0, 0.0; 0.0, 0.0, 0.0; 0.0, 0.0, -1.0];
    let b = dmatrix![0.0; 0.0; 1.0];
    let q = DMatrix::<f64>::identity(3, 3);
    let r = dmatrix![1.0];
    let e = care(&a, &b, &q, &r, None);
    expect_no_stabilising(e.clone());
    let msg = e.unwrap_err().to_string();
    println!("{msg}");
    assert!(msg.contains("stabilisable"));
    // undamped oscillator without input
    let a = dmatrix![0.0, 1.0; -4.0, 0.0];
    let b = dmatrix![0.0; 0.0];
    let q = DMatrix::<f64>::identity(2, 2);
    expect_no_stabilising(care(&a, &b, &q, &dmatrix![1.0], None));
    // an integrator the input does not reach, unweighted
    let a = dmatrix![0.0, 0.0; 0.0, 1.0];
    let b = dmatrix![0.0; 1.0];
    let q = dmatrix![0.0, 0.0; 0.0, 1.0];
    expect_no_stabilising(care(&a, &b, &q, &dmatrix![1.0], None));
}

#[test]
fn refuses_undetectable_marginal_mode() {
    // double integrator with input but no state weight: the only PSD
    // solution is P = 0, which does not stabilise
    let a = dmatrix![0.0, 1.0; 0.0, 0.0];
    let b = dmatrix![0.0; 1.0];
    let q = DMatrix::<f64>::zeros(2, 2);
    expect_no_stabilising(care(&a, &b, &q, &dmatrix![1.0], None));
    // oscillator, input present, only velocity weighted: detectable -> fine
    let a = dmatrix![0.0, 1.0; -1.0, 0.0];
    let q = dmatrix![0.0, 0.0; 0.0, 1.0];
    let sol = care(&a, &b, &q, &dmatrix![1.0], None).unwrap();
    assert!(sol.closed_loop_eigs().unwrap().iter().all(|z| z.re < 0.0));
    // oscillator, input present, nothing weighted: marginal modes unobservable
    let q = DMatrix::<f64>::zeros(2, 2);
    expect_no_stabilising(care(&a, &b, &q, &dmatrix![1.0], None));
}

#[test]
fn unobservable_unstable_mode_is_fine() {
    // A = 1, Q = 0: stabilising solution P = 2 exists (closed loop -1)
    let sol = care(
        &dmatrix![1.0],
        &dmatrix![1.0],
        &dmatrix![0.0],
        &dmatrix![1.0],
        None,
    )
    .unwrap();
    assert!((sol.p[(0, 0)] - 2.0).abs() < 1e-13);
}

#[test]
fn refuses_invalid_data() {
    let a = dmatrix![0.0, 1.0; 0.0, 0.0];
    let b = dmatrix![0.0; 1.0];
    let q = DMatrix::<f64>::identity(2, 2);
    let r = dmatrix![1.0];
    assert!(matches!(
        care(&a, &b, &q, &dmatrix![0.0], None),
        Err(RiccatiError::RNotPositiveDefinite { .. })
    ));
    assert!(matches!(
        care(&a, &b, &q, &dmatrix![-1.0], None),
        Err(RiccatiError::RNotPositiveDefinite { .. })
    ));
    let b2 = dmatrix![0.0, 1.0; 1.0, 0.0];
    assert!(matches!(
        care(&a, &b2, &q, &dmatrix![1.0, 0.0; 0.5, 1.0], None),
        Err(RiccatiError::NotSymmetric { what: "R", .. })
    ));
    assert!(matches!(
        care(&a, &b2, &q, &dmatrix![1.0, 2.0; 2.0, 1.0], None),
        Err(RiccatiError::RNotPositiveDefinite { .. })
    ));
    assert!(matches!(
        care(&a, &b, &dmatrix![1.0, 0.0; 0.0, -1e-3], &r, None),
        Err(RiccatiError::QNotPositiveSemidefinite { .. })
    ));
    assert!(matches!(
        care(&a, &b, &dmatrix![1.0, 1.0; 0.0, 1.0], &r, None),
        Err(RiccatiError::NotSymmetric { what: "Q", .. })
    ));
    // Q PSD but Q - S R^{-1} S^T indefinite
    let s = dmatrix![0.0; 2.0];
    let e = care(&a, &b, &q, &r, Some(&s)).unwrap_err();
    assert!(matches!(e, RiccatiError::QNotPositiveSemidefinite { .. }));
    assert!(e.to_string().contains("Q - S R^-1 S^T"));
    assert!(matches!(
        care(&a, &dmatrix![0.0; 1.0; 0.0], &q, &r, None),
        Err(RiccatiError::DimensionMismatch { what: "B", .. })
    ));
    assert!(matches!(
        care(&a, &b, &q, &r, Some(&dmatrix![0.0, 1.0])),
        Err(RiccatiError::DimensionMismatch { what: "S", .. })
    ));
    let mut an = a.clone();
    an[(0, 1)] = f64::NAN;
    assert!(matches!(
        care(&an, &b, &q, &r, None),
        Err(RiccatiError::NonFinite { what: "A" })
    ));
    let mut qn = q.clone();
    qn[(1, 1)] = f64::INFINITY;
    assert!(matches!(
        care(&a, &b, &qn, &r, None),
        Err(RiccatiError::NonFinite { what: "Q" })
    ));
}
