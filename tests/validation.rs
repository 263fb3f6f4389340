//! Every validation rule of the parameters, each with the message it gives.

use flexgear::model::params::Rule;
use flexgear::model::{Params, Plant, ReferenceSource};

type Setter = fn(&mut Params, f64);

/// (setter, variable name, a value that breaks the rule, the rule).
fn cases() -> Vec<(Setter, &'static str, f64, Rule)> {
    use Rule::*;
    let nan = f64::NAN;
    #[rustfmt::skip]
    let cases: Vec<(Setter, &str, f64, Rule)> = vec![
        (|p, v| p.fuselage.mass = v, "fuselage.mass", 0.0, Positive),
        (|p, v| p.fuselage.radius = v, "fuselage.radius", -0.1, Positive),
        (|p, v| p.fuselage.inertia = v, "fuselage.inertia", 0.0, Positive),
        (|p, v| p.leg.length = v, "leg.length", -1.0, Positive),
        (|p, v| p.leg.thickness = v, "leg.thickness", 0.0, Positive),
        (|p, v| p.leg.width = v, "leg.width", -0.02, Positive),
        (|p, v| p.leg.links = v as i32, "leg.links", 0.0, AtLeastOne),
        (|p, v| p.leg.youngs_modulus = v, "leg.youngsModulus", 0.0, Positive),
        (|p, v| p.leg.density = v, "leg.density", -4820.0, Positive),
        (|p, v| p.leg.yield_strength = v, "leg.yieldStrength", 0.0, Positive),
        (|p, v| p.leg.safety_factor = v, "leg.safetyFactor", 0.0, Positive),
        (|p, v| p.leg.damping_ratio = v, "leg.dampingRatio", -0.01, NonNegative),
        (|p, v| p.leg.attach_angle = v, "leg.attachAngle", f64::INFINITY, Finite),
        (|p, v| p.leg.splay_angle = v, "leg.splayAngle", nan, Finite),
        (|p, v| p.gravity = v, "environment.gravity", nan, Finite),
        (|p, v| p.init.roll = v, "init.roll", nan, Finite),
        (|p, v| p.init.roll_rate = v, "init.rollRate", f64::NEG_INFINITY, Finite),
        (|p, v| p.init.leg_r[0] = v, "init.legR.q1", nan, Finite),
        (|p, v| p.init.leg_r[1] = v, "init.legR.q2", nan, Finite),
        (|p, v| p.init.leg_l[0] = v, "init.legL.q1", nan, Finite),
        (|p, v| p.init.leg_l[1] = v, "init.legL.q2", nan, Finite),
        (|p, v| p.controller.lambda = v, "controller.lambda", -4.0, NonNegative),
        (|p, v| p.controller.kd = v, "controller.kd", -5.0, NonNegative),
        (|p, v| p.controller.kp = v, "controller.kp", -1.0, NonNegative),
        (|p, v| p.controller.torque_limit = v, "controller.torqueLimit", -100.0, NonNegative),
        (|p, v| p.reference.amplitude = v, "reference.amplitude", nan, Finite),
        (|p, v| p.reference.frequency = v, "reference.frequency", -0.2, NonNegative),
        (|p, v| p.solver.relative_tolerance = v, "solver.relativeTolerance", 0.0, Positive),
        (|p, v| p.solver.relative_tolerance = v, "solver.relativeTolerance", 1.5, BelowOne),
        (|p, v| p.solver.absolute_tolerance = v, "solver.absoluteTolerance", -1e-8, Positive),
        (|p, v| p.solver.max_step = v, "solver.maxStep", 0.0, Positive),
        (|p, v| p.fuselage.mass = v, "fuselage.mass", nan, Finite),
        (|p, v| p.leg.youngs_modulus = v, "leg.youngsModulus", f64::INFINITY, Finite),
    ];
    cases
}

#[test]
fn the_defaults_are_valid() {
    assert_eq!(Params::default().validate(), Ok(()));
}

#[test]
fn every_rule_is_enforced_with_a_message_naming_variable_rule_and_value() {
    for (set, name, value, rule) in cases() {
        let mut p = Params::default();
        set(&mut p, value);
        let err = p.validate().expect_err(name);
        assert_eq!((err.name, err.rule), (name, rule), "{name} = {value}");
        let message = Plant::new(&p).expect_err(name).to_string();
        assert!(message.starts_with(name), "{message}");
        assert!(message.contains(&rule.to_string()), "{message}");
        assert!(message.contains(&format!("got {}", err.value)), "{message}");
    }
}

#[test]
fn messages_read_well() {
    let mut p = Params::default();
    p.leg.length = -1.0;
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "leg.length must be > 0, got -1"
    );
    let mut p = Params::default();
    p.leg.links = 0;
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "leg.links must be >= 1, got 0"
    );
    let p = Params {
        gravity: f64::NAN,
        ..Params::default()
    };
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "environment.gravity must be finite, got NaN"
    );
}

#[test]
fn unknown_reference_sources_are_refused() {
    assert_eq!(
        ReferenceSource::from_index(1),
        Ok(ReferenceSource::Sinusoid)
    );
    assert_eq!(ReferenceSource::from_index(2), Ok(ReferenceSource::Deck));
    for bad in [0, 3, -1, i32::MAX, i32::MIN] {
        let err = ReferenceSource::from_index(bad).unwrap_err();
        assert_eq!(
            err.to_string(),
            format!("reference.source must be 1 (sinusoid) or 2 (deck), got {bad}")
        );
    }
    for source in ReferenceSource::ALL {
        assert_eq!(ReferenceSource::from_index(source.index()), Ok(source));
    }
}

#[test]
fn tunable_changes_are_validated_and_leave_the_simulation_untouched_on_error() {
    let mut sim = flexgear::simulation::Simulation::new(Params::default(), 0.0).unwrap();
    let mut bad = sim.params().controller;
    bad.kd = f64::NAN;
    assert_eq!(sim.set_controller(bad).unwrap_err().name, "controller.kd");
    assert_eq!(sim.params().controller, Params::default().controller);
    assert_eq!(
        sim.set_reference(0.1, -1.0).unwrap_err().name,
        "reference.frequency"
    );
    let mut solver = sim.params().solver;
    solver.max_step = -1.0;
    assert_eq!(sim.set_solver(solver).unwrap_err().name, "solver.maxStep");
    assert_eq!(*sim.params(), Params::default());
}
