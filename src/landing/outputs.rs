//! The outputs of LANDING.md §6 at one instant, each field named by its FMI
//! variable.
//!
//! ```text
//! legR.rootMoment    M_root = m_1 - (m_2 - m_1) s_1/(s_2 - s_1)   (Chain::root_moment)
//! legR.maxStress     max(|M_root|, |m_j|) / (n w t²/6),   m_j = k_j α_j + c_j α̇_j
//! legR.tipDeflection (A(θ)ᵀ (c_R - C) - p_R - l e_R)·(Ĩ e_R)
//! fuselage.rollRelativeToDeck  θ - φ
//! fuselage.deckClearance       (C - D)·n̂ - r
//! stability.margin   s_G = (G_x - D_x)/cos φ against the contact points'
//!                    s_i = (P_i - D)·τ̂: min(s_G - min s_i, max s_i - s_G)
//! gear.force         -Σ_{b ∈ legs} (m_b a_b - F_b,ext)
//! gear.torque        -Σ_{b ∈ legs} [(r_b - C) × (m_b a_b - F_b,ext) + I_b ω̇_b]
//! energy.kinetic     Σ_b ½ m_b |v_b|² + ½ I_b ω_b²
//! energy.potential   Σ_b m_b g y_b + Σ_ij ½ k_j α_ij² + Σ_i ½ k_c δ_i²
//! momentum           Σ_b m_b v_b
//! angularMomentum    Σ_b (r_b × m_b v_b + I_b ω_b)     (about the origin)
//! ```
//!
//! The gear force and torque are Newton-Euler for the legs (segments and
//! feet), whose external loads are gravity and the deck: what is left is
//! what the fuselage (through the roots and the belt) exerts on them, and
//! the reverse is what they exert on it. The belt's moment `M_i` and its
//! reaction `-M_i` are both inside that interaction, so they do not appear.

use super::contact::{Deck, NormalContact};
use super::kinematics::{cross, ROLL, X, Y};
use super::metrics::Sample;
use super::plant::{LandingError, LandingPlant, Layout};
use nalgebra::Vector2;

/// `footR.*` / `footL.*`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootOutputs {
    /// `footR.normalForce` `F_n` \[N\].
    pub normal_force: f64,
    /// `footR.frictionForce` `F_t` \[N\] (along `τ̂`).
    pub friction_force: f64,
    /// `footR.penetration` `δ` \[m\].
    pub penetration: f64,
    /// `footR.slipVelocity` `v_t` \[m/s\].
    pub slip_velocity: f64,
    /// `footR.inContact`.
    pub in_contact: bool,
    /// `footR.position.x` \[m\]: the foot centre.
    pub position_x: f64,
    /// `footR.position.y` \[m\].
    pub position_y: f64,
    /// `(P - D)·τ̂` \[m\]: the contact point in deck-fixed coordinates
    /// (for `landing.maxSlide` and `.maxSpread`).
    pub deck_coordinate: f64,
}

/// `legR.*` / `legL.*`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegOutputs {
    /// `legR.rootMoment` \[N·m\].
    pub root_moment: f64,
    /// `legR.maxStress` \[Pa\].
    pub max_stress: f64,
    /// `legR.stressRatio` \[-\]: `maxStress / (σ_y/S.F.)`.
    pub stress_ratio: f64,
    /// `legR.tipDeflection` \[m\].
    pub tip_deflection: f64,
}

/// The fuselage's coordinates and rates: the outputs read off the state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FuselageMotion {
    /// `fuselage.x` \[m\].
    pub x: f64,
    /// `fuselage.y` \[m\].
    pub y: f64,
    /// `fuselage.roll` `θ` \[rad\].
    pub roll: f64,
    /// `fuselage.xRate` \[m/s\].
    pub x_rate: f64,
    /// `fuselage.yRate` \[m/s\].
    pub y_rate: f64,
    /// `fuselage.rollRate` \[rad/s\].
    pub roll_rate: f64,
}

impl FuselageMotion {
    /// Read off the state `y` of a plant of `layout`.
    pub fn of(y: &[f64], layout: Layout) -> Self {
        let rates = &y[layout.qd()];
        FuselageMotion {
            x: y[X],
            y: y[Y],
            roll: y[ROLL],
            x_rate: rates[X],
            y_rate: rates[Y],
            roll_rate: rates[ROLL],
        }
    }
}

/// Every output at one instant (the landing metrics, held over the run,
/// are in [`crate::landing::metrics::LandingMetrics`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LandingOutputs {
    /// \[s\].
    pub time: f64,
    /// `fuselage.x`, ..., `fuselage.rollRate`.
    pub fuselage: FuselageMotion,
    /// Right, left: `footR.*`, `footL.*`.
    pub feet: [FootOutputs; 2],
    /// Right, left: `legR.*`, `legL.*`.
    pub legs: [LegOutputs; 2],
    /// `fuselage.rollRelativeToDeck` `θ - φ` \[rad\].
    pub roll_relative_to_deck: f64,
    /// `fuselage.deckClearance` \[m\].
    pub deck_clearance: f64,
    /// `stability.margin` \[m\].
    pub stability_margin: f64,
    /// `gear.force.x` \[N\].
    pub gear_force_x: f64,
    /// `gear.force.y` \[N\].
    pub gear_force_y: f64,
    /// `gear.torque` \[N·m\] (about `C`).
    pub gear_torque: f64,
    /// `actuator.tipMoment` `M_R` \[N·m\].
    pub actuator_tip_moment: f64,
    /// `control.torque` `u` \[N·m\].
    pub control_torque: f64,
    /// `control.error` `θ - θ_d` \[rad\].
    pub control_error: f64,
    /// `θ_d` \[rad\].
    pub reference_roll: f64,
    /// `energy.kinetic` \[J\].
    pub energy_kinetic: f64,
    /// `energy.potential` \[J\].
    pub energy_potential: f64,
    /// `energy.total` \[J\].
    pub energy_total: f64,
    /// `energy.dissipated` \[J\] (integrated with the state).
    pub energy_dissipated: f64,
    /// `power.input` \[W\].
    pub power_input: f64,
    /// `energy.input` \[J\] (integrated with the state).
    pub energy_input: f64,
    /// The rate of `energy.dissipated` \[W\].
    pub power_dissipated: f64,
    /// `momentum.x` \[kg·m/s\].
    pub momentum_x: f64,
    /// `momentum.y` \[kg·m/s\].
    pub momentum_y: f64,
    /// `angularMomentum` \[kg·m²/s\] (about the origin).
    pub angular_momentum: f64,
}

impl LandingPlant {
    /// `legR.*`/`legL.*` of leg `leg` at state `y` (after
    /// [`LandingPlant::evaluate`] or `update_kinematics` at `y`).
    pub fn leg_outputs(&self, leg: usize, y: &[f64]) -> LegOutputs {
        let kinematics = self.kinematics();
        let (root_moment, max_stress) = self.leg_stress(leg, y);
        let terms = &self.legs[leg];
        let tip = kinematics.attitude().inverse() * kinematics.foot(leg).centre.position;
        LegOutputs {
            root_moment,
            max_stress,
            stress_ratio: max_stress / self.section.allowable_stress,
            tip_deflection: (tip - terms.root - self.section.length * terms.axis)
                .dot(&terms.normal),
        }
    }

    /// The root moment \[N·m\] and the largest bending stress \[Pa\] of leg
    /// `leg` at `y`: from the joints' moments alone.
    fn leg_stress(&self, leg: usize, y: &[f64]) -> (f64, f64) {
        let joints = self.chain.joints();
        let first = self.kinematics().coordinate(leg, 0);
        let angles = &y[first..first + joints];
        let rates = &y[self.layout.coordinates + first..][..joints];
        let moments = (self.chain.stiffness.iter().zip(&self.chain.damping))
            .zip(angles.iter().zip(rates))
            .map(|((k, c), (angle, rate))| k * angle + c * rate);
        let (mut leading, mut largest) = ([0.0, 0.0], 0.0f64);
        for (j, moment) in moments.enumerate() {
            if let Some(slot) = leading.get_mut(j) {
                *slot = moment;
            }
            largest = largest.max(moment.abs());
        }
        let root_moment = self
            .chain
            .root_moment(leading[0], (joints > 1).then_some(leading[1]));
        (
            root_moment,
            largest.max(root_moment.abs()) / self.section.section_modulus,
        )
    }

    /// What the landing metrics read at `(t, y)`: the feet's motion
    /// ([`LandingPlant::feet_at`]) and normal contacts and the joints'
    /// moments, at a fraction of an evaluation's cost (no other body, no
    /// friction, wrenches, `M` or solve; what every communication point
    /// pays). The bodies, `M`, `Q`, the last evaluation and the
    /// linearization are left as they were.
    pub fn sample(&self, t: f64, y: &[f64]) -> Sample {
        let deck = self.inputs.deck(t);
        let centre = Vector2::new(y[X], y[Y]);
        let feet = self.feet_at(y).map(|foot| {
            NormalContact::new(
                &self.params.contact,
                self.params.foot.radius,
                &deck,
                &(centre + foot.position),
                &foot.velocity,
            )
        });
        Sample {
            time: t,
            in_contact: feet.map(|f| f.in_contact()),
            deck_coordinates: feet.map(|f| deck.along(&f.point)),
            normal_forces: feet.map(|f| f.normal_force),
            stress_ratios: [0, 1]
                .map(|leg| self.leg_stress(leg, y).1 / self.section.allowable_stress),
            roll_error: y[ROLL] - self.controller.desired(&self.inputs, t).roll,
            roll_relative_to_deck: y[ROLL] - deck.roll,
            deck_clearance: self.clearance_above(&deck, y),
        }
    }

    /// `fuselage.deckClearance` at state `y` for the deck of the last
    /// evaluation.
    pub fn deck_clearance(&self, y: &[f64]) -> f64 {
        self.clearance_above(&self.evaluation().deck, y)
    }

    /// `fuselage.deckClearance` at state `y` above `deck`.
    fn clearance_above(&self, deck: &Deck, y: &[f64]) -> f64 {
        deck.height(&Vector2::new(y[X], y[Y])) - self.params.fuselage.radius
    }

    /// Every output at `(t, y)`.
    pub fn outputs(&mut self, t: f64, y: &[f64]) -> Result<LandingOutputs, LandingError> {
        self.evaluate(t, y)?;
        Ok(self.evaluated_outputs(t, y))
    }

    /// Every output at the point `(t, y)` of the last [`LandingPlant::evaluate`].
    pub fn evaluated_outputs(&mut self, t: f64, y: &[f64]) -> LandingOutputs {
        let layout = self.layout;
        let e = *self.evaluation();
        let g = self.params.gravity;
        let centre = Vector2::new(y[X], y[Y]);
        let feet = [0, 1].map(|leg| {
            let (contact, normal) = (&e.feet[leg], &e.feet[leg].normal);
            let position = centre + self.kinematics().foot(leg).centre.position;
            FootOutputs {
                normal_force: normal.normal_force,
                friction_force: contact.friction_force,
                penetration: normal.penetration,
                slip_velocity: normal.slip_velocity,
                in_contact: normal.in_contact(),
                position_x: position.x,
                position_y: position.y,
                deck_coordinate: e.deck.along(&normal.point),
            }
        });
        let legs = [0, 1].map(|leg| self.leg_outputs(leg, y));

        let (mut kinetic, mut gravity_potential) = (0.0, 0.0);
        let (mut momentum, mut angular_momentum) = (Vector2::zeros(), 0.0);
        let mut first_moment = Vector2::zeros();
        for body in &self.kinematics().bodies {
            let (m, v) = (body.mass, body.centre.velocity);
            let r = centre + body.centre.position;
            kinetic += 0.5 * m * v.norm_squared() + 0.5 * body.inertia * body.rate * body.rate;
            gravity_potential += m * g * r.y;
            momentum += m * v;
            angular_momentum += m * cross(&r, &v) + body.inertia * body.rate;
            first_moment += m * body.centre.position;
        }
        let springs: f64 = (0..2)
            .flat_map(|leg| (0..self.chain.joints()).map(move |j| (leg, j)))
            .map(|(leg, j)| {
                0.5 * self.chain.stiffness[j] * y[self.kinematics().coordinate(leg, j)].powi(2)
            })
            .sum();
        let contact_potential: f64 = e
            .feet
            .iter()
            .map(|f| 0.5 * self.params.contact.stiffness * f.normal.penetration.powi(2))
            .sum();
        let potential = gravity_potential + springs + contact_potential;

        let mass_centre = centre + first_moment / self.total_mass;
        let along = (mass_centre.x - e.deck.origin.x) / e.deck.roll.cos();
        let (low, high) = {
            let [a, b] = [feet[0].deck_coordinate, feet[1].deck_coordinate];
            (a.min(b), a.max(b))
        };

        self.accelerate_bodies(y);
        let kinematics = self.kinematics();
        let (mut gear_force, mut gear_torque) = (Vector2::zeros(), 0.0);
        for leg in 0..2 {
            for b in kinematics.beyond(leg, 0) {
                let body = &kinematics.bodies[b];
                let mut external = -body.mass * g * Vector2::y();
                if b == kinematics.body(leg, self.chain.joints()) {
                    external += e.feet[leg].force;
                }
                let imbalance = body.mass * body.centre.acceleration - external;
                gear_force -= imbalance;
                gear_torque -= cross(&body.centre.position, &imbalance)
                    + body.inertia * body.angular_acceleration;
            }
        }
        LandingOutputs {
            time: t,
            fuselage: FuselageMotion::of(y, layout),
            feet,
            legs,
            roll_relative_to_deck: y[ROLL] - e.deck.roll,
            deck_clearance: self.deck_clearance(y),
            stability_margin: (along - low).min(high - along),
            gear_force_x: gear_force.x,
            gear_force_y: gear_force.y,
            gear_torque,
            actuator_tip_moment: e.tip_moment,
            control_torque: e.levelling.torque,
            control_error: e.levelling.error,
            reference_roll: e.levelling.desired.roll,
            energy_kinetic: kinetic,
            energy_potential: potential,
            energy_total: kinetic + potential,
            energy_dissipated: y[layout.dissipated()],
            power_input: e.input_power,
            energy_input: y[layout.input()],
            power_dissipated: e.dissipation,
            momentum_x: momentum.x,
            momentum_y: momentum.y,
            angular_momentum,
        }
    }
}
