//! The design tests' shared input: the paper's leg as a whole-gear design.

use flexgear::design::flexure_hinge::HingeFormula;
use flexgear::design::materials::material;
use flexgear::design::report::GearDesignInput;

/// The paper's leg length `l` \[m\] (§4.6).
pub const LENGTH: f64 = 0.2;
/// Its thickness at the paper's slenderness `l/t = 100` \[m\].
pub const THICKNESS: f64 = LENGTH / 100.0;

/// A gear of two links of material `key` (`l`, `t` above, 20 mm wide,
/// `L₀ = l`, S.F. = 1) under a 50 N fuselage on level ground, with
/// Paros-Weisbord hinges half the link's thickness and no belt.
pub fn paper_gear(key: &str) -> GearDesignInput {
    GearDesignInput {
        material: *material(key).expect("a known material key"),
        safety_factor: 1.0,
        length: LENGTH,
        thickness: THICKNESS,
        width: 0.02,
        links: 2,
        rigid_offset: LENGTH,
        weight: 50.0,
        ground_angle: 0.0,
        hinge_formula: HingeFormula::ParosWeisbordExact,
        hinge_thickness_ratio: 0.5,
        hinge_stress_concentration: 1.0,
        belt: None,
    }
}
