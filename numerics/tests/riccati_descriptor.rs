//! Generalised CARE (nonsingular E) and descriptor LQR (singular E) tests
//! against independent results: an index-1 system eliminated by hand, and a
//! planar pendulum in Cartesian coordinates (index 3) against the LQR of
//! its minimal (angle) model derived by hand.

#[path = "riccati_common.rs"]
mod common;

use common::{eigs_faer, max_real_eig_faer, rel_diff, XorShift};
use mbs_numerics::riccati::{
    care, deflating_subspaces, descriptor_lqr, finite_eigenvalues, gcare, RiccatiError,
};
use nalgebra::{dmatrix, DMatrix};

fn sorted(v: &[nalgebra::Complex<f64>]) -> Vec<(f64, f64)> {
    let mut w: Vec<(f64, f64)> = v.iter().map(|z| (z.re, z.im)).collect();
    w.sort_by(|a, b| a.partial_cmp(b).unwrap());
    w
}

fn assert_same_spectrum(a: &[(f64, f64)], b: &[(f64, f64)], tol: f64) {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        let d = ((x.0 - y.0).powi(2) + (x.1 - y.1).powi(2)).sqrt();
        let s = (y.0 * y.0 + y.1 * y.1).sqrt().max(1.0);
        assert!(d <= tol * s, "{a:?} vs {b:?}");
    }
}

#[test]
fn generalized_care_nonsingular_e() {
    let mut rng = XorShift(12345);
    let n = 5;
    let m = 2;
    let e = rng.matrix(n, n) + DMatrix::<f64>::identity(n, n) * 2.0;
    let a = rng.matrix(n, n);
    let b = rng.matrix(n, m);
    let c = rng.matrix(n, n);
    let q = c.transpose() * &c + DMatrix::<f64>::identity(n, n) * 0.1;
    let r = dmatrix![1.0, 0.2; 0.2, 0.5];
    let s = rng.matrix(n, m) * 0.1;
    let sol = gcare(&e, &a, &b, &q, &r, Some(&s)).unwrap();
    // residual of the generalised equation, evaluated here from scratch
    let p = &sol.p;
    let etpb_s = e.transpose() * p * &b + &s;
    let res = e.transpose() * p * &a + a.transpose() * p * &e
        - &etpb_s * r.clone().try_inverse().unwrap() * etpb_s.transpose()
        + &q;
    let scale = (e.transpose() * p * &a).norm() * 2.0 + q.norm();
    println!("generalised CARE residual {:.2e}", res.norm() / scale);
    assert!(res.norm() / scale < 1e-12);
    assert!(rel_diff(p, &p.transpose()) < 1e-15);
    // K = R^{-1}(B^T P E + S^T)
    let k = r.clone().try_inverse().unwrap() * (b.transpose() * p * &e + s.transpose());
    assert!(rel_diff(&sol.k, &k) < 1e-10);
    // closed loop E x' = (A - B K) x stable (faer, on E^{-1}(A - B K))
    let einv = e.clone().try_inverse().unwrap();
    assert!(max_real_eig_faer(&(&einv * (&a - &b * &sol.k))) < 0.0);
    // E = I reduces to the CARE
    let id = DMatrix::<f64>::identity(n, n);
    let g = gcare(&id, &a, &b, &q, &r, Some(&s)).unwrap();
    let c0 = care(&a, &b, &q, &r, Some(&s)).unwrap();
    assert!(rel_diff(&g.p, &c0.p) < 1e-13);
    // singular E refused
    let mut es = e.clone();
    es.set_row(0, &es.row(1).clone_owned());
    assert!(matches!(
        gcare(&es, &a, &b, &q, &r, None),
        Err(RiccatiError::Singular { .. })
    ));
}

#[test]
fn index1_against_hand_elimination() {
    let mut rng = XorShift(777);
    let (n1, n2, m) = (3, 2, 2);
    let n = n1 + n2;
    let a11 = rng.matrix(n1, n1);
    let a12 = rng.matrix(n1, n2);
    let a21 = rng.matrix(n2, n1);
    let a22 = rng.matrix(n2, n2) + DMatrix::<f64>::identity(n2, n2) * 3.0;
    let b1 = rng.matrix(n1, m);
    let b2 = rng.matrix(n2, m);
    let mut e = DMatrix::<f64>::zeros(n, n);
    e.view_mut((0, 0), (n1, n1)).fill_with_identity();
    let mut a = DMatrix::<f64>::zeros(n, n);
    a.view_mut((0, 0), (n1, n1)).copy_from(&a11);
    a.view_mut((0, n1), (n1, n2)).copy_from(&a12);
    a.view_mut((n1, 0), (n2, n1)).copy_from(&a21);
    a.view_mut((n1, n1), (n2, n2)).copy_from(&a22);
    let mut b = DMatrix::<f64>::zeros(n, m);
    b.view_mut((0, 0), (n1, m)).copy_from(&b1);
    b.view_mut((n1, 0), (n2, m)).copy_from(&b2);
    let c = rng.matrix(n, n);
    let q = c.transpose() * &c; // couples differential and algebraic variables
    let r = dmatrix![0.5, 0.1; 0.1, 1.0];

    // by hand: x2 = -A22^{-1} (A21 x1 + B2 u), x = M x1 + N u
    let a22i = a22.clone().try_inverse().unwrap();
    let ae = &a11 - &a12 * &a22i * &a21;
    let be = &b1 - &a12 * &a22i * &b2;
    let mut mm = DMatrix::<f64>::zeros(n, n1);
    mm.view_mut((0, 0), (n1, n1)).fill_with_identity();
    mm.view_mut((n1, 0), (n2, n1)).copy_from(&(-&a22i * &a21));
    let mut nn = DMatrix::<f64>::zeros(n, m);
    nn.view_mut((n1, 0), (n2, m)).copy_from(&(-&a22i * &b2));
    let qe = mm.transpose() * &q * &mm;
    let se = mm.transpose() * &q * &nn;
    let re = &r + nn.transpose() * &q * &nn;
    let ref_sol = care(&ae, &be, &qe, &re, Some(&se)).unwrap();

    let lqr = descriptor_lqr(&e, &a, &b, &q, &r).unwrap();
    assert_eq!(lqr.index, 1);
    assert_eq!(lqr.finite_basis.ncols(), n1);
    // u = -K x on consistent states x = M x1 + N u, with K N = 0
    let kn = &lqr.k * &nn;
    assert!(kn.norm() < 1e-12 * lqr.k.norm(), "K N = {kn}");
    let d = rel_diff(&(&lqr.k * &mm), &ref_sol.k);
    println!("index 1: ||K M - K_elim|| / ||K_elim|| = {d:.2e}");
    assert!(d < 1e-10);
    assert!(rel_diff(&lqr.feedthrough, &nn) < 1e-10);
    assert_same_spectrum(
        &sorted(&lqr.closed_loop_eigs),
        &eigs_faer(&(&ae - &be * &ref_sol.k)),
        1e-9,
    );
}

/// Planar pendulum in Cartesian coordinates y = (x, z), constraint
/// (x^2 + z^2 - l^2)/2 = 0, horizontal force u, held at angle th0 by the
/// constant force u0 = m g tan(th0); linearised. State [x, z, x', z', lambda].
struct Pendulum {
    m: f64,
    l: f64,
    g: f64,
    th0: f64,
}

impl Pendulum {
    fn descriptor(&self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let (m, l, g, th) = (self.m, self.l, self.g, self.th0);
        let (x0, z0) = (l * th.sin(), -l * th.cos());
        let lam0 = -m * g / (l * th.cos());
        let e = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 1.0, m, m, 0.0]));
        let a = dmatrix![
            0.0, 0.0, 1.0, 0.0, 0.0;
            0.0, 0.0, 0.0, 1.0, 0.0;
            lam0, 0.0, 0.0, 0.0, x0;
            0.0, lam0, 0.0, 0.0, z0;
            x0, z0, 0.0, 0.0, 0.0
        ];
        let b = dmatrix![0.0; 0.0; 1.0; 0.0; 0.0];
        (e, a, b)
    }
    /// Minimal model in the angle: th'' = -g/(l cos th0) th + cos th0/(m l) u.
    fn minimal(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let (m, l, g, th) = (self.m, self.l, self.g, self.th0);
        (
            dmatrix![0.0, 1.0; -g / (l * th.cos()), 0.0],
            dmatrix![0.0; th.cos() / (m * l)],
        )
    }
}

#[test]
fn pendulum_index3_against_minimal_model() {
    for &th0 in &[0.0, 0.4] {
        let pend = Pendulum {
            m: 2.0,
            l: 1.5,
            g: 9.81,
            th0,
        };
        let (e, a, b) = pend.descriptor();
        let (qx, qz, qvx, qvz, qlam) = (3.0, 2.0, 0.5, 0.7, 0.2);
        let q = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![qx, qz, qvx, qvz, qlam]));
        let r = dmatrix![0.1];
        let lqr = descriptor_lqr(&e, &a, &b, &q, &r).unwrap();
        assert_eq!(lqr.index, 3, "pendulum DAE has index 3");
        assert_eq!(lqr.finite_basis.ncols(), 2, "deg det(sE - A) = 2");

        // minimal model with consistently mapped weights:
        // dx = l c dth, dz = l s dth (same for velocities),
        // dlambda = -(s / l) du  (radial force balance), so
        // Q_min = l^2 diag(qx c^2 + qz s^2, qvx c^2 + qvz s^2), R_min = R + qlam s^2 / l^2.
        let (l, c, s) = (pend.l, th0.cos(), th0.sin());
        let (am, bm) = pend.minimal();
        let qm = dmatrix![l * l * (qx * c * c + qz * s * s), 0.0; 0.0, l * l * (qvx * c * c + qvz * s * s)];
        let rm = dmatrix![r[(0, 0)] + qlam * s * s / (l * l)];
        let min = care(&am, &bm, &qm, &rm, None).unwrap();

        // gain on consistent states
        let col_th = dmatrix![l * c; l * s; 0.0; 0.0; 0.0];
        let col_dth = dmatrix![0.0; 0.0; l * c; l * s; 0.0];
        let k_on_min = DMatrix::from_row_slice(
            1,
            2,
            &[(&lqr.k * &col_th)[(0, 0)], (&lqr.k * &col_dth)[(0, 0)]],
        );
        let d = rel_diff(&k_on_min, &min.k);
        println!(
            "pendulum th0 = {th0}: K = {:.6}, minimal-model K = {:.6}, rel.diff {d:.2e}",
            lqr.k, min.k
        );
        assert!(d < 1e-9);
        // no feedback of the multiplier
        assert!(lqr.k[(0, 4)].abs() < 1e-12 * lqr.k.norm());
        // lambda depends on u directly: F = [0, 0, 0, 0, -s/l]
        let f_ref = dmatrix![0.0; 0.0; 0.0; 0.0; -s / l];
        assert!((&lqr.feedthrough - &f_ref).norm() < 1e-10);
        // closed-loop eigenvalues: reduced problem, W trick on (E, A - B K), minimal model
        let ref_eigs = eigs_faer(&(&am - &bm * &min.k));
        assert_same_spectrum(&sorted(&lqr.closed_loop_eigs), &ref_eigs, 1e-9);
        let acl = &a - &b * &lqr.k;
        let fe = finite_eigenvalues(&e, &acl).unwrap();
        assert_eq!(fe.len(), 2);
        assert!(fe.iter().all(|z| z.re < 0.0));
        assert_same_spectrum(&sorted(&fe), &ref_eigs, 1e-8);
        // open loop: undamped pendulum, eigenvalues +- i sqrt(g / (l cos th0))
        let ol = finite_eigenvalues(&e, &a).unwrap();
        let w0 = (pend.g / (l * c)).sqrt();
        assert_same_spectrum(&sorted(&ol), &[(0.0, -w0), (0.0, w0)], 1e-9);
    }
}

#[test]
fn closed_loop_finite_eigs_index1_random() {
    // (c) on a second system: all finite closed-loop eigenvalues in the LHP,
    // computed with the W trick on the full pencil.
    let mut rng = XorShift(4242);
    let n = 6;
    let mut e = rng.matrix(n, n);
    // rank-4 E: last two columns zero after a random orthogonal-ish mix
    for i in 0..n {
        e[(i, 4)] = 0.0;
        e[(i, 5)] = 0.0;
    }
    let a = rng.matrix(n, n) + DMatrix::<f64>::identity(n, n);
    let b = rng.matrix(n, 2);
    let q = DMatrix::<f64>::identity(n, n);
    let r = DMatrix::<f64>::identity(2, 2);
    let lqr = descriptor_lqr(&e, &a, &b, &q, &r).unwrap();
    let fe = finite_eigenvalues(&e, &(&a - &b * &lqr.k)).unwrap();
    assert_eq!(fe.len(), lqr.finite_basis.ncols());
    assert!(fe.iter().all(|z| z.re < 0.0), "{fe:?}");
    assert_same_spectrum(&sorted(&fe), &sorted(&lqr.closed_loop_eigs), 1e-8);
}

#[test]
fn refuses_impulsive_input_and_singular_pencil() {
    // x2' = x1, 0 = x2 + u, x3' = x1 - x3  =>  x1 = -u': impulsive
    let e = dmatrix![0.0, 1.0, 0.0; 0.0, 0.0, 0.0; 0.0, 0.0, 1.0];
    let a = dmatrix![1.0, 0.0, 0.0; 0.0, 1.0, 0.0; 1.0, 0.0, -1.0];
    let b = dmatrix![0.0; 1.0; 0.0];
    let q = DMatrix::<f64>::identity(3, 3);
    let r = dmatrix![1.0];
    let err = descriptor_lqr(&e, &a, &b, &q, &r).unwrap_err();
    println!("{err}");
    assert!(matches!(err, RiccatiError::ImpulsiveInput { .. }));
    // the same pencil with the input on the differential row is impulse free
    let b2 = dmatrix![0.0; 0.0; 1.0];
    let ds = deflating_subspaces(&e, &a, None, 1e-10).unwrap();
    assert_eq!(ds.index, 2);
    assert_eq!(ds.v.ncols(), 1);
    assert!(descriptor_lqr(&e, &a, &b2, &q, &r).is_ok());
    // det(sE - A) = 0 for all s
    let e = dmatrix![1.0, 0.0; 0.0, 0.0];
    let a = dmatrix![1.0, 0.0; 0.0, 0.0];
    assert!(matches!(
        descriptor_lqr(
            &e,
            &a,
            &dmatrix![1.0; 1.0],
            &DMatrix::identity(2, 2),
            &dmatrix![1.0]
        ),
        Err(RiccatiError::SingularPencil)
    ));
}

#[test]
fn refuses_unstabilisable_descriptor() {
    // pendulum without input coupling to the swing: force along z only at
    // th0 = 0 does not excite the (undamped) swing mode
    let pend = Pendulum {
        m: 1.0,
        l: 1.0,
        g: 9.81,
        th0: 0.0,
    };
    let (e, a, _) = pend.descriptor();
    let b = dmatrix![0.0; 0.0; 0.0; 1.0; 0.0];
    let q = DMatrix::<f64>::identity(5, 5);
    let res = descriptor_lqr(&e, &a, &b, &q, &dmatrix![1.0]);
    assert!(
        matches!(
            res,
            Err(RiccatiError::HamiltonianImaginaryAxis { .. })
                | Err(RiccatiError::NoStabilisingSolution { .. })
                // Round-off decides whether the uncontrollable swing shows as
                // eigenvalues on the imaginary axis or as a solution that
                // fails its residual check: refused either way.
                | Err(RiccatiError::ResidualTooLarge { .. })
        ),
        "{res:?}"
    );
}
