//! The smoke run: a packaged FMU's default experiment through its C API,
//! loaded as an importer loads it (see [`crate::importer`]).

use std::path::Path;
use std::time::{Duration, Instant};

use crate::importer::{DisplayUnit, Fmu, VariableType};
use crate::registry::{Measure, Summary};
use plot_style::labels::{column_header, csv_number, grid_time};

/// Samples of some real outputs at the communication points.
#[derive(Debug, PartialEq)]
pub struct Recording {
    /// The FMU's variable names, in column order.
    pub names: Vec<String>,
    /// The FMU's `unit` of each variable (as in `modelDescription.xml`;
    /// empty when it declares none); the values are in these units.
    pub units: Vec<String>,
    pub time: Vec<f64>,
    /// `values[k][i]`: variable `names[i]` at `time[k]`.
    pub values: Vec<Vec<f64>>,
}

/// The run's recording and how long it took.
pub struct Run {
    pub recording: Recording,
    /// The FMU's display units, for the plot.
    pub display_units: Vec<DisplayUnit>,
    /// Unpack, load, instantiate, initialize, all steps, free.
    pub wall_time: Duration,
    pub steps: usize,
    /// The schedule it ran.
    pub schedule: Schedule,
}

/// How far `(stop - start) / step` may be from an integer: the default
/// experiment's numbers are decimal literals, so their quotient carries a few
/// ulps of rounding and no more.
const STEP_COUNT_ROUNDING: f64 = 1e-9;

/// The default experiment of an FMU as the smoke run steps it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schedule {
    pub start: f64,
    pub stop: f64,
    pub tolerance: Option<f64>,
    /// All communication points, `start` first and `stop` last.
    pub points_count: usize,
    step: f64,
}

impl Schedule {
    /// Communication point `k`, from the step index so time does not drift;
    /// the last one is exactly `stop`.
    pub fn point(&self, k: usize) -> f64 {
        if k + 1 == self.points_count {
            self.stop
        } else {
            self.start + k as f64 * self.step
        }
    }

    pub fn steps(&self) -> usize {
        self.points_count - 1
    }

    /// The communication step size.
    pub fn step_size(&self) -> f64 {
        self.step
    }
}

/// The schedule of the `DefaultExperiment` (startTime 0 if absent).
pub fn schedule(
    start: Option<f64>,
    stop: Option<f64>,
    step: Option<f64>,
    tolerance: Option<f64>,
) -> Result<Schedule, String> {
    let start = start.unwrap_or(0.0);
    let stop = stop.ok_or("DefaultExperiment has no stopTime")?;
    let step = step.ok_or("DefaultExperiment has no stepSize")?;
    Ok(Schedule {
        start,
        stop,
        tolerance,
        points_count: step_count(start, stop, step)? + 1,
        step,
    })
}

/// Runs the default experiment of the FMU at `fmu`, recording `variables`
/// (real, by name) at every communication point. The FMU's warnings and
/// errors go to stderr ([`crate::fmu_log`]).
pub fn run_default_experiment(fmu: &Path, variables: &[&str]) -> Result<Run, String> {
    let started = Instant::now();
    let context = |what: &str| format!("{}: {what}", fmu.display());
    let imported = Fmu::open(fmu)?;
    let description = &imported.description;
    let experiment = description
        .default_experiment
        .clone()
        .ok_or_else(|| context("modelDescription.xml has no DefaultExperiment"))?;
    let schedule = schedule(
        experiment.start_time,
        experiment.stop_time,
        experiment.step_size,
        experiment.tolerance,
    )
    .map_err(|e| context(&e))?;
    let recorded = variables
        .iter()
        .map(|name| match description.variable(name) {
            Some(v) if v.kind == VariableType::Real => Ok(v),
            Some(_) => Err(context(&format!("variable `{name}` is not a Real"))),
            None => Err(context(&format!(
                "no variable `{name}` in modelDescription.xml"
            ))),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let vrs: Vec<_> = recorded.iter().map(|v| v.value_reference).collect();

    let mut instance = imported.instantiate("build-fmu")?;
    let mut recording = Recording {
        names: variables.iter().map(|s| s.to_string()).collect(),
        units: recorded
            .iter()
            .map(|v| v.unit.clone().unwrap_or_default())
            .collect(),
        time: Vec::with_capacity(schedule.points_count),
        values: Vec::with_capacity(schedule.points_count),
    };
    let mut run = || {
        let (start, stop) = (schedule.start, schedule.stop);
        instance.setup_experiment(schedule.tolerance, start, Some(stop))?;
        instance.enter_initialization_mode(start)?;
        instance.exit_initialization_mode(start)?;
        for k in 0..schedule.points_count {
            let t = schedule.point(k);
            if k > 0 {
                let previous = schedule.point(k - 1);
                instance.do_step(previous, t - previous)?;
            }
            let mut values = vec![0.0; vrs.len()];
            instance.get_real(t, &vrs, &mut values)?;
            recording.time.push(t);
            recording.values.push(values);
        }
        instance.terminate(stop)
    };
    let result = run();
    crate::fmu_log::print(&instance.take_log());
    result?;
    drop(instance);
    Ok(Run {
        recording,
        display_units: description.display_units.clone(),
        wall_time: started.elapsed(),
        steps: schedule.steps(),
        schedule,
    })
}

/// The number of communication steps from `start` to `stop` with `step`.
fn step_count(start: f64, stop: f64, step: f64) -> Result<usize, String> {
    if !(step > 0.0 && step.is_finite() && stop > start && stop.is_finite() && start.is_finite()) {
        return Err(format!(
            "DefaultExperiment needs finite startTime < stopTime and stepSize > 0, got {start}, {stop}, {step}"
        ));
    }
    let n = (stop - start) / step;
    let rounded = n.round();
    if (n - rounded).abs() > STEP_COUNT_ROUNDING * n.max(1.0) {
        return Err(format!(
            "stepSize {step} does not divide stopTime - startTime = {}",
            stop - start
        ));
    }
    Ok(rounded as usize)
}

impl Recording {
    /// The CSV: a `time [s]` column (the points of `schedule`, as
    /// [`grid_time`] writes them), then one per variable headed
    /// [`column_header`]`(name, unit)`, values in the FMU's units as
    /// shortest round-trip numbers ([`csv_number`]).
    pub fn to_csv(&self, schedule: &Schedule) -> String {
        let mut csv = column_header("time", "s");
        for (name, unit) in self.names.iter().zip(&self.units) {
            csv.push(',');
            csv.push_str(&column_header(name, unit));
        }
        csv.push('\n');
        for (t, row) in self.time.iter().zip(&self.values) {
            csv.push_str(&grid_time(*t, schedule.start, schedule.step));
            for x in row {
                csv.push(',');
                csv.push_str(&csv_number(*x));
            }
            csv.push('\n');
        }
        csv
    }

    /// The FMU unit of variable `name` (empty if it declares none), if recorded.
    pub fn unit(&self, name: &str) -> Option<&str> {
        let i = self.names.iter().position(|n| n == name)?;
        self.units.get(i).map(String::as_str)
    }

    /// The samples of variable `name`, if recorded.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(self.values.iter().map(|row| row[i]).collect())
    }

    /// The figure of `summary`; an error names a variable that was not
    /// recorded or a window without samples.
    pub fn summarize(&self, summary: &Summary) -> Result<f64, String> {
        let mut result: Option<f64> = None;
        for name in summary.variables {
            let column = self
                .column(name)
                .ok_or_else(|| format!("summary `{}`: `{name}` was not recorded", summary.label))?;
            for (t, x) in self.time.iter().zip(column) {
                if *t < summary.from_time {
                    continue;
                }
                // The largest of `x`, `|x|` or `-x`: a minimum is minus the
                // largest of `-x`.
                let x = match summary.measure {
                    Measure::Max => x,
                    Measure::MaxAbs => x.abs(),
                    Measure::Min => -x,
                };
                // NaN propagates, so a broken run cannot look fine.
                result = Some(match result {
                    Some(r) if r.is_nan() || r >= x => r,
                    _ => x,
                });
            }
        }
        let sign = if summary.measure == Measure::Min {
            -1.0
        } else {
            1.0
        };
        result.map(|r| sign * r).ok_or_else(|| {
            format!(
                "summary `{}`: no samples at t >= {}",
                summary.label, summary.from_time
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recording() -> Recording {
        Recording {
            names: vec!["a".into(), "b".into()],
            units: vec!["rad".into(), String::new()],
            time: vec![0.0, 0.5, 1.0, 1.5],
            values: vec![
                vec![9.0, 0.0],
                vec![-7.0, 0.1],
                vec![2.0, -3.0],
                vec![1e-8, 0.2],
            ],
        }
    }

    #[test]
    fn csv_has_a_header_and_one_row_per_sample() {
        assert_eq!(
            recording().to_csv(&schedule(None, Some(1.5), Some(0.5), None).unwrap()),
            "time [s],a [rad],b\n0,9,0\n0.5,-7,0.1\n1,2,-3\n1.5,1e-8,0.2\n"
        );
    }

    /// The time column reads as the grid, not as the binary `k·h`.
    #[test]
    fn csv_times_are_the_grid_points() {
        let grid = schedule(None, Some(0.02), Some(0.001), None).unwrap();
        let r = Recording {
            names: vec!["a".into()],
            units: vec![String::new()],
            time: vec![grid.point(9), grid.point(13)],
            values: vec![vec![0.0], vec![0.0]],
        };
        assert_eq!(grid.point(9).to_string(), "0.009000000000000001");
        assert_eq!(r.to_csv(&grid), "time [s],a\n0.009,0\n0.013,0\n");
    }

    #[test]
    fn summaries_respect_the_window_and_the_measure() {
        let r = recording();
        let summary = |variables, from_time, measure| Summary {
            label: "test",
            variables,
            from_time,
            measure,
        };
        assert_eq!(r.summarize(&summary(&["a"], 0.0, Measure::Max)), Ok(9.0));
        assert_eq!(r.summarize(&summary(&["a"], 0.5, Measure::MaxAbs)), Ok(7.0));
        assert_eq!(r.summarize(&summary(&["a"], 1.0, Measure::Max)), Ok(2.0));
        assert_eq!(r.summarize(&summary(&["a"], 0.0, Measure::Min)), Ok(-7.0));
        assert_eq!(
            r.summarize(&summary(&["a", "b"], 1.0, Measure::MaxAbs)),
            Ok(3.0)
        );
        let e = r
            .summarize(&summary(&["c"], 0.0, Measure::Max))
            .unwrap_err();
        assert_eq!(e, "summary `test`: `c` was not recorded");
        let e = r
            .summarize(&summary(&["a"], 2.0, Measure::Max))
            .unwrap_err();
        assert_eq!(e, "summary `test`: no samples at t >= 2");
    }

    #[test]
    fn nan_samples_make_the_summary_nan() {
        let mut r = recording();
        r.values[1][0] = f64::NAN;
        let s = Summary {
            label: "test",
            variables: &["a"],
            from_time: 0.0,
            measure: Measure::Max,
        };
        assert!(r.summarize(&s).unwrap().is_nan());
    }

    #[test]
    fn step_count_of_the_default_experiments() {
        assert_eq!(step_count(0.0, 20.0, 0.001), Ok(20_000));
        assert_eq!(step_count(0.0, 20.0, 1e-2), Ok(2_000));
        assert_eq!(step_count(0.5, 1.0, 0.1), Ok(5));
        assert!(step_count(0.0, 1.0, 0.3)
            .unwrap_err()
            .contains("does not divide"));
        assert!(step_count(0.0, 1.0, 0.0).is_err());
        assert!(step_count(1.0, 1.0, 0.1).is_err());
        assert!(step_count(0.0, f64::NAN, 0.1).is_err());
    }
}
