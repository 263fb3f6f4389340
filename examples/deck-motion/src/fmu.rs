//! DeckMotion as an FMI 2.0 Co-Simulation slave: the [`Fmi2Model`] of the
//! generic layer around a [`DeckConfig`] and the [`DeckMotion`] it builds.
//!
//! The motion is a pure function of time: `fmi2DoStep` only moves the clock
//! and evaluates the sums at the new time (no integrator, no allocation). The
//! motion is rebuilt whenever a parameter changes, so outputs can be read in
//! initialization mode; parameter consistency is checked at
//! `fmi2ExitInitializationMode` with a message naming the parameter.

use fmi2_export::fmu_state::{Decoder, Encoder};
use fmi2_export::variable::ValueReference;
use fmi2_export::{Fmi2Model, ModelError, StepFailure};

use crate::config::DeckConfig;
use crate::motion::{DeckMotion, Kinematics, SpotMotion};
use crate::variables::{vr, MODEL_INFO};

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

/// The first time derivative of the Real output `vr` of `m` (the table
/// reads the outputs themselves).
fn output_derivative(m: &SpotMotion, vr: ValueReference) -> Option<f64> {
    let position = |k: &Kinematics| k.rate;
    let rate = |k: &Kinematics| k.acceleration;
    let acceleration = |k: &Kinematics| k.jerk;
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

/// The user's Integer seed as the generator's u64, one to one (never fails).
pub(crate) fn seed_from_item(seed: i32) -> Result<u64, ModelError> {
    Ok(i64::from(seed) as u64)
}

/// The generator's u64 seed as the user's Integer.
pub(crate) fn seed_item(seed: u64) -> i32 {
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

/// The table's accessors (see [`fmi2_export::table`]) and the calculated
/// parameters.
impl DeckMotionFmu {
    pub fn parameters(&self) -> &DeckConfig {
        &self.config
    }

    /// Applies a change and rebuilds the motion; consistency is checked at
    /// `fmi2ExitInitializationMode`, so parameters can be set in any order.
    pub fn change_parameters(
        &mut self,
        change: impl FnOnce(&mut DeckConfig),
    ) -> Result<(), ModelError> {
        change(&mut self.config);
        self.rebuild();
        Ok(())
    }

    /// The motion now: what the outputs are read from.
    pub fn outputs(&self) -> Result<&SpotMotion, ModelError> {
        self.current()
    }

    /// `rollNaturalPeriod`.
    pub fn roll_natural_period(&self) -> Result<f64, ModelError> {
        Ok(self.config.ship.roll_natural_period())
    }

    /// `sea.significantWaveHeight`.
    pub fn significant_wave_height_in_use(&self) -> Result<f64, ModelError> {
        let (hs, _) = self
            .config
            .sea_parameters()
            .map_err(|e| ModelError::new(e.0))?;
        Ok(hs)
    }

    /// `sea.peakPeriod`.
    pub fn peak_period_in_use(&self) -> Result<f64, ModelError> {
        let (_, tp) = self
            .config
            .sea_parameters()
            .map_err(|e| ModelError::new(e.0))?;
        Ok(tp)
    }
}

impl Fmi2Model for DeckMotionFmu {
    fn new() -> Self {
        Self::with_config(
            DeckConfig::default(),
            MODEL_INFO.default_experiment.start_time,
        )
    }

    fn get_real_output_derivative(
        &self,
        vr: ValueReference,
        order: i32,
    ) -> Result<f64, ModelError> {
        let now = self.current()?;
        match (output_derivative(now, vr), order) {
            (Some(derivative), 1) => Ok(derivative),
            (Some(_), _) => Err(ModelError::new(format!(
                "fmi2GetRealOutputDerivatives: DeckMotion gives order 1 only (asked for order {order} of vr {vr})"
            ))),
            (None, _) => Err(ModelError::new(format!(
                "DeckMotion has no Real output with value reference {vr}"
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
        self.evaluate();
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

    fn serialize_state(&self, e: &mut Encoder<'_>) {
        e.f64(self.time);
    }

    fn deserialize_state(&mut self, d: &mut Decoder<'_>) -> Result<(), ModelError> {
        self.time = d.f64()?;
        self.evaluate();
        Ok(())
    }
}
