//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, section 4.2.4) as one table.
//!
//! Every entry point looks itself up in [`ALLOWED`] before doing anything; a call in a state
//! not listed is refused with `fmi2Error` and the log line
//! `fmi2DoStep: illegal call in state Instantiated`.
//!
//! Which variables may be set in which state (the table's footnotes) is decided per variable
//! in [`crate::instance`].

/// The state of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// After initialization or a successful `fmi2DoStep`.
    StepComplete,
    /// After an `fmi2DoStep` that returned `fmi2Discard`.
    StepFailed,
    /// After `fmi2CancelStep` (never reached: this layer steps synchronously).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call returned `fmi2Error`.
    Error,
    /// After a call returned `fmi2Fatal`.
    Fatal,
}

impl State {
    /// Every state, in the order of the bits of a [`Mask`].
    pub const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's bit in a [`Mask`].
    pub const fn bit(self) -> Mask {
        1 << self as u8
    }

    /// The name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    /// The byte used in serialized FMU states.
    pub fn to_byte(self) -> u8 {
        self as u8
    }

    /// Inverse of [`State::to_byte`].
    pub fn from_byte(b: u8) -> Option<State> {
        State::ALL.get(b as usize).copied()
    }
}

/// A set of states, one bit per state in the order of [`State::ALL`].
pub type Mask = u16;

const I: Mask = State::Instantiated.bit();
const N: Mask = State::InitializationMode.bit();
const C: Mask = State::StepComplete.bit();
const F: Mask = State::StepFailed.bit();
const X: Mask = State::StepCanceled.bit();
const T: Mask = State::Terminated.bit();
const E: Mask = State::Error.bit();
const Z: Mask = State::Fatal.bit();

/// Every FMI 2.0 CS function that takes an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// The state table: for each function, the states in which it may be called.
///
/// Columns of the standard's table: I instantiated, N initialization mode, C step complete,
/// F step failed, X step canceled, T terminated, E error, Z fatal. (The standard's "step in
/// progress" never occurs: `canRunAsynchronuously` is false.) `fmi2FreeInstance` is allowed
/// everywhere, including after a fatal error, so that a master can always clean up.
pub const ALLOWED: &[(Func, Mask)] = &[
    (Func::SetDebugLogging, I | N | C | F | X | T | E),
    (Func::FreeInstance, I | N | C | F | X | T | E | Z),
    (Func::SetupExperiment, I),
    (Func::EnterInitializationMode, I),
    (Func::ExitInitializationMode, N),
    (Func::Terminate, C | F),
    (Func::Reset, I | N | C | F | X | T | E),
    (Func::GetReal, N | C | F | X | T | E),
    (Func::GetInteger, N | C | F | X | T | E),
    (Func::GetBoolean, N | C | F | X | T | E),
    (Func::GetString, N | C | F | X | T | E),
    (Func::SetReal, I | N | C),
    (Func::SetInteger, I | N | C),
    (Func::SetBoolean, I | N | C),
    (Func::SetString, I | N | C),
    (Func::GetFMUstate, I | N | C | F | X | T | E),
    (Func::SetFMUstate, I | N | C | F | X | T | E),
    (Func::FreeFMUstate, I | N | C | F | X | T | E),
    (Func::SerializedFMUstateSize, I | N | C | F | X | T | E),
    (Func::SerializeFMUstate, I | N | C | F | X | T | E),
    (Func::DeSerializeFMUstate, I | N | C | F | X | T | E),
    (Func::GetDirectionalDerivative, N | C | F | X | T | E),
    (Func::SetRealInputDerivatives, I | N | C),
    (Func::GetRealOutputDerivatives, C | F | X | T | E),
    (Func::DoStep, C),
    (Func::CancelStep, 0),
    (Func::GetStatus, C | F | X | T),
    (Func::GetRealStatus, C | F | X | T),
    (Func::GetIntegerStatus, C | F | X | T),
    (Func::GetBooleanStatus, C | F | X | T),
    (Func::GetStringStatus, C | F | X | T),
];

impl Func {
    /// The C name, e.g. `fmi2DoStep`.
    pub fn c_name(self) -> &'static str {
        match self {
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::FreeInstance => "fmi2FreeInstance",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::GetReal => "fmi2GetReal",
            Func::GetInteger => "fmi2GetInteger",
            Func::GetBoolean => "fmi2GetBoolean",
            Func::GetString => "fmi2GetString",
            Func::SetReal => "fmi2SetReal",
            Func::SetInteger => "fmi2SetInteger",
            Func::SetBoolean => "fmi2SetBoolean",
            Func::SetString => "fmi2SetString",
            Func::GetFMUstate => "fmi2GetFMUstate",
            Func::SetFMUstate => "fmi2SetFMUstate",
            Func::FreeFMUstate => "fmi2FreeFMUstate",
            Func::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Func::SerializeFMUstate => "fmi2SerializeFMUstate",
            Func::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Func::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2GetStatus",
            Func::GetRealStatus => "fmi2GetRealStatus",
            Func::GetIntegerStatus => "fmi2GetIntegerStatus",
            Func::GetBooleanStatus => "fmi2GetBooleanStatus",
            Func::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states in which the function may be called.
    pub fn allowed(self) -> Mask {
        ALLOWED
            .iter()
            .find(|(f, _)| *f == self)
            .map(|(_, m)| *m)
            .unwrap_or(0)
    }

    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_has_exactly_one_row() {
        for (f, _) in ALLOWED {
            assert_eq!(ALLOWED.iter().filter(|(g, _)| g == f).count(), 1, "{f:?}");
        }
        assert_eq!(ALLOWED.len(), 31);
    }

    #[test]
    fn free_instance_works_everywhere_and_do_step_only_after_initialization() {
        for s in State::ALL {
            assert!(Func::FreeInstance.allowed_in(s));
            assert_eq!(Func::DoStep.allowed_in(s), s == State::StepComplete);
            assert_eq!(Func::Reset.allowed_in(s), s != State::Fatal);
        }
    }

    #[test]
    fn state_bytes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_byte(s.to_byte()), Some(s));
        }
        assert_eq!(State::from_byte(8), None);
    }
}
