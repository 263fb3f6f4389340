//! The start of a landing (LANDING.md §5).
//!
//! At the start time `t₀` the deck pose `D`, `φ` is read from the inputs.
//! Legs straight and at rest, bristles relaxed (`z = 0`), energy integrals
//! zero, roll `θ₀ = init.roll`, and the fuselage at
//!
//! ```text
//! C = D + init.offset τ̂ + h n̂,   h = init.clearance + r_foot - min_i (A(θ₀)(p_i + l e_i))·n̂
//! ```
//!
//! so that the lower foot's gap `(c_i - D)·n̂ - r_foot` is `init.clearance`
//! (`τ̂·n̂ = 0`, so the offset does not change it). Velocity
//! `(init.lateralVelocity, -init.sinkRate)` (inertial) and roll rate
//! `init.rollRate`; with `model.holdFuselage` the fuselage starts, and
//! stays, at rest.

use super::kinematics::{ROLL, X, Y};
use super::plant::LandingPlant;
use nalgebra::Rotation2;

impl LandingPlant {
    /// The state `y(t₀)` for the inputs in force.
    pub fn initial_state(&self, start_time: f64) -> Vec<f64> {
        let p = &self.params;
        let init = &p.init;
        let deck = self.inputs.deck(start_time);
        let attitude = Rotation2::new(init.roll);
        let lowest = self
            .legs
            .iter()
            .map(|leg| (attitude * (leg.root + self.section.length * leg.axis)).dot(&deck.normal()))
            .fold(f64::INFINITY, f64::min);
        let height = init.clearance + p.foot.radius - lowest;
        let centre = deck.origin + init.offset * deck.tangent() + height * deck.normal();
        let layout = self.layout;
        let mut y = vec![0.0; layout.dimension()];
        y[X] = centre.x;
        y[Y] = centre.y;
        y[ROLL] = init.roll;
        if !p.hold_fuselage {
            let rates = &mut y[layout.qd()];
            rates[X] = init.lateral_velocity;
            rates[Y] = -init.sink_rate;
            rates[ROLL] = init.roll_rate;
        }
        y
    }
}
