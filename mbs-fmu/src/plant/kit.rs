//! The kit's own variables of every multibody plant: the inputs, the
//! coordinates, velocities and reaction forces as outputs, the residuals,
//! the energy, cable slack, and the integrator's parameters (a table,
//! [`Integrator`]).

use nalgebra::SVector;

use fmi_export::{boolean, real, Boolean, Real, Reals, Store, Table};
use mbs_numerics::integrate::Tolerances;
use mbs_numerics::parameters;
use mbs_numerics::quantity::{Coordinate, Quantity};
use mbs_numerics::simulate::SimSettings;

use crate::fields::FieldBlock;
use crate::units::quantity;

parameters! {
    /// The settings of the integrator (Dormand-Prince 5(4) on Eq. 9, with
    /// the end-of-step projection).
    #[derive(Copy)]
    pub struct Integrator {
        rel_tol: "rel_tol", "", Positive, 1e-10, "Relative tolerance of the Dormand-Prince 5(4) integrator", range(1e-12, 0.1);
        abs_tol: "abs_tol", "", Positive, 1e-12, "Absolute tolerance of the integrator", range(1e-14, 1.0);
        max_step: "max_step", "s", Positive, 0.01, "Largest internal integration step", range(1e-4, 1.0);
        baumgarte_alpha: "baumgarte_alpha", "1/s", NonNegative, 0.0, "Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)", range(0.0, 1e3);
    }
}

/// The kit's variables.
#[derive(Clone, Debug)]
pub struct KitVars {
    pub inputs: Reals,
    pub y: Reals,
    pub yd: Reals,
    pub reactions: Reals,
    pub constraint_residual: Real,
    pub velocity_residual: Real,
    pub energy: Real,
    pub drive_work: Real,
    pub tension_min: Option<Real>,
    pub cable_slack: Option<Boolean>,
    pub integrator: FieldBlock<Integrator>,
    /// The drives' limits, where the plant has them.
    pub drive_max: Option<Reals>,
}

/// Category of the slack messages.
pub const LOG_SLACK: &str = "logSlack";

pub(super) fn declare_kit(
    t: &mut Table,
    input_block: Reals,
    cables: bool,
    coords: &[Coordinate],
    reactions: &[Quantity],
    inputs: &[&'static str],
) -> KitVars {
    let outputs = |t: &mut Table, qs: &mut dyn Iterator<Item = Quantity>, feedthrough: bool| {
        t.reals(qs.map(|q| {
            let v = real(q.name).output().describe(q.description);
            let v = if feedthrough { v.depends_on(inputs) } else { v };
            quantity(v, q.unit)
        }))
    };
    let y = outputs(t, &mut coords.iter().map(|c| c.position), false);
    let yd = outputs(t, &mut coords.iter().map(|c| c.velocity), false);
    let reactions = outputs(t, &mut reactions.iter().copied(), true);
    let out = |t: &mut Table, name: &str, unit: &str, text: &str| {
        t.real(quantity(real(name).output().describe(text), unit))
    };
    let constraint_residual = out(
        t,
        "constraint_residual",
        "m",
        "Largest |c_i(y)| of the constraints",
    );
    let velocity_residual = out(
        t,
        "velocity_residual",
        "m/s",
        "Largest |(C y')_i| of the constraints on velocity level",
    );
    let energy = out(
        t,
        "energy",
        "J",
        "Kinetic plus potential energy (drive masses included)",
    );
    let drive_work = out(
        t,
        "drive_work",
        "J",
        "Work done by the drives since the start",
    );
    let (tension_min, cable_slack) =
        if cables {
            (
                Some(
                    t.real(quantity(
                        real("tension_min")
                            .parameter()
                            .start(1.0)
                            .min(0.0)
                            .max(1e6)
                            .describe("Below this tension a cable counts as slack"),
                        "N",
                    )),
                ),
                Some(
                    t.boolean(boolean("cable_slack").output().describe(
                        "A tension fell below tension_min: the model is no longer valid",
                    )),
                ),
            )
        } else {
            (None, None)
        };
    KitVars {
        inputs: input_block,
        y,
        yd,
        reactions,
        constraint_residual,
        velocity_residual,
        energy,
        drive_work,
        tension_min,
        cable_slack,
        integrator: FieldBlock::declare(t, &Integrator::default(), ""),
        drive_max: None,
    }
}

/// The integrator's settings from the store; the error names the
/// parameter.
pub(super) fn read_settings(store: &Store, k: &KitVars) -> Result<SimSettings, String> {
    let s = k.integrator.read(store, Integrator::default())?;
    if s.rel_tol < 1e-14 {
        return Err(format!(
            "parameter 'rel_tol' = {} is below what double precision can deliver (1e-14)",
            s.rel_tol
        ));
    }
    Ok(SimSettings {
        tol: Tolerances {
            rtol: s.rel_tol,
            atol: s.abs_tol,
            h_max: s.max_step,
        },
        baumgarte: s.baumgarte_alpha,
        projection_tol: 1e-12,
    })
}

/// The inputs the drives follow: as set, each saturated to its drive's
/// limit where the plant has drive limits; and whether any was.
pub(super) fn inputs<const NU: usize>(store: &Store, k: &KitVars) -> (SVector<f64, NU>, bool) {
    let mut u = SVector::<f64, NU>::from_column_slice(store.reals(k.inputs));
    let mut saturated = false;
    if let Some(limits) = k.drive_max {
        for (x, &m) in u.iter_mut().zip(store.reals(limits)) {
            let c = x.clamp(-m, m);
            saturated |= c != *x;
            *x = c;
        }
    }
    (u, saturated)
}

/// Category of the drive saturation messages.
pub const LOG_DRIVES: &str = "logDrives";

/// The drive limits `<input>_drive_max`, one per input, with the defaults
/// `limits`.
pub(super) fn declare_drive_limits(t: &mut Table, inputs: &[Quantity], limits: &[f64]) -> Reals {
    t.reals(inputs.iter().zip(limits).map(|(q, &m)| {
        let v = real(format!("{}_drive_max", q.name))
            .parameter()
            .start(m)
            .min(1e-3)
            .max(1e3)
            .describe(format!(
                "Largest magnitude of {} the drive follows; a larger input is saturated to it",
                q.name
            ));
        quantity(v, q.unit)
    }))
}
