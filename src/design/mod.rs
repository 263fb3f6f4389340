//! Design calculations of the compliant legs (paper §4.1, §4.5-4.8;
//! `docs/DESIGN.md`): what material and slenderness survive which ground
//! angle, what weight the legs carry, how stiff each flexure hinge must be.
//!
//! | module | computes | source |
//! |---|---|---|
//! | [`materials`] | E, σ_y, ρ of the leg materials | Howell 2001 |
//! | [`tip_slope`] | stress-limited tip slope and moment | paper Eq. 23, Su 2009 |
//! | [`prb1r`] | PRB 1R tip path, end-moment and tip-force constants | paper Eq. 25-26, Howell 2001 |
//! | [`ground_angle`] | leg positions, spread, ground angle | paper Eq. 27-28 |
//! | [`loads`] | foot loads, net link moment, allowable weight | paper §4.1, §4.6 (derived) |
//! | [`belt`] | timing-belt moment amplification | paper §4.1, §4.6 |
//! | [`flexure_hinge`] | circular notch hinge stiffness, sizing | Paros & Weisbord 1965, Wu & Zhou 2002 |
//! | [`prb3r`] | PRB 3R statics (Newton) | Su 2009, paper Eq. 31-37 |
//! | [`sfh_leg`] | the three hinges of a 3SFH leg, stress checks | paper §4.8 |
//! | [`elastica`] | exact large-deflection cantilever (reference) | Euler's elastica |
//! | [`report`] | the whole design of one gear, as the CLI prints it | all of the above |
//!
//! The two functions the FMU's calculated parameters need are
//! [`max_tip_slope`] and
//! [`max_ground_angle`]. Nothing here knows about FMI.

pub mod belt;
pub mod elastica;
pub mod error;
pub mod flexure_hinge;
pub mod ground_angle;
pub mod loads;
pub mod materials;
pub mod prb1r;
pub mod prb3r;
pub mod report;
pub mod sfh_leg;
pub mod tip;
pub mod tip_slope;

pub use error::{DesignError, DesignResult};

/// Maximum tip slope `θ₀,max = 2 (l/t) (σ_y/S.F.)/E` \[rad\] of a flexible link
/// bent by a pure end moment until its surface reaches the allowable stress
/// (paper Eq. 23).
///
/// Inputs in SI: `youngs_modulus` E \[Pa\], `yield_strength` σ_y \[Pa\],
/// `safety_factor` S.F. [-], `length` l \[m\], `thickness` t \[m\]; each must be
/// finite and positive, otherwise the error names it. Ti-13 at l/t = 100,
/// S.F. = 1 gives 2.05 rad.
pub fn max_tip_slope(
    youngs_modulus: f64,
    yield_strength: f64,
    safety_factor: f64,
    length: f64,
    thickness: f64,
) -> DesignResult<f64> {
    let allowable = tip_slope::allowable_stress(yield_strength, safety_factor)?;
    tip_slope::stress_limited_tip_slope(length, thickness, allowable, youngs_modulus)
}

/// Maximum ground angle `γ_g,max` \[rad\] the gear can stand on: both legs
/// bent in opposite senses (symmetric-differential drive), feet placed by the
/// PRB 1R model with Howell's end-moment constants (paper Eq. 27-28):
/// `tan γ_g = γ sin Θ / (1 − γ (1 − cos Θ) + L₀/l)`, `Θ = θ₀/c_θ`, at
/// `θ₀ = min(θ₀,max, θ₀*)`: the [`max_tip_slope`] the stress allows, or the
/// slope `θ₀*` at which the pose is steepest when the link may bend further
/// (a flexible material: bending past `θ₀*` only flattens the gear again).
/// The same pose as [`report::GearLimits::steepest`], so the design report, the CLI
/// and FlexGear.fmu's `gear.maxGroundAngle` agree.
///
/// `rigid_offset` is L₀ \[m\], the horizontal offset from the fuselage centre
/// to the root of the flexible link; `None` uses the paper's default
/// `L₀ = l`. Ti-13 at l/t = 100, S.F. = 1, L₀ = l gives 26.7° (paper: 26.57°).
pub fn max_ground_angle(
    youngs_modulus: f64,
    yield_strength: f64,
    safety_factor: f64,
    length: f64,
    thickness: f64,
    rigid_offset: Option<f64>,
) -> DesignResult<f64> {
    let slope = max_tip_slope(
        youngs_modulus,
        yield_strength,
        safety_factor,
        length,
        thickness,
    )?;
    let offset = rigid_offset.unwrap_or(length);
    ground_angle::steepest_gear_pose(length, slope, offset, &prb1r::END_MOMENT)
        .map(|pose| pose.ground_angle)
}
