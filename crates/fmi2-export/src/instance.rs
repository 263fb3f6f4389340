//! One FMU instance: the model, the layer's run state and the logger, with
//! the semantics of every FMI function on Rust values. Raw pointers never
//! reach this module (see [`super::guard`]); the state check has already
//! passed when a method runs, and an `Err` becomes `fmi2Error` there.

use std::ffi::{CStr, CString};

use super::access::{check_integer, check_real, check_settable, lookup, ValueType};
use super::fmu_state::Snapshot;
use super::logger::{Logger, LOG_STATUS_DISCARD};
use super::model::{Fmi2Model, ModelError, StepFailure};
use super::state::State;
use super::types::{fmi2Boolean, fmi2Status, fmi2String, Fmi2StatusKind, FMI2_FALSE, FMI2_TRUE};
use super::variable::{Causality, ValueReference, Variability};
use super::warning::{Reported, Warnings};

/// Relative tolerance for comparing communication points with the instance
/// time and the stop time: `|a - b| <= TIME_MATCH · max(1, |b|)`. Far above the
/// rounding of `t + h` (about 1e-16 relative) and far below any real step.
pub const TIME_MATCH: f64 = 1e-12;

/// The layer's part of the FMU state.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub state: State,
    /// The stop time of `fmi2SetupExperiment`, if defined.
    pub stop_time: Option<f64>,
    /// Where the model stopped when `fmi2DoStep` last returned `fmi2Discard`.
    pub discarded_at: Option<f64>,
}

impl Run {
    fn instantiated() -> Run {
        Run {
            state: State::Instantiated,
            stop_time: None,
            discarded_at: None,
        }
    }
}

/// What an `fmi2Component` points to.
pub struct Instance<M> {
    pub(crate) logger: Logger,
    pub(crate) run: Run,
    model: M,
    /// The warning causes sent so far (not part of the FMU state: a
    /// rollback does not repeat a warning the user has seen).
    warned: Reported,
    /// The strings of the last `fmi2GetString`, alive until the next one.
    strings: Vec<CString>,
}

fn model_error(e: ModelError) -> String {
    e.to_string()
}

fn close_to(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_MATCH * b.abs().max(1.0)
}

impl<M: Fmi2Model> Instance<M> {
    /// An instance in state `instantiated` around a fresh model.
    pub fn new(logger: Logger, model: M) -> Self {
        Instance {
            logger,
            run: Run::instantiated(),
            model,
            warned: Reported::default(),
            strings: Vec::new(),
        }
    }

    /// `fmi2Reset`: back to `instantiated` with the start values and every
    /// warning cause re-armed; the logging switches stay.
    pub fn reset(&mut self) -> Result<fmi2Status, String> {
        self.model = M::new();
        self.run = Run::instantiated();
        self.warned.clear();
        Ok(fmi2Status::Ok)
    }

    /// The model's validity check in `function` ([`Fmi2Model::check_validity`]):
    /// `fmi2Warning` when it sent a warning, else `fmi2OK`.
    fn check_validity(&mut self, function: &'static str) -> fmi2Status {
        let time = self.model.time();
        let mut warnings = Warnings::new(&self.logger, &mut self.warned, function, time);
        self.model.check_validity(&mut warnings);
        if warnings.sent() {
            fmi2Status::Warning
        } else {
            fmi2Status::Ok
        }
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<fmi2Status, String> {
        self.logger.set_debug_logging(on, names)?;
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<fmi2Status, String> {
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(format!("tolerance must be positive and finite, got {tol}"));
        }
        if !start_time.is_finite() {
            return Err(format!("startTime must be finite, got {start_time}"));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return Err(format!(
                "stopTime must be finite and >= startTime = {start_time}, got {stop}"
            ));
        }
        self.model
            .setup_experiment(tolerance, start_time, stop_time)
            .map_err(model_error)?;
        self.run.stop_time = stop_time;
        Ok(fmi2Status::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.model
            .enter_initialization_mode()
            .map_err(model_error)?;
        self.run.state = State::InitializationMode;
        Ok(fmi2Status::Ok)
    }

    /// `fmi2ExitInitializationMode`: the model checks parameter
    /// consistency, then the validity of its initial state (warnings).
    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.model.exit_initialization_mode().map_err(model_error)?;
        self.run.state = State::StepComplete;
        Ok(self.check_validity("fmi2ExitInitializationMode"))
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<fmi2Status, String> {
        self.run.state = State::Terminated;
        Ok(fmi2Status::Ok)
    }

    /// `fmi2GetReal`.
    pub fn get_real(
        &self,
        vrs: &[ValueReference],
        values: &mut [f64],
    ) -> Result<fmi2Status, String> {
        for (&vr, value) in vrs.iter().zip(values) {
            lookup(M::info(), vr, ValueType::Real)?;
            *value = self.model.get_real(vr).map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables).
    pub fn get_integer(
        &self,
        vrs: &[ValueReference],
        values: &mut [i32],
    ) -> Result<fmi2Status, String> {
        for (&vr, value) in vrs.iter().zip(values) {
            lookup(M::info(), vr, ValueType::Integer)?;
            *value = self.model.get_integer(vr).map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(
        &self,
        vrs: &[ValueReference],
        values: &mut [fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        for (&vr, value) in vrs.iter().zip(values) {
            lookup(M::info(), vr, ValueType::Boolean)?;
            let b = self.model.get_boolean(vr).map_err(model_error)?;
            *value = if b { FMI2_TRUE } else { FMI2_FALSE };
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2GetString`: the pointers stay valid until the next call of it.
    pub fn get_string(
        &mut self,
        vrs: &[ValueReference],
        values: &mut [fmi2String],
    ) -> Result<fmi2Status, String> {
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let variable = lookup(M::info(), vr, ValueType::String)?;
            let text = self.model.get_string(vr).map_err(model_error)?;
            strings.push(CString::new(text).map_err(|_| {
                format!(
                    "variable '{}' (vr {vr}) holds a NUL character",
                    variable.name
                )
            })?);
        }
        for (value, s) in values.iter_mut().zip(&strings) {
            *value = s.as_ptr();
        }
        self.strings = strings;
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetReal`.
    pub fn set_real(
        &mut self,
        vrs: &[ValueReference],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = lookup(M::info(), vr, ValueType::Real)?;
            check_settable(variable, self.run.state)?;
            check_real(variable, value)?;
            self.model.set_real(vr, value).map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetInteger` (Integer and Enumeration variables).
    pub fn set_integer(
        &mut self,
        vrs: &[ValueReference],
        values: &[i32],
    ) -> Result<fmi2Status, String> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = lookup(M::info(), vr, ValueType::Integer)?;
            check_settable(variable, self.run.state)?;
            check_integer(M::info(), variable, value)?;
            self.model.set_integer(vr, value).map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetBoolean`: any non-zero `fmi2Boolean` is true.
    pub fn set_boolean(
        &mut self,
        vrs: &[ValueReference],
        values: &[fmi2Boolean],
    ) -> Result<fmi2Status, String> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = lookup(M::info(), vr, ValueType::Boolean)?;
            check_settable(variable, self.run.state)?;
            self.model
                .set_boolean(vr, value != FMI2_FALSE)
                .map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetString`.
    pub fn set_string(
        &mut self,
        vrs: &[ValueReference],
        values: &[&str],
    ) -> Result<fmi2Status, String> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = lookup(M::info(), vr, ValueType::String)?;
            check_settable(variable, self.run.state)?;
            self.model.set_string(vr, value).map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2SetRealInputDerivatives`: continuous Real inputs, orders
    /// `1..=max_input_derivative_order`, when the model declares
    /// `canInterpolateInputs`.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[ValueReference],
        orders: &[i32],
        values: &[f64],
    ) -> Result<fmi2Status, String> {
        if !M::info().capabilities.can_interpolate_inputs {
            return Err("not supported by this FMU (canInterpolateInputs=false)".to_owned());
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let variable = lookup(M::info(), vr, ValueType::Real)?;
            if variable.causality != Causality::Input
                || variable.variability != Variability::Continuous
            {
                return Err(format!(
                    "variable '{}' (vr {vr}) is not a continuous input",
                    variable.name
                ));
            }
            let max_order = M::info().capabilities.max_input_derivative_order;
            if !(1..=max_order).contains(&u32::try_from(order).unwrap_or(0)) {
                return Err(format!(
                    "order {order} for '{}' outside 1..={max_order} (the highest input derivative this FMU uses)",
                    variable.name
                ));
            }
            if !value.is_finite() {
                return Err(format!(
                    "derivative of {} must be finite, got {value}",
                    variable.name
                ));
            }
            self.model
                .set_real_input_derivative(vr, order, value)
                .map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2GetRealOutputDerivatives`: Real outputs, `1 <= order <=
    /// maxOutputDerivativeOrder`.
    pub fn get_real_output_derivatives(
        &self,
        vrs: &[ValueReference],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<fmi2Status, String> {
        let max_order = M::info().capabilities.max_output_derivative_order;
        if max_order == 0 {
            return Err("not supported by this FMU (maxOutputDerivativeOrder=0)".to_owned());
        }
        for ((&vr, &order), value) in vrs.iter().zip(orders).zip(values) {
            let variable = lookup(M::info(), vr, ValueType::Real)?;
            if variable.causality != Causality::Output {
                return Err(format!(
                    "variable '{}' (vr {vr}) is not an output",
                    variable.name
                ));
            }
            if !(1..=max_order).contains(&u32::try_from(order).unwrap_or(0)) {
                return Err(format!(
                    "order {order} for '{}' outside 1..={max_order} (maxOutputDerivativeOrder)",
                    variable.name
                ));
            }
            *value = self
                .model
                .get_real_output_derivative(vr, order)
                .map_err(model_error)?;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2DoStep`: checks the step, the communication point and the stop
    /// time, then lets the model advance and check its validity. Allocates
    /// only on a failure path or to send a warning (once per cause).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<fmi2Status, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h} must be positive and finite"
            ));
        }
        let now = self.model.time();
        if !(t.is_finite() && close_to(t, now)) {
            return Err(format!(
                "currentCommunicationPoint = {t} does not match the instance time {now}"
            ));
        }
        let end = t + h;
        if let Some(stop) = self
            .run
            .stop_time
            .filter(|&stop| end > stop && !close_to(end, stop))
        {
            return Err(format!(
                "the step to t = {end} passes the stop time {stop} set by fmi2SetupExperiment"
            ));
        }
        match self.model.do_step(t, h) {
            Ok(()) => Ok(self.check_validity("fmi2DoStep")),
            Err(StepFailure::Discard {
                last_successful_time,
                reason,
            }) => {
                self.run.state = State::StepFailed;
                self.run.discarded_at = Some(last_successful_time);
                self.logger.log(
                    fmi2Status::Discard,
                    LOG_STATUS_DISCARD,
                    format_args!(
                        "fmi2DoStep: step from {t} by {h} discarded at t = {last_successful_time}: {reason}"
                    ),
                );
                Ok(fmi2Status::Discard)
            }
            Err(StepFailure::Error(message)) => Err(message),
        }
    }

    /// A status kind this FMU does not provide: `fmi2Discard`, as the
    /// standard prescribes for `fmi2GetXXXStatus` (FMI 2.0.4 §4.2.3).
    fn status_unavailable(&self, function: &str, kind: Fmi2StatusKind) -> fmi2Status {
        self.logger.log(
            fmi2Status::Discard,
            LOG_STATUS_DISCARD,
            format_args!(
                "{function}: status {kind:?} is not available (fmi2DoStep is synchronous)"
            ),
        );
        fmi2Status::Discard
    }

    /// `fmi2GetStatus`, `fmi2GetIntegerStatus`, `fmi2GetStringStatus`:
    /// nothing to report for a synchronous FMU.
    pub fn unavailable_status(&self, function: &str, kind: i32) -> Result<fmi2Status, String> {
        let kind = status_kind(kind)?;
        Ok(self.status_unavailable(function, kind))
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    pub fn real_status(&self, kind: i32, value: &mut f64) -> Result<fmi2Status, String> {
        match status_kind(kind)? {
            Fmi2StatusKind::LastSuccessfulTime => {
                *value = self.run.discarded_at.unwrap_or_else(|| self.model.time());
                Ok(fmi2Status::Ok)
            }
            other => Ok(self.status_unavailable("fmi2GetRealStatus", other)),
        }
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated` is true after a discarded
    /// step or `fmi2Terminate`.
    pub fn boolean_status(&self, kind: i32, value: &mut fmi2Boolean) -> Result<fmi2Status, String> {
        match status_kind(kind)? {
            Fmi2StatusKind::Terminated => {
                let terminated =
                    self.run.discarded_at.is_some() || self.run.state == State::Terminated;
                *value = if terminated { FMI2_TRUE } else { FMI2_FALSE };
                Ok(fmi2Status::Ok)
            }
            other => Ok(self.status_unavailable("fmi2GetBooleanStatus", other)),
        }
    }

    /// The current FMU state.
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            run: self.run.clone(),
            model: self.model.clone(),
        }
    }

    /// `fmi2SetFMUstate`: the instance continues exactly as the one saved.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Result<fmi2Status, String> {
        self.run.clone_from(&snapshot.run);
        self.model.clone_from(&snapshot.model);
        Ok(fmi2Status::Ok)
    }
}

fn status_kind(raw: i32) -> Result<Fmi2StatusKind, String> {
    Fmi2StatusKind::try_from(raw).map_err(|raw| format!("invalid fmi2StatusKind {raw}"))
}
