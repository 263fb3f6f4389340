//! Every validation rule of the landing parameters, one test each, with
//! the message the FMU will pass on: the FMI variable, the rule and the
//! value.

use flexgear::landing::params::{ChainKind, Engage, LandingReference};
use flexgear::landing::{LandingError, LandingParams, LandingPlant, LandingSimulation};

/// The message `LandingPlant::new` gives for the defaults changed by `edit`.
fn refused(edit: impl FnOnce(&mut LandingParams)) -> String {
    let mut p = LandingParams::default();
    edit(&mut p);
    let error = LandingPlant::new(&p).expect_err("must be refused");
    assert!(matches!(error, LandingError::Parameter(_)));
    error.to_string()
}

/// One test per rule: `rule!(test_name, |p| edit, "message")`.
macro_rules! rule {
    ($name:ident, |$p:ident| $edit:expr, $message:literal) => {
        #[test]
        fn $name() {
            assert_eq!(refused(|$p| $edit), $message);
        }
    };
}

#[test]
fn defaults_and_friction_off_are_valid() {
    LandingPlant::new(&LandingParams::default()).unwrap();
    let mut p = LandingParams::default();
    p.friction.static_coefficient = 0.0;
    p.friction.coulomb = 0.0;
    LandingPlant::new(&p).unwrap();
    p.friction.static_coefficient = 0.5;
    p.friction.coulomb = 0.5;
    LandingPlant::new(&p).unwrap();
}

rule! { fuselage_mass_positive, |p| p.fuselage.mass = 0.0, "fuselage.mass must be > 0, got 0" }
rule! { fuselage_radius_positive, |p| p.fuselage.radius = -0.1, "fuselage.radius must be > 0, got -0.1" }
rule! { fuselage_inertia_positive, |p| p.fuselage.inertia = 0.0, "fuselage.inertia must be > 0, got 0" }
rule! { leg_length_positive, |p| p.leg.length = -1.0, "leg.length must be > 0, got -1" }
rule! { leg_thickness_positive, |p| p.leg.thickness = 0.0, "leg.thickness must be > 0, got 0" }
rule! { leg_width_positive, |p| p.leg.width = 0.0, "leg.width must be > 0, got 0" }
rule! { leg_links_at_least_one, |p| p.leg.links = 0, "leg.links must be >= 1, got 0" }
rule! { leg_youngs_modulus_positive, |p| p.leg.youngs_modulus = 0.0, "leg.youngsModulus must be > 0, got 0" }
rule! { leg_density_positive, |p| p.leg.density = -5.0, "leg.density must be > 0, got -5" }
rule! { leg_yield_strength_positive, |p| p.leg.yield_strength = 0.0, "leg.yieldStrength must be > 0, got 0" }
rule! { leg_safety_factor_positive, |p| p.leg.safety_factor = 0.0, "leg.safetyFactor must be > 0, got 0" }
rule! { leg_damping_ratio_non_negative, |p| p.leg.damping_ratio = -0.01, "leg.dampingRatio must be >= 0, got -0.01" }
rule! { leg_attach_angle_finite, |p| p.leg.attach_angle = f64::NAN, "leg.attachAngle must be finite, got NaN" }
rule! { leg_splay_angle_finite, |p| p.leg.splay_angle = f64::INFINITY, "leg.splayAngle must be finite, got inf" }
rule! { leg_joints_at_least_one, |p| p.chain.joints = 0, "leg.joints must be >= 1, got 0" }
rule! { foot_mass_positive, |p| p.foot.mass = 0.0, "foot.mass must be > 0, got 0" }
rule! { foot_radius_positive, |p| p.foot.radius = -0.01, "foot.radius must be > 0, got -0.01" }
rule! { contact_stiffness_positive, |p| p.contact.stiffness = 0.0, "contact.stiffness must be > 0, got 0" }
rule! { contact_damping_non_negative, |p| p.contact.damping = -1.0, "contact.damping must be >= 0, got -1" }
rule! { contact_transition_depth_positive, |p| p.contact.transition_depth = 0.0, "contact.transitionDepth must be > 0, got 0" }
rule! { friction_static_non_negative, |p| p.friction.static_coefficient = -0.1, "friction.static must be >= 0, got -0.1" }
rule! { friction_coulomb_non_negative, |p| p.friction.coulomb = -0.1, "friction.coulomb must be >= 0, got -0.1" }
rule! { friction_coulomb_at_most_static, |p| p.friction.coulomb = 0.8, "friction.coulomb must be <= friction.static, got 0.8" }
rule! { friction_coulomb_at_most_static_when_static_is_zero, |p| p.friction.static_coefficient = 0.0, "friction.coulomb must be <= friction.static, got 0.6" }
rule! { friction_coulomb_positive_when_friction_on, |p| p.friction.coulomb = 0.0, "friction.coulomb must be > 0 unless friction.static = friction.coulomb = 0 (friction off), got 0" }
rule! { friction_stribeck_velocity_positive, |p| p.friction.stribeck_velocity = 0.0, "friction.stribeckVelocity must be > 0, got 0" }
rule! { friction_sigma0_positive, |p| p.friction.sigma0 = 0.0, "friction.sigma0 must be > 0, got 0" }
rule! { friction_sigma1_non_negative, |p| p.friction.sigma1 = -1.0, "friction.sigma1 must be >= 0, got -1" }
rule! { friction_sigma2_non_negative, |p| p.friction.sigma2 = -1.0, "friction.sigma2 must be >= 0, got -1" }
rule! { vehicle_thrust_ratio_non_negative, |p| p.vehicle.thrust_ratio = -0.5, "vehicle.thrustRatio must be >= 0, got -0.5" }
rule! { controller_lambda_non_negative, |p| p.controller.lambda = -1.0, "controller.lambda must be >= 0, got -1" }
rule! { controller_kd_non_negative, |p| p.controller.kd = -1.0, "controller.kd must be >= 0, got -1" }
rule! { controller_kp_non_negative, |p| p.controller.kp = -1.0, "controller.kp must be >= 0, got -1" }
rule! { controller_torque_limit_non_negative, |p| p.controller.torque_limit = -1.0, "controller.torqueLimit must be >= 0, got -1" }
rule! { controller_ramp_time_non_negative, |p| p.activation.ramp_time = -0.2, "controller.rampTime must be >= 0, got -0.2" }
rule! { reference_amplitude_finite, |p| p.reference.amplitude = f64::NAN, "reference.amplitude must be finite, got NaN" }
rule! { reference_frequency_non_negative, |p| p.reference.frequency = -0.1, "reference.frequency must be >= 0, got -0.1" }
rule! { init_clearance_non_negative, |p| p.init.clearance = -0.01, "init.clearance must be >= 0, got -0.01" }
rule! { init_sink_rate_finite, |p| p.init.sink_rate = f64::NAN, "init.sinkRate must be finite, got NaN" }
rule! { init_lateral_velocity_finite, |p| p.init.lateral_velocity = f64::NAN, "init.lateralVelocity must be finite, got NaN" }
rule! { init_offset_finite, |p| p.init.offset = f64::NAN, "init.offset must be finite, got NaN" }
rule! { init_roll_finite, |p| p.init.roll = f64::NAN, "init.roll must be finite, got NaN" }
rule! { init_roll_rate_finite, |p| p.init.roll_rate = f64::NEG_INFINITY, "init.rollRate must be finite, got -inf" }
rule! { environment_gravity_finite, |p| p.gravity = f64::NAN, "environment.gravity must be finite, got NaN" }
rule! { solver_relative_tolerance_positive, |p| p.solver.relative_tolerance = 0.0, "solver.relativeTolerance must be > 0, got 0" }
rule! { solver_relative_tolerance_below_one, |p| p.solver.relative_tolerance = 1.0, "solver.relativeTolerance must be < 1, got 1" }
rule! { solver_absolute_tolerance_positive, |p| p.solver.absolute_tolerance = 0.0, "solver.absoluteTolerance must be > 0, got 0" }
rule! { solver_max_step_positive, |p| p.solver.max_step = 0.0, "solver.maxStep must be > 0, got 0" }

#[test]
fn leg_chain_must_be_known() {
    assert_eq!(ChainKind::from_code(2).unwrap(), ChainKind::Uniform);
    assert_eq!(ChainKind::Prb3R.code(), 1);
    assert_eq!(
        ChainKind::from_code(3).unwrap_err().to_string(),
        "leg.chain must be 1 (prb3r) or 2 (uniform), got 3"
    );
}

#[test]
fn reference_source_must_be_known() {
    for code in 0..=3 {
        assert_eq!(LandingReference::from_code(code).unwrap().code(), code);
    }
    assert_eq!(
        LandingReference::from_code(4).unwrap_err().to_string(),
        "reference.source must be 0 (level), 1 (sinusoid), 2 (deck) or 3 (input), got 4"
    );
}

#[test]
fn controller_engage_must_be_known() {
    assert_eq!(Engage::from_code(0).unwrap(), Engage::AtStart);
    assert_eq!(Engage::AtTouchdown.code(), 1);
    assert_eq!(
        Engage::from_code(-1).unwrap_err().to_string(),
        "controller.engage must be 0 (at start) or 1 (at touchdown), got -1"
    );
}

#[test]
fn tunable_settings_are_validated_and_take_effect() {
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    let mut gains = sim.params().controller;
    gains.kd = -1.0;
    assert_eq!(
        sim.set_controller(gains).unwrap_err().to_string(),
        "controller.kd must be >= 0, got -1"
    );
    gains.kd = 7.0;
    sim.set_controller(gains).unwrap();
    assert_eq!(sim.plant().controller.gains.kd, 7.0);
    assert_eq!(
        sim.set_reference(0.1, -1.0).unwrap_err().to_string(),
        "reference.frequency must be >= 0, got -1"
    );
    sim.set_reference(0.1, 0.3).unwrap();
    assert_eq!(sim.plant().controller.reference.frequency, 0.3);
    let mut solver = sim.params().solver;
    solver.max_step = 0.0;
    assert_eq!(
        sim.set_solver(solver).unwrap_err().to_string(),
        "solver.maxStep must be > 0, got 0"
    );
    solver.max_step = 0.002;
    sim.set_solver(solver).unwrap();
    assert_eq!(sim.integrator().tolerances().max_step, 0.002);
}
