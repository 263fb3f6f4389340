//! THE variable table of FlexGear.fmu: one row per FMI variable (FMU.md §4),
//! with explicit, stable value references. The get/set dispatch of
//! [`crate::fmu`], `modelDescription.xml`, the unit definitions and the GUID
//! all come from here.

use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;

/// Value references. Never renumber: other people's system structures
/// refer to them. Blocks by causality: parameters below [`vr::FIRST_INPUT`],
/// then inputs, outputs and calculated parameters (checked by a test).
pub mod vr {
    use fmi2_export::variable::ValueReference as Vr;
    /// First value reference of the inputs block.
    pub const FIRST_INPUT: Vr = 100;
    /// First value reference of the outputs block.
    pub const FIRST_OUTPUT: Vr = 200;
    /// First value reference of the calculated parameters block.
    pub const FIRST_CALCULATED: Vr = 300;
    pub const FUSELAGE_MASS: Vr = 1;
    pub const FUSELAGE_RADIUS: Vr = 2;
    pub const FUSELAGE_INERTIA: Vr = 3;
    pub const LEG_LENGTH: Vr = 10;
    pub const LEG_THICKNESS: Vr = 11;
    pub const LEG_WIDTH: Vr = 12;
    pub const LEG_LINKS: Vr = 13;
    pub const LEG_YOUNGS_MODULUS: Vr = 14;
    pub const LEG_DENSITY: Vr = 15;
    pub const LEG_YIELD_STRENGTH: Vr = 16;
    pub const LEG_SAFETY_FACTOR: Vr = 17;
    pub const LEG_DAMPING_RATIO: Vr = 18;
    pub const LEG_ATTACH_ANGLE: Vr = 19;
    pub const LEG_SPLAY_ANGLE: Vr = 20;
    pub const GRAVITY: Vr = 30;
    pub const NONLINEAR: Vr = 31;
    pub const HOLD_ROLL: Vr = 32;
    pub const INIT_ROLL: Vr = 40;
    pub const INIT_ROLL_RATE: Vr = 41;
    pub const INIT_LEG_R_Q1: Vr = 42;
    pub const INIT_LEG_R_Q2: Vr = 43;
    pub const INIT_LEG_L_Q1: Vr = 44;
    pub const INIT_LEG_L_Q2: Vr = 45;
    pub const REFERENCE_SOURCE: Vr = 50;
    pub const REFERENCE_AMPLITUDE: Vr = 51;
    pub const REFERENCE_FREQUENCY: Vr = 52;
    pub const CONTROLLER_LAMBDA: Vr = 60;
    pub const CONTROLLER_KD: Vr = 61;
    pub const CONTROLLER_KP: Vr = 62;
    pub const CONTROLLER_TORQUE_LIMIT: Vr = 63;
    pub const SOLVER_RELATIVE_TOLERANCE: Vr = 70;
    pub const SOLVER_ABSOLUTE_TOLERANCE: Vr = 71;
    pub const SOLVER_MAX_STEP: Vr = 72;
    pub const DECK_ROLL: Vr = 100;
    pub const DECK_ROLL_RATE: Vr = 101;
    pub const DECK_ROLL_ACCELERATION: Vr = 102;
    pub const DISTURBANCE_TORQUE: Vr = 103;
    pub const ROLL: Vr = 200;
    pub const ROLL_RATE: Vr = 201;
    pub const ROLL_ACCELERATION: Vr = 202;
    pub const REFERENCE_ROLL: Vr = 203;
    pub const REFERENCE_ROLL_RATE: Vr = 204;
    pub const CONTROL_TORQUE: Vr = 205;
    pub const CONTROL_ERROR: Vr = 206;
    /// First of the nine outputs of the right leg (`legR.q1` … `legR.stressRatio`).
    pub const LEG_R_FIRST: Vr = 210;
    /// First of the nine outputs of the left leg.
    pub const LEG_L_FIRST: Vr = 220;
    pub const ENERGY_KINETIC: Vr = 230;
    pub const ENERGY_POTENTIAL: Vr = 231;
    pub const ENERGY_TOTAL: Vr = 232;
    pub const ANGULAR_MOMENTUM: Vr = 233;
    pub const POWER_INPUT: Vr = 234;
    pub const POWER_DISSIPATED: Vr = 235;
    pub const GRAVITY_TORQUE: Vr = 236;
    pub const GEAR_TOTAL_INERTIA: Vr = 300;
    pub const LEG_NATURAL_FREQUENCY: Vr = 301;
    pub const LEG_MASS: Vr = 302;
    pub const LEG_MAX_TIP_SLOPE: Vr = 303;
    pub const GEAR_MAX_GROUND_ANGLE: Vr = 304;
}

/// A Real parameter row of this table.
const fn parameter(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    start: f64,
    variability: Variability,
) -> Variable {
    let kind = Kind::real(unit, display_unit);
    Variable::parameter(vr, name, description, kind, variability, Start::Real(start))
}

const fn input(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
) -> Variable {
    Variable::real_input(vr, name, description, Kind::real(unit, display_unit))
}

const fn output(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
) -> Variable {
    Variable::output(vr, name, description, Kind::real(unit, display_unit))
}

const fn calculated(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
) -> Variable {
    Variable::calculated(vr, name, description, Kind::real(unit, display_unit))
}

use Variability::{Fixed, Tunable};

const DEG: Option<&str> = Some("deg");
const MM: Option<&str> = Some("mm");

/// Defaults of MODEL.md §8 (the same numbers as `Params::default()`, checked
/// by a test).
pub static VARIABLES: &[Variable] = &[
    parameter(vr::FUSELAGE_MASS, "fuselage.mass", "Fuselage mass (informative: the hub model's centre is fixed)", "kg", None, 20.0, Fixed),
    parameter(vr::FUSELAGE_RADIUS, "fuselage.radius", "Fuselage radius: distance from the roll centre to the leg roots", "m", MM, 0.15, Fixed),
    parameter(vr::FUSELAGE_INERTIA, "fuselage.inertia", "Fuselage moment of inertia about its centre", "kg.m2", None, 0.225, Fixed),
    parameter(vr::LEG_LENGTH, "leg.length", "Length l of each flexible link", "m", MM, 0.25, Fixed),
    parameter(vr::LEG_THICKNESS, "leg.thickness", "Thickness t of each link in the bending plane", "m", MM, 0.0025, Fixed),
    parameter(vr::LEG_WIDTH, "leg.width", "Width w of each link", "m", MM, 0.02, Fixed),
    Variable {
        vr: vr::LEG_LINKS,
        name: "leg.links",
        description: "Number n of identical parallel links per leg (>= 1), merged into one composite beam",
        kind: Kind::Integer { min: Some(1), max: None },
        causality: Causality::Parameter,
        variability: Fixed,
        initial: Some(Initial::Exact),
        start: Some(Start::Integer(2)),
    },
    parameter(vr::LEG_YOUNGS_MODULUS, "leg.youngsModulus", "Young's modulus E of the link material (Ti-13 default)", "Pa", Some("GPa"), 114e9, Fixed),
    parameter(vr::LEG_DENSITY, "leg.density", "Density of the link material", "kg/m3", None, 4820.0, Fixed),
    parameter(vr::LEG_YIELD_STRENGTH, "leg.yieldStrength", "Yield strength of the link material", "Pa", Some("MPa"), 1170e6, Fixed),
    parameter(vr::LEG_SAFETY_FACTOR, "leg.safetyFactor", "Safety factor: allowable stress = yield strength / safety factor", "1", None, 1.0, Fixed),
    parameter(vr::LEG_DAMPING_RATIO, "leg.dampingRatio", "Damping ratio of the first leg mode (stiffness-proportional damping; 0 = undamped)", "1", None, 0.01, Fixed),
    parameter(vr::LEG_ATTACH_ANGLE, "leg.attachAngle", "Angle of the leg roots below the body x-axis (0 = paper geometry)", "rad", DEG, 0.0, Fixed),
    parameter(vr::LEG_SPLAY_ANGLE, "leg.splayAngle", "Angle of the undeformed legs below the body x-axis (0 = horizontal legs)", "rad", DEG, 0.0, Fixed),
    parameter(vr::GRAVITY, "environment.gravity", "Gravitational acceleration, acting along -y", "m/s2", None, 9.81, Fixed),
    Variable {
        vr: vr::NONLINEAR,
        name: "model.nonlinear",
        description: "true: full FFRF model; false: the paper's linear model (constant inertia, no velocity-quadratic terms)",
        kind: Kind::Boolean,
        causality: Causality::Parameter,
        variability: Fixed,
        initial: Some(Initial::Exact),
        start: Some(Start::Boolean(true)),
    },
    Variable {
        vr: vr::HOLD_ROLL,
        name: "model.holdRoll",
        description: "Test-rig mode: lock the fuselage roll at init.roll so only the legs move",
        kind: Kind::Boolean,
        causality: Causality::Parameter,
        variability: Fixed,
        initial: Some(Initial::Exact),
        start: Some(Start::Boolean(false)),
    },
    parameter(vr::INIT_ROLL, "init.roll", "Initial fuselage roll angle (counter-clockwise positive)", "rad", DEG, 0.0, Fixed),
    parameter(vr::INIT_ROLL_RATE, "init.rollRate", "Initial fuselage roll rate", "rad/s", Some("deg/s"), 0.0, Fixed),
    parameter(vr::INIT_LEG_R_Q1, "init.legR.q1", "Initial right-leg Ritz coordinate q1 (the (x/l)^2 shape)", "m", MM, 7.5e-3, Fixed),
    parameter(vr::INIT_LEG_R_Q2, "init.legR.q2", "Initial right-leg Ritz coordinate q2 (the (x/l)^3 shape)", "m", MM, -2.5e-3, Fixed),
    parameter(vr::INIT_LEG_L_Q1, "init.legL.q1", "Initial left-leg Ritz coordinate q1 (along the left leg's normal, which points down)", "m", MM, -7.5e-3, Fixed),
    parameter(vr::INIT_LEG_L_Q2, "init.legL.q2", "Initial left-leg Ritz coordinate q2", "m", MM, 2.5e-3, Fixed),
    Variable {
        vr: vr::REFERENCE_SOURCE,
        name: "reference.source",
        description: "Desired-roll source: sinusoid (paper) or deck (the deck.* inputs)",
        kind: Kind::Enumeration { type_name: "ReferenceSource" },
        causality: Causality::Parameter,
        variability: Fixed,
        initial: Some(Initial::Exact),
        start: Some(Start::Enumeration(1)),
    },
    parameter(vr::REFERENCE_AMPLITUDE, "reference.amplitude", "Amplitude a of the sinusoidal desired roll", "rad", DEG, 0.17453292519943295, Tunable),
    parameter(vr::REFERENCE_FREQUENCY, "reference.frequency", "Frequency f of the sinusoidal desired roll (>= 0)", "Hz", None, 0.2, Tunable),
    parameter(vr::CONTROLLER_LAMBDA, "controller.lambda", "Reference-velocity gain lambda (>= 0)", "1/s", None, 4.0, Tunable),
    parameter(vr::CONTROLLER_KD, "controller.kd", "Derivative gain K_D (>= 0)", "N.m.s/rad", None, 5.0, Tunable),
    parameter(vr::CONTROLLER_KP, "controller.kp", "Proportional gain K_P (>= 0; 0 = pure reference-velocity form)", "N.m/rad", None, 0.0, Tunable),
    parameter(vr::CONTROLLER_TORQUE_LIMIT, "controller.torqueLimit", "Symmetric saturation of the control torque (>= 0)", "N.m", None, 100.0, Tunable),
    parameter(vr::SOLVER_RELATIVE_TOLERANCE, "solver.relativeTolerance", "Relative tolerance of the integrator's local error (fmi2SetupExperiment's tolerance overrides it)", "1", None, 1e-8, Tunable),
    parameter(vr::SOLVER_ABSOLUTE_TOLERANCE, "solver.absoluteTolerance", "Absolute tolerance of the local error, in state units (rad, m, rad/s, m/s)", "1", None, 1e-8, Tunable),
    parameter(vr::SOLVER_MAX_STEP, "solver.maxStep", "Largest internal integration step", "s", None, 0.1, Tunable),
    input(vr::DECK_ROLL, "deck.roll", "Desired roll when reference.source = deck (FlexGear frame: = -ship roll)", "rad", DEG),
    input(vr::DECK_ROLL_RATE, "deck.rollRate", "Rate of deck.roll", "rad/s", Some("deg/s")),
    input(vr::DECK_ROLL_ACCELERATION, "deck.rollAcceleration", "Acceleration of deck.roll", "rad/s2", None),
    input(vr::DISTURBANCE_TORQUE, "disturbance.torque", "External torque on the fuselage, counter-clockwise positive", "N.m", None),
    output(vr::ROLL, "fuselage.roll", "Fuselage roll angle theta (counter-clockwise positive)", "rad", DEG),
    output(vr::ROLL_RATE, "fuselage.rollRate", "Fuselage roll rate", "rad/s", Some("deg/s")),
    output(vr::ROLL_ACCELERATION, "fuselage.rollAcceleration", "Fuselage roll acceleration", "rad/s2", None),
    output(vr::REFERENCE_ROLL, "reference.roll", "Desired roll theta_d", "rad", DEG),
    output(vr::REFERENCE_ROLL_RATE, "reference.rollRate", "Desired roll rate", "rad/s", Some("deg/s")),
    output(vr::CONTROL_TORQUE, "control.torque", "Saturated control torque u on the fuselage", "N.m", None),
    output(vr::CONTROL_ERROR, "control.error", "Tracking error theta - theta_d", "rad", DEG),
    output(vr::LEG_R_FIRST, "legR.q1", "Right-leg Ritz coordinate q1", "m", MM),
    output(vr::LEG_R_FIRST + 1, "legR.q2", "Right-leg Ritz coordinate q2", "m", MM),
    output(vr::LEG_R_FIRST + 2, "legR.q1Rate", "Rate of legR.q1", "m/s", None),
    output(vr::LEG_R_FIRST + 3, "legR.q2Rate", "Rate of legR.q2", "m/s", None),
    output(vr::LEG_R_FIRST + 4, "legR.tipDeflection", "Right tip deflection along the leg normal (up for the paper geometry)", "m", MM),
    output(vr::LEG_R_FIRST + 5, "legR.tipSlope", "Right tip slope relative to the undeformed leg", "rad", DEG),
    output(vr::LEG_R_FIRST + 6, "legR.rootMoment", "Bending moment at the right leg's root (whole leg)", "N.m", None),
    output(vr::LEG_R_FIRST + 7, "legR.rootStress", "Bending stress at the right leg's root (each link)", "Pa", Some("MPa")),
    output(vr::LEG_R_FIRST + 8, "legR.stressRatio", "Right root stress over the allowable stress (>= 1 means yield)", "1", None),
    output(vr::LEG_L_FIRST, "legL.q1", "Left-leg Ritz coordinate q1", "m", MM),
    output(vr::LEG_L_FIRST + 1, "legL.q2", "Left-leg Ritz coordinate q2", "m", MM),
    output(vr::LEG_L_FIRST + 2, "legL.q1Rate", "Rate of legL.q1", "m/s", None),
    output(vr::LEG_L_FIRST + 3, "legL.q2Rate", "Rate of legL.q2", "m/s", None),
    output(vr::LEG_L_FIRST + 4, "legL.tipDeflection", "Left tip deflection along the leg normal (down for the paper geometry)", "m", MM),
    output(vr::LEG_L_FIRST + 5, "legL.tipSlope", "Left tip slope relative to the undeformed leg", "rad", DEG),
    output(vr::LEG_L_FIRST + 6, "legL.rootMoment", "Bending moment at the left leg's root (whole leg)", "N.m", None),
    output(vr::LEG_L_FIRST + 7, "legL.rootStress", "Bending stress at the left leg's root (each link)", "Pa", Some("MPa")),
    output(vr::LEG_L_FIRST + 8, "legL.stressRatio", "Left root stress over the allowable stress (>= 1 means yield)", "1", None),
    output(vr::ENERGY_KINETIC, "energy.kinetic", "Kinetic energy T of fuselage and legs", "J", None),
    output(vr::ENERGY_POTENTIAL, "energy.potential", "Elastic energy plus the legs' gravity potential (from the centre's height)", "J", None),
    output(vr::ENERGY_TOTAL, "energy.total", "energy.kinetic + energy.potential", "J", None),
    output(vr::ANGULAR_MOMENTUM, "angularMomentum", "Angular momentum about the fuselage centre", "kg.m2/s", None),
    output(vr::POWER_INPUT, "power.input", "Power of control and disturbance torques, (u + tau) * rollRate", "W", None),
    output(vr::POWER_DISSIPATED, "power.dissipated", "Power dissipated by structural damping in the legs", "W", None),
    output(vr::GRAVITY_TORQUE, "gravity.torque", "Torque of gravity on the legs about the centre", "N.m", None),
    calculated(vr::GEAR_TOTAL_INERTIA, "gear.totalInertia", "J = fuselage inertia + undeformed legs about the centre (the controller's inertia)", "kg.m2", None),
    calculated(vr::LEG_NATURAL_FREQUENCY, "leg.naturalFrequency", "First natural frequency of the clamped leg (Ritz)", "Hz", None),
    calculated(vr::LEG_MASS, "leg.mass", "Mass of one leg (all its links)", "kg", None),
    calculated(vr::LEG_MAX_TIP_SLOPE, "leg.maxTipSlope", "Stress-limited tip slope of a link under a pure end moment (paper Eq. 23)", "rad", DEG),
    calculated(vr::GEAR_MAX_GROUND_ANGLE, "gear.maxGroundAngle", "Largest ground angle the legs reach at leg.maxTipSlope (PRB 1R, rigid offset = leg.length)", "rad", DEG),
];

const fn unit(
    name: &'static str,
    base: BaseUnit,
    display_units: &'static [DisplayUnit],
) -> UnitDefinition {
    UnitDefinition {
        name,
        base,
        display_units,
    }
}

const ONE: BaseUnit = BaseUnit::ONE;
const DEG_DISPLAY: &[DisplayUnit] = &[DisplayUnit {
    name: "deg",
    factor: 57.29577951308232,
    offset: 0.0,
}];
const DEG_PER_S_DISPLAY: &[DisplayUnit] = &[DisplayUnit {
    name: "deg/s",
    factor: 57.29577951308232,
    offset: 0.0,
}];

/// Every unit the table uses, with SI base-unit exponents (FMI 2.0 §2.2.2).
pub static UNITS: &[UnitDefinition] = &[
    unit("1", ONE, &[]),
    unit("1/s", BaseUnit { s: -1, ..ONE }, &[]),
    unit("Hz", BaseUnit { s: -1, ..ONE }, &[]),
    unit(
        "J",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -2,
            ..ONE
        },
        &[],
    ),
    unit(
        "N.m",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -2,
            ..ONE
        },
        &[],
    ),
    unit(
        "N.m.s/rad",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -1,
            rad: -1,
            ..ONE
        },
        &[],
    ),
    unit(
        "N.m/rad",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -2,
            rad: -1,
            ..ONE
        },
        &[],
    ),
    unit(
        "Pa",
        BaseUnit {
            kg: 1,
            m: -1,
            s: -2,
            ..ONE
        },
        &[
            DisplayUnit {
                name: "MPa",
                factor: 1e-6,
                offset: 0.0,
            },
            DisplayUnit {
                name: "GPa",
                factor: 1e-9,
                offset: 0.0,
            },
        ],
    ),
    unit(
        "W",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -3,
            ..ONE
        },
        &[],
    ),
    unit("kg", BaseUnit { kg: 1, ..ONE }, &[]),
    unit("kg.m2", BaseUnit { kg: 1, m: 2, ..ONE }, &[]),
    unit(
        "kg.m2/s",
        BaseUnit {
            kg: 1,
            m: 2,
            s: -1,
            ..ONE
        },
        &[],
    ),
    unit(
        "kg/m3",
        BaseUnit {
            kg: 1,
            m: -3,
            ..ONE
        },
        &[],
    ),
    unit(
        "m",
        BaseUnit { m: 1, ..ONE },
        &[DisplayUnit {
            name: "mm",
            factor: 1e3,
            offset: 0.0,
        }],
    ),
    unit("m/s", BaseUnit { m: 1, s: -1, ..ONE }, &[]),
    unit("m/s2", BaseUnit { m: 1, s: -2, ..ONE }, &[]),
    unit("rad", BaseUnit { rad: 1, ..ONE }, DEG_DISPLAY),
    unit(
        "rad/s",
        BaseUnit {
            rad: 1,
            s: -1,
            ..ONE
        },
        DEG_PER_S_DISPLAY,
    ),
    unit(
        "rad/s2",
        BaseUnit {
            rad: 1,
            s: -2,
            ..ONE
        },
        &[],
    ),
    unit("s", BaseUnit { s: 1, ..ONE }, &[]),
];

/// `reference.source`.
pub static ENUMERATIONS: &[EnumerationType] = &[EnumerationType {
    name: "ReferenceSource",
    description: "Where the controller's desired roll comes from",
    items: &[
        EnumerationItem {
            name: "sinusoid",
            description: "a sin(2 pi f t), the paper's test",
        },
        EnumerationItem {
            name: "deck",
            description: "the inputs deck.roll, deck.rollRate, deck.rollAcceleration",
        },
    ],
}];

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
    units: UNITS,
    enumerations: ENUMERATIONS,
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, step_size: 0.001, tolerance: None },
    capabilities: CoSimulationCapabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 0,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
    },
    variables: VARIABLES,
};
