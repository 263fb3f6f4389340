//! The `flexgear-design` command-line report.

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

fn run(extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexgear-design"))
        .args(BASE)
        .args(extra)
        .output()
        .expect("the binary runs")
}

#[test]
fn table_lists_the_design_quantities() {
    let out = run(&[]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "max tip slope",
        "max ground angle",
        "allowable weight",
        "3SFH hinges",
        "2.0526",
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

#[test]
fn bad_arguments_exit_non_zero_with_a_message() {
    let cases: [(&[&str], &str); 4] = [
        (
            &["--thickness", "-0.002"],
            "link thickness t [m] must be finite and > 0",
        ),
        (&["--hinge-t-over-r", "0.9"], "t/R"),
        (&["--ground-angle-deg", "40"], "ground angle"),
        (&["--belt", "12-24"], "--belt stage"),
    ];
    for (extra, message) in cases {
        let out = run(extra);
        assert!(!out.status.success(), "{extra:?} succeeded");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains(message), "{extra:?}: {err}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_flexgear-design"))
        .args(["--material", "ti13"])
        .output()
        .unwrap();
    assert!(!out.status.success());
}
