//! FlexGear as an FMI 2.0 Co-Simulation slave: the [`Fmi2Model`] of the
//! generic layer around a [`Simulation`], dispatched through the rows of
//! [`crate::variables`].

use flexgear::model::outputs::Outputs;
use flexgear::model::{Coordinates, Inputs, Params, Signal};
use flexgear::simulation::{Simulation, Snapshot, State};
use flexgear::solver::{Integrator, Stats};
use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::warning::Warnings;
use fmi2_export::{Fmi2Model, ModelError, StepFailure};
use std::cell::Cell;

use crate::validity::{self, StepPeaks};
use crate::variables::MODEL_INFO;

/// One FlexGear instance.
#[derive(Clone, Debug)]
pub struct FlexGearFmu {
    sim: Simulation,
    /// Outputs at the current state, computed on first read after a change.
    outputs: Cell<Option<Outputs>>,
    /// The validity limits passed inside the last step, for its check.
    peaks: StepPeaks,
}

fn error(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// The table's accessors (see [`fmi2_export::table`]) and the calculated
/// parameters (docs/FMU.md §4).
impl FlexGearFmu {
    fn from_simulation(sim: Simulation) -> Self {
        FlexGearFmu {
            sim,
            outputs: Cell::new(None),
            peaks: StepPeaks::default(),
        }
    }

    /// The parameter set the rows read.
    pub fn parameters(&self) -> &Params {
        self.sim.params()
    }

    /// Applies a parameter change: validated whole, then the simulation is
    /// restarted from the new parameters (before the run starts) or retuned
    /// (tunables during the run).
    pub fn change_parameters(
        &mut self,
        change: impl FnOnce(&mut Params),
    ) -> Result<(), ModelError> {
        let mut params = *self.sim.params();
        change(&mut params);
        params.validate().map_err(error)?;
        let old = self.sim.params();
        let mut tunables_reverted = params;
        tunables_reverted.controller = old.controller;
        tunables_reverted.reference.amplitude = old.reference.amplitude;
        tunables_reverted.reference.frequency = old.reference.frequency;
        tunables_reverted.solver = old.solver;
        let only_tunables = tunables_reverted == *old;
        if only_tunables {
            self.sim.set_controller(params.controller).map_err(error)?;
            self.sim
                .set_reference(params.reference.amplitude, params.reference.frequency)
                .map_err(error)?;
            self.sim.set_solver(params.solver).map_err(error)?;
        } else {
            let mut sim = Simulation::new(params, self.sim.time()).map_err(error)?;
            *sim.inputs_mut() = *self.sim.inputs();
            self.sim = sim;
        }
        self.outputs.set(None);
        Ok(())
    }

    /// The outputs at the current state (computed once per state).
    pub fn outputs(&self) -> Result<Outputs, ModelError> {
        if let Some(o) = self.outputs.get() {
            return Ok(o);
        }
        let o = self.sim.outputs().map_err(error)?;
        self.outputs.set(Some(o));
        Ok(o)
    }

    /// The inputs the rows read and write.
    pub fn inputs(&self) -> &Inputs {
        self.sim.inputs()
    }

    /// The inputs, for a change.
    pub fn inputs_mut(&mut self) -> &mut Inputs {
        self.sim.inputs_mut()
    }

    /// After an input changed: the cached outputs are stale.
    pub fn inputs_changed(&mut self) {
        self.outputs.set(None);
    }

    /// `gear.totalInertia`.
    pub fn gear_total_inertia(&self) -> Result<f64, ModelError> {
        Ok(self.sim.plant().gear_inertia)
    }

    /// `leg.naturalFrequency` \[Hz\].
    pub fn leg_natural_frequency(&self) -> Result<f64, ModelError> {
        Ok(self.sim.plant().leg_frequencies[0] / std::f64::consts::TAU)
    }

    /// `leg.mass`.
    pub fn leg_mass(&self) -> Result<f64, ModelError> {
        Ok(self.sim.plant().section.mass())
    }

    /// `leg.maxTipSlope` (docs/DESIGN.md §2).
    pub fn leg_max_tip_slope(&self) -> Result<f64, ModelError> {
        self.sim.params().leg.max_tip_slope().map_err(error)
    }

    /// `gear.maxGroundAngle` (docs/DESIGN.md §4, rigid offset = leg length).
    pub fn gear_max_ground_angle(&self) -> Result<f64, ModelError> {
        self.sim.params().leg.max_ground_angle(None).map_err(error)
    }
}

impl Fmi2Model for FlexGearFmu {
    fn new() -> Self {
        let sim = Simulation::new(Params::default(), MODEL_INFO.default_experiment.start_time)
            .expect("the defaults are valid (tested)");
        Self::from_simulation(sim)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        if !start_time.is_finite() {
            return Err(ModelError::new(format!(
                "fmi2SetupExperiment: startTime must be finite, got {start_time}"
            )));
        }
        let mut params = *self.sim.params();
        if let Some(tolerance) = tolerance {
            params.solver = params
                .solver
                .with_relative_tolerance(tolerance)
                .map_err(|e| ModelError::tolerance_refused(tolerance, e))?;
        }
        let mut sim = Simulation::new(params, start_time).map_err(error)?;
        *sim.inputs_mut() = *self.sim.inputs();
        self.sim = sim;
        self.outputs.set(None);
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        // Every set was validated as a whole parameter set; this re-check
        // guards the invariant at the point docs/FMU.md §3 names.
        self.sim.params().validate().map_err(error)
    }

    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure> {
        self.outputs.set(None);
        let end = current_communication_point + step;
        let section = self.sim.plant().section;
        // Only this step's states: not those of a step that failed or was
        // rolled back.
        self.peaks.clear();
        let peaks = &mut self.peaks;
        let advanced = self
            .sim
            .advance_to_observed(end, |s| peaks.observe(&section, s.time, &s.q, &s.qd));
        advanced.map_err(|e| {
            StepFailure::integration_failed(current_communication_point, self.sim.time(), e)
        })
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    /// The legs' yield and Ritz-range warnings ([`crate::validity`]).
    fn check_validity(&mut self, warnings: &mut Warnings<'_>) {
        let state = self.sim.state();
        let section = &self.sim.plant().section;
        self.peaks.report(section, warnings);
        validity::check_legs(section, &state.q, &state.qd, None, warnings);
    }

    fn serialize_state(&self, e: &mut Encoder<'_>) {
        let Snapshot {
            params: _,
            state,
            inputs,
            integrator,
        } = self.sim.snapshot();
        e.f64(state.time);
        e.f64s(state.q.as_slice());
        e.f64s(state.qd.as_slice());
        for signal in signals(&inputs) {
            e.f64(signal.value);
            for derivative in signal.derivatives {
                e.f64(derivative);
            }
            e.f64(signal.origin);
        }
        e.opt_f64(integrator.next_step());
        e.opt_f64(integrator.last_step());
        let Stats {
            accepted_steps,
            rejected_steps,
            single_steps,
            forcing_evaluations,
        } = integrator.stats();
        for count in [
            accepted_steps,
            rejected_steps,
            single_steps,
            forcing_evaluations,
        ] {
            e.u64(count);
        }
    }

    fn deserialize_state(&mut self, d: &mut Decoder<'_>) -> Result<(), ModelError> {
        let time = d.f64()?;
        let q = coordinates(&d.f64s()?)?;
        let qd = coordinates(&d.f64s()?)?;
        let mut inputs = Inputs::default();
        for signal in signals_mut(&mut inputs) {
            signal.value = d.f64()?;
            for derivative in &mut signal.derivatives {
                *derivative = d.f64()?;
            }
            signal.origin = d.f64()?;
        }
        let step = d.opt_f64()?;
        let last_step = d.opt_f64()?;
        let stats = Stats {
            accepted_steps: d.u64()?,
            rejected_steps: d.u64()?,
            single_steps: d.u64()?,
            forcing_evaluations: d.u64()?,
        };
        self.sim = Simulation::from_snapshot(Snapshot {
            params: *self.sim.params(),
            state: State { time, q, qd },
            inputs,
            integrator: Integrator::resume(step, last_step, stats),
        })
        .map_err(error)?;
        self.outputs.set(None);
        Ok(())
    }
}

/// Every input signal, in the FMU-state order (exhaustive: a new input is a
/// compile error here).
fn signals(inputs: &Inputs) -> [Signal; 4] {
    let Inputs {
        deck_roll,
        deck_roll_rate,
        deck_roll_acceleration,
        disturbance_torque,
    } = *inputs;
    [
        deck_roll,
        deck_roll_rate,
        deck_roll_acceleration,
        disturbance_torque,
    ]
}

fn signals_mut(inputs: &mut Inputs) -> [&mut Signal; 4] {
    let Inputs {
        deck_roll,
        deck_roll_rate,
        deck_roll_acceleration,
        disturbance_torque,
    } = inputs;
    [
        deck_roll,
        deck_roll_rate,
        deck_roll_acceleration,
        disturbance_torque,
    ]
}

fn coordinates(values: &[f64]) -> Result<Coordinates, ModelError> {
    (values.len() == 5)
        .then(|| Coordinates::from_column_slice(values))
        .ok_or_else(|| {
            ModelError::new(format!(
                "FMU state: expected 5 coordinates, got {}",
                values.len()
            ))
        })
}
