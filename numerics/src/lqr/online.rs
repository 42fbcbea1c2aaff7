//! The LTI design made again at every sample along a moving reference
//! (the paper's real-time scheme).

use nalgebra::{SMatrix, SVector};

use super::tangent::tangent_point;
use super::{LqrError, TangentRiccati};
use crate::model::MultibodyModel;

/// The LTI design made again at every sample along a moving reference
/// (the paper's real-time scheme): linearise at the current desired state, restrict to
/// a tangent basis aligned with the previous sample's, and solve the CARE
/// by Newton-Kleinman from the previous sample's solution.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OnlineDesign<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    /// Basis and Riccati solution of the last design.
    last: Option<(SMatrix<f64, NY, N>, SMatrix<f64, NT, NT>)>,
    /// The gain of the last design, on `[y, y']`.
    pub k: SMatrix<f64, NU, NX>,
    /// Newton-Kleinman steps of the last design (0: the previous solution
    /// solved the new equation to working precision).
    pub newton_steps: usize,
    /// Designs that had to start cold (the first one included).
    pub cold_starts: usize,
}

impl<
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NW: usize,
    > Default for OnlineDesign<NY, NC, NU, N, NX, NT, NW>
{
    fn default() -> Self {
        Self {
            last: None,
            k: SMatrix::zeros(),
            newton_steps: 0,
            cold_starts: 0,
        }
    }
}

impl<
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NW: usize,
    > OnlineDesign<NY, NC, NU, N, NX, NT, NW>
{
    /// The design at `(y, y')`, `u`; the gain is also kept in `self.k`.
    #[allow(clippy::too_many_arguments)]
    pub fn update<M>(
        &mut self,
        model: &M,
        y: &SVector<f64, NY>,
        yd: &SVector<f64, NY>,
        u: &SVector<f64, NU>,
        q: &SMatrix<f64, NX, NX>,
        r: &SMatrix<f64, NU, NU>,
    ) -> Result<&SMatrix<f64, NU, NX>, LqrError>
    where
        M: MultibodyModel<NY, NC, NU>,
        M: TangentRiccati<NT, NU>,
    {
        let j_ref = self.last.as_ref().map(|(j, _)| j);
        let tp = tangent_point::<M, NY, NC, NU, N, NX, NT, NW>(model, y, yd, u, q, j_ref);
        let p0 = self.last.as_ref().map(|(_, p)| p);
        let (k, p, warm, steps) = M::care(&tp.a, &tp.b, &tp.q, r, p0)?;
        if !warm {
            self.cold_starts += 1;
        }
        self.newton_steps = steps;
        self.k = k * tp.t.transpose();
        self.last = Some((tp.j, p));
        Ok(&self.k)
    }
}
