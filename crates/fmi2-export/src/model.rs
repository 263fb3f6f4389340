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

use super::fmu_state::{Decoder, Encoder};
use super::table::{Place, Table};
use super::variable::{Causality, ValueReference};
use super::warning::Warnings;

/// An FMU model behind the generic FMI 2.0 Co-Simulation layer.
///
/// `Clone` is the FMU state (`fmi2GetFMUstate` clones the model); `Send`
/// because importers move instances between threads. Its [`Table`] comes
/// from [`variable_table!`](crate::variable_table); a model implements
/// [`Fmi2Model::new`], [`Fmi2Model::setup_experiment`],
/// [`Fmi2Model::do_step`], [`Fmi2Model::time`] and its state codec, and the
/// rest has defaults that dispatch through the table or do nothing.
pub trait Fmi2Model: Table + Clone + Send {
    /// A fresh instance holding every start value (`fmi2Instantiate`,
    /// `fmi2Reset`).
    fn new() -> Self;

    /// The value of a Real variable.
    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        match place::<Self>(vr)? {
            Place::Real { get, .. } => get(self),
            Place::Input { get, .. } => Ok(get(self)),
            _ => Err(wrong_type(vr, "Real")),
        }
    }
    /// The value of an Integer or Enumeration variable.
    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match place::<Self>(vr)? {
            Place::Integer { get, .. } => Ok(get(self)),
            _ => Err(wrong_type(vr, "Integer")),
        }
    }
    /// The value of a Boolean variable.
    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match place::<Self>(vr)? {
            Place::Boolean { get, .. } => get(self),
            _ => Err(wrong_type(vr, "Boolean")),
        }
    }
    /// The value of a String variable (no table row holds one).
    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        Err(wrong_type(vr, "String"))
    }

    /// Sets a Real; `value` is finite and within the table's bounds.
    fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        match place::<Self>(vr)? {
            Place::Real { set: Some(set), .. } => set(self, value),
            Place::Input { set, .. } => {
                set(self, value);
                Ok(())
            }
            _ => Err(wrong_type(vr, "settable Real")),
        }
    }
    /// Sets an Integer (within bounds) or Enumeration (a valid item).
    fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        match place::<Self>(vr)? {
            Place::Integer { set, .. } => set(self, value),
            _ => Err(wrong_type(vr, "settable Integer")),
        }
    }
    /// Sets a Boolean.
    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> Result<(), ModelError> {
        match place::<Self>(vr)? {
            Place::Boolean { set: Some(set), .. } => set(self, value),
            _ => Err(wrong_type(vr, "settable Boolean")),
        }
    }
    /// Sets a String (valid UTF-8; no table row holds one).
    fn set_string(&mut self, vr: ValueReference, value: &str) -> Result<(), ModelError> {
        let _ = value;
        Err(wrong_type(vr, "settable String"))
    }

    /// Stores the `order`-th time derivative of the Real input `vr`, valid
    /// from the current communication point; the model extrapolates the
    /// input with it inside the next `do_step` and keeps it in its state.
    /// The layer passes only orders `1..=max_input_derivative_order` and
    /// only when `canInterpolateInputs` is true; the value is finite.
    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        match place::<Self>(vr)? {
            Place::Input { set_derivative, .. } => {
                set_derivative(self, order as usize, value);
                Ok(())
            }
            _ => Err(wrong_type(vr, "continuous input")),
        }
    }

    /// The `order`-th time derivative of the Real output `vr` at the current
    /// time; called only with `1 <= order <= maxOutputDerivativeOrder`, so
    /// a model declaring 0 never sees it.
    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        Err(ModelError::new(format!(
            "{} provides no output derivative of order {order} of vr {vr}",
            Self::info().model_identifier
        )))
    }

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
    fn enter_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: check parameter consistency here (the
    /// message names the parameter, the rule and the value) and compute the
    /// initial outputs.
    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances from `current_communication_point` (equal to [`Self::time`]
    /// within the layer's tolerance: use it as the time base) to exactly
    /// `current_communication_point + step`. `step` is positive and finite
    /// and the end does not pass a defined stop time. Must not allocate.
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure>;

    /// The model's current time.
    fn time(&self) -> f64;

    /// Checks that the model is still inside the range where its physics
    /// holds, and reports each cause that is not with
    /// [`Warnings::warn`]: the layer calls it after a successful
    /// `fmi2ExitInitializationMode` and after every completed `fmi2DoStep`,
    /// sends each cause once per instance (until `fmi2Reset`) as an
    /// `fmi2Warning` in `logStatusWarning`, and returns `fmi2Warning` from
    /// the call that sent one ([`crate::warning`]). Must not allocate
    /// unless it reports a cause not yet reported (check
    /// [`Warnings::pending`] before any costly work a message needs). The
    /// default checks nothing.
    fn check_validity(&mut self, warnings: &mut Warnings<'_>) {
        let _ = warnings;
    }

    /// Appends a pointer-free encoding of everything that affects future
    /// outputs. The default writes every parameter in table order, then
    /// [`Self::serialize_state`]; the layer wraps the bytes with version,
    /// identity, length and checksum.
    fn serialize(&self, out: &mut Vec<u8>) {
        let mut e = Encoder::new(out);
        encode_parameters(self, &mut e);
        self.serialize_state(&mut e);
    }

    /// Rebuilds a model from the bytes of [`Self::serialize`]; must consume
    /// them exactly and refuse anything else with an error, never panic.
    /// The default reads the parameters in table order into a fresh model,
    /// then [`Self::deserialize_state`].
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut d = Decoder::new(bytes);
        let mut model = Self::new();
        decode_parameters(&mut model, &mut d)?;
        model.deserialize_state(&mut d)?;
        d.finish()?;
        Ok(model)
    }

    /// Writes what is not a parameter: time, states, inputs with their
    /// slopes, integrator memory (for the default [`Self::serialize`]).
    fn serialize_state(&self, e: &mut Encoder<'_>) {
        let _ = e;
    }

    /// Reads what [`Self::serialize_state`] wrote into a model whose
    /// parameters are already restored.
    fn deserialize_state(&mut self, d: &mut Decoder<'_>) -> Result<(), ModelError> {
        let _ = d;
        Ok(())
    }
}

/// The place of `vr` in `M`'s table.
fn place<M: Fmi2Model>(vr: ValueReference) -> Result<&'static Place<M>, ModelError> {
    M::info()
        .variables
        .binary_search_by_key(&vr, |v| v.vr)
        .ok()
        .and_then(|index| M::places().get(index))
        .ok_or_else(|| {
            ModelError::new(format!(
                "{} has no variable with value reference {vr}",
                M::info().model_identifier
            ))
        })
}

fn wrong_type(vr: ValueReference, what: &str) -> ModelError {
    ModelError::new(format!("value reference {vr} is not a {what} variable"))
}

/// Every parameter of `model`, in table order, by its type.
fn encode_parameters<M: Fmi2Model>(model: &M, e: &mut Encoder<'_>) {
    for place in parameter_places::<M>() {
        match place {
            Place::Real { get, .. } => e.f64(get(model).unwrap_or(f64::NAN)),
            Place::Integer { get, .. } => e.u32(get(model) as u32),
            Place::Boolean { get, .. } => e.bool(get(model).unwrap_or(false)),
            Place::Input { .. } => {}
        }
    }
}

/// Reads what [`encode_parameters`] wrote and sets each parameter.
fn decode_parameters<M: Fmi2Model>(model: &mut M, d: &mut Decoder<'_>) -> Result<(), ModelError> {
    for place in parameter_places::<M>() {
        match place {
            Place::Real { set: Some(set), .. } => set(model, d.f64()?)?,
            Place::Integer { set, .. } => set(model, d.u32()? as i32)?,
            Place::Boolean { set: Some(set), .. } => set(model, d.bool()?)?,
            _ => {}
        }
    }
    Ok(())
}

/// The places of the variables with causality `parameter`, in table order.
fn parameter_places<M: Fmi2Model>() -> impl Iterator<Item = &'static Place<M>> {
    M::info()
        .variables
        .iter()
        .zip(M::places())
        .filter(|(v, _)| v.causality == Causality::Parameter)
        .map(|(_, place)| place)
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

    /// `fmi2SetupExperiment`'s `tolerance` refused by the model for `reason`.
    pub fn tolerance_refused(tolerance: f64, reason: impl fmt::Display) -> Self {
        ModelError::new(format!(
            "fmi2SetupExperiment: tolerance {tolerance} refused: {reason}"
        ))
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

impl StepFailure {
    /// The integrator failed in the step from `communication_point` for
    /// `reason`, and stopped at `last_successful_time`: a
    /// [`StepFailure::Discard`].
    pub fn integration_failed(
        communication_point: f64,
        last_successful_time: f64,
        reason: impl fmt::Display,
    ) -> Self {
        StepFailure::Discard {
            last_successful_time,
            reason: format!(
                "fmi2DoStep: integration from t = {communication_point} s failed: {reason}"
            ),
        }
    }
}
