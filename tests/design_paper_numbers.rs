//! The paper's numbers (§4.6, Fig. 22a) at l/t = 100, S.F. = 1, L₀ = l.

mod design_support;

use design_support::{paper_gear, LENGTH, THICKNESS};
use flexgear::design::materials::material;
use flexgear::design::{max_ground_angle, max_tip_slope};

/// The issue quotes the tip slopes to 0.01 rad; half a unit of that rounding.
const TIP_SLOPE_ROUNDING: f64 = 0.005;
/// The spec's acceptance band on the ground angle (L₀ is not printed in the paper).
const GROUND_ANGLE_BAND_DEG: f64 = 0.6;

/// `θ₀,max` and `γ_g,max` [rad] of material `key` at the file's sizes, S.F. = 1, L₀ = l.
fn slope_and_ground_angle(key: &str) -> (f64, f64) {
    let m = material(key).unwrap();
    let slope = max_tip_slope(m.youngs_modulus, m.yield_strength, 1.0, LENGTH, THICKNESS).unwrap();
    let angle = max_ground_angle(
        m.youngs_modulus,
        m.yield_strength,
        1.0,
        LENGTH,
        THICKNESS,
        None,
    )
    .unwrap();
    (slope, angle)
}

#[test]
fn ti13_tip_slope_and_ground_angle() {
    let (slope, angle) = slope_and_ground_angle("ti13");
    let angle = angle.to_degrees();
    println!("Ti-13: theta0_max = {slope:.4} rad (paper 2.05), ground angle {angle:.3} deg (paper 26.57, residual {:+.3})", angle - 26.57);
    assert!((slope - 2.05).abs() <= TIP_SLOPE_ROUNDING, "{slope}");
    assert!((angle - 26.57).abs() <= GROUND_ANGLE_BAND_DEG, "{angle}");
}

#[test]
fn al7075_tip_slope_and_ground_angle() {
    let (slope, angle) = slope_and_ground_angle("al7075");
    let angle = angle.to_degrees();
    println!("Al 7075: theta0_max = {slope:.4} rad (paper 1.40), ground angle {angle:.3} deg (paper 19, residual {:+.3})", angle - 19.0);
    assert!((slope - 1.40).abs() <= TIP_SLOPE_ROUNDING, "{slope}");
    assert!((angle - 19.0).abs() <= GROUND_ANGLE_BAND_DEG, "{angle}");
}

/// An explicit L₀ equal to l must give the default; a longer offset flattens the gear.
#[test]
fn rigid_offset_default_is_link_length() {
    let m = material("ti13").unwrap();
    let ground = |offset| {
        max_ground_angle(
            m.youngs_modulus,
            m.yield_strength,
            1.0,
            LENGTH,
            THICKNESS,
            offset,
        )
        .unwrap()
    };
    assert_eq!(ground(None), ground(Some(LENGTH)));
    assert!(ground(Some(2.0 * LENGTH)) < ground(None));
}

/// The safety factor divides the slope (Eq. 23 is linear in σ_allow).
#[test]
fn safety_factor_scales_tip_slope() {
    let m = material("al7075").unwrap();
    let one = max_tip_slope(m.youngs_modulus, m.yield_strength, 1.0, LENGTH, THICKNESS).unwrap();
    let two = max_tip_slope(m.youngs_modulus, m.yield_strength, 2.0, LENGTH, THICKNESS).unwrap();
    assert!((one / two - 2.0).abs() < 1e-12);
}

/// Steps of the tip-slope scan that finds the steepest pose by brute force.
const SCAN_STEPS: usize = 4000;
/// The scan's resolution in ground angle: the pose is flat at its peak, so a
/// slope step of ~1e-3 rad changes the angle by far less than this.
const SCAN_RESOLUTION: f64 = 1e-6;

/// A link that may bend past the steepest pose (polypropylene at l/t = 100
/// allows 7 rad) stands at most on the peak of the ground angle over the tip
/// slope, not on the flatter pose at its full slope; a stiff one (Ti-13) is
/// limited by its stress. Both agree with the design report's limits.
#[test]
fn max_ground_angle_is_the_peak_of_the_pose() {
    use flexgear::design::ground_angle::symmetric_gear_pose;
    use flexgear::design::prb1r::END_MOMENT;
    use flexgear::design::report::gear_limits;
    for key in ["polypropylene", "ti13"] {
        let (slope, angle) = slope_and_ground_angle(key);
        let scanned = (1..=SCAN_STEPS)
            .map(|k| slope * k as f64 / SCAN_STEPS as f64)
            .map(|s| {
                symmetric_gear_pose(LENGTH, s, LENGTH, &END_MOMENT)
                    .unwrap()
                    .ground_angle
            })
            .fold(f64::NEG_INFINITY, f64::max);
        println!(
            "{key}: theta0_max {slope:.3} rad, max ground angle {:.3} deg, scanned {:.3} deg",
            angle.to_degrees(),
            scanned.to_degrees()
        );
        assert!(
            (angle - scanned).abs() <= SCAN_RESOLUTION,
            "{key}: {angle} against {scanned}"
        );
        // gear_limits reads the material, sizes and offset only.
        let limits = gear_limits(&paper_gear(key)).unwrap();
        assert_eq!(angle, limits.max_ground_angle());
    }
}
