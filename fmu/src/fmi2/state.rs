//! The co-simulation state machine of FMI 2.0 (section 4.2.4 of the standard):
//! each state is one bit, and each function has the mask of the states in which
//! it may be called.

use serde::{Deserialize, Serialize};

/// The state of one instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for the next `fmi2DoStep`.
    StepComplete,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// A call returned `fmi2Error`.
    Error,
    /// A call returned `fmi2Fatal`.
    Fatal,
}

impl State {
    /// This state's bit.
    pub const fn bit(self) -> u32 {
        match self {
            State::Instantiated => 1,
            State::InitializationMode => 1 << 1,
            State::StepComplete => 1 << 2,
            State::StepFailed => 1 << 3,
            State::Terminated => 1 << 4,
            State::Error => 1 << 5,
            State::Fatal => 1 << 6,
        }
    }

    /// The state's name in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    /// Every state, for documentation and tests.
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];
}

const INST: u32 = State::Instantiated.bit();
const INIT: u32 = State::InitializationMode.bit();
const DONE: u32 = State::StepComplete.bit();
const FAIL: u32 = State::StepFailed.bit();
const TERM: u32 = State::Terminated.bit();
const ERR: u32 = State::Error.bit();

/// The FMI functions that take an instance, with their allowed-state masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`.
    Get,
    /// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`, `fmi2SetString`.
    Set,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate`, the serialization functions.
    FmuState,
    /// `fmi2GetDirectionalDerivative`.
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetRealInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetRealOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep` (only legal while an asynchronous step runs: never here).
    CancelStep,
    /// `fmi2GetStatus` and the typed `fmi2Get*Status` functions.
    GetStatus,
}

impl Func {
    /// The mask of states in which the function may be called.
    pub const fn mask(self) -> u32 {
        match self {
            Func::SetDebugLogging => INST | INIT | DONE | FAIL | TERM | ERR,
            Func::SetupExperiment => INST,
            Func::EnterInitializationMode => INST,
            Func::ExitInitializationMode => INIT,
            Func::Terminate => DONE | FAIL,
            Func::Reset => INST | INIT | DONE | FAIL | TERM | ERR,
            Func::Get => INIT | DONE | FAIL | TERM | ERR,
            Func::Set => INST | INIT | DONE,
            Func::FmuState => INST | INIT | DONE | FAIL | TERM | ERR,
            Func::GetDirectionalDerivative => INIT | DONE | FAIL | TERM | ERR,
            Func::SetRealInputDerivatives => INST | INIT | DONE,
            Func::GetRealOutputDerivatives => DONE | FAIL | TERM | ERR,
            Func::DoStep => DONE,
            Func::CancelStep => 0,
            Func::GetStatus => DONE | FAIL | TERM,
        }
    }

    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.mask() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_follow_the_standard() {
        assert!(Func::DoStep.allowed_in(State::StepComplete));
        assert!(!Func::DoStep.allowed_in(State::InitializationMode));
        assert!(!Func::Terminate.allowed_in(State::Terminated));
        assert!(Func::Get.allowed_in(State::Error));
        assert!(!Func::Set.allowed_in(State::Terminated));
        assert!(Func::GetStatus.allowed_in(State::StepFailed));
        for s in State::ALL {
            assert!(!Func::CancelStep.allowed_in(s));
            // Nothing but FreeInstance (which has no mask) is legal after fmi2Fatal.
            for f in [
                Func::Get,
                Func::Set,
                Func::Reset,
                Func::FmuState,
                Func::DoStep,
            ] {
                if s == State::Fatal {
                    assert!(!f.allowed_in(s));
                }
            }
        }
    }
}
