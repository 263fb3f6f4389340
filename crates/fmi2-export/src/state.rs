//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4, the table of
//! "allowed function calls" per state), as data: one [`StateSet`] per
//! function, checked in one place, [`check`].
//!
//! `startAndEnd` is not a state of an instance (no instance exists then), and
//! `stepInProgress` / `stepCanceled` are never entered: `fmi2DoStep` is
//! synchronous (`canRunAsynchronuously` is not declared).

use std::fmt;

/// A state of an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl State {
    /// Every state, in the order of their bits and serialized bytes.
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The standard's name of the state, as in the log message.
    pub const fn name(self) -> &'static str {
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

    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// The byte of the serialized FMU state.
    pub const fn to_byte(self) -> u8 {
        self as u8
    }

    /// Inverse of [`State::to_byte`].
    pub fn from_byte(byte: u8) -> Option<State> {
        State::ALL.get(usize::from(byte)).copied()
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of states (a bit mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateSet(u8);

impl StateSet {
    const fn of(states: &[State]) -> StateSet {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        StateSet(bits)
    }

    /// The set less `state`.
    const fn without(self, state: State) -> StateSet {
        StateSet(self.0 & !state.bit())
    }

    /// Whether `state` is in the set.
    pub const fn contains(self, state: State) -> bool {
        self.0 & state.bit() != 0
    }
}

use State::*;

/// Every state but `fatal`: `fmi2Reset`, the FMU-state functions,
/// `fmi2SetDebugLogging`; and `fmi2CancelStep`, which the standard allows
/// only in `stepInProgress` (never entered here): it answers with its
/// capability message in any live state instead.
const LIVE: StateSet = ANY.without(Fatal);
/// Getters: from initialization mode on, including `error` for diagnosis.
const READABLE: StateSet = LIVE.without(Instantiated);
/// Setters (the per-variable rules narrow this further).
const WRITABLE: StateSet = StateSet::of(&[Instantiated, InitializationMode, StepComplete]);
/// `fmi2FreeInstance`: always, even after `fmi2Fatal`, so memory is returned.
const ANY: StateSet = StateSet::of(&State::ALL);

/// The instance functions of the FMI 2.0 common and Co-Simulation API.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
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

impl Function {
    /// The C name, as in log messages.
    pub const fn name(self) -> &'static str {
        match self {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFMUstate => "fmi2GetFMUstate",
            Function::SetFMUstate => "fmi2SetFMUstate",
            Function::FreeFMUstate => "fmi2FreeFMUstate",
            Function::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFMUstate => "fmi2SerializeFMUstate",
            Function::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::GetRealStatus => "fmi2GetRealStatus",
            Function::GetIntegerStatus => "fmi2GetIntegerStatus",
            Function::GetBooleanStatus => "fmi2GetBooleanStatus",
            Function::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states in which the standard allows the call.
    pub const fn allowed(self) -> StateSet {
        match self {
            Function::FreeInstance => ANY,
            Function::SetDebugLogging
            | Function::CancelStep
            | Function::Reset
            | Function::GetFMUstate
            | Function::SetFMUstate
            | Function::FreeFMUstate
            | Function::SerializedFMUstateSize
            | Function::SerializeFMUstate
            | Function::DeSerializeFMUstate => LIVE,
            Function::SetupExperiment | Function::EnterInitializationMode => {
                StateSet::of(&[Instantiated])
            }
            Function::ExitInitializationMode => StateSet::of(&[InitializationMode]),
            Function::Terminate => StateSet::of(&[StepComplete, StepFailed]),
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString
            | Function::GetDirectionalDerivative => READABLE,
            Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString => WRITABLE,
            Function::SetRealInputDerivatives => {
                StateSet::of(&[Instantiated, InitializationMode, StepComplete])
            }
            Function::GetRealOutputDerivatives => {
                StateSet::of(&[StepComplete, StepFailed, Terminated, Error])
            }
            Function::DoStep => StateSet::of(&[StepComplete]),
            Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus => StateSet::of(&[StepComplete, StepFailed, Terminated]),
        }
    }
}

/// The one state check: `Err("not allowed in state <state>")` when the
/// standard forbids `function` in `state` (the caller prefixes the function
/// name).
pub fn check(function: Function, state: State) -> Result<(), String> {
    if function.allowed().contains(state) {
        Ok(())
    } else {
        Err(format!("not allowed in state {state}"))
    }
}
