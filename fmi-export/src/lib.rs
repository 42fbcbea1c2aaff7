//! FMI 2.0 Co-Simulation export layer.
//!
//! An FMU crate declares its variables ([`variables`]), implements
//! [`CoSimModel`] and invokes [`export_fmu!`] once; this crate does
//! everything FMI: the C ABI ([`abi`]), the state machine
//! ([`state_machine`]), the value [`Store`], logging ([`Logger`]), FMU
//! states ([`fmu_state`]), `modelDescription.xml` ([`xml`]) and the HTML
//! documentation ([`docs`]), the describe binaries' `main` ([`describe`])
//! and the list of exported functions ([`FMI2_FUNCTIONS`]). It knows no
//! physics.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
pub mod demo;
pub mod describe;
pub mod docs;
mod export;
mod fmi2_functions;
pub mod fmu_state;
mod hash;
mod instance;
pub mod logger;
pub mod model;
pub mod model_info;
pub mod state_machine;
pub mod store;
pub mod types;
pub mod variables;
pub mod xml;

pub use fmi2_functions::FMI2_FUNCTIONS;
pub use fmu_state::{StateReader, StateWriter};
pub use hash::guid_of;
pub use logger::Logger;
pub use model::{CoSimModel, InstanceContext, ModelError, Status};
pub use model_info::{DefaultExperiment, DisplayUnit, LogCategory, ModelInfo, Unit};
pub use store::{Experiment, Store};
pub use variables::{
    boolean, integer, real, string, validate_table, Causality, Initial, Kind, Value, VarType,
    Variability, Variable,
};

/// `modelDescription.xml` of a model type.
pub fn model_description_xml<M: CoSimModel>() -> String {
    xml::model_description(&M::info(), &M::variables())
}

/// `documentation/index.html` of a model type.
pub fn documentation_html<M: CoSimModel>() -> String {
    docs::documentation(&M::info(), &M::variables())
}

/// The GUID of a model type (as written into its XML).
pub fn guid<M: CoSimModel>() -> String {
    xml::guid(&M::info(), &M::variables())
}

/// [`validate_table`] plus the checks that need the [`ModelInfo`]: units
/// and display units declared, model identifier usable as a file name and
/// C identifier, log categories unique.
pub fn validate_model(info: &ModelInfo, vars: &[Variable]) -> Result<(), Vec<String>> {
    let mut problems = validate_table(vars).err().unwrap_or_default();
    let id = &info.model_identifier;
    let mut chars = id.chars();
    if !chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        problems.push(format!("modelIdentifier '{id}' must be a C identifier"));
    }
    for (i, c) in info.log_categories.iter().enumerate() {
        if info.log_categories[..i].iter().any(|d| d.name == c.name) {
            problems.push(format!("log category '{}' declared twice", c.name));
        }
    }
    for (i, u) in info.unit_definitions.iter().enumerate() {
        if info.unit_definitions[..i].iter().any(|w| w.name == u.name) {
            problems.push(format!("unit '{}' declared twice", u.name));
        }
    }
    for v in vars {
        if let VarType::Real {
            unit, display_unit, ..
        } = &v.ty
        {
            let Some(unit) = unit else { continue };
            match info.unit_definitions.iter().find(|u| &u.name == unit) {
                None => problems.push(format!(
                    "variable '{}': unit '{unit}' is not in the unit definitions",
                    v.name
                )),
                Some(u) => {
                    if let Some(d) = display_unit {
                        if !u.display_units.iter().any(|x| &x.name == d) {
                            problems.push(format!(
                                "variable '{}': display unit '{d}' is not a display unit of '{unit}'",
                                v.name
                            ));
                        }
                    }
                }
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}
