//! The servo-constraint feedforward `(y_d, y'_d, u_d)` (paper Eq. 10) in
//! the design variant's coordinates: tabulated on the sample grid for the
//! move of the parameters, or marched with the samples along the targets
//! of the inputs.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use mbs_numerics::equilibrium::Equilibrium;
use mbs_numerics::inverse::{InverseMarcher, InverseSettings};
use mbs_numerics::reference::Move;

/// `(y_d, y'_d, u_d)` of a variant with `NY` coordinates and `NU` inputs.
pub(crate) type Desired<const NY: usize, const NU: usize> =
    (SVector<f64, NY>, SVector<f64, NY>, SVector<f64, NU>);

/// Feedforward on the sample grid, in the design variant's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FeedforwardTable<const NY: usize, const NU: usize> {
    pub(super) t0: f64,
    pub(super) dt: f64,
    /// `(y_d, y'_d, u_d)` per sample; held after the last one.
    pub(super) samples: Vec<Desired<NY, NU>>,
}

impl<const NY: usize, const NU: usize> FeedforwardTable<NY, NU> {
    pub(super) fn constant(y: SVector<f64, NY>, u: SVector<f64, NU>) -> Self {
        Self {
            t0: 0.0,
            dt: 1.0,
            samples: vec![(y, SVector::zeros(), u)],
        }
    }

    pub(crate) fn at(&self, t: f64) -> &Desired<NY, NU> {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.samples[i.min(self.samples.len() - 1)]
    }
}

/// A move under way from the targets of the inputs: the move
/// (`reference::Move`, retargeted from its own jet when a new target
/// arrives) and the inverse model marching along it with the samples.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct March<const NY: usize, const NC: usize, const NU: usize> {
    pub(super) mv: Move<NU>,
    pub(super) marcher: InverseMarcher<NY, NC, NU>,
    /// A slack cable on this move was reported.
    pub(super) slack_reported: bool,
}

/// The reference from the inputs: it starts at rest where the first
/// estimate puts the platform; every new target starts a move from the
/// current desired output and its first four derivatives
/// (`reference::Move`), along which the servo-constraint inverse model
/// marches one grid step per sample. Marching costs the same few
/// microseconds at every sample; tabulating a whole move when its target
/// arrives would cost a thousand of those steps in one sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Live<const NY: usize, const NC: usize, const NU: usize> {
    pub(super) settings: InverseSettings,
    /// Duration of every move (s).
    pub(super) duration: f64,
    /// End of the LTV design horizon (s), as for the parameters.
    pub(super) ltv_horizon: f64,
    /// What the desired state is before the first estimate: the
    /// equilibrium at the configured start pose.
    pub(super) rest: Equilibrium<NY, NC, NU>,
    pub(super) march: Option<March<NY, NC, NU>>,
    /// The last target refused (reported once, until another one comes).
    pub(super) refused: Option<SVector<f64, NU>>,
}

impl<const NY: usize, const NC: usize, const NU: usize> Live<NY, NC, NU> {
    fn desired(&self) -> Desired<NY, NU> {
        match &self.march {
            Some(m) => {
                let s = m.marcher.sample();
                (s.y, s.yd, s.u)
            }
            None => (self.rest.y, SVector::zeros(), self.rest.u),
        }
    }
}

/// Where the feedforward comes from.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Feedforward<const NY: usize, const NC: usize, const NU: usize> {
    /// Tabulated at initialisation for the move of the parameters.
    Table(FeedforwardTable<NY, NU>),
    /// Marched with the samples along the targets of the inputs.
    Live(Box<Live<NY, NC, NU>>),
}

impl<const NY: usize, const NC: usize, const NU: usize> Feedforward<NY, NC, NU> {
    /// The desired state and input at `t` (for the live reference: at the
    /// last sample, which is `t` once the sample has advanced it).
    pub(super) fn at(&self, t: f64) -> Desired<NY, NU> {
        match self {
            Feedforward::Table(tab) => *tab.at(t),
            Feedforward::Live(live) => live.desired(),
        }
    }
}
