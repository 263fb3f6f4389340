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

// The CSV header and number formats shared with build-fmu's `*-default.csv`.
use plot_style::labels;

const STOP_TIME: f64 = 20.0;
/// A remainder of the run below this fraction of `--interval` is the
/// rounding of `20 / interval`, not a step (`20 / 0.01` is
/// 2000.0000000000002): it is folded into the last one.
const REMAINDER_ROUNDING: f64 = 1e-9;

/// The output points `k · interval` before [`STOP_TIME`], then
/// [`STOP_TIME`] itself: an interval that does not divide the run (7 s)
/// shortens the last one instead of running past 20 s.
fn output_times(interval: f64) -> impl Iterator<Item = f64> {
    let steps = ((STOP_TIME / interval - REMAINDER_ROUNDING).ceil() as u64).max(1);
    (0..=steps).map(move |k| {
        if k == steps {
            STOP_TIME
        } else {
            k as f64 * interval
        }
    })
}

/// One CSV column: FMU variable name, its FMU unit, and how to read it.
type Column = (&'static str, &'static str, fn(&Outputs) -> f64);

/// The CSV's columns after `time [s]`: FlexGear.fmu's variable name, its FMU
/// unit (as in `crates/flexgear-fmu/src/variables.rs`, so a column reads like
/// the FMU's output of the same name; the tests below check both against the
/// committed `modelDescription.xml`), and the value.
const COLUMNS: [Column; 10] = [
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
fn header() -> String {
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
    let started = std::time::Instant::now();
    for t in output_times(interval) {
        sim.advance_to(t).map_err(|e| e.to_string())?;
        let o = sim.outputs().map_err(|e| e.to_string())?;
        let mut row = labels::grid_time(sim.time(), 0.0, interval);
        for (_, _, value) in &COLUMNS {
            row.push(',');
            row.push_str(&labels::csv_number(value(&o)));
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

/// The CSV speaks FlexGear.fmu's language: each column is headed with an
/// FMU variable's name and that variable's unit, as the committed
/// `modelDescription/FlexGear/modelDescription.xml` (written from
/// `crates/flexgear-fmu/src/variables.rs` and checked against it by that
/// crate's `tests/model_description.rs`) declares them. Run by `cargo test`
/// (`test = true` in the root `Cargo.toml`).
#[cfg(test)]
mod tests {
    use super::{header, output_times, COLUMNS, STOP_TIME};

    /// The run ends on 20 s whatever the interval, without a sliver of a
    /// last step from the rounding of `20 / interval`.
    #[test]
    fn output_times_end_on_the_stop_time() {
        let times = |interval| output_times(interval).collect::<Vec<_>>();
        assert_eq!(times(7.0), [0.0, 7.0, 14.0, STOP_TIME]);
        assert_eq!(times(100.0), [0.0, STOP_TIME]);
        let hundredths = times(0.01);
        assert_eq!(hundredths.len(), 2001);
        assert_eq!(hundredths[1999], 1999.0 * 0.01);
        assert_eq!(hundredths.last(), Some(&STOP_TIME));
    }

    /// The FMU's model description, as committed.
    const MODEL_DESCRIPTION: &str =
        include_str!("../modelDescription/FlexGear/modelDescription.xml");

    /// The `unit` of the `<Real>` of variable `name`, if the description has it.
    fn unit_of(name: &str) -> Option<&'static str> {
        let start = MODEL_DESCRIPTION.find(&format!("<ScalarVariable name=\"{name}\""))?;
        let element = &MODEL_DESCRIPTION[start..];
        let element = &element[..element.find("</ScalarVariable>")?];
        let real = &element[element.find("<Real")?..];
        let unit = &real[real.find("unit=\"")? + "unit=\"".len()..];
        Some(&unit[..unit.find('"')?])
    }

    #[test]
    fn columns_are_fmu_variables_with_their_units() {
        for (name, unit, _) in COLUMNS {
            assert_eq!(
                unit_of(name),
                Some(unit),
                "`{name}` [{unit}] is not a FlexGear.fmu variable in that unit"
            );
        }
    }

    #[test]
    fn header_is_time_then_name_and_unit_per_column() {
        let header = header();
        let columns: Vec<&str> = header.split(',').collect();
        assert_eq!(columns[0], "time [s]");
        assert_eq!(columns[1], "fuselage.roll [rad]");
        assert_eq!(columns.len(), COLUMNS.len() + 1);
        for (column, (name, unit, _)) in columns[1..].iter().zip(COLUMNS) {
            let (n, u) = column.rsplit_once(" [").unwrap();
            assert_eq!((n, u), (name, &*format!("{unit}]")));
        }
    }

    /// The lookup itself finds what is there and nothing else.
    #[test]
    fn the_description_lookup_reads_units() {
        assert_eq!(unit_of("leg.length"), Some("m"));
        assert_eq!(unit_of("legR.stressRatio"), Some("1"));
        assert_eq!(unit_of("roll"), None);
    }
}
