//! The hub model: mass matrix, generalized forces, energies and the modal
//! decomposition of its linear part (docs/MODEL.md §4-§5).
//!
//! Generalized coordinates `q = [θ, q_R1, q_R2, q_L1, q_L2]ᵀ`. Equations of
//! motion `M(q) q̈ = Q(t, q, q̇)` with
//!
//! ```text
//! M_θθ   = J_f + Σ_i (I0_i + 2 h_i s·q_i + q_iᵀ m q_i)
//! M_θq_i = c_iᵀ,   M_q_i q_i = m,   M_q_R q_L = 0
//! Q_θ    = u + τ_dist - θ̇ Σ_i (2 h_i s·q̇_i + 2 q_iᵀ m q̇_i) - g Σ_i x̂·(A(θ) S̄_i(q_i))
//! Q_q_i  = -K q_i - D q̇_i + θ̇² (h_i s + m q_i) - g (ŷ·A(θ) n_i) s
//! D      = (2 ζ / ω₁) K
//! ```
//!
//! The linear variant keeps `M_θθ = J_f + Σ I0_i` and drops both
//! velocity-quadratic terms; gravity stays.
//!
//! For the integrator the equations are split as
//! `M₀ q̈ + D₀ q̇ + K₀ q = F`, with `M₀ = M(0)`, `K₀ = diag(0, K, K)`,
//! `D₀ = diag(0, D, D) = (2ζ/ω₁) K₀` and
//! `F = Q + K₀ q + D₀ q̇ - (M(q) - M₀) q̈`. Because `D₀` is proportional to
//! `K₀`, the mass-normalized eigenvectors `Φ` of `K₀ φ = ω² M₀ φ` decouple
//! the linear part into oscillators `η̈_k + (2ζ/ω₁) ω_k² η̇_k + ω_k² η_k =
//! (Φᵀ F)_k` with `q = Φ η` and `η = Φᵀ M₀ q` (classical damping:
//! T. K. Caughey and M. E. J. O'Kelly, J. Appl. Mech. 32 (1965) 583-588).

use super::controller::{control, ControlAction, Desired};
use super::inputs::Inputs;
use super::leg::{LegTerms, Section, Side};
use super::params::{ControllerParams, ParamError, Params, ReferenceParams};
use crate::solver::{ModalOscillator, ModalSystem};
use nalgebra::{Cholesky, Matrix2, Matrix5, SymmetricEigen, Vector2, Vector5, U5};
use std::fmt;

/// Generalized coordinates (or rates, or accelerations), `[θ, q_R, q_L]`.
pub type Coordinates = Vector5<f64>;

/// Eigenvalues below this fraction of the largest are the rigid roll mode
/// (exactly 0 in theory; rounding leaves about 1e-16 of the largest).
const RIGID_MODE_THRESHOLD: f64 = 1e-12;

/// Why the plant could not be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// A parameter broke a rule.
    Parameter(ParamError),
    /// `M(q)` lost positive definiteness (deflections far outside the model).
    MassNotPositiveDefinite {
        roll: f64,
        leg_r: [f64; 2],
        leg_l: [f64; 2],
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(e) => e.fmt(f),
            ModelError::MassNotPositiveDefinite { roll, leg_r, leg_l } => write!(
                f,
                "mass matrix not positive definite at roll {roll} rad, legR q {leg_r:?} m, legL q {leg_l:?} m"
            ),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Parameter(e)
    }
}

/// The decoupled linear part: `q = Φ η`, `η = Ψ q` with `Ψ = Φᵀ M₀`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modes {
    pub oscillators: [ModalOscillator; 5],
    /// `Φ`: mass-normalized mode shapes as columns, by increasing frequency.
    pub shapes: Matrix5<f64>,
    /// `Ψ = Φᵀ M₀ = Φ⁻¹`.
    pub projection: Matrix5<f64>,
}

/// Everything the right-hand side needs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// `q̈`.
    pub acceleration: Coordinates,
    /// `F`: the forces outside the modal linear part (see the module docs).
    pub modal_force: Coordinates,
    pub desired: Desired,
    pub control: ControlAction,
    /// Total torque on the fuselage from gravity on the legs \[N·m\].
    pub gravity_torque: f64,
}

/// The plant with every derived quantity computed once.
#[derive(Clone, Copy, Debug)]
pub struct Plant {
    pub section: Section,
    pub legs: [LegTerms; 2],
    /// `s`, `m`, `K`, `D` (shared by both legs).
    pub s: Vector2<f64>,
    pub m: Matrix2<f64>,
    pub k: Matrix2<f64>,
    pub d: Matrix2<f64>,
    /// `ω₁, ω₂` of the clamped leg \[rad/s\].
    pub leg_frequencies: [f64; 2],
    /// `J_f`.
    pub fuselage_inertia: f64,
    /// `J = J_f + Σ I0_i`.
    pub gear_inertia: f64,
    pub gravity: f64,
    pub nonlinear: bool,
    pub hold_roll: bool,
    pub controller: ControllerParams,
    pub reference: ReferenceParams,
    /// `M₀` (with the roll row decoupled when the roll is held).
    constant_mass: Matrix5<f64>,
    /// `M₀⁻¹`, from the Cholesky factor of `M₀`.
    constant_mass_inverse: Matrix5<f64>,
    pub modes: Modes,
}

/// `x̂·(A(θ) v)` and `ŷ·(A(θ) v)` with `(sin θ, cos θ)`.
fn rotated(sin: f64, cos: f64, v: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y)
}

impl Plant {
    /// Validates `params` and derives the shape integrals, `K`, `D`, `ω₁,₂`,
    /// `J` and the modes.
    pub fn new(params: &Params) -> Result<Self, ModelError> {
        params.validate()?;
        let section = Section::new(&params.leg);
        let radius = params.fuselage.radius;
        let legs = [Side::Right, Side::Left]
            .map(|side| LegTerms::new(side, radius, &params.leg, &section));
        let leg_frequencies = section.ritz_frequencies();
        let k = section.k();
        let d = k * (2.0 * params.leg.damping_ratio / leg_frequencies[0]);
        let m = section.m();
        let gear_inertia = params.fuselage.inertia + legs.iter().map(|l| l.inertia).sum::<f64>();

        let mut constant_mass = Matrix5::zeros();
        constant_mass[(0, 0)] = gear_inertia;
        let mut stiffness = Matrix5::zeros();
        for (i, leg) in legs.iter().enumerate() {
            let at = 1 + 2 * i;
            constant_mass.fixed_view_mut::<2, 2>(at, at).copy_from(&m);
            stiffness.fixed_view_mut::<2, 2>(at, at).copy_from(&k);
            if !params.hold_roll {
                constant_mass
                    .fixed_view_mut::<2, 1>(at, 0)
                    .copy_from(&leg.coupling);
                constant_mass
                    .fixed_view_mut::<1, 2>(0, at)
                    .copy_from(&leg.coupling.transpose());
            }
        }
        let constant_mass_factor =
            constant_mass
                .cholesky()
                .ok_or(ModelError::MassNotPositiveDefinite {
                    roll: params.init.roll,
                    leg_r: [0.0; 2],
                    leg_l: [0.0; 2],
                })?;
        let modes = decompose(
            &constant_mass_factor,
            &stiffness,
            2.0 * params.leg.damping_ratio / leg_frequencies[0],
        );
        Ok(Plant {
            section,
            legs,
            s: section.s(),
            m,
            k,
            d,
            leg_frequencies,
            fuselage_inertia: params.fuselage.inertia,
            gear_inertia,
            gravity: params.gravity,
            nonlinear: params.nonlinear,
            hold_roll: params.hold_roll,
            controller: params.controller,
            reference: params.reference,
            constant_mass,
            constant_mass_inverse: constant_mass_factor.inverse(),
            modes,
        })
    }

    /// Leg `i`'s coordinates `q_i` out of `q`.
    pub fn leg_coordinates(q: &Coordinates, leg: usize) -> Vector2<f64> {
        Vector2::new(q[1 + 2 * leg], q[2 + 2 * leg])
    }

    /// `M_θθ - (J_f + Σ I0_i)`: the deflection-dependent inertia (0 in the
    /// linear variant and with the roll held).
    pub fn inertia_increment(&self, q: &Coordinates) -> f64 {
        if !self.nonlinear || self.hold_roll {
            return 0.0;
        }
        (0..2)
            .map(|i| {
                let qi = Self::leg_coordinates(q, i);
                2.0 * self.legs[i].offset * self.s.dot(&qi) + qi.dot(&(self.m * qi))
            })
            .sum()
    }

    /// `M(q)`.
    pub fn mass_matrix(&self, q: &Coordinates) -> Matrix5<f64> {
        let mut mass = self.constant_mass;
        mass[(0, 0)] += self.inertia_increment(q);
        mass
    }

    /// `q̈` and the forces of one right-hand-side evaluation.
    pub fn evaluate(
        &self,
        t: f64,
        q: &Coordinates,
        qd: &Coordinates,
        inputs: &Inputs,
    ) -> Result<Evaluation, ModelError> {
        let (sin, cos) = q[0].sin_cos();
        let (roll_rate, g) = (qd[0], self.gravity);
        let desired = Desired::at(&self.reference, inputs, t);
        let action = control(
            &self.controller,
            self.gear_inertia,
            &desired,
            q[0],
            roll_rate,
        );
        // Q without the elastic and damping forces, which live in the modes.
        let mut applied = Coordinates::zeros();
        let mut gravity_torque = 0.0;
        let mut velocity_torque = 0.0;
        for (i, leg) in self.legs.iter().enumerate() {
            let qi = Self::leg_coordinates(q, i);
            let qdi = Self::leg_coordinates(qd, i);
            let first_moment = leg.deformed_first_moment(self.s.dot(&qi));
            gravity_torque -= g * rotated(sin, cos, &first_moment).x;
            let mut leg_force = -g * rotated(sin, cos, &leg.normal).y * self.s;
            if self.nonlinear {
                velocity_torque -= roll_rate
                    * (2.0 * leg.offset * self.s.dot(&qdi) + 2.0 * qi.dot(&(self.m * qdi)));
                leg_force += roll_rate * roll_rate * (leg.offset * self.s + self.m * qi);
            }
            applied.fixed_rows_mut::<2>(1 + 2 * i).copy_from(&leg_force);
        }
        if !self.hold_roll {
            applied[0] =
                action.torque + inputs.disturbance_torque.at(t) + velocity_torque + gravity_torque;
        }
        // Elastic and damping forces, K₀ q + D₀ q̇.
        let mut elastic = Coordinates::zeros();
        for i in 0..2 {
            let qi = Self::leg_coordinates(q, i);
            let qdi = Self::leg_coordinates(qd, i);
            elastic
                .fixed_rows_mut::<2>(1 + 2 * i)
                .copy_from(&(self.k * qi + self.d * qdi));
        }
        // M(q) = M₀ + δ e_θ e_θᵀ differs from M₀ in one entry, so
        // M(q)⁻¹ b follows from M₀⁻¹ by the Sherman-Morrison formula
        // (J. Sherman and W. J. Morrison, Ann. Math. Stat. 21 (1950) 124-127):
        // M⁻¹ b = M₀⁻¹ b - u δ (M₀⁻¹ b)_θ / (1 + δ u_θ), u = M₀⁻¹ e_θ; and
        // M is positive definite exactly when 1 + δ u_θ > 0 (determinant lemma).
        let increment = self.inertia_increment(q);
        let total_force = applied - elastic;
        let mut acceleration = self.constant_mass_inverse * total_force;
        if increment != 0.0 {
            let u = self.constant_mass_inverse.column(0);
            let denominator = 1.0 + increment * u[0];
            if denominator.is_nan() || denominator <= 0.0 {
                return Err(ModelError::MassNotPositiveDefinite {
                    roll: q[0],
                    leg_r: [q[1], q[2]],
                    leg_l: [q[3], q[4]],
                });
            }
            acceleration -= u * (increment * acceleration[0] / denominator);
        }
        let mut modal_force = applied;
        modal_force[0] -= increment * acceleration[0];
        Ok(Evaluation {
            acceleration,
            modal_force,
            desired,
            control: action,
            gravity_torque,
        })
    }

    /// `T = ½ q̇ᵀ M(q) q̇` (with the variant's own `M`).
    pub fn kinetic_energy(&self, q: &Coordinates, qd: &Coordinates) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(q) * qd))
    }

    /// `V = Σ_i [½ q_iᵀ K q_i + g ŷ·(A(θ) S̄_i(q_i))]`: elastic energy plus the
    /// legs' gravity potential measured from the height of the centre.
    pub fn potential_energy(&self, q: &Coordinates) -> f64 {
        let (sin, cos) = q[0].sin_cos();
        (0..2)
            .map(|i| {
                let qi = Self::leg_coordinates(q, i);
                let leg = &self.legs[i];
                let first_moment = leg.deformed_first_moment(self.s.dot(&qi));
                0.5 * qi.dot(&(self.k * qi)) + self.gravity * rotated(sin, cos, &first_moment).y
            })
            .sum()
    }

    /// `H = M_θθ θ̇ + Σ c_i·q̇_i` about the centre \[kg·m²/s\].
    pub fn angular_momentum(&self, q: &Coordinates, qd: &Coordinates) -> f64 {
        self.mass_matrix(q).row(0).dot(&qd.transpose())
    }

    /// Power dissipated by structural damping, `Σ q̇_iᵀ D q̇_i` \[W\].
    pub fn dissipation(&self, qd: &Coordinates) -> f64 {
        (0..2)
            .map(|i| {
                let qdi = Self::leg_coordinates(qd, i);
                qdi.dot(&(self.d * qdi))
            })
            .sum()
    }

    /// The plant seen by the integrator under the given inputs.
    pub fn with_inputs<'a>(&'a self, inputs: &'a Inputs) -> Driven<'a> {
        Driven {
            plant: self,
            inputs,
        }
    }
}

/// `Φ` and `ω²` of `K₀ φ = ω² M₀ φ` through `M₀ = L Lᵀ` and the symmetric
/// eigenproblem of `L⁻¹ K₀ L⁻ᵀ`; modal damping `c_k = α ω_k²`.
fn decompose(mass: &Cholesky<f64, U5>, stiffness: &Matrix5<f64>, alpha: f64) -> Modes {
    let l_inv = mass
        .l()
        .solve_lower_triangular(&Matrix5::identity())
        .expect("the Cholesky factor of a positive definite matrix has a non-zero diagonal");
    let reduced = l_inv * stiffness * l_inv.transpose();
    let eigen = SymmetricEigen::new(0.5 * (reduced + reduced.transpose()));
    let mut order = [0usize, 1, 2, 3, 4];
    order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
    let largest = eigen.eigenvalues.max().max(0.0);
    let mut shapes = Matrix5::zeros();
    let mut oscillators = [ModalOscillator::default(); 5];
    for (column, &index) in order.iter().enumerate() {
        let value = eigen.eigenvalues[index];
        let omega_squared = if value <= RIGID_MODE_THRESHOLD * largest {
            0.0
        } else {
            value
        };
        oscillators[column] = ModalOscillator {
            omega_squared,
            damping: alpha * omega_squared,
        };
        shapes.set_column(
            column,
            &(l_inv.transpose() * eigen.eigenvectors.column(index)),
        );
    }
    let mass_matrix = mass.l() * mass.l().transpose();
    Modes {
        oscillators,
        shapes,
        projection: shapes.transpose() * mass_matrix,
    }
}

/// The plant driven by a set of inputs: the system the integrator advances.
#[derive(Clone, Copy, Debug)]
pub struct Driven<'a> {
    plant: &'a Plant,
    inputs: &'a Inputs,
}

impl ModalSystem<5> for Driven<'_> {
    type Error = ModelError;

    fn oscillators(&self) -> &[ModalOscillator; 5] {
        &self.plant.modes.oscillators
    }

    fn forcing(
        &self,
        t: f64,
        eta: &Coordinates,
        eta_rate: &Coordinates,
    ) -> Result<Coordinates, ModelError> {
        let modes = &self.plant.modes;
        let q = modes.shapes * eta;
        let qd = modes.shapes * eta_rate;
        let force = self.plant.evaluate(t, &q, &qd, self.inputs)?.modal_force;
        Ok(modes.shapes.transpose() * force)
    }

    fn to_physical(&self, modal: &Coordinates) -> Coordinates {
        self.plant.modes.shapes * modal
    }
}
