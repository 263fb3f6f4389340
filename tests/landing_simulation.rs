//! The landing model integrated (`LandingSimulation`, RODAS4): the
//! invariants and scenarios of LANDING.md §8.

mod landing_support;

use flexgear::landing::params::{Engage, LandingReference};
use flexgear::landing::{LandingOutputs, LandingParams, LandingSimulation, LandingSnapshot};
use flexgear::model::controller::{control, Desired};
use flexgear::model::Signal;
use landing_support::conservative;
use std::f64::consts::TAU;

/// Tight solver settings for the conservation checks (the plant relaxes
/// the rates' tolerances by ω₁ · 1 s ≈ 120 on top of these).
fn tight(mut p: LandingParams) -> LandingParams {
    p.solver.relative_tolerance = 1e-10;
    p.solver.absolute_tolerance = 1e-12;
    p
}

/// Runs `sim` to `stop`, handing the outputs every `interval` to `each`.
fn run(
    sim: &mut LandingSimulation,
    stop: f64,
    interval: f64,
    mut each: impl FnMut(&LandingOutputs),
) {
    let start = sim.time();
    each(&sim.outputs().unwrap());
    let n = ((stop - start) / interval).round() as usize;
    for k in 1..=n {
        sim.advance_to(start + k as f64 * interval)
            .expect("integration succeeds");
        each(&sim.outputs().unwrap());
    }
}

/// Energy drift allowed through the bounces, relative to the impact's
/// kinetic energy (~2.6 J): the rates' relaxed relative tolerance (1e-8)
/// summed over the steps, with a margin (measured: 3e-9).
const BOUNCE_ENERGY_DRIFT: f64 = 1e-7;

#[test]
fn energy_is_conserved_through_repeated_bounces_without_dissipation() {
    let mut sim = LandingSimulation::new(tight(conservative()), 0.0).unwrap();
    let (mut first, mut worst, mut touchdowns, mut was_down) = (None, 0.0f64, 0, false);
    let impact = 0.5 * sim.plant().total_mass * 0.5f64.powi(2);
    run(&mut sim, 0.5, 1e-3, |o| {
        let e0 = *first.get_or_insert(o.energy_total);
        worst = worst.max((o.energy_total - e0).abs() / impact);
        let down = o.feet.iter().any(|f| f.in_contact);
        touchdowns += usize::from(down && !was_down);
        was_down = down;
    });
    println!(
        "bounces: {touchdowns} touchdowns in 0.5 s, energy drift {worst:.2e} of the impact energy"
    );
    assert!(touchdowns >= 2, "{touchdowns} touchdowns");
    assert!(worst < BOUNCE_ENERGY_DRIFT, "{worst:e}");
}

/// Momentum drift allowed in free flight, relative to the momenta's scale
/// (plus 1): Rosenbrock methods keep linear invariants exactly only with
/// the exact Jacobian; with the finite-difference one the momenta drift
/// below the rates' relaxed tolerance (1e-8; measured: 3e-12).
const MOMENTUM_DRIFT: f64 = 1e-9;

#[test]
fn momentum_and_angular_momentum_are_conserved_in_free_flight() {
    let mut p = tight(conservative());
    p.gravity = 0.0;
    p.init.clearance = 10.0;
    p.init.lateral_velocity = 0.7;
    p.init.roll_rate = 1.5;
    // The loop on, engaged at the start, tracking a 2 Hz roll: internal
    // torques between fuselage and legs that must not change the momenta.
    p.activation.enabled = true;
    p.activation.engage = Engage::AtStart;
    p.reference.source = LandingReference::Sinusoid;
    p.reference.amplitude = 0.2;
    p.reference.frequency = 2.0;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut first: Option<[f64; 3]> = None;
    let (mut worst, mut largest_torque) = (0.0f64, 0.0f64);
    run(&mut sim, 0.5, 1e-2, |o| {
        let now = [o.momentum_x, o.momentum_y, o.angular_momentum];
        let start = *first.get_or_insert(now);
        for (a, b) in now.iter().zip(start) {
            worst = worst.max((a - b).abs() / (1.0 + b.abs()));
        }
        largest_torque = largest_torque.max(o.control_torque.abs());
        assert!(o.feet.iter().all(|f| !f.in_contact));
    });
    println!(
        "free flight: momentum drift {worst:.2e}, control torque up to {largest_torque:.1} N·m"
    );
    assert!(largest_torque > 1.0, "the loop did nothing");
    assert!(worst < MOMENTUM_DRIFT, "{worst:e}");
}

/// `E(t) - E(0) - (energy.input - energy.dissipated)` allowed, relative to
/// the energy dissipated in the landing: the default solver tolerance
/// (rtol 1e-6; measured 2e-10).
const BALANCE_TOL: f64 = 1e-6;

/// Samples of the default landing, 1 ms apart for `stop` seconds.
fn default_landing(stop: f64) -> Vec<LandingOutputs> {
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    let mut out = Vec::new();
    run(&mut sim, stop, 1e-3, |o| out.push(*o));
    out
}

#[test]
fn energy_balance_holds_with_dissipation() {
    let out = default_landing(1.0);
    let e0 = out[0].energy_total;
    let dissipated = out.last().unwrap().energy_dissipated;
    let worst = out
        .iter()
        .map(|o| (o.energy_total - e0 - (o.energy_input - o.energy_dissipated)).abs())
        .fold(0.0, f64::max);
    println!("default landing: {dissipated:.3} J dissipated in 1 s, balance error {worst:.2e} J");
    assert!(dissipated > 1.0);
    assert!(worst < BALANCE_TOL * dissipated, "{worst:e} J");
}

/// The peak foot force of the prototype's default landing \[N\], and how
/// far ours may be from it: the two models share the equations but not
/// the integrator nor the sampling of the peak.
const PROTOTYPE_PEAK_FORCE: f64 = 430.0;
const PEAK_FORCE_BAND: f64 = 0.1;

#[test]
fn default_landing_keeps_clear_below_yield_near_prototype_force() {
    let out = default_landing(1.5);
    let lowest = out
        .iter()
        .map(|o| o.deck_clearance)
        .fold(f64::INFINITY, f64::min);
    let stress = out
        .iter()
        .flat_map(|o| o.legs.map(|l| l.stress_ratio))
        .fold(0.0, f64::max);
    let peak = out
        .iter()
        .flat_map(|o| o.feet.map(|f| f.normal_force))
        .fold(0.0, f64::max);
    let both = out
        .iter()
        .map(|o| o.feet.iter().map(|f| f.normal_force).sum::<f64>())
        .fold(0.0, f64::max);
    let weight = out
        .last()
        .unwrap()
        .feet
        .iter()
        .map(|f| f.normal_force)
        .sum::<f64>();
    println!(
        "default landing: lowest clearance {:.1} mm, stress ratio {stress:.3}, peak foot force {peak:.1} N, both feet {:.2} × the weight at rest ({weight:.1} N)",
        1e3 * lowest,
        both / weight
    );
    assert!(lowest > 0.0);
    assert!(stress < 0.5, "{stress}");
    assert!(
        (peak / PROTOTYPE_PEAK_FORCE - 1.0).abs() < PEAK_FORCE_BAND,
        "{peak} N"
    );
}

/// serde_json parses floats to within an ulp (without its
/// `float_roundtrip` feature); that ulp changes the step-size controller's
/// choices, so a state through JSON continues to within the solver's
/// tolerance (rtol 1e-6), not bit for bit: ten times that. The rates'
/// tolerance is relaxed by the leg's first frequency (`LandingPlant`'s
/// tolerance factors), so theirs is that much larger (measured 1.3e-5
/// relative on a joint rate, 1e-7 on the positions).
const JSON_ROUNDTRIP_TOL: f64 = 1e-5;

#[test]
fn snapshot_continues_bit_for_bit() {
    let mut p = LandingParams::default();
    p.init.roll = 0.05;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    sim.inputs_mut().deck_roll = Signal::line(0.01, 0.02, 0.0);
    sim.advance_to(0.1).unwrap();
    let json = serde_json::to_string(&sim.snapshot()).unwrap();
    let parsed: LandingSnapshot = serde_json::from_str(&json).unwrap();
    let mut through_json = LandingSimulation::from_snapshot(parsed).unwrap();
    let mut restored = LandingSimulation::from_snapshot(sim.snapshot()).unwrap();
    let mut cloned = sim.clone();
    for s in [&mut sim, &mut restored, &mut cloned, &mut through_json] {
        s.advance_to(0.2).unwrap();
    }
    assert_eq!(restored.snapshot(), sim.snapshot());
    assert_eq!(cloned.snapshot(), sim.snapshot());
    let plant = sim.plant();
    let rates = plant.layout.qd();
    for (i, (a, b)) in through_json.state().iter().zip(sim.state()).enumerate() {
        let factor = if rates.contains(&i) {
            plant.chain.first_frequency
        } else {
            1.0
        };
        assert!(
            (a - b).abs() <= factor * JSON_ROUNDTRIP_TOL * (1.0 + b.abs()),
            "state {i}: {a} vs {b}"
        );
    }
    assert!(sim.metrics().touched_down());
}

/// The touchdown time is located on the dense output of the step that
/// first ends with a foot in the deck: its error is the interpolant's
/// position error (about the tolerance, 1e-6 m, at worst) over the impact
/// speed (1.1 m/s), 1e-6 s at worst; measured 8e-12 s \[s\].
const TOUCHDOWN_TOL: f64 = 1e-7;

#[test]
fn loop_engages_at_touchdown_with_a_ramp_or_at_the_start() {
    let mut p = LandingParams::default();
    p.init.roll = 0.1;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut before = Vec::new();
    while !sim.metrics().touched_down() {
        let t = sim.time() + 1e-3;
        sim.advance_to(t).unwrap();
        before.push(sim.outputs().unwrap());
    }
    let touchdown = sim.metrics().touchdown_time;
    assert_eq!(sim.engaged_at(), Some(touchdown));
    // Free fall of the rigid, straight gear until the lower foot has
    // closed the clearance h at the sink rate v₀: t = (√(v₀² + 2 g h) - v₀)/g.
    let (v0, h, g) = (p.init.sink_rate, p.init.clearance, p.gravity);
    let exact = ((v0 * v0 + 2.0 * g * h).sqrt() - v0) / g;
    assert!(
        (touchdown - exact).abs() < TOUCHDOWN_TOL,
        "{touchdown} vs {exact}: {:e} s",
        touchdown - exact
    );
    assert!(before[..before.len() - 1]
        .iter()
        .all(|o| o.control_torque == 0.0 && o.control_error.abs() > 0.05));
    // Half-way up the ramp the command is half the law's value (the law
    // itself is the shared `model::controller::control`).
    sim.advance_to(touchdown + p.activation.ramp_time / 2.0)
        .unwrap();
    let o = sim.outputs().unwrap();
    let plant = sim.plant();
    let law = control(
        &p.controller,
        plant.controller.gear_inertia,
        &Desired::default(),
        o.fuselage.roll,
        o.fuselage.roll_rate,
    );
    assert!(law.torque.abs() > 1.0);
    assert!((o.control_torque - 0.5 * law.torque).abs() < 1e-9 * law.torque.abs());
    p.activation.engage = Engage::AtStart;
    let at_start = LandingSimulation::new(p, 0.3).unwrap();
    assert_eq!(at_start.engaged_at(), Some(0.3));
}

/// The passive gear (no loop) set down on a deck held at roll `φ`, with
/// static and Coulomb friction `μ`: how far the contact points' midpoint
/// moves along the deck from 0.5 s (the landing settled: under load the
/// legs flatten and the feet slide outward, which moves both feet) to
/// 1.5 s, and `landing.maxSpread`.
fn slide_on_held_deck(roll: f64, mu: (f64, f64)) -> (f64, f64, bool) {
    let mut p = LandingParams::default();
    p.activation.enabled = false;
    p.friction.static_coefficient = mu.0;
    p.friction.coulomb = mu.1;
    p.init.roll = roll;
    p.init.clearance = 1e-3;
    p.init.sink_rate = 0.0;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    sim.inputs_mut().deck_roll = Signal {
        value: roll,
        ..Signal::default()
    };
    sim.reinitialize();
    let midpoint =
        |o: &LandingOutputs| (o.feet[0].deck_coordinate + o.feet[1].deck_coordinate) / 2.0;
    sim.advance_to(0.5).unwrap();
    let settled = midpoint(&sim.outputs().unwrap());
    sim.advance_to(1.5).unwrap();
    let m = *sim.metrics();
    (
        (midpoint(&sim.outputs().unwrap()) - settled).abs(),
        m.max_spread,
        m.tipped_over,
    )
}

/// A sticking gear's contact points still creep while the landing's
/// rocking dies out (the passive 7.6 Hz rocking mode decays at 0.39 1/s,
/// `landing::gains`), by about 0.3 mm in this second; a sliding one moves
/// metres \[m\].
const STUCK: f64 = 1e-3;
/// A sliding gear moves at least this far in the second \[m\] (down a
/// slope of tan φ = 0.55 with μ_c = 0.25 it accelerates at about 2.5 m/s²).
const SLID: f64 = 0.5;

#[test]
fn passive_gear_stays_on_gentle_slope_and_slides_on_steep_one() {
    for (roll, mu, stays) in [
        (0.2, (0.7, 0.6), true),
        (0.3, (0.7, 0.6), true),
        (0.75, (0.7, 0.6), false),
        (0.5, (0.3, 0.25), false),
    ] {
        let (slide, spread, tipped) = slide_on_held_deck(roll, mu);
        println!(
            "deck roll {roll} (tan {:.2}), mu_s {}: slide from 0.5 to 1.5 s {:.3} mm, feet spread by up to {:.1} mm",
            f64::tan(roll),
            mu.0,
            1e3 * slide,
            1e3 * spread
        );
        assert!(!tipped);
        if stays {
            assert!(slide < STUCK, "slid {slide} m");
        } else {
            assert!(slide > SLID, "slid only {slide} m");
        }
    }
}

/// ±5° deck roll at 0.1 Hz about the landing spot, the gear standing on
/// it: the largest |θ| from 2 s to 8 s (after the start transient; the deck
/// peaks at 2.5 s and 7.5 s), over the amplitude; and the largest stress ratio.
fn rolling_deck(enabled: bool) -> (f64, f64) {
    let amplitude = 5f64.to_radians();
    let omega = TAU * 0.1;
    let mut p = LandingParams::default();
    p.activation.enabled = enabled;
    p.init.clearance = 1e-3;
    p.init.sink_rate = 0.0;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let (mut worst, mut stress) = (0.0f64, 0.0f64);
    let step = 1e-2;
    for k in 0..800 {
        let t = k as f64 * step;
        let (s, c) = (omega * t).sin_cos();
        let i = sim.inputs_mut();
        let a = amplitude;
        i.deck_roll = Signal::line(a * s, a * omega * c, t);
        i.deck_roll_rate = Signal::line(a * omega * c, -a * omega.powi(2) * s, t);
        i.deck_roll_acceleration = Signal::line(-a * omega.powi(2) * s, -a * omega.powi(3) * c, t);
        sim.advance_to(t + step).unwrap();
        let o = sim.outputs().unwrap();
        if t >= 2.0 {
            worst = worst.max(o.fuselage.roll.abs());
        }
        stress = stress.max(o.legs.iter().map(|l| l.stress_ratio).fold(0.0, f64::max));
    }
    (worst / amplitude, stress)
}

/// LANDING.md §4: the active gear levels to within 20 % of the deck roll.
const LEVELLED: f64 = 0.2;
/// The passive gear follows the deck: its roll reaches at least this
/// fraction of the deck's (the legs' compliance lets it lag a little).
const FOLLOWS: f64 = 0.8;

#[test]
fn active_gear_levels_on_rolling_deck_where_passive_follows() {
    let (active, active_stress) = rolling_deck(true);
    let (passive, passive_stress) = rolling_deck(false);
    println!(
        "rolling deck ±5° at 0.1 Hz: roll {:.1} % of the deck's with the loop (stress ratio {active_stress:.3}), {:.1} % passive (stress {passive_stress:.3})",
        100.0 * active,
        100.0 * passive
    );
    assert!(active < LEVELLED, "{active}");
    assert!(passive > FOLLOWS, "{passive}");
    assert!(active_stress < 1.0);
}

// ------------------------------------------------------------ interpolating advances

/// The communication step of an importer \[s\].
const COMMUNICATION_STEP: f64 = 1e-3;
/// Positions at every communication point against a run at tolerance
/// 1e-12 \[m\]: the accuracy target for the default landing
/// (measured: 3.1e-7 m; the dense output is of order 3, within the
/// tolerance of 1e-6).
const INTERPOLATED_POSITION_TOL: f64 = 1e-6;
/// Steps an interpolating 1-ms run may take beyond one advance over the
/// whole landing: the restarts after the metrics engage or after a step
/// is shortened by the end of the run (measured: 716 against 719).
const EXTRA_STEP_FRACTION: f64 = 0.05;

/// `sim` advanced in communication steps to `stop`, interpolating.
fn interpolate_to(
    sim: &mut LandingSimulation,
    stop: f64,
    mut each: impl FnMut(&LandingSimulation),
) {
    let start = sim.time();
    let n = ((stop - start) / COMMUNICATION_STEP).round() as usize;
    for k in 1..=n {
        sim.advance_interpolating(start + k as f64 * COMMUNICATION_STEP)
            .expect("integration succeeds");
        each(sim);
    }
}

#[test]
fn interpolating_advances_take_the_natural_steps_and_stay_accurate() {
    let p = LandingParams::default();
    let mut whole = LandingSimulation::new(p, 0.0).unwrap();
    whole.advance_to(5.0).unwrap();
    let natural = whole.integrator().stats().accepted_steps as f64;
    let mut reference = LandingSimulation::new(
        LandingParams {
            solver: flexgear::model::params::SolverParams {
                relative_tolerance: 1e-12,
                absolute_tolerance: 1e-12,
                ..p.solver
            },
            ..p
        },
        0.0,
    )
    .unwrap();
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    interpolate_to(&mut sim, 5.0, |sim| {
        reference.advance_to(sim.time()).unwrap();
        let (a, b) = (sim.state(), reference.state());
        worst = worst.max((a[0] - b[0]).abs()).max((a[1] - b[1]).abs());
    });
    assert!(
        worst < INTERPOLATED_POSITION_TOL,
        "positions off by {worst:e} m"
    );
    let steps = sim.integrator().stats().accepted_steps as f64;
    assert!(
        steps <= natural * (1.0 + EXTRA_STEP_FRACTION),
        "{steps} steps against {natural} in one advance"
    );
    assert_eq!(sim.time(), 5.0);
}

/// What 100 N of thrust must have lifted the fuselage in 10 ms on the deck
/// \[m\] (measured 0.24 mm): a hundred times the agreement above, so an
/// integrator that kept its step ahead (computed without the thrust)
/// fails.
const THRUST_LIFT_MIN: f64 = 1e-4;

#[test]
fn an_input_change_restarts_the_integrator_at_the_reported_time() {
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    interpolate_to(&mut sim, 0.3, |_| ());
    let (unchanged, mut exact) = (sim.clone(), sim.clone());
    let thrust = Signal::line(100.0, 0.0, 0.3);
    for s in [&mut sim, &mut exact] {
        s.inputs_mut().thrust = thrust;
    }
    let mut unchanged = unchanged;
    sim.advance_interpolating(0.31).unwrap();
    exact.advance_to(0.31).unwrap();
    unchanged.advance_interpolating(0.31).unwrap();
    let lift = |s: &LandingSimulation| s.state()[1];
    // The thrust acts from 0.3 s on (the step ahead computed without it is
    // dropped): as in a run that lands exactly, to the tolerance.
    assert!((lift(&sim) - lift(&exact)).abs() < INTERPOLATED_POSITION_TOL);
    // (It lifts the fuselage 0.24 mm in the 10 ms, unloading the feet.)
    assert!(lift(&sim) - lift(&unchanged) > THRUST_LIFT_MIN);
}

#[test]
fn a_state_saved_ahead_of_the_integrator_continues_bit_for_bit() {
    let mut sim = LandingSimulation::new(LandingParams::default(), 0.0).unwrap();
    interpolate_to(&mut sim, 0.3, |_| ());
    let snapshot = sim.snapshot();
    assert!(
        snapshot.ahead.is_some(),
        "the integrator runs ahead at rest"
    );
    let mut restored = LandingSimulation::from_snapshot(snapshot).unwrap();
    assert_eq!(restored.state(), sim.state());
    interpolate_to(&mut sim, 0.6, |_| ());
    interpolate_to(&mut restored, 0.6, |_| ());
    assert_eq!(restored.snapshot(), sim.snapshot());
}

#[test]
fn the_metrics_never_hold_a_sample_from_ahead_of_the_reported_time() {
    let mut p = LandingParams::default();
    p.activation.engage = Engage::AtTouchdown;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut touched = false;
    interpolate_to(&mut sim, 0.3, |sim| {
        let m = sim.metrics();
        if m.touched_down() {
            assert!(
                m.touchdown_time <= sim.time(),
                "touchdown {} at {}",
                m.touchdown_time,
                sim.time()
            );
            touched = true;
        }
        if let Some(engaged) = sim.engaged_at() {
            assert!(engaged <= sim.time());
        }
    });
    assert!(touched);
}

/// The outputs after an interpolating advance come from the evaluation of
/// the discrete update at the reported point: they equal, bit for bit,
/// those of a fresh evaluation there (forced by touching the inputs), also
/// at the report where the loop engages at touchdown (without a ramp, so the
/// torque jumps there).
#[test]
fn outputs_read_from_the_reports_evaluation_equal_a_fresh_evaluation() {
    let mut p = LandingParams::default();
    p.init.roll = 0.05;
    p.activation.ramp_time = 0.0;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut compared = 0;
    interpolate_to(&mut sim, 0.3, |sim| {
        let mut fresh = sim.clone();
        let _ = fresh.inputs_mut();
        let (mut shared, mut fresh) = (sim.clone(), fresh);
        assert_eq!(
            shared.outputs().unwrap(),
            fresh.outputs().unwrap(),
            "t = {}",
            sim.time()
        );
        compared += 1;
    });
    assert!(sim.engaged_at().is_some(), "the loop engaged in the run");
    assert_eq!(compared, 300);
    // An input set after the advance is seen by the next read.
    let before = sim.outputs().unwrap();
    sim.inputs_mut().deck_roll = Signal::line(0.1, 0.0, sim.time());
    assert_ne!(
        sim.outputs().unwrap().roll_relative_to_deck,
        before.roll_relative_to_deck
    );
}

/// How far a held peak may be from the true one (a run at tolerance
/// 1e-12), in local error bounds of the states through the output's
/// sensitivity: the state's global error at the peak's time, a few local
/// errors, plus what sampling misses of the peak. Measured: at most 0.76
/// (the stress ratio on the 1-ms grid) and 0.11 (the normal force).
const PEAK_ERROR_BOUNDS: f64 = 2.0;
/// The local error bound of a state of the default landing at the default
/// tolerance (1e-6 + 1e-6 · 0.5).
const STATE_ERROR: f64 = 1.5e-6;

/// The held peaks of the default landing advanced to 5 s in steps of
/// `interval` (interpolating; `None`: one advance).
fn held_peaks(interval: Option<f64>, tolerance: f64) -> (f64, f64) {
    let mut p = LandingParams::default();
    p.solver.relative_tolerance = tolerance;
    p.solver.absolute_tolerance = tolerance;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    match interval {
        Some(h) => {
            let n = (5.0 / h).round() as usize;
            for k in 1..=n {
                sim.advance_interpolating(k as f64 * h).unwrap();
            }
        }
        None => sim.advance_to(5.0).unwrap(),
    }
    let m = sim.metrics();
    (m.max_stress_ratio, m.max_normal_force)
}

#[test]
fn the_held_peaks_do_not_depend_on_the_communication_grid() {
    let plant = LandingSimulation::new(LandingParams::default(), 0.0)
        .unwrap()
        .plant()
        .clone();
    // Sensitivities: the stress ratio per radian of the stiffest joint,
    // and the normal force per metre of penetration (k_c).
    let stiffest = plant.chain.stiffness.iter().copied().fold(0.0, f64::max);
    let stress_ratio_per_rad =
        stiffest / (plant.section.section_modulus * plant.section.allowable_stress);
    let force_per_metre = plant.params.contact.stiffness;
    let bound = |sensitivity: f64| PEAK_ERROR_BOUNDS * STATE_ERROR * sensitivity;
    let (true_ratio, true_force) = held_peaks(Some(1e-3), 1e-12);
    for interval in [Some(1e-3), Some(1e-2), Some(0.5), None] {
        let (ratio, force) = held_peaks(interval, 1e-6);
        assert!(
            (ratio - true_ratio).abs() < bound(stress_ratio_per_rad),
            "{interval:?}: stress ratio {ratio} against {true_ratio}"
        );
        assert!(
            (force - true_force).abs() < bound(force_per_metre),
            "{interval:?}: normal force {force} N against {true_force} N"
        );
    }
}

/// At every reported point the held peaks are at least the outputs they
/// hold there (the metrics sample each reported point with the outputs'
/// own formulas), so a plot of `landing.maxNormalForce` never dips below
/// `footR.normalForce`.
#[test]
fn held_peaks_are_never_below_the_outputs_they_hold() {
    let mut p = LandingParams::default();
    p.init.roll = 0.05;
    let mut sim = LandingSimulation::new(p, 0.0).unwrap();
    let mut touched = 0;
    interpolate_to(&mut sim, 0.5, |sim| {
        let metrics = *sim.metrics();
        let outputs = sim.clone().outputs().unwrap();
        for (foot, leg) in outputs.feet.iter().zip(&outputs.legs) {
            assert!(
                foot.normal_force <= metrics.max_normal_force,
                "t = {}",
                sim.time()
            );
            assert!(
                leg.stress_ratio <= metrics.max_stress_ratio,
                "t = {}",
                sim.time()
            );
            touched += usize::from(foot.in_contact);
        }
        if metrics.touched_down() {
            assert!(outputs.control_error.abs() <= metrics.max_roll_error);
        }
    });
    assert!(touched > 0, "the feet reached the deck");
}
