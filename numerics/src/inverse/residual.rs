//! The equations of one step of the inverse model.
//!
//! Unknowns at `t_n`: `w = [y_n, lambda_n, u_n]`. Velocities and
//! accelerations are not unknowns; they follow from `y_n` and the history:
//!
//! 1. `v^ = (alpha_0 y_n + sum_j alpha_j y_{n-j}) / h` (BDF),
//!    `v = v^ + G^T (G G^T)^{-1} (b_v - G v^)`, with `G = [C; H](y_n)`,
//!    `b_v = [0; z_d']`: the BDF velocity projected onto the velocity level
//!    of the geometric constraints (Eq. 7 with `c_t = 0`) and of the servo
//!    constraints (Eq. 10 differentiated once);
//! 2. `a^ = (alpha_0 v + sum_j alpha_j v_{n-j}) / h`,
//!    `a = a^ + G^T (G G^T)^{-1} (b_a - G a^)`, `b_a = [-Cdot v; z_d'' - v^T h_yy v]`
//!    (Eq. 8 and Eq. 10 differentiated twice).
//!
//! The residual is then `[c(y_n); h(y_n) - z_d; M a - q(y_n, v) - C^T lambda - B u]`
//! (Eqs. 2, 10, 1). Only the tangential components of `v` and `a` (the null
//! space of `G`) come from the difference formula; this is the
//! Gear-Gupta-Leimkuhler stabilisation (1985) applied on both levels with
//! the multipliers eliminated, i.e. a minimal extension in projected form.
//!
//! # Sizes
//!
//! `G` has `NC + NU <= NY` rows, a size stable Rust cannot name from the
//! const parameters. It is kept in an `NY x NY` matrix whose last
//! `NY - NC - NU` rows are zero, and `(G G^T)^{-1}` in the leading block of
//! another; the loops run over the `NC + NU` rows only.

use nalgebra::{SMatrix, SVector};

use super::output_jets::JetScalar;
use crate::model::{cst, OutputModel};
use crate::reference::OutputJet;

/// The data of one step that do not depend on the unknowns.
#[derive(Clone, Copy, Debug)]
pub struct StepData<const NY: usize, const NU: usize> {
    /// Step size (s).
    pub h: f64,
    /// `alpha_0` of the difference formula.
    pub alpha0: f64,
    /// `sum_{j >= 1} alpha_j y_{n-j}`.
    pub y_hist: SVector<f64, NY>,
    /// `sum_{j >= 1} alpha_j v_{n-j}`.
    pub v_hist: SVector<f64, NY>,
    /// The desired output and its derivatives at `t_n`.
    pub jet: OutputJet<NU>,
}

/// Velocities and accelerations implied by `y_n`, with the constraint
/// Jacobian there.
#[derive(Clone, Copy, Debug)]
pub struct Kinematics<T, const NY: usize, const NC: usize> {
    pub v: SVector<T, NY>,
    pub a: SVector<T, NY>,
    /// `C(y_n)`.
    pub c: SMatrix<T, NC, NY>,
}

/// The residual by blocks: geometric constraints (Eq. 2), servo constraints
/// (Eq. 10), equations of motion (Eq. 1).
#[derive(Clone, Copy, Debug)]
pub struct Residual<T, const NY: usize, const NC: usize, const NU: usize> {
    pub constraints: SVector<T, NC>,
    pub outputs: SVector<T, NU>,
    pub dynamics: SVector<T, NY>,
}

/// `S = (G G^T)^{-1}` in the leading `ng x ng` block of `s` (the rest is
/// left alone) for `G` in the leading `ng` rows of `g`; `false` if `G` is
/// rank deficient.
fn gram_inverse<T: JetScalar, const NY: usize>(
    g: &SMatrix<T, NY, NY>,
    ng: usize,
    s: &mut SMatrix<T, NY, NY>,
) -> bool {
    // G G^T = L D L^T (L unit lower triangular; no square roots on the
    // sequential path of the pivots), the Gram matrix formed entry by
    // entry. The strict lower triangle of `s` takes L, its diagonal 1/D.
    let mut ld = SVector::<T, NY>::zeros();
    for i in 0..ng {
        // ld[k] = L_ik D_k for k < i.
        for j in 0..=i {
            let mut e = T::zero();
            for k in 0..NY {
                e += g[(i, k)] * g[(j, k)];
            }
            for k in 0..j {
                e -= ld[k] * s[(j, k)];
            }
            if j < i {
                ld[j] = e;
                s[(i, j)] = e * s[(j, j)];
            } else {
                // `!(e > 0)` also refuses NaN.
                if !(e > T::zero()) {
                    return false;
                }
                s[(i, i)] = T::one() / e;
            }
        }
    }
    // L^{-1} in place (strict lower triangle; unit diagonal) ...
    for j in 0..ng {
        for i in j + 1..ng {
            let mut e = -s[(i, j)];
            for k in j + 1..i {
                e -= s[(i, k)] * s[(k, j)];
            }
            s[(i, j)] = e;
        }
    }
    // ... and S = L^{-T} D^{-1} L^{-1} into the upper triangle, row by row
    // from the top, so that the entries of L^{-1} still needed (rows >= i)
    // are not yet overwritten, then mirrored.
    for i in 0..ng {
        for j in 0..=i {
            // (L^{-1})_{ii} = 1.
            let mut e = if i == j {
                s[(i, i)]
            } else {
                s[(i, i)] * s[(i, j)]
            };
            for k in i + 1..ng {
                e += s[(k, i)] * s[(k, k)] * s[(k, j)];
            }
            s[(j, i)] = e;
        }
    }
    for i in 0..ng {
        for j in 0..i {
            s[(i, j)] = s[(j, i)];
        }
    }
    true
}

/// `x^ + G^T S (b - G x^)`: the point of `{x : G x = b}` closest to `x^`
/// (`G` and `b` in the leading `ng` rows, `S` from [`gram_inverse`]).
///
/// The defect and the final sum are accumulated in index order: their
/// round-off, amplified by the difference formula, is what shows in `u_d`;
/// that of `S` only scales the small correction.
fn project<T: JetScalar, const NY: usize>(
    g: &SMatrix<T, NY, NY>,
    s: &SMatrix<T, NY, NY>,
    ng: usize,
    x_hat: &SVector<T, NY>,
    b: &SVector<T, NY>,
) -> SVector<T, NY> {
    let mut defect = SVector::<T, NY>::zeros();
    for i in 0..ng {
        let mut gx = T::zero();
        for k in 0..NY {
            gx += g[(i, k)] * x_hat[k];
        }
        defect[i] = b[i] - gx;
    }
    let mut mu = SVector::<T, NY>::zeros();
    for i in 0..ng {
        let mut e = T::zero();
        for k in 0..ng {
            e += s[(i, k)] * defect[k];
        }
        mu[i] = e;
    }
    SVector::from_fn(|k, _| {
        let mut e = T::zero();
        for i in 0..ng {
            e += g[(i, k)] * mu[i];
        }
        x_hat[k] + e
    })
}

/// Velocity and acceleration at `t_n` for positions `y` (steps 1 and 2 above).
pub fn kinematics<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    d: &StepData<NY, NU>,
    y: &SVector<T, NY>,
) -> Kinematics<T, NY, NC>
where
    M: OutputModel<NY, NC, NU>,
    T: JetScalar,
{
    const {
        assert!(
            NC + NU <= NY,
            "more constraints and outputs than coordinates"
        )
    };
    let ng = NC + NU;
    let inv_h: T = cst(1.0 / d.h);
    let alpha0: T = cst(d.alpha0);
    let c = model.constraint_jacobian(y);
    let hj = T::output_jacobian(model, y);
    // G = [C; H], padded with zero rows.
    let g = SMatrix::<T, NY, NY>::from_fn(|i, k| {
        if i < NC {
            c[(i, k)]
        } else if i < ng {
            hj[(i - NC, k)]
        } else {
            T::zero()
        }
    });
    let mut s = SMatrix::<T, NY, NY>::zeros();
    if !gram_inverse(&g, ng, &mut s) {
        let nan = SVector::from_element(cst(f64::NAN));
        return Kinematics { v: nan, a: nan, c };
    }

    let v_hat = (y * alpha0 + d.y_hist.map(cst::<T>)) * inv_h;
    let b_v = SVector::<T, NY>::from_fn(|i, _| {
        if (NC..ng).contains(&i) {
            cst(d.jet.d[1][i - NC])
        } else {
            T::zero()
        }
    });
    let v = project(&g, &s, ng, &v_hat, &b_v);

    let a_hat = (v * alpha0 + d.v_hist.map(cst::<T>)) * inv_h;
    let conv = model.convective(y, &v);
    let curv = T::output_curvature(model, y, &v);
    let b_a = SVector::<T, NY>::from_fn(|i, _| {
        if i < NC {
            -conv[i]
        } else if i < ng {
            cst::<T>(d.jet.d[2][i - NC]) - curv[i - NC]
        } else {
            T::zero()
        }
    });
    let a = project(&g, &s, ng, &a_hat, &b_a);
    Kinematics { v, a, c }
}

/// `[c(y); h(y) - z_d; M a - q(y, v) - C^T lambda - B u]`, with the
/// kinematics it was built on.
pub fn residual<M, T, const NY: usize, const NC: usize, const NU: usize>(
    model: &M,
    d: &StepData<NY, NU>,
    y: &SVector<T, NY>,
    lambda: &SVector<T, NC>,
    u: &SVector<T, NU>,
) -> (Residual<T, NY, NC, NU>, Kinematics<T, NY, NC>)
where
    M: OutputModel<NY, NC, NU>,
    T: JetScalar,
{
    let k = kinematics(model, d, y);
    let dynamics = model.mass_matrix(y) * k.a
        - model.forces(y, &k.v)
        - k.c.transpose() * lambda
        - model.input_matrix(y) * u;
    let r = Residual {
        constraints: model.constraints(y),
        outputs: model.outputs(y) - d.jet.d[0].map(cst::<T>),
        dynamics,
    };
    (r, k)
}
