//! The default levelling gains (`landing::gains`): eigenvalues of the
//! linearized closed loop at rest on a level deck and in flight.

mod landing_support;

use flexgear::landing::{LandingParams, LandingPlant};
use flexgear::model::params::ControllerParams;
use landing_support::{jacobian, rest_on_deck};
use nalgebra::Complex;

/// Eigenvalues of the linearization of `params`' closed loop (engaged and
/// ramped in) at the state `at` gives for the plant.
fn eigenvalues(params: &LandingParams, at: fn(&mut LandingPlant) -> Vec<f64>) -> Vec<Complex<f64>> {
    let mut plant = LandingPlant::new(params).unwrap();
    plant.engaged_at = Some(-1.0);
    let y = at(&mut plant);
    jacobian(&mut plant, 0.0, &y)
        .complex_eigenvalues()
        .iter()
        .copied()
        .collect()
}

/// At rest on a level still deck.
fn on_deck(params: &LandingParams) -> Vec<Complex<f64>> {
    eigenvalues(params, rest_on_deck)
}

/// In flight: `g = 0` (the internal dynamics of free fall), deck far away.
fn in_flight(params: &LandingParams) -> Vec<Complex<f64>> {
    let mut p = *params;
    p.gravity = 0.0;
    p.init.clearance = 10.0;
    p.init.sink_rate = 0.0;
    eigenvalues(&p, |plant| plant.initial_state(0.0))
}

/// Eigenvalues smaller than this are the free translations and the
/// integrals (energies, bristles) \[1/s\]: exactly 0, up to the central
/// differences' error of about 1e-6.
const ZERO_MODE: f64 = 1e-3;
/// Real parts below this count as stable \[1/s\]: the differences' error
/// around the zero eigenvalues.
const STABLE: f64 = 1e-5;

/// The largest real part among the non-zero eigenvalues.
fn largest_real_part(eigenvalues: &[Complex<f64>]) -> f64 {
    eigenvalues
        .iter()
        .filter(|c| c.norm() > ZERO_MODE)
        .map(|c| c.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn default_closed_loop_is_stable_on_the_deck_and_in_flight() {
    let p = LandingParams::default();
    let deck = largest_real_part(&on_deck(&p));
    let flight = largest_real_part(&in_flight(&p));
    println!("default gains: largest Re on the deck {deck:.3} 1/s, in flight {flight:.2e} 1/s");
    assert!(deck < -1.0, "on the deck {deck}");
    assert!(flight < STABLE, "in flight {flight}");
}

/// The limits the gains keep away from: rate gain J λ + K_D near 10 and
/// K_P near 8000 destabilize the leg mode near 90 Hz.
#[test]
fn too_much_rate_or_proportional_gain_is_unstable_on_the_deck() {
    let unstable = |edit: fn(&mut ControllerParams)| {
        let mut p = LandingParams::default();
        edit(&mut p.controller);
        largest_real_part(&on_deck(&p))
    };
    for (what, edit) in [
        (
            "kd = 10",
            (|c: &mut ControllerParams| c.kd = 10.0) as fn(&mut ControllerParams),
        ),
        ("kp = 8000", |c| c.kp = 8000.0),
    ] {
        let re = unstable(edit);
        println!("{what}: largest Re {re:.3} 1/s");
        assert!(re > 0.0, "{what}: {re}");
    }
}
