//! The deck line and the contact of one foot with it: penalty normal force
//! and LuGre friction (LANDING.md §2-§3).
//!
//! Deck through `D` with roll `φ`: `τ̂ = (cos φ, sin φ)`, `n̂ = (-sin φ, cos φ)`,
//! velocity of a deck point `v_D(P) = Ḋ + φ̇ Ĩ (P - D)`. For a foot centred at
//! `c` with velocity `ċ` and bristle state `z`:
//!
//! ```text
//! g   = (c - D)·n̂ - r_foot,     δ = max(0, -g),     P = c - r_foot n̂
//! v   = ċ - v_D(P),             δ̇ = -v·n̂,           v_t = v·τ̂
//! F_n = max(0, k_c δ + d_c min(1, δ/δ_t) δ̇)   (δ > 0, else 0), along +n̂
//! μ(v) = μ_c + (μ_s - μ_c) exp(-(v/v_s)²)
//! ż   = v_t - σ₀ |v_t| z / μ(v_t)
//! F_t = -(F_n (σ₀ z + σ₁ ż) + σ₂ v_t)          (σ₂ term only while δ > 0), along τ̂
//! ```
//!
//! The damping is blended in over the depth `δ_t` so that `F_n` is
//! continuous at first contact (a Hunt-Crossley-like fix of the
//! Kelvin-Voigt jump; K. H. Hunt and F. R. E. Crossley, J. Appl. Mech. 42
//! (1975) 440-445), and clipped at zero so the deck never pulls. The
//! friction is the LuGre model of C. Canudas de Wit, H. Olsson,
//! K. J. Åström and P. Lischinsky, IEEE Trans. Autom. Control 40 (1995)
//! 419-425, with the bristle force scaled by the normal force: a sticking
//! foot holds up to `μ_s F_n` without drift (`|z| ≤ μ_s/σ₀`), a sliding one
//! feels `μ_c F_n`. `μ_s = μ_c = 0` switches it off (`ż = 0`, `F_t = 0`).
//!
//! Power bookkeeping (LANDING.md §6): the force `F = F_n n̂ + F_t τ̂` does the
//! work `F·ċ = -F_n δ̇ + F_t v_t + F·v_D(P)` on the foot; `½ k_c δ²` is
//! stored, `(F_n - k_c δ) δ̇ - F_t v_t` is dissipated and `F·v_D(P)` is the
//! deck's input.

use super::params::{ContactParams, FrictionParams};
use crate::model::leg::rotate_quarter;
use nalgebra::Vector2;

/// The deck line at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deck {
    /// `D` \[m\]: the landing spot.
    pub origin: Vector2<f64>,
    /// `Ḋ` \[m/s\].
    pub velocity: Vector2<f64>,
    /// `φ` \[rad\].
    pub roll: f64,
    /// `φ̇` \[rad/s\].
    pub roll_rate: f64,
    /// `τ̂ = (cos φ, sin φ)`, kept with `φ` (a contact evaluation reads it
    /// several times).
    tangent: Vector2<f64>,
}

impl Default for Deck {
    /// At the origin, level and still.
    fn default() -> Self {
        Deck::new(Vector2::zeros(), Vector2::zeros(), 0.0, 0.0)
    }
}

impl Deck {
    /// The deck through `origin` with roll `roll`, moving at `velocity`
    /// and rolling at `roll_rate`.
    pub fn new(origin: Vector2<f64>, velocity: Vector2<f64>, roll: f64, roll_rate: f64) -> Self {
        Deck {
            origin,
            velocity,
            roll,
            roll_rate,
            tangent: super::kinematics::unit(roll),
        }
    }

    /// `τ̂ = (cos φ, sin φ)`.
    pub fn tangent(&self) -> Vector2<f64> {
        self.tangent
    }

    /// `n̂ = Ĩ τ̂ = (-sin φ, cos φ)`.
    pub fn normal(&self) -> Vector2<f64> {
        rotate_quarter(self.tangent)
    }

    /// `v_D(P) = Ḋ + φ̇ Ĩ (P - D)`.
    pub fn point_velocity(&self, point: &Vector2<f64>) -> Vector2<f64> {
        self.velocity + self.roll_rate * rotate_quarter(point - self.origin)
    }

    /// `(P - D)·τ̂`: deck-fixed coordinate of `point` along the deck.
    pub fn along(&self, point: &Vector2<f64>) -> f64 {
        (point - self.origin).dot(&self.tangent())
    }

    /// `(P - D)·n̂`: height of `point` above the deck line.
    pub fn height(&self, point: &Vector2<f64>) -> f64 {
        (point - self.origin).dot(&self.normal())
    }
}

/// The normal contact of one foot at one instant: where it touches and
/// how hard, without the friction (what the landing metrics sample).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NormalContact {
    /// `g` \[m\].
    pub gap: f64,
    /// `δ` \[m\].
    pub penetration: f64,
    /// `δ̇` \[m/s\].
    pub penetration_rate: f64,
    /// `P` \[m\] (absolute).
    pub point: Vector2<f64>,
    /// `v_D(P)` \[m/s\].
    pub deck_velocity: Vector2<f64>,
    /// `v_t` \[m/s\].
    pub slip_velocity: f64,
    /// `F_n` \[N\].
    pub normal_force: f64,
}

impl NormalContact {
    /// The normal contact of a foot centred at `centre` (absolute) moving
    /// at `velocity`.
    pub fn new(
        contact: &ContactParams,
        radius: f64,
        deck: &Deck,
        centre: &Vector2<f64>,
        velocity: &Vector2<f64>,
    ) -> Self {
        let (tangent, normal) = (deck.tangent(), deck.normal());
        let gap = deck.height(centre) - radius;
        let penetration = (-gap).max(0.0);
        let point = centre - radius * normal;
        let deck_velocity = deck.point_velocity(&point);
        let relative = velocity - deck_velocity;
        let penetration_rate = -relative.dot(&normal);
        let normal_force = if penetration > 0.0 {
            let blend = (penetration / contact.transition_depth).min(1.0);
            (contact.stiffness * penetration + contact.damping * blend * penetration_rate).max(0.0)
        } else {
            0.0
        };
        NormalContact {
            gap,
            penetration,
            penetration_rate,
            point,
            deck_velocity,
            slip_velocity: relative.dot(&tangent),
            normal_force,
        }
    }

    /// `inContact`: the foot penetrates the deck.
    pub fn in_contact(&self) -> bool {
        self.penetration > 0.0
    }
}

/// Contact and friction of one foot at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootContact {
    /// Where it touches and how hard.
    pub normal: NormalContact,
    /// `F_t` \[N\] along `τ̂`.
    pub friction_force: f64,
    /// `ż` \[m/s\].
    pub bristle_rate: f64,
    /// `F = F_n n̂ + F_t τ̂` \[N\].
    pub force: Vector2<f64>,
    /// `(F_n - k_c δ) δ̇ - F_t v_t` \[W\].
    pub dissipation: f64,
    /// `F·v_D(P)` \[W\]: the deck's power into the foot.
    pub deck_power: f64,
}

impl FootContact {
    /// The contact of a foot centred at `centre` (absolute) moving at
    /// `velocity`, with bristle state `z`.
    pub fn new(
        contact: &ContactParams,
        friction: &FrictionParams,
        radius: f64,
        deck: &Deck,
        centre: &Vector2<f64>,
        velocity: &Vector2<f64>,
        z: f64,
    ) -> Self {
        let normal = NormalContact::new(contact, radius, deck, centre, velocity);
        let NormalContact {
            penetration,
            penetration_rate,
            slip_velocity,
            normal_force,
            ..
        } = normal;
        let (bristle_rate, friction_force) = if friction.is_on() {
            let (mu_s, mu_c) = (friction.static_coefficient, friction.coulomb);
            let ratio = slip_velocity / friction.stribeck_velocity;
            let mu = mu_c + (mu_s - mu_c) * (-ratio * ratio).exp();
            let z_rate = slip_velocity - friction.sigma0 * slip_velocity.abs() * z / mu;
            let viscous = if normal.in_contact() {
                friction.sigma2 * slip_velocity
            } else {
                0.0
            };
            let bristles = normal_force * (friction.sigma0 * z + friction.sigma1 * z_rate);
            (z_rate, -(bristles + viscous))
        } else {
            (0.0, 0.0)
        };
        let force = normal_force * deck.normal() + friction_force * deck.tangent();
        FootContact {
            normal,
            friction_force,
            bristle_rate,
            force,
            dissipation: (normal_force - contact.stiffness * penetration) * penetration_rate
                - friction_force * slip_velocity,
            deck_power: force.dot(&normal.deck_velocity),
        }
    }
}

/// How a foot's contact changes along one direction of its arguments: the
/// slopes of [`FootContact`]'s force, bristle rate, dissipation and deck
/// power.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactSlope {
    pub force: Vector2<f64>,
    pub bristle_rate: f64,
    pub dissipation: f64,
    pub deck_power: f64,
}

impl ContactSlope {
    /// `(moved - base)/delta`.
    pub fn between(base: &FootContact, moved: &FootContact, delta: f64) -> Self {
        ContactSlope {
            force: (moved.force - base.force) / delta,
            bristle_rate: (moved.bristle_rate - base.bristle_rate) / delta,
            dissipation: (moved.dissipation - base.dissipation) / delta,
            deck_power: (moved.deck_power - base.deck_power) / delta,
        }
    }

    /// The slope along `w` of two slopes along `x̂` and `ŷ`: `w_x a + w_y b`.
    pub fn along(w: &Vector2<f64>, [a, b]: &[ContactSlope; 2]) -> Self {
        ContactSlope {
            force: w.x * a.force + w.y * b.force,
            bristle_rate: w.x * a.bristle_rate + w.y * b.bristle_rate,
            dissipation: w.x * a.dissipation + w.y * b.dissipation,
            deck_power: w.x * a.deck_power + w.y * b.deck_power,
        }
    }
}

impl std::ops::Add for ContactSlope {
    type Output = ContactSlope;

    /// The slope along the sum of two directions.
    fn add(self, other: ContactSlope) -> ContactSlope {
        ContactSlope {
            force: self.force + other.force,
            bristle_rate: self.bristle_rate + other.bristle_rate,
            dissipation: self.dissipation + other.dissipation,
            deck_power: self.deck_power + other.deck_power,
        }
    }
}

/// The slopes of a foot's contact along its centre's `x` and `y`, its
/// velocity's `x` and `y`, and its bristle state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactSlopes {
    pub position: [ContactSlope; 2],
    pub velocity: [ContactSlope; 2],
    pub bristle: ContactSlope,
}
