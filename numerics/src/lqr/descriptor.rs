//! The descriptor LQR (Bender and Laub 1987) on the linearised DAE of
//! Eq. 5, returned as a gain on `[y, y']`.

use nalgebra::{DMatrix, SMatrix, SVector};

use super::LqrError;
use crate::linearise::linearise_dae;
use crate::model::MultibodyModel;
use crate::riccati::{self, RiccatiError};

/// Descriptor LQR (Bender and Laub 1987) at a static or moving reference
/// `(y, y', y'', lambda, u)`, returned as a gain on `[y, y']`.
///
/// The design acts on the finite dynamics `xi` of the pencil, with
/// consistent states `x = V xi + F u`; restricted to the `[y, y']` rows,
/// `u = -K_r xi` becomes `u = -(I - G F_yv)^{-1} G x_yv`, `G = K_r V_yv^+`.
/// The pencil has the run-time size `2 NY + NC`; the design is made once.
#[allow(clippy::too_many_arguments)] // the reference point is five vectors
pub fn descriptor_lti<M, const NY: usize, const NC: usize, const NU: usize, const NX: usize>(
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
    M: MultibodyModel<NY, NC, NU>,
{
    const { assert!(NX == 2 * NY, "NX = 2 NY") };
    let sys = linearise_dae(model, y, yd, ydd, lambda, u);
    let nyv = NX;
    let nx = sys.a.nrows();
    let mut qx = DMatrix::zeros(nx, nx);
    qx.view_mut((0, 0), (nyv, nyv))
        .copy_from(&DMatrix::from_column_slice(NX, NX, q.as_slice()));
    let rd = DMatrix::from_column_slice(NU, NU, r.as_slice());
    let lqr = riccati::descriptor_lqr(&sys.e, &sys.a, &sys.b, &qx, &rd)?;
    let v_yv = lqr.finite_basis.rows(0, nyv).into_owned();
    let f_yv = lqr.feedthrough.rows(0, nyv).into_owned();
    let pinv = v_yv
        .pseudo_inverse(1e-12)
        .map_err(|e| RiccatiError::InvalidArgument {
            detail: format!("finite basis restricted to [y, y'] has no pseudo-inverse: {e}"),
        })?;
    let kr = &lqr.reduced_care.k;
    // xi = L x holds on consistent states; on [y, y'] rows use V_yv^+.
    let g = kr * pinv;
    let m = g.nrows();
    let lhs = DMatrix::identity(m, m) - &g * f_yv;
    let k = lhs
        .lu()
        .solve(&g)
        .ok_or_else(|| RiccatiError::InvalidArgument {
            detail: "the descriptor gain has no solution on [y, y']".into(),
        })?;
    Ok(SMatrix::from_column_slice(k.as_slice()))
}
