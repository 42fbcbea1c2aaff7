//! The size-generic solvers on stack matrices (`SMatrix`): against SciPy's
//! solutions, closed forms and the same solvers on `DMatrix`; the warm
//! start of the CARE from the solution of a perturbed system.

#[path = "riccati_common.rs"]
mod common;

use common::{max_real_eig_faer, min_sym_eig, parse_cases, rel_diff, Case, XorShift};
use mbs_numerics::linalg::{CholeskyFactor, SquareAllocator, SquareDim};
use mbs_numerics::riccati::{
    care, care_residual, care_warm, dre_backward, dre_backward_grid, dre_step_back,
    lyapunov_kronecker, solve_lyapunov, CareOptions, CareStart, DreOptions, RiccatiAllocator,
    RiccatiError, StateDim,
};
use nalgebra::allocator::Allocator;
use nalgebra::storage::Storage;
use nalgebra::{Const, DMatrix, DefaultAllocator, Dim, DimName, Dyn, Matrix, OMatrix, SMatrix};

const LYAP: &str = include_str!("../testdata/riccati/lyapunov.txt");
const RANDOM: &str = include_str!("../testdata/riccati/random_care.txt");
const DRE: &str = include_str!("../testdata/riccati/dre.txt");

// Generic code over `Const<N>` with allocator bounds must name its
// matrices `OMatrix<f64, Const<N>, ..>`: under the where-clauses the
// compiler does not see that their storage is `SMatrix`'s `ArrayStorage`.
fn fixed<R: DimName, C: DimName>(m: &DMatrix<f64>) -> OMatrix<f64, R, C>
where
    DefaultAllocator: Allocator<R, C>,
{
    assert_eq!(m.shape(), (R::DIM, C::DIM));
    OMatrix::from_fn(|i, j| m[(i, j)])
}

fn dynamic<R: Dim, C: Dim, S: Storage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

fn case(cases: &[Case], name: &str) -> Case {
    cases.iter().find(|c| c.name == name).unwrap().clone()
}

/// Bartels-Stewart on `SMatrix<N, N>` against SciPy and against `DMatrix`.
fn lyapunov_case<const N: usize>(c: &Case)
where
    Const<N>: SquareDim,
    DefaultAllocator: SquareAllocator<Const<N>>,
{
    let (a, q) = (
        fixed::<Const<N>, Const<N>>(c.m("A")),
        fixed::<Const<N>, Const<N>>(c.m("Q")),
    );
    let x = solve_lyapunov(&a, &q).unwrap();
    let res = (a.transpose() * &x + &x * &a + &q).norm() / (2.0 * a.norm() * x.norm() + q.norm());
    let d_scipy = rel_diff(&dynamic(&x), c.m("X_scipy"));
    let d_dyn = rel_diff(
        &dynamic(&x),
        &solve_lyapunov::<Dyn>(c.m("A"), c.m("Q")).unwrap(),
    );
    println!(
        "{}: residual {res:.2e}, rel.diff SciPy {d_scipy:.2e}, fixed vs dynamic {d_dyn:.2e}",
        c.name
    );
    assert!(res < 1e-14, "{}: residual {res:e}", c.name);
    assert!(d_scipy < 1e-10, "{}: SciPy {d_scipy:e}", c.name);
    assert!(d_dyn < 1e-13, "{}: fixed vs dynamic {d_dyn:e}", c.name);
    assert_eq!(x, x.transpose());
}

#[test]
fn lyapunov_fixed_sizes_against_scipy() {
    let cases = parse_cases(LYAP);
    lyapunov_case::<1>(&case(&cases, "lyap00_n1"));
    lyapunov_case::<2>(&case(&cases, "lyap01_n2"));
    lyapunov_case::<3>(&case(&cases, "lyap02_n3"));
    lyapunov_case::<5>(&case(&cases, "lyap03_n5"));
    lyapunov_case::<8>(&case(&cases, "lyap04_n8"));
    lyapunov_case::<12>(&case(&cases, "lyap05_n12"));
    lyapunov_case::<16>(&case(&cases, "lyap06_n16"));
}

#[test]
fn lyapunov_closed_forms() {
    // scalar: 2 a x + q = 0
    let x = solve_lyapunov(
        &SMatrix::<f64, 1, 1>::new(-2.0),
        &SMatrix::<f64, 1, 1>::new(3.0),
    );
    assert_eq!(x.unwrap()[(0, 0)], 0.75);
    // diagonal A: x_ij = -q_ij / (a_i + a_j)
    let av = [-1.0, -2.0, -3.5, -0.25];
    let a = SMatrix::<f64, 4, 4>::from_diagonal(&av.into());
    let mut rng = XorShift(5);
    let c = fixed::<Const<4>, Const<4>>(&rng.matrix(4, 4));
    let q = c + c.transpose();
    let x = solve_lyapunov(&a, &q).unwrap();
    let exact = SMatrix::<f64, 4, 4>::from_fn(|i, j| -q[(i, j)] / (av[i] + av[j]));
    assert!((x - exact).norm() <= 1e-15 * exact.norm());
    // a complex pair (a 2 x 2 Schur block) and a real eigenvalue,
    // A = alpha I + beta J on the first two coordinates: X = blockdiag(
    // -1/(2 alpha) I, -1/(2 gamma)) for Q = I, rotated by an orthogonal V.
    let (alpha, beta, gamma) = (-0.3, 2.0, -1.5);
    let a0 = SMatrix::<f64, 3, 3>::new(alpha, beta, 0.0, -beta, alpha, 0.0, 0.0, 0.0, gamma);
    let x0 =
        SMatrix::<f64, 3, 3>::from_diagonal(&[-0.5 / alpha, -0.5 / alpha, -0.5 / gamma].into());
    let v =
        mbs_numerics::linalg::HouseholderQr::new(fixed::<Const<3>, Const<3>>(&rng.matrix(3, 3)))
            .q();
    let (a, exact) = (v * a0 * v.transpose(), v * x0 * v.transpose());
    let x = solve_lyapunov(&a, &SMatrix::<f64, 3, 3>::identity()).unwrap();
    assert!((x - exact).norm() <= 1e-14 * exact.norm(), "{x} vs {exact}");
    // unstable but uniquely solvable, and a non-symmetric Q: as the Kronecker form
    let a = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 0.0, -3.0);
    let q = SMatrix::<f64, 2, 2>::new(1.0, 0.5, -0.2, 2.0);
    let x = solve_lyapunov(&a, &q).unwrap();
    let xk = lyapunov_kronecker(&dynamic(&a), &dynamic(&q)).unwrap();
    assert!(rel_diff(&dynamic(&x), &xk) < 1e-14);
    assert!((a.transpose() * x + x * a + q).norm() < 1e-14);
}

#[test]
fn lyapunov_refusals() {
    let q = SMatrix::<f64, 2, 2>::identity();
    for a in [
        SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, -1.0), // lambda_1 + lambda_2 = 0
        SMatrix::<f64, 2, 2>::new(0.0, 1.0, -1.0, 0.0), // +-i: lambda + conj(lambda) = 0
        SMatrix::<f64, 2, 2>::zeros(),
    ] {
        assert!(matches!(
            solve_lyapunov(&a, &q),
            Err(RiccatiError::LyapunovSingular)
        ));
    }
    let a = SMatrix::<f64, 2, 2>::new(-1.0, 0.0, 0.0, -2.0);
    let mut qn = q;
    qn[(1, 0)] = f64::NAN;
    assert!(matches!(
        solve_lyapunov(&a, &qn),
        Err(RiccatiError::NonFinite { what: "Q" })
    ));
    assert!(matches!(
        solve_lyapunov(
            &DMatrix::<f64>::identity(2, 2),
            &DMatrix::<f64>::identity(3, 3)
        ),
        Err(RiccatiError::DimensionMismatch { what: "Q", .. })
    ));
}

/// The CARE on `SMatrix<N, N>`, `SMatrix<N, M>` against SciPy and `DMatrix`.
fn care_case<const N: usize, const M: usize>(c: &Case)
where
    Const<N>: StateDim,
    Const<M>: SquareDim,
    DefaultAllocator: RiccatiAllocator<Const<N>, Const<M>>,
{
    let a = fixed::<Const<N>, Const<N>>(c.m("A"));
    let b = fixed::<Const<N>, Const<M>>(c.m("B"));
    let q = fixed::<Const<N>, Const<N>>(c.m("Q"));
    let r = fixed::<Const<M>, Const<M>>(c.m("R"));
    let s = c.opt("S").map(fixed::<Const<N>, Const<M>>);
    let sol = care(&a, &b, &q, &r, s.as_ref()).unwrap();
    let d_scipy = rel_diff(&dynamic(&sol.p), c.m("X_scipy"));
    // (the turbofish: the where-clauses above would otherwise steer inference to Const)
    let dyn_sol = care::<Dyn, Dyn>(c.m("A"), c.m("B"), c.m("Q"), c.m("R"), c.opt("S")).unwrap();
    let d_dyn = rel_diff(&dynamic(&sol.p), &dyn_sol.p);
    let (_, res) = care_residual(&a, &b, &q, &r, s.as_ref(), &sol.p);
    println!(
        "{}: residual {res:.2e}, rel.diff SciPy {d_scipy:.2e}, fixed vs dynamic {d_dyn:.2e}",
        c.name
    );
    assert!(res < 1e-10 && sol.residual_rel < 1e-10, "{}", c.name);
    assert!(d_scipy < 1e-8, "{}: SciPy {d_scipy:e}", c.name);
    assert!(d_dyn < 1e-12, "{}: fixed vs dynamic {d_dyn:e}", c.name);
    assert!(rel_diff(&dynamic(&sol.k), &dyn_sol.k) < 1e-12);
    assert_eq!(sol.closed_loop, &a - &b * &sol.k);
    assert!(max_real_eig_faer(&dynamic(&sol.closed_loop)) < 0.0);
    assert!(min_sym_eig(&dynamic(&sol.p)) > 0.0);
}

#[test]
fn care_fixed_sizes_against_scipy() {
    let cases = parse_cases(RANDOM);
    care_case::<6, 3>(&case(&cases, "rand08_n6_m3"));
    care_case::<6, 3>(&case(&cases, "rand09_n6_m3_s"));
    care_case::<8, 3>(&case(&cases, "rand10_n8_m3"));
    care_case::<8, 3>(&case(&cases, "rand11_n8_m3_s"));
    care_case::<12, 3>(&case(&cases, "rand14_n12_m3"));
    care_case::<12, 3>(&case(&cases, "rand15_n12_m3_s"));
}

#[test]
fn care_diagonal_closed_form() {
    // A, Q, R diagonal, B = I: scalar CAREs 2 a p - p^2 / r + q = 0,
    // p = r (a + sqrt(a^2 + q / r))
    let (av, qv, rv) = (
        [1.0, -2.0, 0.5, 0.0],
        [1.0, 3.0, 0.0, 2.0],
        [1.0, 0.5, 2.0, 4.0],
    );
    let a = SMatrix::<f64, 4, 4>::from_diagonal(&av.into());
    let q = SMatrix::<f64, 4, 4>::from_diagonal(&qv.into());
    let r = SMatrix::<f64, 4, 4>::from_diagonal(&rv.into());
    let sol = care(&a, &SMatrix::<f64, 4, 4>::identity(), &q, &r, None).unwrap();
    let exact = SMatrix::<f64, 4, 4>::from_fn(|i, j| {
        if i == j {
            rv[i] * (av[i] + (av[i] * av[i] + qv[i] / rv[i]).sqrt())
        } else {
            0.0
        }
    });
    assert!((sol.p - exact).norm() <= 1e-14 * exact.norm(), "{}", sol.p);
    // scalar
    let sol = care(
        &SMatrix::<f64, 1, 1>::new(1.0),
        &SMatrix::<f64, 1, 1>::new(1.0),
        &SMatrix::<f64, 1, 1>::new(0.0),
        &SMatrix::<f64, 1, 1>::new(1.0),
        None,
    )
    .unwrap();
    assert!((sol.p[(0, 0)] - 2.0).abs() < 1e-14);
    assert!((sol.closed_loop_eigs().unwrap()[0].re + 1.0).abs() < 1e-14);
}

type System<const N: usize, const M: usize> = (
    OMatrix<f64, Const<N>, Const<N>>,
    OMatrix<f64, Const<N>, Const<M>>,
    OMatrix<f64, Const<N>, Const<N>>,
    OMatrix<f64, Const<M>, Const<M>>,
);

/// A generic stabilisable system: random `A`, `B`, `Q = C^T C + I / 10`, `R = I`.
fn random_system<const N: usize, const M: usize>(seed: u64) -> System<N, M>
where
    Const<N>: StateDim,
    Const<M>: SquareDim,
    DefaultAllocator: RiccatiAllocator<Const<N>, Const<M>>,
{
    let mut rng = XorShift(seed);
    let c = fixed::<Const<N>, Const<N>>(&rng.matrix(N, N));
    (
        fixed(&rng.matrix(N, N)),
        fixed(&rng.matrix(N, M)),
        c.transpose() * &c + OMatrix::<f64, Const<N>, Const<N>>::identity() * 0.1,
        OMatrix::<f64, Const<M>, Const<M>>::identity(),
    )
}

#[test]
fn care_reduced_variants_fixed_equals_dynamic() {
    fn check<const N: usize, const M: usize>(seed: u64)
    where
        Const<N>: StateDim,
        Const<M>: SquareDim,
        DefaultAllocator: RiccatiAllocator<Const<N>, Const<M>>,
    {
        let (a, b, q, r) = random_system::<N, M>(seed);
        let sol = care(&a, &b, &q, &r, None).unwrap();
        let dyn_sol =
            care::<Dyn, Dyn>(&dynamic(&a), &dynamic(&b), &dynamic(&q), &dynamic(&r), None).unwrap();
        println!("{N} x {M}: residual {:.2e}", sol.residual_rel);
        assert!(sol.residual_rel < 1e-13);
        assert!(rel_diff(&dynamic(&sol.p), &dyn_sol.p) < 1e-12);
        assert!(max_real_eig_faer(&dynamic(&sol.closed_loop)) < 0.0);
    }
    check::<6, 2>(11);
    check::<8, 2>(12);
    check::<8, 3>(13);
    check::<12, 3>(14);
}

/// Warm start from the solution of `A + delta E` (entries of `E` in [-1, 1)).
fn warm_case<const N: usize, const M: usize>(seed: u64, delta: f64)
where
    Const<N>: StateDim,
    Const<M>: SquareDim,
    DefaultAllocator: RiccatiAllocator<Const<N>, Const<M>>,
{
    let (a, b, q, r) = random_system::<N, M>(seed);
    let e = fixed::<Const<N>, Const<N>>(&XorShift(seed + 1).matrix(N, N));
    let cold = care(&a, &b, &q, &r, None).unwrap();
    let nearby = care(&(&a + e * delta), &b, &q, &r, None).unwrap();
    // To working precision (no tolerance on the predicted error).
    let full = CareOptions {
        warm_tol: 0.0,
        ..CareOptions::default()
    };
    let warm = care_warm(&a, &b, &q, &r, None, &nearby.p, &full).unwrap();
    println!(
        "{N} x {M}, delta {delta:.0e}: {} Newton steps on {} Schur forms, residual {:.2e} (cold {:.2e}, {} sign steps)",
        warm.newton_steps, warm.schur_forms, warm.residual_rel, cold.residual_rel, cold.sign_iterations
    );
    assert_eq!(warm.start, CareStart::Warm);
    assert_eq!(warm.sign_iterations, 0);
    assert!(warm.newton_steps <= 6, "{} steps", warm.newton_steps);
    assert!(warm.schur_forms <= 2, "{} Schur forms", warm.schur_forms);
    assert!(warm.residual_rel <= 4.0 * cold.residual_rel.max(f64::EPSILON));
    assert!((&warm.p - &cold.p).norm() <= 1e-13 * cold.p.norm());
    // The default stops once the next step is predicted below 1e-11 ||P||.
    let quick = care_warm(&a, &b, &q, &r, None, &nearby.p, &CareOptions::default()).unwrap();
    let err = (&quick.p - &cold.p).norm() / cold.p.norm();
    println!(
        "  default: {} steps on {} Schur forms, error of P {err:.1e}",
        quick.newton_steps, quick.schur_forms
    );
    assert!(quick.newton_steps <= warm.newton_steps);
    assert!(err <= 1e-10, "{err:.2e}");
}

#[test]
fn warm_start_from_a_perturbed_system() {
    for delta in [1e-3, 1e-5] {
        warm_case::<6, 2>(21, delta);
        warm_case::<8, 3>(22, delta);
        warm_case::<12, 3>(23, delta);
    }
    // the solution itself: nothing left to do
    let (a, b, q, r) = random_system::<8, 3>(22);
    let cold = care(&a, &b, &q, &r, None).unwrap();
    let again = care_warm(&a, &b, &q, &r, None, &cold.p, &CareOptions::default()).unwrap();
    assert_eq!(again.start, CareStart::Warm);
    assert!(again.newton_steps <= 1);
}

#[test]
fn warm_start_that_does_not_stabilise_falls_back() {
    let (a, b, q, r) = random_system::<8, 3>(24);
    assert!(
        max_real_eig_faer(&dynamic(&a)) > 0.0,
        "test needs an unstable A"
    );
    let cold = care(&a, &b, &q, &r, None).unwrap();
    // P0 = 0 leaves the unstable A as the closed loop
    let sol = care_warm(
        &a,
        &b,
        &q,
        &r,
        None,
        &SMatrix::zeros(),
        &CareOptions::default(),
    )
    .unwrap();
    assert_eq!(sol.start, CareStart::SignFunction);
    assert!(sol.sign_iterations > 0);
    assert!((sol.p - cold.p).norm() <= 1e-13 * cold.p.norm());
    let mut bad = cold.p;
    bad[(0, 0)] = f64::NAN;
    assert!(matches!(
        care_warm(&a, &b, &q, &r, None, &bad, &CareOptions::default()),
        Err(RiccatiError::NonFinite { what: "P0" })
    ));
}

#[test]
fn dre_fixed_sizes() {
    // scalar closed form: p(tau) = (a + beta tanh(beta tau + c)) / g
    let (a, b, q, r, pf): (f64, f64, f64, f64, f64) = (0.5, 1.0, 1.0, 2.0, 0.3);
    let g = b * b / r;
    let beta = (a * a + g * q).sqrt();
    let c = ((g * pf - a) / beta).atanh();
    let (dt, n) = (0.05, 200);
    let tf = dt * n as f64;
    let sol = dre_backward(
        |_| (SMatrix::<f64, 1, 1>::new(a), SMatrix::<f64, 1, 1>::new(b)),
        &SMatrix::<f64, 1, 1>::new(q),
        &SMatrix::<f64, 1, 1>::new(r),
        &SMatrix::<f64, 1, 1>::new(pf),
        0.0,
        dt,
        n,
        &DreOptions::default(),
    )
    .unwrap();
    for (k, t) in sol.t.iter().enumerate() {
        let p = (a + beta * (beta * (tf - t) + c).tanh()) / g;
        assert!((sol.p[k][(0, 0)] - p).abs() <= 1e-12 * p);
    }

    // the time-varying case against solve_ivp (as in riccati_dre.rs)
    let cases = parse_cases(DRE);
    let setup = &cases[0];
    let coeffs = |t: f64| {
        let a = SMatrix::<f64, 3, 3>::new(
            0.0,
            1.0,
            0.0,
            -2.0 - t.sin(),
            -0.3,
            0.5,
            0.2 * (2.0 * t).cos(),
            0.0,
            -1.0,
        );
        let b = SMatrix::<f64, 3, 1>::new(0.0, 1.0 + 0.5 * t.cos(), 0.3);
        (a, b)
    };
    let (q, r, pf) = (
        fixed::<Const<3>, Const<3>>(setup.m("Q")),
        fixed::<Const<1>, Const<1>>(setup.m("R")),
        fixed::<Const<3>, Const<3>>(setup.m("Pf")),
    );
    let (t0, tf) = (setup.s("t0"), setup.s("tf"));
    let n = 8;
    let dt = (tf - t0) / n as f64;
    let opts = DreOptions {
        substeps: 400,
        store_p: true,
    };
    let sol = dre_backward(coeffs, &q, &r, &pf, t0, dt, n, &opts).unwrap();
    for c in &cases[1..] {
        let k = ((c.s("t") - t0) / dt).round() as usize;
        assert!(
            rel_diff(&dynamic(&sol.p[k]), c.m("P")) < 1e-6,
            "t = {}",
            c.s("t")
        );
    }
    // gains K = R^{-1} B^T P on the grid
    for (k, t) in sol.t.iter().enumerate() {
        let (_, bk) = coeffs(*t);
        let gain = r.try_inverse().unwrap() * bk.transpose() * sol.p[k];
        assert!((sol.k[k] - gain).norm() <= 1e-14 * gain.norm().max(1.0));
    }

    // grid form on SMatrix equals the grid form on DMatrix, and its last
    // interval is one dre_step_back
    let m = 50;
    let h = (tf - t0) / m as f64;
    let (av, bv): (Vec<_>, Vec<_>) = (0..=m).map(|k| coeffs(t0 + k as f64 * h)).unzip();
    let fixed_sol =
        dre_backward_grid(&av, &bv, &q, &r, &pf, t0, h, &DreOptions::default()).unwrap();
    let (ad, bd): (Vec<_>, Vec<_>) = av
        .iter()
        .zip(&bv)
        .map(|(a, b)| (dynamic(a), dynamic(b)))
        .unzip();
    let dyn_sol = dre_backward_grid(
        &ad,
        &bd,
        &dynamic(&q),
        &dynamic(&r),
        &dynamic(&pf),
        t0,
        h,
        &DreOptions::default(),
    )
    .unwrap();
    for (pf_k, pd_k) in fixed_sol.p.iter().zip(&dyn_sol.p) {
        assert!(rel_diff(&dynamic(pf_k), pd_k) < 1e-13);
    }
    let one = dre_step_back(
        &((av[m - 1] + av[m]) * 0.5),
        &((bv[m - 1] + bv[m]) * 0.5),
        &q,
        &CholeskyFactor::new(&r).unwrap(),
        &pf,
        h,
        1,
    )
    .unwrap();
    assert_eq!(one, fixed_sol.p[m - 1]);
}
