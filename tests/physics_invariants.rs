//! The invariants of docs/MODEL.md §5, measured from simulations.

mod common;

use flexgear::model::outputs::Outputs;
use flexgear::model::Params;
use flexgear::simulation::Simulation;

/// Tolerances tight enough that the integrator error is far below the
/// drift bounds below.
fn tight(mut p: Params) -> Params {
    p.solver.relative_tolerance = 1e-11;
    p.solver.absolute_tolerance = 1e-13;
    p
}

/// Samples the outputs every `interval` up to `stop`.
fn run(p: Params, stop: f64, interval: f64) -> Vec<Outputs> {
    let mut sim = Simulation::new(p, 0.0).expect("valid parameters");
    let n = (stop / interval).round() as usize;
    let mut out = vec![sim.outputs().unwrap()];
    for k in 1..=n {
        sim.advance_to(k as f64 * interval)
            .expect("integration succeeds");
        out.push(sim.outputs().unwrap());
    }
    out
}

/// Conservative free motion: no control, gravity or damping; the fuselage
/// spinning and both legs deflected asymmetrically so that every coupling
/// term of the full model is active.
fn conservative(nonlinear: bool) -> Params {
    let mut p = common::uncontrolled();
    p.gravity = 0.0;
    p.leg.damping_ratio = 0.0;
    p.nonlinear = nonlinear;
    p.init.roll_rate = 2.0;
    p.init.leg_r = [8e-3, -1e-3];
    p.init.leg_l = [3e-3, 1e-3];
    tight(p)
}

/// Relative energy drift allowed over 2 s: the integrator's local error at
/// rtol 1e-11 summed over ~1000 steps stays below 1e-8 of the energy.
const ENERGY_DRIFT: f64 = 1e-8;

/// Runs the conservative case and checks the energy; returns the run.
fn assert_energy_conserved(nonlinear: bool) -> Vec<Outputs> {
    let out = run(conservative(nonlinear), 2.0, 0.01);
    let e0 = out[0].total_energy;
    let worst = out
        .iter()
        .map(|o| ((o.total_energy - e0) / e0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < ENERGY_DRIFT,
        "relative energy drift {worst:e} (nonlinear = {nonlinear})"
    );
    out
}

#[test]
fn energy_is_conserved_without_control_gravity_or_damping_full_model() {
    let out = assert_energy_conserved(true);
    // The motion is not trivial: energy moves between legs and fuselage.
    let e0 = out[0].total_energy;
    let t_min = out
        .iter()
        .map(|o| o.kinetic_energy)
        .fold(f64::MAX, f64::min);
    let t_max = out.iter().map(|o| o.kinetic_energy).fold(0.0, f64::max);
    assert!(
        t_max - t_min > 0.01 * e0,
        "kinetic energy range {t_min}..{t_max}"
    );
}

#[test]
fn energy_is_conserved_without_control_gravity_or_damping_linear_model() {
    assert_energy_conserved(false);
}

/// Relative drift of `H` allowed over 2 s (same reasoning as the energy).
const MOMENTUM_DRIFT: f64 = 1e-8;

#[test]
fn angular_momentum_is_conserved_without_control_or_gravity_with_damping() {
    let mut p = conservative(true);
    p.leg.damping_ratio = 0.05;
    let out = run(p, 2.0, 0.01);
    let h0 = out[0].angular_momentum;
    let worst = out
        .iter()
        .map(|o| ((o.angular_momentum - h0) / h0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < MOMENTUM_DRIFT,
        "relative angular momentum drift {worst:e}"
    );
    // Damping is really acting: the energy falls by more than 1 %.
    let e_end = out.last().unwrap().total_energy;
    assert!(
        e_end < 0.99 * out[0].total_energy,
        "energy {} -> {e_end}",
        out[0].total_energy
    );
}

/// Relative error of the energy balance `E(t) - E(0) = ∫ (P_in - P_diss) dt`
/// (trapezoid rule on a 0.2 ms grid: its error is below 1e-5 of the
/// energy exchanged).
const POWER_BALANCE: f64 = 1e-4;

#[test]
fn energy_balance_holds_with_control_gravity_and_damping() {
    let mut p = tight(Params::default());
    p.reference.frequency = 1.0;
    let dt = 2e-4;
    let out = run(p, 1.0, dt);
    let mut work = 0.0;
    let mut exchanged = 0.0;
    for w in out.windows(2) {
        let power = |o: &Outputs| o.input_power - o.dissipated_power;
        work += 0.5 * dt * (power(&w[0]) + power(&w[1]));
        exchanged += 0.5 * dt * (w[0].input_power.abs() + w[1].input_power.abs());
    }
    let change = out.last().unwrap().total_energy - out[0].total_energy;
    assert!(
        (change - work).abs() < POWER_BALANCE * exchanged,
        "ΔE {change} vs work {work} (exchanged {exchanged})"
    );
}
