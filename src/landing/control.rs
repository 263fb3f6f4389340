//! The levelling loop of the landing model (LANDING.md §4): the
//! reference-velocity PD of `MODEL.md` §6 ([`crate::model::controller::control`])
//! on the inertial roll `θ`, its reference sources, and weight-on-wheels
//! engagement with a ramp.
//!
//! ```text
//! u = r(t) · sat(J θ̈_r - K_D (θ̇ - θ̇_r) - K_P e, ±u_max)
//! r(t) = 0                                   before t_engage (or disabled)
//!      = min(1, (t - t_engage)/rampTime)     after (1 when rampTime = 0)
//! J = J_f + Σ_i (I0_i + m_foot |p_i + l e_i|²)
//! ```
//!
//! `J` is the roll inertia about `C` of the fuselage, the straight legs
//! (stubs and segments together are the uniform rod of `model::leg`'s
//! `I0_i`: the parallel-axis sum of the segments' `μ L_j³/12` is exact) and
//! the feet. The belt turns `u` into the tip moments `M_R = M_L = -u/2`.
//! The engage time is a discrete state, set between integrator steps by
//! the simulation (`controller.engage = 1`: the first accepted step that
//! ends with a foot in contact).

use super::inputs::LandingInputs;
use super::params::{ActivationParams, LandingReference, ReferenceParams};
use crate::model::controller::{control, ControlAction, Desired};
use crate::model::leg::LegTerms;
use crate::model::params::ControllerParams;

/// What the loop commands at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Levelling {
    pub desired: Desired,
    /// `u` \[N·m\] after saturation and ramp.
    pub torque: f64,
    /// `e = θ - θ_d` \[rad\].
    pub error: f64,
}

/// The levelling loop's constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Controller {
    pub gains: ControllerParams,
    pub activation: ActivationParams,
    pub reference: ReferenceParams,
    /// `J` \[kg·m²\].
    pub gear_inertia: f64,
}

/// `J = J_f + Σ_i (I0_i + m_foot |p_i + l e_i|²)`.
pub fn gear_inertia(
    fuselage_inertia: f64,
    legs: &[LegTerms; 2],
    foot_mass: f64,
    length: f64,
) -> f64 {
    fuselage_inertia
        + legs
            .iter()
            .map(|leg| leg.inertia + foot_mass * (leg.root + length * leg.axis).norm_squared())
            .sum::<f64>()
}

impl Controller {
    /// `θ_d(t)` and its derivatives from `reference.source`.
    pub fn desired(&self, inputs: &LandingInputs, t: f64) -> Desired {
        match self.reference.source {
            LandingReference::Level => Desired::default(),
            LandingReference::Sinusoid => {
                Desired::sinusoid(self.reference.amplitude, self.reference.frequency, t)
            }
            LandingReference::Deck => inputs.deck_reference(t),
            LandingReference::Input => inputs.reference(t),
        }
    }

    /// `r(t)`: 0 before engagement or when disabled, then the ramp to 1.
    pub fn ramp(&self, engaged_at: Option<f64>, t: f64) -> f64 {
        match engaged_at {
            Some(t0) if self.activation.enabled && t >= t0 => {
                if self.activation.ramp_time > 0.0 {
                    ((t - t0) / self.activation.ramp_time).min(1.0)
                } else {
                    1.0
                }
            }
            _ => 0.0,
        }
    }

    /// Whether the command can change with `t` itself from `t` on, for
    /// inputs that are held: a sinusoid reference of non-zero amplitude,
    /// or a ramp not yet complete (or not yet started) after `t`.
    pub fn varies_in_time(&self, engaged_at: Option<f64>, t: f64) -> bool {
        let sinusoid = self.reference.source == LandingReference::Sinusoid
            && self.reference.amplitude != 0.0
            && self.reference.frequency != 0.0;
        let ramping = engaged_at.is_some_and(|t0| {
            self.activation.enabled
                && self.activation.ramp_time > 0.0
                && t < t0 + self.activation.ramp_time
        });
        sinusoid || ramping
    }

    /// The command at time `t` for the roll `θ` and rate `θ̇`.
    pub fn command(
        &self,
        inputs: &LandingInputs,
        engaged_at: Option<f64>,
        t: f64,
        roll: f64,
        roll_rate: f64,
    ) -> Levelling {
        let desired = self.desired(inputs, t);
        let ControlAction { torque, error } =
            control(&self.gains, self.gear_inertia, &desired, roll, roll_rate);
        Levelling {
            desired,
            torque: self.ramp(engaged_at, t) * torque,
            error,
        }
    }
}
