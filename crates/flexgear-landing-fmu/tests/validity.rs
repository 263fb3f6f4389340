//! FlexGearLanding.fmu's yield warnings (`src/validity.rs`): once per leg
//! and instance as `fmi2Warning` in `logStatusWarning`, none in the default
//! landing, re-armed by `fmi2Reset`.

use flexgear::landing::{LandingParams, LandingSimulation};
use fmi2_export::types::fmi2Status;
use fmi2_testing::log_capture::LogRecord;
use fmi2_testing::session;
use FlexGearLanding::variables::vr;
use FlexGearLanding::FlexGearLandingFmu;

type Session = session::Session<FlexGearLandingFmu>;

/// The communication step \[s\] and the steps of the default experiment (5 s).
const STEP: f64 = 1e-3;
const STEPS: u32 = 5000;

/// The largest stress ratio of the default landing, from the physics core.
fn default_peak_stress_ratio() -> f64 {
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    sim.advance_to(f64::from(STEPS) * STEP).unwrap();
    sim.metrics().max_stress_ratio
}

/// Runs the default experiment; the statuses, the steps that ended with
/// each leg past yield, and the warnings (each checked to be in
/// logStatusWarning).
fn land(s: &Session) -> (Vec<fmi2Status>, [usize; 2], Vec<LogRecord>) {
    let mut statuses = Vec::new();
    let mut past = [0; 2];
    for k in 0..STEPS {
        statuses.push(s.step(f64::from(k) * STEP, STEP));
        for (leg, r) in [vr::LEG_R_STRESS_RATIO, vr::LEG_L_STRESS_RATIO]
            .into_iter()
            .enumerate()
        {
            if s.get_real(r).1 > 1.0 {
                past[leg] += 1;
            }
        }
    }
    let warnings = s.warnings();
    for w in &warnings {
        assert_eq!(w.category, "logStatusWarning", "{w:?}");
    }
    (statuses, past, warnings)
}

#[test]
fn the_default_landing_warns_of_nothing() {
    let s = Session::initialized();
    let (statuses, past, warnings) = land(&s);
    assert!(statuses.iter().all(|&st| st == fmi2Status::Ok));
    assert_eq!(past, [0, 0]);
    assert_eq!(warnings, []);
    assert!(s.get_real(vr::LANDING_MAX_STRESS_RATIO).1 < 1.0);
}

/// Initialized with the yield strength that puts the default landing's
/// peak stress ratio at 2 (the trial's 1.88 is of this order).
fn weak_legs(s: &Session, yield_strength: f64) {
    assert_eq!(
        s.set_real(vr::LEG_YIELD_STRENGTH, yield_strength),
        fmi2Status::Ok
    );
    s.initialize();
}

#[test]
fn a_yielding_leg_is_warned_once_per_leg_and_reset_rearms_it() {
    let yield_strength = 1170e6 * default_peak_stress_ratio() / 2.0;
    let s = Session::new();
    weak_legs(&s, yield_strength);
    let (statuses, past, warnings) = land(&s);
    assert!(
        past.iter().all(|&n| n > 10),
        "both legs yield at many steps: {past:?}"
    );
    assert_eq!(warnings.len(), 2, "once per leg: {warnings:?}");
    // The steps that warned (both legs may yield in the same step of a
    // level landing), by the time in the layer's prefix.
    let mut times: Vec<&str> = warnings
        .iter()
        .map(|w| w.message.split(" s: ").next().unwrap())
        .collect();
    times.dedup();
    let warned = statuses
        .iter()
        .filter(|&&st| st == fmi2Status::Warning)
        .count();
    assert_eq!(
        warned,
        times.len(),
        "fmi2Warning from the steps that warned"
    );
    assert_eq!(
        statuses.iter().filter(|&&st| st == fmi2Status::Ok).count(),
        STEPS as usize - warned,
        "fmi2OK from all others"
    );
    let mut legs: Vec<&str> = Vec::new();
    for w in &warnings {
        let m = &w.message;
        assert!(m.starts_with("fmi2DoStep at t = "), "{m}");
        let leg = if m.contains("legR yields: legR.stressRatio = 1.") {
            "legR"
        } else if m.contains("legL yields: legL.stressRatio = 1.") {
            "legL"
        } else {
            panic!("names neither leg with its ratio: {m}")
        };
        legs.push(leg);
        for part in [
            "> 1",
            "landing.maxStressRatio",
            "the elastic leg model no longer holds",
        ] {
            assert!(m.contains(part), "{m:?} lacks {part:?}");
        }
    }
    legs.sort();
    assert_eq!(legs, ["legL", "legR"]);
    assert!(s.get_real(vr::LANDING_MAX_STRESS_RATIO).1 > 1.5);

    // fmi2Reset re-arms both (and restores the start values: set again).
    assert_eq!(s.reset(), fmi2Status::Ok);
    weak_legs(&s, yield_strength);
    let (_, _, again) = land(&s);
    let messages = |w: &[LogRecord]| w.iter().map(|r| r.message.clone()).collect::<Vec<_>>();
    assert_eq!(messages(&again), messages(&warnings));
}

/// `check_legs` on constructed outputs, through a capturing logger: a leg
/// past yield at the communication point is named; a peak inside the step
/// with neither leg past 1 now names the leg with the larger ratio (once,
/// and only while no leg has been reported).
#[test]
fn the_leg_is_named_from_the_point_or_from_the_peak_inside_the_step() {
    use flexgear::landing::LandingMetrics;
    use fmi2_export::logger::{Logger, STANDARD_LOG_CATEGORIES};
    use fmi2_export::warning::{Reported, Warnings};
    use fmi2_testing::log_capture::LogCapture;
    use FlexGearLanding::fmu::Observed;
    use FlexGearLanding::validity::{check_legs, needs_outputs, YIELD};

    let capture = LogCapture::new();
    let callbacks = capture.callbacks();
    let logger = Logger::new(
        callbacks.logger,
        callbacks.component_environment,
        c"landing".to_owned(),
        STANDARD_LOG_CATEGORIES,
        false,
    );
    let observed = |right: f64, left: f64, peak: f64| {
        let mut o = Observed {
            now: Default::default(),
            landing: LandingMetrics::default(),
        };
        o.now.legs[0].stress_ratio = right;
        o.now.legs[1].stress_ratio = left;
        o.now.legs[0].max_stress = right * 200e6;
        o.now.legs[1].max_stress = left * 200e6;
        o.landing.max_stress_ratio = peak;
        o
    };
    let allowable = 200e6;

    // The peak passed 1 inside the step; now both legs are below it.
    let mut reported = Reported::default();
    let mut w = Warnings::new(&logger, &mut reported, "fmi2DoStep", 0.1);
    assert!(needs_outputs(1.3, 0.0, &w));
    check_legs(&observed(0.8, 0.9, 1.3), allowable, &mut w);
    assert!(w.sent());
    let records = capture.take();
    assert_eq!(records.len(), 1);
    let m = &records[0].message;
    assert!(
        m.starts_with("fmi2DoStep at t = 0.1 s: legL yields: landing.maxStressRatio = 1.300 > 1 inside the last step"),
        "{m}"
    );
    assert!(
        m.contains("legR.stressRatio = 0.800, legL.stressRatio = 0.900"),
        "{m}"
    );
    // The peak grows further, the right leg is past 1 now: named; the left
    // one is not repeated, and no peak message follows.
    let mut w = Warnings::new(&logger, &mut reported, "fmi2DoStep", 0.2);
    assert!(needs_outputs(1.5, 1.3, &w));
    check_legs(&observed(1.5, 1.2, 1.5), allowable, &mut w);
    let records = capture.take();
    assert_eq!(records.len(), 1, "{records:?}");
    assert!(records[0]
        .message
        .contains("legR yields: legR.stressRatio = 1.500 > 1 (legR.maxStress 300.0 MPa over the allowable leg.yieldStrength / leg.safetyFactor = 200.0 MPa; landing.maxStressRatio = 1.500)"));
    // Both reported: nothing more is needed or sent.
    let w = Warnings::new(&logger, &mut reported, "fmi2DoStep", 0.3);
    assert!(w.all_reported(&YIELD));
    assert!(!needs_outputs(2.0, 1.5, &w));
    // Below yield, or not grown since the last evaluation: no evaluation.
    let mut fresh = Reported::default();
    let w = Warnings::new(&logger, &mut fresh, "fmi2DoStep", 0.0);
    assert!(!needs_outputs(0.99, 0.0, &w));
    assert!(!needs_outputs(1.2, 1.2, &w));
    assert!(capture.take().is_empty());
}
