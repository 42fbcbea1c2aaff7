//! The controller's own model checked before the weights and the
//! reference are used, so that a refusal names the parameter at fault:
//! finite derived quantities, a static equilibrium with the cables in
//! tension at every pose the design uses, and a linearisation there that
//! can be stabilised at all (the CARE of the Maggi/QR projection, paper
//! Eqs. 11-12, with the weight-independent `Q = I`, `R = I`: it has a
//! stabilising solution exactly when `(A, B)` is stabilisable).
//!
//! A failing check is blamed on the model when the paper's model (the
//! defaults) passes it at the same pose, naming the model parameters whose
//! default alone makes it pass (all that differ when none does alone); on
//! the pose otherwise.

use nalgebra::{SMatrix, SVector};

use mbs_numerics::lqr::maggi_lti;
use mbs_numerics::params::FieldId;

use super::reach::reach;
use super::{FixedPlan, FullPlan, SyncPlan};
use crate::controller::config::{
    CommandLimits, ControllerConfig, Mode, ReferenceSource, ReferenceSpec,
};
use crate::controller::error::{ConfigError, ModelCheck, ModelFault, Problem};
use crate::model::{
    CableRobot, CableRobotParams, FixedTrolley, StartPose, SynchronousCables, Variant,
};

type C = ControllerConfig;

impl_plan! {
    /// The equilibrium of `model` at the pose `z` with commands within
    /// `limits` and, with `feedback`, the weight-independent CARE of its
    /// linearisation there.
    pub(super) fn model_fault(
        model: &M,
        z: &[f64; 3],
        limits: &CommandLimits,
        feedback: bool,
    ) -> Result<(), ModelFault> {
        let eq = reach(model, z).map_err(ModelFault::Hold)?;
        // The drives hold the platform at rest with u = F / k: within the
        // commands' limits or not at all.
        let u = model.expand_input(&eq.u);
        let limit = [limits.u_s_max, limits.u_l_max, limits.u_l_max];
        if let Some(i) = (0..3).find(|&i| !(u[i].abs() <= limit[i])) {
            return Err(ModelFault::Drive {
                input: i,
                command: u[i],
                limit: limit[i],
            });
        }
        if feedback {
            let rest = SVector::<f64, NY>::zeros();
            let (q, r) = (SMatrix::<f64, NX, NX>::identity(), SMatrix::<f64, NU, NU>::identity());
            maggi_lti::<M, NY, NC, NU, N, NX, NT, NW>(model, &eq.y, &rest, &eq.u, &q, &r)
                .map_err(ModelFault::Stabilise)?;
        }
        Ok(())
    }
}

/// The check at `z` of the design variant of `cfg` built on `params` (the
/// minimal-coordinate design parametrises the synchronous model, whose
/// test it shares).
fn fault(
    cfg: &ControllerConfig,
    params: CableRobotParams,
    z: &[f64; 3],
    feedback: bool,
) -> Result<(), ModelFault> {
    let limits = &cfg.limits;
    match (cfg.variant, cfg.mode) {
        (_, Mode::OdeMinimal) | (Variant::Synchronous, _) => {
            SyncPlan::model_fault(&SynchronousCables::new(params), z, limits, feedback)
        }
        (Variant::Full, _) => FullPlan::model_fault(&CableRobot::new(params), z, limits, feedback),
        (Variant::FixedTrolley, _) => {
            FixedPlan::model_fault(&FixedTrolley::new(params, cfg.start.s), z, limits, feedback)
        }
    }
}

/// The poses the design of `cfg` uses, with the fields that set them and
/// what they are; the first is where the gain is designed.
fn poses(
    cfg: &ControllerConfig,
    reference: Option<&[f64; 3]>,
) -> Vec<([f64; 3], Vec<FieldId>, &'static str)> {
    let of = |fields: [FieldId; 3]| fields.map(|f| C::reference.then(f)).to_vec();
    let spec = &cfg.reference;
    match (reference, cfg.reference_source) {
        (Some(z), _) => vec![(*z, of(ReferenceSpec::END), "held reference")],
        (None, ReferenceSource::Inputs) => {
            let s = &cfg.start;
            let fields = [StartPose::x_p, StartPose::z_p, StartPose::delta_p];
            vec![(
                [s.x_p, s.z_p, s.delta_p],
                fields.map(|f| C::start.then(f)).to_vec(),
                "start pose",
            )]
        }
        (None, ReferenceSource::Parameters) => {
            let mut out = vec![(spec.end(), of(ReferenceSpec::END), "reference's end pose")];
            if spec.duration > 0.0 {
                out.push((
                    spec.start(),
                    of(ReferenceSpec::START),
                    "reference's start pose",
                ));
            }
            out
        }
    }
}

/// Refuse a model of `cfg` that cannot work at the poses its design uses
/// (`reference`: a constant reference there), naming the model parameters
/// at fault, or the pose when the paper's model cannot work there either.
pub(crate) fn check_model(
    cfg: &ControllerConfig,
    reference: Option<&[f64; 3]>,
) -> Result<(), ConfigError> {
    let p = cfg.params;
    p.check_derived().map_err(|(fields, why)| {
        ConfigError::new(
            fields.into_iter().map(|f| C::params.then(f)),
            Problem::Model(why),
        )
    })?;
    let feedback = cfg.mode != Mode::FeedforwardOnly;
    for (k, (z, pose_fields, what)) in poses(cfg, reference).into_iter().enumerate() {
        // The gain is designed at the first pose only.
        let feedback = feedback && k == 0;
        let Err(f) = fault(cfg, p, &z, feedback) else {
            continue;
        };
        let at =
            |p: CableRobotParams| fault(cfg, p, &z, matches!(f, ModelFault::Stabilise(_))).is_ok();
        let culprits: Option<Vec<FieldId>> = p
            .culprits(at)
            .map(|fields| fields.into_iter().map(|f| C::params.then(f)).collect());
        let (check, model): (_, Vec<FieldId>) = match (culprits, f) {
            // A command beyond its limit: the model and the limit.
            (Some(mut fields), f @ ModelFault::Drive { input, .. }) => {
                fields.push(C::limits.then(if input == 0 {
                    CommandLimits::u_s_max
                } else {
                    CommandLimits::u_l_max
                }));
                (ModelCheck::new(f, z, what, true), fields)
            }
            (Some(fields), f) => (ModelCheck::new(f, z, what, true), fields),
            (None, ModelFault::Hold(e)) => {
                return Err(ConfigError::new(pose_fields, Problem::Unreachable(e)))
            }
            (None, f) => (ModelCheck::new(f, z, what, false), pose_fields),
        };
        return Err(ConfigError::new(
            model,
            Problem::ModelCheck(Box::new(check)),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::TwoDofController;

    fn refusal(cfg: ControllerConfig) -> ConfigError {
        TwoDofController::new(cfg).expect_err("refused")
    }

    fn with(f: impl FnOnce(&mut ControllerConfig)) -> ControllerConfig {
        let mut cfg = ControllerConfig::default();
        f(&mut cfg);
        cfg
    }

    #[test]
    fn the_default_model_passes_at_every_mode_and_variant() {
        for (mode, variant) in [
            (Mode::MaggiLti, Variant::Full),
            (Mode::Descriptor, Variant::Full),
            (Mode::MaggiLti, Variant::FixedTrolley),
            (Mode::OdeMinimal, Variant::Synchronous),
        ] {
            let cfg = with(|c| (c.mode, c.variant) = (mode, variant));
            assert_eq!(check_model(&cfg, None), Ok(()), "{mode:?} {variant:?}");
        }
    }

    #[test]
    fn a_model_that_cannot_hold_the_pose_names_its_parameter_not_the_pose() {
        // Attachment points 10 m above the centre of gravity: at the
        // default pose a cable would have to push.
        let e = refusal(with(|c| c.params.h = 10.0));
        assert_eq!(e.name, "h");
        let Problem::ModelCheck(c) = &e.problem else {
            panic!("{e}")
        };
        assert!(
            c.model_at_fault && matches!(c.fault, ModelFault::Hold(_)),
            "{e}"
        );
        assert!(e.to_string().contains("reference's end pose"), "{e}");
        // Beside a harmless change, only the parameter at fault is named.
        let e = refusal(with(|c| (c.params.h, c.params.m_p) = (10.0, 20.0)));
        assert_eq!(e.name, "h", "{e}");
    }

    #[test]
    fn a_model_that_cannot_be_stabilised_names_its_parameter_not_the_weights() {
        // With the attachment points at the centre of gravity the fixed
        // trolley cannot act on the platform's rotation.
        let e = refusal(with(|c| {
            (c.variant, c.params.h) = (Variant::FixedTrolley, 0.0)
        }));
        assert_eq!(e.name, "h", "{e}");
        let Problem::ModelCheck(c) = &e.problem else {
            panic!("{e}")
        };
        assert!(
            c.model_at_fault && matches!(c.fault, ModelFault::Stabilise(_)),
            "{e}"
        );
        assert!(e.to_string().contains("Q = I, R = I"), "{e}");
        // The same model without feedback needs no stabilisable linearisation.
        let cfg = with(|c| {
            (c.variant, c.params.h, c.mode) = (Variant::FixedTrolley, 0.0, Mode::FeedforwardOnly)
        });
        assert_eq!(check_model(&cfg, None), Ok(()));
    }

    #[test]
    fn a_pose_the_paper_model_cannot_hold_names_the_pose() {
        // The platform above the trolley's rail: no model holds it there.
        let e = refusal(with(|c| c.reference.z_p_end = -1.0));
        assert_eq!(e.name, "x_p_d_end, z_p_d_end, delta_p_d_end", "{e}");
        assert!(matches!(e.problem, Problem::Unreachable(_)), "{e}");
        // And with a changed model as well, the pose is still to blame.
        let e = refusal(with(|c| (c.reference.z_p_end, c.params.m_p) = (-1.0, 20.0)));
        assert_eq!(e.name, "x_p_d_end, z_p_d_end, delta_p_d_end", "{e}");
    }

    #[test]
    fn a_model_whose_drives_cannot_hold_the_platform_names_it_and_the_limit() {
        // 10 t on two winches of 2e4 N s/m: holding it needs 2.45 m/s.
        let e = refusal(with(|c| c.params.m_p = 1e4));
        assert_eq!(e.name, "m_p, u_l_max", "{e}");
        let Problem::ModelCheck(c) = &e.problem else {
            panic!("{e}")
        };
        let ModelFault::Drive {
            input,
            command,
            limit,
        } = c.fault
        else {
            panic!("{e}")
        };
        assert_eq!((input, limit), (1, 1.0));
        assert!((command.abs() - 1e4 * 9.81 / 2.0 / 2e4).abs() < 0.05, "{e}");
        // Within a larger limit the same model holds it.
        let cfg = with(|c| (c.params.m_p, c.limits.u_l_max) = (1e4, 3.0));
        assert_eq!(check_model(&cfg, None), Ok(()));
    }

    #[test]
    fn derived_quantities_name_what_they_derive_from() {
        let cfg = with(|c| (c.params.m_p, c.params.g) = (1e300, 1e300));
        let e = check_model(&cfg, None).unwrap_err();
        assert_eq!(e.name, "m_p, g", "{e}");
    }

    #[test]
    fn on_a_verified_model_a_riccati_failure_names_the_weights() {
        // No state weight: the undamped sway stays on the imaginary axis.
        let cfg = with(|c| c.q = [0.0; 12]);
        assert_eq!(check_model(&cfg, None), Ok(()));
        let e = refusal(cfg);
        assert_eq!(e.name, "Q_LQR, R_LQR", "{e}");
        assert!(matches!(e.problem, Problem::NoGain(_)), "{e}");
    }
}
