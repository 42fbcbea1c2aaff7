//! What the configuration determines, computed once: the servo-constraint
//! feedforward on the sample grid (paper Eq. 10) and the feedback gain of
//! the chosen LQR design (Eqs. 11-12), both in the design variant's
//! coordinates.

use nalgebra::{DMatrix, DVector};

use mbs_numerics::equilibrium::static_equilibrium;
use mbs_numerics::inverse::{solve_inverse, InverseSettings};
use mbs_numerics::lqr::{descriptor_lti, maggi_lti, maggi_ltv, GainTable};
use mbs_numerics::model::OutputModel;
use mbs_numerics::reference::RestToRest;

use super::config::{err, ConfigError, ControllerConfig, Mode};
use crate::model::{
    CableRobot, CableRobotParams, FixedTrolley, MinimalSway, SynchronousCables, Variant,
};

fn diag(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_diagonal(&DVector::from_row_slice(v))
}

/// Feedforward on the sample grid, in the design variant's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Feedforward {
    t0: f64,
    dt: f64,
    /// `(y_d, y'_d, u_d)` per sample; held after the last one.
    samples: Vec<(DVector<f64>, DVector<f64>, DVector<f64>)>,
}

impl Feedforward {
    fn constant(y: DVector<f64>, u: DVector<f64>) -> Self {
        let n = y.len();
        Self {
            t0: 0.0,
            dt: 1.0,
            samples: vec![(y, DVector::zeros(n), u)],
        }
    }
    pub(crate) fn at(&self, t: f64) -> &(DVector<f64>, DVector<f64>, DVector<f64>) {
        let i = ((t - self.t0) / self.dt + 1e-9).floor();
        let i = if i.is_finite() && i > 0.0 {
            i as usize
        } else {
            0
        };
        &self.samples[i.min(self.samples.len() - 1)]
    }
}

/// The feedback gain on the feedback coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Gain {
    None,
    Constant(DMatrix<f64>),
    Table(GainTable),
}

/// What the configuration determines.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Design {
    pub(crate) ff: Feedforward,
    pub(crate) gain: Gain,
}

/// `[s, l, phi]`, rates, of the synchronous variant's `[s, l, x_p, z_p]`.
pub(crate) fn synchronous_to_minimal(
    p: &CableRobotParams,
    y: &DVector<f64>,
    yd: &DVector<f64>,
) -> (DVector<f64>, DVector<f64>) {
    let (dx, dz) = (y[2] - y[0], y[3] - p.h);
    let (vx, vz) = (yd[2] - yd[0], yd[3]);
    let phi = dx.atan2(dz);
    let phid = (vx * dz - dx * vz) / (dx * dx + dz * dz);
    (
        DVector::from_vec(vec![y[0], y[1], phi]),
        DVector::from_vec(vec![yd[0], yd[1], phid]),
    )
}

/// Feedforward and gain for one variant model.
fn design_for<M: OutputModel>(
    cfg: &ControllerConfig,
    model: &M,
    reference: Option<&[f64; 3]>,
) -> Result<Design, ConfigError> {
    let ny = model.n_coords();
    let nu = model.n_inputs();
    let q = diag(&cfg.q[..2 * ny]);
    let r = diag(&cfg.r[..nu]);
    let reach = |z: &[f64; 3], which: &str| {
        let name = format!("x_p_d_{which}, z_p_d_{which}, delta_p_d_{which}");
        let eq =
            static_equilibrium(model, &cfg.variant_outputs(z), &cfg.guess(z)).map_err(|e| {
                err(
                    name.clone(),
                    format!("the model variant cannot hold this reference: {e}"),
                )
            })?;
        // Cables only pull: an equilibrium with a pushing cable is no pose.
        if let Some(t) = eq.lambda.iter().find(|t| !(**t > 0.0)) {
            return Err(err(
                name,
                format!(
                    "the reference would need a cable tension of {t:.3} N; cables can only pull"
                ),
            ));
        }
        Ok(eq)
    };
    let spec = &cfg.reference;
    let (z_end, moving) = match reference {
        Some(z) => (z, false),
        None => (&spec.z_end, spec.duration > 0.0),
    };
    let end = reach(z_end, "end")?;
    let ff = if moving {
        reach(&spec.z_start, "start")?;
        let law = RestToRest::new(
            cfg.variant_outputs(&spec.z_start),
            cfg.variant_outputs(&spec.z_end),
            spec.t_start,
            spec.duration,
        );
        let t_end = (spec.t_start + spec.duration).max(cfg.t0) + cfg.ts;
        let settings = InverseSettings {
            dt: cfg.ts,
            ..InverseSettings::default()
        };
        let table = solve_inverse(
            model,
            &law,
            &cfg.guess(&spec.z_start),
            cfg.t0,
            t_end,
            &settings,
        )
        .map_err(|e| err("t_ref_duration", format!("the inverse model failed: {e}")))?;
        Feedforward {
            t0: table.t0,
            dt: table.dt,
            samples: (0..table.len())
                .map(|k| (table.y[k].clone(), table.yd[k].clone(), table.u[k].clone()))
                .collect(),
        }
    } else {
        Feedforward::constant(end.y.clone(), end.u.clone())
    };
    let rest = DVector::zeros(ny);
    let riccati = |e: mbs_numerics::lqr::LqrError| {
        err(
            "Q_LQR",
            format!("with these weights (Q_LQR, R_LQR) the Riccati equation has no stabilising solution: {e}"),
        )
    };
    let gain = match cfg.mode {
        Mode::FeedforwardOnly => Gain::None,
        Mode::MaggiLti => {
            Gain::Constant(maggi_lti(model, &end.y, &rest, &end.u, &q, &r).map_err(riccati)?)
        }
        Mode::Descriptor => Gain::Constant(
            descriptor_lti(model, &end.y, &rest, &rest, &end.lambda, &end.u, &q, &r)
                .map_err(riccati)?,
        ),
        Mode::MaggiLtv => {
            if moving {
                let horizon = cfg.ltv_horizon.max(spec.t_start + spec.duration + cfg.ts);
                let n = ((horizon - ff.t0) / cfg.ts).round().max(1.0) as usize + 1;
                let traj: Vec<_> = (0..n)
                    .map(|k| ff.at(ff.t0 + k as f64 * cfg.ts).clone())
                    .collect();
                Gain::Table(maggi_ltv(model, &traj, ff.t0, cfg.ts, &q, &r).map_err(riccati)?)
            } else {
                // Along a constant reference the LTV design is the LTI one.
                Gain::Constant(maggi_lti(model, &end.y, &rest, &end.u, &q, &r).map_err(riccati)?)
            }
        }
        Mode::OdeMinimal => {
            let min = MinimalSway::new(cfg.params);
            let (qm, _) = synchronous_to_minimal(&cfg.params, &end.y, &rest);
            let z = DVector::from_vec(vec![z_end[0], z_end[1]]);
            let eq = static_equilibrium(&min, &z, &qm).map_err(|e| {
                err(
                    "x_p_d_end, z_p_d_end",
                    format!("the minimal model cannot hold this reference: {e}"),
                )
            })?;
            let q6 = diag(&cfg.q[..6]);
            Gain::Constant(
                maggi_lti(&min, &eq.y, &DVector::zeros(3), &eq.u, &q6, &r).map_err(riccati)?,
            )
        }
    };
    Ok(Design { ff, gain })
}

pub(crate) fn design(
    cfg: &ControllerConfig,
    reference: Option<&[f64; 3]>,
) -> Result<Design, ConfigError> {
    let p = cfg.params;
    match cfg.variant {
        Variant::Full => design_for(cfg, &CableRobot::new(p), reference),
        Variant::FixedTrolley => design_for(cfg, &FixedTrolley::new(p, cfg.start.s), reference),
        _ => design_for(cfg, &SynchronousCables::new(p), reference),
    }
}
