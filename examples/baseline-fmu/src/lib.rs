//! # Baseline: the trivial one-state FMU
//!
//! `dx/dt = -k·x + u(t)`, `x(t0) = x0`, integrated exactly. It is the
//! benchmark baseline FlexGear's per-step cost is compared with (the same
//! generic FMI 2.0 layer around almost no physics) and a test model of that
//! layer (`fmi2-export`).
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

fmi2_export::variable_table! {
    model = Baseline;
    info = INFO;
    /// `x`, the state (output).
    X = 1: output("x", "State x, decaying at rate k towards u/k", Kind::real("1", None), x);
    /// `der(x)` (output).
    DER_X = 2: output("der(x)", "Time derivative of x, -k*x + u", Kind::Real { unit: Some("1/s"), display_unit: None, min: None, max: None, derivative_of: Some(1) }, der_x);
    /// `u`, the input.
    U = 3: input("u", "Input u driving x", Kind::real("1/s", None), u);
    /// `k`, the decay rate (tunable parameter).
    K = 4: real_parameter("k", "Decay rate k (> 0); may change between steps", Tunable, Kind::real("1/s", None).with_min(0.0), 1.0, k);
    /// `x0`, the initial state (fixed parameter).
    X0 = 5: real_parameter("x0", "Initial value of x", Fixed, Kind::real("1", None), 1.0, x0);
}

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
        // The exact solution below integrates a first-order input.
        max_input_derivative_order: 1,
        max_output_derivative_order: 1,
        ..CoSimulationCapabilities::STANDARD
    },
    variables: VARIABLES,
};

/// The parameters of [`Baseline`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameters {
    /// Decay rate `k` \[1/s\], `> 0`.
    pub k: f64,
    /// Initial state `x0`.
    pub x0: f64,
}

/// The input `u` as a line in time: `value + slope · (t - origin)`
/// (`fmi2SetRealInputDerivatives` gives the slope).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Signal {
    value: f64,
    slope: f64,
    origin: f64,
}

impl Signal {
    fn at(&self, t: f64) -> f64 {
        self.value + self.slope * (t - self.origin)
    }

    /// A new value without a derivative is held constant.
    fn set(&mut self, value: f64, t: f64) {
        *self = Signal {
            value,
            slope: 0.0,
            origin: t,
        };
    }

    /// The slope given at `t` (the layer passes only order 1: see
    /// `max_input_derivative_order`).
    fn continue_with_derivative(&mut self, t: f64, order: usize, slope: f64) {
        debug_assert_eq!(order, 1);
        *self = Signal {
            value: self.at(t),
            slope,
            origin: t,
        };
    }
}

/// The inputs of [`Baseline`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    pub u: Signal,
}

/// What the outputs are read from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    pub x: f64,
    pub der_x: f64,
}

/// The baseline model: its whole state.
#[derive(Clone, Debug, PartialEq)]
pub struct Baseline {
    time: f64,
    x: f64,
    parameters: Parameters,
    inputs: Inputs,
}

/// The table's accessors (see [`fmi2_export::table`]).
impl Baseline {
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// `k > 0`; a new `x0` restarts `x` from it.
    pub fn change_parameters(
        &mut self,
        change: impl FnOnce(&mut Parameters),
    ) -> Result<(), ModelError> {
        let mut p = self.parameters;
        change(&mut p);
        if p.k <= 0.0 {
            return Err(ModelError::new(format!("k must be > 0, got {}", p.k)));
        }
        if p.x0 != self.parameters.x0 {
            self.x = p.x0;
        }
        self.parameters = p;
        Ok(())
    }

    pub fn outputs(&self) -> Result<Outputs, ModelError> {
        Ok(Outputs {
            x: self.x,
            der_x: -self.parameters.k * self.x + self.inputs.u.at(self.time),
        })
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    pub fn inputs_mut(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

    /// Nothing is cached.
    pub fn inputs_changed(&mut self) {}
}

impl Fmi2Model for Baseline {
    fn new() -> Self {
        let t0 = INFO.default_experiment.start_time;
        Baseline {
            time: t0,
            x: 1.0,
            parameters: Parameters { k: 1.0, x0: 1.0 },
            inputs: Inputs {
                u: Signal {
                    value: 0.0,
                    slope: 0.0,
                    origin: t0,
                },
            },
        }
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        _order: i32,
    ) -> Result<f64, ModelError> {
        match vr {
            vr::X => Ok(self.outputs()?.der_x),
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
        self.inputs.u.origin = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepFailure> {
        let k = self.parameters.k;
        let e = (-k * h).exp();
        let phi1 = -(-k * h).exp_m1() / k;
        let phi2 = (h - phi1) / k;
        let u = self.inputs.u;
        self.x = e * self.x + phi1 * u.at(t) + phi2 * u.slope;
        self.time = t + h;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn serialize_state(&self, e: &mut Encoder<'_>) {
        let Signal {
            value,
            slope,
            origin,
        } = self.inputs.u;
        for x in [self.time, self.x, value, slope, origin] {
            e.f64(x);
        }
    }

    fn deserialize_state(&mut self, d: &mut Decoder<'_>) -> Result<(), ModelError> {
        self.time = d.f64()?;
        self.x = d.f64()?;
        self.inputs.u = Signal {
            value: d.f64()?,
            slope: d.f64()?,
            origin: d.f64()?,
        };
        Ok(())
    }
}

fmi2_export::export_fmi2!(Baseline);
