//! `Probe`: a test model with one variable of every type, causality and
//! variability the layer distinguishes, and inputs that make `do_step`
//! discard, fail or panic; plus [`Session`], an in-process importer calling
//! the generic entry functions (no symbols exported, so this test binary can
//! link next to any `export_fmi2!`).

use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::types::*;
use fmi2_export::variable::*;
use fmi2_export::warning::{Cause, Warnings};
use fmi2_export::{Fmi2Model, ModelError, StepFailure};

pub const P_FIXED: u32 = 1;
pub const P_TUNABLE: u32 = 2;
pub const IN_REAL: u32 = 3;
pub const OUT_REAL: u32 = 4;
pub const P_COUNT: u32 = 5;
pub const P_MODE: u32 = 6;
pub const P_FLAG: u32 = 7;
pub const P_LABEL: u32 = 8;
pub const CALC_DOUBLE: u32 = 9;
pub const IN_DISCARD: u32 = 10;
pub const IN_ERROR: u32 = 11;
pub const IN_PANIC: u32 = 12;
pub const LOCAL_X: u32 = 13;
pub const C_PI: u32 = 14;
/// A value reference absent from the table.
pub const UNKNOWN: u32 = 999;

/// Where a discarded step stops: this fraction of the step.
pub const DISCARD_FRACTION: f64 = 0.5;
/// `out.real` above this is the probe's one warning cause ([`Y_LARGE`]).
pub const Y_WARNING_LIMIT: f64 = 1000.0;
/// The probe's warning cause: `out.real > Y_WARNING_LIMIT`.
pub const Y_LARGE: Cause = Cause::new(0);
/// The consistency rule of `exit_initialization_mode`.
pub const MAX_COUNT_TIMES_FIXED: f64 = 100.0;

const fn real(min: Option<f64>, max: Option<f64>) -> Kind {
    Kind::Real {
        unit: None,
        display_unit: None,
        min,
        max,
        derivative_of: None,
    }
}

const fn var(
    vr: u32,
    name: &'static str,
    kind: Kind,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    start: Option<Start>,
) -> Variable {
    Variable {
        vr,
        name,
        description: "probe variable",
        kind,
        causality,
        variability,
        initial,
        start,
    }
}

use Causality as C;
use Variability as V;

#[rustfmt::skip]
static VARIABLES: [Variable; 14] = [
    var(P_FIXED, "p.fixed", real(Some(0.0), Some(50.0)), C::Parameter, V::Fixed, Some(Initial::Exact), Some(Start::Real(2.0))),
    var(P_TUNABLE, "p.tunable", real(None, None), C::Parameter, V::Tunable, Some(Initial::Exact), Some(Start::Real(1.0))),
    var(IN_REAL, "in.real", real(None, None), C::Input, V::Continuous, None, Some(Start::Real(0.0))),
    var(OUT_REAL, "out.real", real(None, None), C::Output, V::Continuous, None, None),
    var(P_COUNT, "p.count", Kind::Integer { min: Some(1), max: Some(10) }, C::Parameter, V::Fixed, Some(Initial::Exact), Some(Start::Integer(3))),
    var(P_MODE, "p.mode", Kind::Enumeration { type_name: "Mode" }, C::Parameter, V::Fixed, Some(Initial::Exact), Some(Start::Enumeration(1))),
    var(P_FLAG, "p.flag", Kind::Boolean, C::Parameter, V::Tunable, Some(Initial::Exact), Some(Start::Boolean(false))),
    var(P_LABEL, "p.label", Kind::String, C::Parameter, V::Fixed, Some(Initial::Exact), Some(Start::String("probe"))),
    var(CALC_DOUBLE, "calc.double", real(None, None), C::CalculatedParameter, V::Fixed, None, None),
    var(IN_DISCARD, "in.discard", Kind::Boolean, C::Input, V::Discrete, None, Some(Start::Boolean(false))),
    var(IN_ERROR, "in.error", Kind::Boolean, C::Input, V::Discrete, None, Some(Start::Boolean(false))),
    var(IN_PANIC, "in.panic", Kind::Boolean, C::Input, V::Discrete, None, Some(Start::Boolean(false))),
    var(LOCAL_X, "local.x", real(None, None), C::Local, V::Continuous, None, None),
    var(C_PI, "c.pi", real(None, None), C::Local, V::Constant, Some(Initial::Exact), Some(Start::Real(std::f64::consts::PI))),
];

static INFO: ModelInfo = ModelInfo {
    model_name: "Probe",
    model_identifier: "Probe",
    description: "test model of the generic FMI layer",
    author: "",
    version: "1",
    copyright: "",
    license: "",
    generation_tool: "",
    units: &[],
    enumerations: &[EnumerationType {
        name: "Mode",
        description: "",
        items: &[
            EnumerationItem {
                name: "a",
                description: "",
            },
            EnumerationItem {
                name: "b",
                description: "",
            },
        ],
    }],
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.1,
        tolerance: None,
    },
    capabilities: CoSimulationCapabilities {
        max_input_derivative_order: 1,
        max_output_derivative_order: 1,
        ..CoSimulationCapabilities::STANDARD
    },
    variables: &VARIABLES,
};

/// `y' = in.real(t)` with the input extrapolated linearly within a step, so
/// `y(t+h) = y + u·h + u̇·h²/2` exactly. Every field is state.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    pub time: f64,
    pub y: f64,
    pub fixed: f64,
    pub tunable: f64,
    pub u: f64,
    pub du: f64,
    pub tolerance: Option<f64>,
    pub count: i32,
    pub mode: i32,
    pub flag: bool,
    pub label: String,
    pub discard: bool,
    pub error: bool,
    pub panic: bool,
    pub initialized: bool,
}

fn unknown(vr: u32) -> ModelError {
    ModelError::new(format!("Probe: vr {vr} not handled"))
}

impl fmi2_export::Table for Probe {
    fn info() -> &'static ModelInfo {
        &INFO
    }
}

impl Fmi2Model for Probe {
    fn new() -> Self {
        Probe {
            time: 0.0,
            y: 0.0,
            fixed: 2.0,
            tunable: 1.0,
            u: 0.0,
            du: 0.0,
            tolerance: None,
            count: 3,
            mode: 1,
            flag: false,
            label: "probe".to_owned(),
            discard: false,
            error: false,
            panic: false,
            initialized: false,
        }
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            P_FIXED => Ok(self.fixed),
            P_TUNABLE => Ok(self.tunable),
            IN_REAL => Ok(self.u),
            OUT_REAL => Ok(self.y),
            CALC_DOUBLE => Ok(2.0 * self.fixed),
            LOCAL_X => Ok(self.y * self.tunable),
            C_PI => Ok(std::f64::consts::PI),
            other => Err(unknown(other)),
        }
    }
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        match vr {
            P_COUNT => Ok(self.count),
            P_MODE => Ok(self.mode),
            other => Err(unknown(other)),
        }
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match vr {
            P_FLAG => Ok(self.flag),
            IN_DISCARD => Ok(self.discard),
            IN_ERROR => Ok(self.error),
            IN_PANIC => Ok(self.panic),
            other => Err(unknown(other)),
        }
    }
    fn get_string(&self, vr: u32) -> Result<&str, ModelError> {
        match vr {
            P_LABEL => Ok(&self.label),
            other => Err(unknown(other)),
        }
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        match vr {
            P_FIXED if value == 0.0 => {
                return Err(ModelError::new(format!("p.fixed = {value} must be > 0")))
            }
            P_FIXED => self.fixed = value,
            P_TUNABLE => self.tunable = value,
            IN_REAL => {
                self.u = value;
                self.du = 0.0;
            }
            other => return Err(unknown(other)),
        }
        Ok(())
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        match vr {
            P_COUNT => self.count = value,
            P_MODE => self.mode = value,
            other => return Err(unknown(other)),
        }
        Ok(())
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        match vr {
            P_FLAG => self.flag = value,
            IN_DISCARD => self.discard = value,
            IN_ERROR => self.error = value,
            IN_PANIC => self.panic = value,
            other => return Err(unknown(other)),
        }
        Ok(())
    }
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError> {
        match vr {
            P_LABEL => self.label = value.to_owned(),
            other => return Err(unknown(other)),
        }
        Ok(())
    }
    fn set_real_input_derivative(
        &mut self,
        vr: u32,
        _order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        match vr {
            IN_REAL => self.du = value,
            other => return Err(unknown(other)),
        }
        Ok(())
    }
    fn get_real_output_derivative(&self, vr: u32, _order: i32) -> Result<f64, ModelError> {
        match vr {
            OUT_REAL => Ok(self.u),
            other => Err(unknown(other)),
        }
    }
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        _stop: Option<f64>,
    ) -> Result<(), ModelError> {
        self.tolerance = tolerance;
        self.time = start_time;
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        let product = f64::from(self.count) * self.fixed;
        if product > MAX_COUNT_TIMES_FIXED {
            return Err(ModelError::new(format!(
                "p.count * p.fixed = {product} must be <= {MAX_COUNT_TIMES_FIXED}"
            )));
        }
        self.initialized = true;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepFailure> {
        assert!(!self.panic, "probe panic requested at t = {t}");
        if self.error {
            return Err(StepFailure::Error(format!(
                "probe error requested at t = {t}"
            )));
        }
        let h_done = if self.discard {
            DISCARD_FRACTION * h
        } else {
            h
        };
        self.y += self.u * h_done + 0.5 * self.du * h_done * h_done;
        self.u += self.du * h_done;
        if self.discard {
            self.time = t + h_done;
            return Err(StepFailure::Discard {
                last_successful_time: self.time,
                reason: "probe discard requested".to_owned(),
            });
        }
        self.time = t + h;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.time
    }
    fn check_validity(&mut self, warnings: &mut Warnings<'_>) {
        if self.y > Y_WARNING_LIMIT {
            warnings.warn(
                Y_LARGE,
                format_args!("out.real = {} > {Y_WARNING_LIMIT}", self.y),
            );
        }
    }
    fn serialize(&self, out: &mut Vec<u8>) {
        let mut e = Encoder::new(out);
        e.f64s(&[self.time, self.y, self.fixed, self.tunable, self.u, self.du]);
        e.opt_f64(self.tolerance);
        e.u32(self.count as u32);
        e.u32(self.mode as u32);
        for b in [
            self.flag,
            self.discard,
            self.error,
            self.panic,
            self.initialized,
        ] {
            e.bool(b);
        }
        e.bytes(self.label.as_bytes());
    }
    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut d = Decoder::new(bytes);
        let reals = d.f64s()?;
        let [time, y, fixed, tunable, u, du] = reals[..] else {
            return Err(ModelError::new(format!(
                "Probe state: {} reals, expected 6",
                reals.len()
            )));
        };
        let tolerance = d.opt_f64()?;
        let count = d.u32()? as i32;
        let mode = d.u32()? as i32;
        let (flag, discard, error, panic, initialized) =
            (d.bool()?, d.bool()?, d.bool()?, d.bool()?, d.bool()?);
        let label = String::from_utf8(d.bytes()?.to_vec())
            .map_err(|_| ModelError::new("Probe state: label not UTF-8"))?;
        d.finish()?;
        Ok(Probe {
            time,
            y,
            fixed,
            tunable,
            u,
            du,
            tolerance,
            count,
            mode,
            flag,
            label,
            discard,
            error,
            panic,
            initialized,
        })
    }
}

/// A call on a session, for tables of cases.
pub type Call = fn(&Session) -> fmi2Status;

/// One instance of `Probe` behind the C entry points.
pub type Session = crate::session::Session<Probe>;

pub use crate::session::cstring;
