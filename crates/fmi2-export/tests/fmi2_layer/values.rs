//! Value access: lookup, types, NULL arrays, the per-variable set rules and
//! value validation, each refusal reaching the importer as `fmi2Error` with
//! its message.

use fmi2_export::entry as e;
use fmi2_export::types::*;

use super::probe::*;

#[test]
fn unknown_value_references_and_wrong_types_are_named() {
    let cases: [(Call, &str); 4] = [
        (
            |s| s.get_real(UNKNOWN).0,
            "fmi2GetReal: unknown value reference 999",
        ),
        (
            |s| s.get_real(P_COUNT).0,
            "fmi2GetReal: variable 'p.count' (vr 5) is of type Integer, not Real",
        ),
        (
            |s| s.get_integer(P_FLAG).0,
            "fmi2GetInteger: variable 'p.flag' (vr 7) is of type Boolean, not Integer",
        ),
        (
            |s| s.set_string(P_FIXED, "1"),
            "fmi2SetString: variable 'p.fixed' (vr 1) is of type Real, not String",
        ),
    ];
    for (call, message) in cases {
        let s = Session::initialized();
        assert_eq!(call(&s), fmi2Status::Error, "{message}");
        assert_eq!(s.last_error(), message);
    }
}

#[test]
fn arrays_may_be_null_only_when_empty() {
    let s = Session::initialized();
    let null_vr: *const u32 = std::ptr::null();
    let mut x = 0.0;
    assert_eq!(
        unsafe { e::get_real::<Probe>(s.c, null_vr, 0, std::ptr::null_mut()) },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe { e::set_real::<Probe>(s.c, null_vr, 0, std::ptr::null()) },
        fmi2Status::Ok
    );
    assert_eq!(
        unsafe { e::get_real::<Probe>(s.c, null_vr, 1, &mut x) },
        fmi2Status::Error
    );
    assert_eq!(
        s.last_error(),
        "fmi2GetReal: vr is NULL but its length is 1"
    );
    let s = Session::initialized();
    assert_eq!(
        unsafe { e::set_real::<Probe>(s.c, &IN_REAL, 1, std::ptr::null()) },
        fmi2Status::Error
    );
    assert_eq!(
        s.last_error(),
        "fmi2SetReal: value is NULL but its length is 1"
    );
    let s = Session::initialized();
    let null_string: fmi2String = std::ptr::null();
    assert_eq!(
        unsafe { e::set_string::<Probe>(s.c, &P_LABEL, 1, &null_string) },
        fmi2Status::Error
    );
    assert_eq!(s.last_error(), "fmi2SetString: value[0] must not be NULL");
    let s = Session::initialized();
    assert_eq!(
        unsafe { e::get_real_status::<Probe>(s.c, 2, std::ptr::null_mut()) },
        fmi2Status::Error
    );
    assert_eq!(s.last_error(), "fmi2GetRealStatus: value must not be NULL");
    let s = Session::initialized();
    assert_eq!(
        unsafe { e::get_fmu_state::<Probe>(s.c, std::ptr::null_mut()) },
        fmi2Status::Error
    );
    assert_eq!(s.last_error(), "fmi2GetFMUstate: FMUstate must not be NULL");
    let s = Session::initialized();
    assert_eq!(s.set_state(std::ptr::null_mut()), fmi2Status::Error);
    assert_eq!(s.last_error(), "fmi2SetFMUstate: FMUstate must not be NULL");
}

#[test]
fn several_values_in_one_call() {
    let s = Session::initialized();
    let vrs = [P_FIXED, P_TUNABLE, CALC_DOUBLE, C_PI];
    let mut values = [0.0; 4];
    assert_eq!(
        unsafe { e::get_real::<Probe>(s.c, vrs.as_ptr(), 4, values.as_mut_ptr()) },
        fmi2Status::Ok
    );
    assert_eq!(values, [2.0, 1.0, 4.0, std::f64::consts::PI]);
}

#[test]
fn only_parameters_and_inputs_can_be_set_and_fixed_ones_only_before_stepping() {
    let s = Session::new();
    assert_eq!(
        s.set_real(P_FIXED, 3.0),
        fmi2Status::Ok,
        "fixed parameter in instantiated"
    );
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(
        s.set_real(P_FIXED, 4.0),
        fmi2Status::Ok,
        "fixed parameter in initializationMode"
    );
    assert_eq!(s.set_integer(P_MODE, 2), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Ok);
    assert_eq!(s.get_real(CALC_DOUBLE), (fmi2Status::Ok, 8.0));
    assert_eq!(
        s.set_real(P_TUNABLE, 5.0),
        fmi2Status::Ok,
        "tunable parameter in stepComplete"
    );
    assert_eq!(
        s.set_real(IN_REAL, 6.0),
        fmi2Status::Ok,
        "input in stepComplete"
    );
    assert_eq!(s.set_boolean(P_FLAG, true), fmi2Status::Ok);
    assert_eq!(s.get_real(P_TUNABLE), (fmi2Status::Ok, 5.0));
    assert_eq!(s.get_integer(P_MODE), (fmi2Status::Ok, 2));

    for (set, message) in [
        (
            (|s: &Session| s.set_real(P_FIXED, 1.0)) as Call,
            "fmi2SetReal: parameter 'p.fixed' (vr 1) is fixed: it can be set only before fmi2ExitInitializationMode (state is stepComplete)",
        ),
        (|s| s.set_string(P_LABEL, "late"), "fmi2SetString: parameter 'p.label' (vr 8) is fixed: it can be set only before fmi2ExitInitializationMode (state is stepComplete)"),
        (|s| s.set_real(OUT_REAL, 1.0), "fmi2SetReal: variable 'out.real' (vr 4) has causality Output and cannot be set"),
        (|s| s.set_real(CALC_DOUBLE, 1.0), "fmi2SetReal: variable 'calc.double' (vr 9) has causality CalculatedParameter and cannot be set"),
        (|s| s.set_real(LOCAL_X, 1.0), "fmi2SetReal: variable 'local.x' (vr 13) has causality Local and cannot be set"),
        (|s| s.set_real(C_PI, 3.0), "fmi2SetReal: variable 'c.pi' (vr 14) is a constant"),
    ] {
        let s = Session::initialized();
        assert_eq!(set(&s), fmi2Status::Error, "{message}");
        assert_eq!(s.last_error(), message);
    }
    // Outputs cannot be set before initialization either.
    let s = Session::new();
    assert_eq!(s.set_real(OUT_REAL, 1.0), fmi2Status::Error);
}

#[test]
fn invalid_values_are_refused_with_the_variable_and_the_rule() {
    let cases: [(Call, &str); 8] = [
        (
            |s| s.set_real(P_TUNABLE, f64::NAN),
            "fmi2SetReal: p.tunable must be finite, got NaN",
        ),
        (
            |s| s.set_real(IN_REAL, f64::NEG_INFINITY),
            "fmi2SetReal: in.real must be finite, got -inf",
        ),
        (
            |s| s.set_real(P_FIXED, 60.0),
            "fmi2SetReal: p.fixed must be <= 50, got 60",
        ),
        (
            |s| s.set_real(P_FIXED, -1.0),
            "fmi2SetReal: p.fixed must be >= 0, got -1",
        ),
        (
            |s| s.set_real(P_FIXED, 0.0),
            "fmi2SetReal: p.fixed = 0 must be > 0",
        ),
        (
            |s| s.set_integer(P_COUNT, 11),
            "fmi2SetInteger: p.count must be <= 10, got 11",
        ),
        (
            |s| s.set_integer(P_MODE, 3),
            "fmi2SetInteger: p.mode must be an item of enumeration Mode (1..=2), got 3",
        ),
        (
            |s| s.set_integer(P_MODE, 0),
            "fmi2SetInteger: p.mode must be an item of enumeration Mode (1..=2), got 0",
        ),
    ];
    for (set, message) in cases {
        let s = Session::new();
        assert_eq!(set(&s), fmi2Status::Error, "{message}");
        let records = s.logged();
        assert_eq!(records.len(), 1);
        assert_eq!(records[0].status, fmi2Status::Error);
        assert_eq!(records[0].category, "logStatusError");
        assert_eq!(records[0].instance_name, "Probe");
        assert_eq!(records[0].message, message);
    }
}

#[test]
fn parameter_consistency_is_checked_when_initialization_ends() {
    let s = Session::new();
    assert_eq!(s.set_integer(P_COUNT, 10), fmi2Status::Ok);
    assert_eq!(s.set_real(P_FIXED, 20.0), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(s.exit(), fmi2Status::Error);
    assert_eq!(
        s.last_error(),
        "fmi2ExitInitializationMode: p.count * p.fixed = 200 must be <= 100"
    );
    assert_eq!(
        s.step(0.0, 0.1),
        fmi2Status::Error,
        "no stepping after a failed initialization"
    );
}

#[test]
fn strings_and_booleans_cross_the_boundary() {
    let s = Session::new();
    assert_eq!(s.set_string(P_LABEL, "gear α"), fmi2Status::Ok);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert_eq!(
        s.get_string(P_LABEL),
        (fmi2Status::Ok, Some("gear α".to_owned()))
    );
    let seven: fmi2Boolean = 7;
    assert_eq!(
        unsafe { e::set_boolean::<Probe>(s.c, &P_FLAG, 1, &seven) },
        fmi2Status::Ok
    );
    assert_eq!(
        s.get_boolean(P_FLAG),
        (fmi2Status::Ok, FMI2_TRUE),
        "any non-zero is fmi2True"
    );
    let invalid = [0xffu8, 0];
    let p = invalid.as_ptr().cast::<std::ffi::c_char>();
    assert_eq!(
        unsafe { e::set_string::<Probe>(s.c, &P_LABEL, 1, &p) },
        fmi2Status::Error
    );
    assert!(s
        .last_error()
        .starts_with("fmi2SetString: value[0] is not valid UTF-8"));
}

/// `y' = u + u̇·s` integrated exactly by the probe: `y(h) = u·h + u̇·h²/2`;
/// the step and the values are binary fractions, so the result is exact.
#[test]
fn input_derivatives_reach_the_model_and_are_checked() {
    let s = Session::initialized();
    assert_eq!(s.set_real(IN_REAL, 1.0), fmi2Status::Ok);
    assert_eq!(
        unsafe { e::set_real_input_derivatives::<Probe>(s.c, &IN_REAL, 1, &1, &0.5) },
        fmi2Status::Ok
    );
    assert_eq!(s.step(0.0, 0.5), fmi2Status::Ok);
    assert_eq!(
        s.get_real(OUT_REAL),
        (fmi2Status::Ok, 1.0 * 0.5 + 0.5 * 0.5 * 0.25)
    );
    let mut derivative = 0.0;
    assert_eq!(
        unsafe { e::get_real_output_derivatives::<Probe>(s.c, &OUT_REAL, 1, &1, &mut derivative) },
        fmi2Status::Ok
    );
    assert_eq!(derivative, 1.25, "dy/dt = u(0.5) = 1 + 0.5·0.5");

    let cases: [(Call, &str); 5] = [
        (
            |s| unsafe { e::set_real_input_derivatives::<Probe>(s.c, &IN_REAL, 1, &2, &0.5) },
            "fmi2SetRealInputDerivatives: order 2 for 'in.real' outside 1..=1 (the highest input derivative this FMU uses)",
        ),
        (
            |s| unsafe { e::set_real_input_derivatives::<Probe>(s.c, &OUT_REAL, 1, &1, &0.5) },
            "fmi2SetRealInputDerivatives: variable 'out.real' (vr 4) is not a continuous input",
        ),
        (
            |s| unsafe { e::set_real_input_derivatives::<Probe>(s.c, &IN_REAL, 1, &1, &f64::NAN) },
            "fmi2SetRealInputDerivatives: derivative of in.real must be finite, got NaN",
        ),
        (
            |s| {
                let mut x = 0.0;
                unsafe { e::get_real_output_derivatives::<Probe>(s.c, &OUT_REAL, 1, &2, &mut x) }
            },
            "fmi2GetRealOutputDerivatives: order 2 for 'out.real' outside 1..=1 (maxOutputDerivativeOrder)",
        ),
        (
            |s| {
                let mut x = 0.0;
                unsafe { e::get_real_output_derivatives::<Probe>(s.c, &IN_REAL, 1, &1, &mut x) }
            },
            "fmi2GetRealOutputDerivatives: variable 'in.real' (vr 3) is not an output",
        ),
    ];
    for (call, message) in cases {
        let s = Session::initialized();
        assert_eq!(call(&s), fmi2Status::Error, "{message}");
        assert_eq!(s.last_error(), message);
    }
}
