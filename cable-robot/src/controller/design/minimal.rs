//! The ODE comparison controller (`Mode::OdeMinimal`): the synchronous variant's
//! feedforward with an LTI gain on the minimal coordinates
//! `q = [s, l, phi]` (paper Eq. 25).

use nalgebra::{SMatrix, SVector};

use mbs_numerics::equilibrium::{static_equilibrium, Equilibrium};
use mbs_numerics::lqr::{maggi_lti, ModelSizes};
use mbs_numerics::maggi;

use super::plan::{diag, no_gain};
use super::SyncPlan;
use crate::controller::config::{ControllerConfig, ReferenceSpec};
use crate::controller::error::{ConfigError, Problem, ReachError};
use crate::model::{DesignModel, MinimalSway};

/// A gain on the minimal coordinates and their rates.
pub type MinimalGain =
    SMatrix<f64, { <MinimalSway as ModelSizes>::NU }, { <MinimalSway as ModelSizes>::NX }>;

/// The LTI gain on the minimal coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct MinimalFeedback {
    model: MinimalSway,
    pub(super) k: MinimalGain,
}

impl MinimalFeedback {
    /// The LTI design at the platform pose `z`, the synchronous model's
    /// equilibrium there being `sync_eq`.
    pub(super) fn new(
        cfg: &ControllerConfig,
        sync_eq: &Equilibrium<4, 1, 2>,
        z: &[f64; 3],
    ) -> Result<Self, ConfigError> {
        let model = MinimalSway::new(cfg.params);
        let (qm, _) = model.from_synchronous(&sync_eq.y, &SVector::zeros());
        let eq = static_equilibrium(&model, &model.prescribed(z), &qm).map_err(|e| {
            let fields = [ReferenceSpec::x_p_end, ReferenceSpec::z_p_end];
            let why = ReachError::Minimal {
                pose: *z,
                why: e.to_string(),
            };
            ConfigError::new(
                fields.map(|f| ControllerConfig::reference.then(f)),
                Problem::Unreachable(why),
            )
        })?;
        let k = maggi_lti::<MinimalSway, 3, 0, 2, 3, 6, 6, 8>(
            &model,
            &eq.y,
            &SVector::zeros(),
            &eq.u,
            &diag::<6>(&cfg.q),
            &diag::<2>(&cfg.r),
        )
        .map_err(no_gain)?;
        Ok(Self { model, k })
    }

    /// `u = u_d - K (q_hat - q_d)` in minimal coordinates.
    pub(super) fn command(
        &self,
        sync: &SyncPlan,
        t: f64,
        y: &SVector<f64, 6>,
        yd: &SVector<f64, 6>,
    ) -> SVector<f64, 3> {
        let (y_d, yd_d, u_d) = sync.feedforward(t);
        let (q, qd) = self.model.reduce_state(y, yd);
        let (q_d, qd_d) = self.model.from_synchronous(&y_d, &yd_d);
        let x: SVector<f64, 6> = maggi::join(&q, &qd);
        let x_d: SVector<f64, 6> = maggi::join(&q_d, &qd_d);
        self.model.expand_input(&(u_d - self.k * (x - x_d)))
    }
}
