//! The one trait an FMU model implements; the generic layer does the rest.
//!
//! Before any method here is called the layer has already checked the call
//! state (FMI 2.0.4 §4.2.4), that the value reference exists and has the
//! method's type, that the variable may be set now (causality, variability,
//! state), that reals are finite and within the table's `min`/`max`, and that
//! enumeration values name an item. A model checks only its own value rules
//! (a length must be positive, ...) and parameter consistency at
//! [`Fmi2Model::exit_initialization_mode`].

use std::fmt;

use super::variable::{ModelInfo, ValueReference};

/// An FMU model behind the generic FMI 2.0 Co-Simulation layer.
///
/// `Clone` is the FMU state (`fmi2GetFMUstate` clones the model); `Send`
/// because importers move instances between threads.
pub trait Fmi2Model: Clone + Send + 'static {
    /// The one variable table, sorted by value reference.
    fn info() -> &'static ModelInfo;

    /// A fresh instance holding every start value (`fmi2Instantiate`,
    /// `fmi2Reset`).
    fn new() -> Self;

    /// The value of a Real variable.
    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError>;
    /// The value of an Integer or Enumeration variable.
    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError>;
    /// The value of a Boolean variable.
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError>;
    /// The value of a String variable.
    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError>;

    /// Sets a Real; `value` is finite and within the table's bounds.
    fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError>;
    /// Sets an Integer (within bounds) or Enumeration (a valid item).
    fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError>;
    /// Sets a Boolean.
    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> Result<(), ModelError>;
    /// Sets a String (valid UTF-8).
    fn set_string(&mut self, vr: ValueReference, value: &str) -> Result<(), ModelError>;

    /// Stores the `order`-th time derivative of the Real input `vr`, valid
    /// from the current communication point; the model extrapolates the
    /// input with it inside the next `do_step` and keeps it in its state.
    /// The layer passes only orders it accepts (1) and only when
    /// `canInterpolateInputs` is true; the value is finite.
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError>;

    /// The `order`-th time derivative of the Real output `vr` at the current
    /// time; called only with `1 <= order <= maxOutputDerivativeOrder`.
    fn get_real_output_derivative(&self, vr: ValueReference, order: i32)
        -> Result<f64, ModelError>;

    /// `fmi2SetupExperiment`: the relative tolerance (when the importer
    /// defines one; positive and finite), the start time (finite) and the stop
    /// time (when defined; `>= start_time`). The layer itself refuses steps
    /// past the stop time.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ModelError>;

    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode(&mut self) -> Result<(), ModelError>;

    /// `fmi2ExitInitializationMode`: check parameter consistency here (the
    /// message names the parameter, the rule and the value) and compute the
    /// initial outputs.
    fn exit_initialization_mode(&mut self) -> Result<(), ModelError>;

    /// Advances from `current_communication_point` (equal to [`Self::time`]
    /// within the layer's tolerance: use it as the time base) to exactly
    /// `current_communication_point + step`. `step` is positive and finite
    /// and the end does not pass a defined stop time. Must not allocate.
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure>;

    /// The model's current time.
    fn time(&self) -> f64;

    /// Appends a pointer-free encoding of everything that affects future
    /// outputs (see [`super::fmu_state::Encoder`]). The layer wraps it with
    /// version, identity, length and checksum.
    fn serialize(&self, out: &mut Vec<u8>);

    /// Rebuilds a model from the bytes of [`Self::serialize`]; must consume
    /// them exactly (see [`super::fmu_state::Decoder::finish`]) and refuse
    /// anything else with an error, never panic.
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError>;
}

/// A refusal by the model: the message names the variable, the rule and the
/// value (`"leg.length = -1 must be > 0"`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    message: String,
}

impl ModelError {
    /// An error with the full user message.
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            message: message.into(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// Why [`Fmi2Model::do_step`] did not reach the end of the step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepFailure {
    /// The step could not be completed (non-finite state, step-size
    /// underflow): `fmi2Discard`; the model stopped at
    /// `last_successful_time`, which `fmi2GetRealStatus(fmi2LastSuccessfulTime)`
    /// reports, and `fmi2GetBooleanStatus(fmi2Terminated)` answers true. The
    /// importer may roll back with `fmi2SetFMUstate`.
    Discard {
        last_successful_time: f64,
        reason: String,
    },
    /// The instance is broken: `fmi2Error`.
    Error(String),
}
