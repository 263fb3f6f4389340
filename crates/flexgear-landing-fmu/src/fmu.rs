//! FlexGearLanding as an FMI 2.0 Co-Simulation slave: the [`Fmi2Model`] of
//! the generic layer around a [`LandingSimulation`], dispatched through the
//! rows of [`crate::variables`].
//!
//! - Parameters are checked value by value when set (the table's `min`/`max`
//!   in the layer, [`LandingParams::validate_values`] here). The rules that
//!   relate two parameters ([`LandingParams::validate_relations`]:
//!   `friction.coulomb <= friction.static`, friction on or off) are checked
//!   at `fmi2ExitInitializationMode`, so an importer may set the parameters
//!   in any order (docs/FMU.md §3).
//! - The gear is placed at `fmi2ExitInitializationMode`, from the deck
//!   inputs in force then (docs/LANDING.md §5).
//! - The outputs are computed when first read after a change (a step, a
//!   set) and kept until the next change: a master that sets the inputs
//!   and steps without reading pays for no evaluation, and reading many
//!   outputs pays for one. The plant needs its scratch space (`&mut`) to
//!   evaluate them from a getter (`&self`), hence the `RefCell`s: an
//!   instance is used by one thread at a time (FMI 2.0 §2.1.5).

use flexgear::landing::{
    FuselageMotion, LandingInputs, LandingMetrics, LandingOutputs, LandingParams,
    LandingSimulation, LandingSnapshot,
};
use flexgear::model::params::ParamError;
use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::warning::Warnings;
use fmi2_export::{Fmi2Model, ModelError, StepFailure};
use std::cell::{Ref, RefCell};

use crate::validity;
use crate::variables::MODEL_INFO;

/// What the output rows read: the outputs of the current state and the
/// landing metrics held so far.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observed {
    /// `fuselage.*`, `footR.*`, `legR.*`, `energy.*`, ... now.
    pub now: LandingOutputs,
    /// `landing.*`.
    pub landing: LandingMetrics,
}

/// One FlexGearLanding instance.
#[derive(Clone, Debug)]
pub struct FlexGearLandingFmu {
    /// The parameters as set (those of `sim` once they are consistent).
    params: LandingParams,
    /// A rule relating two parameters that the set ones break, checked
    /// again at `fmi2ExitInitializationMode`.
    inconsistent: Option<ParamError>,
    sim: RefCell<LandingSimulation>,
    /// The outputs of the current state, or why there are none; `None`
    /// until read after a change.
    observed: RefCell<Option<Result<Observed, String>>>,
    /// `landing.maxStressRatio` at the last validity check that evaluated
    /// the outputs ([`validity::needs_outputs`]).
    stress_checked_up_to: f64,
}

fn error(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Whether `a` and `b` differ only in the parameters that are tunable
/// (may change between steps).
fn only_tunables_differ(a: &LandingParams, b: &LandingParams) -> bool {
    let mut b_with_a_tunables = *b;
    b_with_a_tunables.controller = a.controller;
    b_with_a_tunables.reference.amplitude = a.reference.amplitude;
    b_with_a_tunables.reference.frequency = a.reference.frequency;
    b_with_a_tunables.solver = a.solver;
    b_with_a_tunables == *a
}

impl FlexGearLandingFmu {
    /// A simulation of `params` at `start_time` with `inputs` in force,
    /// the gear placed from them.
    fn start(
        params: LandingParams,
        start_time: f64,
        inputs: LandingInputs,
    ) -> Result<LandingSimulation, ModelError> {
        let mut sim = LandingSimulation::new(params, start_time).map_err(error)?;
        *sim.inputs_mut() = inputs;
        sim.reinitialize();
        Ok(sim)
    }

    /// The state changed: the outputs are computed anew when read.
    fn state_changed(&mut self) {
        *self.observed.get_mut() = None;
    }

    /// The simulation, to change.
    fn sim_mut(&mut self) -> &mut LandingSimulation {
        self.sim.get_mut()
    }

    /// The simulation, to read.
    fn sim(&self) -> Ref<'_, LandingSimulation> {
        self.sim.borrow()
    }

    /// The parameter set the rows read.
    pub fn parameters(&self) -> &LandingParams {
        &self.params
    }

    /// Applies a parameter change: each value checked; tunables retune the
    /// running simulation, others restart it (before the run starts: the
    /// layer refuses fixed parameters later).
    pub fn change_parameters(
        &mut self,
        change: impl FnOnce(&mut LandingParams),
    ) -> Result<(), ModelError> {
        let mut params = self.params;
        change(&mut params);
        params.validate_values().map_err(error)?;
        self.inconsistent = params.validate_relations().err();
        if self.inconsistent.is_none() {
            if only_tunables_differ(self.sim_mut().params(), &params) {
                self.sim_mut()
                    .set_controller(params.controller)
                    .map_err(error)?;
                self.sim_mut()
                    .set_reference(params.reference.amplitude, params.reference.frequency)
                    .map_err(error)?;
                self.sim_mut().set_solver(params.solver).map_err(error)?;
            } else {
                *self.sim_mut() =
                    Self::start(params, self.sim_mut().time(), *self.sim_mut().inputs())?;
            }
            self.state_changed();
        }
        self.params = params;
        Ok(())
    }

    /// What the output rows read (computed on the first read after a
    /// change).
    pub fn outputs(&self) -> Result<Ref<'_, Observed>, ModelError> {
        if self.observed.borrow().is_none() {
            let mut sim = self.sim.borrow_mut();
            let observed = sim
                .outputs()
                .map(|now| Observed {
                    now,
                    landing: *sim.metrics(),
                })
                .map_err(|e| format!("no outputs at t = {} s: {e}", sim.time()));
            *self.observed.borrow_mut() = Some(observed);
        }
        Ref::filter_map(self.observed.borrow(), |o| o.as_ref()?.as_ref().ok()).map_err(|o| {
            let message = match &*o {
                Some(Err(e)) => e.clone(),
                _ => "no outputs".to_owned(),
            };
            ModelError::new(message)
        })
    }

    /// The inputs the rows read and write.
    pub fn inputs(&self) -> Ref<'_, LandingInputs> {
        Ref::map(self.sim(), LandingSimulation::inputs)
    }

    /// The inputs, for a change.
    pub fn inputs_mut(&mut self) -> &mut LandingInputs {
        self.sim_mut().inputs_mut()
    }

    /// After an input changed: the outputs are computed anew.
    pub fn inputs_changed(&mut self) {
        self.state_changed();
    }

    /// `gear.totalInertia`: the controller's `J` \[kg·m²\].
    pub fn gear_total_inertia(&self) -> Result<f64, ModelError> {
        Ok(self.sim().plant().controller.gear_inertia)
    }

    /// The `fuselage.*` motion rows, read off the state: they need no
    /// evaluation of the model, which the rows read through
    /// [`FlexGearLandingFmu::outputs`] do.
    pub fn fuselage(&self) -> Result<FuselageMotion, ModelError> {
        Ok(self.sim().fuselage())
    }

    /// The `landing.*` rows: the metrics held so far, without an
    /// evaluation.
    pub fn metrics(&self) -> Result<LandingMetrics, ModelError> {
        Ok(*self.sim().metrics())
    }

    /// `gear.totalMass` \[kg\].
    pub fn gear_total_mass(&self) -> Result<f64, ModelError> {
        Ok(self.sim().plant().total_mass)
    }

    /// `leg.mass` \[kg\]: one leg, all its links.
    pub fn leg_mass(&self) -> Result<f64, ModelError> {
        let section = self.sim().plant().section;
        Ok(section.mass_per_length * section.length)
    }

    /// `leg.naturalFrequency` \[Hz\]: the clamped beam's first frequency.
    pub fn leg_natural_frequency(&self) -> Result<f64, ModelError> {
        Ok(self.sim().plant().chain.first_frequency / std::f64::consts::TAU)
    }

    /// `leg.maxTipSlope` (docs/DESIGN.md §2).
    pub fn leg_max_tip_slope(&self) -> Result<f64, ModelError> {
        self.params.leg.max_tip_slope().map_err(error)
    }
}

impl Fmi2Model for FlexGearLandingFmu {
    fn new() -> Self {
        let params = LandingParams::default();
        let sim = LandingSimulation::new(params, MODEL_INFO.default_experiment.start_time)
            .expect("the defaults are valid (tested)");
        FlexGearLandingFmu {
            params,
            inconsistent: None,
            sim: RefCell::new(sim),
            observed: RefCell::new(None),
            stress_checked_up_to: 0.0,
        }
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        if let Some(tolerance) = tolerance {
            self.params.solver = self
                .params
                .solver
                .with_relative_tolerance(tolerance)
                .map_err(|e| ModelError::tolerance_refused(tolerance, e))?;
        }
        if self.inconsistent.is_none() {
            *self.sim_mut() = Self::start(self.params, start_time, *self.sim_mut().inputs())?;
            self.state_changed();
        } else {
            // Placed at fmi2ExitInitializationMode, once consistent.
            *self.sim_mut() = Self::start(
                *self.sim_mut().params(),
                start_time,
                *self.sim_mut().inputs(),
            )?;
        }
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        self.params.validate().map_err(error)?;
        self.inconsistent = None;
        self.stress_checked_up_to = 0.0;
        *self.sim_mut() =
            Self::start(self.params, self.sim_mut().time(), *self.sim_mut().inputs())?;
        self.state_changed();
        self.outputs().map(|_| ())
    }

    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure> {
        let end = current_communication_point + step;
        let advanced = self.sim_mut().advance_interpolating(end);
        self.state_changed();
        advanced.map_err(|e| {
            StepFailure::integration_failed(current_communication_point, self.sim_mut().time(), e)
        })
    }

    fn time(&self) -> f64 {
        self.sim().time()
    }

    /// The legs' yield warnings ([`crate::validity`]).
    fn check_validity(&mut self, warnings: &mut Warnings<'_>) {
        let max = self.sim_mut().metrics().max_stress_ratio;
        if !validity::needs_outputs(max, self.stress_checked_up_to, warnings) {
            return;
        }
        self.stress_checked_up_to = max;
        let allowable = self.sim_mut().plant().section.allowable_stress;
        // No outputs (a failed evaluation) is the master's error to read.
        if let Ok(observed) = self.outputs() {
            validity::check_legs(&observed, allowable, warnings);
        }
    }

    /// The dynamic part of the FMU state is the simulation's snapshot,
    /// with the parameters it runs on (the last consistent set, which
    /// differs from the table's while a two-parameter rule is pending).
    fn serialize_state(&self, e: &mut Encoder<'_>) {
        let bytes = postcard::to_allocvec(&self.sim().snapshot())
            .expect("postcard encodes plain numbers and vectors without failing");
        e.bytes(&bytes);
    }

    fn deserialize_state(&mut self, d: &mut Decoder<'_>) -> Result<(), ModelError> {
        let snapshot: LandingSnapshot = postcard::from_bytes(d.bytes()?)
            .map_err(|e| ModelError::new(format!("serialized FMU state malformed: {e}")))?;
        let expected = LandingSimulation::new(snapshot.params, snapshot.time)
            .map_err(error)?
            .state()
            .len();
        if snapshot.state.len() != expected {
            return Err(ModelError::new(format!(
                "serialized FMU state malformed: {} states for a model of {expected}",
                snapshot.state.len()
            )));
        }
        *self.sim_mut() = LandingSimulation::from_snapshot(snapshot).map_err(error)?;
        self.stress_checked_up_to = 0.0;
        self.state_changed();
        Ok(())
    }
}
