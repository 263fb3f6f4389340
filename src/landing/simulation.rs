//! A landing simulation as one plain value: parameters, plant (with the
//! inputs in force and the discrete states: engage time and landing
//! metrics), continuous state, time and the stiff integrator's memory. It
//! can be cloned, and saved and restored through [`LandingSnapshot`]
//! (serde), which holds everything that affects the future. The FMU wraps
//! exactly this.
//!
//! The integrator is [`Rodas4`] (`solver::stiff`); after every accepted
//! step it calls the plant's `StiffSystem::accepted_step`, which updates
//! the metrics and, with `controller.engage = 1`, sets the engage time at
//! the first step that ends with a foot on the deck.

use super::inputs::LandingInputs;
use super::metrics::LandingMetrics;
use super::outputs::LandingOutputs;
use super::params::{Engage, LandingParams, ReferenceParams};
use super::plant::{LandingError, LandingPlant};
use crate::model::params::{ControllerParams, ParamError, SolverParams};
use crate::solver::stiff::{Rodas4, StepMemory, StiffSystem};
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
    /// With their slopes and origins.
    pub inputs: LandingInputs,
    pub integrator: StepMemory,
    /// `t_engage`.
    pub engaged_at: Option<f64>,
    pub metrics: LandingMetrics,
}

/// A running landing.
#[derive(Clone, Debug)]
pub struct LandingSimulation {
    plant: LandingPlant,
    time: f64,
    state: Vec<f64>,
    integrator: Rodas4,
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
            plant,
            integrator,
        };
        simulation.reinitialize()?;
        Ok(simulation)
    }

    /// Places the gear anew at the current time from the inputs in force
    /// (FMI initialization mode: inputs set before the model starts):
    /// the start state, fresh metrics, the engage time for
    /// `controller.engage = 0`, and a fresh integrator memory.
    pub fn reinitialize(&mut self) -> Result<(), LandingError> {
        let t = self.time;
        self.state = self.plant.initial_state(t);
        self.plant.metrics = LandingMetrics::default();
        self.plant.engaged_at = match self.plant.params.activation.engage {
            Engage::AtStart => Some(t),
            Engage::AtTouchdown => None,
        };
        self.integrator.restore(StepMemory::default());
        self.plant.accept(t, &self.state)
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
        Ok(LandingSimulation {
            plant,
            time: snapshot.time,
            state: snapshot.state,
            integrator,
        })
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
        }
    }

    pub fn params(&self) -> &LandingParams {
        &self.plant.params
    }

    pub fn plant(&self) -> &LandingPlant {
        &self.plant
    }

    /// \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// `y`.
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    pub fn inputs(&self) -> &LandingInputs {
        &self.plant.inputs
    }

    /// The inputs may change between advances (`Ramp::set`, `set_slope`).
    pub fn inputs_mut(&mut self) -> &mut LandingInputs {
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
        self.plant.params.solver = solver;
        Ok(())
    }

    /// Advances to exactly `end`. On failure the state stays at the last
    /// accepted time.
    pub fn advance_to(&mut self, end: f64) -> Result<(), SolverError<LandingError>> {
        self.integrator
            .advance_to(&mut self.plant, &mut self.time, &mut self.state, end)
    }

    /// Every output at the current state.
    pub fn outputs(&mut self) -> Result<LandingOutputs, LandingError> {
        self.plant.outputs(self.time, &self.state)
    }
}
