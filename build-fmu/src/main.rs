//! `build-fmu`: builds, packages and smoke-runs every FMU of the workspace.
//!
//! ```text
//! cargo run --release -p build-fmu                     # all FMUs
//! cargo run --release -p build-fmu -- --only FlexGear  # one FMU
//! cargo run --release -p build-fmu -- --dev            # debug binaries
//! ```
//!
//! For each FMU of [`registry::FMUS`]: build its cdylib in release (cargo as a
//! subprocess), publish its model description and documentation by running
//! its crate's `tests/model_description.rs` (which also fails while the
//! committed `modelDescription/<Id>/modelDescription.xml` is stale; see
//! [`fmi2_describe::committed`]), write `target/fmu/<Id>.fmu`, then, if the
//! FMU has an [`registry::ExperimentPlan`], run its default experiment through
//! the packaged FMU's C API and write `target/fmu/<Id>-default.csv` and
//! `<Id>-default.svg`.

mod cargo_build;
mod experiment;
#[cfg(test)]
mod fmi_crate_reference;
mod fmu_log;
mod importer;
mod package;
mod plot;
mod registry;
mod ssp;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi2_describe::committed::{PUBLISHED_DESCRIPTION, PUBLISHED_DOCUMENTATION};

use cargo_build::Profile;
use package::FmuContents;
use registry::{ExperimentPlan, FmuSource};

const USAGE: &str = "usage: build-fmu [--dev] [--only <Id>]
  (no option)   build, package and smoke-run every FMU into <target>/fmu/
  --only <Id>   the same for one FMU
  --dev         package dev-profile binaries (quicker to build, with debug info)
Each FMU's description and documentation come from its crate's test
tests/model_description.rs, which fails while the committed
modelDescription/<Id>/modelDescription.xml is stale; rewrite those with
  UPDATE_MODEL_DESCRIPTIONS=1 cargo test --workspace --test model_description";

/// What the command line asks for.
#[derive(Debug, PartialEq)]
enum Mode {
    Build {
        only: Option<String>,
        profile: Profile,
    },
    Help,
}

fn parse_args(args: &[String]) -> Result<Mode, String> {
    let unexpected = || format!("unexpected arguments {args:?}\n{USAGE}");
    match args {
        [flag] if flag == "--help" || flag == "-h" => return Ok(Mode::Help),
        _ => {}
    }
    let (mut only, mut profile) = (None, Profile::Release);
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--dev" if profile == Profile::Release => profile = Profile::Dev,
            "--only" if only.is_none() => only = Some(rest.next().ok_or_else(unexpected)?.clone()),
            _ => return Err(unexpected()),
        }
    }
    Ok(Mode::Build { only, profile })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = parse_args(&args).and_then(|mode| match mode {
        Mode::Help => {
            println!("{USAGE}");
            Ok(())
        }
        Mode::Build { only, profile } => build(only.as_deref(), profile),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("build-fmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The model description and documentation published into `dir`, checked
/// to describe a Co-Simulation FMU with identifier `fmu.id`.
fn describe(fmu: &FmuSource, dir: &Path) -> Result<(String, String), String> {
    let read = |relative: &str| {
        let path = dir.join(relative);
        std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
    };
    let xml = read(PUBLISHED_DESCRIPTION)?;
    let html = read(PUBLISHED_DOCUMENTATION)?;
    let parsed = importer::parse_model_description(&xml)
        .map_err(|e| format!("{}: {PUBLISHED_DESCRIPTION}: {e}", fmu.id))?;
    if parsed.model_identifier != fmu.id {
        return Err(format!(
            "package `{}` describes modelIdentifier `{}`, not the registry's `{}`",
            fmu.package, parsed.model_identifier, fmu.id
        ));
    }
    Ok((xml, html))
}

/// Publishes `fmu`'s description and documentation into `<out_dir>/<Id>/`.
fn publish(fmu: &FmuSource, out_dir: &Path, profile: Profile) -> Result<PathBuf, String> {
    let dir = out_dir.join(fmu.id);
    cargo_build::publish_description(fmu.package, profile, &dir)?;
    Ok(dir)
}

fn build(only: Option<&str>, profile: Profile) -> Result<(), String> {
    let fmus: Vec<&FmuSource> = match only {
        Some(id) => vec![registry::find(id)?],
        None => registry::FMUS.iter().collect(),
    };
    if fmus.is_empty() {
        return Err("the registry (build-fmu/src/registry.rs) lists no FMU".into());
    }
    let out_dir = cargo_build::target_dir()?.join("fmu");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let mut built = Vec::new();
    for fmu in fmus {
        let fmu_path = package_fmu(fmu, &out_dir, profile)?;
        if let Some(plan) = fmu.experiment {
            smoke_run(fmu.id, &fmu_path, plan, &out_dir)?;
        }
        built.push((fmu.id, fmu_path));
    }
    for system in ssp::SYSTEMS {
        pack_ssp(system, &built, &out_dir)?;
    }
    Ok(())
}

/// Writes `<out_dir>/<system>.ssp` from the FMUs `built` in this run, or says
/// why not when a component's FMU was not built (`--only`).
fn pack_ssp(
    system: &ssp::SystemStructure,
    built: &[(&str, PathBuf)],
    out_dir: &Path,
) -> Result<(), String> {
    let path_of = |id: &str| built.iter().find(|(b, _)| *b == id).map(|(_, p)| p);
    if let Some(missing) = system.components.iter().find(|c| path_of(c.fmu).is_none()) {
        println!(
            "skipped {}.ssp: {}.fmu was not built in this run",
            system.name, missing.fmu
        );
        return Ok(());
    }
    let path = out_dir.join(format!("{}.ssp", system.name));
    system.write_ssp(&path, |id| {
        let fmu = path_of(id).ok_or_else(|| format!("{id}.fmu was not built"))?;
        std::fs::read(fmu).map_err(|e| format!("cannot read {}: {e}", fmu.display()))
    })?;
    println!("wrote {}", path.display());
    Ok(())
}

/// Builds and packs `fmu` into `<out_dir>/<Id>.fmu`.
fn package_fmu(fmu: &FmuSource, out_dir: &Path, profile: Profile) -> Result<PathBuf, String> {
    let so = cargo_build::build_cdylib(fmu.package, fmu.lib_name, profile)?;
    let published = publish(fmu, out_dir, profile)?;
    let path = pack(fmu, &published, &so, out_dir)?;
    println!("wrote {}", path.display());
    Ok(path)
}

/// Writes `<out_dir>/<Id>.fmu` from the files published into `published`
/// and the shared object `so`.
fn pack(fmu: &FmuSource, published: &Path, so: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let (xml, html) = describe(fmu, published)?;
    let binary = std::fs::read(so).map_err(|e| format!("cannot read {}: {e}", so.display()))?;
    let path = out_dir.join(format!("{}.fmu", fmu.id));
    package::write_fmu(
        &path,
        &FmuContents {
            model_identifier: fmu.id,
            model_description: &xml,
            documentation: &html,
            linux64_binary: &binary,
            resources: &[],
        },
    )?;
    Ok(path)
}

/// Runs the default experiment of the packaged FMU and writes its CSV and plot.
fn smoke_run(id: &str, fmu: &Path, plan: &ExperimentPlan, out_dir: &Path) -> Result<(), String> {
    let run = experiment::run_default_experiment(fmu, plan.recorded)?;
    let csv_path = out_dir.join(format!("{id}-default.csv"));
    write_file(&csv_path, run.recording.to_csv(&run.schedule).as_bytes())?;
    let svg_path = out_dir.join(format!("{id}-default.svg"));
    let title = plot_title(id, plan, &run.schedule);
    let svg = plot::plot_svg(
        &title,
        &run.recording,
        &run.display_units,
        plan.panels,
        plan.plot_until,
    )?;
    write_file(&svg_path, svg.as_bytes())?;
    println!("wrote {}", csv_path.display());
    println!("wrote {}", svg_path.display());
    for summary in plan.summaries {
        println!(
            "{id}: {} = {}",
            summary.label,
            run.recording.summarize(summary)?
        );
    }
    println!(
        "{id}: {} communication steps in {:.3} s wall time (unpack, load, instantiate, run)",
        run.steps,
        run.wall_time.as_secs_f64()
    );
    Ok(())
}

/// What ran, for the plot: the FMU, its default experiment's span and step
/// and what the experiment is.
fn plot_title(id: &str, plan: &ExperimentPlan, schedule: &experiment::Schedule) -> String {
    format!(
        "{id}.fmu default experiment ({}–{} s, step {} s): {}",
        schedule.start,
        schedule.stop,
        schedule.step_size(),
        plan.what
    )
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    /// Every registry entry's crate publishes files that describe it under
    /// its id, and its smoke run names only Real variables of its description.
    #[test]
    fn every_registered_fmu_describes_itself_and_plans_known_variables() {
        let dir = tempfile::tempdir().unwrap();
        for fmu in registry::FMUS {
            let published = publish(fmu, dir.path(), Profile::Dev).unwrap();
            let (xml, html) = describe(fmu, &published).unwrap();
            let description = importer::parse_model_description(&xml).unwrap();
            assert!(
                html.contains(&format!("<td>{}</td>", description.guid)),
                "{}",
                fmu.id
            );
            let Some(plan) = fmu.experiment else { continue };
            let named = plan
                .recorded
                .iter()
                .chain(plan.panels.iter().flat_map(|p| p.series))
                .chain(plan.summaries.iter().flat_map(|s| s.variables));
            for name in named {
                assert_eq!(
                    description.variable(name).map(|v| v.kind),
                    Some(importer::VariableType::Real),
                    "{}: `{name}` is not a Real variable of its description",
                    fmu.id
                );
                assert!(
                    plan.recorded.contains(name),
                    "{}: `{name}` not recorded",
                    fmu.id
                );
            }
            // Every CSV column gets a unit from the FMU's own table.
            for name in plan.recorded {
                let unit = description.variable(name).and_then(|v| v.unit.as_deref());
                assert!(
                    unit.is_some_and(|u| !u.is_empty()),
                    "{}: `{name}` declares no unit for its CSV column",
                    fmu.id
                );
            }
            // Every panel's series convert to its unit by the FMU's factors.
            for panel in plan.panels {
                for name in panel.series {
                    let unit = description.variable(name).and_then(|v| v.unit.as_deref());
                    let unit = unit.unwrap_or("");
                    assert!(
                        unit == panel.unit
                            || description
                                .display_units
                                .iter()
                                .any(|d| d.unit == unit && d.name == panel.unit),
                        "{}: `{name}` in `{unit}` cannot be drawn in `{}`",
                        fmu.id,
                        panel.unit
                    );
                }
            }
        }
    }

    #[test]
    fn a_missing_or_foreign_description_is_refused_by_name() {
        let dir = tempfile::tempdir().unwrap();
        let baseline = registry::find("Baseline").unwrap();
        let e = describe(baseline, dir.path()).unwrap_err();
        assert!(
            e.contains("cannot read") && e.contains(PUBLISHED_DESCRIPTION),
            "{e}"
        );
        let published = publish(baseline, dir.path(), Profile::Dev).unwrap();
        let impostor = FmuSource {
            id: "FlexGear",
            ..*baseline
        };
        let e = describe(&impostor, &published).unwrap_err();
        assert!(
            e.contains("package `baseline-fmu` describes modelIdentifier `Baseline`, not the registry's `FlexGear`"),
            "{e}"
        );
        let ghost = FmuSource {
            package: "no-such-package",
            ..*baseline
        };
        let e = publish(&ghost, dir.path(), Profile::Dev).unwrap_err();
        assert!(e.contains("cargo test -p no-such-package"), "{e}");
    }

    /// Baseline solves `dx/dt = -k x + u` exactly per step; with the defaults
    /// `x0 = k = 1`, `u = 0`, 20 000 steps accumulate about n·ε of rounding.
    const EXACT_DECAY_RELATIVE: f64 = 1e-10;

    /// The Baseline cdylib (dev profile, for speed) packed with its published
    /// files into a fresh temporary directory (removed when the guard drops).
    fn packaged_baseline() -> (&'static FmuSource, PathBuf, tempfile::TempDir) {
        let fmu = registry::find("Baseline").unwrap();
        let so = cargo_build::build_cdylib(fmu.package, fmu.lib_name, Profile::Dev).unwrap();
        let out_dir = tempfile::tempdir().unwrap();
        let published = publish(fmu, out_dir.path(), Profile::Dev).unwrap();
        let path = pack(fmu, &published, &so, out_dir.path()).unwrap();
        (fmu, path, out_dir)
    }

    #[test]
    fn baseline_is_packaged_and_runs_through_its_c_api() {
        // The whole path: packed, read back with the zip crate, then loaded
        // and stepped through its C API by build-fmu's importer.
        let (fmu, path, _dir) = packaged_baseline();

        let archive = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let names: Vec<_> = archive.file_names().collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Baseline.so",
                "documentation/index.html"
            ]
        );

        let plan = fmu.experiment.unwrap();
        let run = experiment::run_default_experiment(&path, plan.recorded).unwrap();
        // The CSV's columns: the FMU's variable names with the FMU's units.
        assert_eq!(
            run.recording.to_csv(&run.schedule).lines().next(),
            Some("time [s],x [1],der(x) [1/s]")
        );
        assert_eq!(run.steps, 20_000);
        assert_eq!(run.recording.time.last(), Some(&20.0));
        let (x, der_x) = (
            run.recording.column("x").unwrap(),
            run.recording.column("der(x)").unwrap(),
        );
        for (k, t) in run.recording.time.iter().enumerate() {
            let exact = (-t).exp();
            assert!(
                (x[k] - exact).abs() <= EXACT_DECAY_RELATIVE * exact,
                "x({t}) = {} but exp(-t) = {exact}",
                x[k]
            );
            assert_eq!(der_x[k], -x[k], "der(x) = -k x + u at t = {t}");
        }
    }

    /// The `fmi` crate, an independent importer, records the same run of the
    /// packaged Baseline FMU bit for bit: same schedule, same calls, same
    /// binary, so any difference is an importer's fault.
    #[test]
    fn our_importer_and_the_fmi_crate_record_the_same_run() {
        let (fmu, path, _dir) = packaged_baseline();
        let recorded = fmu.experiment.unwrap().recorded;
        let ours = experiment::run_default_experiment(&path, recorded).unwrap();
        let theirs = fmi_crate_reference::run_default_experiment(&path, recorded);
        assert_eq!(ours.recording.names, recorded);
        assert_eq!(ours.recording.time.len(), ours.steps + 1);
        assert_eq!(
            ours.recording,
            experiment::Recording {
                units: ours.recording.units.clone(),
                ..theirs
            }
        );
    }

    /// A call the FMI 2.0 state machine forbids (§4.2.4: no `fmi2DoStep`
    /// before initialization) fails with the function, the time, the status
    /// and the FMU's own message, which the log also keeps.
    #[test]
    fn refused_calls_name_the_function_the_status_and_the_fmu_reason() {
        let (_, path, _dir) = packaged_baseline();
        let fmu = importer::Fmu::open(&path).unwrap();
        let mut instance = fmu.instantiate("refused").unwrap();
        let e = instance.do_step(0.0, 1e-3).unwrap_err();
        let expected = format!(
            "{}: fmi2DoStep at t = 0 returned fmi2Error (FMU: ",
            path.display()
        );
        assert!(e.starts_with(&expected), "{e}");
        let log = instance.take_log();
        assert_eq!(log.len(), 1, "{log:?}");
        assert_eq!(log[0].status, fmi2_export::types::fmi2Status::Error);
        assert!(e.ends_with(&format!("{})", log[0].message)), "{e}");
        drop(instance);
        drop(fmu);
    }

    #[test]
    fn importer_errors_name_the_fmu_and_the_cause() {
        let dir = tempfile::tempdir().unwrap();
        let out_dir = dir.path();
        let fmu = registry::find("Baseline").unwrap();
        let not_a_library = out_dir.join("junk.so");
        std::fs::write(&not_a_library, b"not an ELF file").unwrap();
        let published = publish(fmu, out_dir, Profile::Dev).unwrap();
        let path = pack(fmu, &published, &not_a_library, out_dir).unwrap();
        let e = experiment::run_default_experiment(&path, &["x"])
            .err()
            .unwrap();
        assert!(e.starts_with(&path.display().to_string()), "{e}");
        assert!(
            e.contains("cannot load binaries/linux64/Baseline.so"),
            "{e}"
        );

        let missing = out_dir.join("missing.fmu");
        let e = experiment::run_default_experiment(&missing, &["x"])
            .err()
            .unwrap();
        assert!(e.contains("missing.fmu: cannot open"), "{e}");
    }

    #[test]
    fn command_line_modes() {
        let release = Profile::Release;
        assert_eq!(
            parse_args(&[]),
            Ok(Mode::Build {
                only: None,
                profile: release
            })
        );
        assert_eq!(
            parse_args(&args(&["--only", "Baseline"])),
            Ok(Mode::Build {
                only: Some("Baseline".into()),
                profile: release
            })
        );
        assert_eq!(
            parse_args(&args(&["--dev", "--only", "Baseline"])),
            Ok(Mode::Build {
                only: Some("Baseline".into()),
                profile: Profile::Dev
            })
        );
        for bad in [
            &["--only"][..],
            &["--dev", "--dev"],
            &["--only", "a", "--only", "b"],
        ] {
            assert!(parse_args(&args(bad)).is_err(), "{bad:?}");
        }
        assert!(parse_args(&args(&["--write-model-description"])).is_err());
        let e = parse_args(&args(&["--frobnicate"])).unwrap_err();
        assert!(
            e.contains("unexpected arguments") && e.contains("usage"),
            "{e}"
        );
    }
}
