//! The FMU's continuous inputs and their first-order extrapolation inside a
//! communication step.
//!
//! FMI 2.0 §4.2.1 (`fmi2SetRealInputDerivatives`): an importer may give the
//! time derivative `u̇` of an input at the communication point `t_c`; the
//! slave then uses `u(t) = u(t_c) + u̇ (t - t_c)` until the next point. With no
//! derivative given the input is held constant.

use serde::{Deserialize, Serialize};

/// One input as a line in time: `value + slope · (t - origin)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    pub value: f64,
    pub slope: f64,
    pub origin: f64,
}

impl Ramp {
    /// The input at time `t`.
    pub fn at(&self, t: f64) -> f64 {
        self.value + self.slope * (t - self.origin)
    }

    /// A new value at time `t`; the slope is reset (FMI 2.0: a set value
    /// without a new derivative means a constant input).
    pub fn set(&mut self, value: f64, t: f64) {
        *self = Ramp {
            value,
            slope: 0.0,
            origin: t,
        };
    }

    /// A new slope for the current value.
    pub fn set_slope(&mut self, slope: f64) {
        self.slope = slope;
    }

    /// Whether `self` and `other` are the same function of time: a
    /// constant's origin does not matter (an importer that sets an
    /// unchanged value again changes nothing).
    pub fn same_signal(&self, other: &Ramp) -> bool {
        self.value == other.value
            && self.slope == other.slope
            && (self.slope == 0.0 || self.origin == other.origin)
    }

    /// From time `t` on, the line through the value at `t` with `slope`
    /// (an input's derivative given at a communication point).
    pub fn continue_with_slope(&mut self, t: f64, slope: f64) {
        *self = Ramp {
            value: self.at(t),
            slope,
            origin: t,
        };
    }
}

/// The inputs of docs/MODEL.md §6 and docs/FMU.md §4.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// `deck.roll` \[rad\]: desired roll when `reference.source = deck`.
    pub deck_roll: Ramp,
    /// `deck.rollRate` \[rad/s\].
    pub deck_roll_rate: Ramp,
    /// `deck.rollAcceleration` \[rad/s²\].
    pub deck_roll_acceleration: Ramp,
    /// `disturbance.torque` \[N·m\]: external torque on the fuselage.
    pub disturbance_torque: Ramp,
}
