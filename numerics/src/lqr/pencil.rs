//! The descriptor LQR of [`descriptor_lti`](super::descriptor_lti)
//! (Bender and Laub 1987 on the linearised DAE of Eq. 5) on stack matrices
//! of the pencil's size `NP = 2 NY + NC`: the same method, step by step
//! (module docs of [`crate::riccati::descriptor`]), with the rank decisions
//! and bases of a column-pivoted QR ([`PivotedQr`]) instead of run-time
//! sized SVDs and LUs, so that a design at a new target allocates nothing
//! and takes a fixed amount of work. The run-time sized design stays the
//! reference it is tested against.
//!
//! For the multibody DAE the finite dynamics have the dimension
//! `NT = 2 (NY - NC)` and the infinite part `NI = 3 NC` (index 3); a pencil
//! with another structure is refused.

use nalgebra::{SMatrix, SVector};
use num_dual::Dual64;

use super::{LqrError, TangentRiccati};
use crate::linalg::PivotedQr;
use crate::model::MultibodyModel;
use crate::riccati::RiccatiError;

/// Relative rank tolerance of the subspace decisions (as the run-time
/// sized design's default).
const RANK_TOL: f64 = 1e-10;

/// Tolerance of the solves with factors that must be nonsingular.
const SOLVE_TOL: f64 = 1e-14;

/// Tolerance of the impulse-freeness test (as the run-time sized design's).
const IMPULSE_TOL: f64 = 1e-8;

/// The shifts tried, times `||A|| / ||E||` (as the run-time sized design).
const SHIFTS: [f64; 8] = [
    0.7236, -1.3178, 2.4511, 0.3119, -0.5813, 5.1397, -3.0711, 0.1093,
];

fn invalid(detail: &str) -> LqrError {
    LqrError::Riccati(RiccatiError::InvalidArgument {
        detail: detail.into(),
    })
}

/// The pencil `(E, A, B)` of Eqs. 1-2 linearised at
/// `(y, y', y'', lambda, u)`, `x = [y, y', lambda]`, by dual numbers one
/// direction at a time (as [`crate::linearise::linearise_dae`]).
#[allow(clippy::type_complexity)]
pub fn linearise_pencil<M, const NY: usize, const NC: usize, const NU: usize, const NP: usize>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    ydd: &SVector<f64, NY>,
    lambda: &SVector<f64, NC>,
    u: &SVector<f64, NU>,
) -> (
    SMatrix<f64, NP, NP>,
    SMatrix<f64, NP, NP>,
    SMatrix<f64, NP, NU>,
)
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { assert!(NP == 2 * NY + NC, "NP = 2 NY + NC") };
    let acc = ydd.map(Dual64::from_re);
    let mut e = SMatrix::<f64, NP, NP>::zeros();
    let mut a = SMatrix::<f64, NP, NP>::zeros();
    let mut b = SMatrix::<f64, NP, NU>::zeros();
    for i in 0..NY {
        e[(i, i)] = 1.0;
        a[(i, NY + i)] = 1.0;
    }
    e.fixed_view_mut::<NY, NY>(NY, NY)
        .copy_from(&model.mass_matrix(y));
    for j in 0..NP + NU {
        let seed = |v: f64, k: usize| {
            let d = Dual64::from_re(v);
            if k == j {
                d.derivative()
            } else {
                d
            }
        };
        let yy = SVector::<Dual64, NY>::from_fn(|i, _| seed(y[i], i));
        let vv = SVector::<Dual64, NY>::from_fn(|i, _| seed(yd[i], NY + i));
        let ll = SVector::<Dual64, NC>::from_fn(|i, _| seed(lambda[i], 2 * NY + i));
        let uu = SVector::<Dual64, NU>::from_fn(|i, _| seed(u[i], NP + i));
        // M v' - q - C^T lambda - B u, and c.
        let dyn_res = model.mass_matrix(&yy) * acc
            - model.forces(&yy, &vv)
            - model.constraint_jacobian(&yy).transpose() * ll
            - model.input_matrix(&yy) * uu;
        let c = model.constraints(&yy);
        for i in 0..NY {
            if j < NP {
                a[(NY + i, j)] = -dyn_res[i].eps;
            } else {
                b[(NY + i, j - NP)] = -dyn_res[i].eps;
            }
        }
        if j < NP {
            for i in 0..NC {
                a[(2 * NY + i, j)] = c[i].eps;
            }
        }
    }
    (e, a, b)
}

/// `range(W^nu)` by the subspace sequence `V_k = orth(W V_{k-1})`: the
/// basis in the first `d` columns (the others zero), `d` and `nu`.
fn finite_subspace<const NP: usize>(
    w: &SMatrix<f64, NP, NP>,
) -> (SMatrix<f64, NP, NP>, usize, usize) {
    let mut v = SMatrix::<f64, NP, NP>::identity();
    let mut d = NP;
    for k in 0..=NP {
        let f = PivotedQr::new(&(w * v));
        let r = f.rank(RANK_TOL);
        if r == d || r == 0 {
            return if r == d {
                (v, d, k)
            } else {
                (SMatrix::zeros(), 0, k + 1)
            };
        }
        v = f.q;
        for j in r..NP {
            v.column_mut(j).fill(0.0);
        }
        d = r;
    }
    (v, d, NP + 1)
}

/// The orthonormal complement of the range of the first `d` columns of
/// `m` (of rank `d`), `NI = NP - d` columns; `None` if the rank differs.
fn complement<const NP: usize, const NI: usize>(
    m: &SMatrix<f64, NP, NP>,
    d: usize,
) -> Option<SMatrix<f64, NP, NI>> {
    let f = PivotedQr::new(m);
    (f.rank(RANK_TOL) == d).then(|| f.q.fixed_columns::<NI>(NP - NI).into_owned())
}

/// Descriptor LQR at a static or moving reference on stack matrices (see
/// module docs), returned as a gain on `[y, y']` as
/// [`descriptor_lti`](super::descriptor_lti) does.
#[allow(clippy::too_many_arguments)] // the reference point is five vectors
pub fn descriptor_fixed<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const NX: usize,
    const NT: usize,
    const NP: usize,
    const NI: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    ydd: &SVector<f64, NY>,
    lambda: &SVector<f64, NC>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<SMatrix<f64, NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU> + TangentRiccati<NT, NU>,
{
    const {
        assert!(NX == 2 * NY && NT == 2 * (NY - NC) && NP == NX + NC && NI == NP - NT);
    };
    let (e, a, b) = linearise_pencil::<M, NY, NC, NU, NP>(model, y, yd, ydd, lambda, u);
    if !(e
        .iter()
        .chain(a.iter())
        .chain(b.iter())
        .all(|v| v.is_finite()))
    {
        return Err(invalid("the linearised DAE is not finite"));
    }
    // 1. The shift: the best conditioned s0 E - A among the candidates.
    let (en, an) = (e.norm(), a.norm());
    let scale = if en > 0.0 && an > 0.0 { an / en } else { 1.0 };
    let (mut s0, mut best_rc) = (0.0, -1.0);
    for c in SHIFTS {
        let rc = PivotedQr::rcond_estimate_of(&(e * (c * scale) - a));
        if rc > best_rc {
            (s0, best_rc) = (c * scale, rc);
        }
    }
    if best_rc < 1e3 * f64::EPSILON {
        return Err(LqrError::Riccati(RiccatiError::SingularPencil));
    }
    let shifted = PivotedQr::new(&(e * s0 - a));
    // 2. The finite deflating subspaces, right (W = (s0 E - A)^{-1} E) and
    // left (W_l = (s0 E - A)^{-T} E^T).
    let singular = || LqrError::Riccati(RiccatiError::SingularPencil);
    let w = shifted.solve(&e, SOLVE_TOL).ok_or_else(singular)?;
    let wl = shifted
        .solve_transposed(&e.transpose(), SOLVE_TOL)
        .ok_or_else(singular)?;
    let (v_all, d, nu) = finite_subspace(&w);
    let (y_all, d_l, nu_l) = finite_subspace(&wl);
    if d != NT || d_l != NT || nu != nu_l {
        return Err(invalid(
            "the pencil's finite dynamics do not have the dimension 2 (NY - NC) on both sides",
        ));
    }
    let v: SMatrix<f64, NP, NT> = v_all.fixed_columns::<NT>(0).into_owned();
    let yl: SMatrix<f64, NP, NT> = y_all.fixed_columns::<NT>(0).into_owned();
    // V_inf = ker(Y^T E), U_inf = span(E V)^perp.
    let bad = || invalid("the deflating subspaces do not have complementary dimensions");
    let v_inf: SMatrix<f64, NP, NI> = complement(&(e.transpose() * y_all), NT).ok_or_else(bad)?;
    let u_inf: SMatrix<f64, NP, NI> = complement(&(e * v_all), NT).ok_or_else(bad)?;
    // 3-4. The fast part and its impulse-freeness: x = V xi + F u.
    let e_inf = u_inf.tr_mul(&(e * v_inf));
    let a_inf = u_inf.tr_mul(&(a * v_inf));
    let b_inf = u_inf.tr_mul(&b);
    let mut feedthrough = SMatrix::<f64, NP, NU>::zeros();
    if NI > 0 {
        let fa = PivotedQr::new(&a_inf);
        let d0 = fa.solve(&b_inf, SOLVE_TOL).ok_or_else(singular)?;
        let a_inf_inv = fa
            .solve(&SMatrix::<f64, NI, NI>::identity(), SOLVE_TOL)
            .ok_or_else(singular)?;
        let denom = en * a_inf_inv.norm() * b.norm();
        if denom > 0.0 {
            let rel = (e_inf * d0).norm() / denom;
            if rel > IMPULSE_TOL {
                return Err(LqrError::Riccati(RiccatiError::ImpulsiveInput {
                    relative_size: rel,
                }));
            }
        }
        feedthrough = -(v_inf * d0);
    }
    // 5. The reduced system and weights; q weights [y, y'] of x.
    let mut qx = SMatrix::<f64, NP, NP>::zeros();
    qx.fixed_view_mut::<NX, NX>(0, 0).copy_from(q);
    let sym = |m: SMatrix<f64, NT, NT>| (m + m.transpose()) * 0.5;
    let e_f = yl.tr_mul(&(e * v));
    let a_f = yl.tr_mul(&(a * v));
    let b_f = yl.tr_mul(&b);
    let q_r = sym(v.tr_mul(&(qx * v)));
    let s_r = v.tr_mul(&(qx * feedthrough));
    let r_r = {
        let m = r + feedthrough.tr_mul(&(qx * feedthrough));
        (m + m.transpose()) * 0.5
    };
    // 6. The generalised CARE with its cross term as a standard one:
    // A0 = E_f^{-1} A_f - B_e R_r^{-1} S_r^T, Q0 = Q_r - S_r R_r^{-1} S_r^T,
    // K_r = K0 + R_r^{-1} S_r^T.
    let ef = PivotedQr::new(&e_f);
    let no_ef = || LqrError::Riccati(RiccatiError::Singular { what: "E_f" });
    let a_e = ef.solve(&a_f, SOLVE_TOL).ok_or_else(no_ef)?;
    let b_e = ef.solve(&b_f, SOLVE_TOL).ok_or_else(no_ef)?;
    let rinv_st = PivotedQr::new(&r_r)
        .solve(&s_r.transpose(), SOLVE_TOL)
        .ok_or(LqrError::Riccati(RiccatiError::Singular { what: "R_r" }))?;
    let a0 = a_e - b_e * rinv_st;
    let q0 = sym(q_r - s_r * rinv_st);
    let (k0, ..) = M::care(&a0, &b_e, &q0, &r_r, None)?;
    let k_r = k0 + rinv_st;
    // 7. Back to [y, y']: u = -(I - G F_yv)^{-1} G x_yv, G = K_r V_yv^+.
    let v_yv: SMatrix<f64, NX, NT> = v.fixed_rows::<NX>(0).into_owned();
    let f_yv: SMatrix<f64, NX, NU> = feedthrough.fixed_rows::<NX>(0).into_owned();
    let pinv_t = PivotedQr::new(&v_yv)
        .solve(&SMatrix::<f64, NX, NX>::identity(), 1e-12)
        .ok_or_else(|| invalid("finite basis restricted to [y, y'] has no pseudo-inverse"))?;
    let g = k_r * pinv_t;
    let lhs = SMatrix::<f64, NU, NU>::identity() - g * f_yv;
    PivotedQr::new(&lhs)
        .solve(&g, SOLVE_TOL)
        .ok_or_else(|| invalid("the descriptor gain has no solution on [y, y']"))
}
