//! OverheadCrane: the overhead crane of Otto and Seifried (2018) as an FMI
//! 2.0 co-simulation FMU, the second multibody FMU on the kit. This file is
//! all it takes besides the model ([`model`]): the names, the parameters,
//! how it starts and its one extra output. The `mbs-fmu` kit adds the
//! inputs, coordinates, velocities and the tension as variables, the
//! integrator settings, the stepping through Maggi's formulation, the
//! residuals, energy, slack reporting and the FMU state.

pub mod model;

use fmi_export::{real, ModelInfo, Real, Store, Table};
use mbs_fmu::plant::{Coordinate, Plant, PlantView, Quantity, Start};
use mbs_fmu::{model_info, quantity, FieldBlock};
use mbs_numerics::params::Fields;

use model::{Crane, CraneParams, CraneStart, COORDINATES, INPUTS, TENSION};

/// The crane's own variables.
#[derive(Clone, Debug)]
pub struct Vars {
    phi: Real,
    params: FieldBlock<CraneParams>,
    start: FieldBlock<CraneStart>,
}

/// The crane as a [`Plant`].
pub struct CranePlant;

impl Plant<3, 1, 1> for CranePlant {
    type Model = Crane;
    type Vars = Vars;
    type Extra = ();

    const INPUTS: [Quantity; 1] = INPUTS;
    const COORDINATES: [Coordinate; 3] = COORDINATES;
    const REACTIONS: [Quantity; 1] = TENSION;
    const CABLES: bool = true;

    fn info() -> ModelInfo {
        model_info(
            "OverheadCrane",
            "Overhead crane (Otto and Seifried 2018): trolley on a rail, point load on a cable of \
             fixed length, in redundant coordinates [x_c, x_l, z_l] with one constraint; Maggi's \
             formulation with a QR decomposition of the constraint Jacobian.",
            env!("CARGO_PKG_VERSION"),
        )
    }

    fn declare(t: &mut Table, _inputs: &[&'static str]) -> Vars {
        Vars {
            phi: t.real(quantity(
                real("phi")
                    .output()
                    .describe("Swing angle from the vertical, positive towards +x"),
                "rad",
            )),
            params: FieldBlock::declare(t, &CraneParams::default(), ""),
            start: FieldBlock::declare(t, &CraneStart::default(), ""),
        }
    }

    fn start(store: &Store, vars: &Vars) -> Result<Start<Self, 3, 1, 1>, String> {
        let model = Crane {
            p: vars.params.read(store, CraneParams::default())?,
        };
        let (y, yd) = model.state(&vars.start.read(store, CraneStart::default())?);
        Ok(Start {
            model,
            y,
            yd,
            extra: (),
        })
    }

    fn start_parameters() -> String {
        let names: Vec<_> = CraneStart::leaves().iter().map(|l| l.meta.name).collect();
        names.join(", ")
    }

    fn write_outputs(store: &mut Store, vars: &Vars, v: &PlantView<Self, 3, 1, 1>) {
        store.set_real(vars.phi, v.model.swing(v.y));
    }
}

/// The FMU's model type.
pub type Model = mbs_fmu::MultibodyPlant<CranePlant, 3, 1, 1>;

fmi_export::export_fmu!(crate::Model);
