//! THE variable table of FlexGearLanding.fmu (docs/LANDING.md §2-§7,
//! docs/FMU.md): one row per FMI variable, the only place a variable is
//! written ([`fmi2_export::variable_table!`]).
//!
//! Blocks by causality: parameters below 200, inputs from 200, outputs from
//! 300, calculated parameters from 500 (checked by a test). The parameters
//! shared with FlexGear.fmu keep its names. The `min` of a parameter that
//! must be positive is 0 (FMI bounds are inclusive); the model refuses 0
//! itself with the rule `> 0`.
//!
//! Frames (docs/LANDING.md §1-§2): the ship's transverse plane seen from
//! astern, x to starboard, y up, angles counter-clockwise positive. From
//! DeckMotion.fmu: `deck.x = sway`, `deck.y = -heave`, `deck.roll = -roll`
//! (and the same for the rates).

use flexgear::landing::params::{ChainKind, Engage, LandingReference};
use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;
use std::f64::consts::PI;

use crate::fmu::FlexGearLandingFmu;

const DEG: Option<&str> = Some("deg");
/// The range of the angle parameters \[rad\]: half a turn either way,
/// `[-pi, pi]` (the table's `min`/`max`, so the layer refuses a value
/// outside with the variable, the bound and the value). Every attitude and
/// leg direction is reached once inside it; a value outside is the same
/// angle counted again or, far more likely, one in degrees (10 deg given
/// as 10 rad).
const ANGLE: Kind = Kind::real("rad", DEG).with_min(-PI).with_max(PI);
const DEG_PER_S: Option<&str> = Some("deg/s");
const MM: Option<&str> = Some("mm");
const MPA: Option<&str> = Some("MPa");

fmi2_export::variable_table! {
    model = FlexGearLandingFmu;
    info = MODEL_INFO;
    FUSELAGE_MASS = 1: real_parameter("fuselage.mass", "Fuselage mass m_f (legs and feet come on top)", Fixed, Kind::real("kg", None).with_min(0.0), 20.0, fuselage.mass);
    FUSELAGE_RADIUS = 2: real_parameter("fuselage.radius", "Fuselage radius r: distance from the centre C to the leg roots", Fixed, Kind::real("m", MM).with_min(0.0), 0.15, fuselage.radius);
    FUSELAGE_INERTIA = 3: real_parameter("fuselage.inertia", "Fuselage moment of inertia J_f about its centre", Fixed, Kind::real("kg.m2", None).with_min(0.0), 0.225, fuselage.inertia);
    LEG_LENGTH = 10: real_parameter("leg.length", "Length l of each flexible link", Fixed, Kind::real("m", MM).with_min(0.0), 0.4, leg.length);
    LEG_THICKNESS = 11: real_parameter("leg.thickness", "Thickness t of each link in the bending plane", Fixed, Kind::real("m", MM).with_min(0.0), 0.004, leg.thickness);
    LEG_WIDTH = 12: real_parameter("leg.width", "Width w of each link", Fixed, Kind::real("m", MM).with_min(0.0), 0.03, leg.width);
    LEG_LINKS = 13: integer_parameter("leg.links", "Number n of identical parallel links per leg (>= 1), merged into one composite beam", Fixed, Kind::INTEGER.with_min(1.0), 2, leg.links);
    LEG_YOUNGS_MODULUS = 14: real_parameter("leg.youngsModulus", "Young's modulus E of the link material (Ti-13 default)", Fixed, Kind::real("Pa", Some("GPa")).with_min(0.0), 114e9, leg.youngs_modulus);
    LEG_DENSITY = 15: real_parameter("leg.density", "Density of the link material", Fixed, Kind::real("kg/m3", None).with_min(0.0), 4820.0, leg.density);
    LEG_YIELD_STRENGTH = 16: real_parameter("leg.yieldStrength", "Yield strength of the link material", Fixed, Kind::real("Pa", MPA).with_min(0.0), 1170e6, leg.yield_strength);
    LEG_SAFETY_FACTOR = 17: real_parameter("leg.safetyFactor", "Safety factor: allowable stress = yield strength / safety factor", Fixed, Kind::real("1", None).with_min(0.0), 1.0, leg.safety_factor);
    LEG_DAMPING_RATIO = 18: real_parameter("leg.dampingRatio", "Damping ratio zeta of the clamped leg's first mode (joint dampers c_j = 2 zeta k_j / omega_1; 0 = undamped)", Fixed, Kind::real("1", None).with_min(0.0), 0.02, leg.damping_ratio);
    LEG_ATTACH_ANGLE = 19: real_parameter("leg.attachAngle", "Angle of the leg roots below the body x-axis (in [-pi, pi])", Fixed, ANGLE, 0.0, leg.attach_angle);
    LEG_SPLAY_ANGLE = 20: real_parameter("leg.splayAngle", "Angle of the undeformed legs below the body x-axis (> 0 points the legs down; in [-pi, pi])", Fixed, ANGLE, 0.8, leg.splay_angle);
    LEG_CHAIN = 21: integer_parameter_via("leg.chain", "Pseudo-rigid-body chain of each leg: 1 prb3r (Su 2009, three joints), 2 uniform (leg.joints joints)", Fixed, Kind::INTEGER.with_min(1.0).with_max(2.0), 1, ChainKind::code, ChainKind::from_code, chain.kind);
    LEG_JOINTS = 22: integer_parameter("leg.joints", "Joints N of the uniform chain (>= 1; leg.chain = 2): converges to the Euler-Bernoulli beam as N grows", Fixed, Kind::INTEGER.with_min(1.0), 10, chain.joints);
    FOOT_MASS = 30: real_parameter("foot.mass", "Point mass of each foot at the leg tip", Fixed, Kind::real("kg", None).with_min(0.0), 0.05, foot.mass);
    FOOT_RADIUS = 31: real_parameter("foot.radius", "Radius of each foot's contact disc, centred at the tip", Fixed, Kind::real("m", MM).with_min(0.0), 0.01, foot.radius);
    CONTACT_STIFFNESS = 40: real_parameter("contact.stiffness", "Penalty stiffness k_c of the foot-deck contact", Fixed, Kind::real("N/m", None).with_min(0.0), 2e5, contact.stiffness);
    CONTACT_DAMPING = 41: real_parameter("contact.damping", "Contact damping d_c, blended in over contact.transitionDepth (0 = elastic)", Fixed, Kind::real("N.s/m", None).with_min(0.0), 500.0, contact.damping);
    CONTACT_TRANSITION_DEPTH = 42: real_parameter("contact.transitionDepth", "Penetration delta_t over which the contact damping grows from 0 to d_c (continuous force at first contact)", Fixed, Kind::real("m", MM).with_min(0.0), 1e-3, contact.transition_depth);
    FRICTION_STATIC = 50: real_parameter("friction.static", "Static friction coefficient mu_s (>= friction.coulomb; both 0 = no friction)", Fixed, Kind::real("1", None).with_min(0.0), 0.7, friction.static_coefficient);
    FRICTION_COULOMB = 51: real_parameter("friction.coulomb", "Coulomb (sliding) friction coefficient mu_c, 0 < mu_c <= mu_s unless both are 0", Fixed, Kind::real("1", None).with_min(0.0), 0.6, friction.coulomb);
    FRICTION_STRIBECK_VELOCITY = 52: real_parameter("friction.stribeckVelocity", "Stribeck velocity v_s of the LuGre friction curve", Fixed, Kind::real("m/s", None).with_min(0.0), 0.01, friction.stribeck_velocity);
    FRICTION_SIGMA0 = 53: real_parameter("friction.sigma0", "LuGre bristle stiffness sigma_0 per unit normal force", Fixed, Kind::real("1/m", None).with_min(0.0), 1e4, friction.sigma0);
    FRICTION_SIGMA1 = 54: real_parameter("friction.sigma1", "LuGre bristle damping sigma_1 per unit normal force", Fixed, Kind::real("s/m", None).with_min(0.0), 4.0, friction.sigma1);
    FRICTION_SIGMA2 = 55: real_parameter("friction.sigma2", "LuGre viscous friction sigma_2 (only in contact)", Fixed, Kind::real("N.s/m", None).with_min(0.0), 0.0, friction.sigma2);
    VEHICLE_THRUST_RATIO = 60: real_parameter("vehicle.thrustRatio", "Embedded rotor thrust along the body axis as a fraction of the total weight (vehicle.thrust adds to it)", Fixed, Kind::real("1", None).with_min(0.0), 0.0, vehicle.thrust_ratio);
    GRAVITY = 61: real_parameter("environment.gravity", "Gravitational acceleration, acting along -y", Fixed, Kind::real("m/s2", None), 9.81, gravity);
    HOLD_FUSELAGE = 62: boolean_parameter("model.holdFuselage", "Test-rig mode: lock the fuselage's x, y and roll at their start values so only the legs move", Fixed, false, hold_fuselage);
    CONTROLLER_LAMBDA = 70: real_parameter("controller.lambda", "Reference-velocity gain lambda (>= 0)", Tunable, Kind::real("1/s", None).with_min(0.0), 2.0, controller.lambda);
    CONTROLLER_KD = 71: real_parameter("controller.kd", "Derivative gain K_D (>= 0; J lambda + K_D above about 10 N.m.s/rad destabilises a leg mode)", Tunable, Kind::real("N.m.s/rad", None).with_min(0.0), 5.0, controller.kd);
    CONTROLLER_KP = 72: real_parameter("controller.kp", "Proportional gain K_P (>= 0): the levelling stiffness", Tunable, Kind::real("N.m/rad", None).with_min(0.0), 4000.0, controller.kp);
    CONTROLLER_TORQUE_LIMIT = 73: real_parameter("controller.torqueLimit", "Symmetric saturation u_max of the belt torque (>= 0)", Tunable, Kind::real("N.m", None).with_min(0.0), 100.0, controller.torque_limit);
    CONTROLLER_ENABLED = 74: boolean_parameter("controller.enabled", "true: active gear (the belt levels the fuselage); false: passive gear (u = 0)", Fixed, true, activation.enabled);
    CONTROLLER_ENGAGE = 75: integer_parameter_via("controller.engage", "When the levelling loop engages: 1 at the first touchdown (weight on wheels), 0 at the start time", Fixed, Kind::INTEGER.with_min(0.0).with_max(1.0), 1, Engage::code, Engage::from_code, activation.engage);
    CONTROLLER_RAMP_TIME = 76: real_parameter("controller.rampTime", "Time over which u ramps up after engaging, u * min(1, (t - t_engage)/rampTime); 0 = no ramp", Fixed, Kind::real("s", None).with_min(0.0), 0.2, activation.ramp_time);
    REFERENCE_SOURCE = 80: integer_parameter_via("reference.source", "Desired-roll source: 0 level, 1 sinusoid (reference.amplitude, .frequency), 2 deck (deck.roll, .rollRate, .rollAcceleration), 3 input (reference.roll, .rollRate, .rollAcceleration)", Fixed, Kind::INTEGER.with_min(0.0).with_max(3.0), 0, LandingReference::code, LandingReference::from_code, reference.source);
    REFERENCE_AMPLITUDE = 81: real_parameter("reference.amplitude", "Amplitude a of the sinusoidal desired roll (reference.source = 1; in [-pi, pi])", Tunable, ANGLE, 0.17453292519943295, reference.amplitude);
    REFERENCE_FREQUENCY = 82: real_parameter("reference.frequency", "Frequency f of the sinusoidal desired roll (>= 0)", Tunable, Kind::real("Hz", None).with_min(0.0), 0.2, reference.frequency);
    INIT_CLEARANCE = 90: real_parameter("init.clearance", "Gap between the lowest foot and the deck at the start (>= 0)", Fixed, Kind::real("m", MM).with_min(0.0), 0.05, init.clearance);
    INIT_SINK_RATE = 91: real_parameter("init.sinkRate", "Downward speed of the fuselage at the start (inertial, > 0 descending)", Fixed, Kind::real("m/s", None), 0.5, init.sink_rate);
    INIT_LATERAL_VELOCITY = 92: real_parameter("init.lateralVelocity", "Inertial x speed of the fuselage at the start (> 0 to starboard)", Fixed, Kind::real("m/s", None), 0.0, init.lateral_velocity);
    INIT_OFFSET = 93: real_parameter("init.offset", "Start position along the deck from the landing spot (deck.x, deck.y)", Fixed, Kind::real("m", MM), 0.0, init.offset);
    INIT_ROLL = 94: real_parameter("init.roll", "Fuselage roll at the start (inertial, counter-clockwise positive; in [-pi, pi])", Fixed, ANGLE, 0.0, init.roll);
    INIT_ROLL_RATE = 95: real_parameter("init.rollRate", "Fuselage roll rate at the start", Fixed, Kind::real("rad/s", DEG_PER_S), 0.0, init.roll_rate);
    SOLVER_RELATIVE_TOLERANCE = 100: real_parameter("solver.relativeTolerance", "Relative tolerance of the integrator's local error (fmi2SetupExperiment's tolerance overrides it)", Tunable, Kind::real("1", None).with_min(0.0).with_max(1.0), 1e-6, solver.relative_tolerance);
    SOLVER_ABSOLUTE_TOLERANCE = 101: real_parameter("solver.absoluteTolerance", "Absolute tolerance of the local error, in state units (m, rad, m/s, rad/s)", Tunable, Kind::real("1", None).with_min(0.0), 1e-6, solver.absolute_tolerance);
    SOLVER_MAX_STEP = 102: real_parameter("solver.maxStep", "Largest internal integration step", Tunable, Kind::real("s", None).with_min(0.0), 0.2, solver.max_step);
    DECK_X = 200: input("deck.x", "Horizontal position of the landing spot D (= DeckMotion sway, > 0 to starboard)", Kind::real("m", None), deck_x);
    DECK_Y = 201: input("deck.y", "Height of the landing spot D (= -DeckMotion heave, > 0 up)", Kind::real("m", None), deck_y);
    DECK_ROLL = 202: input("deck.roll", "Deck roll phi, counter-clockwise positive seen from astern (= -DeckMotion roll)", Kind::real("rad", DEG), deck_roll);
    DECK_X_RATE = 203: input("deck.xRate", "Rate of deck.x (= DeckMotion swayRate)", Kind::real("m/s", None), deck_x_rate);
    DECK_Y_RATE = 204: input("deck.yRate", "Rate of deck.y (= -DeckMotion heaveRate)", Kind::real("m/s", None), deck_y_rate);
    DECK_ROLL_RATE = 205: input("deck.rollRate", "Rate of deck.roll (= -DeckMotion rollRate)", Kind::real("rad/s", DEG_PER_S), deck_roll_rate);
    DECK_ROLL_ACCELERATION = 206: input("deck.rollAcceleration", "Acceleration of deck.roll (= -DeckMotion rollAcceleration; the deck reference uses it)", Kind::real("rad/s2", None), deck_roll_acceleration);
    VEHICLE_THRUST = 210: input("vehicle.thrust", "Rotor thrust along the body axis from a flight model, added to vehicle.thrustRatio times the weight", Kind::real("N", None), thrust);
    VEHICLE_LATERAL_FORCE = 211: input("vehicle.lateralForce", "Inertial x force on the fuselage at its centre", Kind::real("N", None), lateral_force);
    VEHICLE_TORQUE = 212: input("vehicle.torque", "Roll torque on the fuselage, counter-clockwise positive", Kind::real("N.m", None), torque);
    REFERENCE_ROLL = 220: input("reference.roll", "Desired roll when reference.source = 3", Kind::real("rad", DEG), reference_roll);
    REFERENCE_ROLL_RATE = 221: input("reference.rollRate", "Rate of reference.roll", Kind::real("rad/s", DEG_PER_S), reference_roll_rate);
    REFERENCE_ROLL_ACCELERATION = 222: input("reference.rollAcceleration", "Acceleration of reference.roll", Kind::real("rad/s2", None), reference_roll_acceleration);
    FUSELAGE_X = 300: output_of(fuselage, "fuselage.x", "Horizontal position of the fuselage centre C", Kind::real("m", None), x);
    FUSELAGE_Y = 301: output_of(fuselage, "fuselage.y", "Height of the fuselage centre C", Kind::real("m", None), y);
    FUSELAGE_ROLL = 302: output_of(fuselage, "fuselage.roll", "Fuselage roll theta (inertial, counter-clockwise positive)", Kind::real("rad", DEG), roll);
    FUSELAGE_X_RATE = 303: output_of(fuselage, "fuselage.xRate", "Horizontal velocity of C", Kind::real("m/s", None), x_rate);
    FUSELAGE_Y_RATE = 304: output_of(fuselage, "fuselage.yRate", "Vertical velocity of C", Kind::real("m/s", None), y_rate);
    FUSELAGE_ROLL_RATE = 305: output_of(fuselage, "fuselage.rollRate", "Fuselage roll rate", Kind::real("rad/s", DEG_PER_S), roll_rate);
    FOOT_R_NORMAL_FORCE = 310: output("footR.normalForce", "Deck normal force on the right foot (penalty contact, >= 0)", Kind::real("N", None), now.feet[0].normal_force);
    FOOT_R_FRICTION_FORCE = 311: output("footR.frictionForce", "Deck friction force on the right foot along the deck (LuGre)", Kind::real("N", None), now.feet[0].friction_force);
    FOOT_R_PENETRATION = 312: output("footR.penetration", "Penetration of the right foot into the deck", Kind::real("m", MM), now.feet[0].penetration);
    FOOT_R_SLIP_VELOCITY = 313: output("footR.slipVelocity", "Velocity of the right foot's contact point along the deck, relative to the deck", Kind::real("m/s", None), now.feet[0].slip_velocity);
    FOOT_R_IN_CONTACT = 314: boolean_output("footR.inContact", "The right foot touches the deck", now.feet[0].in_contact);
    FOOT_R_POSITION_X = 315: output("footR.position.x", "Horizontal position of the right foot's centre", Kind::real("m", None), now.feet[0].position_x);
    FOOT_R_POSITION_Y = 316: output("footR.position.y", "Height of the right foot's centre", Kind::real("m", None), now.feet[0].position_y);
    FOOT_L_NORMAL_FORCE = 320: output("footL.normalForce", "Deck normal force on the left foot (penalty contact, >= 0)", Kind::real("N", None), now.feet[1].normal_force);
    FOOT_L_FRICTION_FORCE = 321: output("footL.frictionForce", "Deck friction force on the left foot along the deck (LuGre)", Kind::real("N", None), now.feet[1].friction_force);
    FOOT_L_PENETRATION = 322: output("footL.penetration", "Penetration of the left foot into the deck", Kind::real("m", MM), now.feet[1].penetration);
    FOOT_L_SLIP_VELOCITY = 323: output("footL.slipVelocity", "Velocity of the left foot's contact point along the deck, relative to the deck", Kind::real("m/s", None), now.feet[1].slip_velocity);
    FOOT_L_IN_CONTACT = 324: boolean_output("footL.inContact", "The left foot touches the deck", now.feet[1].in_contact);
    FOOT_L_POSITION_X = 325: output("footL.position.x", "Horizontal position of the left foot's centre", Kind::real("m", None), now.feet[1].position_x);
    FOOT_L_POSITION_Y = 326: output("footL.position.y", "Height of the left foot's centre", Kind::real("m", None), now.feet[1].position_y);
    LEG_R_ROOT_MOMENT = 330: output("legR.rootMoment", "Bending moment at the right leg's clamp (whole leg)", Kind::real("N.m", None), now.legs[0].root_moment);
    LEG_R_MAX_STRESS = 331: output("legR.maxStress", "Largest bending stress of the right leg's links, over the root and the joints", Kind::real("Pa", MPA), now.legs[0].max_stress);
    LEG_R_STRESS_RATIO = 332: output("legR.stressRatio", "legR.maxStress over the allowable stress (>= 1 means yield)", Kind::real("1", None), now.legs[0].stress_ratio);
    LEG_R_TIP_DEFLECTION = 333: output("legR.tipDeflection", "Right tip displacement normal to the undeformed leg, in the body frame", Kind::real("m", MM), now.legs[0].tip_deflection);
    LEG_L_ROOT_MOMENT = 340: output("legL.rootMoment", "Bending moment at the left leg's clamp (whole leg)", Kind::real("N.m", None), now.legs[1].root_moment);
    LEG_L_MAX_STRESS = 341: output("legL.maxStress", "Largest bending stress of the left leg's links, over the root and the joints", Kind::real("Pa", MPA), now.legs[1].max_stress);
    LEG_L_STRESS_RATIO = 342: output("legL.stressRatio", "legL.maxStress over the allowable stress (>= 1 means yield)", Kind::real("1", None), now.legs[1].stress_ratio);
    LEG_L_TIP_DEFLECTION = 343: output("legL.tipDeflection", "Left tip displacement normal to the undeformed leg, in the body frame", Kind::real("m", MM), now.legs[1].tip_deflection);
    ROLL_RELATIVE_TO_DECK = 350: output("fuselage.rollRelativeToDeck", "Fuselage roll relative to the deck, theta - phi", Kind::real("rad", DEG), now.roll_relative_to_deck);
    DECK_CLEARANCE = 351: output("fuselage.deckClearance", "Height of the fuselage's lowest point above the deck, (C - D).n - r (< 0: the fuselage hits the deck)", Kind::real("m", MM), now.deck_clearance);
    STABILITY_MARGIN = 352: output("stability.margin", "Distance along the deck from the centre of mass's projection to the nearer end of the contact segment (> 0 inside: stable)", Kind::real("m", MM), now.stability_margin);
    GEAR_FORCE_X = 353: output("gear.force.x", "Horizontal force of legs and belt on the fuselage", Kind::real("N", None), now.gear_force_x);
    GEAR_FORCE_Y = 354: output("gear.force.y", "Vertical force of legs and belt on the fuselage", Kind::real("N", None), now.gear_force_y);
    GEAR_TORQUE = 355: output("gear.torque", "Torque of legs and belt on the fuselage about its centre", Kind::real("N.m", None), now.gear_torque);
    ACTUATOR_TIP_MOMENT = 356: output("actuator.tipMoment", "Belt moment M_R on the right leg's last segment (M_L = M_R = -u/2)", Kind::real("N.m", None), now.actuator_tip_moment);
    CONTROL_TORQUE = 357: output("control.torque", "Net levelling torque u of the belt on the fuselage (ramped, saturated)", Kind::real("N.m", None), now.control_torque);
    CONTROL_ERROR = 358: output("control.error", "Levelling error theta - theta_d", Kind::real("rad", DEG), now.control_error);
    CONTROL_DESIRED_ROLL = 359: output("control.desiredRoll", "Desired roll theta_d of the source reference.source", Kind::real("rad", DEG), now.reference_roll);
    ENERGY_KINETIC = 360: output("energy.kinetic", "Kinetic energy of fuselage, legs and feet", Kind::real("J", None), now.energy_kinetic);
    ENERGY_POTENTIAL = 361: output("energy.potential", "Gravity, spring and contact potential energy", Kind::real("J", None), now.energy_potential);
    ENERGY_TOTAL = 362: output("energy.total", "energy.kinetic + energy.potential", Kind::real("J", None), now.energy_total);
    ENERGY_DISSIPATED = 363: output("energy.dissipated", "Energy dissipated so far by joint dampers, contact damping and friction", Kind::real("J", None), now.energy_dissipated);
    ENERGY_INPUT = 364: output("energy.input", "Work done so far by thrust, vehicle inputs, belt and deck: energy.total(t) - energy.total(0) = energy.input - energy.dissipated", Kind::real("J", None), now.energy_input);
    POWER_INPUT = 365: output("power.input", "Power of thrust, vehicle inputs, belt actuator and the moving deck", Kind::real("W", None), now.power_input);
    POWER_DISSIPATED = 366: output("power.dissipated", "Rate of energy.dissipated", Kind::real("W", None), now.power_dissipated);
    MOMENTUM_X = 370: output("momentum.x", "Horizontal linear momentum of the whole vehicle", Kind::real("kg.m/s", None), now.momentum_x);
    MOMENTUM_Y = 371: output("momentum.y", "Vertical linear momentum of the whole vehicle", Kind::real("kg.m/s", None), now.momentum_y);
    ANGULAR_MOMENTUM = 372: output("angularMomentum", "Angular momentum of the whole vehicle about the origin", Kind::real("kg.m2/s", None), now.angular_momentum);
    LANDING_TOUCHDOWN_TIME = 380: output_of(metrics, "landing.touchdownTime", "Time of the first contact of a foot with the deck (-1 before)", Kind::real("s", None), touchdown_time);
    LANDING_MAX_STRESS_RATIO = 381: output_of(metrics, "landing.maxStressRatio", "Largest stress ratio of either leg so far", Kind::real("1", None), max_stress_ratio);
    LANDING_MAX_NORMAL_FORCE = 382: output_of(metrics, "landing.maxNormalForce", "Largest normal force on either foot so far", Kind::real("N", None), max_normal_force);
    LANDING_MAX_SLIDE = 383: output_of(metrics, "landing.maxSlide", "Largest distance the midpoint of the contact points has moved along the deck since both feet touched (the gear sliding)", Kind::real("m", MM), max_slide);
    LANDING_MAX_SPREAD = 384: output_of(metrics, "landing.maxSpread", "Largest change of the feet's distance along the deck since both touched (the legs spreading under load)", Kind::real("m", MM), max_spread);
    LANDING_MAX_ROLL_ERROR = 385: output_of(metrics, "landing.maxRollError", "Largest |theta - theta_d| since the first touchdown", Kind::real("rad", DEG), max_roll_error);
    LANDING_TIPPED_OVER = 386: boolean_output_of(metrics, "landing.tippedOver", "Latched: |theta - phi| exceeded 60 deg or the fuselage touched the deck", tipped_over);
    GEAR_TOTAL_INERTIA = 500: calculated("gear.totalInertia", "Roll inertia J about C of fuselage, stubs, straight legs and feet (the controller's inertia)", Kind::real("kg.m2", None), FlexGearLandingFmu::gear_total_inertia);
    GEAR_TOTAL_MASS = 501: calculated("gear.totalMass", "Mass of fuselage, both legs and both feet (the weight is gear.totalMass times environment.gravity)", Kind::real("kg", None), FlexGearLandingFmu::gear_total_mass);
    LEG_MASS = 502: calculated("leg.mass", "Mass of one leg (all its links, without the foot)", Kind::real("kg", None), FlexGearLandingFmu::leg_mass);
    LEG_NATURAL_FREQUENCY = 503: calculated("leg.naturalFrequency", "First natural frequency of the clamped leg as a beam, 3.5160 sqrt(EI/(mu l^4)) / (2 pi)", Kind::real("Hz", None), FlexGearLandingFmu::leg_natural_frequency);
    LEG_MAX_TIP_SLOPE = 504: calculated("leg.maxTipSlope", "Stress-limited tip slope of a link under a pure end moment (paper Eq. 23)", Kind::real("rad", DEG), FlexGearLandingFmu::leg_max_tip_slope);
}

/// Everything `modelDescription.xml` says about FlexGearLanding.
pub static MODEL_INFO: ModelInfo = ModelInfo {
    model_name: "FlexGearLanding",
    model_identifier: "FlexGearLanding",
    description: "Touchdown and levelling of a VTOL UAV on a rolling, heaving deck: free fuselage, compliant legs as pseudo-rigid-body chains (PRB 3R or Hencky), penalty contact with LuGre friction, belt-driven levelling, landing loads, slide and tip-over margin",
    author: "FlexGear project",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "FlexGear project",
    license: "MIT",
    generation_tool: "flexgear build-fmu",
    units: fmi2_export::units::SI,
    enumerations: &[],
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 5.0,
        step_size: 0.001,
        tolerance: None,
    },
    capabilities: CoSimulationCapabilities::STANDARD,
    variables: VARIABLES,
};
