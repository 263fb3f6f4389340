//! The FMI 2.0 Co-Simulation state machine, checked against the standard's
//! table (FMI 2.0.4 §4.2.4), transcribed here independently of the layer's
//! own masks.

use fmi2_export::entry as e;
use fmi2_export::types::*;

use super::probe::*;

/// The states a session can be driven into, by the standard's names
/// (`fatal` last).
static STATES: [&str; 7] = [
    "instantiated",
    "initializationMode",
    "stepComplete",
    "stepFailed",
    "terminated",
    "error",
    "fatal",
];

/// A session in `state`.
fn session_in(state: &str) -> Session {
    let s = Session::new();
    match state {
        "instantiated" => {}
        "initializationMode" => {
            assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
            assert_eq!(s.enter(), fmi2Status::Ok);
        }
        _ => {
            assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
            assert_eq!(s.enter(), fmi2Status::Ok);
            assert_eq!(s.exit(), fmi2Status::Ok);
        }
    }
    match state {
        "stepFailed" => {
            assert_eq!(s.set_boolean(IN_DISCARD, true), fmi2Status::Ok);
            assert_eq!(s.step(0.0, 0.1), fmi2Status::Discard);
        }
        "terminated" => assert_eq!(s.terminate(), fmi2Status::Ok),
        "error" => assert_eq!(s.step(1.0, 0.1), fmi2Status::Error),
        "fatal" => {
            assert_eq!(s.set_boolean(IN_PANIC, true), fmi2Status::Ok);
            assert_eq!(s.step(0.0, 0.1), fmi2Status::Fatal);
        }
        _ => {}
    }
    s.logged();
    s
}

/// `f` on the FMU state of a fresh initialized session (the donor), which is
/// freed afterwards.
fn with_donor_state<T>(f: impl FnOnce(&Session, fmi2FMUstate) -> T) -> T {
    let donor = Session::initialized();
    let (_, state) = donor.get_state();
    let out = f(&donor, state);
    donor.free_state(state);
    out
}

/// Each instance function with a call that is legal apart from the state,
/// and the states in which FMI 2.0.4 §4.2.4 allows it.
fn table() -> Vec<(&'static str, Call, &'static [&'static str])> {
    // Every state but `fatal`; of those, every one but `instantiated`.
    let live: &'static [&str] = &STATES[..6];
    let read: &'static [&str] = &STATES[1..6];
    const WRITE: &[&str] = &["instantiated", "initializationMode", "stepComplete"];
    const STATUS: &[&str] = &["stepComplete", "stepFailed", "terminated"];
    vec![
        (
            "fmi2SetDebugLogging",
            |s| unsafe { e::set_debug_logging::<Probe>(s.c, 1, 0, std::ptr::null()) },
            live,
        ),
        (
            "fmi2SetupExperiment",
            |s| s.setup(None, 0.0, None),
            &["instantiated"],
        ),
        (
            "fmi2EnterInitializationMode",
            |s| s.enter(),
            &["instantiated"],
        ),
        (
            "fmi2ExitInitializationMode",
            |s| s.exit(),
            &["initializationMode"],
        ),
        (
            "fmi2Terminate",
            |s| s.terminate(),
            &["stepComplete", "stepFailed"],
        ),
        ("fmi2Reset", |s| s.reset(), live),
        ("fmi2GetReal", |s| s.get_real(OUT_REAL).0, read),
        ("fmi2GetInteger", |s| s.get_integer(P_COUNT).0, read),
        ("fmi2GetBoolean", |s| s.get_boolean(P_FLAG).0, read),
        ("fmi2GetString", |s| s.get_string(P_LABEL).0, read),
        ("fmi2SetReal", |s| s.set_real(IN_REAL, 1.0), WRITE),
        ("fmi2SetInteger", |s| s.set_integer(P_COUNT, 2), WRITE),
        ("fmi2SetBoolean", |s| s.set_boolean(P_FLAG, true), WRITE),
        ("fmi2SetString", |s| s.set_string(P_LABEL, "x"), WRITE),
        (
            "fmi2GetFMUstate",
            |s| {
                let (status, state) = s.get_state();
                if !state.is_null() {
                    s.free_state(state);
                }
                status
            },
            live,
        ),
        (
            "fmi2SetFMUstate",
            |s| with_donor_state(|_, state| s.set_state(state)),
            live,
        ),
        (
            "fmi2FreeFMUstate",
            |s| s.free_state(std::ptr::null_mut()),
            live,
        ),
        (
            "fmi2SerializedFMUstateSize",
            |s| {
                with_donor_state(|_, state| {
                    let mut size = 0;
                    unsafe { e::serialized_fmu_state_size::<Probe>(s.c, state, &mut size) }
                })
            },
            live,
        ),
        (
            "fmi2SerializeFMUstate",
            |s| {
                with_donor_state(|donor, state| {
                    let mut bytes = donor.serialize(state);
                    unsafe {
                        e::serialize_fmu_state::<Probe>(
                            s.c,
                            state,
                            bytes.as_mut_ptr().cast(),
                            bytes.len(),
                        )
                    }
                })
            },
            live,
        ),
        (
            "fmi2DeSerializeFMUstate",
            |s| {
                let bytes = with_donor_state(|donor, state| donor.serialize(state));
                let (status, mine) = s.deserialize(&bytes);
                if !mine.is_null() {
                    s.free_state(mine);
                }
                status
            },
            live,
        ),
        (
            "fmi2SetRealInputDerivatives",
            |s| unsafe { e::set_real_input_derivatives::<Probe>(s.c, &IN_REAL, 1, &1, &0.5) },
            WRITE,
        ),
        (
            "fmi2GetRealOutputDerivatives",
            |s| {
                let mut x = 0.0;
                unsafe { e::get_real_output_derivatives::<Probe>(s.c, &OUT_REAL, 1, &1, &mut x) }
            },
            &["stepComplete", "stepFailed", "terminated", "error"],
        ),
        ("fmi2DoStep", |s| s.step(0.0, 0.1), &["stepComplete"]),
        (
            "fmi2CancelStep",
            |s| unsafe { e::cancel_step::<Probe>(s.c) },
            live,
        ),
        (
            "fmi2GetDirectionalDerivative",
            |s| unsafe { e::get_directional_derivative::<Probe>(s.c) },
            read,
        ),
        ("fmi2GetRealStatus", |s| s.real_status(2).0, STATUS),
        ("fmi2GetBooleanStatus", |s| s.boolean_status(3).0, STATUS),
        (
            "fmi2GetStatus",
            |s| {
                let mut x = fmi2Status::Ok;
                unsafe { e::get_status::<Probe>(s.c, 0, &mut x) }
            },
            STATUS,
        ),
        (
            "fmi2GetIntegerStatus",
            |s| {
                let mut x = 0;
                unsafe { e::get_integer_status::<Probe>(s.c, 0, &mut x) }
            },
            STATUS,
        ),
        (
            "fmi2GetStringStatus",
            |s| {
                let mut x = std::ptr::null();
                unsafe { e::get_string_status::<Probe>(s.c, 1, &mut x) }
            },
            STATUS,
        ),
    ]
}

#[test]
fn every_call_is_refused_exactly_in_the_states_the_standard_forbids() {
    let table = table();
    assert_eq!(
        table.len(),
        30,
        "every instance function but fmi2FreeInstance"
    );
    for (function, call, allowed) in table {
        for state in STATES {
            let s = session_in(state);
            let status = call(&s);
            let refusal = format!("{function}: not allowed in state {state}");
            let messages: Vec<String> = s.logged().into_iter().map(|r| r.message).collect();
            if allowed.contains(&state) {
                assert!(
                    !messages.iter().any(|m| m.contains("not allowed in state")),
                    "{function} in {state} refused: {messages:?}"
                );
            } else {
                assert_eq!(status, fmi2Status::Error, "{function} in {state}");
                assert_eq!(messages, vec![refusal], "{function} in {state}");
            }
        }
    }
}

#[test]
fn the_normal_lifecycle_runs_to_terminate() {
    let s = Session::new();
    assert_eq!(s.set_real(IN_REAL, 2.0), fmi2Status::Ok);
    assert_eq!(s.setup(Some(1e-6), 0.0, Some(1.0)), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    let h = 0.125; // exact in binary, so y = 2·t exactly
    for n in 0..8 {
        assert_eq!(s.step(f64::from(n) * h, h), fmi2Status::Ok);
    }
    assert_eq!(s.get_real(OUT_REAL), (fmi2Status::Ok, 2.0));
    assert_eq!(s.real_status(2), (fmi2Status::Ok, 1.0));
    assert_eq!(s.boolean_status(3), (fmi2Status::Ok, FMI2_FALSE));
    assert_eq!(s.terminate(), fmi2Status::Ok);
    assert_eq!(s.boolean_status(3), (fmi2Status::Ok, FMI2_TRUE));
    assert!(
        s.logged().is_empty(),
        "nothing logged with logging off and no errors"
    );
}

#[test]
fn after_an_error_only_diagnosis_reset_and_restore_are_accepted() {
    let s = Session::initialized();
    let (_, saved) = s.get_state();
    assert_eq!(s.step(0.5, 0.1), fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2DoStep: currentCommunicationPoint = 0.5 does not match the instance time 0"
    );
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Error);
    assert_eq!(s.last_error(), "fmi2DoStep: not allowed in state error");
    assert_eq!(s.set_real(IN_REAL, 1.0), fmi2Status::Error);
    assert_eq!(s.get_real(OUT_REAL), (fmi2Status::Ok, 0.0));
    // Restore the saved state: stepping works again.
    assert_eq!(s.set_state(saved), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Ok);
    assert_eq!(s.free_state(saved), fmi2Status::Ok);
    // Or reset: a fresh run.
    assert_eq!(s.step(1.0, 0.1), fmi2Status::Error);
    assert_eq!(s.reset(), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Ok);
}

#[test]
fn a_panic_becomes_fatal_and_only_free_remains() {
    let s = Session::initialized();
    assert_eq!(s.set_boolean(IN_PANIC, true), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Fatal);
    let records = s.logged();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].status, fmi2Status::Fatal);
    assert_eq!(records[0].category, "logStatusFatal");
    assert!(
        records[0]
            .message
            .starts_with("fmi2DoStep: internal error (panic): probe panic requested at t = 0"),
        "{}",
        records[0].message
    );
    for status in [
        s.get_real(OUT_REAL).0,
        s.reset(),
        s.get_state().0,
        s.step(0.0, 0.1),
    ] {
        assert_eq!(status, fmi2Status::Error);
    }
    assert_eq!(s.last_error(), "fmi2DoStep: not allowed in state fatal");
    // Drop frees the instance: fmi2FreeInstance is accepted in `fatal`.
}

#[test]
fn a_discarded_step_reports_where_it_stopped_and_can_be_rolled_back() {
    let s = Session::initialized();
    assert_eq!(s.set_real(IN_REAL, 1.0), fmi2Status::Ok);
    let (_, before) = s.get_state();
    assert_eq!(s.set_boolean(IN_DISCARD, true), fmi2Status::Ok);
    let h = 0.25;
    assert_eq!(s.step(0.0, h), fmi2Status::Discard);
    assert_eq!(s.real_status(2), (fmi2Status::Ok, DISCARD_FRACTION * h));
    assert_eq!(s.boolean_status(3), (fmi2Status::Ok, FMI2_TRUE));
    assert_eq!(s.step(DISCARD_FRACTION * h, h), fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2DoStep: not allowed in state stepFailed"
    );

    let s = Session::initialized();
    assert_eq!(s.set_real(IN_REAL, 1.0), fmi2Status::Ok);
    assert_eq!(s.set_boolean(IN_DISCARD, true), fmi2Status::Ok);
    assert_eq!(s.step(0.0, h), fmi2Status::Discard);
    assert_eq!(s.set_state(before), fmi2Status::Ok);
    assert_eq!(s.boolean_status(3), (fmi2Status::Ok, FMI2_FALSE));
    assert_eq!(s.step(0.0, h), fmi2Status::Ok);
    assert_eq!(s.get_real(OUT_REAL), (fmi2Status::Ok, h));
    s.free_state(before);
}

#[test]
fn unsupported_functions_name_their_capability() {
    let s = Session::initialized();
    assert_eq!(unsafe { e::cancel_step::<Probe>(s.c) }, fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2CancelStep: not supported: fmi2DoStep is synchronous (canRunAsynchronuously=false)"
    );
    let s = Session::initialized();
    let status = unsafe { e::get_directional_derivative::<Probe>(s.c) };
    assert_eq!(status, fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2GetDirectionalDerivative: not supported by this FMU (providesDirectionalDerivative=false)"
    );
}

#[test]
fn status_queries_answer_or_discard() {
    let s = Session::initialized();
    let mut status_value = fmi2Status::Ok;
    assert_eq!(
        unsafe { e::get_status::<Probe>(s.c, 0, &mut status_value) },
        fmi2Status::Discard
    );
    assert_eq!(s.real_status(2), (fmi2Status::Ok, 0.0));
    assert_eq!(s.real_status(3).0, fmi2Status::Discard);
    assert_eq!(s.real_status(9).0, fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2GetRealStatus: invalid fmi2StatusKind 9"
    );
}

#[test]
fn instantiate_refuses_wrong_arguments_with_a_reason() {
    let log = fmi2_testing::log_capture::LogCapture::new();
    let callbacks = log.callbacks();
    let name = cstring("probe");
    let good = cstring(&fmi2_export::guid::guid(
        <Probe as fmi2_export::Table>::info(),
    ));
    let wrong = cstring("{00000000-0000-0000-0000-000000000000}");
    let (empty, blank) = (cstring(""), cstring(" \t "));
    let cases: [(*const std::ffi::c_char, i32, *const std::ffi::c_char, &str); 6] = [
        (name.as_ptr(), 1, wrong.as_ptr(), "fmi2Instantiate: fmuGUID \"{00000000-0000-0000-0000-000000000000}\" does not match this binary's GUID"),
        (name.as_ptr(), 0, good.as_ptr(), "fmi2Instantiate: fmuType ModelExchange not supported: this FMU implements Co-Simulation only"),
        (std::ptr::null(), 1, good.as_ptr(), "fmi2Instantiate: instanceName must not be NULL"),
        (empty.as_ptr(), 1, good.as_ptr(), "fmi2Instantiate: instanceName must not be empty or blank, got \"\""),
        (blank.as_ptr(), 1, good.as_ptr(), "fmi2Instantiate: instanceName must not be empty or blank, got \" \\t \""),
        (name.as_ptr(), 1, std::ptr::null(), "fmi2Instantiate: fmuGUID must not be NULL"),
    ];
    for (instance_name, fmu_type, guid, expected) in cases {
        let c = unsafe {
            e::instantiate::<Probe>(
                instance_name,
                fmu_type,
                guid,
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(c.is_null(), "{expected}");
        let messages = log.messages();
        assert!(
            messages.last().is_some_and(|m| m.starts_with(expected)),
            "{messages:?} vs {expected}"
        );
    }
    let c = unsafe {
        e::instantiate::<Probe>(
            name.as_ptr(),
            1,
            good.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL callbacks refused");
    let c = unsafe {
        e::instantiate::<Probe>(
            name.as_ptr(),
            7,
            good.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert_eq!(
        log.messages().last().map(String::as_str),
        Some("fmi2Instantiate: invalid fmuType 7")
    );
}

#[test]
fn null_instances_are_refused_without_a_crash() {
    let null = std::ptr::null_mut();
    let mut x = 0.0;
    unsafe {
        assert_eq!(e::do_step::<Probe>(null, 0.0, 0.1, 0), fmi2Status::Error);
        assert_eq!(
            e::get_real::<Probe>(null, &OUT_REAL, 1, &mut x),
            fmi2Status::Error
        );
        assert_eq!(e::reset::<Probe>(null), fmi2Status::Error);
        e::free_instance::<Probe>(null);
    }
}

#[test]
fn the_step_is_checked_before_the_model_runs() {
    for (h, message) in [
        (
            0.0,
            "fmi2DoStep: communicationStepSize = 0 must be positive and finite",
        ),
        (
            -0.1,
            "fmi2DoStep: communicationStepSize = -0.1 must be positive and finite",
        ),
        (
            f64::NAN,
            "fmi2DoStep: communicationStepSize = NaN must be positive and finite",
        ),
        (
            f64::INFINITY,
            "fmi2DoStep: communicationStepSize = inf must be positive and finite",
        ),
    ] {
        let s = Session::initialized();
        assert_eq!(s.step(0.0, h), fmi2Status::Error);
        assert_eq!(s.last_error(), message);
    }
    let s = Session::initialized();
    assert_eq!(s.step(f64::NAN, 0.1), fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2DoStep: currentCommunicationPoint = NaN does not match the instance time 0"
    );
}

#[test]
fn a_defined_stop_time_is_respected_and_drift_tolerated() {
    let s = Session::new();
    assert_eq!(s.setup(None, 0.0, Some(0.3)), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    // 0.1 + 0.1 + 0.1 = 0.30000000000000004 > 0.3: within the time tolerance.
    let mut t = 0.0;
    for _ in 0..3 {
        assert_eq!(s.step(t, 0.1), fmi2Status::Ok);
        t += 0.1;
    }
    assert_eq!(s.step(t, 0.1), fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2DoStep: the step to t = 0.4 passes the stop time 0.3 set by fmi2SetupExperiment"
    );
}

#[test]
fn setup_experiment_checks_its_arguments() {
    for (tolerance, start, stop, message) in [
        (
            Some(-1e-6),
            0.0,
            None,
            "fmi2SetupExperiment: tolerance must be positive and finite, got -0.000001",
        ),
        (
            None,
            f64::NAN,
            None,
            "fmi2SetupExperiment: startTime must be finite, got NaN",
        ),
        (
            None,
            1.0,
            Some(0.5),
            "fmi2SetupExperiment: stopTime must be finite and >= startTime = 1, got 0.5",
        ),
    ] {
        let s = Session::new();
        assert_eq!(s.setup(tolerance, start, stop), fmi2Status::Error);
        assert_eq!(s.last_error(), message);
    }
}

#[test]
fn instances_in_threads_equal_a_serial_run() {
    fn run(u: f64) -> f64 {
        let s = Session::initialized();
        assert_eq!(s.set_real(IN_REAL, u), fmi2Status::Ok);
        for n in 0..1000 {
            assert_eq!(s.step(f64::from(n) * 1e-3, 1e-3), fmi2Status::Ok);
        }
        s.get_real(OUT_REAL).1
    }
    let serial: Vec<f64> = (0..8).map(|k| run(f64::from(k))).collect();
    let threads: Vec<_> = (0..8)
        .map(|k| std::thread::spawn(move || run(f64::from(k))))
        .collect();
    let parallel: Vec<f64> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(serial, parallel);
}
