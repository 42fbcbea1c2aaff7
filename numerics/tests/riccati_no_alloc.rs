//! The fixed-size kernels allocate nothing: a counting global allocator
//! (this test binary's own) counts the heap allocations of the calling
//! thread around CARE solves (cold and warm), a Lyapunov solve, a DRE
//! interval, a QR and a Cholesky factorisation on `SMatrix` inputs.

use alloc_count::{allocations, installed, CountingAllocator};
use mbs_numerics::linalg::{CholeskyFactor, HouseholderQr};
use mbs_numerics::riccati::{
    care, care_warm, dre_step_back, matrix_sign, solve_lyapunov, CareOptions, CareStart,
    SignOptions,
};
use nalgebra::{SMatrix, SVector};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn uniform(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

#[test]
fn fixed_size_kernels_do_not_allocate() {
    assert!(installed(), "the counting allocator counts");
    let mut s = 0x2545_f491_4f6c_dd1d;
    let a = SMatrix::<f64, 8, 8>::from_fn(|_, _| uniform(&mut s));
    let b = SMatrix::<f64, 8, 3>::from_fn(|_, _| uniform(&mut s));
    let e = SMatrix::<f64, 8, 8>::from_fn(|_, _| uniform(&mut s));
    let q = SMatrix::<f64, 8, 8>::identity();
    let r = SMatrix::<f64, 3, 3>::identity();
    let opts = CareOptions::default();

    // the counter sees allocations at all
    let (_, n) = allocations(|| vec![1.0; 4]);
    assert_eq!(n, 1);

    let (cold, n) = allocations(|| care(&a, &b, &q, &r, None).unwrap());
    assert_eq!(n, 0, "CARE, cold start");
    let (nearby, _) = allocations(|| care(&(a + e * 1e-3), &b, &q, &r, None).unwrap());
    let (warm, n) = allocations(|| care_warm(&a, &b, &q, &r, None, &nearby.p, &opts).unwrap());
    assert_eq!(n, 0, "CARE, warm start");
    assert_eq!(warm.start, CareStart::Warm);
    assert!(warm.newton_steps >= 1);
    // The warm refinement stops at a predicted error of 1e-11 ||P||.
    assert!((warm.p - cold.p).norm() < 1e-10 * cold.p.norm());

    let (x, n) = allocations(|| solve_lyapunov(&cold.closed_loop, &q).unwrap());
    assert_eq!(n, 0, "Lyapunov");
    assert!((cold.closed_loop.transpose() * x + x * cold.closed_loop + q).norm() < 1e-12);

    let mut h = SMatrix::<f64, 16, 16>::zeros();
    h.fixed_view_mut::<8, 8>(0, 0).copy_from(&a);
    h.fixed_view_mut::<8, 8>(8, 8).copy_from(&(-a.transpose()));
    h.fixed_view_mut::<8, 8>(8, 0).copy_from(&(-q));
    let (_, n) = allocations(|| matrix_sign(&h, &SignOptions::default()).unwrap());
    assert_eq!(n, 0, "sign function");

    let r_chol = CholeskyFactor::new(&r).unwrap();
    let (_, n) = allocations(|| dre_step_back(&a, &b, &q, &r_chol, &cold.p, 0.01, 2).unwrap());
    assert_eq!(n, 0, "DRE interval");

    // C^T of the cable robot's size, 6 x 2: full Q, R1, solves
    let ct = SMatrix::<f64, 6, 2>::from_fn(|_, _| uniform(&mut s));
    let (check, n) = allocations(|| {
        let qr = HouseholderQr::new(ct);
        let (q1, q2, r1) = (qr.q1(), qr.q2(), qr.r1());
        let mut v = SVector::<f64, 2>::new(1.0, -2.0);
        assert!(qr.solve_r1_transpose_mut(&mut v));
        assert!(qr.solve_r1_mut(&mut v));
        (q1 * r1 - ct).norm() + (ct.transpose() * q2).norm()
    });
    assert_eq!(n, 0, "QR");
    assert!(check < 1e-14);

    let spd = a.transpose() * a + SMatrix::<f64, 8, 8>::identity();
    let (x, n) = allocations(|| {
        let ch = CholeskyFactor::new(&spd).unwrap();
        ch.solve(&b)
    });
    assert_eq!(n, 0, "Cholesky");
    assert!((spd * x - b).norm() < 1e-12);
}
