//! FlexGearLanding.fmu in process: its variable table and its behaviour
//! behind the generic C entry points (the functions the exported `fmi2*`
//! symbols call).

use flexgear::landing::{LandingParams, LandingSimulation};
use fmi2_export::types::fmi2Status;
use fmi2_export::variable::*;
use fmi2_testing::counting_allocator::allocations;
use fmi2_testing::session;
use FlexGearLanding::variables::{vr, MODEL_INFO, VARIABLES};
use FlexGearLanding::FlexGearLandingFmu;

fmi2_testing::install_counting_allocator!();

type Session = session::Session<FlexGearLandingFmu>;

/// The importer's communication step \[s\] (the default experiment's).
const STEP: f64 = 1e-3;

/// Advances communication points `from..to` (in steps of [`STEP`]) and
/// returns the fuselage height at the end.
fn run(s: &Session, from: u32, to: u32) -> f64 {
    for k in from..to {
        assert_eq!(
            s.step(f64::from(k) * STEP, STEP),
            fmi2Status::Ok,
            "{}",
            s.last_error()
        );
    }
    s.get_real(vr::FUSELAGE_Y).1
}

#[test]
fn the_table_follows_fmi_2_and_its_blocks() {
    fmi2_testing::table_checks::check_table(
        &MODEL_INFO,
        &[
            (0, Causality::Parameter),
            (200, Causality::Input),
            (300, Causality::Output),
            (500, Causality::CalculatedParameter),
        ],
    );
}

/// docs/LANDING.md §6-§7 names, the contract of other people's systems.
#[test]
fn the_contract_names_of_landing_md_are_all_there() {
    let names: Vec<_> = VARIABLES.iter().map(|v| v.name).collect();
    let mut required = vec![
        "leg.chain",
        "leg.joints",
        "foot.mass",
        "foot.radius",
        "contact.stiffness",
        "contact.damping",
        "contact.transitionDepth",
        "friction.static",
        "friction.coulomb",
        "friction.stribeckVelocity",
        "friction.sigma0",
        "friction.sigma1",
        "friction.sigma2",
        "vehicle.thrustRatio",
        "controller.enabled",
        "controller.engage",
        "controller.rampTime",
        "model.holdFuselage",
        "init.clearance",
        "init.sinkRate",
        "init.lateralVelocity",
        "init.offset",
        "init.roll",
        "init.rollRate",
        "reference.source",
        "deck.x",
        "deck.y",
        "deck.roll",
        "deck.xRate",
        "deck.yRate",
        "deck.rollRate",
        "deck.rollAcceleration",
        "vehicle.thrust",
        "vehicle.lateralForce",
        "vehicle.torque",
        "reference.roll",
        "reference.rollRate",
        "reference.rollAcceleration",
        "fuselage.rollRelativeToDeck",
        "fuselage.deckClearance",
        "stability.margin",
        "gear.force.x",
        "gear.force.y",
        "gear.torque",
        "actuator.tipMoment",
        "control.torque",
        "control.error",
        "energy.kinetic",
        "energy.potential",
        "energy.total",
        "energy.dissipated",
        "power.input",
        "energy.input",
        "momentum.x",
        "momentum.y",
        "angularMomentum",
        "fuselage.x",
        "fuselage.y",
        "fuselage.roll",
        "fuselage.xRate",
        "fuselage.yRate",
        "fuselage.rollRate",
        "landing.touchdownTime",
        "landing.maxStressRatio",
        "landing.maxNormalForce",
        "landing.maxSlide",
        "landing.maxSpread",
        "landing.maxRollError",
        "landing.tippedOver",
    ];
    let per_foot = [
        "normalForce",
        "frictionForce",
        "penetration",
        "slipVelocity",
        "inContact",
        "position.x",
        "position.y",
    ];
    let per_leg = ["rootMoment", "maxStress", "stressRatio", "tipDeflection"];
    let feet: Vec<String> = ["footR", "footL"]
        .iter()
        .flat_map(|f| per_foot.map(|x| format!("{f}.{x}")))
        .collect();
    let legs: Vec<String> = ["legR", "legL"]
        .iter()
        .flat_map(|l| per_leg.map(|x| format!("{l}.{x}")))
        .collect();
    required.extend(feet.iter().map(String::as_str));
    required.extend(legs.iter().map(String::as_str));
    let missing: Vec<_> = required.iter().filter(|n| !names.contains(n)).collect();
    assert!(missing.is_empty(), "missing {missing:?}");
}

/// Each row's start value is what a fresh instance reports: the literal of
/// the table against `LandingParams::default()` behind the getters.
#[test]
fn start_values_are_the_model_defaults() {
    let s = Session::new();
    // Getters are allowed from initialization mode on (FMI 2.0.4 §4.2.4).
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let ok = match v.start {
            Some(Start::Real(x)) => s.get_real(v.vr) == (fmi2Status::Ok, x),
            Some(Start::Integer(x)) => s.get_integer(v.vr) == (fmi2Status::Ok, x),
            Some(Start::Boolean(x)) => s.get_boolean(v.vr) == (fmi2Status::Ok, i32::from(x)),
            other => panic!("{}: start {other:?}", v.name),
        };
        assert!(ok, "{}: start {:?}", v.name, v.start);
    }
}

/// The FMU at 1 ms communication steps is the simulation advanced to the
/// same points (interpolating: the integrator keeps its natural steps),
/// bit for bit.
#[test]
fn the_fmu_reproduces_the_simulation_bit_for_bit() {
    let s = Session::initialized();
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    for k in 0..300 {
        assert_eq!(s.step(f64::from(k) * STEP, STEP), fmi2Status::Ok);
        // The same end time the FMU computes, t + h (not (k + 1) h).
        sim.advance_interpolating(f64::from(k) * STEP + STEP)
            .unwrap();
    }
    assert_eq!(s.get_real(vr::FUSELAGE_Y).1, sim.state()[1]);
    let o = sim.outputs().unwrap();
    assert_eq!(
        s.get_real(vr::FOOT_R_NORMAL_FORCE).1,
        o.feet[0].normal_force
    );
    assert_eq!(
        s.get_real(vr::LANDING_TOUCHDOWN_TIME).1,
        sim.metrics().touchdown_time
    );
}

#[test]
fn single_value_rules_are_refused_at_once_with_their_message() {
    let cases: &[(u32, f64, &str)] = &[
        (vr::FOOT_MASS, -0.05, "foot.mass must be >= 0, got -0.05"),
        (vr::FOOT_MASS, 0.0, "foot.mass must be > 0, got 0"),
        (
            vr::CONTACT_STIFFNESS,
            0.0,
            "contact.stiffness must be > 0, got 0",
        ),
        (
            vr::CONTACT_DAMPING,
            -1.0,
            "contact.damping must be >= 0, got -1",
        ),
        (
            vr::FRICTION_SIGMA0,
            0.0,
            "friction.sigma0 must be > 0, got 0",
        ),
        (
            vr::INIT_CLEARANCE,
            -0.01,
            "init.clearance must be >= 0, got -0.01",
        ),
        (vr::LEG_LENGTH, 0.0, "leg.length must be > 0, got 0"),
        // Angles: half a turn either way (in degrees by mistake, refused).
        (
            vr::INIT_ROLL,
            5.0,
            "init.roll must be <= 3.141592653589793, got 5",
        ),
        (
            vr::LEG_SPLAY_ANGLE,
            45.0,
            "leg.splayAngle must be <= 3.141592653589793, got 45",
        ),
        (
            vr::LEG_ATTACH_ANGLE,
            -4.0,
            "leg.attachAngle must be >= -3.141592653589793, got -4",
        ),
        (
            vr::REFERENCE_AMPLITUDE,
            10.0,
            "reference.amplitude must be <= 3.141592653589793, got 10",
        ),
    ];
    for &(vr, value, message) in cases {
        let s = Session::new();
        assert_eq!(s.set_real(vr, value), fmi2Status::Error, "{message}");
        assert!(
            s.last_error().ends_with(message),
            "{:?} should end with {message:?}",
            s.last_error()
        );
    }
    let integers: &[(u32, i32, &str)] = &[
        (vr::LEG_JOINTS, 0, "leg.joints must be >= 1, got 0"),
        (vr::LEG_CHAIN, 3, "leg.chain must be <= 2, got 3"),
        (
            vr::REFERENCE_SOURCE,
            -1,
            "reference.source must be >= 0, got -1",
        ),
    ];
    for &(vr, value, message) in integers {
        let s = Session::new();
        assert_eq!(s.set_integer(vr, value), fmi2Status::Error, "{message}");
        assert!(s.last_error().ends_with(message), "{:?}", s.last_error());
    }
}

/// `friction.coulomb <= friction.static` relates two parameters: either
/// order of setting a consistent pair works, an inconsistent pair is
/// refused at fmi2ExitInitializationMode with the rule.
#[test]
fn two_parameter_rules_wait_for_the_end_of_initialization() {
    for order in [
        [vr::FRICTION_STATIC, vr::FRICTION_COULOMB],
        [vr::FRICTION_COULOMB, vr::FRICTION_STATIC],
    ] {
        let s = Session::new();
        for vr in order {
            let value = if vr == vr::FRICTION_STATIC { 0.3 } else { 0.25 };
            assert_eq!(s.set_real(vr, value), fmi2Status::Ok, "{}", s.last_error());
        }
        s.initialize();
        assert_eq!(s.get_real(vr::FRICTION_COULOMB), (fmi2Status::Ok, 0.25));
    }
    let s = Session::new();
    assert_eq!(s.set_real(vr::FRICTION_COULOMB, 0.9), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Error);
    assert!(
        s.last_error()
            .ends_with("friction.coulomb must be <= friction.static, got 0.9"),
        "{}",
        s.last_error()
    );
}

#[test]
fn state_round_trip_and_serialization_continue_bit_for_bit() {
    let s = Session::initialized();
    run(&s, 0, 80); // through the touchdown at about 0.065 s
    let (status, state) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    let bytes = s.serialize(state);
    let first = run(&s, 80, 200);
    assert_eq!(s.set_state(state), fmi2Status::Ok);
    assert_eq!(
        run(&s, 80, 200),
        first,
        "restored state continues identically"
    );
    let other = Session::initialized();
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok, "{}", other.last_error());
    assert_eq!(other.set_state(restored), fmi2Status::Ok);
    assert_eq!(
        run(&other, 80, 200),
        first,
        "deserialized state continues identically"
    );
    for broken in [&bytes[..bytes.len() - 1], &bytes[..bytes.len() / 2]] {
        let fresh = Session::initialized();
        assert_eq!(fresh.deserialize(broken).0, fmi2Status::Error);
    }
    assert_eq!(s.free_state(state), fmi2Status::Ok);
    assert_eq!(other.free_state(restored), fmi2Status::Ok);
}

#[test]
fn reset_reproduces_a_fresh_run() {
    let s = Session::initialized();
    let first = run(&s, 0, 100);
    assert_eq!(s.reset(), fmi2Status::Ok);
    s.initialize();
    assert_eq!(run(&s, 0, 100), first);
}

/// The gear is placed from the deck inputs in force when initialization
/// ends (docs/LANDING.md §5): on a deck raised by 1 m and rolled by 5°, the
/// lowest foot's gap is `init.clearance`.
#[test]
fn the_gear_starts_above_the_deck_given_in_initialization_mode() {
    const DECK_HEIGHT: f64 = 1.0;
    let roll = 5f64.to_radians();
    let s = Session::new();
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.set_real(vr::DECK_Y, DECK_HEIGHT), fmi2Status::Ok);
    assert_eq!(s.set_real(vr::DECK_ROLL, roll), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    let normal = [-roll.sin(), roll.cos()];
    let gap = |x: u32, y: u32| {
        let (px, py) = (s.get_real(x).1, s.get_real(y).1 - DECK_HEIGHT);
        px * normal[0] + py * normal[1] - s.get_real(vr::FOOT_RADIUS).1
    };
    let lowest = gap(vr::FOOT_R_POSITION_X, vr::FOOT_R_POSITION_Y)
        .min(gap(vr::FOOT_L_POSITION_X, vr::FOOT_L_POSITION_Y));
    // Rounding of the rotated geometry (metres, values of order 1).
    const PLACEMENT_ROUNDING: f64 = 1e-12;
    let clearance = s.get_real(vr::INIT_CLEARANCE).1;
    assert!(
        (lowest - clearance).abs() <= PLACEMENT_ROUNDING,
        "{lowest} vs {clearance}"
    );
}

/// A deck moving at a constant 0.2 m/s, given with its derivative, is
/// extrapolated inside each step: the landing in the deck frame matches
/// the landing on a still deck.
#[test]
fn deck_inputs_are_extrapolated_with_their_derivatives() {
    const DECK_SPEED: f64 = 0.2;
    // Relative to the still deck, the moving deck's landing differs by the
    // solver tolerance (1e-6 relative) times the motion (0.2 m/s over the
    // run) and the unmatched rounding of the moved frame.
    const FRAME_INDEPENDENCE: f64 = 1e-5;
    let moving = Session::new();
    assert_eq!(
        moving.set_real(vr::INIT_LATERAL_VELOCITY, DECK_SPEED),
        fmi2Status::Ok
    );
    assert_eq!(moving.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(moving.enter(), fmi2Status::Ok);
    assert_eq!(moving.set_real(vr::DECK_X_RATE, DECK_SPEED), fmi2Status::Ok);
    assert_eq!(moving.exit(), fmi2Status::Ok);
    let still = Session::initialized();
    let steps = 300;
    for k in 0..steps {
        let t = f64::from(k) * STEP;
        assert_eq!(moving.set_real(vr::DECK_X, DECK_SPEED * t), fmi2Status::Ok);
        assert_eq!(moving.set_real(vr::DECK_X_RATE, DECK_SPEED), fmi2Status::Ok);
        assert_eq!(
            unsafe {
                fmi2_export::entry::set_real_input_derivatives::<FlexGearLandingFmu>(
                    moving.c,
                    &vr::DECK_X,
                    1,
                    &1,
                    &DECK_SPEED,
                )
            },
            fmi2Status::Ok
        );
        assert_eq!(
            moving.step(t, STEP),
            fmi2Status::Ok,
            "{}",
            moving.last_error()
        );
        assert_eq!(still.step(t, STEP), fmi2Status::Ok);
    }
    let end = f64::from(steps) * STEP;
    let relative_x = moving.get_real(vr::FUSELAGE_X).1 - DECK_SPEED * end;
    assert!((relative_x - still.get_real(vr::FUSELAGE_X).1).abs() <= FRAME_INDEPENDENCE);
    let heights = (
        moving.get_real(vr::FUSELAGE_Y).1,
        still.get_real(vr::FUSELAGE_Y).1,
    );
    assert!(
        (heights.0 - heights.1).abs() <= FRAME_INDEPENDENCE,
        "{heights:?}"
    );
}

/// fmi2SetReal (an input), fmi2DoStep and fmi2GetReal allocate nothing
/// after initialization (docs/FMU.md §3): with an input changed at every
/// step (the integrator lands on each communication point) and with none
/// changed (it runs ahead and interpolates).
#[test]
fn set_step_and_get_allocate_nothing() {
    let s = Session::initialized();
    let outputs = [
        vr::FUSELAGE_Y,
        vr::FOOT_R_NORMAL_FORCE,
        vr::LEG_R_STRESS_RATIO,
        vr::LANDING_MAX_SLIDE,
    ];
    run(&s, 0, 10);
    let before = allocations();
    for k in 10..1000 {
        let t = f64::from(k) * STEP;
        if k < 500 {
            assert_eq!(s.set_real(vr::DECK_ROLL, 1e-3 * t), fmi2Status::Ok);
        }
        assert_eq!(s.step(t, STEP), fmi2Status::Ok);
        for vr in outputs {
            assert_eq!(s.get_real(vr).0, fmi2Status::Ok);
        }
    }
    assert_eq!(allocations() - before, 0, "allocations on the hot path");
}
