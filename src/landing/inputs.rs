//! The landing model's continuous inputs (LANDING.md §2, §4), each a
//! [`Ramp`]: extrapolated to first order inside a communication step from
//! the derivative an importer gives (FMI 2.0 `fmi2SetRealInputDerivatives`),
//! held constant without one.

use super::contact::Deck;
use crate::model::controller::Desired;
use crate::model::Ramp;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Every input of `FlexGearLanding`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LandingInputs {
    /// `deck.x` \[m\] (`DeckMotion`'s sway).
    pub deck_x: Ramp,
    /// `deck.y` \[m\] (minus `DeckMotion`'s heave).
    pub deck_y: Ramp,
    /// `deck.roll` \[rad\] (minus `DeckMotion`'s roll).
    pub deck_roll: Ramp,
    /// `deck.xRate` \[m/s\].
    pub deck_x_rate: Ramp,
    /// `deck.yRate` \[m/s\].
    pub deck_y_rate: Ramp,
    /// `deck.rollRate` \[rad/s\].
    pub deck_roll_rate: Ramp,
    /// `deck.rollAcceleration` \[rad/s²\]: only the reference uses it.
    pub deck_roll_acceleration: Ramp,
    /// `vehicle.thrust` \[N\]: added to `vehicle.thrustRatio · W`.
    pub thrust: Ramp,
    /// `vehicle.lateralForce` \[N\]: inertial x force at `C`.
    pub lateral_force: Ramp,
    /// `vehicle.torque` \[N·m\]: roll torque on the fuselage.
    pub torque: Ramp,
    /// `reference.roll` \[rad\] (`reference.source = 3`).
    pub reference_roll: Ramp,
    /// `reference.rollRate` \[rad/s\].
    pub reference_roll_rate: Ramp,
    /// `reference.rollAcceleration` \[rad/s²\].
    pub reference_roll_acceleration: Ramp,
}

impl LandingInputs {
    /// Every input, in declaration order.
    fn ramps(&self) -> [&Ramp; 13] {
        [
            &self.deck_x,
            &self.deck_y,
            &self.deck_roll,
            &self.deck_x_rate,
            &self.deck_y_rate,
            &self.deck_roll_rate,
            &self.deck_roll_acceleration,
            &self.thrust,
            &self.lateral_force,
            &self.torque,
            &self.reference_roll,
            &self.reference_roll_rate,
            &self.reference_roll_acceleration,
        ]
    }

    /// Whether every input is the same function of time in both
    /// ([`Ramp::same_signal`]).
    pub fn same_signals(&self, other: &LandingInputs) -> bool {
        self.ramps()
            .iter()
            .zip(other.ramps())
            .all(|(a, b)| a.same_signal(b))
    }

    /// The deck line at time `t`.
    pub fn deck(&self, t: f64) -> Deck {
        Deck::new(
            Vector2::new(self.deck_x.at(t), self.deck_y.at(t)),
            Vector2::new(self.deck_x_rate.at(t), self.deck_y_rate.at(t)),
            self.deck_roll.at(t),
            self.deck_roll_rate.at(t),
        )
    }

    /// `deck.roll`, `deck.rollRate`, `deck.rollAcceleration` at `t`.
    pub fn deck_reference(&self, t: f64) -> Desired {
        Desired {
            roll: self.deck_roll.at(t),
            rate: self.deck_roll_rate.at(t),
            acceleration: self.deck_roll_acceleration.at(t),
        }
    }

    /// `reference.roll`, `.rollRate`, `.rollAcceleration` at `t`.
    pub fn reference(&self, t: f64) -> Desired {
        Desired {
            roll: self.reference_roll.at(t),
            rate: self.reference_roll_rate.at(t),
            acceleration: self.reference_roll_acceleration.at(t),
        }
    }
}
