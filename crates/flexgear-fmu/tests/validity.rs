//! FlexGear.fmu's validity warnings (`src/validity.rs`): each cause sent
//! once per instance as `fmi2Warning` in `logStatusWarning`, none in the
//! default run, re-armed by `fmi2Reset`; and the Ritz-range threshold
//! checked against the exact elastica.

use std::f64::consts::FRAC_PI_2;

use flexgear::design::elastica::solve_elastica;
use flexgear::design::tip::TipLoad;
use flexgear::model::Params;
use flexgear::simulation::Simulation;
use fmi2_export::types::fmi2Status;
use fmi2_testing::log_capture::LogRecord;
use fmi2_testing::session;
use FlexGear::validity::{RITZ_DEFLECTION_ERROR, RITZ_MAX_TIP_DEFLECTION_RATIO};
use FlexGear::variables::vr;
use FlexGear::FlexGearFmu;

type Session = session::Session<FlexGearFmu>;

/// Relative error of the linear (Ritz) tip deflection `α²/3` against the
/// elastica under a transverse tip force of index `α²`.
fn linear_error_under_tip_force(alpha2: f64) -> f64 {
    let exact = solve_elastica(&TipLoad::force(alpha2, FRAC_PI_2))
        .unwrap()
        .tip;
    (alpha2 / 3.0) / exact.y - 1.0
}

/// The same under an end moment of index `β` (linear `β/2`, exact arc).
fn linear_error_under_end_moment(beta: f64) -> f64 {
    let exact = solve_elastica(&TipLoad::moment(beta)).unwrap().tip;
    (beta / 2.0) / exact.y - 1.0
}

/// The documented derivation of `RITZ_MAX_TIP_DEFLECTION_RATIO`: the tip
/// deflection at which the linear beam is `RITZ_DEFLECTION_ERROR` (1 %)
/// off the elastica under a tip force, found by bisection (0.099), is the
/// constant rounded to one digit (within 2 %); an end moment is milder there; and the error growth the
/// warning message quotes (4 % at 0.2, 10 % at 0.33) holds.
#[test]
fn the_ritz_range_is_where_the_linear_beam_is_within_one_percent_of_the_elastica() {
    let (mut low, mut high) = (0.01, 1.0);
    assert!(linear_error_under_tip_force(low) < RITZ_DEFLECTION_ERROR);
    assert!(linear_error_under_tip_force(high) > RITZ_DEFLECTION_ERROR);
    for _ in 0..40 {
        let mid = 0.5 * (low + high);
        if linear_error_under_tip_force(mid) < RITZ_DEFLECTION_ERROR {
            low = mid;
        } else {
            high = mid;
        }
    }
    let deflection_at_one_percent = low / 3.0;
    println!(
        "linear beam 1 % off the elastica at alpha^2 = {low:.4}: tip deflection {deflection_at_one_percent:.4} l, tip slope {:.4} rad",
        low / 2.0
    );
    assert!(
        (RITZ_MAX_TIP_DEFLECTION_RATIO / deflection_at_one_percent - 1.0).abs() < 0.02,
        "RITZ_MAX_TIP_DEFLECTION_RATIO = {RITZ_MAX_TIP_DEFLECTION_RATIO} drifted from {deflection_at_one_percent}"
    );
    // An end moment with the same linear tip deflection (β/2 = 0.1).
    let moment = linear_error_under_end_moment(2.0 * RITZ_MAX_TIP_DEFLECTION_RATIO);
    println!("end moment at the threshold: {:.3} %", 100.0 * moment);
    assert!(
        moment > 0.0 && moment < 0.5 * RITZ_DEFLECTION_ERROR,
        "{moment}"
    );
    for (deflection, percent) in [(0.2, 4.0), (1.0 / 3.0, 10.0)] {
        let error = 100.0 * linear_error_under_tip_force(3.0 * deflection);
        assert!(
            (error / percent - 1.0).abs() < 0.1,
            "{error} % at {deflection}"
        );
    }
}

fn warnings_of(s: &Session) -> Vec<LogRecord> {
    let w = s.warnings();
    for r in &w {
        assert_eq!(r.category, "logStatusWarning", "{r:?}");
    }
    w
}

#[test]
fn the_default_run_warns_of_nothing_in_either_variant() {
    for nonlinear in [true, false] {
        let s = Session::new();
        assert_eq!(s.set_boolean(vr::NONLINEAR, nonlinear), fmi2Status::Ok);
        s.initialize();
        // The default experiment, 20 s, in 10 ms steps.
        for k in 0..2000u32 {
            assert_eq!(s.step(f64::from(k) * 1e-2, 1e-2), fmi2Status::Ok);
        }
        assert_eq!(warnings_of(&s), [], "nonlinear = {nonlinear}");
    }
}

/// The cause a FlexGear warning reports: its leg and kind (without the
/// time of a state inside the step).
fn cause(record: &LogRecord) -> String {
    let m = &record.message;
    let body = &m[m.find(": ").expect("the layer's prefix") + 2..];
    let cause = body.split(':').next().unwrap();
    cause.split(" at t = ").next().unwrap().to_owned()
}

/// The trial's case: a 0.2 m initial deflection of the 0.25 m leg. It is
/// outside the Ritz range from the start, and the leg, released, swings
/// past yield at once (the trial's stress ratio 1.88) and throws the other
/// leg out of range: each cause is sent once, however long it lasts.
#[test]
fn a_large_initial_deflection_is_warned_once_at_initialization() {
    let s = Session::new();
    assert_eq!(s.set_real(vr::INIT_LEG_R_Q1, 0.2), fmi2Status::Ok);
    assert_eq!(s.set_real(vr::INIT_LEG_R_Q2, 0.0), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Warning, "the call that warned");
    let w = warnings_of(&s);
    assert_eq!(w.len(), 1, "{w:?}");
    let m = &w[0].message;
    for part in [
        "fmi2ExitInitializationMode at t = 0 s",
        "legR leaves the range of the Ritz beam model",
        "legR.tipDeflection = 200.0 mm is 0.800 of leg.length = 250.0 mm",
        "beyond 0.1",
        "1 % off the exact large-deflection elastica",
    ] {
        assert!(m.contains(part), "{m:?} lacks {part:?}");
    }
    let mut out_of_range = [0usize; 2];
    let mut yielded = [0usize; 2];
    let mut statuses = Vec::new();
    for k in 0..1000u32 {
        statuses.push(s.step(f64::from(k) * 1e-3, 1e-3));
        for leg in 0..2 {
            let (deflection, ratio) = if leg == 0 {
                (vr::LEG_R_TIP_DEFLECTION, vr::LEG_R_STRESS_RATIO)
            } else {
                (vr::LEG_L_TIP_DEFLECTION, vr::LEG_L_STRESS_RATIO)
            };
            if s.get_real(deflection).1.abs() / 0.25 > RITZ_MAX_TIP_DEFLECTION_RATIO {
                out_of_range[leg] += 1;
            }
            if s.get_real(ratio).1 > 1.0 {
                yielded[leg] += 1;
            }
        }
    }
    assert!(
        out_of_range[0] > 100,
        "many steps out of range: {out_of_range:?}"
    );
    assert!(yielded[0] >= 5, "several steps past yield: {yielded:?}");
    let later = warnings_of(&s);
    let causes: Vec<String> = later.iter().map(cause).collect();
    println!("{causes:?}");
    assert!(
        !causes.iter().any(|c| c.starts_with("legR leaves")),
        "the initial cause is not sent again: {causes:?}"
    );
    assert!(causes.iter().any(|c| c == "legR yields"), "{causes:?}");
    let mut unique = causes.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), causes.len(), "each cause once: {causes:?}");
    assert_eq!(
        statuses
            .iter()
            .filter(|&&st| st == fmi2Status::Warning)
            .count(),
        later.len(),
        "fmi2Warning exactly from the steps that sent one"
    );
    assert!(statuses
        .iter()
        .all(|&st| st == fmi2Status::Ok || st == fmi2Status::Warning));
}

/// The largest root stress of the default run started with straight legs,
/// from the physics core \[Pa\].
fn largest_root_stress_from_straight_legs() -> f64 {
    let mut params = Params::default();
    params.init.leg_r = [0.0, 0.0];
    params.init.leg_l = [0.0, 0.0];
    let mut sim = Simulation::new(params, 0.0).unwrap();
    let mut largest = 0.0f64;
    for k in 1..=3000 {
        sim.advance_to(f64::from(k) * 1e-3).unwrap();
        let o = sim.outputs().unwrap();
        largest = largest.max(o.legs[0].root_stress.max(o.legs[1].root_stress));
    }
    largest
}

/// A session started from straight legs whose yield strength is half the
/// largest root stress of its first 3 s, so the stress ratio passes 1 at
/// many steps (and peaks near 2, the trial's 1.88).
fn yielding_session(yield_strength: f64) -> Session {
    let s = Session::new();
    set_yielding(&s, yield_strength);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(
        s.exit(),
        fmi2Status::Ok,
        "straight legs: no stress at the start"
    );
    s
}

/// Straight legs and `yield_strength`, set before initialization.
fn set_yielding(s: &Session, yield_strength: f64) {
    for r in [
        vr::INIT_LEG_R_Q1,
        vr::INIT_LEG_R_Q2,
        vr::INIT_LEG_L_Q1,
        vr::INIT_LEG_L_Q2,
    ] {
        assert_eq!(s.set_real(r, 0.0), fmi2Status::Ok);
    }
    assert_eq!(
        s.set_real(vr::LEG_YIELD_STRENGTH, yield_strength),
        fmi2Status::Ok
    );
}

/// Runs 3 s; returns how many steps ended with each leg past yield, and
/// the warnings.
fn run_yielding(s: &Session) -> ([usize; 2], Vec<LogRecord>, Vec<fmi2Status>) {
    let mut past = [0; 2];
    let mut statuses = Vec::new();
    for k in 0..3000u32 {
        statuses.push(s.step(f64::from(k) * 1e-3, 1e-3));
        for (leg, r) in [vr::LEG_R_STRESS_RATIO, vr::LEG_L_STRESS_RATIO]
            .into_iter()
            .enumerate()
        {
            if s.get_real(r).1 > 1.0 {
                past[leg] += 1;
            }
        }
    }
    (past, warnings_of(s), statuses)
}

#[test]
fn a_yielding_leg_is_warned_once_per_leg_and_reset_rearms_it() {
    let yield_strength = 0.5 * largest_root_stress_from_straight_legs();
    let s = yielding_session(yield_strength);
    let (past, w, statuses) = run_yielding(&s);
    assert!(
        past.iter().all(|&n| n > 10),
        "both legs past yield at many steps: {past:?}"
    );
    assert_eq!(w.len(), 2, "once per leg: {w:?}");
    assert_eq!(
        statuses
            .iter()
            .filter(|&&st| st == fmi2Status::Warning)
            .count(),
        2,
        "fmi2Warning from the two steps that warned"
    );
    assert!(statuses
        .iter()
        .all(|&st| st == fmi2Status::Ok || st == fmi2Status::Warning));
    for (record, leg) in w.iter().zip(["legR", "legL"]) {
        let m = &record.message;
        assert!(m.starts_with("fmi2DoStep at t = "), "{m}");
        for part in [
            format!("{leg} yields: {leg}.stressRatio = 1."),
            "> 1".to_owned(),
            "the elastic beam model no longer holds".to_owned(),
        ] {
            assert!(m.contains(&part), "{m:?} lacks {part:?}");
        }
    }
    // fmi2Reset re-arms both causes (the parameters are set again: reset
    // restores the start values).
    assert_eq!(s.reset(), fmi2Status::Ok);
    assert_eq!(warnings_of(&s), []);
    set_yielding(&s, yield_strength);
    s.initialize();
    let (_, again, _) = run_yielding(&s);
    let messages = |w: &[LogRecord]| w.iter().map(|r| r.message.clone()).collect::<Vec<_>>();
    assert_eq!(
        messages(&again),
        messages(&w),
        "the same two warnings after fmi2Reset"
    );
}

/// A time when both legs are back below yield after having passed it, on
/// the yielding run of [`yielding_session`] (the physics core in 1-ms
/// steps) \[s\].
fn back_below_yield(yield_strength: f64) -> f64 {
    let mut params = Params::default();
    params.init.leg_r = [0.0, 0.0];
    params.init.leg_l = [0.0, 0.0];
    params.leg.yield_strength = yield_strength;
    let mut sim = Simulation::new(params, 0.0).unwrap();
    let mut passed = false;
    for k in 1..=3000 {
        let t = f64::from(k) * 1e-3;
        sim.advance_to(t).unwrap();
        let ratios = sim.outputs().unwrap().legs.map(|l| l.stress_ratio);
        passed |= ratios.iter().any(|&r| r > 1.0);
        if passed && ratios.iter().all(|&r| r < 0.5) {
            return t;
        }
    }
    panic!("the yielding run never fell back below half the yield stress");
}

/// One long `fmi2DoStep` across a yield, ending with both legs back below
/// it: the check at the communication point alone would see nothing; the
/// states inside the step are checked too, and the warning says when.
#[test]
fn a_yield_inside_a_long_step_is_warned() {
    let yield_strength = 0.5 * largest_root_stress_from_straight_legs();
    let end = back_below_yield(yield_strength);
    let s = yielding_session(yield_strength);
    assert_eq!(s.step(0.0, end), fmi2Status::Warning);
    for r in [vr::LEG_R_STRESS_RATIO, vr::LEG_L_STRESS_RATIO] {
        assert!(
            s.get_real(r).1 < 0.5,
            "below yield at the communication point"
        );
    }
    let w = warnings_of(&s);
    assert!(!w.is_empty(), "the yield inside the step is reported");
    for record in &w {
        let m = &record.message;
        // The layer's prefix names the instance time, the step's end.
        assert!(
            m.starts_with(&format!("fmi2DoStep at t = {end} s: ")),
            "{m}"
        );
        assert!(m.contains(" yields at t = "), "{m}");
        assert!(m.contains(" s, inside the step: "), "{m}");
        let inside: f64 = m
            .split(" yields at t = ")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(inside > 0.0 && inside < end, "{inside} inside (0, {end})");
    }
}
