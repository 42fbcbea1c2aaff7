//! FMI 3.0 Co-Simulation, side by side with the FMI 2.0 layer and from the
//! same declarations: the model ([`CoSimModel`]), its variable table and
//! [`ModelInfo`](crate::ModelInfo) are shared; what is standard-specific
//! lives here: the C types ([`types`]), the function list
//! ([`FMI3_FUNCTIONS`]), the state machine ([`state_machine`]), the FMI 3.0
//! view of the table (arrays, `time`, value references unique over all
//! types: [`model_variables`]), what a get or set touches with its
//! `nValues` check ([`access`]), `modelDescription.xml` ([`xml`]) and
//! `terminalsAndIcons.xml` ([`terminals`]).
//! On top of these: the instance ([`instance`]), the C functions
//! ([`abi`]) and their export ([`export_fmi3!`](crate::export_fmi3)).

pub mod abi;
pub mod access;
mod export;
pub mod functions;
pub(crate) mod instance;
pub mod model_variables;
pub mod state_machine;
pub mod terminals;
pub mod types;
pub mod xml;

pub use functions::FMI3_FUNCTIONS;
pub use model_variables::{array_groups, ArrayGroup, Fmi3Type, Fmi3Variable, ModelVariables};

use crate::model::CoSimModel;

/// The FMI 3.0 view of a model type's table.
pub fn model_variables<M: CoSimModel>() -> Result<ModelVariables, String> {
    ModelVariables::of_table(&crate::variables::<M>())
}

/// The FMI 3.0 `modelDescription.xml` of a model type.
pub fn model_description_xml<M: CoSimModel>() -> Result<String, String> {
    let vars = crate::variables::<M>();
    let view = ModelVariables::of_table(&vars)?;
    Ok(xml::model_description(&M::info(), &vars, &view))
}

/// The `terminalsAndIcons/terminalsAndIcons.xml` of a model type (`None`
/// without terminals).
pub fn terminals_and_icons_xml<M: CoSimModel>() -> Result<Option<String>, String> {
    let vars = crate::variables::<M>();
    let view = ModelVariables::of_table(&vars)?;
    terminals::terminals_and_icons(&M::info(), &vars, &view)
}

/// The instantiation token of a model type (as written into its FMI 3.0
/// XML; distinct from its FMI 2.0 GUID).
pub fn instantiation_token<M: CoSimModel>() -> Result<String, String> {
    let vars = crate::variables::<M>();
    let view = ModelVariables::of_table(&vars)?;
    Ok(xml::instantiation_token(&M::info(), &vars, &view))
}
