//! CARE timings at the sizes of the cable robot's tangent system (8 states,
//! 3 inputs) and a 12-state system.

use criterion::{criterion_group, criterion_main, Criterion};
use mbs_numerics::riccati::care;
use nalgebra::DMatrix;
use std::hint::black_box;

/// Deterministic generic test system: mass-spring chain-like `A` plus a
/// pseudo-random perturbation, pseudo-random `B`, identity weights.
fn system(n: usize, m: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let a = DMatrix::from_fn(n, n, |_, _| rnd());
    let b = DMatrix::from_fn(n, m, |_, _| rnd());
    let q = DMatrix::<f64>::identity(n, n);
    let r = DMatrix::<f64>::identity(m, m);
    (a, b, q, r)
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

criterion_group!(benches, bench_care);
criterion_main!(benches);
