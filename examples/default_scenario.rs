//! The paper's 20-s scenario with the defaults of docs/MODEL.md §8, without FMI:
//! prints CSV (every `--interval` seconds, default 0.01) to stdout and the
//! integrator's work to stderr.
//!
//! ```text
//! cargo run --release --example default_scenario > default.csv
//! cargo run --release --example default_scenario -- --linear --interval 0.001
//! ```

use flexgear::model::Params;
use flexgear::simulation::Simulation;
use std::process::ExitCode;

const STOP_TIME: f64 = 20.0;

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
    println!(
        "time,roll,reference_roll,control_error,control_torque,legR_tip_deflection,legL_tip_deflection,legR_stress_ratio,legL_stress_ratio,total_energy,angular_momentum"
    );
    let steps = (STOP_TIME / interval).round() as u64;
    let started = std::time::Instant::now();
    for k in 0..=steps {
        if k > 0 {
            sim.advance_to(k as f64 * interval)
                .map_err(|e| e.to_string())?;
        }
        let o = sim.outputs().map_err(|e| e.to_string())?;
        println!(
            "{},{},{},{},{},{},{},{},{},{},{}",
            sim.time(),
            o.roll,
            o.reference_roll,
            o.control_error,
            o.control_torque,
            o.legs[0].tip_deflection,
            o.legs[1].tip_deflection,
            o.legs[0].stress_ratio,
            o.legs[1].stress_ratio,
            o.total_energy,
            o.angular_momentum
        );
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
