//! The default experiment through the `fmi` crate's importer (tests only):
//! the cross-check of [`crate::importer`]. The same [`Schedule`] and the same
//! calls as [`crate::experiment::run_default_experiment`], so both must
//! record the same numbers.

use std::path::Path;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::traits::FmiImport;

use crate::experiment::{schedule, Recording};

/// Records `variables` (real, by name) at every communication point of the
/// default experiment of the FMU at `fmu`; panics on any failure.
pub fn run_default_experiment(fmu: &Path, variables: &[&str]) -> Recording {
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("the fmi crate imports the FMU");
    let description = import.model_description();
    let experiment = description
        .default_experiment
        .clone()
        .expect("a DefaultExperiment");
    let schedule = schedule(
        experiment.start_time,
        experiment.stop_time,
        experiment.step_size,
        experiment.tolerance,
    )
    .unwrap();
    let vrs: Vec<u32> = variables
        .iter()
        .map(|name| {
            let v = description.model_variable_by_name(name).unwrap();
            assert!(matches!(v.elem, ScalarVariableElement::Real(_)), "{name}");
            v.value_reference
        })
        .collect();

    let mut instance = import.instantiate_cs("fmi-crate", false, true).unwrap();
    let (start, stop) = (schedule.start, schedule.stop);
    instance
        .setup_experiment(schedule.tolerance, start, Some(stop))
        .unwrap();
    instance.enter_initialization_mode().unwrap();
    instance.exit_initialization_mode().unwrap();
    let mut recording = Recording {
        names: variables.iter().map(|s| s.to_string()).collect(),
        // fmi-schema, under the fmi crate too, does not read `unit`: the
        // cross-check is of the numbers.
        units: Vec::new(),
        time: Vec::new(),
        values: Vec::new(),
    };
    for k in 0..schedule.points_count {
        let t = schedule.point(k);
        if k > 0 {
            let previous = schedule.point(k - 1);
            instance.do_step(previous, t - previous, true).unwrap();
        }
        let mut values = vec![0.0; vrs.len()];
        instance.get_real(&vrs, &mut values).unwrap();
        recording.time.push(t);
        recording.values.push(values);
    }
    instance.terminate().unwrap();
    recording
}
