//! The whole design of one gear, as the `flexgear-design` report prints it.
//!
//! From a material, the link geometry, the rigid offset and the fuselage
//! weight: the stress limits (Eq. 23), the maximum ground angle (Eq. 27-28),
//! the loads at an operating ground angle with the allowable weight there
//! ([`super::loads`]), the belt moments ([`super::belt`]) and the three
//! hinges of the equivalent 3SFH leg sized for the link's limit moment
//! ([`super::sfh_leg`]).

use serde::Serialize;

use super::belt::BeltDrive;
use super::error::{positive, DesignResult};
use super::flexure_hinge::{HingeFormula, HingeStiffnessModel};
use super::ground_angle::{
    steepest_gear_pose, symmetric_gear_pose, tip_slope_for_ground_angle, GearPose,
};
use super::loads::{foot_loads, LinkSection};
use super::materials::Material;
use super::prb1r::END_MOMENT;
use super::prb3r::SU_2009;
use super::sfh_leg::{size_three_hinge_leg, SfhLegSpec, SizedHinge};
use super::tip::TipLoad;
use super::tip_slope::{
    allowable_stress, second_moment_of_area, stress_limited_moment, stress_limited_tip_slope,
};

/// Inputs of a gear design.
#[derive(Debug, Clone, PartialEq)]
pub struct GearDesignInput {
    /// Leg material.
    pub material: Material,
    /// Safety factor S.F. on yield [-].
    pub safety_factor: f64,
    /// Flexible link length `l` \[m\].
    pub length: f64,
    /// Link thickness `t` \[m\].
    pub thickness: f64,
    /// Link width `w` \[m\].
    pub width: f64,
    /// Flexible links per leg `n` [-].
    pub links: u32,
    /// Rigid offset `L₀` \[m\].
    pub rigid_offset: f64,
    /// Fuselage weight `W` \[N\].
    pub weight: f64,
    /// Operating ground angle at which loads are checked \[rad\].
    pub ground_angle: f64,
    /// Hinge stiffness formula.
    pub hinge_formula: HingeFormula,
    /// Hinge ratio `t/R` [-].
    pub hinge_thickness_ratio: f64,
    /// Hinge notch stress concentration `K_t` [-].
    pub hinge_stress_concentration: f64,
    /// Belt drive from the centre gear to the leg tips, if any.
    pub belt: Option<BeltDrive>,
}

/// Belt moments of the design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeltReport {
    /// Moment amplification `Π N_out/N_in` [-].
    pub amplification: f64,
    /// Moment the centre gear must supply [N m].
    pub centre_gear_moment: f64,
    /// Effective belt tension of each stage of the more loaded leg \[N\].
    pub stage_tensions: Vec<f64>,
}

/// Results of a gear design (SI units, angles in rad).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GearDesignReport {
    /// Material key.
    pub material: &'static str,
    /// Allowable stress `σ_y/S.F.` \[Pa\].
    pub allowable_stress: f64,
    /// Maximum tip slope `θ₀,max` \[rad\].
    pub max_tip_slope: f64,
    /// Limit moment per link `M_max` [N m].
    pub max_link_moment: f64,
    /// Maximum ground angle \[rad\].
    pub max_ground_angle: f64,
    /// Leg spread at the maximum ground angle \[m\].
    pub spread_at_max_ground_angle: f64,
    /// Operating ground angle \[rad\].
    pub ground_angle: f64,
    /// Tip slope at the operating ground angle \[rad\].
    pub tip_slope: f64,
    /// Load on the more loaded foot \[N\].
    pub foot_load: f64,
    /// Net root moment of the more loaded link [N m].
    pub net_link_moment: f64,
    /// `M_net / M_max` [-] (≤ 1 passes).
    pub link_utilisation: f64,
    /// Belt tip moment per link [N m] (negative: the belt holds the link
    /// against its foot load).
    pub belt_tip_moment: f64,
    /// Allowable weight at the operating ground angle \[N\].
    pub allowable_weight: f64,
    /// Belt moments, when a belt is given.
    pub belt: Option<BeltReport>,
    /// Hinge model used for the 3SFH sizing.
    pub hinge_model: &'static str,
    /// The three hinges, root first, sized for the end moment `M_max`.
    pub hinges: [SizedHinge; 3],
}

/// The limits of a gear that do not depend on the operating point: what the
/// link's stress budget allows (Eq. 23) and the steepest pose it reaches
/// (Eq. 27-28). [`design_gear`] starts from them; a front end checks an
/// operating ground angle against [`GearLimits::max_ground_angle`] before
/// asking for the loads there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearLimits {
    /// Allowable stress `σ_y/S.F.` \[Pa\].
    pub allowable_stress: f64,
    /// Maximum tip slope `θ₀,max` \[rad\].
    pub max_tip_slope: f64,
    /// Limit moment per link `M_max` [N m].
    pub max_link_moment: f64,
    /// The steepest pose: at `min(θ₀,max, θ₀*)`.
    pub steepest: GearPose,
}

impl GearLimits {
    /// Maximum ground angle \[rad\].
    pub fn max_ground_angle(&self) -> f64 {
        self.steepest.ground_angle
    }
}

/// The limits of the gear `input` describes (its weight and operating ground
/// angle are not read).
pub fn gear_limits(input: &GearDesignInput) -> DesignResult<GearLimits> {
    let material = &input.material;
    let allowable = allowable_stress(material.yield_strength, input.safety_factor)?;
    let max_tip_slope = stress_limited_tip_slope(
        input.length,
        input.thickness,
        allowable,
        material.youngs_modulus,
    )?;
    Ok(GearLimits {
        allowable_stress: allowable,
        max_tip_slope,
        max_link_moment: stress_limited_moment(input.width, input.thickness, allowable)?,
        steepest: steepest_gear_pose(input.length, max_tip_slope, input.rigid_offset, &END_MOMENT)?,
    })
}

/// Computes the design report.
pub fn design_gear(input: &GearDesignInput) -> DesignResult<GearDesignReport> {
    let material = &input.material;
    let e = material.youngs_modulus;
    let GearLimits {
        allowable_stress: allowable,
        max_tip_slope,
        max_link_moment,
        steepest: max_pose,
    } = gear_limits(input)?;
    positive("flexible links per leg n [-]", f64::from(input.links))?;
    // The foot loads take |W|: a negative weight would pass as its size.
    positive("fuselage weight W [N]", input.weight)?;
    let tip_slope = tip_slope_for_ground_angle(
        input.length,
        input.rigid_offset,
        max_tip_slope,
        input.ground_angle,
        &END_MOMENT,
    )?;
    let pose = symmetric_gear_pose(input.length, tip_slope, input.rigid_offset, &END_MOMENT)?;
    let arm_right = input.rigid_offset + pose.right.reach;
    let arm_left = input.rigid_offset + pose.left.reach;
    let feet = foot_loads(input.weight, arm_right, arm_left)?;
    let foot_load = feet.right.abs().max(feet.left.abs());
    let foot_share = arm_right.max(arm_left) / (arm_right + arm_left);
    let link = LinkSection {
        length: input.length,
        bending_stiffness: e * second_moment_of_area(input.width, input.thickness)?,
    };
    let link_load = foot_load / f64::from(input.links);
    let net_link_moment = link.net_moment(tip_slope, link_load);
    let belt_tip_moment = link.belt_tip_moment(tip_slope, link_load);
    let belt = input.belt.as_ref().map(|drive| {
        let leg_moment = f64::from(input.links) * belt_tip_moment;
        BeltReport {
            amplification: drive.amplification(),
            centre_gear_moment: drive.centre_gear_moment(leg_moment, leg_moment),
            stage_tensions: drive.stage_tensions(drive.input_moment(leg_moment.abs())),
        }
    });
    let hinges = size_three_hinge_leg(&SfhLegSpec {
        model: &input.hinge_formula,
        prb: SU_2009,
        youngs_modulus: e,
        allowable_stress: allowable,
        length: input.length,
        link_thickness: input.thickness,
        width: input.width,
        thickness_ratio: input.hinge_thickness_ratio,
        stress_concentration: input.hinge_stress_concentration,
        design_load: TipLoad::moment(max_tip_slope),
    })?;
    Ok(GearDesignReport {
        material: material.key,
        allowable_stress: allowable,
        max_tip_slope,
        max_link_moment,
        max_ground_angle: max_pose.ground_angle,
        spread_at_max_ground_angle: max_pose.spread,
        ground_angle: input.ground_angle,
        tip_slope,
        foot_load,
        net_link_moment,
        link_utilisation: net_link_moment / max_link_moment,
        belt_tip_moment,
        allowable_weight: link.allowable_weight(
            tip_slope,
            max_link_moment,
            input.links,
            foot_share,
        )?,
        belt,
        hinge_model: input.hinge_formula.name(),
        hinges,
    })
}
