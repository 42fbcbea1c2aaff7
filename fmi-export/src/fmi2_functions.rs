//! The names of the FMI 2.0 C functions, the exact set an FMU's shared
//! library exports. The packaging tool turns it into the linker's export
//! list (version script, `.def` file); the binary checks compare a built
//! library's export table with it.

/// Every function of `fmi2Functions.h` (common, Model Exchange and
/// Co-Simulation), in the header's order; [`export_fmu!`](crate::export_fmu)
/// defines each of them.
pub const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[cfg(test)]
mod tests {
    use super::FMI2_FUNCTIONS;

    /// The functions `export_fmu!` defines, read from its source: a function
    /// added there but not here would be hidden by the export list.
    fn defined_by_the_macro() -> Vec<&'static str> {
        let source = include_str!("export.rs");
        source
            .split("extern \"C\" fn ")
            .skip(1)
            .map(|rest| &rest[..rest.find('(').unwrap()])
            .collect()
    }

    #[test]
    fn list_is_what_the_macro_exports() {
        let mut defined = defined_by_the_macro();
        let mut listed = FMI2_FUNCTIONS.to_vec();
        assert_eq!(defined.len(), listed.len(), "{defined:?}");
        defined.sort_unstable();
        listed.sort_unstable();
        assert_eq!(defined, listed);
    }

    #[test]
    fn names_are_unique_fmi2_identifiers() {
        for (i, name) in FMI2_FUNCTIONS.iter().enumerate() {
            assert!(name.starts_with("fmi2"), "{name}");
            assert!(name.chars().all(|c| c.is_ascii_alphanumeric()), "{name}");
            assert!(!FMI2_FUNCTIONS[..i].contains(name), "{name} listed twice");
        }
    }
}
