//! The design on the tangent coordinates of the Maggi/QR projection at one
//! point (paper Eqs. 9, 11-12): linearise, restrict to `xi = T^T x`, solve
//! the CARE, map the gain back.

use nalgebra::{SMatrix, SVector};

use super::{LqrError, TangentRiccati};
use crate::linearise::{align_basis, linearise_tangent, tangent_basis};
use crate::model::{check_sizes, MultibodyModel};

/// The tangent system and weight at a point, with its basis `J`.
pub(super) struct TangentPoint<
    const NY: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NU: usize,
> {
    pub(super) a: SMatrix<f64, NT, NT>,
    pub(super) b: SMatrix<f64, NT, NU>,
    pub(super) q: SMatrix<f64, NT, NT>,
    pub(super) t: SMatrix<f64, NX, NT>,
    pub(super) j: SMatrix<f64, NY, N>,
}

/// Linearise at `(y, y', u)` and restrict to the tangent basis `J`
/// (aligned with `j_ref` when given, so that gains and Riccati solutions of
/// neighbouring points are expressed in nearby coordinates).
#[allow(clippy::type_complexity)]
pub(super) fn tangent_point<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    j_ref: Option<&SMatrix<f64, NY, N>>,
) -> TangentPoint<NY, N, NX, NT, NU>
where
    M: MultibodyModel<NY, NC, NU>,
{
    const { check_sizes(NY, NC, N, NX, NT) };
    let j = tangent_basis::<M, NY, NC, NU, N>(model, y);
    let j = match j_ref {
        Some(r) => align_basis(&j, r),
        None => j,
    };
    let ts = linearise_tangent::<M, NY, NC, NU, N, NX, NT>(model, y, yd, u, &j);
    TangentPoint {
        a: ts.sys.a,
        b: ts.sys.b,
        q: ts.t.tr_mul(&(q * ts.t)),
        t: ts.t,
        j,
    }
}

/// LTI LQR on the Maggi/QR projection at the reference `(y, y')`, `u`.
#[allow(clippy::too_many_arguments)]
pub fn maggi_lti<
    M,
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
>(
    model: &M,
    y: &SVector<f64, NY>,
    yd: &SVector<f64, NY>,
    u: &SVector<f64, NU>,
    q: &SMatrix<f64, NX, NX>,
    r: &SMatrix<f64, NU, NU>,
) -> Result<SMatrix<f64, NU, NX>, LqrError>
where
    M: MultibodyModel<NY, NC, NU>,
    M: TangentRiccati<NT, NU>,
{
    let tp = tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(model, y, yd, u, q, None);
    let (k, ..) = M::care(&tp.a, &tp.b, &tp.q, r, None)?;
    Ok(k * tp.t.transpose())
}
