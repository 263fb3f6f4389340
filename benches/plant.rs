//! Speed figures of the physics core (issue targets: the 20-s default run in
//! at most 5 ms CPU, with `leg.length = 0.1` in at most 20 ms, roll within
//! 1e-7 rad of a run at tolerance 1e-12). Prints figures; asserts nothing
//! about time, which is the machine's business.
//!
//! ```text
//! cargo bench --bench plant
//! ```

use flexgear::model::{Coordinates, Inputs, Params, Plant};
use flexgear::simulation::Simulation;
use flexgear::solver::ModalSystem;
use fmi2_testing::cpu_time::min_cpu;
use std::hint::black_box;

fn twenty_seconds(p: Params) -> (f64, u64, u64) {
    let mut sim = Simulation::new(p, 0.0).expect("valid parameters");
    sim.advance_to(20.0).expect("integration succeeds");
    let stats = sim.stats();
    (
        sim.state().q[0],
        stats.forcing_evaluations,
        stats.accepted_steps,
    )
}

/// The 20-s run in 1-ms advances, as an FMU importer steps it.
fn twenty_seconds_in_pieces(p: Params) -> (f64, u64, u64) {
    let mut sim = Simulation::new(p, 0.0).expect("valid parameters");
    for k in 1..=20_000 {
        sim.advance_to(f64::from(k) * 1e-3)
            .expect("integration succeeds");
    }
    let stats = sim.stats();
    (
        sim.state().q[0],
        stats.forcing_evaluations,
        stats.single_steps,
    )
}

fn scenario(name: &str, p: Params, target_ms: f64) {
    let mut tight = p;
    tight.solver.relative_tolerance = 1e-12;
    tight.solver.absolute_tolerance = 1e-14;
    let (reference, ..) = twenty_seconds(tight);
    let (seconds, (roll, evaluations, steps)) = min_cpu(20, || twenty_seconds(black_box(p)));
    println!(
        "{name:<28} {:>8.3} ms CPU (target {target_ms} ms)  {steps:>5} double steps  {evaluations:>6} forcing evaluations  |roll - roll(tol 1e-12)| = {:.1e} rad (target 1e-7)",
        seconds * 1e3,
        (roll - reference).abs()
    );
}

fn main() {
    let p = Params::default();
    let plant = Plant::new(&p).expect("valid parameters");
    let inputs = Inputs::default();
    let q = Coordinates::new(0.1, 7.5e-3, -2.5e-3, -7.5e-3, 2.5e-3);
    let qd = Coordinates::new(0.2, 0.1, -0.03, -0.1, 0.03);
    const CALLS: usize = 1_000_000;
    let (rhs, _) = min_cpu(5, || {
        for i in 0..CALLS {
            black_box(
                plant
                    .evaluate(i as f64 * 1e-6, black_box(&q), black_box(&qd), &inputs)
                    .ok(),
            );
        }
    });
    let system = plant.with_inputs(&inputs);
    let (forcing, _) = min_cpu(5, || {
        for i in 0..CALLS {
            black_box(
                system
                    .forcing(i as f64 * 1e-6, black_box(&q), black_box(&qd))
                    .ok(),
            );
        }
    });
    let mut linear = p;
    linear.nonlinear = false;
    let linear_plant = Plant::new(&linear).expect("valid parameters");
    let (rhs_linear, _) = min_cpu(5, || {
        for i in 0..CALLS {
            black_box(
                linear_plant
                    .evaluate(i as f64 * 1e-6, black_box(&q), black_box(&qd), &inputs)
                    .ok(),
            );
        }
    });
    println!(
        "right-hand side (full model, M(q)⁻¹ by Sherman-Morrison){:>6.1} ns",
        rhs / CALLS as f64 * 1e9
    );
    println!(
        "right-hand side (linear model, M₀⁻¹ reused)             {:>6.1} ns",
        rhs_linear / CALLS as f64 * 1e9
    );
    println!(
        "modal forcing g(t, η, η̇) (full model)                  {:>6.1} ns",
        forcing / CALLS as f64 * 1e9
    );
    let forcing_ns = forcing / CALLS as f64;
    let (seconds, (_, evaluations, _)) = min_cpu(20, || twenty_seconds(black_box(p)));
    println!(
        "20-s default run: {evaluations} forcing evaluations x {:.1} ns = {:.3} ms, {:.0} % of the run's {:.3} ms",
        forcing_ns * 1e9,
        evaluations as f64 * forcing_ns * 1e3,
        100.0 * evaluations as f64 * forcing_ns / seconds,
        seconds * 1e3
    );
    println!();
    scenario("default, full model", p, 5.0);
    scenario("default, linear model", linear, 5.0);
    let mut short = p;
    short.leg.length = 0.1;
    scenario("leg.length = 0.1 (ω₂ 1.2e4 rad/s)", short, 20.0);
    let (reference, ..) = twenty_seconds({
        let mut tight = p;
        tight.solver.relative_tolerance = 1e-12;
        tight.solver.absolute_tolerance = 1e-14;
        tight
    });
    let (seconds, (roll, evaluations, single)) =
        min_cpu(10, || twenty_seconds_in_pieces(black_box(p)));
    println!(
        "default, 20 000 advances of 1 ms  {:>8.3} ms CPU ({:.2} µs per advance)  {single} of 20000 single steps  {evaluations:>6} forcing evaluations  |roll - roll(tol 1e-12)| = {:.1e} rad",
        seconds * 1e3,
        seconds / 20_000.0 * 1e6,
        (roll - reference).abs()
    );
    let mut shorter = p;
    shorter.leg.length = 0.05;
    scenario("leg.length = 0.05 (ω₂ 4.9e4 rad/s)", shorter, 20.0);
}
