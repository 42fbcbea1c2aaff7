//! Timings of the Riccati solvers and their kernels at the sizes of the
//! cable robot's tangent system (8 states, 3 inputs; 6 x 2 and 8 x 2 for
//! the reduced variants) and a 12-state system: the CARE on `DMatrix` and
//! on `SMatrix` (cold, and warm from the solution of a system perturbed by
//! `1e-3` per entry of `A`), Lyapunov by Bartels-Stewart against the older
//! Kronecker and sign-iteration methods, one DRE interval, and the QR of a
//! 6 x 2 constraint Jacobian and an 8 x 8 Cholesky factorisation against
//! nalgebra's `DMatrix` factorisations.

use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::linalg::{CholeskyFactor, HouseholderQr};
use mbs_numerics::riccati::{
    care, care_warm, dre_step_back, lyapunov_kronecker, lyapunov_sign, solve_lyapunov, CareOptions,
};
use nalgebra::{DMatrix, SMatrix};
use std::hint::black_box;

/// Deterministic pseudo-random numbers in [-1, 1) (xorshift).
fn rng() -> impl FnMut() -> f64 {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// Deterministic generic test system: pseudo-random `A` and `B`, identity
/// weights.
fn system(n: usize, m: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let mut rnd = rng();
    let a = DMatrix::from_fn(n, n, |_, _| rnd());
    let b = DMatrix::from_fn(n, m, |_, _| rnd());
    let q = DMatrix::<f64>::identity(n, n);
    let r = DMatrix::<f64>::identity(m, m);
    (a, b, q, r)
}

fn fixed<const R: usize, const C: usize>(m: &DMatrix<f64>) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|i, j| m[(i, j)])
}

fn bench_care(c: &mut Criterion) {
    for &(n, m) in &[(8usize, 3usize), (12, 3)] {
        let (a, b, q, r) = system(n, m);
        care(&a, &b, &q, &r, None).expect("benchmark system is stabilisable");
        c.bench_function(&format!("care_n{n}_m{m}"), |bch| {
            bch.iter(|| care(black_box(&a), black_box(&b), &q, &r, None).unwrap())
        });
    }
}

/// Cold and warm CARE on stack matrices of `N` states and `M` inputs (a
/// macro: concrete sizes keep `SMatrix` without spelling out the bounds).
macro_rules! care_fixed {
    ($c:expr, $n:literal, $m:literal) => {{
        let (a, b, q, r) = system($n, $m);
        let (a, b, q, r) = (
            fixed::<$n, $n>(&a),
            fixed::<$n, $m>(&b),
            fixed::<$n, $n>(&q),
            fixed::<$m, $m>(&r),
        );
        let mut rnd = rng();
        let e = SMatrix::<f64, $n, $n>::from_fn(|_, _| rnd());
        let nearby = care(&(a + e * 1e-3), &b, &q, &r, None).unwrap();
        let opts = CareOptions::default();
        let warm = care_warm(&a, &b, &q, &r, None, &nearby.p, &opts).unwrap();
        let cold = care(&a, &b, &q, &r, None).unwrap();
        println!(
            "care {} x {}: cold {} sign + {} Newton steps, warm {} Newton steps",
            $n, $m, cold.sign_iterations, cold.newton_steps, warm.newton_steps
        );
        $c.bench_function(concat!("care_fixed_n", $n, "_m", $m, "_cold"), |bch| {
            bch.iter(|| care(black_box(&a), black_box(&b), &q, &r, None).unwrap())
        });
        $c.bench_function(concat!("care_fixed_n", $n, "_m", $m, "_warm"), |bch| {
            bch.iter(|| {
                care_warm(black_box(&a), black_box(&b), &q, &r, None, &nearby.p, &opts).unwrap()
            })
        });
    }};
}

fn bench_care_fixed(c: &mut Criterion) {
    care_fixed!(c, 8, 3);
    care_fixed!(c, 12, 3);
    care_fixed!(c, 6, 2);
    care_fixed!(c, 8, 2);
}

fn bench_lyapunov(c: &mut Criterion) {
    // a Hurwitz A (the sign iteration needs one): the closed loop of the 8 x 3 system
    let (a, b, q, r) = system(8, 3);
    let acl = care(&a, &b, &q, &r, None).unwrap().closed_loop;
    let acl_fixed = fixed::<8, 8>(&acl);
    let q_fixed = SMatrix::<f64, 8, 8>::identity();
    c.bench_function("lyapunov_n8_bartels_stewart_fixed", |bch| {
        bch.iter(|| solve_lyapunov(black_box(&acl_fixed), &q_fixed).unwrap())
    });
    c.bench_function("lyapunov_n8_bartels_stewart_dyn", |bch| {
        bch.iter(|| solve_lyapunov(black_box(&acl), &q).unwrap())
    });
    c.bench_function("lyapunov_n8_sign_iteration_dyn", |bch| {
        bch.iter(|| lyapunov_sign(black_box(&acl), &q).unwrap())
    });
    c.bench_function("lyapunov_n8_kronecker_dyn", |bch| {
        bch.iter(|| lyapunov_kronecker(black_box(&acl), &q).unwrap())
    });
}

fn bench_dre(c: &mut Criterion) {
    let (a, b, q, r) = system(8, 3);
    let p = care(&a, &b, &q, &r, None).unwrap().p;
    let (af, bf, qf, pf) = (
        fixed::<8, 8>(&a),
        fixed::<8, 3>(&b),
        fixed::<8, 8>(&q),
        fixed::<8, 8>(&p),
    );
    let r_fixed = CholeskyFactor::new(&SMatrix::<f64, 3, 3>::identity()).unwrap();
    let r_dyn = CholeskyFactor::new(&r).unwrap();
    c.bench_function("dre_interval_n8_m3_fixed", |bch| {
        bch.iter(|| dre_step_back(black_box(&af), &bf, &qf, &r_fixed, &pf, 0.01, 1).unwrap())
    });
    c.bench_function("dre_interval_n8_m3_dyn", |bch| {
        bch.iter(|| dre_step_back(black_box(&a), &b, &q, &r_dyn, &p, 0.01, 1).unwrap())
    });
}

fn bench_factorisations(c: &mut Criterion) {
    let mut rnd = rng();
    let ct = SMatrix::<f64, 6, 2>::from_fn(|_, _| rnd());
    let ct_dyn = DMatrix::from_fn(6, 2, |i, j| ct[(i, j)]);
    c.bench_function("qr_6x2_full_q_fixed", |bch| {
        bch.iter(|| {
            let qr = HouseholderQr::new(black_box(ct));
            (qr.q(), qr.r1())
        })
    });
    // what the Maggi projection does today: nalgebra's QR on DMatrix, Q^T applied to I
    c.bench_function("qr_6x2_full_q_nalgebra_dyn", |bch| {
        bch.iter(|| {
            let qr = black_box(&ct_dyn).clone().qr();
            let mut qt = DMatrix::<f64>::identity(6, 6);
            qr.q_tr_mul(&mut qt);
            (qt.transpose(), qr.r())
        })
    });
    let g = SMatrix::<f64, 8, 8>::from_fn(|_, _| rnd());
    let spd = g.transpose() * g + SMatrix::<f64, 8, 8>::identity();
    let spd_dyn = DMatrix::from_fn(8, 8, |i, j| spd[(i, j)]);
    c.bench_function("cholesky_8x8_fixed", |bch| {
        bch.iter(|| CholeskyFactor::new(black_box(&spd)).unwrap())
    });
    c.bench_function("cholesky_8x8_nalgebra_dyn", |bch| {
        bch.iter(|| black_box(&spd_dyn).clone().cholesky().unwrap().unpack())
    });
}

criterion_group!(
    benches,
    bench_care,
    bench_care_fixed,
    bench_lyapunov,
    bench_dre,
    bench_factorisations
);
criterion_main!(benches);
