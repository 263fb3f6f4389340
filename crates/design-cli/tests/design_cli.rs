//! The `flexgear-design` command-line report, run as a user runs it.

use std::process::{Command, Output};

use flexgear::design::materials::material;
use flexgear::design::{max_ground_angle, max_tip_slope};

const BASE: [&str; 10] = [
    "--material",
    "ti13",
    "--length",
    "0.2",
    "--thickness",
    "0.002",
    "--width",
    "0.02",
    "--weight",
    "50",
];

/// Width of the label column of a report row (`print_rows`): two spaces of
/// indent, the label padded to 44 characters, a space.
const LABEL_COLUMNS: usize = 47;
/// Width of the right-aligned value column after the labels.
const VALUE_COLUMNS: usize = 12;

fn command(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexgear-design"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn run(extra: &[&str]) -> Output {
    let args: Vec<&str> = BASE.iter().chain(extra).copied().collect();
    command(&args)
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).unwrap()
}

#[test]
fn table_lists_the_design_quantities() {
    let out = run(&[]);
    assert!(out.status.success());
    let text = stdout(&out);
    for needle in [
        "max tip slope",
        "max ground angle",
        "allowable fuselage weight",
        "3SFH hinges",
        "2.0526 rad",
        "117.61 deg",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

/// JSON values are the library's (the lead's FMU uses the same functions).
#[test]
fn json_matches_the_library() {
    let out = run(&["--json"]);
    assert!(out.status.success());
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = material("ti13").unwrap();
    let slope = max_tip_slope(m.youngs_modulus, m.yield_strength, 1.0, 0.2, 0.002).unwrap();
    let angle =
        max_ground_angle(m.youngs_modulus, m.yield_strength, 1.0, 0.2, 0.002, None).unwrap();
    assert_eq!(json["max_tip_slope"].as_f64().unwrap(), slope);
    assert_eq!(json["max_ground_angle"].as_f64().unwrap(), angle);
    assert_eq!(json["hinges"].as_array().unwrap().len(), 3);
}

/// `--help` and `-h` open with what the calculator is (not a crate or FMU
/// description), name the paper's sections, show examples, and carry no
/// markdown escapes such as `\[m\]`.
#[test]
fn help_describes_the_calculator_itself() {
    for flag in ["--help", "-h"] {
        let out = command(&[flag]);
        assert!(out.status.success(), "{flag}");
        let text = stdout(&out);
        assert!(
            text.starts_with("Design calculator of a compliant robotic landing gear"),
            "{flag}:\n{text}"
        );
        for escaped in ["\\[", "\\]"] {
            assert!(!text.contains(escaped), "{flag}: {escaped} in\n{text}");
        }
        for needle in ["§4.5", "Examples:", "--ground-angle-deg", "in deg"] {
            assert!(text.contains(needle), "{flag}: missing {needle:?}");
        }
    }
    let long = stdout(&command(&["--help"]));
    for needle in ["Eq. 23", "§4.7-4.8", "--json prints", "exit code 2"] {
        assert!(long.contains(needle), "--help: missing {needle:?}");
    }
}

/// Each refused value: exit code 2, nothing on stdout, and one stderr line
/// naming the option, its rule and the value in the unit typed.
#[test]
fn bad_values_are_refused_by_option_rule_and_value() {
    let cases: &[(&[&str], &str)] = &[
        (&["--weight", "-5"], "--weight must be a number > 0 N, got -5 N"),
        (&["--weight", "0"], "--weight must be a number > 0 N, got 0 N"),
        (&["--weight", "NaN"], "--weight must be a number > 0 N, got NaN N"),
        (&["--thickness", "-0.002"], "--thickness must be a number > 0 m, got -0.002 m"),
        (&["--length", "inf"], "--length must be a number > 0 m, got inf m"),
        (
            &["--width", "1e9"],
            "--width must be <= --length 0.2 m (a link wider than it is long bends as a plate, not as the beam the formulas model), got 1000000000 m",
        ),
        (
            &["--thickness", "0.3"],
            "--length / --thickness must be >= 10 (a slender beam: Euler-Bernoulli theory, on which every formula here rests, neglects shear and root effects that dominate stubbier links), got l/t = 0.2 / 0.3 = 0.667",
        ),
        (
            &["--ground-angle-deg", "-10"],
            "--ground-angle-deg must be >= 0 deg (the gear is mirror-symmetric: for a slope falling the other way give its size), got -10 deg",
        ),
        (
            &["--ground-angle-deg", "40"],
            "--ground-angle-deg must not exceed this design's maximum ground angle 26.74 deg, got 40 deg",
        ),
        (
            &["--hinge-kt", "0"],
            "--hinge-kt must be >= 1 (a notch never lowers the peak stress below the nominal), got 0",
        ),
        (
            &["--hinge-t-over-r", "0.9"],
            "--hinge-t-over-r must be in [0.2, 0.8] (the paper's design range of circular hinges, §4.7), got 0.9",
        ),
        (
            &["--safety-factor", "0.5"],
            "--safety-factor must be >= 1 (below 1 the allowable stress would exceed yield), got 0.5",
        ),
        (&["--links", "0"], "--links must be >= 1, got 0"),
        (
            &["--material", "unobtainium"],
            "--material must be one of ti13, al7075, steel4140, polypropylene, got \"unobtainium\"",
        ),
        (
            &["--thickness", "0.0005"],
            "--length / --thickness must let the link yield before it bends a full turn (the models treat it as a free curve that does not touch itself): ti13 at S.F. 1 reaches a tip slope of 470.4 deg at l/t = 400.0, so l/t must be <= 306.1",
        ),
        (&["--belt", "12-24"], "--belt stage must be driver:driven teeth, got \"12-24\""),
        (&["--belt", "0:24"], "--belt teeth must be whole numbers >= 1, got \"0\""),
        (
            &["--belt", "12:24", "--belt-pitch", "-1"],
            "--belt-pitch must be a number > 0 m, got -1 m",
        ),
    ];
    for (extra, message) in cases {
        let out = run(extra);
        assert_eq!(out.status.code(), Some(2), "{extra:?}");
        assert_eq!(stdout(&out), "", "{extra:?}");
        assert_eq!(
            stderr(&out),
            format!("flexgear-design: error: {message}\n"),
            "{extra:?}"
        );
    }
}

/// A degree value is never answered in radians.
#[test]
fn ground_angle_refusals_stay_in_degrees() {
    for angle in ["-10", "40", "1e9"] {
        let err = stderr(&run(&["--ground-angle-deg", angle]));
        assert!(
            err.contains(&format!("got {angle} deg")) || err.contains("got 1000000000 deg"),
            "{err}"
        );
        assert!(!err.contains("rad"), "{err}");
    }
}

/// Unknown options and missing required ones are clap's errors, non-zero.
#[test]
fn unknown_and_missing_options_exit_non_zero() {
    let out = run(&["--frobnicate", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("unexpected argument '--frobnicate'"));
    let out = command(&["--material", "ti13"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--length <LENGTH>"));
}

/// A marginally slender link is computed but warned about on stderr, so the
/// JSON on stdout stays parseable.
#[test]
fn marginal_slenderness_warns_on_stderr() {
    let out = run(&["--thickness", "0.015", "--json"]);
    assert!(out.status.success());
    assert!(
        stderr(&out).starts_with("flexgear-design: warning: l/t = 13.3 is below 20"),
        "{}",
        stderr(&out)
    );
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap();
}

/// Every row of the two report blocks has a label, a value and a unit on
/// one line of its own (no `2, 0.25 -, m` rows), and the negative belt tip
/// moment points at the note that explains its sign.
#[test]
fn every_row_has_label_value_and_unit_and_signs_are_explained() {
    // On level ground the belt holds the tip back: M0 = -P l/2 < 0.
    let out = run(&["--belt", "12:24,15:30"]);
    assert!(out.status.success());
    let text = stdout(&out);
    let rows: Vec<&str> = text
        .lines()
        .take_while(|line| !line.starts_with("3SFH"))
        .filter(|line| line.starts_with("  "))
        .collect();
    assert!(rows.len() >= 17, "{text}");
    for line in &rows {
        let (label, rest) = line.split_at(LABEL_COLUMNS);
        let (value, unit) = rest.split_at(VALUE_COLUMNS);
        assert!(!label.trim().is_empty(), "no label: {line:?}");
        assert!(!value.trim().is_empty(), "no value: {line:?}");
        assert!(unit.starts_with(' ') && unit.len() > 1, "no unit: {line:?}");
        assert!(!unit.contains(", "), "one unit per row: {line:?}");
    }
    let moment = rows
        .iter()
        .find(|line| line.contains("belt tip moment"))
        .unwrap();
    assert!(
        moment.contains("-") && moment.contains("(note 1)"),
        "{moment}"
    );
    assert!(text.contains("1. M0 > 0 bends the link further"), "{text}");
}

/// A value that rounds to zero prints without a sign.
#[test]
fn level_ground_prints_no_negative_zero() {
    let text = stdout(&run(&[]));
    assert!(!text.contains("-0.00"), "{text}");
    assert!(text.contains("tip slope at this ground angle"));
}
