//! Derived outputs (docs/MODEL.md §7).
//!
//! Per leg `i`, with `E I_c` the composite bending stiffness:
//!
//! ```text
//! tip deflection  δ_i = v_i(l) = q_i1 + q_i2                 [m]
//! tip slope       v_i'(l) = (2 q_i1 + 3 q_i2) / l             [rad]
//! root moment     M_i = E I_c v_i''(0) = 2 E I_c q_i1 / l²    [N·m]
//! root stress     σ_i = 6 |M_i| / (n w t²)                    [Pa]
//! stress ratio    σ_i / (σ_y / S.F.)                          [-]
//! ```

use super::leg::Section;
use super::plant::{Coordinates, ModelError, Plant};
use super::Inputs;

/// What one leg reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegOutputs {
    pub q: [f64; 2],
    pub q_rate: [f64; 2],
    pub tip_deflection: f64,
    pub tip_slope: f64,
    pub root_moment: f64,
    pub root_stress: f64,
    pub stress_ratio: f64,
}

impl LegOutputs {
    /// The outputs of leg `leg` (0 right, 1 left) of `section` at `(q, q̇)`:
    /// the formulas of the module documentation, without evaluating the
    /// plant (cheap enough for a check after every step).
    pub fn of(section: &Section, q: &Coordinates, qd: &Coordinates, leg: usize) -> LegOutputs {
        let l = section.length;
        let (q1, q2) = (q[1 + 2 * leg], q[2 + 2 * leg]);
        let root_moment = 2.0 * section.bending_stiffness * q1 / (l * l);
        let root_stress = root_moment.abs() / section.section_modulus;
        LegOutputs {
            q: [q1, q2],
            q_rate: [qd[1 + 2 * leg], qd[2 + 2 * leg]],
            tip_deflection: q1 + q2,
            tip_slope: (2.0 * q1 + 3.0 * q2) / l,
            root_moment,
            root_stress,
            stress_ratio: root_stress / section.allowable_stress,
        }
    }
}

/// Every output of the plant at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub roll: f64,
    pub roll_rate: f64,
    pub roll_acceleration: f64,
    pub reference_roll: f64,
    pub reference_rate: f64,
    pub control_torque: f64,
    pub control_error: f64,
    /// Right, left.
    pub legs: [LegOutputs; 2],
    pub kinetic_energy: f64,
    pub potential_energy: f64,
    pub total_energy: f64,
    pub angular_momentum: f64,
    /// `(u + τ_dist) θ̇` \[W\]: power of the torques applied to the fuselage.
    pub input_power: f64,
    /// `Σ q̇_iᵀ D q̇_i` \[W\]: power dissipated in the legs.
    pub dissipated_power: f64,
    /// Torque of gravity on the legs about the centre \[N·m\].
    pub gravity_torque: f64,
}

impl Outputs {
    /// The outputs at state `(t, q, q̇)` under `inputs`.
    pub fn compute(
        plant: &Plant,
        t: f64,
        q: &Coordinates,
        qd: &Coordinates,
        inputs: &Inputs,
    ) -> Result<Self, ModelError> {
        let evaluation = plant.evaluate(t, q, qd, inputs)?;
        let legs = [0, 1].map(|i| LegOutputs::of(&plant.section, q, qd, i));
        let kinetic_energy = plant.kinetic_energy(q, qd);
        let potential_energy = plant.potential_energy(q);
        let applied_torque = if plant.hold_roll {
            0.0
        } else {
            evaluation.control.torque + inputs.disturbance_torque.at(t)
        };
        Ok(Outputs {
            roll: q[0],
            roll_rate: qd[0],
            roll_acceleration: evaluation.acceleration[0],
            reference_roll: evaluation.desired.roll,
            reference_rate: evaluation.desired.rate,
            control_torque: evaluation.control.torque,
            control_error: evaluation.control.error,
            legs,
            kinetic_energy,
            potential_energy,
            total_energy: kinetic_energy + potential_energy,
            angular_momentum: plant.angular_momentum(q, qd),
            input_power: applied_torque * qd[0],
            dissipated_power: plant.dissipation(qd),
            gravity_torque: evaluation.gravity_torque,
        })
    }
}
