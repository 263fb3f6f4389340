//! A landing simulation as one plain value: parameters, plant (with the
//! inputs in force and the discrete states: engage time and landing
//! metrics), continuous state, time and the stiff integrator's memory. It
//! can be cloned, and saved and restored through [`LandingSnapshot`]
//! (serde), which holds everything that affects the future. The FMU wraps
//! exactly this.
//!
//! The integrator is [`Rodas4`] (`solver::stiff`); after every accepted
//! step it calls the plant's `StiffSystem::accepted_step`, which updates
//! the metrics (at the step's end and, on its dense output, at the quarter
//! points between: `LandingPlant::accept_in_step`) and, with
//! `controller.engage = 1`, sets the engage time at the first step that
//! ends with a foot on the deck.
//!
//! Two ways to advance:
//!
//! - [`LandingSimulation::advance_to`] lands the integrator exactly on the
//!   end time: the last step is shortened to reach it.
//! - [`LandingSimulation::advance_interpolating`] lets the integrator take
//!   its natural step past the end time and reports the state there from
//!   the step's dense output (order 3, within the tolerance), as long as
//!   nothing that `f` depends on (the inputs as functions of time, the
//!   parameters, the engage time) has changed since the last advance: the
//!   next call continues from the integrator's own point, so a master
//!   stepping an unchanged model at 1 ms pays for the ~10 ms steps the
//!   landing needs rather than for 1-ms steps. After a change it
//!   restarts from the reported state and lands on the end time exactly,
//!   as `advance_to` does (an input that changes at every communication
//!   point gains nothing from a step past it). The discrete states follow
//!   the reported time: the metrics take the sample at each reported
//!   time, and those inside a step and at its end once the reported time
//!   has passed them, never one from ahead of it.

use super::inputs::LandingInputs;
use super::metrics::LandingMetrics;
use super::outputs::{FuselageMotion, LandingOutputs};
use super::params::{Engage, LandingParams, ReferenceParams};
use super::plant::{LandingError, LandingPlant};
use crate::model::params::{ControllerParams, ParamError, SolverParams};
use crate::solver::stiff::{Rodas4, SavedStep, StepMemory, StiffSystem, Stop};
use crate::solver::{SolverError, Tolerances};
use serde::{Deserialize, Serialize};

/// Everything that determines a landing simulation's future.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingSnapshot {
    pub params: LandingParams,
    /// \[s\].
    pub time: f64,
    /// `y = [q, q̇, z_R, z_L, E_diss, E_in]`.
    pub state: Vec<f64>,
    /// With their derivatives and origins.
    pub inputs: LandingInputs,
    pub integrator: StepMemory,
    /// `t_engage`.
    pub engaged_at: Option<f64>,
    pub metrics: LandingMetrics,
    /// The conditions of the last advance (interpolating advances run
    /// ahead only while they stay the same).
    pub conditions: Option<Conditions>,
    /// While the integrator is ahead of the reported time: that time, and
    /// the step with its dense output. `time` and `state` are then the
    /// integrator's point, the step's end.
    pub ahead: Option<(f64, SavedStep)>,
}

/// What `f` depends on besides `(t, y)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Conditions {
    pub inputs: LandingInputs,
    pub params: LandingParams,
    pub engaged_at: Option<f64>,
}

impl Conditions {
    /// Those `plant` integrates under now.
    fn of(plant: &LandingPlant) -> Self {
        Conditions {
            inputs: plant.inputs,
            params: plant.params,
            engaged_at: plant.engaged_at,
        }
    }

    /// Whether `f` is the same function of `(t, y)` under these as under
    /// those of `plant` (compared in place: a steady step copies nothing).
    /// The inputs and parameters are compared only when `settings_touched`
    /// says they may have changed since these were taken or last compared.
    fn hold_for(&self, plant: &LandingPlant, settings_touched: bool) -> bool {
        self.engaged_at == plant.engaged_at
            && (!settings_touched
                || self.inputs.same_signals(&plant.inputs) && self.params == plant.params)
    }
}

/// A running landing.
#[derive(Clone, Debug)]
pub struct LandingSimulation {
    plant: LandingPlant,
    /// The integrator's point: where its last step ended.
    time: f64,
    state: Vec<f64>,
    integrator: Rodas4,
    /// The conditions of the last interpolating advance.
    conditions: Option<Conditions>,
    /// The reported time while the integrator is ahead of it.
    ahead: Option<f64>,
    /// The reported state while ahead (allocated once).
    reported: Vec<f64>,
    /// The plant's last evaluation is of the current point, with the
    /// inputs, parameters and engage time in force:
    /// [`LandingSimulation::outputs`] made it and reads it again instead of
    /// evaluating the same point twice. (The discrete update at a
    /// communication point only samples the metrics, which costs a fraction
    /// of an evaluation: an importer that reads no output that needs one
    /// pays for none.)
    outputs_evaluated: bool,
    /// The inputs or the tunable parameters may have changed since the
    /// last interpolating advance compared them with its conditions: set
    /// by every way to change them ([`LandingSimulation::inputs_mut`], the
    /// `set_*` methods), so that a step with nothing set compares nothing
    /// (it would read about 1 KB an importer's step has evicted from the
    /// cache). A set that leaves a value as it was still changes nothing.
    settings_touched: bool,
}

/// The integrator's settings from `solver.*`.
fn tolerances(solver: &SolverParams) -> Tolerances {
    Tolerances {
        relative: solver.relative_tolerance,
        absolute: solver.absolute_tolerance,
        max_step: solver.max_step,
    }
}

/// `SolverParams::validate` already refused every tolerance RODAS4
/// refuses (it requires them positive and finite).
const VALIDATED: &str = "solver.* validated before";

/// The integrator for `plant`'s dimension and `solver.*` tolerances.
fn integrator(plant: &LandingPlant) -> Rodas4 {
    Rodas4::new(plant.dimension(), tolerances(&plant.params.solver)).expect(VALIDATED)
}

impl LandingSimulation {
    /// Validates `params` and starts at `start_time` (LANDING.md §5) with
    /// the inputs at their defaults (deck at the origin, level, still); set
    /// the inputs and call [`LandingSimulation::reinitialize`] to start from
    /// another deck pose.
    pub fn new(params: LandingParams, start_time: f64) -> Result<Self, LandingError> {
        let plant = LandingPlant::new(&params)?;
        let integrator = integrator(&plant);
        let mut simulation = LandingSimulation {
            state: Vec::new(),
            time: start_time,
            reported: vec![0.0; plant.dimension()],
            plant,
            integrator,
            conditions: None,
            ahead: None,
            outputs_evaluated: false,
            settings_touched: true,
        };
        simulation.reinitialize();
        Ok(simulation)
    }

    /// Places the gear anew at the current time from the inputs in force
    /// (FMI initialization mode: inputs set before the model starts):
    /// the start state, fresh metrics, the engage time for
    /// `controller.engage = 0`, and a fresh integrator memory.
    pub fn reinitialize(&mut self) {
        let t = self.time();
        self.time = t;
        self.ahead = None;
        self.conditions = None;
        self.state = self.plant.initial_state(t);
        self.plant.metrics = LandingMetrics::default();
        self.plant.engaged_at = match self.plant.params.activation.engage {
            Engage::AtStart => Some(t),
            Engage::AtTouchdown => None,
        };
        self.integrator.restore(StepMemory::default());
        self.outputs_evaluated = false;
        self.plant.accept(t, &self.state);
    }

    /// Rebuilds a simulation from a [`LandingSnapshot`]; it continues bit
    /// for bit.
    pub fn from_snapshot(snapshot: LandingSnapshot) -> Result<Self, LandingError> {
        let mut plant = LandingPlant::new(&snapshot.params)?;
        plant.inputs = snapshot.inputs;
        plant.engaged_at = snapshot.engaged_at;
        plant.metrics = snapshot.metrics;
        let mut integrator = integrator(&plant);
        integrator.restore(snapshot.integrator);
        let mut simulation = LandingSimulation {
            reported: vec![0.0; plant.dimension()],
            plant,
            time: snapshot.time,
            state: snapshot.state,
            integrator,
            conditions: snapshot.conditions,
            ahead: None,
            outputs_evaluated: false,
            settings_touched: true,
        };
        if let Some((ahead, step)) = snapshot.ahead {
            let fits = step.t == simulation.time
                && step.t_start <= ahead
                && ahead < step.t
                && step.y == simulation.state;
            if !fits {
                return Err(LandingError::MalformedSnapshot);
            }
            simulation
                .integrator
                .restore_last_step(&step)
                .map_err(|_| LandingError::MalformedSnapshot)?;
            simulation.ahead = Some(ahead);
            simulation.interpolate(ahead);
        }
        Ok(simulation)
    }

    /// The state to save.
    pub fn snapshot(&self) -> LandingSnapshot {
        LandingSnapshot {
            params: self.plant.params,
            time: self.time,
            state: self.state.clone(),
            inputs: self.plant.inputs,
            integrator: self.integrator.memory(),
            engaged_at: self.plant.engaged_at,
            metrics: self.plant.metrics,
            conditions: self.conditions,
            ahead: self.ahead.map(|ahead| {
                let step = self
                    .integrator
                    .save_last_step()
                    .expect("an integrator ahead has a last step");
                (ahead, step)
            }),
        }
    }

    pub fn params(&self) -> &LandingParams {
        &self.plant.params
    }

    pub fn plant(&self) -> &LandingPlant {
        &self.plant
    }

    /// The reported time \[s\].
    pub fn time(&self) -> f64 {
        self.ahead.unwrap_or(self.time)
    }

    /// `y` at the reported time.
    pub fn state(&self) -> &[f64] {
        if self.ahead.is_some() {
            &self.reported
        } else {
            &self.state
        }
    }

    /// The fuselage's coordinates and rates at the current point, read off
    /// the state.
    pub fn fuselage(&self) -> FuselageMotion {
        FuselageMotion::of(self.state(), self.plant.layout)
    }

    pub fn inputs(&self) -> &LandingInputs {
        &self.plant.inputs
    }

    /// The inputs may change between advances (`Signal::set`, `Signal::continue_with_derivative`).
    pub fn inputs_mut(&mut self) -> &mut LandingInputs {
        self.outputs_evaluated = false;
        self.settings_touched = true;
        &mut self.plant.inputs
    }

    /// `landing.*` so far.
    pub fn metrics(&self) -> &LandingMetrics {
        &self.plant.metrics
    }

    /// `t_engage`, once engaged.
    pub fn engaged_at(&self) -> Option<f64> {
        self.plant.engaged_at
    }

    /// Integrator work so far.
    pub fn integrator(&self) -> &Rodas4 {
        &self.integrator
    }

    /// New controller gains (tunable between advances).
    pub fn set_controller(&mut self, gains: ControllerParams) -> Result<(), ParamError> {
        gains.validate()?;
        self.outputs_evaluated = false;
        self.settings_touched = true;
        self.plant.params.controller = gains;
        self.plant.controller.gains = gains;
        Ok(())
    }

    /// New sinusoid amplitude and frequency (tunable); the source itself is
    /// fixed after the start.
    pub fn set_reference(&mut self, amplitude: f64, frequency: f64) -> Result<(), ParamError> {
        let reference = ReferenceParams {
            amplitude,
            frequency,
            ..self.plant.params.reference
        };
        let mut params = self.plant.params;
        params.reference = reference;
        params.validate()?;
        self.outputs_evaluated = false;
        self.settings_touched = true;
        self.plant.params.reference = reference;
        self.plant.controller.reference = reference;
        Ok(())
    }

    /// New integrator settings (tunable); the step-size memory is kept.
    pub fn set_solver(&mut self, solver: SolverParams) -> Result<(), ParamError> {
        solver.validate()?;
        self.integrator
            .set_tolerances(tolerances(&solver))
            .expect(VALIDATED);
        self.settings_touched = true;
        self.plant.params.solver = solver;
        Ok(())
    }

    /// Advances to exactly `end`. On failure the state stays at the last
    /// accepted time.
    pub fn advance_to(&mut self, end: f64) -> Result<(), SolverError<LandingError>> {
        self.check_end(end)?;
        self.restart_at_report();
        self.outputs_evaluated = false;
        self.integrator
            .advance_to(&mut self.plant, &mut self.time, &mut self.state, end)
    }

    /// Advances the reported time to `end`, the integrator stepping past it
    /// when its step is longer and nothing has changed since the last
    /// advance (see the module documentation); after a change it lands on
    /// `end` exactly, as [`LandingSimulation::advance_to`]. On failure the
    /// state stays at the last accepted time, reported there.
    pub fn advance_interpolating(&mut self, end: f64) -> Result<(), SolverError<LandingError>> {
        self.check_end(end)?;
        self.outputs_evaluated = false;
        let touched = std::mem::replace(&mut self.settings_touched, false);
        let steady = self
            .conditions
            .as_ref()
            .is_some_and(|c| c.hold_for(&self.plant, touched));
        if !steady {
            self.conditions = Some(Conditions::of(&self.plant));
            self.restart_at_report();
            return self.advance_to(end);
        }
        if let Some(reported) = self.ahead {
            if end < self.time {
                self.report(end);
                return Ok(());
            }
            // The step's end is reached: its discrete update is due.
            self.ahead = None;
            self.accept_at_point(reported);
        }
        self.plant.discrete_until = end;
        let advanced = self.integrator.advance_to(
            &mut self.plant,
            &mut self.time,
            &mut self.state,
            Stop::Past(end),
        );
        self.plant.discrete_until = f64::INFINITY;
        advanced?;
        if self.time > end {
            self.report(end);
        }
        Ok(())
    }

    /// `end` must be finite and not before the reported time.
    fn check_end(&self, end: f64) -> Result<(), SolverError<LandingError>> {
        let t = self.time();
        if end.is_finite() && end >= t {
            Ok(())
        } else {
            Err(SolverError::InvalidEndTime { t, end })
        }
    }

    /// The reported state becomes the integrator's point (nothing happens
    /// when the integrator is not ahead).
    fn restart_at_report(&mut self) {
        if let Some(ahead) = self.ahead.take() {
            self.time = ahead;
            self.state.copy_from_slice(&self.reported);
        }
    }

    /// Reports `end` (inside the step ahead, before its end): the state
    /// interpolated there and its discrete update.
    fn report(&mut self, end: f64) {
        let step = self
            .integrator
            .last_step()
            .expect("an integrator ahead has a last step");
        let since = self.ahead.unwrap_or(step.t_start);
        self.ahead = Some(end);
        step.interpolate(end, &mut self.reported);
        self.plant.accept_in_step(since, end, &self.reported, &step);
    }

    /// The discrete update at the integrator's point, the end of the step
    /// the reports were inside (the last of them at `reported`).
    fn accept_at_point(&mut self, reported: f64) {
        let step = self
            .integrator
            .last_step()
            .expect("an integrator ahead has a last step");
        self.plant
            .accept_in_step(reported, self.time, &self.state, &step);
    }

    /// The state at `time` (inside the last step) into `reported`.
    fn interpolate(&mut self, time: f64) {
        self.integrator
            .last_step()
            .expect("an integrator ahead has a last step")
            .interpolate(time, &mut self.reported);
    }

    /// Every output at the current state.
    pub fn outputs(&mut self) -> Result<LandingOutputs, LandingError> {
        let (time, state) = match self.ahead {
            Some(ahead) => (ahead, &self.reported),
            None => (self.time, &self.state),
        };
        if !self.outputs_evaluated {
            self.plant.evaluate(time, state)?;
            self.outputs_evaluated = true;
        }
        Ok(self.plant.evaluated_outputs(time, state))
    }
}
