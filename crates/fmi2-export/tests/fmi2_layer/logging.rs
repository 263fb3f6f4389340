//! Logging through the importer's callback, gated by category, and the GUID.

use fmi2_export::entry as e;
use fmi2_export::guid::{guid, static_guid};
use fmi2_export::types::*;
use fmi2_export::variable::{ModelInfo, Start, Variable};
use fmi2_export::Table;

use super::probe::*;

fn set_debug_logging(s: &Session, on: bool, names: &[&str]) -> fmi2Status {
    let owned: Vec<_> = names.iter().map(|n| cstring(n)).collect();
    let pointers: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
    unsafe { e::set_debug_logging::<Probe>(s.c, on as i32, pointers.len(), pointers.as_ptr()) }
}

/// A `fmi2Discard` from a fresh initialized session; returns the records.
fn discard_once(s: &Session) -> Vec<(String, String)> {
    assert_eq!(s.set_boolean(IN_DISCARD, true), fmi2Status::Ok);
    assert_eq!(s.step(0.0, 0.1), fmi2Status::Discard);
    s.logged()
        .into_iter()
        .map(|r| (r.category, r.message))
        .collect()
}

#[test]
fn debug_messages_follow_the_category_switches() {
    // Why a step was discarded is always sent, like errors: the importer
    // must learn it whether or not it switched debug logging on.
    let discard_reason = vec![(
        "logStatusDiscard".to_owned(),
        "fmi2DoStep: step from 0 by 0.1 discarded at t = 0.05: probe discard requested".to_owned(),
    )];
    let s = Session::initialized();
    assert_eq!(
        discard_once(&s),
        discard_reason,
        "logging off: only the discard reason"
    );

    let s = Session::initialized();
    assert_eq!(
        set_debug_logging(&s, true, &["logStatusDiscard"]),
        fmi2Status::Ok
    );
    assert_eq!(discard_once(&s), discard_reason);

    let s = Session::initialized();
    assert_eq!(set_debug_logging(&s, true, &["logCalls"]), fmi2Status::Ok);
    let records = discard_once(&s);
    let calls: Vec<&str> = records
        .iter()
        .filter(|(category, _)| category == "logCalls")
        .map(|(_, m)| m.as_str())
        .collect();
    assert_eq!(calls, ["fmi2SetBoolean", "fmi2DoStep"], "the call trace");
    assert_eq!(records.len(), 3, "the call trace and the discard reason");

    let s = Session::initialized();
    assert_eq!(set_debug_logging(&s, true, &["logAll"]), fmi2Status::Ok);
    assert_eq!(discard_once(&s).len(), 3, "logAll: calls and the discard");

    let s = Session::with_logging(true);
    assert_eq!(s.setup(None, 0.0, None), fmi2Status::Ok);
    assert_eq!(
        set_debug_logging(&s, false, &["logAll", "logCalls"]),
        fmi2Status::Ok
    );
    assert_eq!(
        s.logged().len(),
        2,
        "loggingOn at instantiation: setup and the switch call traced"
    );
    assert_eq!(s.enter(), fmi2Status::Ok);
    assert!(
        s.logged().is_empty(),
        "logCalls (and logAll, which covers it) switched off"
    );
    assert_eq!(set_debug_logging(&s, false, &[]), fmi2Status::Ok);
    assert_eq!(s.step(1.0, 0.1), fmi2Status::Error);
    assert_eq!(s.logged().len(), 1, "errors are always sent");
}

#[test]
fn only_the_declared_categories_are_accepted() {
    let s = Session::initialized();
    assert_eq!(
        set_debug_logging(&s, true, &["logCalls", "logNope"]),
        fmi2Status::Error
    );
    let accepted: Vec<&str> = Probe::info()
        .log_categories
        .iter()
        .map(|c| c.name)
        .collect();
    assert_eq!(
        s.last_error(),
        format!(
            "fmi2SetDebugLogging: unknown log category \"logNope\"; accepted: {}",
            accepted.join(", ")
        )
    );
    for required in ["logStatusError", "logStatusWarning", "logAll"] {
        assert!(accepted.contains(&required), "{required}");
    }
}

fn leaked_info(change: impl FnOnce(&mut Vec<Variable>)) -> &'static ModelInfo {
    let mut variables = Probe::info().variables.to_vec();
    change(&mut variables);
    let info = ModelInfo {
        variables: Box::leak(variables.into_boxed_slice()),
        ..*Probe::info()
    };
    Box::leak(Box::new(info))
}

#[test]
fn the_guid_is_a_deterministic_hash_of_the_interface() {
    let g = guid(Probe::info());
    assert_eq!(g, guid(Probe::info()));
    let hex_groups: Vec<&str> = g
        .trim_start_matches('{')
        .trim_end_matches('}')
        .split('-')
        .collect();
    assert_eq!(
        hex_groups.iter().map(|h| h.len()).collect::<Vec<_>>(),
        [8, 4, 4, 4, 12],
        "{g}"
    );
    assert!(hex_groups.iter().all(|h| h
        .chars()
        .all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())));
    assert!(g.starts_with('{') && g.ends_with('}'));

    let changed = [
        guid(leaked_info(|v| v[0].start = Some(Start::Real(2.5)))),
        guid(leaked_info(|v| v[0].name = "p.renamed")),
        guid(leaked_info(|v| v[0].vr = 0)),
        guid(leaked_info(|v| {
            v[1].variability = fmi2_export::variable::Variability::Fixed
        })),
        guid(leaked_info(|v| {
            v[3].causality = fmi2_export::variable::Causality::Local
        })),
        guid(leaked_info(|v| {
            v.pop();
        })),
        guid(&ModelInfo {
            capabilities: fmi2_export::variable::CoSimulationCapabilities {
                can_interpolate_inputs: false,
                ..Probe::info().capabilities
            },
            ..*Probe::info()
        }),
    ];
    for (k, other) in changed.iter().enumerate() {
        assert_ne!(*other, g, "change {k} kept the GUID");
    }
    let described = guid(leaked_info(|v| v[0].description = "reworded"));
    assert_eq!(described, g, "a description is not interface");
}

#[test]
fn the_cached_guid_is_each_descriptions_own_hash() {
    // Two descriptions alive at once, asked in turn: each gets its own hash,
    // and a second call returns the first call's string itself.
    let other = leaked_info(|v| v[0].name = "p.renamed");
    let probe = static_guid(Probe::info());
    let renamed = static_guid(other);
    assert_eq!(probe, guid(Probe::info()));
    assert_eq!(renamed, guid(other));
    assert_ne!(probe, renamed);
    assert!(std::ptr::eq(probe, static_guid(Probe::info())));
    assert!(std::ptr::eq(renamed, static_guid(other)));
}

/// Steps `s` by 1 s from `from` to `to` s with `in.real = 600`, so that
/// `out.real` passes [`Y_WARNING_LIMIT`] = 1000 in the step to 2 s (1200);
/// returns each step's status.
fn steps_past_the_limit(s: &Session, from: u32, to: u32) -> Vec<fmi2Status> {
    assert_eq!(s.set_real(IN_REAL, 600.0), fmi2Status::Ok);
    (from..to).map(|k| s.step(f64::from(k), 1.0)).collect()
}

/// The warnings among `records`: (category, message) of status fmi2Warning.
fn warnings(records: Vec<fmi2_testing::log_capture::LogRecord>) -> Vec<(String, String)> {
    records
        .into_iter()
        .filter(|r| r.status == fmi2Status::Warning)
        .map(|r| (r.category, r.message))
        .collect()
}

#[test]
fn a_warning_is_sent_once_per_cause_with_its_status_and_rearmed_by_reset() {
    let once = vec![(
        "logStatusWarning".to_owned(),
        "fmi2DoStep at t = 2 s: out.real = 1200 > 1000".to_owned(),
    )];
    // Debug logging off: warnings are sent anyway, as discard reasons are.
    let s = Session::with_logging(false);
    s.initialize();
    let statuses = steps_past_the_limit(&s, 0, 6);
    assert_eq!(
        statuses,
        [
            fmi2Status::Ok,
            fmi2Status::Warning,
            fmi2Status::Ok,
            fmi2Status::Ok,
            fmi2Status::Ok,
            fmi2Status::Ok
        ],
        "fmi2Warning from the step that sent it, fmi2OK from the others past the limit"
    );
    assert_eq!(
        s.get_real(OUT_REAL),
        (fmi2Status::Ok, 3600.0),
        "steps complete"
    );
    assert_eq!(
        warnings(s.logged()),
        once,
        "once, though five steps end past the limit"
    );

    // fmi2SetFMUstate does not re-arm: the instance has said it.
    let (status, before) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    assert_eq!(s.reset(), fmi2Status::Ok);
    s.initialize();
    assert_eq!(steps_past_the_limit(&s, 0, 1), [fmi2Status::Ok]);
    let (status, below) = s.get_state();
    assert_eq!(status, fmi2Status::Ok);
    assert!(
        warnings(s.logged()).is_empty(),
        "below the limit: no warning"
    );
    // fmi2Reset re-arms.
    assert_eq!(steps_past_the_limit(&s, 1, 3)[0], fmi2Status::Warning);
    assert_eq!(
        warnings(s.logged()),
        once,
        "after fmi2Reset the cause is sent again"
    );
    assert_eq!(s.set_state(below), fmi2Status::Ok);
    assert_eq!(
        steps_past_the_limit(&s, 1, 3),
        [fmi2Status::Ok, fmi2Status::Ok]
    );
    assert!(
        warnings(s.logged()).is_empty(),
        "a rollback does not repeat the warning"
    );
    assert_eq!(s.free_state(before), fmi2Status::Ok);
    assert_eq!(s.free_state(below), fmi2Status::Ok);

    // Never sent below the limit.
    let s = Session::initialized();
    assert_eq!(s.set_real(IN_REAL, 100.0), fmi2Status::Ok);
    for k in 0..10 {
        assert_eq!(s.step(f64::from(k), 1.0), fmi2Status::Ok);
    }
    assert!(warnings(s.logged()).is_empty());
}
