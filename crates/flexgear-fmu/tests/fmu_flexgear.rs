//! FlexGear.fmu in process: its variable table and its behaviour behind the generic C entry points (the
//! functions the exported `fmi2*` symbols call).

use fmi2_testing::session;

use flexgear::model::Params;
use flexgear::simulation::Simulation;
use fmi2_export::entry as e;
use fmi2_export::types::fmi2Status;
use fmi2_export::variable::*;
use std::collections::HashSet;
use std::path::Path;
use FlexGear::variables::{vr, MODEL_INFO, VARIABLES};
use FlexGear::FlexGearFmu;

type Session = session::Session<FlexGearFmu>;

/// The table passes the checks of every FMU, with the value-reference blocks
/// of its module documentation: parameters below 100, inputs from 100,
/// outputs from 200, calculated parameters from 300.
#[test]
fn the_table_follows_fmi_2_and_its_blocks() {
    fmi2_testing::table_checks::check_table(
        &MODEL_INFO,
        &[
            (0, Causality::Parameter),
            (100, Causality::Input),
            (200, Causality::Output),
            (300, Causality::CalculatedParameter),
        ],
    );
}

/// The parameters docs/FMU.md §4 makes tunable (all others are fixed).
const TUNABLE: [&str; 9] = [
    "controller.lambda",
    "controller.kd",
    "controller.kp",
    "controller.torqueLimit",
    "reference.amplitude",
    "reference.frequency",
    "solver.relativeTolerance",
    "solver.absoluteTolerance",
    "solver.maxStep",
];

#[test]
fn the_contract_names_of_fmu_md_are_all_there() {
    let names: HashSet<_> = VARIABLES.iter().map(|v| v.name).collect();
    let mut required = vec![
        "fuselage.mass",
        "fuselage.radius",
        "fuselage.inertia",
        "leg.length",
        "leg.thickness",
        "leg.width",
        "leg.links",
        "leg.youngsModulus",
        "leg.density",
        "leg.yieldStrength",
        "leg.safetyFactor",
        "leg.dampingRatio",
        "leg.attachAngle",
        "leg.splayAngle",
        "environment.gravity",
        "model.nonlinear",
        "init.roll",
        "init.rollRate",
        "init.legR.q1",
        "init.legR.q2",
        "init.legL.q1",
        "init.legL.q2",
        "reference.source",
        "deck.roll",
        "deck.rollRate",
        "deck.rollAcceleration",
        "disturbance.torque",
        "fuselage.roll",
        "fuselage.rollRate",
        "fuselage.rollAcceleration",
        "reference.roll",
        "reference.rollRate",
        "control.torque",
        "control.error",
        "energy.kinetic",
        "energy.potential",
        "energy.total",
        "angularMomentum",
        "gear.totalInertia",
        "leg.naturalFrequency",
        "leg.mass",
        "leg.maxTipSlope",
        "gear.maxGroundAngle",
    ];
    let legs: Vec<String> = ["legR", "legL"]
        .iter()
        .flat_map(|l| {
            [
                "q1",
                "q2",
                "q1Rate",
                "q2Rate",
                "tipDeflection",
                "tipSlope",
                "rootMoment",
                "rootStress",
                "stressRatio",
            ]
            .map(|x| format!("{l}.{x}"))
        })
        .collect();
    required.extend(legs.iter().map(String::as_str));
    required.extend(TUNABLE);
    for name in required {
        assert!(names.contains(name), "missing {name}");
    }
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let expected = if TUNABLE.contains(&v.name) {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        assert_eq!(v.variability, expected, "{}", v.name);
    }
}

#[test]
fn start_values_are_the_model_defaults_and_every_variable_answers() {
    let s = Session::initialized();
    for v in VARIABLES {
        match (v.kind, v.start) {
            (Kind::Real { .. }, start) => {
                let (status, x) = s.get_real(v.vr);
                assert_eq!(status, fmi2Status::Ok, "{}: {}", v.name, s.last_error());
                if let Some(Start::Real(start)) = start {
                    assert_eq!(x, start, "{} start", v.name);
                }
                assert!(x.is_finite(), "{} = {x}", v.name);
            }
            (
                Kind::Integer { .. } | Kind::Enumeration { .. },
                Some(Start::Integer(start) | Start::Enumeration(start)),
            ) => {
                assert_eq!(s.get_integer(v.vr), (fmi2Status::Ok, start), "{}", v.name);
            }
            (Kind::Boolean, Some(Start::Boolean(start))) => {
                assert_eq!(
                    s.get_boolean(v.vr),
                    (fmi2Status::Ok, start as i32),
                    "{}",
                    v.name
                );
            }
            other => panic!("{}: unexpected {other:?}", v.name),
        }
    }
    // The table's defaults are those of docs/MODEL.md §8 as the physics core has them.
    let p = Params::default();
    for (vr, expected) in [
        (vr::FUSELAGE_INERTIA, p.fuselage.inertia),
        (vr::LEG_YOUNGS_MODULUS, p.leg.youngs_modulus),
        (vr::REFERENCE_AMPLITUDE, p.reference.amplitude),
        (vr::SOLVER_ABSOLUTE_TOLERANCE, p.solver.absolute_tolerance),
        (vr::INIT_LEG_L_Q1, p.init.leg_l[0]),
    ] {
        assert_eq!(s.get_real(vr), (fmi2Status::Ok, expected));
    }
}

/// Steps `s` from 0 to `n` ms and returns the roll.
fn run_ms(s: &Session, from: u32, to: u32) -> f64 {
    for k in from..to {
        assert_eq!(
            s.step(f64::from(k) * 1e-3, 1e-3),
            fmi2Status::Ok,
            "{}",
            s.last_error()
        );
    }
    s.get_real(vr::ROLL).1
}

#[test]
fn the_fmu_reproduces_the_simulation_bit_for_bit() {
    let s = Session::initialized();
    let roll = run_ms(&s, 0, 500);
    let mut sim = Simulation::new(Params::default(), 0.0).unwrap();
    for k in 1..=500 {
        sim.advance_to(f64::from(k - 1) * 1e-3 + 1e-3).unwrap();
    }
    assert_eq!(roll, sim.state().q[0]);
    assert_eq!(
        s.get_real(vr::LEG_R_STRESS_RATIO).1,
        sim.outputs().unwrap().legs[0].stress_ratio
    );
}

#[test]
fn fixed_parameters_outputs_and_calculated_parameters_are_guarded() {
    let s = Session::initialized();
    assert_eq!(s.set_real(vr::LEG_LENGTH, 0.3), fmi2Status::Error);
    assert!(
        s.last_error().contains("leg.length"),
        "message names the variable"
    );
    let s = Session::initialized();
    assert_eq!(s.set_real(vr::ROLL, 0.1), fmi2Status::Error);
    assert!(s.last_error().contains("fuselage.roll"));
    let s = Session::initialized();
    assert_eq!(s.set_real(vr::GEAR_TOTAL_INERTIA, 1.0), fmi2Status::Error);
    let s = Session::initialized();
    assert_eq!(s.set_real(9999, 1.0), fmi2Status::Error);
    assert!(s.last_error().contains("9999"), "{}", s.last_error());
    // Tunables may change between steps and act at once.
    let s = Session::initialized();
    run_ms(&s, 0, 10);
    assert_eq!(s.set_real(vr::CONTROLLER_KD, 7.0), fmi2Status::Ok);
    assert_eq!(s.get_real(vr::CONTROLLER_KD), (fmi2Status::Ok, 7.0));
    run_ms(&s, 10, 20);
}

#[test]
fn every_validation_rule_reaches_the_importer_with_its_message() {
    let cases: &[(u32, f64, &str)] = &[
        // Below the table's `min`: refused by the layer, from the table.
        (vr::LEG_LENGTH, -1.0, "leg.length must be >= 0, got -1"),
        // At the inclusive `min` 0 of a positive quantity: refused by the
        // model's own rule.
        (vr::LEG_LENGTH, 0.0, "leg.length must be > 0, got 0"),
        (vr::LEG_THICKNESS, 0.0, "leg.thickness must be > 0, got 0"),
        (
            vr::FUSELAGE_INERTIA,
            -0.2,
            "fuselage.inertia must be >= 0, got -0.2",
        ),
        (
            vr::LEG_SAFETY_FACTOR,
            0.0,
            "leg.safetyFactor must be > 0, got 0",
        ),
        (
            vr::LEG_DAMPING_RATIO,
            -0.01,
            "leg.dampingRatio must be >= 0, got -0.01",
        ),
        (
            vr::CONTROLLER_KD,
            -5.0,
            "controller.kd must be >= 0, got -5",
        ),
        (
            vr::CONTROLLER_TORQUE_LIMIT,
            -1.0,
            "controller.torqueLimit must be >= 0, got -1",
        ),
        (
            vr::SOLVER_RELATIVE_TOLERANCE,
            2.0,
            "solver.relativeTolerance must be <= 1, got 2",
        ),
        (
            vr::SOLVER_RELATIVE_TOLERANCE,
            1.0,
            "solver.relativeTolerance must be < 1, got 1",
        ),
        (
            vr::SOLVER_MAX_STEP,
            0.0,
            "solver.maxStep must be > 0, got 0",
        ),
        // Angles: half a turn either way (in degrees by mistake, refused).
        (
            vr::INIT_ROLL,
            10.0,
            "init.roll must be <= 3.141592653589793, got 10",
        ),
        (
            vr::LEG_ATTACH_ANGLE,
            -3.5,
            "leg.attachAngle must be >= -3.141592653589793, got -3.5",
        ),
        (
            vr::LEG_SPLAY_ANGLE,
            30.0,
            "leg.splayAngle must be <= 3.141592653589793, got 30",
        ),
        (
            vr::REFERENCE_AMPLITUDE,
            -10.0,
            "reference.amplitude must be >= -3.141592653589793, got -10",
        ),
    ];
    for &(vr, value, message) in cases {
        let s = Session::new();
        assert_eq!(s.set_real(vr, value), fmi2Status::Error, "{message}");
        let logged = s.last_error();
        assert!(
            logged.ends_with(message),
            "{logged:?} should end with {message:?}"
        );
        // Nothing was lost: the old value stands (getters are allowed in the
        // error state the refusal left the instance in).
        let start = VARIABLES.iter().find(|v| v.vr == vr).and_then(|v| v.start);
        assert_eq!(
            start.map(|_| s.get_real(vr)),
            start.map(|st| match st {
                Start::Real(x) => (fmi2Status::Ok, x),
                other => panic!("{other:?}"),
            })
        );
    }
    let s = Session::new();
    assert_eq!(s.set_integer(vr::LEG_LINKS, 0), fmi2Status::Error);
    assert!(s.last_error().contains("leg.links"), "links < 1 refused");
    let s = Session::new();
    assert_eq!(s.set_integer(vr::REFERENCE_SOURCE, 3), fmi2Status::Error);
    assert!(s.last_error().contains("reference.source"));
    let s = Session::new();
    assert_eq!(s.set_real(vr::GRAVITY, f64::NAN), fmi2Status::Error);
    assert!(s.last_error().contains("environment.gravity"));
    let s = Session::initialized();
    assert_eq!(s.set_real(vr::DECK_ROLL, f64::INFINITY), fmi2Status::Error);
    assert!(s.last_error().contains("deck.roll"));
}

#[test]
fn setup_experiment_tolerance_reaches_the_integrator() {
    let s = Session::new();
    assert_eq!(s.setup(Some(1e-6), 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(
        s.get_real(vr::SOLVER_RELATIVE_TOLERANCE),
        (fmi2Status::Ok, 1e-6)
    );
    let s = Session::new();
    assert_eq!(s.setup(Some(-1.0), 0.0, None), fmi2Status::Error);
    assert!(s.last_error().contains("tolerance"), "{}", s.last_error());
}

#[test]
fn state_round_trip_and_serialization_continue_bit_for_bit() {
    let s = Session::initialized();
    run_ms(&s, 0, 300);
    let (status, state) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    let bytes = s.serialize(state);
    let first = run_ms(&s, 300, 600);
    assert_eq!(s.set_state(state), fmi2Status::Ok);
    assert_eq!(run_ms(&s, 300, 600), first, "restored in the same instance");
    assert_eq!(s.free_state(state), fmi2Status::Ok);
    let fresh = Session::initialized();
    let (status, restored) = fresh.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok, "{}", fresh.last_error());
    assert_eq!(fresh.set_state(restored), fmi2Status::Ok);
    assert_eq!(
        run_ms(&fresh, 300, 600),
        first,
        "deserialized into a fresh instance"
    );
    assert_eq!(fresh.free_state(restored), fmi2Status::Ok);
    let mut corrupted = bytes.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0x40;
    assert_eq!(fresh.deserialize(&corrupted).0, fmi2Status::Error);
    let fresh = Session::initialized();
    assert_eq!(
        fresh.deserialize(&bytes[..bytes.len() - 3]).0,
        fmi2Status::Error
    );
}

#[test]
fn reset_reproduces_a_fresh_run() {
    let s = Session::new();
    assert_eq!(s.set_real(vr::CONTROLLER_KD, 9.0), fmi2Status::Ok);
    s.initialize();
    run_ms(&s, 0, 100);
    assert_eq!(s.reset(), fmi2Status::Ok);
    s.initialize();
    assert_eq!(
        s.get_real(vr::CONTROLLER_KD),
        (fmi2Status::Ok, 5.0),
        "start value back"
    );
    let fresh = Session::initialized();
    assert_eq!(run_ms(&s, 0, 200), run_ms(&fresh, 0, 200));
}

#[test]
fn deck_inputs_are_extrapolated_with_their_derivatives() {
    let s = Session::new();
    assert_eq!(s.set_integer(vr::REFERENCE_SOURCE, 2), fmi2Status::Ok);
    s.initialize();
    let vrs = [vr::DECK_ROLL, vr::DECK_ROLL_RATE];
    let values = [0.05, 0.2];
    let orders = [1, 1];
    let derivatives = [0.2, 0.0];
    assert_eq!(
        unsafe { e::set_real::<FlexGearFmu>(s.c, vrs.as_ptr(), 2, values.as_ptr()) },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe {
            e::set_real_input_derivatives::<FlexGearFmu>(
                s.c,
                vrs.as_ptr(),
                2,
                orders.as_ptr(),
                derivatives.as_ptr(),
            )
        },
        fmi2Status::Ok
    );
    assert_eq!(s.step(0.0, 0.01), fmi2Status::Ok);
    // deck.roll(t) = 0.05 + 0.2 t, so the reference at the end of the step is 0.052.
    let (_, reference) = s.get_real(vr::REFERENCE_ROLL);
    assert!((reference - 0.052).abs() < 1e-15, "reference {reference}");
    let (_, rate) = s.get_real(vr::REFERENCE_ROLL_RATE);
    assert_eq!(rate, 0.2);
    // At t = 0.01 the deck roll continues as a cubic from its value there,
    // 0.052: u(t) = 0.052 + 0.1 τ + 2 τ²/2 + 60 τ³/6 with τ = t - 0.01.
    let set_derivatives = |orders: &[i32], values: &[f64]| unsafe {
        e::set_real_input_derivatives::<FlexGearFmu>(
            s.c,
            [vr::DECK_ROLL; 3].as_ptr(),
            orders.len(),
            orders.as_ptr(),
            values.as_ptr(),
        )
    };
    assert_eq!(
        set_derivatives(&[1, 2, 3], &[0.1, 2.0, 60.0]),
        fmi2Status::Ok
    );
    assert_eq!(s.step(0.01, 0.01), fmi2Status::Ok);
    let tau: f64 = 0.01;
    let cubic = 0.052 + 0.1 * tau + tau * tau + 10.0 * tau.powi(3);
    let (_, reference) = s.get_real(vr::REFERENCE_ROLL);
    assert!(
        (reference - cubic).abs() < 1e-15,
        "reference {reference} against {cubic}"
    );
    // Beyond the third order is refused.
    assert_eq!(set_derivatives(&[4], &[1.0]), fmi2Status::Error);
    assert_eq!(set_derivatives(&[0], &[1.0]), fmi2Status::Error);
}

#[test]
fn a_failing_integration_is_discarded_and_can_be_rolled_back() {
    let s = Session::new();
    assert_eq!(s.set_real(vr::INIT_ROLL_RATE, 1e200), fmi2Status::Ok);
    s.initialize();
    let (_, state) = s.get_state();
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Discard);
    let (status, last) = s.real_status(2);
    assert_eq!(status, fmi2Status::Ok);
    assert!((0.0..0.1).contains(&last), "last successful time {last}");
    assert_eq!(s.boolean_status(3), (fmi2Status::Ok, 1));
    assert_eq!(
        s.step(last, 0.1),
        fmi2Status::Error,
        "no further step after a discard"
    );
    assert_eq!(s.set_state(state), fmi2Status::Ok);
    assert_eq!(s.free_state(state), fmi2Status::Ok);
}

/// The README's variable table, as the variable table renders it.
fn readme_table() -> String {
    let mut out = String::from(
        "| name | vr | causality | variability | unit | start | description |\n|---|---|---|---|---|---|---|\n",
    );
    for v in VARIABLES {
        let unit = match v.kind {
            Kind::Real { unit: Some(u), .. } => u.to_string(),
            Kind::Integer { .. } => "Integer".into(),
            Kind::Boolean => "Boolean".into(),
            _ => String::new(),
        };
        let start = match v.start {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(x)) => format!("{x}"),
            Some(Start::Boolean(x)) => format!("{x}"),
            _ => String::new(),
        };
        let causality = format!("{:?}", v.causality);
        let variability = format!("{:?}", v.variability);
        out.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} |\n",
            v.name,
            v.vr,
            causality.to_lowercase(),
            variability.to_lowercase(),
            unit,
            start,
            v.description
        ));
    }
    out
}

#[test]
fn readme_lists_the_variables_of_the_table() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"))
            .unwrap();
    let (begin, end) = ("<!-- variables:begin -->\n", "<!-- variables:end -->");
    let start = readme
        .find(begin)
        .expect("README has the variables:begin marker")
        + begin.len();
    let stop = readme
        .find(end)
        .expect("README has the variables:end marker");
    let expected = readme_table();
    assert!(
        readme[start..stop] == expected,
        "README.md's variable table is stale; replace the lines between the markers with:\n{expected}"
    );
}
