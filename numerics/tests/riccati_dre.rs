//! Backward differential Riccati equation: closed-form scalar solution,
//! convergence to / invariance of the CARE solution, a time-varying case
//! against SciPy's `solve_ivp`, second-order convergence, and symmetry /
//! positive semidefiniteness on the whole grid.

#[path = "riccati_common.rs"]
mod common;

use common::{min_sym_eig, parse_cases, rel_diff};
use mbs_numerics::riccati::{care, dre_backward, dre_backward_grid, DreOptions, RiccatiError};
use nalgebra::{dmatrix, DMatrix};

const DRE: &str = include_str!("../testdata/riccati/dre.txt");

fn lti() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let a = dmatrix![0.0, 1.0, 0.0; 2.0, -0.1, 0.5; 0.0, 0.3, -1.0];
    let b = dmatrix![0.0, 0.0; 1.0, 0.0; 0.2, 1.0];
    let q = dmatrix![4.0, 0.0, 0.0; 0.0, 1.0, 0.0; 0.0, 0.0, 0.5];
    let r = dmatrix![1.0, 0.1; 0.1, 2.0];
    (a, b, q, r)
}

#[test]
fn scalar_tanh_closed_form() {
    // -p' = 2 a p - g p^2 + q, g = b^2 / r. In backward time tau = tf - t:
    // p(tau) = (a + beta tanh(beta tau + c)) / g, beta = sqrt(a^2 + g q),
    // tanh(c) = (g p_f - a) / beta.
    let (a, b, q, r, pf): (f64, f64, f64, f64, f64) = (0.5, 1.0, 1.0, 2.0, 0.3);
    let g = b * b / r;
    let beta = (a * a + g * q).sqrt();
    let c = ((g * pf - a) / beta).atanh();
    let (t0, dt, n) = (0.0, 0.05, 200);
    let tf = t0 + dt * n as f64;
    let sol = dre_backward(
        |_| (dmatrix![a], dmatrix![b]),
        &dmatrix![q],
        &dmatrix![r],
        &dmatrix![pf],
        t0,
        dt,
        n,
        &DreOptions::default(),
    )
    .unwrap();
    let mut worst: f64 = 0.0;
    for (k, t) in sol.t.iter().enumerate() {
        let p = (a + beta * (beta * (tf - t) + c).tanh()) / g;
        let e = (sol.p[k][(0, 0)] - p).abs() / p;
        worst = worst.max(e);
        let kk = b * p / r;
        assert!((sol.k[k][(0, 0)] - kk).abs() <= 1e-12 * kk);
    }
    println!("scalar DRE: worst relative error vs tanh solution {worst:.2e}");
    assert!(worst < 1e-12);
    // and the limit is the CARE solution (a + beta) / g
    assert!((sol.p[0][(0, 0)] - (a + beta) / g).abs() < 1e-6);
}

#[test]
fn converges_to_care_and_stays_there() {
    let (a, b, q, r) = lti();
    let care_sol = care(&a, &b, &q, &r, None).unwrap();
    let slowest = care_sol
        .closed_loop_eigs()
        .unwrap()
        .iter()
        .map(|z| -z.re)
        .fold(f64::INFINITY, f64::min);
    // horizon: 30 time constants of the slowest closed-loop mode
    let horizon = 30.0 / slowest;
    let n = 400;
    let dt = horizon / n as f64;
    let zero = DMatrix::<f64>::zeros(3, 3);
    let sol = dre_backward(
        |_| (a.clone(), b.clone()),
        &q,
        &r,
        &zero,
        0.0,
        dt,
        n,
        &DreOptions::default(),
    )
    .unwrap();
    let d = rel_diff(&sol.p[0], &care_sol.p);
    println!("DRE from P_f = 0 over {horizon:.1}: ||P(t0) - P_care|| / ||P_care|| = {d:.2e}");
    assert!(d < 1e-5);
    assert!(rel_diff(&sol.k[0], &care_sol.k) < 1e-5);
    // monotone from 0 upwards: P(t) PSD and symmetric everywhere
    for p in &sol.p {
        assert_eq!(p, &p.transpose());
        assert!(min_sym_eig(p) >= -1e-12 * p.norm().max(1e-300));
    }

    // started at the CARE solution, P stays there
    let sol = dre_backward(
        |_| (a.clone(), b.clone()),
        &q,
        &r,
        &care_sol.p,
        0.0,
        0.1,
        100,
        &DreOptions::default(),
    )
    .unwrap();
    let worst = sol
        .p
        .iter()
        .map(|p| rel_diff(p, &care_sol.p))
        .fold(0.0, f64::max);
    println!("DRE started at P_care: worst drift {worst:.2e}");
    assert!(worst < 1e-9);
}

fn ltv_coeffs(t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    // same system as dre_coeffs() in tools/reference/riccati_reference.py
    let a = dmatrix![
        0.0, 1.0, 0.0;
        -2.0 - t.sin(), -0.3, 0.5;
        0.2 * (2.0 * t).cos(), 0.0, -1.0
    ];
    let b = dmatrix![0.0; 1.0 + 0.5 * t.cos(); 0.3];
    (a, b)
}

#[test]
fn time_varying_against_scipy_and_second_order() {
    let cases = parse_cases(DRE);
    let setup = &cases[0];
    let (q, r, pf) = (setup.m("Q"), setup.m("R"), setup.m("Pf"));
    let (t0, tf) = (setup.s("t0"), setup.s("tf"));
    let refs: Vec<(f64, DMatrix<f64>)> = cases[1..]
        .iter()
        .map(|c| (c.s("t"), c.m("P").clone()))
        .collect();
    // grid of 8 intervals, matching the reference output times
    let n = 8;
    let dt = (tf - t0) / n as f64;
    let err_for = |substeps: usize| -> f64 {
        let sol = dre_backward(
            ltv_coeffs,
            q,
            r,
            pf,
            t0,
            dt,
            n,
            &DreOptions {
                substeps,
                store_p: true,
            },
        )
        .unwrap();
        let mut worst: f64 = 0.0;
        for (t, p_ref) in &refs {
            let k = ((t - t0) / dt).round() as usize;
            assert!((sol.t[k] - t).abs() < 1e-12);
            worst = worst.max(rel_diff(&sol.p[k], p_ref));
            let p = &sol.p[k];
            assert_eq!(p, &p.transpose());
            assert!(min_sym_eig(p) >= 0.0, "P not PSD at t = {t}");
        }
        worst
    };
    let e1 = err_for(25);
    let e2 = err_for(50);
    let e3 = err_for(400);
    println!("LTV DRE vs solve_ivp: h = 0.02: {e1:.2e}, h = 0.01: {e2:.2e}, h = 1.25e-3: {e3:.2e}");
    let order = (e1 / e2).log2();
    println!("observed order {order:.3}");
    assert!((1.8..2.2).contains(&order), "order {order}");
    assert!(e3 < 1e-6);

    // grid-only coefficients (average of the endpoint values): also second order
    let grid_err = |m: usize| -> f64 {
        let h = (tf - t0) / m as f64;
        let (av, bv): (Vec<_>, Vec<_>) = (0..=m).map(|k| ltv_coeffs(t0 + k as f64 * h)).unzip();
        let sol = dre_backward_grid(&av, &bv, q, r, pf, t0, h, &DreOptions::default()).unwrap();
        refs.iter()
            .map(|(t, p_ref)| {
                let k = ((t - t0) / h).round() as usize;
                rel_diff(&sol.p[k], p_ref)
            })
            .fold(0.0, f64::max)
    };
    let g1 = grid_err(200);
    let g2 = grid_err(400);
    let gorder = (g1 / g2).log2();
    println!("grid coefficients: {g1:.2e}, {g2:.2e}, order {gorder:.3}");
    assert!((1.8..2.2).contains(&gorder), "grid order {gorder}");
}

#[test]
fn symmetric_psd_on_grid_with_stiff_step() {
    // large steps relative to the dynamics (h ||H|| >> 1): still symmetric PSD
    let (a, b, q, r) = lti();
    let a_fast = &a * 50.0;
    let sol = dre_backward(
        |t| (&a_fast * (1.0 + 0.5 * t.sin()), b.clone()),
        &q,
        &r,
        &DMatrix::identity(3, 3),
        0.0,
        0.5,
        40,
        &DreOptions::default(),
    )
    .unwrap();
    for p in &sol.p {
        assert_eq!(p, &p.transpose());
        assert!(p.iter().all(|v| v.is_finite()));
        assert!(min_sym_eig(p) >= -1e-12 * p.norm());
    }
}

#[test]
fn dre_input_errors() {
    let (a, b, q, r) = lti();
    let pf = DMatrix::<f64>::zeros(3, 3);
    let f = |_t: f64| (a.clone(), b.clone());
    assert!(matches!(
        dre_backward(f, &q, &r, &pf, 0.0, -1.0, 10, &DreOptions::default()),
        Err(RiccatiError::InvalidArgument { .. })
    ));
    assert!(matches!(
        dre_backward(
            f,
            &q,
            &dmatrix![1.0, 0.0; 0.0, -1.0],
            &pf,
            0.0,
            0.1,
            10,
            &DreOptions::default()
        ),
        Err(RiccatiError::RNotPositiveDefinite { .. })
    ));
    assert!(matches!(
        dre_backward(
            f,
            &q,
            &r,
            &(-DMatrix::<f64>::identity(3, 3)),
            0.0,
            0.1,
            10,
            &DreOptions::default()
        ),
        Err(RiccatiError::InvalidArgument { .. })
    ));
    let g = |_t: f64| (a.clone(), dmatrix![1.0; 0.0; 0.0]);
    assert!(matches!(
        dre_backward(g, &q, &r, &pf, 0.0, 0.1, 10, &DreOptions::default()),
        Err(RiccatiError::DimensionMismatch { .. })
    ));
}
