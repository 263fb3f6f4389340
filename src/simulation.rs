//! The simulation: parameters, plant, state, inputs and integrator as one
//! plain value that can be cloned and serialized. The FMU wraps exactly this.

use crate::model::outputs::Outputs;
use crate::model::params::{ControllerParams, ParamError, ReferenceParams, SolverParams};
use crate::model::{Coordinates, Inputs, ModelError, Params, Plant};
use crate::solver::{Integrator, Modal, SolverError, Stats, Tolerances};
use serde::{Deserialize, Serialize};

/// Time and generalized coordinates and rates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// \[s\].
    pub time: f64,
    /// `[θ, q_R1, q_R2, q_L1, q_L2]`.
    pub q: Coordinates,
    /// `q̇`.
    pub qd: Coordinates,
}

/// A running simulation of the gear.
#[derive(Clone, Debug)]
pub struct Simulation {
    params: Params,
    plant: Plant,
    state: State,
    inputs: Inputs,
    integrator: Integrator<5>,
}

/// Everything that determines a simulation's future, and nothing derived.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Snapshot {
    pub params: Params,
    pub state: State,
    pub inputs: Inputs,
    pub integrator: Integrator<5>,
}

fn tolerances(solver: &SolverParams) -> Tolerances {
    Tolerances {
        relative: solver.relative_tolerance,
        absolute: solver.absolute_tolerance,
        max_step: solver.max_step,
    }
}

impl Simulation {
    /// Validates `params` and starts at `start_time` from `params.init`.
    pub fn new(params: Params, start_time: f64) -> Result<Self, ModelError> {
        let plant = Plant::new(&params)?;
        let init = &params.init;
        let q = Coordinates::new(
            init.roll,
            init.leg_r[0],
            init.leg_r[1],
            init.leg_l[0],
            init.leg_l[1],
        );
        let mut qd = Coordinates::zeros();
        if !params.hold_roll {
            qd[0] = init.roll_rate;
        }
        Ok(Simulation {
            params,
            plant,
            state: State {
                time: start_time,
                q,
                qd,
            },
            inputs: Inputs::default(),
            integrator: Integrator::new(),
        })
    }

    /// Rebuilds a simulation from a [`Snapshot`]; continues bit for bit.
    pub fn from_snapshot(snapshot: Snapshot) -> Result<Self, ModelError> {
        Ok(Simulation {
            plant: Plant::new(&snapshot.params)?,
            params: snapshot.params,
            state: snapshot.state,
            inputs: snapshot.inputs,
            integrator: snapshot.integrator,
        })
    }

    /// The state to save.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            params: self.params,
            state: self.state,
            inputs: self.inputs,
            integrator: self.integrator.clone(),
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// Inputs may change between advances.
    pub fn inputs_mut(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

    /// Integrator work so far.
    pub fn stats(&self) -> Stats {
        self.integrator.stats()
    }

    /// New controller gains (tunable between advances).
    pub fn set_controller(&mut self, controller: ControllerParams) -> Result<(), ParamError> {
        controller.validate()?;
        self.params.controller = controller;
        self.plant.controller = controller;
        Ok(())
    }

    /// New reference amplitude and frequency (tunable); the source itself is
    /// fixed after the start.
    pub fn set_reference(&mut self, amplitude: f64, frequency: f64) -> Result<(), ParamError> {
        let reference = ReferenceParams {
            amplitude,
            frequency,
            ..self.params.reference
        };
        reference.validate()?;
        self.params.reference = reference;
        self.plant.reference = reference;
        Ok(())
    }

    /// New integrator settings (tunable).
    pub fn set_solver(&mut self, solver: SolverParams) -> Result<(), ParamError> {
        solver.validate()?;
        self.params.solver = solver;
        Ok(())
    }

    /// Advances to exactly `end`. On failure the state stays at the last
    /// accepted time.
    pub fn advance_to(&mut self, end: f64) -> Result<(), SolverError<ModelError>> {
        self.advance_to_observed(end, |_| {})
    }

    /// [`Simulation::advance_to`], calling `inside(state)` with the state at
    /// the end of each internal step before `end` (the state at `end` is
    /// [`Simulation::state`] afterwards): for checks of what happens
    /// between the caller's points.
    pub fn advance_to_observed(
        &mut self,
        end: f64,
        mut inside: impl FnMut(&State),
    ) -> Result<(), SolverError<ModelError>> {
        if end == self.state.time {
            return Ok(());
        }
        let modes = &self.plant.modes;
        let mut z = Modal {
            eta: modes.projection * self.state.q,
            rate: modes.projection * self.state.qd,
        };
        let mut t = self.state.time;
        let system = self.plant.with_inputs(&self.inputs);
        let result = self.integrator.advance_observed(
            &system,
            &tolerances(&self.params.solver),
            &mut t,
            &mut z,
            end,
            |t, z| {
                if t < end {
                    inside(&State {
                        time: t,
                        q: modes.shapes * z.eta,
                        qd: modes.shapes * z.rate,
                    });
                }
            },
        );
        self.state = State {
            time: t,
            q: modes.shapes * z.eta,
            qd: modes.shapes * z.rate,
        };
        result
    }

    /// The outputs at the current state.
    pub fn outputs(&self) -> Result<Outputs, ModelError> {
        Outputs::compute(
            &self.plant,
            self.state.time,
            &self.state.q,
            &self.state.qd,
            &self.inputs,
        )
    }
}
