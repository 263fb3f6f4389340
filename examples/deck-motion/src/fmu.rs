//! DeckMotion as an FMI 2.0 Co-Simulation slave: the [`Fmi2Model`] of the
//! generic layer around a [`DeckConfig`] and the [`DeckMotion`] it builds.
//!
//! The motion is a pure function of time: `fmi2DoStep` only moves the clock
//! and evaluates the sums at the new time (no integrator, no allocation). The
//! motion is rebuilt whenever a parameter changes, so outputs can be read in
//! initialization mode; parameter consistency is checked at
//! `fmi2ExitInitializationMode` with a message naming the parameter.

use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::variable::{ModelInfo, ValueReference};
use fmi2_export::{Fmi2Model, ModelError, StepFailure};

use crate::config::{DeckConfig, SeaKind};
use crate::motion::{DeckMotion, Kinematics, SpotMotion};
use crate::spectrum::SpectrumKind;
use crate::spreading::Spreading;
use crate::variables::{spectrum_item, spreading_item, vr, MODEL_INFO};

/// One DeckMotion instance.
#[derive(Clone, Debug)]
pub struct DeckMotionFmu {
    config: DeckConfig,
    time: f64,
    /// The motion of `config`, or why it has none.
    motion: Result<DeckMotion, String>,
    /// The motion at `time + config.time_offset`.
    now: SpotMotion,
}

fn unknown(vr: ValueReference, kind: &str) -> ModelError {
    ModelError::new(format!(
        "DeckMotion has no {kind} variable with value reference {vr}"
    ))
}

/// The Real parameter behind `vr`.
fn real_parameter(config: &mut DeckConfig, vr: ValueReference) -> Option<&mut f64> {
    Some(match vr {
        vr::SIGNIFICANT_WAVE_HEIGHT => &mut config.significant_wave_height,
        vr::PEAK_PERIOD => &mut config.peak_period,
        vr::TIME_OFFSET => &mut config.time_offset,
        vr::HEADING => &mut config.heading,
        vr::SPEED => &mut config.speed,
        vr::SHIP_LENGTH => &mut config.ship.length,
        vr::SHIP_BEAM => &mut config.ship.beam,
        vr::SHIP_DRAFT => &mut config.ship.draft,
        vr::SHIP_METACENTRIC_HEIGHT => &mut config.ship.metacentric_height,
        vr::SHIP_BLOCK_COEFFICIENT => &mut config.ship.block_coefficient,
        vr::SHIP_ROLL_DAMPING_RATIO => &mut config.ship.roll_damping_ratio,
        vr::SHIP_EFFECTIVE_SLOPE_COEFFICIENT => &mut config.ship.effective_slope_coefficient,
        vr::SPOT_X => &mut config.spot.x,
        vr::SPOT_Y => &mut config.spot.y,
        vr::SPOT_Z => &mut config.spot.z,
        _ => return None,
    })
}

/// The Real output `vr` of `m` and its first time derivative.
fn output(m: &SpotMotion, vr: ValueReference) -> Option<(f64, f64)> {
    let position = |k: &Kinematics| (k.value, k.rate);
    let rate = |k: &Kinematics| (k.rate, k.acceleration);
    let acceleration = |k: &Kinematics| (k.acceleration, k.jerk);
    Some(match vr {
        vr::ROLL => position(&m.roll),
        vr::ROLL_RATE => rate(&m.roll),
        vr::ROLL_ACCELERATION => acceleration(&m.roll),
        vr::PITCH => position(&m.pitch),
        vr::PITCH_RATE => rate(&m.pitch),
        vr::PITCH_ACCELERATION => acceleration(&m.pitch),
        vr::HEAVE => position(&m.heave),
        vr::HEAVE_RATE => rate(&m.heave),
        vr::HEAVE_ACCELERATION => acceleration(&m.heave),
        vr::SWAY => position(&m.sway),
        vr::SWAY_RATE => rate(&m.sway),
        vr::SWAY_ACCELERATION => acceleration(&m.sway),
        vr::WAVE_ELEVATION => position(&m.elevation),
        _ => return None,
    })
}

fn sea_item(sea: SeaKind) -> i32 {
    match sea {
        SeaKind::Irregular(SpectrumKind::Bretschneider) => spectrum_item::BRETSCHNEIDER,
        SeaKind::Irregular(SpectrumKind::Jonswap) => spectrum_item::JONSWAP,
        SeaKind::Regular => spectrum_item::REGULAR,
    }
}

fn sea_from_item(item: i32) -> Result<SeaKind, ModelError> {
    match item {
        spectrum_item::BRETSCHNEIDER => Ok(SeaKind::Irregular(SpectrumKind::Bretschneider)),
        spectrum_item::JONSWAP => Ok(SeaKind::Irregular(SpectrumKind::Jonswap)),
        spectrum_item::REGULAR => Ok(SeaKind::Regular),
        other => Err(ModelError::new(format!(
            "spectrum = {other} is unknown: 1 bretschneider, 2 jonswap, 3 regular"
        ))),
    }
}

fn spreading_item(spreading: Spreading) -> i32 {
    match spreading {
        Spreading::LongCrested => spreading_item::LONG_CRESTED,
        Spreading::CosineSquared => spreading_item::COSINE_SQUARED,
    }
}

fn spreading_from_item(item: i32) -> Result<Spreading, ModelError> {
    match item {
        spreading_item::LONG_CRESTED => Ok(Spreading::LongCrested),
        spreading_item::COSINE_SQUARED => Ok(Spreading::CosineSquared),
        other => Err(ModelError::new(format!(
            "spreading = {other} is unknown: 1 longCrested, 2 cosineSquared"
        ))),
    }
}

/// The user's Integer seed as the generator's u64, one to one.
fn seed_to_u64(seed: i32) -> u64 {
    i64::from(seed) as u64
}

fn seed_from_u64(seed: u64) -> i32 {
    seed as i64 as i32
}

impl DeckMotionFmu {
    fn with_config(config: DeckConfig, time: f64) -> Self {
        let mut fmu = DeckMotionFmu {
            config,
            time,
            motion: Err(String::new()),
            now: SpotMotion::default(),
        };
        fmu.rebuild();
        fmu
    }

    /// Builds the motion of the current parameters and evaluates it now.
    fn rebuild(&mut self) {
        self.motion = self.config.build().map_err(|e| e.0);
        self.evaluate();
    }

    fn evaluate(&mut self) {
        if let Ok(motion) = &self.motion {
            self.now = motion.at(self.time + self.config.time_offset);
        }
    }

    /// The current motion, or the parameter error that prevents it.
    fn current(&self) -> Result<&SpotMotion, ModelError> {
        match &self.motion {
            Ok(_) => Ok(&self.now),
            Err(why) => Err(ModelError::new(format!("DeckMotion has no motion: {why}"))),
        }
    }
}

impl Fmi2Model for DeckMotionFmu {
    fn info() -> &'static ModelInfo {
        &MODEL_INFO
    }

    fn new() -> Self {
        Self::with_config(
            DeckConfig::default(),
            MODEL_INFO.default_experiment.start_time,
        )
    }

    fn get_real(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let mut config = self.config;
        if let Some(value) = real_parameter(&mut config, vr) {
            return Ok(*value);
        }
        match vr {
            vr::ROLL_NATURAL_PERIOD => Ok(self.config.ship.roll_natural_period()),
            vr::SEA_SIGNIFICANT_WAVE_HEIGHT | vr::SEA_PEAK_PERIOD => {
                let (hs, tp) = self
                    .config
                    .sea_parameters()
                    .map_err(|e| ModelError::new(e.0))?;
                Ok(if vr == vr::SEA_PEAK_PERIOD { tp } else { hs })
            }
            _ => {
                let now = self.current()?;
                output(now, vr)
                    .map(|(value, _)| value)
                    .ok_or_else(|| unknown(vr, "Real"))
            }
        }
    }

    fn get_integer(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match vr {
            vr::SEED => Ok(seed_from_u64(self.config.seed)),
            vr::SEA_STATE => Ok(self.config.sea_state),
            vr::WAVE_COMPONENTS => Ok(self.config.components),
            vr::SPECTRUM => Ok(sea_item(self.config.sea)),
            vr::SPREADING => Ok(spreading_item(self.config.spreading)),
            other => Err(unknown(other, "Integer or Enumeration")),
        }
    }

    fn get_boolean(&self, vr: ValueReference) -> Result<bool, ModelError> {
        Err(unknown(vr, "Boolean"))
    }

    fn get_string(&self, vr: ValueReference) -> Result<&str, ModelError> {
        Err(unknown(vr, "String"))
    }

    fn set_real(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        *real_parameter(&mut self.config, vr).ok_or_else(|| unknown(vr, "settable Real"))? = value;
        self.rebuild();
        Ok(())
    }

    fn set_integer(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        match vr {
            vr::SEED => self.config.seed = seed_to_u64(value),
            vr::SEA_STATE => self.config.sea_state = value,
            vr::WAVE_COMPONENTS => self.config.components = value,
            vr::SPECTRUM => self.config.sea = sea_from_item(value)?,
            vr::SPREADING => self.config.spreading = spreading_from_item(value)?,
            other => return Err(unknown(other, "settable Integer or Enumeration")),
        }
        self.rebuild();
        Ok(())
    }

    fn set_boolean(&mut self, vr: ValueReference, _: bool) -> Result<(), ModelError> {
        Err(unknown(vr, "Boolean"))
    }

    fn set_string(&mut self, vr: ValueReference, _: &str) -> Result<(), ModelError> {
        Err(unknown(vr, "String"))
    }

    fn set_real_input_derivative(
        &mut self,
        vr: ValueReference,
        _order: i32,
        _value: f64,
    ) -> Result<(), ModelError> {
        Err(ModelError::new(format!(
            "fmi2SetRealInputDerivatives: DeckMotion has no inputs (vr {vr})"
        )))
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let now = self.current()?;
        match (output(now, vr), order) {
            (Some((_, derivative)), 1) => Ok(derivative),
            (Some(_), _) => Err(ModelError::new(format!(
                "fmi2GetRealOutputDerivatives: DeckMotion gives order 1 only (asked for order {order} of vr {vr})"
            ))),
            (None, _) => Err(unknown(vr, "Real output")),
        }
    }

    fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start_time: f64,
        _stop_time: Option<f64>,
    ) -> Result<(), ModelError> {
        self.time = start_time;
        self.evaluate();
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Result<(), ModelError> {
        self.config.validate().map_err(|e| ModelError::new(e.0))?;
        self.current().map(|_| ())
    }

    fn do_step(&mut self, current_communication_point: f64, step: f64) -> Result<(), StepFailure> {
        if let Err(why) = &self.motion {
            return Err(StepFailure::Error(format!(
                "fmi2DoStep: DeckMotion has no motion: {why}"
            )));
        }
        self.time = current_communication_point + step;
        self.evaluate();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let c = &self.config;
        let mut e = Encoder::new(out);
        e.f64(self.time);
        e.u64(c.seed);
        for integer in [
            c.sea_state,
            c.components,
            sea_item(c.sea),
            spreading_item(c.spreading),
        ] {
            e.u32(integer as u32);
        }
        let mut reals = *c;
        for vr in REAL_PARAMETERS {
            e.f64(*real_parameter(&mut reals, vr).expect("REAL_PARAMETERS are Real parameters"));
        }
    }

    fn deserialize(bytes: &[u8]) -> Result<Self, ModelError> {
        let mut d = Decoder::new(bytes);
        let time = d.f64()?;
        let mut config = DeckConfig {
            seed: d.u64()?,
            sea_state: d.u32()? as i32,
            components: d.u32()? as i32,
            sea: sea_from_item(d.u32()? as i32)?,
            spreading: spreading_from_item(d.u32()? as i32)?,
            ..DeckConfig::default()
        };
        for vr in REAL_PARAMETERS {
            *real_parameter(&mut config, vr).expect("REAL_PARAMETERS are Real parameters") =
                d.f64()?;
        }
        d.finish()?;
        Ok(Self::with_config(config, time))
    }
}

/// The Real parameters in FMU-state order.
const REAL_PARAMETERS: [ValueReference; 15] = [
    vr::SIGNIFICANT_WAVE_HEIGHT,
    vr::PEAK_PERIOD,
    vr::TIME_OFFSET,
    vr::HEADING,
    vr::SPEED,
    vr::SHIP_LENGTH,
    vr::SHIP_BEAM,
    vr::SHIP_DRAFT,
    vr::SHIP_METACENTRIC_HEIGHT,
    vr::SHIP_BLOCK_COEFFICIENT,
    vr::SHIP_ROLL_DAMPING_RATIO,
    vr::SHIP_EFFECTIVE_SLOPE_COEFFICIENT,
    vr::SPOT_X,
    vr::SPOT_Y,
    vr::SPOT_Z,
];
