//! The C types of the FMI 2.0 API, transcribed from the standard's headers
//! `fmi2TypesPlatform.h` (platform "default") and `fmi2FunctionTypes.h`
//! (FMI 2.0.4, §2.1.2-2.1.5).
//!
//! Enumerations that the importer passes *in* (`fmi2Type`, `fmi2StatusKind`)
//! arrive as plain `c_int` and are converted with `TryFrom`: an out-of-range
//! value in a Rust enum would be undefined behaviour. `fmi2Status` is only
//! produced by this side, so it is a `#[repr(C)]` enum.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle the importer passes back.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's opaque context for callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean`: `fmi2True` = 1, `fmi2False` = 0.
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`: a NUL-terminated string.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`: one byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2TypesPlatform` as returned by `fmi2GetTypesPlatform`.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` as returned by `fmi2GetVersion`.
pub const VERSION: &std::ffi::CStr = c"2.0";

/// `fmi2Status`, ordered by severity.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// `fmi2Type` (received as `c_int`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi2Type {
    ModelExchange = 0,
    CoSimulation = 1,
}

impl TryFrom<c_int> for Fmi2Type {
    type Error = c_int;
    fn try_from(raw: c_int) -> Result<Self, c_int> {
        match raw {
            0 => Ok(Fmi2Type::ModelExchange),
            1 => Ok(Fmi2Type::CoSimulation),
            other => Err(other),
        }
    }
}

/// `fmi2StatusKind` (received as `c_int`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi2StatusKind {
    DoStepStatus = 0,
    PendingStatus = 1,
    LastSuccessfulTime = 2,
    Terminated = 3,
}

impl TryFrom<c_int> for Fmi2StatusKind {
    type Error = c_int;
    fn try_from(raw: c_int) -> Result<Self, c_int> {
        match raw {
            0 => Ok(Fmi2StatusKind::DoStepStatus),
            1 => Ok(Fmi2StatusKind::PendingStatus),
            2 => Ok(Fmi2StatusKind::LastSuccessfulTime),
            3 => Ok(Fmi2StatusKind::Terminated),
            other => Err(other),
        }
    }
}

/// `fmi2CallbackLogger`: `logger(env, instanceName, status, category, message, ...)`,
/// where `message` is a printf format. This side always calls it with `"%s"`
/// and one string argument. `None` is a NULL pointer.
pub type fmi2CallbackLogger = Option<LoggerFunction>;

/// The function type behind [`fmi2CallbackLogger`].
pub type LoggerFunction = unsafe extern "C" fn(
    component_environment: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);

/// `fmi2CallbackAllocateMemory` (ignored: `canNotUseMemoryManagementFunctions`).
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory` (ignored, as above).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// `fmi2StepFinished` (asynchronous `fmi2DoStep` only; never called here).
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(component_environment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocate_memory: fmi2CallbackAllocateMemory,
    pub free_memory: fmi2CallbackFreeMemory,
    pub step_finished: fmi2StepFinished,
    pub component_environment: fmi2ComponentEnvironment,
}
