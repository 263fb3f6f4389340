//! DeckMotion's one variable table: value references, names, units,
//! descriptions and the model description metadata (docs/FMU.md §1-2, docs/DECK.md §3).

use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;

use crate::config::{SeaKind, HEADING_LIMIT, KNOT, MAX_COMPONENTS, MIN_COMPONENTS};
use crate::fmu::{seed_from_item, seed_item, DeckMotionFmu};
use crate::sea_state::{FIRST_SEA_STATE, LAST_SEA_STATE};
use crate::spreading::Spreading;

const DEG: Option<&str> = Some("deg");
const DEG_PER_S: Option<&str> = Some("deg/s");
const DEG_PER_S2: Option<&str> = Some("deg/s2");

fmi2_export::variable_table! {
    model = DeckMotionFmu;
    info = MODEL_INFO;
    ROLL = 1: output("roll", "Ship roll at the landing spot, > 0 starboard down (body axes x forward, y starboard, z down); FlexGear.deck.roll = -roll", Kind::real("rad", DEG), roll.value);
    ROLL_RATE = 2: output("rollRate", "Time derivative of roll (exact), > 0 rolling to starboard", Kind::real("rad/s", DEG_PER_S), roll.rate);
    ROLL_ACCELERATION = 3: output("rollAcceleration", "Second time derivative of roll (exact)", Kind::real("rad/s2", DEG_PER_S2), roll.acceleration);
    PITCH = 4: output("pitch", "Ship pitch at the landing spot, > 0 bow up", Kind::real("rad", DEG), pitch.value);
    PITCH_RATE = 5: output("pitchRate", "Time derivative of pitch (exact)", Kind::real("rad/s", DEG_PER_S), pitch.rate);
    PITCH_ACCELERATION = 6: output("pitchAcceleration", "Second time derivative of pitch (exact)", Kind::real("rad/s2", DEG_PER_S2), pitch.acceleration);
    HEAVE = 7: output("heave", "Vertical displacement of the landing spot, > 0 down (ship heave plus roll and pitch times the lever arm)", Kind::real("m", None), heave.value);
    HEAVE_RATE = 8: output("heaveRate", "Time derivative of heave (exact), > 0 moving down", Kind::real("m/s", None), heave.rate);
    HEAVE_ACCELERATION = 9: output("heaveAcceleration", "Second time derivative of heave (exact), > 0 down", Kind::real("m/s2", None), heave.acceleration);
    SWAY = 10: output("sway", "Transverse displacement of the landing spot, > 0 to starboard", Kind::real("m", None), sway.value);
    SWAY_RATE = 11: output("swayRate", "Time derivative of sway (exact)", Kind::real("m/s", None), sway.rate);
    SWAY_ACCELERATION = 12: output("swayAcceleration", "Second time derivative of sway (exact)", Kind::real("m/s2", None), sway.acceleration);
    WAVE_ELEVATION = 13: output("waveElevation", "Undisturbed wave elevation at the ship's reference point, > 0 up", Kind::real("m", None), elevation.value);
    ROLL_NATURAL_PERIOD = 20: calculated("rollNaturalPeriod", "IMO roll period 2 C B / sqrt(GM), C = 0.373 + 0.023 B/T - 0.043 L/100", Kind::real("s", None), DeckMotionFmu::roll_natural_period);
    SEA_SIGNIFICANT_WAVE_HEIGHT = 21: calculated("sea.significantWaveHeight", "Significant wave height in use: significantWaveHeight, or the seaState's if that is 0", Kind::real("m", None), DeckMotionFmu::significant_wave_height_in_use);
    SEA_PEAK_PERIOD = 22: calculated("sea.peakPeriod", "Peak period in use: peakPeriod, or the seaState's if that is 0", Kind::real("s", None), DeckMotionFmu::peak_period_in_use);
    SEED = 100: integer_parameter_via("seed", "Seed of the ChaCha8 generator of wave phases, frequencies and directions: the same seed gives the same sea on every machine", Fixed, Kind::INTEGER, 1, seed_item, seed_from_item, seed);
    SEA_STATE = 101: integer_parameter("seaState", "Sea state (Bales 1983 North Atlantic, 2..8) giving Hs and Tp where significantWaveHeight or peakPeriod is 0", Fixed, Kind::Integer { min: Some(FIRST_SEA_STATE), max: Some(LAST_SEA_STATE) }, 6, sea_state);
    SIGNIFICANT_WAVE_HEIGHT = 102: real_parameter("significantWaveHeight", "Significant wave height Hs (regular sea: wave height); 0 = from seaState", Fixed, Kind::real("m", None).with_min(0.0), 0.0, significant_wave_height);
    PEAK_PERIOD = 103: real_parameter("peakPeriod", "Spectral peak period Tp (regular sea: wave period); 0 = from seaState", Fixed, Kind::real("s", None).with_min(0.0), 0.0, peak_period);
    SPECTRUM = 104: integer_parameter_via("spectrum", "Wave spectrum: 1 Bretschneider/ITTC, 2 JONSWAP (gamma 3.3), 3 one regular wave of height Hs and period Tp along heading", Fixed, Kind::INTEGER.with_min(1.0).with_max(3.0), 1, SeaKind::code, SeaKind::from_code, sea);
    SPREADING = 105: integer_parameter_via("spreading", "Directional spreading of an irregular sea about heading: 1 long-crested (every wave along heading), 2 cos^2 short-crested", Fixed, Kind::INTEGER.with_min(1.0).with_max(2.0), 2, Spreading::code, Spreading::from_code, spreading);
    WAVE_COMPONENTS = 106: integer_parameter("waveComponents", "Number of random-phase wave components of an irregular sea", Fixed, Kind::Integer { min: Some(MIN_COMPONENTS), max: Some(MAX_COMPONENTS) }, 200, components);
    TIME_OFFSET = 107: real_parameter("timeOffset", "Added to the simulation time before the sea is evaluated: picks a window of the same sea", Fixed, Kind::real("s", None), 0.0, time_offset);
    HEADING = 108: real_parameter("heading", "Main direction the waves travel relative to the bow: 180 deg head seas, 90 deg waves from port, 0 following (in [-2 pi, 2 pi]: both the 0..360 and the -180..180 deg conventions)", Fixed, Kind::real("rad", DEG).with_min(-HEADING_LIMIT).with_max(HEADING_LIMIT), 150.0 * std::f64::consts::PI / 180.0, heading);
    SPEED = 109: real_parameter("speed", "Ship speed through the water", Fixed, Kind::real("m/s", Some("kn")).with_min(0.0), 15.0 * KNOT, speed);
    SHIP_LENGTH = 110: real_parameter("ship.length", "Waterline length L", Fixed, Kind::real("m", None), 132.0, ship.length);
    SHIP_BEAM = 111: real_parameter("ship.beam", "Beam B", Fixed, Kind::real("m", None), 17.4, ship.beam);
    SHIP_DRAFT = 112: real_parameter("ship.draft", "Draught T", Fixed, Kind::real("m", None), 5.0, ship.draft);
    SHIP_METACENTRIC_HEIGHT = 113: real_parameter("ship.metacentricHeight", "Transverse metacentric height GM", Fixed, Kind::real("m", None), 1.2, ship.metacentric_height);
    SHIP_BLOCK_COEFFICIENT = 114: real_parameter("ship.blockCoefficient", "Block coefficient Cb in (0, 1]: the heave/pitch closed forms use a box of breadth Cb*B (1: docs/DECK.md's box; an F124 is about 0.49)", Fixed, Kind::real("1", None), 1.0, ship.block_coefficient);
    SHIP_ROLL_DAMPING_RATIO = 115: real_parameter("ship.rollDampingRatio", "Roll damping ratio in (0, 1)", Fixed, Kind::real("1", None), 0.08, ship.roll_damping_ratio);
    SHIP_EFFECTIVE_SLOPE_COEFFICIENT = 116: real_parameter("ship.effectiveSlopeCoefficient", "Fraction of the wave slope that drives roll (>= 0)", Fixed, Kind::real("1", None), 0.75, ship.effective_slope_coefficient);
    SPOT_X = 117: real_parameter("spot.x", "Landing spot forward of the reference point (amidships, waterline); |spot.x| <= ship.length/2", Fixed, Kind::real("m", None), -55.0, spot.x);
    SPOT_Y = 118: real_parameter("spot.y", "Landing spot to starboard of the centreline; |spot.y| <= ship.beam/2", Fixed, Kind::real("m", None), 0.0, spot.y);
    SPOT_Z = 119: real_parameter("spot.z", "Landing spot below the waterline (negative: above)", Fixed, Kind::real("m", None), -5.0, spot.z);
}

#[rustfmt::skip]
static UNITS: &[UnitDefinition] = &[
    UnitDefinition::new("1", BaseUnit::ONE, &[]),
    UnitDefinition::new("m", BaseUnit { m: 1, ..BaseUnit::ONE }, &[]),
    UnitDefinition::new("s", BaseUnit { s: 1, ..BaseUnit::ONE }, &[]),
    UnitDefinition::new("rad", BaseUnit { rad: 1, ..BaseUnit::ONE }, &[DisplayUnit::degrees("deg")]),
    UnitDefinition::new("rad/s", BaseUnit { rad: 1, s: -1, ..BaseUnit::ONE }, &[DisplayUnit::degrees("deg/s")]),
    UnitDefinition::new("rad/s2", BaseUnit { rad: 1, s: -2, ..BaseUnit::ONE }, &[DisplayUnit::degrees("deg/s2")]),
    UnitDefinition::new("m/s", BaseUnit { m: 1, s: -1, ..BaseUnit::ONE }, &[DisplayUnit { name: "kn", factor: 1.0 / KNOT, offset: 0.0 }]),
    UnitDefinition::new("m/s2", BaseUnit { m: 1, s: -2, ..BaseUnit::ONE }, &[]),
];

/// The model description metadata.
pub static MODEL_INFO: ModelInfo = ModelInfo {
    model_name: "DeckMotion",
    model_identifier: "DeckMotion",
    description: "Helideck landing-spot motion of a frigate-like ship in a regular or irregular sea \
        (body axes x forward, y starboard, z down; roll > 0 starboard down, pitch > 0 bow up, heave > 0 down; \
        FlexGear.deck.roll = -DeckMotion.roll)",
    author: "FlexGear project",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "FlexGear project",
    license: "MIT",
    generation_tool: "flexgear build-fmu",
    units: UNITS,
    enumerations: &[],
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 600.0,
        step_size: 0.05,
        tolerance: None,
    },
    capabilities: CoSimulationCapabilities {
        can_interpolate_inputs: false,
        max_input_derivative_order: 0,
        max_output_derivative_order: 1,
        ..CoSimulationCapabilities::STANDARD
    },
    variables: VARIABLES,
};
