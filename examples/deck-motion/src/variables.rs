//! DeckMotion's one variable table: value references, names, units,
//! descriptions and the model description metadata (FMU.md §1-2, DECK.md §3).

use fmi2_export::logger::STANDARD_LOG_CATEGORIES;
use fmi2_export::variable::*;

use crate::config::{KNOT, MAX_COMPONENTS, MIN_COMPONENTS};
use crate::sea_state::{FIRST_SEA_STATE, LAST_SEA_STATE};

/// Value references.
pub mod vr {
    use fmi2_export::variable::ValueReference;

    pub const ROLL: ValueReference = 1;
    pub const ROLL_RATE: ValueReference = 2;
    pub const ROLL_ACCELERATION: ValueReference = 3;
    pub const PITCH: ValueReference = 4;
    pub const PITCH_RATE: ValueReference = 5;
    pub const PITCH_ACCELERATION: ValueReference = 6;
    pub const HEAVE: ValueReference = 7;
    pub const HEAVE_RATE: ValueReference = 8;
    pub const HEAVE_ACCELERATION: ValueReference = 9;
    pub const SWAY: ValueReference = 10;
    pub const SWAY_RATE: ValueReference = 11;
    pub const SWAY_ACCELERATION: ValueReference = 12;
    pub const WAVE_ELEVATION: ValueReference = 13;

    pub const ROLL_NATURAL_PERIOD: ValueReference = 20;
    pub const SEA_SIGNIFICANT_WAVE_HEIGHT: ValueReference = 21;
    pub const SEA_PEAK_PERIOD: ValueReference = 22;

    pub const SEED: ValueReference = 100;
    pub const SEA_STATE: ValueReference = 101;
    pub const SIGNIFICANT_WAVE_HEIGHT: ValueReference = 102;
    pub const PEAK_PERIOD: ValueReference = 103;
    pub const SPECTRUM: ValueReference = 104;
    pub const SPREADING: ValueReference = 105;
    pub const WAVE_COMPONENTS: ValueReference = 106;
    pub const TIME_OFFSET: ValueReference = 107;
    pub const HEADING: ValueReference = 108;
    pub const SPEED: ValueReference = 109;
    pub const SHIP_LENGTH: ValueReference = 110;
    pub const SHIP_BEAM: ValueReference = 111;
    pub const SHIP_DRAFT: ValueReference = 112;
    pub const SHIP_METACENTRIC_HEIGHT: ValueReference = 113;
    pub const SHIP_BLOCK_COEFFICIENT: ValueReference = 114;
    pub const SHIP_ROLL_DAMPING_RATIO: ValueReference = 115;
    pub const SHIP_EFFECTIVE_SLOPE_COEFFICIENT: ValueReference = 116;
    pub const SPOT_X: ValueReference = 117;
    pub const SPOT_Y: ValueReference = 118;
    pub const SPOT_Z: ValueReference = 119;
}

/// Enumeration values of `spectrum`.
pub mod spectrum_item {
    pub const BRETSCHNEIDER: i32 = 1;
    pub const JONSWAP: i32 = 2;
    pub const REGULAR: i32 = 3;
}

/// Enumeration values of `spreading`.
pub mod spreading_item {
    pub const LONG_CRESTED: i32 = 1;
    pub const COSINE_SQUARED: i32 = 2;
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
) -> Variable {
    Variable::calculated(vr, name, description, Kind::real(unit, None))
}

/// A fixed Real parameter with `min` (if any).
const fn parameter(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    start: f64,
) -> Variable {
    let kind = Kind::Real {
        unit: Some(unit),
        display_unit,
        min,
        max: None,
        derivative_of: None,
    };
    Variable::parameter(
        vr,
        name,
        description,
        kind,
        Variability::Fixed,
        Start::Real(start),
    )
}

const fn integer(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    min: Option<i32>,
    max: Option<i32>,
    start: i32,
) -> Variable {
    let kind = Kind::Integer { min, max };
    Variable::parameter(
        vr,
        name,
        description,
        kind,
        Variability::Fixed,
        Start::Integer(start),
    )
}

const fn enumeration(
    vr: ValueReference,
    name: &'static str,
    description: &'static str,
    type_name: &'static str,
    start: i32,
) -> Variable {
    let kind = Kind::Enumeration { type_name };
    Variable::parameter(
        vr,
        name,
        description,
        kind,
        Variability::Fixed,
        Start::Enumeration(start),
    )
}

const DEG: Option<&str> = Some("deg");
const DEG_PER_S: Option<&str> = Some("deg/s");
const DEG_PER_S2: Option<&str> = Some("deg/s2");

/// The variable table, sorted by value reference.
pub static VARIABLES: &[Variable] = &[
    output(vr::ROLL, "roll", "Ship roll at the landing spot, > 0 starboard down (body axes x forward, y starboard, z down); FlexGear.deck.roll = -roll", "rad", DEG),
    output(vr::ROLL_RATE, "rollRate", "Time derivative of roll (exact), > 0 rolling to starboard", "rad/s", DEG_PER_S),
    output(vr::ROLL_ACCELERATION, "rollAcceleration", "Second time derivative of roll (exact)", "rad/s2", DEG_PER_S2),
    output(vr::PITCH, "pitch", "Ship pitch at the landing spot, > 0 bow up", "rad", DEG),
    output(vr::PITCH_RATE, "pitchRate", "Time derivative of pitch (exact)", "rad/s", DEG_PER_S),
    output(vr::PITCH_ACCELERATION, "pitchAcceleration", "Second time derivative of pitch (exact)", "rad/s2", DEG_PER_S2),
    output(vr::HEAVE, "heave", "Vertical displacement of the landing spot, > 0 down (ship heave plus roll and pitch times the lever arm)", "m", None),
    output(vr::HEAVE_RATE, "heaveRate", "Time derivative of heave (exact), > 0 moving down", "m/s", None),
    output(vr::HEAVE_ACCELERATION, "heaveAcceleration", "Second time derivative of heave (exact), > 0 down", "m/s2", None),
    output(vr::SWAY, "sway", "Transverse displacement of the landing spot, > 0 to starboard", "m", None),
    output(vr::SWAY_RATE, "swayRate", "Time derivative of sway (exact)", "m/s", None),
    output(vr::SWAY_ACCELERATION, "swayAcceleration", "Second time derivative of sway (exact)", "m/s2", None),
    output(vr::WAVE_ELEVATION, "waveElevation", "Undisturbed wave elevation at the ship's reference point, > 0 up", "m", None),
    calculated(vr::ROLL_NATURAL_PERIOD, "rollNaturalPeriod", "IMO roll period 2 C B / sqrt(GM), C = 0.373 + 0.023 B/T - 0.043 L/100", "s"),
    calculated(vr::SEA_SIGNIFICANT_WAVE_HEIGHT, "sea.significantWaveHeight", "Significant wave height in use: significantWaveHeight, or the seaState's if that is 0", "m"),
    calculated(vr::SEA_PEAK_PERIOD, "sea.peakPeriod", "Peak period in use: peakPeriod, or the seaState's if that is 0", "s"),
    integer(vr::SEED, "seed", "Seed of the ChaCha8 generator of wave phases, frequencies and directions: the same seed gives the same sea on every machine", None, None, 1),
    integer(vr::SEA_STATE, "seaState", "Sea state (Bales 1983 North Atlantic, 2..8) giving Hs and Tp where significantWaveHeight or peakPeriod is 0", Some(FIRST_SEA_STATE), Some(LAST_SEA_STATE), 6),
    parameter(vr::SIGNIFICANT_WAVE_HEIGHT, "significantWaveHeight", "Significant wave height Hs (regular sea: wave height); 0 = from seaState", "m", None, Some(0.0), 0.0),
    parameter(vr::PEAK_PERIOD, "peakPeriod", "Spectral peak period Tp (regular sea: wave period); 0 = from seaState", "s", None, Some(0.0), 0.0),
    enumeration(vr::SPECTRUM, "spectrum", "Wave spectrum, or one regular wave of height Hs and period Tp", "Spectrum", spectrum_item::BRETSCHNEIDER),
    enumeration(vr::SPREADING, "spreading", "Directional spreading of an irregular sea about heading", "Spreading", spreading_item::COSINE_SQUARED),
    integer(vr::WAVE_COMPONENTS, "waveComponents", "Number of random-phase wave components of an irregular sea", Some(MIN_COMPONENTS), Some(MAX_COMPONENTS), 200),
    parameter(vr::TIME_OFFSET, "timeOffset", "Added to the simulation time before the sea is evaluated: picks a window of the same sea", "s", None, None, 0.0),
    parameter(vr::HEADING, "heading", "Main direction the waves travel relative to the bow: 180 deg head seas, 90 deg waves from port, 0 following", "rad", DEG, None, 150.0 * std::f64::consts::PI / 180.0),
    parameter(vr::SPEED, "speed", "Ship speed through the water", "m/s", Some("kn"), Some(0.0), 15.0 * KNOT),
    parameter(vr::SHIP_LENGTH, "ship.length", "Waterline length L", "m", None, None, 132.0),
    parameter(vr::SHIP_BEAM, "ship.beam", "Beam B", "m", None, None, 17.4),
    parameter(vr::SHIP_DRAFT, "ship.draft", "Draught T", "m", None, None, 5.0),
    parameter(vr::SHIP_METACENTRIC_HEIGHT, "ship.metacentricHeight", "Transverse metacentric height GM", "m", None, None, 1.2),
    parameter(vr::SHIP_BLOCK_COEFFICIENT, "ship.blockCoefficient", "Block coefficient Cb in (0, 1]: the heave/pitch closed forms use a box of breadth Cb*B (1: DECK.md's box; an F124 is about 0.49)", "1", None, None, 1.0),
    parameter(vr::SHIP_ROLL_DAMPING_RATIO, "ship.rollDampingRatio", "Roll damping ratio in (0, 1)", "1", None, None, 0.08),
    parameter(vr::SHIP_EFFECTIVE_SLOPE_COEFFICIENT, "ship.effectiveSlopeCoefficient", "Fraction of the wave slope that drives roll (>= 0)", "1", None, None, 0.75),
    parameter(vr::SPOT_X, "spot.x", "Landing spot forward of the reference point (amidships, waterline); |spot.x| <= ship.length/2", "m", None, None, -55.0),
    parameter(vr::SPOT_Y, "spot.y", "Landing spot to starboard of the centreline; |spot.y| <= ship.beam/2", "m", None, None, 0.0),
    parameter(vr::SPOT_Z, "spot.z", "Landing spot below the waterline (negative: above)", "m", None, None, -5.0),
];

const RAD_TO_DEG: f64 = 180.0 / std::f64::consts::PI;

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

const fn degrees(name: &'static str) -> [DisplayUnit; 1] {
    [DisplayUnit {
        name,
        factor: RAD_TO_DEG,
        offset: 0.0,
    }]
}

static UNITS: &[UnitDefinition] = &[
    unit("1", BaseUnit::ONE, &[]),
    unit(
        "m",
        BaseUnit {
            m: 1,
            ..BaseUnit::ONE
        },
        &[],
    ),
    unit(
        "s",
        BaseUnit {
            s: 1,
            ..BaseUnit::ONE
        },
        &[],
    ),
    unit(
        "rad",
        BaseUnit {
            rad: 1,
            ..BaseUnit::ONE
        },
        &degrees("deg"),
    ),
    unit(
        "rad/s",
        BaseUnit {
            rad: 1,
            s: -1,
            ..BaseUnit::ONE
        },
        &degrees("deg/s"),
    ),
    unit(
        "rad/s2",
        BaseUnit {
            rad: 1,
            s: -2,
            ..BaseUnit::ONE
        },
        &degrees("deg/s2"),
    ),
    unit(
        "m/s",
        BaseUnit {
            m: 1,
            s: -1,
            ..BaseUnit::ONE
        },
        &[DisplayUnit {
            name: "kn",
            factor: 1.0 / KNOT,
            offset: 0.0,
        }],
    ),
    unit(
        "m/s2",
        BaseUnit {
            m: 1,
            s: -2,
            ..BaseUnit::ONE
        },
        &[],
    ),
];

static ENUMERATIONS: &[EnumerationType] = &[
    EnumerationType {
        name: "Spectrum",
        description: "Sea model",
        items: &[
            EnumerationItem {
                name: "bretschneider",
                description: "Bretschneider / ITTC two-parameter spectrum",
            },
            EnumerationItem {
                name: "jonswap",
                description: "JONSWAP spectrum, gamma = 3.3",
            },
            EnumerationItem {
                name: "regular",
                description: "one regular wave of height Hs and period Tp along heading",
            },
        ],
    },
    EnumerationType {
        name: "Spreading",
        description: "Directional spreading of an irregular sea",
        items: &[
            EnumerationItem {
                name: "longCrested",
                description: "all waves travel along heading",
            },
            EnumerationItem {
                name: "cosineSquared",
                description: "short-crested, cos^2 spreading about heading",
            },
        ],
    },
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
    enumerations: ENUMERATIONS,
    log_categories: STANDARD_LOG_CATEGORIES,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 600.0,
        step_size: 0.05,
        tolerance: None,
    },
    capabilities: CoSimulationCapabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
    },
    variables: VARIABLES,
};
