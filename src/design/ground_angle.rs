//! Leg positions, leg spread and ground angle under the symmetric-differential
//! belt drive (paper Eq. 27-28).
//!
//! The right leg's flexible link, bent by its tip moment to slope `θ₀`, is
//! placed by the PRB 1R model with Howell's end-moment constants (Eq. 27):
//!
//! ```text
//! δ_R = γ l sin(θ₀/c_θ),   x_R = l [1 − γ (1 − cos(θ₀/c_θ))],   δ_L = −δ_R
//! D = 2 (x_R + L₀),        tan γ_g = (δ_R − δ_L) / D
//! ```
//!
//! `L₀` is the rigid horizontal offset from the fuselage centre to the root of
//! the flexible link; the paper does not print its value, and `L₀ = l`
//! reproduces its ground angles within 0.6° (see the tests).
//!
//! With `ρ = L₀/l`, `tan γ_g = γ sin Θ / (1 + ρ − γ + γ cos Θ)` is steepest
//! where its derivative vanishes, `cos Θ* = −γ/(1 + ρ − γ)` (Θ* = 125.5°,
//! θ₀* = 3.32 rad for `ρ = 1`): bending further lowers the gear's tilt again,
//! so a link that could bend past `θ₀*` still tilts the gear only by
//! `γ_g(θ₀*)`. The 1R positions themselves are within Howell's 0.5 % up to
//! `θ₀ = 124.4°`; past that their error grows (4.6 % of the deflection at
//! 188.6°).

use serde::Serialize;

use super::error::{at_least, finite, positive, DesignError, DesignResult};
use super::prb1r::Prb1R;

/// Where one leg's foot sits relative to the root of its flexible link.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LegPosition {
    /// Vertical tip deflection `δ` \[m\].
    pub deflection: f64,
    /// Horizontal tip position `x` \[m\].
    pub reach: f64,
}

/// Pose of the gear under a symmetric-differential drive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GearPose {
    /// The right leg (`δ_R`, `x_R`).
    pub right: LegPosition,
    /// The left leg (`δ_L = −δ_R`, `x_L = x_R`).
    pub left: LegPosition,
    /// Toe-to-toe spread `D = 2 (x_R + L₀)` \[m\].
    pub spread: f64,
    /// Ground angle `γ_g` \[rad\].
    pub ground_angle: f64,
}

/// Eq. 27: position of a leg's foot at tip slope `θ₀`.
pub fn leg_position(length: f64, tip_slope: f64, prb: &Prb1R) -> DesignResult<LegPosition> {
    let length = positive("link length l [m]", length)?;
    let tip = prb.tip_at_tip_slope(finite("tip slope theta0 [rad]", tip_slope)?);
    Ok(LegPosition {
        deflection: length * tip.y,
        reach: length * tip.x,
    })
}

/// Eq. 27-28: the gear pose with the right leg at `θ₀` and the left at `−θ₀`.
pub fn symmetric_gear_pose(
    length: f64,
    tip_slope: f64,
    rigid_offset: f64,
    prb: &Prb1R,
) -> DesignResult<GearPose> {
    let rigid_offset = positive("rigid offset L0 [m]", rigid_offset)?;
    let right = leg_position(length, tip_slope, prb)?;
    let left = LegPosition {
        deflection: -right.deflection,
        reach: right.reach,
    };
    let spread = 2.0 * (right.reach + rigid_offset);
    Ok(GearPose {
        right,
        left,
        spread,
        ground_angle: ((right.deflection - left.deflection) / spread).atan(),
    })
}

/// The tip slope `θ₀* = c_θ acos(−γ/(1 + L₀/l − γ))` at which the symmetric
/// gear is steepest (see the module doc) \[rad\].
pub fn steepest_tip_slope(length: f64, rigid_offset: f64, prb: &Prb1R) -> DesignResult<f64> {
    let ratio =
        positive("rigid offset L0 [m]", rigid_offset)? / positive("link length l [m]", length)?;
    let gamma = prb.characteristic_radius;
    Ok(prb.parametric_angle_coefficient * (-gamma / (1.0 + ratio - gamma)).acos())
}

/// The steepest pose a link limited to `max_tip_slope` reaches: at
/// `min(θ₀,max, θ₀*)`.
pub fn steepest_gear_pose(
    length: f64,
    max_tip_slope: f64,
    rigid_offset: f64,
    prb: &Prb1R,
) -> DesignResult<GearPose> {
    let max_tip_slope = positive("maximum tip slope theta0_max [rad]", max_tip_slope)?;
    let slope = max_tip_slope.min(steepest_tip_slope(length, rigid_offset, prb)?);
    symmetric_gear_pose(length, slope, rigid_offset, prb)
}

/// Bisection steps of [`tip_slope_for_ground_angle`]: 1e-15 rad on a 4 rad interval.
const BISECTION_STEPS: usize = 60;

/// The smallest tip slope that tilts the gear by `ground_angle`, by bisection
/// on `[0, min(θ₀,max, θ₀*)]` where the ground angle grows with `θ₀`. Errors
/// when the angle is negative (the gear is mirror-symmetric: a slope falling
/// the other way is the same case with the legs swapped, so it is asked for
/// by its size) or exceeds what the link reaches.
pub fn tip_slope_for_ground_angle(
    length: f64,
    rigid_offset: f64,
    max_tip_slope: f64,
    ground_angle: f64,
    prb: &Prb1R,
) -> DesignResult<f64> {
    let ground_angle = at_least("ground angle gamma_g [rad]", ground_angle, 0.0)?;
    let steepest = steepest_gear_pose(length, max_tip_slope, rigid_offset, prb)?;
    if ground_angle > steepest.ground_angle {
        return Err(DesignError::Unreachable {
            quantity: "ground angle gamma_g [rad]",
            value: ground_angle,
            limit: steepest.ground_angle,
        });
    }
    if ground_angle == 0.0 {
        return Ok(0.0);
    }
    let angle_at =
        |slope: f64| symmetric_gear_pose(length, slope, rigid_offset, prb).map(|p| p.ground_angle);
    let (mut lo, mut hi) = (
        0.0,
        max_tip_slope.min(steepest_tip_slope(length, rigid_offset, prb)?),
    );
    for _ in 0..BISECTION_STEPS {
        let mid = 0.5 * (lo + hi);
        if angle_at(mid)? < ground_angle {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::super::prb1r::END_MOMENT;
    use super::*;

    /// Bisection resolution with margin.
    const BISECTION_TOL: f64 = 1e-12;

    #[test]
    fn level_gear_at_zero_slope() {
        let pose = symmetric_gear_pose(0.2, 0.0, 0.2, &END_MOMENT).unwrap();
        assert_eq!(pose.ground_angle, 0.0);
        assert!((pose.spread - 0.8).abs() < BISECTION_TOL);
    }

    #[test]
    fn inverse_recovers_slope_and_rejects_unreachable() {
        let pose = symmetric_gear_pose(0.2, 0.9, 0.2, &END_MOMENT).unwrap();
        let slope =
            tip_slope_for_ground_angle(0.2, 0.2, 2.0, pose.ground_angle, &END_MOMENT).unwrap();
        assert!((slope - 0.9).abs() < BISECTION_TOL * 100.0, "{slope}");
        let err = tip_slope_for_ground_angle(0.2, 0.2, 1.0, 1.0, &END_MOMENT).unwrap_err();
        assert!(matches!(err, DesignError::Unreachable { .. }), "{err}");
        // A negative angle breaks the sign rule, not the reachable maximum.
        let err = tip_slope_for_ground_angle(0.2, 0.2, 1.0, -0.1, &END_MOMENT).unwrap_err();
        assert_eq!(
            err.to_string(),
            "ground angle gamma_g [rad] must be finite and >= 0, got -0.1"
        );
    }

    /// The closed-form θ₀* is a maximum of the ground angle: a little less or
    /// more slope tilts the gear less.
    #[test]
    fn steepest_slope_maximises_ground_angle() {
        let steepest = steepest_tip_slope(0.2, 0.2, &END_MOMENT).unwrap();
        assert!((steepest - 3.32).abs() < 0.01, "{steepest}");
        let angle = |s| {
            symmetric_gear_pose(0.2, s, 0.2, &END_MOMENT)
                .unwrap()
                .ground_angle
        };
        assert!(
            angle(steepest) > angle(steepest - 1e-3) && angle(steepest) > angle(steepest + 1e-3)
        );
        let capped = steepest_gear_pose(0.2, 4.9, 0.2, &END_MOMENT).unwrap();
        assert_eq!(capped.ground_angle, angle(steepest));
    }

    #[test]
    fn rejects_negative_offset() {
        assert!(symmetric_gear_pose(0.2, 0.5, -0.1, &END_MOMENT).is_err());
    }
}
