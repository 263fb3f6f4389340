//! DeckMotion.fmu in process, behind the generic C entry points (the
//! functions the exported `fmi2*` symbols call): table, lifecycle,
//! parameters, refusals, output derivatives and FMU state.

use fmi2_testing::session;

use fmi2_describe::model_description::write_model_description;
use fmi2_export::entry as e;
use fmi2_export::guid::guid;
use fmi2_export::types::fmi2Status;
use fmi2_export::variable::{Kind, Start};
use fmi2_export::Fmi2Model;
use std::collections::HashSet;
use DeckMotion::config::{DeckConfig, SeaKind};
use DeckMotion::fmu::DeckMotionFmu;
use DeckMotion::variables::{vr, MODEL_INFO, VARIABLES};

type Session = session::Session<DeckMotionFmu>;

const STEP: f64 = 0.05;

fn output_derivative(s: &Session, vr: u32, order: i32) -> (fmi2Status, f64) {
    let mut x = f64::NAN;
    let status =
        unsafe { e::get_real_output_derivatives::<DeckMotionFmu>(s.c, &vr, 1, &order, &mut x) };
    (status, x)
}

fn real(s: &Session, vr: u32) -> f64 {
    let (status, x) = s.get_real(vr);
    assert_eq!(status, fmi2Status::Ok, "{:?}", s.logged());
    x
}

#[test]
fn the_table_is_sorted_unique_and_describes_itself() {
    let names: HashSet<_> = VARIABLES.iter().map(|v| v.name).collect();
    assert_eq!(names.len(), VARIABLES.len(), "duplicate names");
    assert!(VARIABLES.windows(2).all(|w| w[0].vr < w[1].vr));
    let xml = write_model_description(&MODEL_INFO, &guid(&MODEL_INFO)).unwrap();
    assert!(xml.contains(r#"maxOutputDerivativeOrder="1""#), "{xml}");
    assert!(xml.contains("FlexGear.deck.roll = -roll"));
    assert!(xml.contains("starboard down"));
}

#[test]
fn a_run_gives_the_library_motion_at_every_step() {
    let s = Session::initialized();
    let motion = DeckConfig::default().build().unwrap();
    let mut t = 0.0;
    for _ in 0..200 {
        assert_eq!(s.step(t, STEP), fmi2Status::Ok);
        t += STEP;
        let m = motion.at(t);
        assert_eq!(real(&s, vr::ROLL), m.roll.value);
        assert_eq!(real(&s, vr::PITCH_RATE), m.pitch.rate);
        assert_eq!(real(&s, vr::HEAVE_ACCELERATION), m.heave.acceleration);
        assert_eq!(real(&s, vr::SWAY), m.sway.value);
    }
    assert_eq!(s.terminate(), fmi2Status::Ok);
    assert_eq!(s.reset(), fmi2Status::Ok);
}

#[test]
fn output_derivatives_of_order_one_are_the_rate_outputs() {
    let s = Session::initialized();
    assert_eq!(s.step(0.0, 12.3), fmi2Status::Ok);
    let pairs = [
        (vr::ROLL, vr::ROLL_RATE),
        (vr::ROLL_RATE, vr::ROLL_ACCELERATION),
        (vr::PITCH, vr::PITCH_RATE),
        (vr::HEAVE, vr::HEAVE_RATE),
        (vr::SWAY, vr::SWAY_RATE),
        (vr::SWAY_RATE, vr::SWAY_ACCELERATION),
    ];
    for (output, derivative) in pairs {
        let (status, x) = output_derivative(&s, output, 1);
        assert_eq!(status, fmi2Status::Ok, "{:?}", s.logged());
        assert_eq!(x, real(&s, derivative), "vr {output}");
    }
    let (status, _) = output_derivative(&s, vr::ROLL, 2);
    assert_ne!(status, fmi2Status::Ok);
}

#[test]
fn sea_state_and_explicit_values_set_the_sea() {
    let s = Session::new();
    assert_eq!(s.set_integer(vr::SEA_STATE, 5), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(real(&s, vr::SEA_SIGNIFICANT_WAVE_HEIGHT), 3.25);
    assert_eq!(real(&s, vr::SEA_PEAK_PERIOD), 9.7);
    assert_eq!(s.set_real(vr::PEAK_PERIOD, 11.0), fmi2Status::Ok);
    assert_eq!(real(&s, vr::SEA_PEAK_PERIOD), 11.0);
    assert_eq!(s.exit(), fmi2Status::Ok);
}

#[test]
fn the_time_offset_picks_a_later_window_of_the_same_sea() {
    let offset = 600.0;
    let s = Session::new();
    assert_eq!(s.set_real(vr::TIME_OFFSET, offset), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 1.0), fmi2Status::Ok);
    let motion = DeckConfig::default().build().unwrap();
    assert_eq!(real(&s, vr::ROLL), motion.at(offset + 1.0).roll.value);
}

/// The trial's `heading = 400` (rad, most likely meant as degrees) is
/// refused when set, with the variable, the bound and the value; one turn
/// either way is accepted in both conventions.
#[test]
fn a_heading_beyond_one_turn_is_refused_with_its_rule_and_value() {
    for (heading, message) in [
        (400.0, "heading must be <= 6.283185307179586, got 400"),
        (-7.0, "heading must be >= -6.283185307179586, got -7"),
    ] {
        let s = Session::new();
        assert_eq!(s.set_real(vr::HEADING, heading), fmi2Status::Error);
        let logged = s.last_error();
        assert!(
            logged.ends_with(message),
            "{logged:?} should end with {message:?}"
        );
    }
    for heading in [
        -std::f64::consts::TAU,
        -1.5,
        0.0,
        4.7,
        std::f64::consts::TAU,
    ] {
        let s = Session::new();
        assert_eq!(
            s.set_real(vr::HEADING, heading),
            fmi2Status::Ok,
            "{heading}"
        );
        s.initialize();
        assert_eq!(s.step(0.0, STEP), fmi2Status::Ok);
    }
}

#[test]
fn bad_parameters_are_refused_with_their_names() {
    let s = Session::new();
    for (vr, value, name) in [
        (vr::SIGNIFICANT_WAVE_HEIGHT, -1.0, "significantWaveHeight"),
        (vr::PEAK_PERIOD, -5.0, "peakPeriod"),
        (vr::SPEED, -2.0, "speed"),
    ] {
        assert_eq!(s.set_real(vr, value), fmi2Status::Error);
        let message = s.last_error();
        assert!(message.contains(name), "{message}");
        assert_eq!(s.reset(), fmi2Status::Ok);
    }
    // Outside the ship: refused at fmi2ExitInitializationMode.
    assert_eq!(s.set_real(vr::SPOT_X, 80.0), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Error);
    let message = s.last_error();
    assert!(
        message.contains("spot.x = 80 m is outside the ship"),
        "{message}"
    );
    assert_ne!(s.step(0.0, STEP), fmi2Status::Ok);
}

/// `spectrum` and `spreading` are Integers with `min`/`max` (libcosim and
/// Ecos ignore FMI Enumerations): the start is the default's code, every
/// code in range is taken and reads back, and one outside is refused when
/// set, with the variable, the bound and the value.
#[test]
fn spectrum_and_spreading_codes_out_of_range_are_refused_with_their_names() {
    for (vr, name, start, max) in [
        (vr::SPECTRUM, "spectrum", 1, 3),
        (vr::SPREADING, "spreading", 2, 2),
    ] {
        let v = VARIABLES.iter().find(|v| v.vr == vr).unwrap();
        assert_eq!((v.name, v.start), (name, Some(Start::Integer(start))));
        let range = Kind::Integer {
            min: Some(1),
            max: Some(max),
        };
        assert_eq!(v.kind, range, "{name}");
        let s = Session::new();
        assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
        assert_eq!(s.enter(), fmi2Status::Ok);
        assert_eq!(s.get_integer(vr), (fmi2Status::Ok, start), "{name}");
        for code in 1..=max {
            assert_eq!(s.set_integer(vr, code), fmi2Status::Ok, "{name} = {code}");
            assert_eq!(s.get_integer(vr), (fmi2Status::Ok, code), "{name}");
        }
        for (code, message) in [
            (0, format!("{name} must be >= 1, got 0")),
            (max + 1, format!("{name} must be <= {max}, got {}", max + 1)),
        ] {
            assert_eq!(
                s.set_integer(vr, code),
                fmi2Status::Error,
                "{name} = {code}"
            );
            let logged = s.last_error();
            assert!(
                logged.ends_with(&message),
                "{logged:?} should end with {message:?}"
            );
            assert_eq!(s.reset(), fmi2Status::Ok);
        }
    }
}

/// `spectrum = 3` set through the FMI layer runs the library's regular sea
/// (one wave of height Hs and period Tp), not the default irregular one.
#[test]
fn spectrum_code_3_runs_the_regular_wave() {
    let s = Session::new();
    assert_eq!(s.set_integer(vr::SPECTRUM, 3), fmi2Status::Ok);
    s.initialize();
    let regular = DeckConfig {
        sea: SeaKind::Regular,
        ..DeckConfig::default()
    }
    .build()
    .unwrap();
    let irregular = DeckConfig::default().build().unwrap();
    let mut t = 0.0;
    for _ in 0..100 {
        assert_eq!(s.step(t, STEP), fmi2Status::Ok);
        t += STEP;
        let roll = real(&s, vr::ROLL);
        assert_eq!(roll, regular.at(t).roll.value);
        assert_ne!(roll, irregular.at(t).roll.value);
    }
}

#[test]
fn a_saved_and_serialized_state_resumes_the_same_series() {
    let s = Session::new();
    assert_eq!(s.set_integer(vr::SEED, 42), fmi2Status::Ok);
    assert_eq!(s.set_real(vr::SHIP_BEAM, 16.0), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 10.0), fmi2Status::Ok);
    let (status, state) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    let bytes = s.serialize(state);
    assert_eq!(s.step(10.0, 5.0), fmi2Status::Ok);
    let later = real(&s, vr::HEAVE);

    let (status, restored) = s.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    assert_eq!(s.set_state(restored), fmi2Status::Ok);
    assert_eq!(s.get_integer(vr::SEED), (fmi2Status::Ok, 42));
    assert_eq!(real(&s, vr::SHIP_BEAM), 16.0);
    assert_eq!(s.step(10.0, 5.0), fmi2Status::Ok);
    assert_eq!(real(&s, vr::HEAVE), later);
    s.free_state(state);
    s.free_state(restored);
    assert!(DeckMotionFmu::deserialize(&bytes[..bytes.len() - 1]).is_err());
}
