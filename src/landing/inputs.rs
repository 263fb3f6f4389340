//! The landing model's continuous inputs (LANDING.md §2, §4), each a
//! [`Signal`]: extrapolated inside a communication step with the derivatives
//! an importer gives, up to the third (FMI 2.0 `fmi2SetRealInputDerivatives`),
//! held constant without one.

use super::contact::Deck;
use crate::model::controller::Desired;
use crate::model::Signal;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Every input of `FlexGearLanding`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LandingInputs {
    /// `deck.x` \[m\] (`DeckMotion`'s sway).
    pub deck_x: Signal,
    /// `deck.y` \[m\] (minus `DeckMotion`'s heave).
    pub deck_y: Signal,
    /// `deck.roll` \[rad\] (minus `DeckMotion`'s roll).
    pub deck_roll: Signal,
    /// `deck.xRate` \[m/s\].
    pub deck_x_rate: Signal,
    /// `deck.yRate` \[m/s\].
    pub deck_y_rate: Signal,
    /// `deck.rollRate` \[rad/s\].
    pub deck_roll_rate: Signal,
    /// `deck.rollAcceleration` \[rad/s²\]: only the reference uses it.
    pub deck_roll_acceleration: Signal,
    /// `vehicle.thrust` \[N\]: added to `vehicle.thrustRatio · W`.
    pub thrust: Signal,
    /// `vehicle.lateralForce` \[N\]: inertial x force at `C`.
    pub lateral_force: Signal,
    /// `vehicle.torque` \[N·m\]: roll torque on the fuselage.
    pub torque: Signal,
    /// `reference.roll` \[rad\] (`reference.source = 3`).
    pub reference_roll: Signal,
    /// `reference.rollRate` \[rad/s\].
    pub reference_roll_rate: Signal,
    /// `reference.rollAcceleration` \[rad/s²\].
    pub reference_roll_acceleration: Signal,
}

impl LandingInputs {
    /// Every input, in declaration order.
    fn signals(&self) -> [&Signal; 13] {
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
    /// ([`Signal::same_signal`]).
    pub fn same_signals(&self, other: &LandingInputs) -> bool {
        self.signals()
            .iter()
            .zip(other.signals())
            .all(|(a, b)| a.same_signal(b))
    }

    /// Whether every input is held ([`Signal::is_constant`]).
    pub fn are_constant(&self) -> bool {
        self.signals().iter().all(|s| s.is_constant())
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
