//! FMI 2.0 Co-Simulation export layer.
//!
//! An FMU crate declares its variables once in a [`Table`] ([`table`],
//! [`variables`]), implements [`CoSimModel`] and invokes [`export_fmu!`]
//! once; this crate does everything FMI: the C ABI ([`abi`]), the state
//! machine ([`state_machine`]), the value [`Store`], logging ([`Logger`],
//! with [`conditions`] for repeated conditions), FMU states
//! ([`fmu_state`]), `modelDescription.xml` ([`xml`]), the HTML
//! documentation ([`docs`]), the describe binaries' `main` ([`describe`])
//! and the list of exported functions ([`FMI2_FUNCTIONS`]). It knows no
//! physics.
//!
//! A restored FMU state is checked like a configuration: the layer checks
//! its own part (time, experiment, every value against the variable table)
//! and decodes within a budget ([`CoSimModel::state_budget`]); the model
//! checks its part in [`CoSimModel::load_state`] ([`inspect`] helps); a
//! refused state leaves the instance as it was.
//!
//! Test support lives outside: the reference model `DemoOscillator` in the
//! `fmi-export-demo` crate, an in-process host in `fmi-test-host`.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod abi;
mod budget;
pub mod conditions;
pub mod describe;
pub mod docs;
mod export;
mod fmi2_functions;
pub mod fmi3;
pub mod fmu_state;
mod hash;
pub mod inspect;
mod instance;
pub mod logger;
pub mod model;
pub mod model_info;
pub mod state_machine;
pub mod store;
pub mod table;
pub mod types;
pub mod variables;
pub mod xml;

pub use conditions::{Condition, Report};
pub use fmi2_functions::FMI2_FUNCTIONS;
pub use fmi3::FMI3_FUNCTIONS;
pub use fmu_state::{StateReader, StateWriter};
pub use hash::guid_of;
pub use logger::Logger;
pub use model::{
    declared, time_tolerance, CoSimModel, InstanceContext, ModelError, Restored, Status,
    DEFAULT_STATE_BUDGET,
};
pub use model_info::{
    DefaultExperiment, DisplayUnit, EnumItem, EnumType, LogCategory, ModelInfo, Terminal, Unit,
};
pub use store::{Experiment, Store};
pub use table::{Boolean, Integer, Real, Reals, Str, Table};
pub use variables::{
    boolean, enumeration, integer, real, seed, string, validate_table, Causality, Initial, Kind,
    Value, VarType, Variability, Variable,
};

/// The variable table of a model type.
pub fn variables<M: CoSimModel>() -> Vec<Variable> {
    declared::<M>().0
}

/// `modelDescription.xml` of a model type.
pub fn model_description_xml<M: CoSimModel>() -> String {
    xml::model_description(&M::info(), &variables::<M>())
}

/// `documentation/index.html` of a model type.
pub fn documentation_html<M: CoSimModel>() -> String {
    docs::documentation(&M::info(), &variables::<M>())
}

/// The GUID of a model type (as written into its XML).
pub fn guid<M: CoSimModel>() -> String {
    xml::guid(&M::info(), &variables::<M>())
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
    for (i, t) in info.type_definitions.iter().enumerate() {
        if info.type_definitions[..i].iter().any(|w| w.name == t.name) {
            problems.push(format!("type '{}' declared twice", t.name));
        }
        if t.items.is_empty() {
            problems.push(format!("enumeration type '{}' has no items", t.name));
        }
        for (j, it) in t.items.iter().enumerate() {
            if t.items[..j]
                .iter()
                .any(|o| o.name == it.name || o.value == it.value)
            {
                problems.push(format!(
                    "enumeration type '{}': item '{}' ({}) repeats a name or value",
                    t.name, it.name, it.value
                ));
            }
        }
    }
    for (i, u) in info.unit_definitions.iter().enumerate() {
        if info.unit_definitions[..i].iter().any(|w| w.name == u.name) {
            problems.push(format!("unit '{}' declared twice", u.name));
        }
    }
    for v in vars {
        if let VarType::Enumeration {
            declared_type,
            start,
        } = &v.ty
        {
            match info.enum_type(declared_type) {
                None => problems.push(format!(
                    "variable '{}': enumeration type '{declared_type}' is not in the type definitions",
                    v.name
                )),
                Some(t) => {
                    if let Some(s) = start {
                        if t.item_name(*s).is_none() {
                            problems.push(format!(
                                "variable '{}': start value {s} is not an item of '{declared_type}'",
                                v.name
                            ));
                        }
                    }
                }
            }
        }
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
