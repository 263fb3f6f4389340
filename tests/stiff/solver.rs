//! The stiff integrator (`flexgear::solver::stiff`) against closed forms and
//! invariants: convergence order, stiff accuracy, a stiff oscillator, penalty
//! contact, LuGre stick-slip, and the advance API (exact end times,
//! step-size memory, errors).

use super::problems::{Bouncer, Lander, ProtheroRobinson, Smooth, StickSlip, StiffLinear, TwoMass};
use flexgear::solver::stiff::{
    AcceptedStep, InvalidTolerances, PreviousStep, Rodas4, StepMemory, StiffSystem,
};
use flexgear::solver::{SolverError, Tolerances};
use std::convert::Infallible;

fn tolerances(tolerance: f64) -> Tolerances {
    Tolerances {
        relative: tolerance,
        absolute: tolerance,
        max_step: f64::INFINITY,
    }
}

fn integrator<S: StiffSystem>(system: &S, tolerance: f64) -> Rodas4 {
    Rodas4::new(system.dimension(), tolerances(tolerance)).expect("valid tolerances")
}

fn max_abs_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

// ---------------------------------------------------------------- order

/// RODAS4 has order 4; over steps 2/40 … 2/320 the measured slope of the
/// global error is 3.4 to 3.95 (the coarsest steps are not yet asymptotic),
/// so the least-squares slope of the three finest halvings is within 0.3.
const ORDER_TOLERANCE: f64 = 0.3;

#[test]
fn fixed_steps_converge_with_order_four() {
    let mut errors = Vec::new();
    let counts = [40, 80, 160, 320];
    for steps in counts {
        let mut system = Smooth;
        let mut rodas = integrator(&system, 1.0);
        let (mut t, mut y) = (0.0, [1.0, 1.0]);
        let h = 2.0 / f64::from(steps);
        for _ in 0..steps {
            rodas.step(&mut system, &mut t, &mut y, h).unwrap().unwrap();
        }
        errors.push(max_abs_difference(&y, &Smooth::exact(t)));
    }
    // Least-squares slope of log(error) against log(h).
    let points: Vec<(f64, f64)> = counts
        .iter()
        .zip(&errors)
        .map(|(k, e)| ((2.0 / f64::from(*k)).ln(), e.ln()))
        .collect();
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / points.len() as f64;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / points.len() as f64;
    let slope = points
        .iter()
        .map(|p| (p.0 - mean_x) * (p.1 - mean_y))
        .sum::<f64>()
        / points.iter().map(|p| (p.0 - mean_x).powi(2)).sum::<f64>();
    assert!(
        (slope - 4.0).abs() < ORDER_TOLERANCE,
        "measured order {slope} (errors {errors:?})"
    );
}

// ---------------------------------------------------------------- Prothero-Robinson

/// The global error on Prothero-Robinson stays below the tolerance itself
/// (measured: 0.01 to 0.5 of it from 1e-4 to 1e-10; the solution is on its
/// slow manifold after every step, so errors do not accumulate).
const PROTHERO_ROBINSON_ERROR_FACTOR: f64 = 1.0;
/// Shortest step allowed on Prothero-Robinson with λ = −10⁶ once the start
/// is over (`t > 1 s`; the first step is a guess from `‖y₀‖/‖f₀‖` and grows
/// sixfold per step): a thousand times `1/|λ|`. An integrator that resolved
/// the stiff mode would need steps near `1/|λ|` = 1e-6 s.
const PROTHERO_ROBINSON_MIN_STEP: f64 = 1e-3;
/// Start-up time excluded from the shortest-step check \[s\].
const PROTHERO_ROBINSON_START: f64 = 1.0;
/// Step budget for the 10 s at tolerances 1e-4 to 1e-8: measured 10 to 73
/// accepted steps; resolving the stiff mode would take 10⁷.
const PROTHERO_ROBINSON_MAX_STEPS: u64 = 200;

/// `system` with `hook` called after each of its accepted steps; everything
/// else delegated.
struct Observed<S, H> {
    system: S,
    hook: H,
}

impl<S: StiffSystem, H: FnMut(&AcceptedStep<'_>)> StiffSystem for Observed<S, H> {
    type Error = S::Error;
    fn dimension(&self) -> usize {
        self.system.dimension()
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), S::Error> {
        self.system.rhs(t, y, dy)
    }
    fn jacobian(&mut self, t: f64, y: &[f64], jacobian: &mut [f64]) -> Result<bool, S::Error> {
        self.system.jacobian(t, y, jacobian)
    }
    fn time_derivative(&mut self, t: f64, y: &[f64], dfdt: &mut [f64]) -> Result<bool, S::Error> {
        self.system.time_derivative(t, y, dfdt)
    }
    fn quadrature_states(&self) -> usize {
        self.system.quadrature_states()
    }
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        self.system.absolute_tolerance_factors(factors);
    }
    fn relative_tolerance_factors(&self, factors: &mut [f64]) {
        self.system.relative_tolerance_factors(factors);
    }
    fn accepted_step(&mut self, step: &AcceptedStep<'_>) -> Result<(), S::Error> {
        (self.hook)(step);
        self.system.accepted_step(step)
    }
}

#[test]
fn prothero_robinson_reaches_the_slow_solution_without_tiny_steps() {
    for tolerance in [1e-4, 1e-6, 1e-8] {
        let (mut shortest, mut calls, mut last_t) = (f64::INFINITY, 0u64, 0.0);
        let mut system = Observed {
            system: ProtheroRobinson { lambda: -1e6 },
            hook: |step: &AcceptedStep<'_>| {
                assert_eq!(step.t_start, last_t, "steps follow each other");
                assert!(step.t > step.t_start);
                last_t = step.t;
                calls += 1;
                if step.t_start > PROTHERO_ROBINSON_START {
                    shortest = shortest.min(step.t - step.t_start);
                }
            },
        };
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, [0.0]);
        rodas.advance_to(&mut system, &mut t, &mut y, 10.0).unwrap();
        let error = (y[0] - t.sin()).abs();
        assert!(
            error < PROTHERO_ROBINSON_ERROR_FACTOR * tolerance,
            "tolerance {tolerance:e}: error {error:e}"
        );
        assert!(
            shortest > PROTHERO_ROBINSON_MIN_STEP,
            "tolerance {tolerance:e}: shortest step {shortest:e}"
        );
        let steps = rodas.stats().accepted_steps;
        assert_eq!(calls, steps);
        assert!(
            steps < PROTHERO_ROBINSON_MAX_STEPS,
            "tolerance {tolerance:e}: {steps} steps"
        );
    }
}

// ---------------------------------------------------------------- stiff oscillator

/// Over 5 s (8 periods of the slow mode) the global error accumulates to a
/// few times the local tolerance (measured 5.0, 7.7 and 8.9 times it at
/// 1e-6, 1e-8, 1e-10): a factor 20 bounds it.
const OSCILLATOR_ERROR_FACTOR: f64 = 20.0;

fn oscillator_error(system: TwoMass, y0: [f64; 4], tolerance: f64) -> (f64, u64) {
    let mut system = system;
    let mut rodas = integrator(&system, tolerance);
    let (mut t, mut y) = (0.0, y0);
    let mut worst: f64 = 0.0;
    for k in 1..=50 {
        rodas
            .advance_to(&mut system, &mut t, &mut y, f64::from(k) * 0.1)
            .unwrap();
        worst = worst.max(max_abs_difference(&y, &system.exact(&y0, t)));
    }
    (worst, rodas.stats().accepted_steps)
}

#[test]
fn damped_stiff_oscillator_matches_the_modal_solution() {
    // Both modes excited: the fast one (ζ ≈ 2) dies out within milliseconds.
    let y0 = [0.01, 0.012, 0.0, 0.5];
    for tolerance in [1e-6, 1e-8, 1e-10] {
        let (error, _) = oscillator_error(TwoMass::landing_like(TwoMass::BETA), y0, tolerance);
        assert!(
            error < OSCILLATOR_ERROR_FACTOR * tolerance,
            "tolerance {tolerance:e}: error {error:e}"
        );
    }
}

/// Undamped, the phase error grows without bound: over 8 periods it
/// reached 8.3, 12 and 14 times the tolerance at 1e-6, 1e-8, 1e-10; 30
/// bounds it.
const UNDAMPED_ERROR_FACTOR: f64 = 30.0;

/// An integrator that resolved the 1000 rad/s mode would need some 30 000
/// steps for these 5 s at 1e-6 (measured with that mode excited); following
/// the 10 rad/s mode alone takes a few hundred.
const SLOW_MODE_MAX_STEPS: u64 = 2000;

#[test]
fn undamped_stiff_oscillator_follows_its_slow_mode_with_long_steps() {
    let system = TwoMass::landing_like(0.0);
    let y0 = system.slow_mode(0.01);
    for tolerance in [1e-6, 1e-8] {
        let (error, steps) = oscillator_error(system, y0, tolerance);
        assert!(
            error < UNDAMPED_ERROR_FACTOR * tolerance,
            "tolerance {tolerance:e}: error {error:e}"
        );
        assert!(
            steps < SLOW_MODE_MAX_STEPS,
            "tolerance {tolerance:e}: {steps} steps"
        );
    }
}

/// The two-mass oscillator with its dissipated energy as a fifth state,
/// `Ė = β v·K v`, and which structure it declares: the quadrature, and
/// the second-order form `ẋ = v` of its first four states.
struct WithDissipation {
    oscillator: TwoMass,
    quadrature: bool,
    second_order: bool,
}

impl StiffSystem for WithDissipation {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        5
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        self.oscillator.rhs(t, &y[..4], &mut dy[..4])?;
        dy[4] = self.oscillator.dissipation(y);
        Ok(())
    }
    fn quadrature_states(&self) -> usize {
        usize::from(self.quadrature)
    }
    fn second_order_coordinates(&self) -> usize {
        if self.second_order {
            2
        } else {
            0
        }
    }
}

/// Energy balance `E(t) + E_dissipated(t) = E(0)` over 5 s, relative to
/// `E(0)`: measured 2.7e-9 at 1e-8 (0.27 tolerances); 10 tolerances bound it.
const ENERGY_BALANCE_FACTOR: f64 = 10.0;
/// Agreement of the runs with and without declared structure, relative to
/// the state's size: the reduced iteration matrix (`iteration.rs`) solves
/// the same linear systems with its arithmetic in another order, so the
/// runs differ by rounding alone, carried through the steps (measured
/// 1.5e-12 and 3.9e-12); a wrong reduction errs by the tolerance or more.
const STRUCTURE_AGREEMENT: f64 = 1e-10;

#[test]
fn declared_structure_changes_only_rounding_and_saves_right_hand_sides() {
    let tolerance = 1e-8;
    let oscillator = TwoMass::landing_like(TwoMass::BETA);
    let mut runs = Vec::new();
    for (quadrature, second_order) in [(false, false), (true, false), (true, true)] {
        let mut system = WithDissipation {
            oscillator,
            quadrature,
            second_order,
        };
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, [0.01, 0.012, 0.0, 0.5, 0.0]);
        let initial = oscillator.energy(&y);
        rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
        let balance = (oscillator.energy(&y) + y[4] - initial).abs() / initial;
        assert!(
            balance < ENERGY_BALANCE_FACTOR * tolerance,
            "energy balance off by {balance:e}"
        );
        runs.push((y, rodas.stats()));
    }
    let (plain, plain_stats) = runs[0];
    let size = plain.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (y, _) in &runs[1..] {
        let worst = y
            .iter()
            .zip(&plain)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst < STRUCTURE_AGREEMENT * size, "{y:?} vs {plain:?}");
    }
    // The same steps, with one right-hand side less per Jacobian for the
    // skipped zero column.
    let declared_stats = runs[1].1;
    assert_eq!(plain_stats.accepted_steps, declared_stats.accepted_steps);
    assert_eq!(plain_stats.rejected_steps, declared_stats.rejected_steps);
    assert_eq!(
        plain_stats.rhs_evaluations - declared_stats.rhs_evaluations,
        declared_stats.finite_difference_jacobians
    );
}

// ---------------------------------------------------------------- penalty contact

/// Energy drift relative to the drop energy over 6 bounces in 5 s: measured
/// 1.1 to 3.6 times the tolerance from 1e-4 to 1e-10 (the error of each
/// impact adds up); 10 times bounds it.
const BOUNCE_ENERGY_FACTOR: f64 = 10.0;
/// Step budget for 5 s of bouncing at 2000 rad/s contact: measured 218 to
/// 1741 accepted steps from 1e-4 to 1e-10; a stalling integrator at each
/// contact onset would take orders of magnitude more.
const BOUNCE_MAX_STEPS: u64 = 5000;
/// Rejections per touchdown (approaching the kink, where the free-fall
/// error is nil and the step grows until it crosses into contact, then
/// resolving the contact, then the lift-off kink): measured 18 (1e-4) to
/// 29 (1e-10).
const BOUNCE_MAX_REJECTIONS_PER_TOUCHDOWN: u64 = 40;

#[test]
fn bouncing_mass_conserves_energy_through_contacts_without_stalling() {
    for tolerance in [1e-4, 1e-6, 1e-8, 1e-10] {
        let bouncer = Bouncer::FOOT;
        let y0 = [1.0, 0.0];
        let initial = bouncer.energy(&y0);
        // The largest energy error and the touchdowns over accepted steps.
        let (mut worst, mut touchdowns) = (0.0f64, 0u32);
        let mut system = Observed {
            system: Bouncer::FOOT,
            hook: |step: &AcceptedStep<'_>| {
                worst = worst.max((bouncer.energy(step.y) - initial).abs());
                if step.y_start[0] >= 0.0 && step.y[0] < 0.0 {
                    touchdowns += 1;
                }
            },
        };
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, y0);
        rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
        let stats = rodas.stats();
        let drift = worst / initial;
        assert!(
            drift < BOUNCE_ENERGY_FACTOR * tolerance,
            "tolerance {tolerance:e}: energy drift {drift:e}"
        );
        assert!(stats.accepted_steps < BOUNCE_MAX_STEPS, "{stats:?}");
        assert!(
            stats.rejected_steps < BOUNCE_MAX_REJECTIONS_PER_TOUCHDOWN * u64::from(touchdowns),
            "{stats:?}"
        );
        // From 1 m a fall takes √(2/g) = 0.45 s and a bounce 0.90 s (the
        // contact lasts π/2000 s): touchdowns near 0.45, 1.35, …, 4.97 s.
        assert_eq!(touchdowns, 6, "tolerance {tolerance:e}");
    }
}

// ---------------------------------------------------------------- LuGre stick-slip

/// Step budget for 5 s of stick-slip (26 cycles of stick, breakaway, slide
/// and re-stick): measured 1100 to 8700 accepted steps from 1e-4 to 1e-8,
/// about 100 per cycle at 1e-6.
const STICK_SLIP_MAX_STEPS: u64 = 20_000;
/// Rejections as a fraction of accepted steps: measured 6 % (1e-8), 16 %
/// (1e-6) and 30 % (1e-4, where each breakaway and re-stick is crossed
/// with long steps).
const STICK_SLIP_MAX_REJECTED_FRACTION: f64 = 0.5;
/// Breakaway: the largest spring force is LuGre's static force, a little
/// below `μ_s F_n` = 70 N (measured 67.55 N: the bristles creep before the
/// foot breaks loose); within 5 % of 70 N.
const BREAKAWAY_RELATIVE_TOLERANCE: f64 = 0.05;
/// Final position against a run at 1e-12: measured 2.2e-6 m at 1e-6 and
/// 1e-8 m at 1e-8 after 26 cycles; 10 times the tolerance bounds it.
const STICK_SLIP_POSITION_FACTOR: f64 = 10.0;
/// A foot slides when faster than this \[m/s\] (the creep while sticking is
/// far slower; the slides reach 0.8 m/s).
const SLIDING_SPEED: f64 = 1e-2;

/// What a stick-slip run gives: the final state, the number of slides, the
/// largest spring force \[N\], and the integrator.
struct StickSlipRun {
    y: [f64; 3],
    slides: u32,
    largest_pull: f64,
    rodas: Rodas4,
}

fn stick_slip_run(tolerance: f64) -> StickSlipRun {
    let block = StickSlip::FOOT;
    // Slides begun and the largest spring force, over accepted steps.
    let (mut sliding, mut slides, mut largest_pull) = (false, 0u32, 0.0f64);
    let mut system = Observed {
        system: block,
        hook: |step: &AcceptedStep<'_>| {
            largest_pull = largest_pull.max(block.spring_force(step.t, step.y));
            let now = step.y[1].abs() > SLIDING_SPEED;
            if now && !sliding {
                slides += 1;
            }
            sliding = now;
        },
    };
    let mut rodas = integrator(&system, tolerance);
    let (mut t, mut y) = (0.0, [0.0; 3]);
    rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
    StickSlipRun {
        y,
        slides,
        largest_pull,
        rodas,
    }
}

#[test]
fn lugre_block_sticks_and_slips_without_stalling() {
    let reference = stick_slip_run(1e-12).y;
    let block = StickSlip::FOOT;
    for tolerance in [1e-4, 1e-6, 1e-8] {
        let run = stick_slip_run(tolerance);
        let stats = run.rodas.stats();
        // Loaded at k v_p = 100 N/s from rest, breaking away at 67.5 N every
        // 0.17 s or so after the first at 0.68 s.
        assert!(
            run.slides >= 20,
            "tolerance {tolerance:e}: {} slides",
            run.slides
        );
        let breakaway = block.mu_static * block.normal_force;
        assert!(
            (run.largest_pull - breakaway).abs() < BREAKAWAY_RELATIVE_TOLERANCE * breakaway,
            "largest pull {} N",
            run.largest_pull
        );
        assert!(stats.accepted_steps < STICK_SLIP_MAX_STEPS, "{stats:?}");
        assert!(
            (stats.rejected_steps as f64)
                < STICK_SLIP_MAX_REJECTED_FRACTION * stats.accepted_steps as f64,
            "{stats:?}"
        );
        if tolerance <= 1e-6 {
            let error = (run.y[0] - reference[0]).abs();
            assert!(
                error < STICK_SLIP_POSITION_FACTOR * tolerance,
                "tolerance {tolerance:e}: position off by {error:e}"
            );
        }
    }
}

// ---------------------------------------------------------------- a landing in miniature

/// Step budgets of the 5-s miniature landing in one advance at 1e-6 and
/// 1e-8, twice the measured 962 and 3437 accepted steps (most in the first
/// 2 s: touchdown, bounce, the legs' 185 rad/s vibration dying out).
const LANDER_MAX_STEPS: [(f64, u64); 2] = [(1e-6, 2000), (1e-8, 7000)];
/// Rejections as a fraction of accepted steps (touchdown, lift-off and
/// stick-slip kinks): measured 17 % at 1e-6 and 7 % at 1e-8.
const LANDER_MAX_REJECTED_FRACTION: f64 = 0.3;
/// At rest the normal forces carry the weight; the remaining vibration at
/// 5 s is far below this fraction of it.
const LANDER_REST_FORCE_FRACTION: f64 = 1e-6;
/// The landing's accuracy target (the spec's "positions within 1e-6 m of a
/// tolerance-1e-12 run" at the default tolerance): measured 5e-10 m at
/// 1e-6 and 3.7e-11 m at 1e-8.
const LANDER_POSITION_TOLERANCE: f64 = 1e-6;

fn land(tolerance: f64) -> ([f64; 14], Rodas4) {
    let mut lander = Lander::DEFAULT;
    let mut rodas = integrator(&lander, tolerance);
    let (mut t, mut y) = (0.0, lander.initial_state(0.05, 0.5));
    rodas.advance_to(&mut lander, &mut t, &mut y, 5.0).unwrap();
    (y, rodas)
}

#[test]
fn miniature_landing_touches_down_and_settles_without_stalling() {
    let lander = Lander::DEFAULT;
    let (reference, _) = land(1e-12);
    for (tolerance, budget) in LANDER_MAX_STEPS {
        let (y, rodas) = land(tolerance);
        let stats = rodas.stats();
        assert!(stats.accepted_steps < budget, "{stats:?}");
        assert!(
            (stats.rejected_steps as f64)
                < LANDER_MAX_REJECTED_FRACTION * stats.accepted_steps as f64,
            "{stats:?}"
        );
        let carried = lander.normal_force(0, &y) + lander.normal_force(1, &y);
        assert!(
            (carried - lander.weight()).abs() < LANDER_REST_FORCE_FRACTION * lander.weight(),
            "normal forces {carried} N for a weight of {} N",
            lander.weight()
        );
        let error = max_abs_difference(&y[..6], &reference[..6]);
        assert!(
            error < LANDER_POSITION_TOLERANCE,
            "tolerance {tolerance:e}: positions off by {error:e} m"
        );
    }
}

// ---------------------------------------------------------------- dense output

/// The continuous extension has order 3 (local error `O(h⁴)`); on the
/// smooth problem at 1e-8 its midpoint error is within a few tolerances of
/// the exact solution (measured 1.9 times, global error included); 10 bounds it.
const DENSE_OUTPUT_FACTOR: f64 = 10.0;

#[test]
fn dense_output_is_accurate_inside_steps_and_exact_at_their_ends() {
    let tolerance = 1e-8;
    // Each accepted step's dense output against the exact solution.
    let (mut worst_midpoint, mut worst_end, mut out) = (0.0f64, 0.0f64, [0.0; 2]);
    let mut system = Observed {
        system: Smooth,
        hook: |step: &AcceptedStep<'_>| {
            let middle = 0.5 * (step.t_start + step.t);
            step.interpolate(middle, &mut out);
            worst_midpoint = worst_midpoint.max(max_abs_difference(&out, &Smooth::exact(middle)));
            for (time, state) in [(step.t_start, step.y_start), (step.t, step.y)] {
                step.interpolate(time, &mut out);
                worst_end = worst_end.max(max_abs_difference(&out, state));
            }
        },
    };
    let mut rodas = integrator(&system, tolerance);
    let (mut t, mut y) = (0.0, [1.0, 1.0]);
    rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
    assert!(
        worst_midpoint < DENSE_OUTPUT_FACTOR * tolerance,
        "midpoint error {worst_midpoint:e}"
    );
    // (1 − s) y₀ + s (y₁ + (1 − s)(…)) at s = 0 and s = (t − t₀)/(t − t₀) = 1
    // is exactly y₀ and y₁.
    assert_eq!(worst_end, 0.0);
    // The last step is kept for interpolation after the advance.
    let last = rodas.last_step().expect("a step was taken");
    assert_eq!(last.t, 5.0);
    assert_eq!(last.y, &y[..]);
}

// ---------------------------------------------------------------- the advance API

#[test]
fn advances_land_exactly_on_their_end_times() {
    let mut system = Bouncer::FOOT;
    let mut rodas = integrator(&system, 1e-6);
    let (mut t, mut y) = (0.0, [1.0, 0.0]);
    for k in 1..=60 {
        // Decimal fractions, not binary ones: 0.1 k is not k·0.1 in floating point.
        let end = f64::from(k) / 10.0 * 0.7;
        rodas.advance_to(&mut system, &mut t, &mut y, end).unwrap();
        assert_eq!(t, end);
    }
    // Advancing to where it is does nothing.
    let before = rodas.stats();
    let now = t;
    rodas.advance_to(&mut system, &mut t, &mut y, now).unwrap();
    assert_eq!(rodas.stats(), before);
}

/// Two advances, to 2.5 s and then 5 s, against one to 5 s, on the bouncing
/// mass at 1e-8: the split adds one step boundary, after which the two runs
/// take different steps, so they differ by the global error, relative to the
/// speed (measured 8.9 tolerances: the bounce phase drifts over 3 more
/// bounces); 30 tolerances bound it.
const SPLIT_DIFFERENCE_FACTOR: f64 = 30.0;
/// The split costs a few steps more than the single advance (measured: 1),
/// not a restart from the first-step guess (which costs some 10 steps of
/// growth).
const SPLIT_EXTRA_STEPS: u64 = 5;

#[test]
fn the_step_size_memory_carries_over_between_advances() {
    let tolerance = 1e-8;
    let run = |ends: &[f64]| {
        let mut system = Bouncer::FOOT;
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        for &end in ends {
            rodas.advance_to(&mut system, &mut t, &mut y, end).unwrap();
        }
        (y, rodas.stats().accepted_steps)
    };
    let (whole, whole_steps) = run(&[5.0]);
    let (split, split_steps) = run(&[2.5, 5.0]);
    let difference = max_abs_difference(&whole, &split);
    assert!(
        difference < SPLIT_DIFFERENCE_FACTOR * tolerance * whole[1].abs(),
        "difference {difference:e}"
    );
    assert!(
        split_steps <= whole_steps + SPLIT_EXTRA_STEPS,
        "{split_steps} steps split, {whole_steps} whole"
    );
}

#[test]
fn a_restored_memory_continues_bit_for_bit() {
    let tolerance = 1e-6;
    let ends = [0.3, 0.7, 1.3];
    // Uninterrupted.
    let mut system = StickSlip::FOOT;
    let mut rodas = integrator(&system, tolerance);
    let (mut t, mut y) = (0.0, [0.0; 3]);
    let mut saved = None;
    for (k, &end) in ends.iter().enumerate() {
        rodas.advance_to(&mut system, &mut t, &mut y, end).unwrap();
        if k == 0 {
            saved = Some((t, y, serde_json::to_string(&rodas.memory()).unwrap()));
        }
    }
    // Saved after the first advance, restored into a fresh integrator.
    let (mut t2, mut y2, json) = saved.unwrap();
    let memory: StepMemory = serde_json::from_str(&json).unwrap();
    let mut restored = integrator(&system, tolerance);
    restored.restore(memory);
    for &end in &ends[1..] {
        restored
            .advance_to(&mut system, &mut t2, &mut y2, end)
            .unwrap();
    }
    assert_eq!(t2, t);
    assert_eq!(y2.map(f64::to_bits), y.map(f64::to_bits));
    assert_eq!(restored.stats(), rodas.stats());
    assert_eq!(restored.memory(), rodas.memory());
}

#[test]
fn a_corrupted_memory_is_ignored_not_a_hang() {
    let mut system = Smooth;
    for step in [f64::NAN, -1.0, 0.0, f64::INFINITY] {
        let mut rodas = integrator(&system, 1e-8);
        rodas.restore(StepMemory {
            next_step: Some(step),
            previous: Some(PreviousStep {
                size: step,
                error: f64::NAN,
            }),
            ..StepMemory::default()
        });
        let (mut t, mut y) = (0.0, [1.0, 1.0]);
        rodas.advance_to(&mut system, &mut t, &mut y, 2.0).unwrap();
        assert!(
            max_abs_difference(&y, &Smooth::exact(2.0)) < 1e-6,
            "step {step}"
        );
    }
}

/// `y' = 1` whose right-hand side is NaN beyond `y = 0.5` (a model leaving
/// its domain), or fails beyond `fail_at`.
struct Cliff {
    fail_at: f64,
}

#[derive(Debug, PartialEq)]
struct Broken;

impl StiffSystem for Cliff {
    type Error = Broken;
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Broken> {
        if t > self.fail_at {
            return Err(Broken);
        }
        dy[0] = if y[0] > 0.5 { f64::NAN } else { 1.0 };
        Ok(())
    }
}

/// The blow-up `y' = y²`, `y(0) = 1`: `y = 1/(1 − t)`.
struct BlowUp;

impl StiffSystem for BlowUp {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        dy[0] = y[0] * y[0];
        Ok(())
    }
}

/// The blow-up is approached with steps shrinking like `1 − t` until time
/// cannot resolve them: a few thousand steps, not a hang.
const BLOW_UP_MAX_STEPS: u64 = 20_000;

#[test]
fn errors_are_reported_with_their_time_and_the_state_left_at_the_last_accepted_step() {
    // End before start, or not finite.
    let mut system = Smooth;
    let mut rodas = integrator(&system, 1e-6);
    let (mut t, mut y) = (1.0, Smooth::exact(1.0));
    for end in [0.5, f64::NAN, f64::INFINITY] {
        let error = rodas
            .advance_to(&mut system, &mut t, &mut y, end)
            .unwrap_err();
        assert!(
            matches!(error, SolverError::InvalidEndTime { t: 1.0, .. }),
            "{error:?}"
        );
    }
    assert_eq!((t, y), (1.0, Smooth::exact(1.0)));

    // A non-finite state.
    let mut nan = [f64::NAN, 1.0];
    let error = rodas
        .advance_to(&mut system, &mut t, &mut nan, 2.0)
        .unwrap_err();
    assert_eq!(error, SolverError::NonFinite { t: 1.0 });

    // A right-hand side that turns NaN: the steps shrink onto y = 0.5 and
    // the integrator gives up there.
    let mut cliff = Cliff {
        fail_at: f64::INFINITY,
    };
    let mut rodas = integrator(&cliff, 1e-6);
    let (mut t, mut y) = (0.0, [0.0]);
    let error = rodas
        .advance_to(&mut cliff, &mut t, &mut y, 1.0)
        .unwrap_err();
    assert_eq!(error, SolverError::NonFinite { t });
    assert!(
        (t - 0.5).abs() < 1e-6 && y[0] <= 0.5,
        "stopped at t = {t}, y = {}",
        y[0]
    );

    // The system's own failure, with its time.
    let mut cliff = Cliff { fail_at: 0.25 };
    let mut rodas = integrator(&cliff, 1e-6);
    let (mut t, mut y) = (0.0, [0.0]);
    match rodas.advance_to(&mut cliff, &mut t, &mut y, 1.0) {
        Err(SolverError::System {
            t: at,
            source: Broken,
        }) => assert!(at > 0.25),
        other => panic!("{other:?}"),
    }
    assert!(t <= 0.25);

    // Step-size underflow at a singularity: an error, in bounded work.
    let mut rodas = integrator(&BlowUp, 1e-8);
    let (mut t, mut y) = (0.0, [1.0]);
    let error = rodas
        .advance_to(&mut BlowUp, &mut t, &mut y, 2.0)
        .unwrap_err();
    match error {
        SolverError::StepSizeTooSmall { t: at, h } => {
            assert_eq!(at, t);
            // (A linearly implicit step can jump the pole onto the branch
            // y = 1/(1 − t) < 0 beyond it, also a solution; it fails right there.)
            assert!(h < 1e-14 && (t - 1.0).abs() < 1e-6, "t = {t}, h = {h:e}");
        }
        other => panic!("{other:?}"),
    }
    assert!(
        rodas.stats().accepted_steps < BLOW_UP_MAX_STEPS,
        "{:?}",
        rodas.stats()
    );
}

#[test]
fn tolerances_are_validated() {
    for (relative, absolute, max_step) in [
        (0.0, 1e-6, 1.0),
        (1e-6, -1.0, 1.0),
        (1e-6, 1e-6, 0.0),
        (f64::NAN, 1e-6, 1.0),
    ] {
        let tolerances = Tolerances {
            relative,
            absolute,
            max_step,
        };
        let InvalidTolerances(rejected) = Rodas4::new(2, tolerances).unwrap_err();
        // (Compared as text: NaN is not equal to itself.)
        assert_eq!(format!("{rejected:?}"), format!("{tolerances:?}"));
    }
}

/// The bouncing mass with its tolerances scaled per component by `factor`
/// (both absolute and relative).
struct Scaled {
    bouncer: Bouncer,
    factor: f64,
}

impl StiffSystem for Scaled {
    type Error = Infallible;
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Infallible> {
        self.bouncer.rhs(t, y, dy)
    }
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(self.factor);
    }
    fn relative_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(self.factor);
    }
}

#[test]
fn tolerance_factors_scale_the_error_weights_per_component() {
    let run = |tolerance: f64, factor: f64| {
        let mut system = Scaled {
            bouncer: Bouncer::FOOT,
            factor,
        };
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
        (y, rodas.stats())
    };
    // 1e-8 · 100 rounds to exactly 1e-6: the same error weights, so the
    // same run to the last bit.
    assert_eq!(1e-8 * 100.0, 1e-6);
    let (plain, plain_stats) = run(1e-6, 1.0);
    let (scaled, scaled_stats) = run(1e-8, 100.0);
    let (tight, tight_stats) = run(1e-8, 1.0);
    assert_eq!(plain_stats, scaled_stats);
    assert_eq!(plain.map(f64::to_bits), scaled.map(f64::to_bits));
    // Unscaled, the tighter tolerance takes more steps.
    assert!(tight_stats.accepted_steps > plain_stats.accepted_steps);
    assert_ne!(plain, tight);
}

/// The analytic and the finite-difference Jacobian give the same solution
/// to within the tolerance (the difference is the `√ε`-size error of the
/// differences, propagated through the error control; measured 4.1e-11 at
/// 1e-8, relative to the initial size 1): one tolerance bounds it.
const JACOBIAN_DIFFERENCE_FACTOR: f64 = 1.0;

#[test]
fn analytic_and_finite_difference_jacobians_agree() {
    let tolerance = 1e-8;
    let mut results = Vec::new();
    for analytic in [true, false] {
        let mut system = StiffLinear::new(20, analytic);
        let mut rodas = integrator(&system, tolerance);
        let (mut t, mut y) = (0.0, vec![1.0; 20]);
        rodas.advance_to(&mut system, &mut t, &mut y, 1.0).unwrap();
        let stats = rodas.stats();
        assert_eq!(
            stats.finite_difference_jacobians == 0,
            analytic,
            "{stats:?}"
        );
        // Per step: f at the start and 5 stages; 20 more for a difference
        // Jacobian (∂f/∂t is provided, zero). A rejection redoes the 5 stages.
        let per_step = if analytic { 6 } else { 26 };
        assert_eq!(
            stats.rhs_evaluations,
            per_step * stats.accepted_steps + 5 * stats.rejected_steps,
            "{stats:?}"
        );
        results.push(y);
    }
    let difference = max_abs_difference(&results[0], &results[1]);
    assert!(
        difference < JACOBIAN_DIFFERENCE_FACTOR * tolerance,
        "{difference:e}"
    );
}

/// First touchdown of the dropped mass, located on the dense output, against
/// `√(2/g)` \[s\]: free fall is quadratic, which RODAS4 and its cubic
/// continuous extension reproduce exactly, so only rounding remains
/// (measured 1.1e-15 s).
const TOUCHDOWN_TIME_TOLERANCE: f64 = 1e-12;
/// First lift-off at tolerance 1e-6, against the closed form of the
/// harmonic contact phase \[s\]: the position error of the solution and its
/// interpolant (at most about the tolerance, 1e-6 m) over the lift-off speed
/// 4.4 m/s would be 2e-7 s; measured 3.2e-10 s (the contact is resolved
/// with short steps); 1e-8 s bounds it.
const LIFT_OFF_TIME_TOLERANCE: f64 = 1e-8;

#[test]
fn touchdowns_and_lift_offs_are_located_between_steps() {
    let bouncer = Bouncer::FOOT;
    // The crossings of y = 0 (touchdowns and lift-offs).
    let (mut times, mut scratch) = (Vec::with_capacity(16), [0.0; 2]);
    let mut system = Observed {
        system: Bouncer::FOOT,
        hook: |step: &AcceptedStep<'_>| {
            if let Some(time) = step.first_crossing(|_, y| y[0], &mut scratch) {
                assert!(time > step.t_start && time <= step.t);
                times.push(time);
            }
        },
    };
    let mut rodas = integrator(&system, 1e-6);
    let (mut t, mut y) = (0.0, [1.0, 0.0]);
    rodas.advance_to(&mut system, &mut t, &mut y, 5.0).unwrap();
    // Six contacts, each entered and left once before 5 s.
    assert_eq!(times.len(), 12, "{times:?}");
    let g = super::problems::G;
    let touchdown = (2.0 / g).sqrt();
    let error = times[0] - touchdown;
    assert!(
        error.abs() < TOUCHDOWN_TIME_TOLERANCE,
        "touchdown off by {error:e} s"
    );
    // In contact y'' = −g − ω² y from y = 0, y' = −v₀: y = y_e + A sin(ωτ + φ)
    // with y_e = −g/ω², back at 0 after τ = (π + 2 atan(g/(ω v₀)))/ω.
    let omega = bouncer.stiffness_per_mass.sqrt();
    let impact_speed = g * touchdown;
    let contact = (std::f64::consts::PI + 2.0 * (g / (omega * impact_speed)).atan()) / omega;
    let error = times[1] - (touchdown + contact);
    assert!(
        error.abs() < LIFT_OFF_TIME_TOLERANCE,
        "lift-off off by {error:e} s"
    );
}

/// Rounding of `t_start + k h/4` against `h/4` \[s\].
const SPACING_ROUNDING: f64 = 1e-15;

#[test]
fn samples_between_points_keep_a_quarter_step_apart() {
    let mut checked = 0;
    let mut system = Observed {
        system: Bouncer::FOOT,
        hook: |step: &AcceptedStep<'_>| {
            let (start, end, quarter) = (step.t_start, step.t, step.sample_spacing());
            // From the step's start: its three quarter points.
            let all: Vec<f64> = step.samples_between(start, end).collect();
            let quarters: Vec<f64> = step.sample_times().take(3).collect();
            assert_eq!(all, quarters);
            // From points inside it: what keeps every gap to a quarter step.
            for fraction in [0.1, 0.3, 0.5, 0.74, 0.76, 0.9] {
                let since = start + fraction * (end - start);
                let samples: Vec<f64> = step.samples_between(since, end).collect();
                let points: Vec<f64> = std::iter::once(since)
                    .chain(samples.iter().copied())
                    .chain(std::iter::once(end))
                    .collect();
                for pair in points.windows(2) {
                    assert!(pair[0] < pair[1], "{points:?}");
                    assert!(
                        pair[1] - pair[0] <= quarter + SPACING_ROUNDING,
                        "{points:?}"
                    );
                }
                // And no more: a sample fewer would leave a wider gap.
                if fraction >= 0.75 {
                    assert!(samples.is_empty(), "{fraction}: {samples:?}");
                }
            }
            checked += 1;
        },
    };
    let mut rodas = integrator(&system, 1e-6);
    let (mut t, mut y) = (0.0, [1.0, 0.0]);
    rodas.advance_to(&mut system, &mut t, &mut y, 1.0).unwrap();
    assert!(checked > 10, "{checked} steps");
}
