//! One flexible leg: its geometry in the body frame and its Ritz shape
//! integrals (docs/MODEL.md §1-§3).
//!
//! Deflection of leg `i` at distance `x ∈ [0, l]` from its root, along the
//! leg's counter-clockwise normal `n_i = Ĩ e_i`:
//!
//! ```text
//! v_i(x, t) = φ(x) · q_i(t),   φ(x) = [(x/l)², (x/l)³]
//! ```
//!
//! Shape integrals with the composite beam's mass per length `μ = ρ n w t`
//! and bending stiffness `E I_c = E n w t³ / 12`:
//!
//! ```text
//! s    = ∫ μ φ dx            = μ l [1/3, 1/4]ᵀ
//! m    = ∫ μ φᵀφ dx          = μ l [[1/5, 1/6], [1/6, 1/7]]
//! c_i  = ∫ μ (p_i·e_i + x) φ dx = μ l [(p_i·e_i)/3 + l/4, (p_i·e_i)/4 + l/5]ᵀ
//! I0_i = ∫ μ |p_i + x e_i|² dx = μ (|p_i|² l + l³/3 + l² p_i·e_i)
//! h_i  = p_i · n_i
//! K    = E I_c ∫ φ''ᵀφ'' dx  = (E I_c / l³) [[4, 6], [6, 12]]
//! S̄_i(q_i) = μ (p_i l + e_i l²/2) + n_i (s · q_i)
//! ```
//!
//! Source: the floating frame of reference formulation, A. A. Shabana,
//! *Dynamics of Multibody Systems*, 4th ed., Cambridge 2013, ch. 5, applied to
//! a clamped Euler-Bernoulli beam with the two-term polynomial Ritz basis of
//! the paper's Eq. 1-2.

use super::params::LegParams;
use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

/// Which leg: the right one (`+x` side in the paper geometry) or the left.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    Right,
    Left,
}

/// Rotation by +90°: `Ĩ = [[0, -1], [1, 0]]`.
pub fn rotate_quarter(v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Section properties shared by both legs (they are mirror images).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// `l` \[m\].
    pub length: f64,
    /// `μ` \[kg/m\]: mass per length of the composite beam.
    pub mass_per_length: f64,
    /// `E I_c` \[N·m²\]: bending stiffness of the composite beam.
    pub bending_stiffness: f64,
    /// `n w t² / 6` \[m³\]: section modulus of all links together, so that the
    /// root stress is `|M| / section_modulus`.
    pub section_modulus: f64,
    /// `σ_y / S.F.` \[Pa\].
    pub allowable_stress: f64,
}

impl Section {
    /// The composite beam of paper §4.3: `A_c = n w t`, `I_c = n w t³/12`.
    pub fn new(leg: &LegParams) -> Self {
        let n = f64::from(leg.links);
        let area = n * leg.width * leg.thickness;
        let second_moment = n * leg.width * leg.thickness.powi(3) / 12.0;
        Section {
            length: leg.length,
            mass_per_length: leg.density * area,
            bending_stiffness: leg.youngs_modulus * second_moment,
            section_modulus: n * leg.width * leg.thickness.powi(2) / 6.0,
            allowable_stress: leg.yield_strength / leg.safety_factor,
        }
    }

    /// `μ l`: the mass of one leg \[kg\].
    pub fn mass(&self) -> f64 {
        self.mass_per_length * self.length
    }

    /// `s = μ l [1/3, 1/4]ᵀ`.
    pub fn s(&self) -> Vector2<f64> {
        self.mass() * Vector2::new(1.0 / 3.0, 1.0 / 4.0)
    }

    /// `m = μ l [[1/5, 1/6], [1/6, 1/7]]`.
    pub fn m(&self) -> Matrix2<f64> {
        self.mass() * Matrix2::new(1.0 / 5.0, 1.0 / 6.0, 1.0 / 6.0, 1.0 / 7.0)
    }

    /// `K = (E I_c / l³) [[4, 6], [6, 12]]`.
    pub fn k(&self) -> Matrix2<f64> {
        (self.bending_stiffness / self.length.powi(3)) * Matrix2::new(4.0, 6.0, 6.0, 12.0)
    }

    /// The two Ritz circular frequencies `ω₁ < ω₂` of the clamped leg, the
    /// roots of `det(K - ω² m) = 0` \[rad/s\].
    pub fn ritz_frequencies(&self) -> [f64; 2] {
        // det(K - λ m) = 0 is the quadratic a λ² + b λ + c = 0 in λ = ω².
        let (k, m) = (self.k(), self.m());
        let a = m.determinant();
        let b = -(k[(0, 0)] * m[(1, 1)] + k[(1, 1)] * m[(0, 0)] - 2.0 * k[(0, 1)] * m[(0, 1)]);
        let c = k.determinant();
        let root = (b * b - 4.0 * a * c).sqrt();
        // Stable form of the smaller root, then Vieta for the larger one.
        let lambda1 = 2.0 * c / (-b + root);
        let lambda2 = c / (a * lambda1);
        [lambda1.sqrt(), lambda2.sqrt()]
    }
}

/// Geometry and side-specific integrals of one leg.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LegTerms {
    pub side: Side,
    /// `p_i`: root attachment point in the body frame \[m\].
    pub root: Vector2<f64>,
    /// `e_i`: unit vector along the undeformed leg.
    pub axis: Vector2<f64>,
    /// `n_i = Ĩ e_i`: direction of positive deflection.
    pub normal: Vector2<f64>,
    /// `c_i` \[kg·m\]: inertial coupling between roll and leg coordinates.
    pub coupling: Vector2<f64>,
    /// `I0_i` \[kg·m²\]: inertia of the undeformed leg about the centre.
    pub inertia: f64,
    /// `h_i = p_i · n_i` \[m\].
    pub offset: f64,
    /// `μ (p_i l + e_i l²/2)`: first moment of the undeformed leg \[kg·m\].
    pub first_moment: Vector2<f64>,
}

impl LegTerms {
    /// Leg `side` of docs/MODEL.md §1: right `p = r(cos ψ, -sin ψ)`,
    /// `e = (cos β, -sin β)`; left `p = r(-cos ψ, -sin ψ)`, `e = (-cos β, -sin β)`.
    pub fn new(side: Side, radius: f64, leg: &LegParams, section: &Section) -> Self {
        let (psi, beta) = (leg.attach_angle, leg.splay_angle);
        let mirror = match side {
            Side::Right => 1.0,
            Side::Left => -1.0,
        };
        let root = radius * Vector2::new(mirror * psi.cos(), -psi.sin());
        let axis = Vector2::new(mirror * beta.cos(), -beta.sin());
        let normal = rotate_quarter(axis);
        let l = section.length;
        let mu = section.mass_per_length;
        let pe = root.dot(&axis);
        LegTerms {
            side,
            root,
            axis,
            normal,
            coupling: mu * l * Vector2::new(pe / 3.0 + l / 4.0, pe / 4.0 + l / 5.0),
            inertia: mu * (root.norm_squared() * l + l.powi(3) / 3.0 + l * l * pe),
            offset: root.dot(&normal),
            first_moment: mu * (root * l + axis * (l * l / 2.0)),
        }
    }

    /// `S̄_i(q_i) = μ (p_i l + e_i l²/2) + n_i (s·q_i)`: first moment of the
    /// deformed leg in the body frame \[kg·m\].
    pub fn deformed_first_moment(&self, s_dot_q: f64) -> Vector2<f64> {
        self.first_moment + self.normal * s_dot_q
    }
}
