//! The one place with dense matrices of run-time size: the pencil
//! `(E, A)` of the descriptor LQR (`controller = 3`), `2 NY + NC = 14` for
//! the full robot at the S3 end pose. Its deflating subspaces (the shift,
//! two LU solves, the subspace sequences of SVD rank decisions and QR
//! bases) with nalgebra, as the library computes them, against the same
//! algorithm on faer matrices; and the whole design, for its share.
//!
//! `cargo bench -p cable-robot --bench descriptor_pencil` times them;
//! `PENCIL=nalgebra|faer|design` runs one of them `PENCIL_N` times (200)
//! and nothing else, for an instruction count under
//! `valgrind --tool=callgrind` (the count at `PENCIL_N=0` is the set-up).

use cable_robot::{CableRobot, CableRobotParams};
use criterion::{criterion_group, Criterion};
use faer::linalg::solvers::Solve;
use faer::Mat;
use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::linearise::linearise_dae;
use mbs_numerics::lqr::descriptor_lti;
use mbs_numerics::model::OutputModel;
use mbs_numerics::riccati::deflating_subspaces;
use nalgebra::{DMatrix, SMatrix, SVector};

/// The linearised DAE of the full robot at rest at the S3 end pose.
fn pencil() -> (CableRobot, DMatrix<f64>, DMatrix<f64>) {
    let m = CableRobot::new(CableRobotParams::default());
    let z = SVector::<f64, 3>::new(6.0, 6.0, 0.0);
    let guess = SVector::<f64, 6>::from_column_slice(&[6.0, 5.82, 5.82, 6.0, 6.0, 0.0]);
    let eq = static_equilibrium(&m, &z, &guess).unwrap();
    let rest = SVector::<f64, 6>::zeros();
    let sys = linearise_dae(&m, &eq.y, &rest, &rest, &eq.lambda, &eq.u);
    assert_eq!(m.outputs(&eq.y).len(), 3);
    (m, sys.e, sys.a)
}

fn to_faer(m: &DMatrix<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// `sigma_min / sigma_max`.
fn rcond(m: &Mat<f64>) -> f64 {
    let sv = m.singular_values().expect("svd");
    let (max, min) = (sv[0], sv[sv.len() - 1]);
    if max == 0.0 {
        0.0
    } else {
        min / max
    }
}

/// Orthonormal bases of the range of `m` and of its complement.
fn range_and_complement(m: &Mat<f64>, tol: f64) -> (Mat<f64>, Mat<f64>) {
    let rows = m.nrows();
    let sq = Mat::from_fn(rows, rows.max(m.ncols()), |i, j| {
        if j < m.ncols() {
            m[(i, j)]
        } else {
            0.0
        }
    });
    let sv = sq.singular_values().expect("svd");
    let smax = sv.first().copied().unwrap_or(0.0);
    let rank = sv.iter().filter(|&&s| s > tol * smax && s > 0.0).count();
    let q = sq.col_piv_qr().compute_Q();
    let range = q.as_ref().subcols(0, rank).to_owned();
    let comp = q.as_ref().subcols(rank, rows - rank).to_owned();
    (range, comp)
}

fn finite_subspace(w: &Mat<f64>, tol: f64) -> (Mat<f64>, usize) {
    let n = w.nrows();
    let mut v = Mat::<f64>::identity(n, n);
    let mut k = 0;
    loop {
        let (vn, _) = range_and_complement(&(w * &v), tol);
        if vn.ncols() == v.ncols() {
            return (v, k);
        }
        v = vn;
        k += 1;
        if v.ncols() == 0 {
            return (v, k);
        }
    }
}

/// `s E - A`.
fn shifted(e: &Mat<f64>, a: &Mat<f64>, s: f64) -> Mat<f64> {
    Mat::from_fn(e.nrows(), e.ncols(), |i, j| s * e[(i, j)] - a[(i, j)])
}

/// The deflating subspaces `(V, Y, V_inf, U_inf)` and the index, as
/// `mbs_numerics::riccati::deflating_subspaces` computes them.
fn deflating_faer(e: &Mat<f64>, a: &Mat<f64>, tol: f64) -> (usize, usize, usize, usize) {
    let scale = a.norm_l2() / e.norm_l2();
    let candidates = [
        0.7236, -1.3178, 2.4511, 0.3119, -0.5813, 5.1397, -3.0711, 0.1093,
    ];
    let (s0, _) = candidates
        .iter()
        .map(|c| {
            let s0 = c * scale;
            (s0, rcond(&shifted(e, a, s0)))
        })
        .fold((0.0, -1.0), |best, x| if x.1 > best.1 { x } else { best });
    let m = shifted(e, a, s0);
    let w = m.partial_piv_lu().solve(e.as_ref());
    let wt = m
        .transpose()
        .to_owned()
        .partial_piv_lu()
        .solve(e.transpose());
    let (v, nu) = finite_subspace(&w, tol);
    let (y, _) = finite_subspace(&wt, tol);
    let yte = y.transpose() * e;
    let (_, v_inf) = range_and_complement(&yte.transpose().to_owned(), tol);
    let (_, u_inf) = range_and_complement(&(e * &v), tol);
    (v.ncols(), y.ncols(), v_inf.ncols() + u_inf.ncols(), nu)
}

fn weights() -> (SMatrix<f64, 12, 12>, SMatrix<f64, 3, 3>) {
    let q = [
        1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
    ];
    (
        SMatrix::from_diagonal(&SVector::from(q)),
        SMatrix::identity(),
    )
}

fn design(m: &CableRobot) -> SMatrix<f64, 3, 12> {
    let z = SVector::<f64, 3>::new(6.0, 6.0, 0.0);
    let guess = SVector::<f64, 6>::from_column_slice(&[6.0, 5.82, 5.82, 6.0, 6.0, 0.0]);
    let eq = static_equilibrium(m, &z, &guess).unwrap();
    let rest = SVector::<f64, 6>::zeros();
    let (q, r) = weights();
    descriptor_lti(m, &eq.y, &rest, &rest, &eq.lambda, &eq.u, &q, &r).unwrap()
}

fn benches(c: &mut Criterion) {
    let (m, e, a) = pencil();
    let (fe, fa) = (to_faer(&e), to_faer(&a));
    // Both find the same structure: 8 finite (the tangent states), 6
    // infinite (index 3).
    let ds = deflating_subspaces(&e, &a, None, 1e-10).unwrap();
    let (d, dl, dinf, nu) = deflating_faer(&fe, &fa, 1e-10);
    assert_eq!((ds.v.ncols(), ds.index), (d, nu));
    assert_eq!((d, dl, dinf), (8, 8, 12));
    let mut g = c.benchmark_group("descriptor pencil, 14 x 14");
    g.bench_function("deflating subspaces, nalgebra (the library)", |b| {
        b.iter(|| deflating_subspaces(&e, &a, None, 1e-10).unwrap())
    });
    g.bench_function("deflating subspaces, faer", |b| {
        b.iter(|| deflating_faer(&fe, &fa, 1e-10))
    });
    g.bench_function("the whole descriptor LQR design (nalgebra)", |b| {
        b.iter(|| design(&m))
    });
    g.finish();
}

criterion_group!(group, benches);

fn main() {
    // Matrices of 14: no threads (faer would otherwise ask rayon).
    faer::set_global_parallelism(faer::Par::Seq);
    match std::env::var("PENCIL").as_deref() {
        Ok(which) => {
            let (m, e, a) = pencil();
            let (fe, fa) = (to_faer(&e), to_faer(&a));
            let n = std::env::var("PENCIL_N").map_or(200, |n| n.parse().expect("PENCIL_N"));
            for _ in 0..n {
                match which {
                    "nalgebra" => drop(std::hint::black_box(deflating_subspaces(
                        &e, &a, None, 1e-10,
                    ))),
                    "faer" => drop(std::hint::black_box(deflating_faer(&fe, &fa, 1e-10))),
                    "design" => drop(std::hint::black_box(design(&m))),
                    other => panic!("PENCIL={other}: nalgebra, faer or design"),
                }
            }
        }
        Err(_) => {
            group();
            Criterion::default().configure_from_args().final_summary();
        }
    }
}
