//! The desired roll trajectory and the reference-velocity PD roll controller
//! (paper §4.4, docs/MODEL.md §6).
//!
//! ```text
//! e   = θ - θ_d,          ė   = θ̇ - θ̇_d
//! θ̇_r = θ̇_d - λ e,        θ̈_r = θ̈_d - λ ė
//! u   = sat(J θ̈_r - K_D (θ̇ - θ̇_r) - K_P e, ±u_max)
//! J   = J_f + Σ_i I0_i
//! ```
//!
//! The law is evaluated continuously, at every right-hand-side evaluation.
//! It is the reference-velocity ("sliding") form of J.-J. E. Slotine and
//! W. Li, *Applied Nonlinear Control*, Prentice Hall 1991, §9.1, with the
//! rigid gear inertia `J` as the model inertia.

use super::inputs::Inputs;
use super::params::{ControllerParams, ReferenceParams, ReferenceSource};
use std::f64::consts::TAU;

/// Desired roll, rate and acceleration at one instant \[rad, rad/s, rad/s²\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Desired {
    pub roll: f64,
    pub rate: f64,
    pub acceleration: f64,
}

impl Desired {
    /// `θ_d = a sin(2π f t)` with its exact derivatives.
    pub fn sinusoid(amplitude: f64, frequency: f64, t: f64) -> Self {
        let omega = TAU * frequency;
        let (sin, cos) = (omega * t).sin_cos();
        Desired {
            roll: amplitude * sin,
            rate: amplitude * omega * cos,
            acceleration: -amplitude * omega * omega * sin,
        }
    }

    /// `θ_d(t)` and its derivatives from the configured source.
    pub fn at(reference: &ReferenceParams, inputs: &Inputs, t: f64) -> Self {
        match reference.source {
            ReferenceSource::Sinusoid => {
                Desired::sinusoid(reference.amplitude, reference.frequency, t)
            }
            ReferenceSource::Deck => Desired {
                roll: inputs.deck_roll.at(t),
                rate: inputs.deck_roll_rate.at(t),
                acceleration: inputs.deck_roll_acceleration.at(t),
            },
        }
    }
}

/// What the controller computed at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlAction {
    /// `u` \[N·m\]: saturated control torque.
    pub torque: f64,
    /// `e = θ - θ_d` \[rad\].
    pub error: f64,
}

/// The control law with the gear inertia `J` it was designed with.
pub fn control(
    gains: &ControllerParams,
    gear_inertia: f64,
    desired: &Desired,
    roll: f64,
    roll_rate: f64,
) -> ControlAction {
    let error = roll - desired.roll;
    let error_rate = roll_rate - desired.rate;
    let reference_rate = desired.rate - gains.lambda * error;
    let reference_acceleration = desired.acceleration - gains.lambda * error_rate;
    let unsaturated = gear_inertia * reference_acceleration
        - gains.kd * (roll_rate - reference_rate)
        - gains.kp * error;
    ControlAction {
        torque: unsaturated.clamp(-gains.torque_limit, gains.torque_limit),
        error,
    }
}
