//! The paper's 20-s scenario with the defaults of docs/MODEL.md §8, without FMI:
//! prints CSV (every `--interval` seconds, default 0.01) to stdout and the
//! integrator's work to stderr. The columns are FlexGear.fmu's variables,
//! headed `name [unit]` like build-fmu's `FlexGear-default.csv`
//! (`time [s],fuselage.roll [rad],...`), values in those (SI) units.
//!
//! ```text
//! cargo run --release --example default_scenario > default.csv
//! cargo run --release --example default_scenario -- --linear --interval 0.001
//! ```

use flexgear::model::outputs::Outputs;
use flexgear::model::Params;
use flexgear::simulation::Simulation;
use std::process::ExitCode;

// The CSV header format shared with build-fmu's `*-default.csv`.
#[path = "../build-fmu/src/labels.rs"]
#[allow(dead_code)]
mod labels;

const STOP_TIME: f64 = 20.0;

/// One CSV column: FMU variable name, its FMU unit, and how to read it.
pub type Column = (&'static str, &'static str, fn(&Outputs) -> f64);

/// The CSV's columns after `time [s]`: FlexGear.fmu's variable name, its FMU
/// unit (as in `crates/flexgear-fmu/src/variables.rs`, so a column reads like
/// the FMU's output of the same name; `tests/default_scenario_csv.rs` checks
/// both against the committed `modelDescription.xml`), and the value.
pub const COLUMNS: [Column; 10] = [
    ("fuselage.roll", "rad", |o| o.roll),
    ("reference.roll", "rad", |o| o.reference_roll),
    ("control.error", "rad", |o| o.control_error),
    ("control.torque", "N.m", |o| o.control_torque),
    ("legR.tipDeflection", "m", |o| o.legs[0].tip_deflection),
    ("legL.tipDeflection", "m", |o| o.legs[1].tip_deflection),
    ("legR.stressRatio", "1", |o| o.legs[0].stress_ratio),
    ("legL.stressRatio", "1", |o| o.legs[1].stress_ratio),
    ("energy.total", "J", |o| o.total_energy),
    ("angularMomentum", "kg.m2/s", |o| o.angular_momentum),
];

/// The CSV header: `time [s]`, then [`COLUMNS`] as `name [unit]`.
pub fn header() -> String {
    std::iter::once(labels::column_header("time", "s"))
        .chain(
            COLUMNS
                .iter()
                .map(|(name, unit, _)| labels::column_header(name, unit)),
        )
        .collect::<Vec<_>>()
        .join(",")
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("default_scenario: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let mut params = Params::default();
    let mut interval = 0.01;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--linear" => params.nonlinear = false,
            "--interval" => {
                let value = args.next().ok_or("--interval needs a value in seconds")?;
                interval = value
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite() && *v > 0.0)
                    .ok_or(format!(
                        "--interval must be a positive number of seconds, got {value:?}"
                    ))?;
            }
            other => {
                return Err(format!(
                    "unknown argument {other:?} (use --linear, --interval S)"
                ))
            }
        }
    }
    let mut sim = Simulation::new(params, 0.0).map_err(|e| e.to_string())?;
    println!("{}", header());
    let steps = (STOP_TIME / interval).round() as u64;
    let started = std::time::Instant::now();
    for k in 0..=steps {
        if k > 0 {
            sim.advance_to(k as f64 * interval)
                .map_err(|e| e.to_string())?;
        }
        let o = sim.outputs().map_err(|e| e.to_string())?;
        let mut row = sim.time().to_string();
        for (_, _, value) in &COLUMNS {
            row.push(',');
            row.push_str(&value(&o).to_string());
        }
        println!("{row}");
    }
    let stats = sim.stats();
    eprintln!(
        "20 s in {:.2} ms wall: {} accepted and {} rejected double steps, {} forcing evaluations",
        started.elapsed().as_secs_f64() * 1e3,
        stats.accepted_steps,
        stats.rejected_steps,
        stats.forcing_evaluations
    );
    Ok(())
}
