//! # Baseline: the trivial one-state FMU
//!
//! `dx/dt = -k·x + u(t)`, `x(t0) = x0`, integrated exactly. It is the
//! benchmark baseline FlexGear's per-step cost is compared with (the same
//! generic FMI 2.0 layer around almost no physics) and a test model of that
//! layer (`flexgear::fmi2`).
//!
//! Within a communication step from `t` the input is extrapolated linearly
//! with the derivative given by `fmi2SetRealInputDerivatives`:
//! `u(t + s) = u₀ + u̇·s`. With `e = exp(-k·h)`, `φ₁ = (1 - e)/k` and
//! `φ₂ = (h - φ₁)/k`, the exact solution of the linear ODE over a step `h` is
//!
//! ```text
//! x(t + h) = e·x(t) + φ₁·u₀ + φ₂·u̇
//! ```
//!
//! (variation of constants; `φ₁ = ∫₀ʰ e^{-k(h-s)} ds`, `φ₂ = ∫₀ʰ s·e^{-k(h-s)} ds`).
//! `φ₁` uses `expm1` so it is accurate for small `k·h`; `φ₂` loses about
//! `ε/(k·h)²` relative to cancellation, negligible for the steps in use.
#![allow(non_snake_case)] // the library is named `Baseline` so the binary is `libBaseline.so`

use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;
use fmi2_export::{Fmi2Model, ModelError, StepFailure};

/// Value references of the variable table.
pub mod vr {
    use fmi2_export::variable::ValueReference;
    /// `x`, the state (output).
    pub const X: ValueReference = 1;
    /// `der(x)` (output).
    pub const DER_X: ValueReference = 2;
    /// `u`, the input.
    pub const U: ValueReference = 3;
    /// `k`, the decay rate (tunable parameter).
    pub const K: ValueReference = 4;
    /// `x0`, the initial state (fixed parameter).
    pub const X0: ValueReference = 5;
}

const fn real(unit: &'static str, min: Option<f64>) -> Kind {
    Kind::Real {
        unit: Some(unit),
        display_unit: None,
        min,
        max: None,
        derivative_of: None,
    }
}

static VARIABLES: [Variable; 5] = [
    Variable {
        vr: vr::X,
        name: "x",
        description: "State x, decaying at rate k towards u/k",
        kind: real("1", None),
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: None,
        start: None,
    },
    Variable {
        vr: vr::DER_X,
        name: "der(x)",
        description: "Time derivative of x, -k*x + u",
        kind: Kind::Real {
            unit: Some("1/s"),
            display_unit: None,
            min: None,
            max: None,
            derivative_of: Some(vr::X),
        },
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: None,
        start: None,
    },
    Variable {
        vr: vr::U,
        name: "u",
        description: "Input u driving x",
        kind: real("1/s", None),
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Some(Start::Real(0.0)),
    },
    Variable {
        vr: vr::K,
        name: "k",
        description: "Decay rate k (> 0); may change between steps",
        kind: real("1/s", None),
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: Some(Initial::Exact),
        start: Some(Start::Real(1.0)),
    },
    Variable {
        vr: vr::X0,
        name: "x0",
        description: "Initial value of x",
        kind: real("1", None),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Some(Start::Real(1.0)),
    },
];

static UNITS: [UnitDefinition; 2] = [
    UnitDefinition {
        name: "1",
        base: BaseUnit::ONE,
        display_units: &[],
    },
    UnitDefinition {
        name: "1/s",
        base: BaseUnit {
            s: -1,
            ..BaseUnit::ONE
        },
        display_units: &[],
    },
];

static INFO: ModelInfo = ModelInfo {
    model_name: "Baseline",
    model_identifier: "Baseline",
    description: "Trivial one-state FMU dx/dt = -k*x + u, solved exactly (benchmark baseline)",
    author: "FlexGear project",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "FlexGear project",
    license: "MIT",
    generation_tool: "flexgear build-fmu",
    units: &UNITS,
    enumerations: &[],
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 20.0,
        step_size: 0.001,
        tolerance: None,
    },
    capabilities: CoSimulationCapabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
    },
    variables: &VARIABLES,
};

/// The baseline model: its whole state.
#[derive(Clone, Debug, PartialEq)]
pub struct Baseline {
    time: f64,
    x: f64,
    k: f64,
    x0: f64,
    /// Input value as last set, at time `input_time`.
    u: f64,
    /// Input derivative `du/dt` from `input_time` on.
    du: f64,
    input_time: f64,
}

impl Baseline {
    /// The extrapolated input at `t`.
    fn input_at(&self, t: f64) -> f64 {
        self.u + self.du * (t - self.input_time)
    }

    fn unknown(vr: ValueReference) -> ModelError {
        ModelError::new(format!("Baseline has no such variable (vr {vr})"))
    }
}

impl Fmi2Model for Baseline {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        Baseline {
            time: INFO.default_experiment.start_time,
            x: 1.0,
            k: 1.0,
            x0: 1.0,
            u: 0.0,
            du: 0.0,
            input_time: INFO.default_experiment.start_time,
        }
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        match vr {
            vr::X => Ok(self.x),
            vr::DER_X => Ok(-self.k * self.x + self.input_at(self.time)),
            vr::U => Ok(self.u),
            vr::K => Ok(self.k),
            vr::X0 => Ok(self.x0),
            other => Err(Self::unknown(other)),
        }
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        Err(Self::unknown(vr))
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        Err(Self::unknown(vr))
    }

    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        Err(Self::unknown(vr))
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        match vr {
            vr::U => {
                // A new input value without a derivative is held constant.
                self.u = value;
                self.du = 0.0;
                self.input_time = self.time;
            }
            vr::K if value <= 0.0 => {
                return Err(ModelError::new(format!("k = {value} must be > 0")));
            }
            vr::K => self.k = value,
            vr::X0 => {
                self.x0 = value;
                self.x = value;
            }
            other => return Err(Self::unknown(other)),
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: ValueReference, _: i32) -> Result<(), ModelError> {
        Err(Self::unknown(vr))
    }

    fn set_boolean(&mut self, vr: ValueReference, _: bool) -> Result<(), ModelError> {
        Err(Self::unknown(vr))
    }

    fn set_string(&mut self, vr: ValueReference, _: &str) -> Result<(), ModelError> {
        Err(Self::unknown(vr))
    }

    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        _order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        if vr != vr::U {
            return Err(Self::unknown(vr));
        }
        self.u = self.input_at(self.time);
        self.du = value;
        self.input_time = self.time;
        Ok(())
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        _order: i32,
    ) -> Result<f64, ModelError> {
        match vr {
            vr::X => self.get_real(vr::DER_X),
            other => Err(ModelError::new(format!(
                "Baseline provides output derivatives of x only, not of vr {other}"
            ))),
        }
    }

    fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        self.time = start_time;
        self.input_time = start_time;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepFailure> {
        let k = self.k;
        let e = (-k * h).exp();
        let phi1 = -(-k * h).exp_m1() / k;
        let phi2 = (h - phi1) / k;
        self.x = e * self.x + phi1 * self.input_at(t) + phi2 * self.du;
        self.time = t + h;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let mut e = Encoder::new(out);
        for x in [
            self.time,
            self.x,
            self.k,
            self.x0,
            self.u,
            self.du,
            self.input_time,
        ] {
            e.f64(x);
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut d = Decoder::new(bytes);
        let model = Baseline {
            time: d.f64()?,
            x: d.f64()?,
            k: d.f64()?,
            x0: d.f64()?,
            u: d.f64()?,
            du: d.f64()?,
            input_time: d.f64()?,
        };
        d.finish()?;
        Ok(model)
    }
}

fmi2_export::export_fmi2!(Baseline);
