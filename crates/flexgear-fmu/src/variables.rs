//! THE variable table of FlexGear.fmu (docs/FMU.md §4): one row per FMI
//! variable, the only place a variable is written. Its value reference,
//! name, description, type, causality, variability, start, unit, bounds and
//! where its value lives all stand in the row; the value-reference
//! constants, the get/set dispatch, the FMU-state field order,
//! `modelDescription.xml` and the GUID come from it
//! ([`fmi2_export::variable_table!`]).
//!
//! Blocks by causality: parameters below 100, inputs from 100, outputs from
//! 200, calculated parameters from 300 (checked by a test). The `min` of a
//! parameter that must be positive is 0 (FMI bounds are inclusive); the
//! model refuses 0 itself with the rule `> 0`.

use flexgear::model::ReferenceSource;
use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;
use std::f64::consts::PI;

use crate::fmu::FlexGearFmu;

const DEG: Option<&str> = Some("deg");
/// The range of the angle parameters \[rad\]: half a turn either way,
/// `[-pi, pi]` (the table's `min`/`max`, so the layer refuses a value
/// outside with the variable, the bound and the value). Every attitude and
/// leg direction is reached once inside it; a value outside is the same
/// angle counted again or, far more likely, one in degrees (10 deg given
/// as 10 rad).
const ANGLE: Kind = Kind::real("rad", DEG).with_min(-PI).with_max(PI);
const MM: Option<&str> = Some("mm");

fmi2_export::variable_table! {
    model = FlexGearFmu;
    info = MODEL_INFO;
    FUSELAGE_MASS = 1: real_parameter("fuselage.mass", "Fuselage mass (informative: the hub model's centre is fixed)", Fixed, Kind::real("kg", None).with_min(0.0), 20.0, fuselage.mass);
    FUSELAGE_RADIUS = 2: real_parameter("fuselage.radius", "Fuselage radius: distance from the roll centre to the leg roots", Fixed, Kind::real("m", MM).with_min(0.0), 0.15, fuselage.radius);
    FUSELAGE_INERTIA = 3: real_parameter("fuselage.inertia", "Fuselage moment of inertia about its centre", Fixed, Kind::real("kg.m2", None).with_min(0.0), 0.225, fuselage.inertia);
    LEG_LENGTH = 10: real_parameter("leg.length", "Length l of each flexible link", Fixed, Kind::real("m", MM).with_min(0.0), 0.25, leg.length);
    LEG_THICKNESS = 11: real_parameter("leg.thickness", "Thickness t of each link in the bending plane", Fixed, Kind::real("m", MM).with_min(0.0), 0.0025, leg.thickness);
    LEG_WIDTH = 12: real_parameter("leg.width", "Width w of each link", Fixed, Kind::real("m", MM).with_min(0.0), 0.02, leg.width);
    LEG_LINKS = 13: integer_parameter("leg.links", "Number n of identical parallel links per leg (>= 1), merged into one composite beam", Fixed, Kind::INTEGER.with_min(1.0), 2, leg.links);
    LEG_YOUNGS_MODULUS = 14: real_parameter("leg.youngsModulus", "Young's modulus E of the link material (Ti-13 default)", Fixed, Kind::real("Pa", Some("GPa")).with_min(0.0), 114e9, leg.youngs_modulus);
    LEG_DENSITY = 15: real_parameter("leg.density", "Density of the link material", Fixed, Kind::real("kg/m3", None).with_min(0.0), 4820.0, leg.density);
    LEG_YIELD_STRENGTH = 16: real_parameter("leg.yieldStrength", "Yield strength of the link material", Fixed, Kind::real("Pa", Some("MPa")).with_min(0.0), 1170e6, leg.yield_strength);
    LEG_SAFETY_FACTOR = 17: real_parameter("leg.safetyFactor", "Safety factor: allowable stress = yield strength / safety factor", Fixed, Kind::real("1", None).with_min(0.0), 1.0, leg.safety_factor);
    LEG_DAMPING_RATIO = 18: real_parameter("leg.dampingRatio", "Damping ratio of the first leg mode (stiffness-proportional damping; 0 = undamped)", Fixed, Kind::real("1", None).with_min(0.0), 0.01, leg.damping_ratio);
    LEG_ATTACH_ANGLE = 19: real_parameter("leg.attachAngle", "Angle of the leg roots below the body x-axis (0 = paper geometry; in [-pi, pi])", Fixed, ANGLE, 0.0, leg.attach_angle);
    LEG_SPLAY_ANGLE = 20: real_parameter("leg.splayAngle", "Angle of the undeformed legs below the body x-axis (0 = horizontal legs; in [-pi, pi])", Fixed, ANGLE, 0.0, leg.splay_angle);
    GRAVITY = 30: real_parameter("environment.gravity", "Gravitational acceleration, acting along -y", Fixed, Kind::real("m/s2", None), 9.81, gravity);
    NONLINEAR = 31: boolean_parameter("model.nonlinear", "true: full FFRF model; false: the paper's linear model (constant inertia, no velocity-quadratic terms). For the default rig the roll differs by < 2e-8 rad, and by < 4e-7 rad within the Ritz range (docs/nonlinear_effect.png)", Fixed, true, nonlinear);
    HOLD_ROLL = 32: boolean_parameter("model.holdRoll", "Test-rig mode: lock the fuselage roll at init.roll so only the legs move", Fixed, false, hold_roll);
    INIT_ROLL = 40: real_parameter("init.roll", "Initial fuselage roll angle (counter-clockwise positive; in [-pi, pi])", Fixed, ANGLE, 0.0, init.roll);
    INIT_ROLL_RATE = 41: real_parameter("init.rollRate", "Initial fuselage roll rate", Fixed, Kind::real("rad/s", Some("deg/s")), 0.0, init.roll_rate);
    INIT_LEG_R_Q1 = 42: real_parameter("init.legR.q1", "Initial right-leg Ritz coordinate q1 (the (x/l)^2 shape)", Fixed, Kind::real("m", MM), 7.5e-3, init.leg_r[0]);
    INIT_LEG_R_Q2 = 43: real_parameter("init.legR.q2", "Initial right-leg Ritz coordinate q2 (the (x/l)^3 shape)", Fixed, Kind::real("m", MM), -2.5e-3, init.leg_r[1]);
    INIT_LEG_L_Q1 = 44: real_parameter("init.legL.q1", "Initial left-leg Ritz coordinate q1 (along the left leg's normal, which points down)", Fixed, Kind::real("m", MM), -7.5e-3, init.leg_l[0]);
    INIT_LEG_L_Q2 = 45: real_parameter("init.legL.q2", "Initial left-leg Ritz coordinate q2", Fixed, Kind::real("m", MM), 2.5e-3, init.leg_l[1]);
    REFERENCE_SOURCE = 50: integer_parameter_via("reference.source", "Desired-roll source: 1 sinusoid (the paper's a sin(2 pi f t)), 2 deck (the inputs deck.roll, deck.rollRate, deck.rollAcceleration)", Fixed, Kind::INTEGER.with_min(1.0).with_max(2.0), 1, ReferenceSource::index, ReferenceSource::from_index, reference.source);
    REFERENCE_AMPLITUDE = 51: real_parameter("reference.amplitude", "Amplitude a of the sinusoidal desired roll (in [-pi, pi])", Tunable, ANGLE, 0.17453292519943295, reference.amplitude);
    REFERENCE_FREQUENCY = 52: real_parameter("reference.frequency", "Frequency f of the sinusoidal desired roll (>= 0)", Tunable, Kind::real("Hz", None).with_min(0.0), 0.2, reference.frequency);
    CONTROLLER_LAMBDA = 60: real_parameter("controller.lambda", "Reference-velocity gain lambda (>= 0)", Tunable, Kind::real("1/s", None).with_min(0.0), 4.0, controller.lambda);
    CONTROLLER_KD = 61: real_parameter("controller.kd", "Derivative gain K_D (>= 0)", Tunable, Kind::real("N.m.s/rad", None).with_min(0.0), 5.0, controller.kd);
    CONTROLLER_KP = 62: real_parameter("controller.kp", "Proportional gain K_P (>= 0; 0 = pure reference-velocity form)", Tunable, Kind::real("N.m/rad", None).with_min(0.0), 0.0, controller.kp);
    CONTROLLER_TORQUE_LIMIT = 63: real_parameter("controller.torqueLimit", "Symmetric saturation of the control torque (>= 0)", Tunable, Kind::real("N.m", None).with_min(0.0), 100.0, controller.torque_limit);
    SOLVER_RELATIVE_TOLERANCE = 70: real_parameter("solver.relativeTolerance", "Relative tolerance of the integrator's local error (fmi2SetupExperiment's tolerance overrides it)", Tunable, Kind::real("1", None).with_min(0.0).with_max(1.0), 1e-8, solver.relative_tolerance);
    SOLVER_ABSOLUTE_TOLERANCE = 71: real_parameter("solver.absoluteTolerance", "Absolute tolerance of the local error, in state units (rad, m, rad/s, m/s)", Tunable, Kind::real("1", None).with_min(0.0), 1e-8, solver.absolute_tolerance);
    SOLVER_MAX_STEP = 72: real_parameter("solver.maxStep", "Largest internal integration step", Tunable, Kind::real("s", None).with_min(0.0), 0.1, solver.max_step);
    DECK_ROLL = 100: input("deck.roll", "Desired roll when reference.source = deck (FlexGear frame: = -ship roll)", Kind::real("rad", DEG), deck_roll);
    DECK_ROLL_RATE = 101: input("deck.rollRate", "Rate of deck.roll", Kind::real("rad/s", Some("deg/s")), deck_roll_rate);
    DECK_ROLL_ACCELERATION = 102: input("deck.rollAcceleration", "Acceleration of deck.roll", Kind::real("rad/s2", None), deck_roll_acceleration);
    DISTURBANCE_TORQUE = 103: input("disturbance.torque", "External torque on the fuselage, counter-clockwise positive", Kind::real("N.m", None), disturbance_torque);
    ROLL = 200: output("fuselage.roll", "Fuselage roll angle theta (counter-clockwise positive)", Kind::real("rad", DEG), roll);
    ROLL_RATE = 201: output("fuselage.rollRate", "Fuselage roll rate", Kind::real("rad/s", Some("deg/s")), roll_rate);
    ROLL_ACCELERATION = 202: output("fuselage.rollAcceleration", "Fuselage roll acceleration", Kind::real("rad/s2", None), roll_acceleration);
    REFERENCE_ROLL = 203: output("reference.roll", "Desired roll theta_d", Kind::real("rad", DEG), reference_roll);
    REFERENCE_ROLL_RATE = 204: output("reference.rollRate", "Desired roll rate", Kind::real("rad/s", Some("deg/s")), reference_rate);
    CONTROL_TORQUE = 205: output("control.torque", "Saturated control torque u on the fuselage", Kind::real("N.m", None), control_torque);
    CONTROL_ERROR = 206: output("control.error", "Tracking error theta - theta_d", Kind::real("rad", DEG), control_error);
    LEG_R_Q1 = 210: output("legR.q1", "Right-leg Ritz coordinate q1", Kind::real("m", MM), legs[0].q[0]);
    LEG_R_Q2 = 211: output("legR.q2", "Right-leg Ritz coordinate q2", Kind::real("m", MM), legs[0].q[1]);
    LEG_R_Q1RATE = 212: output("legR.q1Rate", "Rate of legR.q1", Kind::real("m/s", None), legs[0].q_rate[0]);
    LEG_R_Q2RATE = 213: output("legR.q2Rate", "Rate of legR.q2", Kind::real("m/s", None), legs[0].q_rate[1]);
    LEG_R_TIP_DEFLECTION = 214: output("legR.tipDeflection", "Right tip deflection along the leg normal (up for the paper geometry)", Kind::real("m", MM), legs[0].tip_deflection);
    LEG_R_TIP_SLOPE = 215: output("legR.tipSlope", "Right tip slope relative to the undeformed leg", Kind::real("rad", DEG), legs[0].tip_slope);
    LEG_R_ROOT_MOMENT = 216: output("legR.rootMoment", "Bending moment at the right leg's root (whole leg)", Kind::real("N.m", None), legs[0].root_moment);
    LEG_R_ROOT_STRESS = 217: output("legR.rootStress", "Bending stress at the right leg's root (each link)", Kind::real("Pa", Some("MPa")), legs[0].root_stress);
    LEG_R_STRESS_RATIO = 218: output("legR.stressRatio", "Right root stress over the allowable stress (>= 1 means yield)", Kind::real("1", None), legs[0].stress_ratio);
    LEG_L_Q1 = 220: output("legL.q1", "Left-leg Ritz coordinate q1", Kind::real("m", MM), legs[1].q[0]);
    LEG_L_Q2 = 221: output("legL.q2", "Left-leg Ritz coordinate q2", Kind::real("m", MM), legs[1].q[1]);
    LEG_L_Q1RATE = 222: output("legL.q1Rate", "Rate of legL.q1", Kind::real("m/s", None), legs[1].q_rate[0]);
    LEG_L_Q2RATE = 223: output("legL.q2Rate", "Rate of legL.q2", Kind::real("m/s", None), legs[1].q_rate[1]);
    LEG_L_TIP_DEFLECTION = 224: output("legL.tipDeflection", "Left tip deflection along the leg normal (down for the paper geometry)", Kind::real("m", MM), legs[1].tip_deflection);
    LEG_L_TIP_SLOPE = 225: output("legL.tipSlope", "Left tip slope relative to the undeformed leg", Kind::real("rad", DEG), legs[1].tip_slope);
    LEG_L_ROOT_MOMENT = 226: output("legL.rootMoment", "Bending moment at the left leg's root (whole leg)", Kind::real("N.m", None), legs[1].root_moment);
    LEG_L_ROOT_STRESS = 227: output("legL.rootStress", "Bending stress at the left leg's root (each link)", Kind::real("Pa", Some("MPa")), legs[1].root_stress);
    LEG_L_STRESS_RATIO = 228: output("legL.stressRatio", "Left root stress over the allowable stress (>= 1 means yield)", Kind::real("1", None), legs[1].stress_ratio);
    ENERGY_KINETIC = 230: output("energy.kinetic", "Kinetic energy T of fuselage and legs", Kind::real("J", None), kinetic_energy);
    ENERGY_POTENTIAL = 231: output("energy.potential", "Elastic energy plus the legs' gravity potential (from the centre's height)", Kind::real("J", None), potential_energy);
    ENERGY_TOTAL = 232: output("energy.total", "energy.kinetic + energy.potential", Kind::real("J", None), total_energy);
    ANGULAR_MOMENTUM = 233: output("angularMomentum", "Angular momentum about the fuselage centre", Kind::real("kg.m2/s", None), angular_momentum);
    POWER_INPUT = 234: output("power.input", "Power of control and disturbance torques, (u + tau) * rollRate", Kind::real("W", None), input_power);
    POWER_DISSIPATED = 235: output("power.dissipated", "Power dissipated by structural damping in the legs", Kind::real("W", None), dissipated_power);
    GRAVITY_TORQUE = 236: output("gravity.torque", "Torque of gravity on the legs about the centre", Kind::real("N.m", None), gravity_torque);
    GEAR_TOTAL_INERTIA = 300: calculated("gear.totalInertia", "J = fuselage inertia + undeformed legs about the centre (the controller's inertia)", Kind::real("kg.m2", None), FlexGearFmu::gear_total_inertia);
    LEG_NATURAL_FREQUENCY = 301: calculated("leg.naturalFrequency", "First natural frequency of the clamped leg (Ritz)", Kind::real("Hz", None), FlexGearFmu::leg_natural_frequency);
    LEG_MASS = 302: calculated("leg.mass", "Mass of one leg (all its links)", Kind::real("kg", None), FlexGearFmu::leg_mass);
    LEG_MAX_TIP_SLOPE = 303: calculated("leg.maxTipSlope", "Stress-limited tip slope of a link under a pure end moment (paper Eq. 23)", Kind::real("rad", DEG), FlexGearFmu::leg_max_tip_slope);
    GEAR_MAX_GROUND_ANGLE = 304: calculated("gear.maxGroundAngle", "Largest ground angle the legs reach (PRB 1R, rigid offset = leg.length): at leg.maxTipSlope, or at the steepest pose when the legs may bend further", Kind::real("rad", DEG), FlexGearFmu::gear_max_ground_angle);
}

/// Everything `modelDescription.xml` says about FlexGear.
pub static MODEL_INFO: ModelInfo = ModelInfo {
    model_name: "FlexGear",
    model_identifier: "FlexGear",
    description: "Compliant robotic landing gear of a VTOL UAV: rigid fuselage rolling about its centre, two flexible Euler-Bernoulli legs (FFRF, 2-term Ritz), reference-velocity PD roll control (Drones 2025, 9(6), 434)",
    author: "FlexGear project",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "FlexGear project",
    license: "MIT",
    generation_tool: "flexgear build-fmu",
    units: fmi2_export::units::SI,
    enumerations: &[],
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, step_size: 0.001, tolerance: None },
    capabilities: CoSimulationCapabilities::STANDARD,
    variables: VARIABLES,
};
