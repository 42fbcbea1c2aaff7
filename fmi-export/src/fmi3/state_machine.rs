//! The FMI 3.0 Co-Simulation state machine (sections 2.3 and 4.2.1) as a
//! table: which call is allowed in which state.
//!
//! What differs from FMI 2.0: values may be read in Instantiated (the
//! start values); an `fmi3Error` in any state takes the instance to
//! Terminated (FMI 2.0 has an Error state), where values can still be read
//! and the instance reset; there is no StepFailed (a discarded step leaves
//! the instance in Step Mode, as it was); Event Mode exists when the
//! importer asked for it (`eventModeUsed`). Configuration modes are in the
//! table for completeness; an FMU without structural parameters refuses to
//! enter them.

/// States of a Co-Simulation instance. Intermediate Update Mode is only
/// ever entered inside the importer's callback, which this layer never
/// calls, so it has no row here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    Instantiated = 0,
    ConfigurationMode = 1,
    InitializationMode = 2,
    EventMode = 3,
    StepMode = 4,
    ReconfigurationMode = 5,
    Terminated = 6,
    Fatal = 7,
}

impl State {
    pub fn from_u8(b: u8) -> Option<State> {
        use State::*;
        [
            Instantiated,
            ConfigurationMode,
            InitializationMode,
            EventMode,
            StepMode,
            ReconfigurationMode,
            Terminated,
            Fatal,
        ]
        .get(usize::from(b))
        .copied()
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The name the standard gives the state (for messages).
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::ConfigurationMode => "Configuration Mode",
            State::InitializationMode => "Initialization Mode",
            State::EventMode => "Event Mode",
            State::StepMode => "Step Mode",
            State::ReconfigurationMode => "Reconfiguration Mode",
            State::Terminated => "Terminated",
            State::Fatal => "Fatal",
        }
    }
}

/// Groups of FMI 3.0 functions that share a row of the standard's table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    Reset,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterEventMode,
    EnterStepMode,
    /// fmi3EvaluateDiscreteStates, fmi3UpdateDiscreteStates
    DiscreteStates,
    Terminate,
    /// fmi3Get{Float64, Int32, ...}
    Get,
    /// fmi3Set{Float64, Int32, ...} (further restricted per variable)
    Set,
    /// fmi3GetClock, fmi3SetClock, the interval and shift functions
    Clock,
    /// Get/Set/Free FMUState, (De)Serialize, SerializedFMUStateSize
    FmuState,
    /// fmi3GetNumberOfVariableDependencies, fmi3GetVariableDependencies
    Dependencies,
    /// fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative
    Derivatives,
    GetOutputDerivatives,
    DoStep,
}

const fn mask(states: &[State]) -> u8 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

use State::*;

/// The super state "FMU State Settable": every state but Fatal.
const SETTABLE: u8 = mask(&[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    StepMode,
    ReconfigurationMode,
    Terminated,
]);

/// `(call, states in which it is allowed)`.
pub const ALLOWED: &[(Call, u8)] = &[
    (Call::SetDebugLogging, SETTABLE),
    // Freeing is always possible, even after Fatal, so no memory leaks.
    (Call::FreeInstance, SETTABLE | Fatal.bit()),
    (Call::Reset, SETTABLE),
    (Call::EnterInitializationMode, mask(&[Instantiated])),
    (Call::ExitInitializationMode, mask(&[InitializationMode])),
    (
        Call::EnterConfigurationMode,
        mask(&[Instantiated, StepMode]),
    ),
    (
        Call::ExitConfigurationMode,
        mask(&[ConfigurationMode, ReconfigurationMode]),
    ),
    (Call::EnterEventMode, mask(&[StepMode])),
    (Call::EnterStepMode, mask(&[EventMode])),
    (Call::DiscreteStates, mask(&[EventMode])),
    (Call::Terminate, mask(&[EventMode, StepMode])),
    (Call::Get, SETTABLE),
    (
        Call::Set,
        mask(&[
            Instantiated,
            ConfigurationMode,
            InitializationMode,
            EventMode,
            StepMode,
            ReconfigurationMode,
        ]),
    ),
    (Call::Clock, mask(&[EventMode])),
    (Call::FmuState, SETTABLE),
    (Call::Dependencies, SETTABLE),
    (
        Call::Derivatives,
        mask(&[InitializationMode, EventMode, StepMode, Terminated]),
    ),
    (Call::GetOutputDerivatives, mask(&[StepMode, Terminated])),
    (Call::DoStep, mask(&[StepMode])),
];

/// Whether `call` is allowed in `state`.
pub fn allowed(call: Call, state: State) -> bool {
    ALLOWED
        .iter()
        .find(|(c, _)| *c == call)
        .is_some_and(|(_, m)| m & state.bit() != 0)
}

/// Where an instance goes when a call in `state` returns `status` (3 =
/// fmi3Error, 4 = fmi3Fatal): an error ends the run (Terminated, where
/// values stay readable and `fmi3Reset` starts over), a fatal error ends
/// the instance. Other statuses leave the state to the call itself.
pub fn after_failure(state: State, fatal: bool) -> State {
    if fatal || state == Fatal {
        Fatal
    } else {
        Terminated
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_covers_every_call_once() {
        for (i, (c, _)) in ALLOWED.iter().enumerate() {
            assert!(ALLOWED[i + 1..].iter().all(|(d, _)| d != c), "{c:?} twice");
        }
        assert_eq!(ALLOWED.len(), 19);
    }

    #[test]
    fn rows_where_fmi3_differs_from_fmi2() {
        // Start values can be read before initialisation.
        assert!(allowed(Call::Get, Instantiated));
        // After an error: values readable, reset possible, no stepping.
        assert!(allowed(Call::Get, Terminated));
        assert!(allowed(Call::Reset, Terminated));
        assert!(!allowed(Call::DoStep, Terminated));
        assert!(!allowed(Call::Set, Terminated));
        assert_eq!(after_failure(StepMode, false), Terminated);
        assert_eq!(after_failure(Instantiated, false), Terminated);
        assert_eq!(after_failure(StepMode, true), Fatal);
        // Event Mode and Step Mode.
        assert!(allowed(Call::EnterEventMode, StepMode));
        assert!(allowed(Call::EnterStepMode, EventMode));
        assert!(!allowed(Call::DoStep, EventMode));
        assert!(allowed(Call::Clock, EventMode));
        assert!(!allowed(Call::Clock, StepMode));
        assert!(allowed(Call::Terminate, EventMode));
        assert!(!allowed(Call::Terminate, InitializationMode));
    }

    #[test]
    fn fatal_allows_only_freeing() {
        for (c, _) in ALLOWED {
            assert_eq!(allowed(*c, Fatal), *c == Call::FreeInstance, "{c:?}");
        }
        for b in 0..8 {
            assert_eq!(State::from_u8(b).map(|s| s as u8), Some(b));
        }
        assert_eq!(State::from_u8(8), None);
    }
}
