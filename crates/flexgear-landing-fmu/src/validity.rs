//! Where FlexGearLanding's model stops being good, and the warnings that
//! say so (sent once per cause and instance through the importer's logger
//! as `fmi2Warning` in `logStatusWarning`; see [`fmi2_export::warning`] for
//! the status and why).
//!
//! - **yield**, per leg: `legR.stressRatio > 1` ([`YIELD_STRESS_RATIO`]).
//!   The plant keeps `landing.maxStressRatio`, the largest stress ratio of
//!   either leg at every accepted integrator step, so a peak between
//!   communication points is not missed; the check after each `fmi2DoStep`
//!   reads it (one comparison) and evaluates the outputs only when it has
//!   passed 1 and grown since the last check, to name the leg: the outputs
//!   are then cached for the master's `fmi2GetReal` as usual.
//!
//! The PRB chains have no validity warning of their own: neither Su (2009)
//! nor docs/LANDING.md gives a joint-angle range for the PRB 3R constants.
//! The FMU's documentation (`doc/assumptions.html`) states the PRB 3R
//! accuracy for tip loads up to the yield moment (Su 2009), so the yield
//! warning also marks the end of that range. This project verifies the
//! constants against the elastica up to a tip slope of 1.43 rad under a
//! tip force and 2.05 rad under an end moment (tests/design_prb_accuracy.rs,
//! docs/DESIGN.md §8); a default leg (l/t = 100, Ti-13) reaches its
//! allowable stress at a tip slope of 2.05 rad under a pure moment
//! (`leg.maxTipSlope`, paper Eq. 23) and earlier under a foot force.

use fmi2_export::warning::{Cause, Warnings};

use crate::fmu::Observed;

/// The stress ratio above which a leg yields \[-\].
///
/// `legR.stressRatio` is the largest bending stress of the leg's links,
/// over the root and the joints, divided by the allowable stress
/// `leg.yieldStrength / leg.safetyFactor` (docs/LANDING.md §6), so above 1
/// the links are past the allowable stress: with the default
/// `leg.safetyFactor = 1` they yield. The chain's joints are linear
/// torsion springs (an elastic beam), so a plastic leg is outside the
/// model: its stiffness, its unloading and its permanent set are wrong
/// from there on.
pub const YIELD_STRESS_RATIO: f64 = 1.0;

/// FlexGearLanding's warning causes: a leg yields (right, left).
pub const YIELD: [Cause; 2] = [Cause::new(0), Cause::new(1)];

/// The variable prefix of each leg.
const LEG_NAMES: [&str; 2] = ["legR", "legL"];

/// Whether the check needs the outputs: `landing.maxStressRatio` (held
/// over every accepted step) is past 1 and above `checked_up_to`, the
/// value at the last evaluation, while a leg is still to be reported.
pub fn needs_outputs(max_stress_ratio: f64, checked_up_to: f64, warnings: &Warnings<'_>) -> bool {
    max_stress_ratio > YIELD_STRESS_RATIO
        && max_stress_ratio > checked_up_to
        && !warnings.all_reported(&YIELD)
}

/// Reports the legs past yield in `observed`, with the allowable stress
/// `allowable` \[Pa\]. When `landing.maxStressRatio` passed 1 inside the
/// step but neither leg is past it at the communication point and none has
/// been reported, the leg with the larger stress ratio now is named, with
/// the peak.
pub fn check_legs(observed: &Observed, allowable: f64, warnings: &mut Warnings<'_>) {
    let peak = observed.landing.max_stress_ratio;
    let mut named = false;
    for leg in 0..2 {
        let o = &observed.now.legs[leg];
        if o.stress_ratio > YIELD_STRESS_RATIO {
            named = true;
            let name = LEG_NAMES[leg];
            warnings.warn(
                YIELD[leg],
                format_args!(
                    "{name} yields: {name}.stressRatio = {:.3} > {YIELD_STRESS_RATIO} \
                     ({name}.maxStress {:.1} MPa over the allowable leg.yieldStrength / \
                     leg.safetyFactor = {:.1} MPa; landing.maxStressRatio = {peak:.3}); \
                     the elastic leg model no longer holds, results from here on are not \
                     physical (warned once)",
                    o.stress_ratio,
                    o.max_stress * 1e-6,
                    allowable * 1e-6,
                ),
            );
        }
    }
    let none_reported = YIELD.iter().all(|&c| warnings.pending(c));
    if !named && none_reported {
        let [right, left] = observed.now.legs.map(|l| l.stress_ratio);
        let leg = usize::from(left > right);
        let name = LEG_NAMES[leg];
        warnings.warn(
            YIELD[leg],
            format_args!(
                "{name} yields: landing.maxStressRatio = {peak:.3} > {YIELD_STRESS_RATIO} \
                 inside the last step (now legR.stressRatio = {right:.3}, legL.stressRatio = \
                 {left:.3}; the allowable stress is leg.yieldStrength / leg.safetyFactor = \
                 {:.1} MPa); the elastic leg model no longer holds, results from here on are \
                 not physical (warned once)",
                allowable * 1e-6,
            ),
        );
    }
}
