//! FlexGear as an FMI 2.0 Co-Simulation slave: the [`Fmi2Model`] of the
//! generic layer around a [`Simulation`], dispatched by the value references
//! of [`crate::variables`].

use crate::variables::{vr, MODEL_INFO, VARIABLES};
use flexgear::design;
use flexgear::model::outputs::Outputs;
use flexgear::model::{Coordinates, Inputs, Params, Ramp, ReferenceSource};
use flexgear::simulation::{Simulation, Snapshot, State};
use flexgear::solver::{Integrator, Stats};
use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::variable::{Causality, Kind, ModelInfo, ValueReference};
use fmi2_export::{Fmi2Model, ModelError, StepFailure};
use std::cell::Cell;

/// One FlexGear instance.
#[derive(Clone, Debug)]
pub struct FlexGearFmu {
    sim: Simulation,
    /// Outputs at the current state, computed on first read after a change.
    outputs: Cell<Option<Outputs>>,
}

fn error(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

fn unknown(vr: ValueReference, kind: &str) -> ModelError {
    ModelError::new(format!(
        "FlexGear has no {kind} variable with value reference {vr}"
    ))
}

/// The Real parameter behind `vr`, for reading and writing.
fn real_parameter(params: &mut Params, vr: ValueReference) -> Option<&mut f64> {
    Some(match vr {
        vr::FUSELAGE_MASS => &mut params.fuselage.mass,
        vr::FUSELAGE_RADIUS => &mut params.fuselage.radius,
        vr::FUSELAGE_INERTIA => &mut params.fuselage.inertia,
        vr::LEG_LENGTH => &mut params.leg.length,
        vr::LEG_THICKNESS => &mut params.leg.thickness,
        vr::LEG_WIDTH => &mut params.leg.width,
        vr::LEG_YOUNGS_MODULUS => &mut params.leg.youngs_modulus,
        vr::LEG_DENSITY => &mut params.leg.density,
        vr::LEG_YIELD_STRENGTH => &mut params.leg.yield_strength,
        vr::LEG_SAFETY_FACTOR => &mut params.leg.safety_factor,
        vr::LEG_DAMPING_RATIO => &mut params.leg.damping_ratio,
        vr::LEG_ATTACH_ANGLE => &mut params.leg.attach_angle,
        vr::LEG_SPLAY_ANGLE => &mut params.leg.splay_angle,
        vr::GRAVITY => &mut params.gravity,
        vr::INIT_ROLL => &mut params.init.roll,
        vr::INIT_ROLL_RATE => &mut params.init.roll_rate,
        vr::INIT_LEG_R_Q1 => &mut params.init.leg_r[0],
        vr::INIT_LEG_R_Q2 => &mut params.init.leg_r[1],
        vr::INIT_LEG_L_Q1 => &mut params.init.leg_l[0],
        vr::INIT_LEG_L_Q2 => &mut params.init.leg_l[1],
        vr::REFERENCE_AMPLITUDE => &mut params.reference.amplitude,
        vr::REFERENCE_FREQUENCY => &mut params.reference.frequency,
        vr::CONTROLLER_LAMBDA => &mut params.controller.lambda,
        vr::CONTROLLER_KD => &mut params.controller.kd,
        vr::CONTROLLER_KP => &mut params.controller.kp,
        vr::CONTROLLER_TORQUE_LIMIT => &mut params.controller.torque_limit,
        vr::SOLVER_RELATIVE_TOLERANCE => &mut params.solver.relative_tolerance,
        vr::SOLVER_ABSOLUTE_TOLERANCE => &mut params.solver.absolute_tolerance,
        vr::SOLVER_MAX_STEP => &mut params.solver.max_step,
        _ => return None,
    })
}

/// The Real input behind `vr`.
fn input(inputs: &mut Inputs, vr: ValueReference) -> Option<&mut Ramp> {
    Some(match vr {
        vr::DECK_ROLL => &mut inputs.deck_roll,
        vr::DECK_ROLL_RATE => &mut inputs.deck_roll_rate,
        vr::DECK_ROLL_ACCELERATION => &mut inputs.deck_roll_acceleration,
        vr::DISTURBANCE_TORQUE => &mut inputs.disturbance_torque,
        _ => return None,
    })
}

/// The Real output behind `vr`.
fn output(o: &Outputs, vr: ValueReference) -> Option<f64> {
    let leg = |first: ValueReference, i: usize| {
        let l = &o.legs[i];
        [
            l.q[0],
            l.q[1],
            l.q_rate[0],
            l.q_rate[1],
            l.tip_deflection,
            l.tip_slope,
            l.root_moment,
            l.root_stress,
            l.stress_ratio,
        ]
        .get((vr - first) as usize)
        .copied()
    };
    match vr {
        vr::ROLL => Some(o.roll),
        vr::ROLL_RATE => Some(o.roll_rate),
        vr::ROLL_ACCELERATION => Some(o.roll_acceleration),
        vr::REFERENCE_ROLL => Some(o.reference_roll),
        vr::REFERENCE_ROLL_RATE => Some(o.reference_rate),
        vr::CONTROL_TORQUE => Some(o.control_torque),
        vr::CONTROL_ERROR => Some(o.control_error),
        vr::ENERGY_KINETIC => Some(o.kinetic_energy),
        vr::ENERGY_POTENTIAL => Some(o.potential_energy),
        vr::ENERGY_TOTAL => Some(o.total_energy),
        vr::ANGULAR_MOMENTUM => Some(o.angular_momentum),
        vr::POWER_INPUT => Some(o.input_power),
        vr::POWER_DISSIPATED => Some(o.dissipated_power),
        vr::GRAVITY_TORQUE => Some(o.gravity_torque),
        v if (vr::LEG_R_FIRST..vr::LEG_R_FIRST + 9).contains(&v) => leg(vr::LEG_R_FIRST, 0),
        v if (vr::LEG_L_FIRST..vr::LEG_L_FIRST + 9).contains(&v) => leg(vr::LEG_L_FIRST, 1),
        _ => None,
    }
}

impl FlexGearFmu {
    fn from_simulation(sim: Simulation) -> Self {
        FlexGearFmu {
            sim,
            outputs: Cell::new(None),
        }
    }

    fn outputs(&self) -> Result<Outputs, ModelError> {
        if let Some(o) = self.outputs.get() {
            return Ok(o);
        }
        let o = self.sim.outputs().map_err(error)?;
        self.outputs.set(Some(o));
        Ok(o)
    }

    /// Applies a parameter change: validated whole, then the simulation is
    /// restarted from the new parameters (before the run starts) or retuned
    /// (tunables during the run).
    fn change_params(
        &mut self,
        change: impl FnOnce(&mut Params) -> Result<(), ModelError>,
    ) -> Result<(), ModelError> {
        let mut params = *self.sim.params();
        change(&mut params)?;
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

    /// Calculated parameters (FMU.md §4).
    fn calculated(&self, vr: ValueReference) -> Option<Result<f64, ModelError>> {
        let plant = self.sim.plant();
        let leg = &self.sim.params().leg;
        Some(match vr {
            vr::GEAR_TOTAL_INERTIA => Ok(plant.gear_inertia),
            vr::LEG_NATURAL_FREQUENCY => Ok(plant.leg_frequencies[0] / std::f64::consts::TAU),
            vr::LEG_MASS => Ok(plant.section.mass()),
            vr::LEG_MAX_TIP_SLOPE => design::max_tip_slope(
                leg.youngs_modulus,
                leg.yield_strength,
                leg.safety_factor,
                leg.length,
                leg.thickness,
            )
            .map_err(error),
            vr::GEAR_MAX_GROUND_ANGLE => design::max_ground_angle(
                leg.youngs_modulus,
                leg.yield_strength,
                leg.safety_factor,
                leg.length,
                leg.thickness,
                None,
            )
            .map_err(error),
            _ => return None,
        })
    }
}

impl Fmi2Model for FlexGearFmu {
    fn info() -> &'static ModelInfo {
        &MODEL_INFO
    }

    fn new() -> Self {
        let sim = Simulation::new(Params::default(), MODEL_INFO.default_experiment.start_time)
            .expect("the defaults are valid (tested)");
        Self::from_simulation(sim)
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        // Dispatch by the value-reference blocks of `variables::vr`, outputs
        // (the hot path) first.
        let value = match vr {
            vr::FIRST_OUTPUT..vr::FIRST_CALCULATED => output(&self.outputs()?, vr),
            vr::FIRST_INPUT..vr::FIRST_OUTPUT => {
                let mut inputs = *self.sim.inputs();
                input(&mut inputs, vr).map(|ramp| ramp.at(self.sim.time()))
            }
            vr::FIRST_CALCULATED.. => {
                return self
                    .calculated(vr)
                    .unwrap_or_else(|| Err(unknown(vr, "Real")))
            }
            _ => {
                let mut params = *self.sim.params();
                real_parameter(&mut params, vr).map(|value| *value)
            }
        };
        value.ok_or_else(|| unknown(vr, "Real"))
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match vr {
            vr::LEG_LINKS => Ok(self.sim.params().leg.links),
            vr::REFERENCE_SOURCE => Ok(self.sim.params().reference.source.index()),
            _ => Err(unknown(vr, "Integer or Enumeration")),
        }
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        match vr {
            vr::NONLINEAR => Ok(self.sim.params().nonlinear),
            vr::HOLD_ROLL => Ok(self.sim.params().hold_roll),
            _ => Err(unknown(vr, "Boolean")),
        }
    }

    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        Err(unknown(vr, "String"))
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        let time = self.sim.time();
        if let Some(ramp) = input(self.sim.inputs_mut(), vr) {
            if !value.is_finite() {
                let name = VARIABLES
                    .iter()
                    .find(|v| v.vr == vr)
                    .map_or("input", |v| v.name);
                return Err(ModelError::new(format!(
                    "{name} must be finite, got {value}"
                )));
            }
            ramp.set(value, time);
            self.outputs.set(None);
            return Ok(());
        }
        self.change_params(|p| {
            *real_parameter(p, vr).ok_or_else(|| unknown(vr, "settable Real"))? = value;
            Ok(())
        })
    }

    fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        self.change_params(|p| {
            match vr {
                vr::LEG_LINKS => p.leg.links = value,
                vr::REFERENCE_SOURCE => {
                    p.reference.source = ReferenceSource::from_index(value).map_err(error)?
                }
                _ => return Err(unknown(vr, "settable Integer")),
            }
            Ok(())
        })
    }

    fn set_boolean(&mut self, vr: ValueReference, value: bool) -> Result<(), ModelError> {
        self.change_params(|p| {
            match vr {
                vr::NONLINEAR => p.nonlinear = value,
                vr::HOLD_ROLL => p.hold_roll = value,
                _ => return Err(unknown(vr, "settable Boolean")),
            }
            Ok(())
        })
    }

    fn set_string(&mut self, vr: ValueReference, _value: &str) -> Result<(), ModelError> {
        Err(unknown(vr, "String"))
    }

    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        if order != 1 {
            return Err(ModelError::new(format!(
                "fmi2SetRealInputDerivatives: FlexGear extrapolates inputs to first order only, got order {order}"
            )));
        }
        if !value.is_finite() {
            return Err(ModelError::new(format!(
                "fmi2SetRealInputDerivatives: derivative of vr {vr} must be finite, got {value}"
            )));
        }
        let time = self.sim.time();
        let ramp = input(self.sim.inputs_mut(), vr).ok_or_else(|| unknown(vr, "input"))?;
        let current = ramp.at(time);
        ramp.set(current, time);
        ramp.set_slope(value);
        self.outputs.set(None);
        Ok(())
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        Err(ModelError::new(format!(
            "fmi2GetRealOutputDerivatives: FlexGear declares maxOutputDerivativeOrder = 0 (asked for order {order} of vr {vr})"
        )))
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
            params.solver.relative_tolerance = tolerance;
            params.solver.validate().map_err(|e| {
                ModelError::new(format!(
                    "fmi2SetupExperiment: tolerance {tolerance} refused: {e}"
                ))
            })?;
        }
        let mut sim = Simulation::new(params, start_time).map_err(error)?;
        *sim.inputs_mut() = *self.sim.inputs();
        self.sim = sim;
        self.outputs.set(None);
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        // Every set was validated as a whole parameter set; this re-check
        // guards the invariant at the point FMU.md §3 names.
        self.sim.params().validate().map_err(error)
    }

    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure> {
        self.outputs.set(None);
        let end = current_communication_point + step;
        self.sim.advance_to(end).map_err(|e| StepFailure::Discard {
            last_successful_time: self.sim.time(),
            reason: format!(
                "fmi2DoStep: integration from t = {current_communication_point} s failed: {e}"
            ),
        })
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let snapshot = self.sim.snapshot();
        let mut e = Encoder::new(out);
        let mut params = snapshot.params;
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            match v.kind {
                Kind::Real { .. } => e.f64(
                    *real_parameter(&mut params, v.vr)
                        .expect("every Real parameter is dispatched (tested)"),
                ),
                Kind::Integer { .. } | Kind::Enumeration { .. } => e.u32(
                    self.get_integer(v.vr)
                        .expect("every Integer parameter is dispatched (tested)")
                        as u32,
                ),
                Kind::Boolean => e.bool(
                    self.get_boolean(v.vr)
                        .expect("every Boolean parameter is dispatched (tested)"),
                ),
                Kind::String => {}
            }
        }
        let state = snapshot.state;
        e.f64(state.time);
        e.f64s(state.q.as_slice());
        e.f64s(state.qd.as_slice());
        let inputs = snapshot.inputs;
        for ramp in [
            inputs.deck_roll,
            inputs.deck_roll_rate,
            inputs.deck_roll_acceleration,
            inputs.disturbance_torque,
        ] {
            e.f64(ramp.value);
            e.f64(ramp.slope);
            e.f64(ramp.origin);
        }
        e.opt_f64(snapshot.integrator.next_step());
        e.opt_f64(snapshot.integrator.last_step());
        let stats = snapshot.integrator.stats();
        e.u64(stats.accepted_steps);
        e.u64(stats.rejected_steps);
        e.u64(stats.single_steps);
        e.u64(stats.forcing_evaluations);
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut d = Decoder::new(bytes);
        let mut fresh = Self::new();
        let mut params = Params::default();
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            match v.kind {
                Kind::Real { .. } => {
                    *real_parameter(&mut params, v.vr).ok_or_else(|| unknown(v.vr, "Real"))? =
                        d.f64()?
                }
                Kind::Integer { .. } | Kind::Enumeration { .. } => {
                    let value = d.u32()? as i32;
                    match v.vr {
                        vr::LEG_LINKS => params.leg.links = value,
                        _ => {
                            params.reference.source =
                                ReferenceSource::from_index(value).map_err(error)?
                        }
                    }
                }
                Kind::Boolean => {
                    let value = d.bool()?;
                    match v.vr {
                        vr::NONLINEAR => params.nonlinear = value,
                        _ => params.hold_roll = value,
                    }
                }
                Kind::String => {}
            }
        }
        let time = d.f64()?;
        let q = coordinates(&d.f64s()?)?;
        let qd = coordinates(&d.f64s()?)?;
        let mut ramps = [Ramp::default(); 4];
        for ramp in &mut ramps {
            *ramp = Ramp {
                value: d.f64()?,
                slope: d.f64()?,
                origin: d.f64()?,
            };
        }
        let step = d.opt_f64()?;
        let last_step = d.opt_f64()?;
        let stats = Stats {
            accepted_steps: d.u64()?,
            rejected_steps: d.u64()?,
            single_steps: d.u64()?,
            forcing_evaluations: d.u64()?,
        };
        d.finish()?;
        let [deck_roll, deck_roll_rate, deck_roll_acceleration, disturbance_torque] = ramps;
        fresh.sim = Simulation::from_snapshot(Snapshot {
            params,
            state: State { time, q, qd },
            inputs: Inputs {
                deck_roll,
                deck_roll_rate,
                deck_roll_acceleration,
                disturbance_torque,
            },
            integrator: Integrator::resume(step, last_step, stats),
        })
        .map_err(error)?;
        Ok(fresh)
    }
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
