//! The gain schedule of a plan (paper Eqs. 11-12): none (feedforward
//! alone), one gain at a rest point (LTI, descriptor), a table along the
//! move (LTV), or a design at every sample's desired state (online).

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use mbs_numerics::equilibrium::Equilibrium;
use mbs_numerics::lqr::{maggi_lti, maggi_ltv, GainTable, LqrError, OnlineDesign};

use super::feedforward::Desired;
use crate::controller::config::Mode;

/// The feedback gain on the variant's `[y, y']`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) enum Gain<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    /// Feedforward alone.
    None,
    /// LTI designs.
    Constant(SMatrix<f64, NU, NX>),
    /// The LTV design along the move.
    Table(GainTable<NU, NX>),
    /// Designed at every sample's desired state (`Mode::MaggiOnline`).
    Online(Box<Online<NY, NC, NU, N, NX, NT, NW>>),
}

/// The online design and the desired state it was last made at (the gain
/// is kept while the reference rests there); saved with the FMU state so
/// that a rollback continues the warm starts bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Online<
    const NY: usize,
    const NC: usize,
    const NU: usize,
    const N: usize,
    const NX: usize,
    const NT: usize,
    const NW: usize,
> {
    pub(super) design: OnlineDesign<NY, NC, NU, N, NX, NT, NW>,
    /// Where the last design was made (`None`: none yet). Part of the FMU
    /// state, so it holds no NaN placeholder.
    pub(super) at: Option<Desired<NY, NU>>,
}

impl<
        const NY: usize,
        const NC: usize,
        const NU: usize,
        const N: usize,
        const NX: usize,
        const NT: usize,
        const NW: usize,
    > Online<NY, NC, NU, N, NX, NT, NW>
{
    /// Newton-Kleinman steps of the last design and cold starts so far.
    pub fn work(&self) -> (usize, usize) {
        (self.design.newton_steps, self.design.cold_starts)
    }
}

impl_plan! {
    /// The online design from scratch at the desired state `at`.
    pub(super) fn online_at(
        &self,
        at: Desired<NY, NU>,
    ) -> Result<Gain<NY, NC, NU, N, NX, NT, NW>, LqrError> {
        let mut design = OnlineDesign::default();
        design.update(&self.model, &at.0, &at.1, &at.2, &self.q, &self.r)?;
        Ok(Gain::Online(Box::new(Online {
            design,
            at: Some(at),
        })))
    }

    /// The gain of the mode for a reference resting in `eq` (for the
    /// online design, the design there from scratch).
    pub(super) fn gain_at_rest(
        &self,
        eq: &Equilibrium<NY, NC, NU>,
    ) -> Result<Gain<NY, NC, NU, N, NX, NT, NW>, LqrError> {
        let rest = SVector::<f64, NY>::zeros();
        let (model, q, r) = (&self.model, &self.q, &self.r);
        Ok(match self.mode {
            Mode::FeedforwardOnly | Mode::OdeMinimal => Gain::None,
            Mode::MaggiLti | Mode::MaggiLtv => {
                Gain::Constant(maggi_lti::<M, NY, NC, NU, N, NX, NT, NW>(
                    model, &eq.y, &rest, &eq.u, q, r,
                )?)
            }
            // On stack matrices of the pencil's size: a target's design
            // allocates nothing.
            Mode::Descriptor => Gain::Constant(
                model.descriptor(&eq.y, &rest, &rest, &eq.lambda, &eq.u, q, r)?,
            ),
            Mode::MaggiOnline => self.online_at((eq.y, rest, eq.u))?,
        })
    }

    /// The LTV gain table along `traj` on the grid `t0 + k dt`.
    pub(super) fn gain_along(
        &self,
        traj: &[Desired<NY, NU>],
        t0: f64,
        dt: f64,
    ) -> Result<Gain<NY, NC, NU, N, NX, NT, NW>, LqrError> {
        Ok(Gain::Table(maggi_ltv::<M, NY, NC, NU, N, NX, NT, NW>(
            &self.model,
            traj,
            t0,
            dt,
            &self.q,
            &self.r,
        )?))
    }
}
