//! Speed figures of the landing model (issue targets: the 5-s default
//! landing, PRB 3R, in at most 10 ms CPU at the default tolerance with the
//! positions within 1e-6 m of a tolerance-1e-12 run; the uniform chain with
//! N = 10 in at most 50 ms), how the cost grows with the joint count, and
//! where the integrator's steps go (free flight, contact with the feet
//! sticking, contact with a foot sliding). Prints figures; asserts nothing
//! about time, which is the machine's business.
//!
//! ```text
//! cargo bench --bench landing
//! ```

use flexgear::landing::params::ChainKind;
use flexgear::landing::{LandingParams, LandingSimulation};
use flexgear::solver::stiff::StiffStats;
use fmi2_testing::cpu_time::min_cpu;
use std::hint::black_box;

/// The default experiment's length \[s\].
const LANDING: f64 = 5.0;
/// The communication step of the phase breakdown \[s\] (an importer's).
const COMMUNICATION_STEP: f64 = 1e-3;
/// Repeats per CPU figure; the least disturbed one is reported.
const REPEATS: usize = 7;

/// The fuselage position `(x, y)` and roll after `LANDING` seconds, and the
/// integrator's work.
fn land(params: LandingParams) -> ([f64; 3], StiffStats) {
    let mut sim = LandingSimulation::new(params, 0.0).expect("valid parameters");
    sim.advance_to(LANDING).expect("the landing integrates");
    let y = sim.state();
    ([y[0], y[1], y[2]], sim.integrator().stats())
}

fn with_tolerance(mut params: LandingParams, tolerance: f64) -> LandingParams {
    params.solver.relative_tolerance = tolerance;
    params.solver.absolute_tolerance = tolerance;
    params
}

fn uniform(joints: i32) -> LandingParams {
    let mut p = LandingParams::default();
    p.chain.kind = ChainKind::Uniform;
    p.chain.joints = joints;
    p
}

/// One line: CPU time and work; with `reference_tolerance`, also the
/// largest position difference to a run at that tolerance.
fn report(label: &str, params: LandingParams, reference_tolerance: Option<f64>) {
    let (seconds, (pose, stats)) = min_cpu(REPEATS, || land(black_box(params)));
    print!(
        "{label:<34} {:>8.2} ms CPU  {:>5} steps ({:>3} rejected)  {:>7} rhs  {:>5} LU",
        seconds * 1e3,
        stats.accepted_steps,
        stats.rejected_steps,
        stats.rhs_evaluations,
        stats.lu_factorizations,
    );
    if let Some(tolerance) = reference_tolerance {
        let (reference, _) = land(with_tolerance(params, tolerance));
        let deviation = pose[..2]
            .iter()
            .zip(&reference[..2])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        print!("  |position - tol {tolerance:e}| = {deviation:.1e} m");
    }
    println!();
}

/// What an importer reads after each communication step.
#[derive(Clone, Copy)]
enum Read {
    /// The roll, from the state.
    State,
    /// Every output.
    Outputs,
}

/// The landing advanced as an importer steps the FMU: `LANDING` seconds in
/// `COMMUNICATION_STEP`s (interpolating), reading `read` at each point.
fn communicate(params: LandingParams, read: Read) -> f64 {
    let mut sim = LandingSimulation::new(params, 0.0).expect("valid parameters");
    let steps = (LANDING / COMMUNICATION_STEP).round() as usize;
    let mut roll = 0.0;
    for k in 1..=steps {
        sim.advance_interpolating(k as f64 * COMMUNICATION_STEP)
            .expect("the landing integrates");
        roll += match read {
            Read::State => sim.fuselage().roll,
            Read::Outputs => sim.outputs().expect("outputs").fuselage.roll,
        };
    }
    roll
}

/// CPU time of [`communicate`] against [`land`]'s: what the communication
/// points cost beyond the integration (interpolation, the discrete update,
/// and what is read).
fn report_communication(label: &str, params: LandingParams) {
    let (integrated, _) = min_cpu(REPEATS, || land(black_box(params)));
    let points = LANDING / COMMUNICATION_STEP;
    for (read, what) in [(Read::State, "the roll"), (Read::Outputs, "every output")] {
        let (communicated, _) = min_cpu(REPEATS, || communicate(black_box(params), read));
        println!(
            "{label:<34} {:>8.2} ms CPU in {COMMUNICATION_STEP} s steps reading {what}: {:.2} µs a step, {:.2} µs of it at the points",
            communicated * 1e3,
            communicated / points * 1e6,
            (communicated - integrated) / points * 1e6,
        );
    }
}

/// Steps and right-hand sides per phase, advanced as the FMU advances
/// (interpolating: the integrator runs past the communication points while
/// nothing changes), attributed at the communication points: free flight (no foot on the deck), contact with both contacts
/// slower than the Stribeck velocity (sticking), contact with a foot
/// sliding.
fn phases(label: &str, params: LandingParams) {
    let mut sim = LandingSimulation::new(params, 0.0).expect("valid parameters");
    let slip = params.friction.stribeck_velocity;
    let mut totals = [(0u64, 0u64, 0u64, 0.0f64); 3];
    let names = ["free flight", "contact, sticking", "contact, sliding"];
    let mut before = sim.integrator().stats();
    let mut t = 0.0;
    while t < LANDING - 0.5 * COMMUNICATION_STEP {
        t += COMMUNICATION_STEP;
        sim.advance_interpolating(t)
            .expect("the landing integrates");
        let o = sim.outputs().expect("outputs");
        let phase = if !o.feet.iter().any(|f| f.in_contact) {
            0
        } else if o
            .feet
            .iter()
            .all(|f| !f.in_contact || f.slip_velocity.abs() < slip)
        {
            1
        } else {
            2
        };
        let now = sim.integrator().stats();
        let entry = &mut totals[phase];
        entry.0 += now.accepted_steps - before.accepted_steps;
        entry.1 += now.rejected_steps - before.rejected_steps;
        entry.2 += now.rhs_evaluations - before.rhs_evaluations;
        entry.3 += COMMUNICATION_STEP;
        before = now;
    }
    println!("{label}, advanced in {COMMUNICATION_STEP} s communication steps:");
    for (name, (accepted, rejected, rhs, time)) in names.iter().zip(totals) {
        println!(
            "  {name:<20} {time:>6.3} s  {accepted:>5} steps ({rejected:>3} rejected)  {rhs:>7} rhs"
        );
    }
}

/// The reference tolerance of the accuracy target.
const REFERENCE_TOLERANCE: f64 = 1e-12;

fn main() {
    report(
        "default landing (PRB 3R)",
        LandingParams::default(),
        Some(REFERENCE_TOLERANCE),
    );
    let mut passive = LandingParams::default();
    passive.activation.enabled = false;
    report("default landing, passive gear", passive, None);
    for joints in [3, 5, 10, 20] {
        report(
            &format!("uniform chain, N = {joints}"),
            uniform(joints),
            None,
        );
    }
    report_communication("default landing (PRB 3R)", LandingParams::default());
    phases("default landing (PRB 3R)", LandingParams::default());
    phases("uniform chain, N = 10", uniform(10));
}
