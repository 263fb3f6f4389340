//! Work and CPU time of the stiff integrator (`flexgear::solver::stiff`) on
//! the landing model's ingredients: penalty-contact bounces, LuGre
//! stick-slip, and dense stiff linear systems of the landing's sizes, at
//! tolerances 1e-4 to 1e-10. Prints figures; asserts nothing about time,
//! which is the machine's business.
//!
//! ```text
//! cargo bench --bench stiff
//! ```
//!
//! It lives beside the test problems it measures (`tests/stiff/`), as the
//! root of its own target (see the root `Cargo.toml`).

mod problems;

use flexgear::solver::stiff::{Rodas4, StiffStats, StiffSystem};
use flexgear::solver::Tolerances;
use fmi2_testing::cpu_time::cpu_seconds;
use problems::{Bouncer, Lander, StickSlip, StiffLinear};
use std::hint::black_box;

/// Repeats per figure; the smallest CPU time is reported (the least
/// disturbed run on a shared machine).
const REPEATS: usize = 5;

const TOLERANCES: [f64; 4] = [1e-4, 1e-6, 1e-8, 1e-10];

/// Integrates `system` from `y0` over `[0, end]` in advances of
/// `communication` seconds (or one advance if `None`): the best CPU time
/// of [`REPEATS`] runs and the work counters.
fn run<S: StiffSystem>(
    make: impl Fn() -> S,
    y0: &[f64],
    end: f64,
    communication: Option<f64>,
    tolerance: f64,
) -> (f64, StiffStats)
where
    S::Error: std::fmt::Debug,
{
    let mut best = f64::INFINITY;
    let mut stats = StiffStats::default();
    for _ in 0..REPEATS {
        let mut system = make();
        let tolerances = Tolerances {
            relative: tolerance,
            absolute: tolerance,
            max_step: f64::INFINITY,
        };
        let mut rodas = Rodas4::new(system.dimension(), tolerances).expect("valid tolerances");
        let mut y = y0.to_vec();
        let mut t = 0.0;
        let start = cpu_seconds();
        match communication {
            None => rodas
                .advance_to(&mut system, &mut t, &mut y, end)
                .expect("integrates"),
            Some(dt) => {
                let steps = (end / dt).round() as u32;
                for k in 1..=steps {
                    rodas
                        .advance_to(&mut system, &mut t, &mut y, f64::from(k) * dt)
                        .expect("integrates");
                }
            }
        }
        best = best.min(cpu_seconds() - start);
        black_box(&y);
        stats = rodas.stats();
    }
    (best, stats)
}

fn print_header(title: &str) {
    println!("\n{title}");
    println!(
        "{:>8} {:>10} {:>9} {:>9} {:>10} {:>9} {:>9} {:>10}",
        "tol", "CPU [ms]", "accepted", "rejected", "rhs", "Jacobians", "LUs", "µs/step"
    );
}

fn print_row(tolerance: f64, (cpu, s): (f64, StiffStats)) {
    println!(
        "{:>8.0e} {:>10.3} {:>9} {:>9} {:>10} {:>9} {:>9} {:>10.2}",
        tolerance,
        cpu * 1e3,
        s.accepted_steps,
        s.rejected_steps,
        s.rhs_evaluations,
        s.jacobian_evaluations,
        s.lu_factorizations,
        cpu * 1e6 / (s.accepted_steps + s.rejected_steps) as f64
    );
}

fn main() {
    print_header("Bouncing foot, penalty contact 2000 rad/s, no damping: 5 s, 6 bounces (n = 2, FD Jacobian)");
    for tolerance in TOLERANCES {
        print_row(
            tolerance,
            run(|| Bouncer::FOOT, &[1.0, 0.0], 5.0, None, tolerance),
        );
    }
    print_header("  the same in 1-ms advances (an FMU master's communication step)");
    for tolerance in TOLERANCES {
        print_row(
            tolerance,
            run(|| Bouncer::FOOT, &[1.0, 0.0], 5.0, Some(1e-3), tolerance),
        );
    }
    print_header("LuGre stick-slip foot, 5 s, 26 stick-slip cycles (n = 3, FD Jacobian)");
    for tolerance in TOLERANCES {
        print_row(
            tolerance,
            run(|| StickSlip::FOOT, &[0.0; 3], 5.0, None, tolerance),
        );
    }
    let landing = Lander::DEFAULT.initial_state(0.05, 0.5);
    print_header(
        "Miniature landing (20 kg on two splayed legs, contact, LuGre): 5 s (n = 14, FD Jacobian)",
    );
    for tolerance in TOLERANCES {
        print_row(
            tolerance,
            run(|| Lander::DEFAULT, &landing, 5.0, None, tolerance),
        );
    }
    print_header("  the same in 1-ms advances");
    for tolerance in TOLERANCES {
        print_row(
            tolerance,
            run(|| Lander::DEFAULT, &landing, 5.0, Some(1e-3), tolerance),
        );
    }
    for n in [22, 50, 90] {
        let ones = vec![1.0; n];
        print_header(&format!(
            "Stiff linear y' = A y, n = {n}, eigenvalues -1 to -1e4 plus a skew part: 1 s, analytic Jacobian"
        ));
        for tolerance in TOLERANCES {
            print_row(
                tolerance,
                run(|| StiffLinear::new(n, true), &ones, 1.0, None, tolerance),
            );
        }
        print_header(&format!("  n = {n}, finite-difference Jacobian"));
        let tolerance = 1e-6;
        print_row(
            tolerance,
            run(|| StiffLinear::new(n, false), &ones, 1.0, None, tolerance),
        );
    }
}
