//! The stiff integrator allocates nothing while stepping: a counting global
//! allocator around `advance_to`, `step`, dense output and the crossing
//! search, on problems that exercise every path (finite-difference and
//! analytic Jacobians, rejections at kinks, the accepted-step hook, many
//! short advances).

use super::problems::{Bouncer, StickSlip, StiffLinear};
use flexgear::solver::stiff::{Rodas4, StiffSystem};
use flexgear::solver::Tolerances;
use fmi2_testing::counting_allocator::allocations;
use std::hint::black_box;

fn integrator<S: StiffSystem>(system: &S) -> Rodas4 {
    let tolerances = Tolerances {
        relative: 1e-6,
        absolute: 1e-6,
        max_step: 0.05,
    };
    Rodas4::new(system.dimension(), tolerances).unwrap()
}

/// Allocations made by `f`.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = allocations();
    f();
    allocations() - before
}

#[test]
fn stepping_allocates_nothing() {
    // Contact kinks with rejections, in 1-ms advances as an FMU master steps.
    let mut bouncer = Bouncer::FOOT;
    let mut rodas = integrator(&bouncer);
    let (mut t, mut y) = (0.0, [1.0, 0.0]);
    let mut out = [0.0; 2];
    let count = allocations_in(|| {
        for k in 1..=2000 {
            rodas
                .advance_to(&mut bouncer, &mut t, &mut y, f64::from(k) * 1e-3)
                .unwrap();
            let last = rodas.last_step().unwrap();
            last.interpolate(0.5 * (last.t_start + last.t), &mut out);
            let mut scratch = [0.0; 2];
            black_box(last.first_crossing(|_, y| y[0], &mut scratch));
        }
    });
    assert_eq!(count, 0, "bouncing: {count} allocations");
    assert!(rodas.stats().rejected_steps > 0, "the kinks were crossed");

    // Stick-slip with a per-component tolerance, in one long advance.
    let mut block = StickSlip::FOOT;
    let mut rodas = integrator(&block);
    let (mut t, mut y) = (0.0, [0.0; 3]);
    let count = allocations_in(|| rodas.advance_to(&mut block, &mut t, &mut y, 2.0).unwrap());
    assert_eq!(count, 0, "stick-slip: {count} allocations");

    // A 50-dimensional system with its analytic Jacobian, and fixed steps.
    let mut linear = StiffLinear::new(50, true);
    let mut rodas = integrator(&linear);
    let (mut t, mut y) = (0.0, vec![1.0; 50]);
    let count = allocations_in(|| {
        rodas.advance_to(&mut linear, &mut t, &mut y, 1.0).unwrap();
        for _ in 0..10 {
            rodas.step(&mut linear, &mut t, &mut y, 1e-3).unwrap();
        }
    });
    assert_eq!(count, 0, "linear: {count} allocations");
}
