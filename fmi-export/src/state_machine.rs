//! The FMI 2.0 Co-Simulation state machine (section 4.2.4) as a table:
//! which call is allowed in which state.

/// States of a co-simulation slave. `StepComplete` is also the
/// "slaveInitialized" state after `fmi2ExitInitializationMode`; stepping is
/// synchronous, so there is no StepInProgress.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    StepCanceled = 4,
    Terminated = 5,
    Error = 6,
    Fatal = 7,
}

impl State {
    pub(crate) fn from_u8(b: u8) -> Option<State> {
        use State::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .get(usize::from(b))
        .copied()
    }
    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Groups of FMI functions that share a row of the standard's table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi2GetReal/Integer/Boolean/String
    Get,
    /// fmi2SetReal/Integer/Boolean/String (further restricted per variable)
    Set,
    /// Get/Set/Free FMUstate, (De)Serialize, SerializedFMUstateSize
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    /// fmi2GetStatus and its typed variants
    GetStatus,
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

/// Every state but Fatal.
const ALIVE: u8 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// States where values may be inspected.
const INSPECT: u8 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);

/// `(call, states in which it is allowed)`.
pub const ALLOWED: &[(Call, u8)] = &[
    (Call::SetDebugLogging, ALIVE),
    // Freeing is always possible, even after Fatal, so no memory leaks.
    (Call::FreeInstance, ALIVE | Fatal.bit()),
    (Call::SetupExperiment, mask(&[Instantiated])),
    (Call::EnterInitializationMode, mask(&[Instantiated])),
    (Call::ExitInitializationMode, mask(&[InitializationMode])),
    (
        Call::Terminate,
        mask(&[StepComplete, StepFailed, StepCanceled]),
    ),
    (Call::Reset, ALIVE),
    (Call::Get, INSPECT),
    (
        Call::Set,
        mask(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (Call::FmuState, ALIVE),
    (Call::GetDirectionalDerivative, INSPECT),
    (
        Call::SetRealInputDerivatives,
        mask(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Call::GetRealOutputDerivatives,
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Call::DoStep, mask(&[StepComplete])),
    // Only meaningful while an asynchronous step runs, which never happens.
    (Call::CancelStep, 0),
    (
        Call::GetStatus,
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
];

/// Whether `call` is allowed in `state`.
pub fn allowed(call: Call, state: State) -> bool {
    ALLOWED
        .iter()
        .find(|(c, _)| *c == call)
        .is_some_and(|(_, m)| m & state.bit() != 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_covers_every_call_once() {
        for (i, (c, _)) in ALLOWED.iter().enumerate() {
            assert!(ALLOWED[i + 1..].iter().all(|(d, _)| d != c), "{c:?} twice");
        }
        assert_eq!(ALLOWED.len(), 16);
    }

    #[test]
    fn some_rows() {
        assert!(allowed(Call::DoStep, StepComplete));
        assert!(!allowed(Call::DoStep, Instantiated));
        assert!(!allowed(Call::DoStep, Error));
        assert!(!allowed(Call::Get, Instantiated));
        assert!(allowed(Call::Get, Error));
        assert!(allowed(Call::Reset, Error));
        assert!(!allowed(Call::Reset, Fatal));
        assert!(allowed(Call::FreeInstance, Fatal));
        assert!(!allowed(Call::Set, Terminated));
        assert!(!allowed(Call::CancelStep, StepComplete));
        assert_eq!(State::from_u8(7), Some(Fatal));
        assert_eq!(State::from_u8(8), None);
    }
}
