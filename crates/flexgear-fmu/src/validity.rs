//! Where FlexGear's model stops being good, and the warnings that say so
//! (sent once per cause and instance through the importer's logger as
//! `fmi2Warning` in `logStatusWarning`; see [`fmi2_export::warning`] for
//! the status and why).
//!
//! Checked after `fmi2ExitInitializationMode` (the initial state) and after
//! every completed `fmi2DoStep`: the state at the communication point and,
//! for a step longer than the integrator's, the states inside it where a
//! limit was passed furthest ([`StepPeaks`]), so a leg that yields and
//! springs back between two communication points is still reported. Per
//! leg:
//!
//! - **yield**: `legR.stressRatio > 1` ([`YIELD_STRESS_RATIO`]);
//! - **Ritz range**: `|legR.tipDeflection| / leg.length >`
//!   [`RITZ_MAX_TIP_DEFLECTION_RATIO`].
//!
//! The checks read the four leg coordinates and a few section constants:
//! no plant evaluation, no allocation until a warning is sent.

use flexgear::model::leg::Section;
use flexgear::model::outputs::LegOutputs;
use flexgear::model::Coordinates;
use fmi2_export::warning::{Cause, Warnings};

/// The stress ratio above which a leg yields \[-\].
///
/// `legR.stressRatio` is the root bending stress over the allowable stress
/// `leg.yieldStrength / leg.safetyFactor` (docs/MODEL.md §7), so above 1
/// the surface of the link is past the allowable stress: with the default
/// `leg.safetyFactor = 1` the material yields. The model's beams are
/// linear-elastic (Euler-Bernoulli, docs/MODEL.md §2), so a plastic leg is
/// outside it: the stiffness, the unloading path and the permanent set are
/// all wrong from there on.
pub const YIELD_STRESS_RATIO: f64 = 1.0;

/// The largest tip deflection, as a fraction of the leg length, for which
/// the Ritz leg stays within [`RITZ_DEFLECTION_ERROR`] of the exact
/// large-deflection beam \[-\].
///
/// Derivation (checked by `tests/validity.rs` against the elastica of
/// `flexgear::design::elastica`, so it cannot drift): the leg is a linear
/// (small-deflection) Euler-Bernoulli beam in the floating frame with the
/// two-term Ritz basis `(x/l)², (x/l)³`. Under a tip force the linear
/// beam's static shape is a cubic, under an end moment a parabola: the
/// basis holds both exactly, so the Ritz error against the exact beam is
/// all the linear theory's. Against the elastica (Euler's large-deflection
/// cantilever), a transverse tip force of index `α² = F l²/(E I)` deflects
/// the linear beam by `α²/3 · l`, the elastica less; the linear tip
/// deflection is 1 % too large at `α² = 0.297`, i.e. a tip deflection of
/// `0.099 l` (tip slope 0.149 rad = 8.5°). An end moment of the same
/// linear tip deflection is only 0.33 % off, so the tip force sets the
/// limit.
/// The error grows as the square of the deflection: 4 % at `0.2 l`, 10 %
/// at `0.33 l`. Hence 0.1 (0.099 rounded): "deflections within 10 % of the length", the
/// range in which the linear beam is good to 1 %, the order of the
/// model's other approximations (the Ritz `ω₁` is 0.5 % high,
/// docs/MODEL.md §5).
pub const RITZ_MAX_TIP_DEFLECTION_RATIO: f64 = 0.1;

/// The error of the linear beam's tip deflection against the elastica that
/// [`RITZ_MAX_TIP_DEFLECTION_RATIO`] allows \[-\] (1 %).
pub const RITZ_DEFLECTION_ERROR: f64 = 0.01;

/// FlexGear's warning causes, per leg (right, left).
pub const YIELD: [Cause; 2] = [Cause::new(0), Cause::new(1)];
/// See [`YIELD`].
pub const RITZ_RANGE: [Cause; 2] = [Cause::new(2), Cause::new(3)];

/// The variable prefix of each leg.
const LEG_NAMES: [&str; 2] = ["legR", "legL"];

/// Where, inside one `fmi2DoStep`, each cause went furthest past its limit:
/// the states at the ends of the integrator's steps before the
/// communication point ([`StepPeaks::observe`]), reported with it
/// ([`StepPeaks::report`]). Nothing is kept while every limit holds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepPeaks {
    /// Per cause, in the order yield right, yield left, Ritz right, Ritz
    /// left: how far past the limit (the stress ratio or the tip deflection
    /// over the length) and the state there.
    peaks: [Option<Peak>; 4],
}

/// A state past a limit: how far past, and the state at time `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Peak {
    excess: f64,
    t: f64,
    q: Coordinates,
    qd: Coordinates,
}

impl StepPeaks {
    /// Keeps the state `(q, q̇)` at `t` for each cause it passes further
    /// than any state since the last [`StepPeaks::report`].
    pub fn observe(&mut self, section: &Section, t: f64, q: &Coordinates, qd: &Coordinates) {
        for leg in 0..2 {
            let o = LegOutputs::of(section, q, qd, leg);
            let excess = [
                (leg, o.stress_ratio - YIELD_STRESS_RATIO),
                (
                    2 + leg,
                    o.tip_deflection.abs() / section.length - RITZ_MAX_TIP_DEFLECTION_RATIO,
                ),
            ];
            for (cause, by) in excess {
                let slot = &mut self.peaks[cause];
                if by > 0.0 && slot.is_none_or(|furthest| by > furthest.excess) {
                    *slot = Some(Peak {
                        excess: by,
                        t,
                        q: *q,
                        qd: *qd,
                    });
                }
            }
        }
    }

    /// Reports the causes the kept states pass ([`check_legs`]; each cause
    /// is still sent once per instance) and forgets them.
    pub fn report(&mut self, section: &Section, warnings: &mut Warnings<'_>) {
        for peak in self.peaks.iter().flatten() {
            check_legs(section, &peak.q, &peak.qd, Some(peak.t), warnings);
        }
        self.clear();
    }

    /// Forgets the kept states (reading only the four tags while none is
    /// kept, as in every step of a run within the limits).
    pub fn clear(&mut self) {
        if self.peaks.iter().any(Option::is_some) {
            *self = StepPeaks::default();
        }
    }
}

/// Reports every cause that holds for the legs of `section` at `(q, q̇)`
/// (the layer's prefix names the call and the time: an initial state is
/// reported by `fmi2ExitInitializationMode at t = ...`); `inside`: the
/// state is at that time inside the step, which the message then says.
pub fn check_legs(
    section: &Section,
    q: &Coordinates,
    qd: &Coordinates,
    inside: Option<f64>,
    warnings: &mut Warnings<'_>,
) {
    let inside = Inside(inside);
    for leg in 0..2 {
        if !(warnings.pending(YIELD[leg]) || warnings.pending(RITZ_RANGE[leg])) {
            continue;
        }
        let o = LegOutputs::of(section, q, qd, leg);
        let name = LEG_NAMES[leg];
        if o.stress_ratio > YIELD_STRESS_RATIO {
            warnings.warn(
                YIELD[leg],
                format_args!(
                    "{name} yields{inside}: {name}.stressRatio = {:.3} > {YIELD_STRESS_RATIO} \
                     (root stress {:.1} MPa over the allowable leg.yieldStrength / \
                     leg.safetyFactor = {:.1} MPa); the elastic beam model no longer holds, \
                     results from here on are not physical (warned once)",
                    o.stress_ratio,
                    o.root_stress * 1e-6,
                    section.allowable_stress * 1e-6,
                ),
            );
        }
        let ratio = o.tip_deflection.abs() / section.length;
        if ratio > RITZ_MAX_TIP_DEFLECTION_RATIO {
            warnings.warn(
                RITZ_RANGE[leg],
                format_args!(
                    "{name} leaves the range of the Ritz beam model{inside}: {name}.tipDeflection = \
                     {:.1} mm is {:.3} of leg.length = {:.1} mm, beyond {RITZ_MAX_TIP_DEFLECTION_RATIO} \
                     where the linear (small-deflection) beam is {:.0} % off the exact large-deflection \
                     elastica; the error grows with the square of the deflection (4 % at 0.2, 10 % at \
                     0.33), so results are not accurate from here on (warned once)",
                    o.tip_deflection * 1e3,
                    ratio,
                    section.length * 1e3,
                    RITZ_DEFLECTION_ERROR * 100.0,
                ),
            );
        }
    }
}

/// `" at t = 0.012345 s, inside the step"` (to the microsecond) for a
/// state inside a step, nothing for the state at the call's own time.
struct Inside(Option<f64>);

impl std::fmt::Display for Inside {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.0 {
            Some(t) => write!(f, " at t = {t:.6} s, inside the step"),
            None => Ok(()),
        }
    }
}
