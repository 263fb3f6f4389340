//! Sizing the three circular flexure hinges of a three-series-flexure-hinge
//! (3SFH) leg (paper §4.8, after Su 2009).
//!
//! The continuous link of length `l`, section `w × t`, is replaced by the PRB
//! 3R chain of [`super::prb3r`]: three hinges whose rotational stiffnesses
//! must be `k_i = k̄_i E I/l`. Each hinge is cut into the link's width `w` at a
//! chosen ratio `t/R` inside the paper's range 0.2-0.8 (Kabganian & Hashemi
//! 2024) and its neck thickness is solved from the hinge model
//! ([`super::flexure_hinge::size_hinge`]).
//!
//! Stress check: under the design tip load the 3R statics give the pin
//! angles `Θ_i`, the hinge moments `M_i = k_i Θ_i` and the neck stress
//! `σ_i = K_t · 6 M_i/(w t_i²)`, with `K_t` the notch's stress-concentration
//! factor in bending (read from Peterson's charts for the notch geometry;
//! 1 gives the nominal stress). A hinge passes when `σ_i ≤ σ_allow`; its
//! rotation capacity is `Θ_i,max = σ_allow w t_i²/(6 K_t k_i)`.
//!
//! Under a pure end moment every hinge carries the link's whole moment, so
//! `σ_i/σ_link = (t/t_i)²`. Since `k_i ∝ E w t³/l` while a hinge's stiffness
//! is `∝ E w t_i²`, `t_i/t ∝ √(t/l)`: for a slender link the hinges are much
//! thinner than the link (0.23 t at l/t = 100, t/R = 0.5) and a 3SFH leg as
//! stiff as the link is overstressed about 18 times at the link's limit
//! moment. The check reports that honestly; wider hinges (a larger `w`) or a
//! lower design moment are the ways out.

use serde::Serialize;

use super::error::{at_least, in_range, positive, DesignResult};
use super::flexure_hinge::{size_hinge, CircularHinge, HingeStiffnessModel};
use super::prb3r::Prb3R;
use super::tip::TipLoad;
use super::tip_slope::second_moment_of_area;

/// The paper's design range of `t/R` (Kabganian & Hashemi 2024, §4.7).
pub const DESIGN_THICKNESS_RATIO_RANGE: (f64, f64) = (0.2, 0.8);

/// Smallest notch stress-concentration factor: `K_t` is the peak stress over
/// the nominal `6 M/(w t²)`, and a notch never lowers the peak below the
/// nominal (Peterson's charts start at 1).
pub const MIN_STRESS_CONCENTRATION: f64 = 1.0;

/// What a 3SFH leg must do.
pub struct SfhLegSpec<'a> {
    /// Hinge stiffness model used for sizing.
    pub model: &'a dyn HingeStiffnessModel,
    /// PRB 3R constants.
    pub prb: Prb3R,
    /// Young's modulus `E` \[Pa\].
    pub youngs_modulus: f64,
    /// Allowable stress `σ_allow` \[Pa\].
    pub allowable_stress: f64,
    /// Link length `l` \[m\].
    pub length: f64,
    /// Thickness `t` of the continuous link being replaced \[m\].
    pub link_thickness: f64,
    /// Width `w` of link and hinges \[m\].
    pub width: f64,
    /// Chosen hinge ratio `t/R` [-].
    pub thickness_ratio: f64,
    /// Notch stress-concentration factor `K_t ≥ 1` [-].
    pub stress_concentration: f64,
    /// Design tip load (nondimensional, on the continuous link's `E I` and `l`).
    pub design_load: TipLoad,
}

/// One sized hinge with its stress check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SizedHinge {
    /// Geometry.
    pub hinge: CircularHinge,
    /// Required stiffness `k_i` [N m/rad].
    pub target_stiffness: f64,
    /// Stiffness of the sized geometry under the model [N m/rad].
    pub stiffness: f64,
    /// Rotation `Θ_i` under the design load \[rad\].
    pub rotation: f64,
    /// Hinge moment `M_i` under the design load [N m].
    pub moment: f64,
    /// Peak neck stress `σ_i` \[Pa\].
    pub stress: f64,
    /// `σ_i / σ_allow` [-] (≤ 1 passes).
    pub utilisation: f64,
    /// Rotation capacity `Θ_i,max` \[rad\].
    pub max_rotation: f64,
}

/// Sizes and checks the three hinges.
pub fn size_three_hinge_leg(spec: &SfhLegSpec) -> DesignResult<[SizedHinge; 3]> {
    let (min, max) = DESIGN_THICKNESS_RATIO_RANGE;
    in_range("hinge ratio t/R [-]", spec.thickness_ratio, min, max)?;
    let e = positive("Young's modulus E [Pa]", spec.youngs_modulus)?;
    let allowable = positive("allowable stress sigma_allow [Pa]", spec.allowable_stress)?;
    let length = positive("link length l [m]", spec.length)?;
    at_least(
        "stress concentration K_t [-]",
        spec.stress_concentration,
        MIN_STRESS_CONCENTRATION,
    )?;
    let bending_stiffness = e * second_moment_of_area(spec.width, spec.link_thickness)?;
    let solution = spec.prb.solve(&spec.design_load)?;
    let targets = spec.prb.spring_stiffnesses(bending_stiffness, length);
    let size = |index: usize| -> DesignResult<SizedHinge> {
        let target = targets[index];
        let rotation = solution.pin_angles[index];
        let hinge = size_hinge(spec.model, target, e, spec.width, spec.thickness_ratio)?;
        let section = hinge.width * hinge.thickness * hinge.thickness / 6.0;
        let moment = target * rotation;
        let stress = spec.stress_concentration * moment.abs() / section;
        Ok(SizedHinge {
            hinge,
            target_stiffness: target,
            stiffness: spec.model.stiffness(&hinge, e)?,
            rotation,
            moment,
            stress,
            utilisation: stress / allowable,
            max_rotation: allowable * section / (spec.stress_concentration * target),
        })
    };
    Ok([size(0)?, size(1)?, size(2)?])
}
