//! Pointwise checks of the landing plant's right-hand side, no integrator:
//! the mass matrix, the kinetic energy, the power balance and the momentum
//! balance at random states (LANDING.md §1, §6).

mod landing_support;

use flexgear::landing::kinematics::{FUSELAGE_COORDINATES, ROLL, X, Y};
use flexgear::landing::params::{InitialParams, LandingReference};
use flexgear::landing::{LandingOutputs, LandingParams, LandingPlant};
use flexgear::model::Signal;
use flexgear::solver::stiff::StiffSystem;
use landing_support::{uniform, Random};
use nalgebra::{DMatrix, DVector};

/// An input `value + slope (t - origin)`.
fn ramp(value: f64, slope: f64, origin: f64) -> Signal {
    Signal::line(value, slope, origin)
}

/// Random poses per check.
const SAMPLES: usize = 20;

/// The two chain kinds the checks run on: Su's PRB 3R and a 7-joint
/// Hencky chain (the other code path of the chain layout).
fn chains() -> [LandingParams; 2] {
    [
        LandingParams::default(),
        uniform(LandingParams::default(), 7),
    ]
}

/// A random state: fuselage anywhere near the origin, any roll, joints
/// bent up to ±0.4 rad, all rates random.
fn random_state(plant: &LandingPlant, rng: &mut Random) -> Vec<f64> {
    let layout = plant.layout;
    let mut y = vec![0.0; layout.dimension()];
    y[X] = rng.uniform(-0.5, 0.5);
    y[Y] = rng.uniform(-0.5, 0.5);
    y[ROLL] = rng.uniform(-3.0, 3.0);
    for joint in &mut y[FUSELAGE_COORDINATES..layout.coordinates] {
        *joint = rng.uniform(-0.4, 0.4);
    }
    for rate in &mut y[layout.qd()] {
        *rate = rng.uniform(-2.0, 2.0);
    }
    for leg in 0..2 {
        y[layout.bristle(leg)] = rng.uniform(-5e-5, 5e-5);
    }
    y
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = Random::new(1);
    for params in chains() {
        let mut plant = LandingPlant::new(&params).unwrap();
        let n = plant.layout.coordinates;
        for _ in 0..SAMPLES {
            let y = random_state(&plant, &mut rng);
            let m = DMatrix::from_row_slice(n, n, plant.mass_matrix(&y));
            assert_eq!(m, m.transpose(), "M not symmetric");
            let smallest = m.symmetric_eigenvalues().min();
            assert!(smallest > 0.0, "smallest eigenvalue {smallest}");
        }
    }
}

/// `M q̈ = Q` after the solve, relative to `max|M| max|q̈| + max|Q|`: the
/// factorization and both substitutions round each of the `n ≤ 17` terms of
/// a row a few times (about 1e-15 each), with a margin.
const SOLVE_RESIDUAL_TOL: f64 = 1e-12;

#[test]
fn accelerations_solve_the_equations_of_motion_free_and_held() {
    // The solve factors `M` legs first, then the fuselage's Schur
    // complement (`dynamics.rs`); checked here against `M` and `Q`
    // assembled apart, with the fuselage free and held (its rows locked).
    let mut rng = Random::new(5);
    for base in chains() {
        for hold in [false, true] {
            let params = LandingParams {
                hold_fuselage: hold,
                ..base
            };
            let mut plant = LandingPlant::new(&params).unwrap();
            let layout = plant.layout;
            let n = layout.coordinates;
            let first = if hold { FUSELAGE_COORDINATES } else { 0 };
            let free = n - first;
            for _ in 0..SAMPLES {
                let y = random_state(&plant, &mut rng);
                let m = DMatrix::from_row_slice(n, n, plant.mass_matrix(&y));
                let q = DVector::from_column_slice(plant.generalized_forces(0.0, &y));
                let mut dy = vec![0.0; layout.dimension()];
                plant.rhs(0.0, &y, &mut dy).unwrap();
                let a = DVector::from_column_slice(&dy[layout.qd()]);
                assert!(
                    a.rows(0, first).iter().all(|&v| v == 0.0),
                    "held coordinates accelerate: {a}"
                );
                let m_free = m.view((first, first), (free, free));
                let residual = m_free * a.rows(first, free) - q.rows(first, free);
                let scale = m_free.amax() * a.amax() + q.amax();
                assert!(
                    residual.amax() <= SOLVE_RESIDUAL_TOL * scale,
                    "hold {hold}: |M a - Q| = {:e} against {scale:e}",
                    residual.amax()
                );
            }
        }
    }
}

#[test]
fn the_feet_alone_move_as_the_whole_update_moves_them() {
    // `LandingPlant::feet_at` (what the metrics sample) walks the chains in
    // the update's own operations: the same values bit for bit, and the
    // bodies left where they were.
    let mut rng = Random::new(2);
    for params in chains() {
        let mut plant = LandingPlant::new(&params).unwrap();
        for _ in 0..SAMPLES {
            let y = random_state(&plant, &mut rng);
            let elsewhere = random_state(&plant, &mut rng);
            plant.update_kinematics(&elsewhere);
            let before = plant.kinematics().clone();
            let feet = plant.feet_at(&y);
            assert_eq!(plant.kinematics(), &before, "feet_at moved the bodies");
            plant.update_kinematics(&y);
            for (leg, foot) in feet.iter().enumerate() {
                let body = plant.kinematics().foot(leg).centre;
                assert_eq!(
                    (foot.position, foot.velocity),
                    (body.position, body.velocity),
                    "foot {leg} at y = {y:?}"
                );
            }
        }
    }
}

/// Central differences of the bodies' positions with step `h` along `q̇`:
/// truncation O(h²) ≈ 1e-12 of the velocities, rounding 1e-16/h ≈ 1e-10.
const POSITION_STEP: f64 = 1e-6;
/// Relative agreement of ½ q̇ᵀ M q̇ with Σ ½ m |v|² + ½ I ω² from those
/// differences: both errors above with a margin.
const KINETIC_ENERGY_TOL: f64 = 1e-8;

/// Body positions and angles at `y` moved by `step · q̇`.
fn poses(plant: &mut LandingPlant, y: &[f64], step: f64) -> Vec<(f64, f64, f64, f64, f64)> {
    let layout = plant.layout;
    let mut moved = y.to_vec();
    for k in layout.q() {
        moved[k] += step * y[layout.coordinates + k];
    }
    plant.update_kinematics(&moved);
    plant
        .kinematics()
        .bodies
        .iter()
        .map(|b| {
            (
                b.mass,
                b.inertia,
                moved[X] + b.centre.position.x,
                moved[Y] + b.centre.position.y,
                b.angle,
            )
        })
        .collect()
}

#[test]
fn kinetic_energy_from_mass_matrix_equals_body_sum() {
    let mut rng = Random::new(2);
    for params in chains() {
        let mut plant = LandingPlant::new(&params).unwrap();
        let layout = plant.layout;
        let n = layout.coordinates;
        for _ in 0..SAMPLES {
            let y = random_state(&plant, &mut rng);
            let m = DMatrix::from_row_slice(n, n, plant.mass_matrix(&y));
            let qd = nalgebra::DVector::from_column_slice(&y[layout.qd()]);
            let from_matrix = 0.5 * (qd.transpose() * &m * &qd)[0];
            let ahead = poses(&mut plant, &y, POSITION_STEP);
            let behind = poses(&mut plant, &y, -POSITION_STEP);
            let from_bodies: f64 = ahead
                .iter()
                .zip(&behind)
                .map(|(a, b)| {
                    let h2 = 2.0 * POSITION_STEP;
                    let (vx, vy, w) = ((a.2 - b.2) / h2, (a.3 - b.3) / h2, (a.4 - b.4) / h2);
                    0.5 * a.0 * (vx * vx + vy * vy) + 0.5 * a.1 * w * w
                })
                .sum();
            let relative = (from_matrix - from_bodies).abs() / from_bodies;
            assert!(relative < KINETIC_ENERGY_TOL, "relative {relative:e}");
            let outputs = plant.outputs(0.0, &y).unwrap();
            let relative = (outputs.energy_kinetic - from_matrix).abs() / from_matrix;
            assert!(relative < KINETIC_ENERGY_TOL, "energy.kinetic {relative:e}");
        }
    }
}

/// Time step of the differences along the flow \[s\]. Second-order central
/// differences were measured at these states to err by about 1e8 h² W
/// (up to 1e10 h² W for the 7-joint chain's faster modes); the fourth-order
/// stencil used here errs by O(h⁴), far below the rounding of energies of
/// ~100 J, 1e-14 J/h ≈ 1e-6 W at this step.
const FLOW_STEP: f64 = 1e-6;
/// Agreement of dE/dt with power.input - dissipation \[W\] (powers of
/// 1-200 W): the rounding above with a margin of 10.
const POWER_TOL: f64 = 1e-5;

/// `d/ds` of `value(outputs at y + s f)` at `s = 0`, by the fourth-order
/// central stencil `(-v(2h) + 8 v(h) - 8 v(-h) + v(-2h)) / 12h`.
fn rate_along_flow(
    plant: &mut LandingPlant,
    t: f64,
    y: &[f64],
    h: f64,
    value: fn(&LandingOutputs) -> f64,
) -> f64 {
    let mut v = |s: f64| value(&along_flow(plant, t, y, s));
    (-v(2.0 * h) + 8.0 * v(h) - 8.0 * v(-h) + v(-2.0 * h)) / (12.0 * h)
}

/// Outputs at `y + s f(t, y)`, time `t + s`.
fn along_flow(plant: &mut LandingPlant, t: f64, y: &[f64], s: f64) -> LandingOutputs {
    let mut dy = vec![0.0; y.len()];
    plant.rhs(t, y, &mut dy).unwrap();
    let moved: Vec<f64> = y.iter().zip(&dy).map(|(a, b)| a + s * b).collect();
    plant.outputs(t + s, &moved).unwrap()
}

/// Every source and sink on: contact, friction (σ₂ too), dampers, thrust,
/// inputs, the belt, and a deck that moves and rolls.
fn everything_on() -> LandingParams {
    let mut p = LandingParams::default();
    p.friction.sigma2 = 3.0;
    p.vehicle.thrust_ratio = 0.3;
    p
}

fn moving_inputs(plant: &mut LandingPlant) {
    let i = &mut plant.inputs;
    let ramp = |value, slope| ramp(value, slope, 0.0);
    i.deck_x = ramp(0.02, 0.3);
    i.deck_y = ramp(-0.01, -0.2);
    i.deck_roll = ramp(0.1, 0.05);
    // The rates consistent with the positions' slopes (a deck moving at
    // constant velocity): the contact's δ̇ uses the rate inputs, the gap the
    // positions, and the energy balance holds when they agree.
    i.deck_x_rate = ramp(0.3, 0.0);
    i.deck_y_rate = ramp(-0.2, 0.0);
    i.deck_roll_rate = ramp(0.05, 0.0);
    i.thrust = ramp(40.0, 10.0);
    i.lateral_force = ramp(-5.0, 3.0);
    i.torque = ramp(2.0, -1.0);
    plant.engaged_at = Some(-0.1);
}

/// Lowers the fuselage along the deck normal until the lower foot
/// penetrates by `depth`.
fn press(plant: &mut LandingPlant, t: f64, y: &mut [f64], depth: f64) {
    plant.outputs(t, y).unwrap();
    let deck = plant.evaluation().deck;
    let lowest = (0..2)
        .map(|leg| plant.evaluation().feet[leg].normal.gap)
        .fold(f64::INFINITY, f64::min);
    let shift = (lowest + depth) * deck.normal();
    y[X] -= shift.x;
    y[Y] -= shift.y;
}

#[test]
fn energy_rate_equals_input_minus_dissipation() {
    let mut rng = Random::new(3);
    for params in chains().map(|p| LandingParams {
        friction: everything_on().friction,
        vehicle: everything_on().vehicle,
        ..p
    }) {
        let mut plant = LandingPlant::new(&params).unwrap();
        moving_inputs(&mut plant);
        let t = 0.05;
        let mut contacts = 0;
        for sample in 0..SAMPLES {
            let mut y = random_state(&plant, &mut rng);
            // Odd samples: the lower foot 0.2-3 mm into the deck; even: 5 cm clear.
            let depth = if sample % 2 == 1 {
                rng.uniform(2e-4, 3e-3)
            } else {
                -0.05
            };
            press(&mut plant, t, &mut y, depth);
            let now = plant.outputs(t, &y).unwrap();
            contacts += now.feet.iter().filter(|f| f.in_contact).count();
            let rate = rate_along_flow(&mut plant, t, &y, FLOW_STEP, |o| o.energy_total);
            let balance = now.power_input - now.power_dissipated;
            assert!(
                (rate - balance).abs() < POWER_TOL,
                "dE/dt {rate} vs {balance} (input {}, dissipated {})",
                now.power_input,
                now.power_dissipated
            );
        }
        assert!(
            contacts >= SAMPLES / 2 - 1,
            "only {contacts} feet in contact"
        );
    }
}

/// Step of the momentum differences \[s\]: at random states the chain's
/// joint accelerations reach 1e6 rad/s², so the step is shorter than for
/// the energy; momenta of ~40 kg·m/s round to 1e-14/h ≈ 1e-7 N.
const MOMENTUM_STEP: f64 = 1e-7;
/// Agreement of d(momentum)/dt with the applied forces, relative to their
/// size plus 1 N: the rounding above with a margin of 10.
const MOMENTUM_TOL: f64 = 1e-6;

#[test]
fn momentum_rates_equal_external_forces_in_free_flight() {
    let mut rng = Random::new(4);
    for params in chains() {
        let params = LandingParams {
            gravity: 0.0,
            ..params
        };
        for with_inputs in [false, true] {
            let mut plant = LandingPlant::new(&params).unwrap();
            if with_inputs {
                moving_inputs(&mut plant);
            }
            plant.inputs.deck_y = ramp(-10.0, 0.0, 0.0);
            let t = 0.05;
            for _ in 0..SAMPLES {
                let y = random_state(&plant, &mut rng);
                let now = plant.outputs(t, &y).unwrap();
                assert!(now.feet.iter().all(|f| !f.in_contact));
                let mut d = |f| rate_along_flow(&mut plant, t, &y, MOMENTUM_STEP, f);
                let errors = [
                    d(|o| o.momentum_x),
                    d(|o| o.momentum_y),
                    d(|o| o.angular_momentum),
                ];
                let i = &plant.inputs;
                let thrust = plant.evaluation().thrust;
                let force = [
                    -thrust * y[ROLL].sin() + i.lateral_force.at(t),
                    thrust * y[ROLL].cos(),
                ];
                let torque = i.torque.at(t) + y[X] * force[1] - y[Y] * force[0];
                let scale = 1.0 + force[0].abs() + force[1].abs() + torque.abs();
                let errors = [
                    errors[0] - force[0],
                    errors[1] - force[1],
                    errors[2] - torque,
                ];
                for e in errors {
                    assert!(e.abs() < MOMENTUM_TOL * scale, "{errors:?}");
                }
            }
        }
    }
}

/// Placement of the start pose \[m\]: rounding of positions of ~1 m.
const PLACEMENT_TOL: f64 = 1e-12;

#[test]
fn start_puts_the_lower_foot_at_the_clearance_on_a_rolled_offset_deck() {
    let p = LandingParams {
        init: InitialParams {
            clearance: 0.04,
            sink_rate: 0.6,
            lateral_velocity: 0.4,
            offset: 0.3,
            roll: 0.2,
            roll_rate: -0.3,
        },
        ..LandingParams::default()
    };
    let mut plant = LandingPlant::new(&p).unwrap();
    let constant = |value| ramp(value, 0.0, 0.0);
    plant.inputs.deck_x = constant(1.0);
    plant.inputs.deck_y = constant(-0.5);
    plant.inputs.deck_roll = constant(-0.1);
    let y = plant.initial_state(0.0);
    let out = plant.outputs(0.0, &y).unwrap();
    let (tangent, normal) = ((-0.1f64).cos(), (-0.1f64).sin());
    let (tangent, normal) = ([tangent, normal], [-normal, tangent]);
    let gaps = out.feet.map(|f| {
        (f.position_x - 1.0) * normal[0] + (f.position_y + 0.5) * normal[1] - p.foot.radius
    });
    let lowest = gaps[0].min(gaps[1]);
    assert!((lowest - 0.04).abs() < PLACEMENT_TOL, "gaps {gaps:?}");
    let along = (y[X] - 1.0) * tangent[0] + (y[Y] + 0.5) * tangent[1];
    assert!((along - 0.3).abs() < PLACEMENT_TOL);
    let layout = plant.layout;
    assert_eq!(y[ROLL], 0.2);
    assert!(y[FUSELAGE_COORDINATES..layout.coordinates]
        .iter()
        .all(|&a| a == 0.0));
    let rates = &y[layout.qd()];
    assert_eq!([rates[X], rates[Y], rates[ROLL]], [0.4, -0.6, -0.3]);
    assert!(rates[FUSELAGE_COORDINATES..].iter().all(|&r| r == 0.0));
    assert!(y[layout.bristle(0)..].iter().all(|&v| v == 0.0));
}

#[test]
fn reference_sources_give_level_sinusoid_deck_and_input() {
    use flexgear::landing::params::LandingReference::*;
    let t = 0.7;
    for source in [Level, Sinusoid, Deck, Input] {
        let mut p = LandingParams::default();
        p.reference.source = source;
        p.reference.amplitude = 0.1;
        p.reference.frequency = 0.5;
        let mut plant = LandingPlant::new(&p).unwrap();
        let i = &mut plant.inputs;
        let ramp = |value, slope| ramp(value, slope, 0.5);
        i.deck_roll = ramp(0.01, 0.1);
        i.deck_roll_rate = ramp(0.1, 0.2);
        i.deck_roll_acceleration = ramp(0.2, 0.0);
        i.reference_roll = ramp(-0.02, 0.3);
        i.reference_roll_rate = ramp(0.3, -1.0);
        i.reference_roll_acceleration = ramp(-1.0, 0.0);
        let y = plant.initial_state(t);
        plant.evaluate(t, &y).unwrap();
        let d = plant.evaluation().levelling.desired;
        let w = std::f64::consts::TAU * 0.5;
        let expected = match source {
            Level => [0.0; 3],
            Sinusoid => [
                0.1 * (w * t).sin(),
                0.1 * w * (w * t).cos(),
                -0.1 * w * w * (w * t).sin(),
            ],
            Deck => [0.01 + 0.1 * 0.2, 0.1 + 0.2 * 0.2, 0.2],
            Input => [-0.02 + 0.3 * 0.2, 0.3 - 1.0 * 0.2, -1.0],
        };
        let got = [d.roll, d.rate, d.acceleration];
        for (g, e) in got.iter().zip(expected) {
            assert!((g - e).abs() < 1e-15, "{source:?}: {got:?} vs {expected:?}");
        }
    }
}

/// Agreement of the plant's Jacobian (`linearization.rs`: forward
/// differences of the residual `Q - M a₀`, solved with `M`'s factor) with
/// central differences of the whole right-hand side, per entry, relative
/// to the largest entry of its row plus 1: the forward differences'
/// truncation error `δ |f''|/2` with `δ ≈ 1.5e-8` against accelerations
/// whose second derivatives reach 1e4 per unit at random poses, and the
/// central differences' rounding; a wrong term (a missing `∂M/∂q a₀`,
/// a sign) is off by its whole size.
const JACOBIAN_TOL: f64 = 1e-4;

/// Row `i` of `a` and `b` agree to `JACOBIAN_TOL` of the row's size.
fn assert_rows_agree(analytic: &DMatrix<f64>, numeric: &DMatrix<f64>, what: &str) {
    for i in 0..analytic.nrows() {
        let scale = 1.0 + numeric.row(i).amax();
        let worst = (analytic.row(i) - numeric.row(i)).amax();
        assert!(
            worst < JACOBIAN_TOL * scale,
            "{what}: row {i} off by {worst:e} (row size {scale:e})"
        );
    }
}

#[test]
fn jacobian_and_time_derivative_agree_with_central_differences() {
    let mut rng = Random::new(11);
    for params in chains().map(|p| LandingParams {
        friction: everything_on().friction,
        vehicle: everything_on().vehicle,
        ..p
    }) {
        for hold_fuselage in [false, true] {
            let params = LandingParams {
                hold_fuselage,
                ..params
            };
            let mut plant = LandingPlant::new(&params).unwrap();
            moving_inputs(&mut plant);
            let t = 0.05;
            let n = plant.layout.dimension();
            for sample in 0..SAMPLES / 4 {
                let mut y = random_state(&plant, &mut rng);
                // Every third pose, a reference input 0.01 rad and 0.1 rad/s
                // off the pose: the loop's command unsaturated, so that its
                // slope in θ̇ shows (elsewhere the random roll saturates it).
                plant.controller.reference.source = if sample % 3 == 0 {
                    let rate = y[plant.layout.coordinates + ROLL];
                    plant.inputs.reference_roll = ramp(y[ROLL] + 0.01, rate, t);
                    plant.inputs.reference_roll_rate = ramp(rate + 0.1, 0.0, t);
                    LandingReference::Input
                } else {
                    params.reference.source
                };
                // Alternately 0.5 mm into the deck (contact, friction) and clear.
                let depth = if sample % 2 == 0 { 5e-4 } else { -0.05 };
                press(&mut plant, t, &mut y, depth);
                let mut f = vec![0.0; n];
                plant.rhs(t, &y, &mut f).unwrap();
                let mut analytic = vec![0.0; n * n];
                assert!(plant.jacobian(t, &y, &mut analytic).unwrap());
                // Again at the same point (its residual known, so the
                // point's pass runs again): the same, bit for bit.
                let mut again = vec![0.0; n * n];
                assert!(plant.jacobian(t, &y, &mut again).unwrap());
                assert_eq!(analytic, again, "a second Jacobian at the same point");
                let analytic = DMatrix::from_row_slice(n, n, &analytic);
                let numeric = landing_support::jacobian(&mut plant, t, &y);
                assert_rows_agree(&analytic, &numeric, "∂f/∂y");

                let mut dfdt = vec![0.0; n];
                assert!(plant.time_derivative(t, &y, &mut dfdt).unwrap());
                let h = 1e-7;
                let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
                plant.rhs(t + h, &y, &mut plus).unwrap();
                plant.rhs(t - h, &y, &mut minus).unwrap();
                let numeric = DMatrix::from_iterator(
                    n,
                    1,
                    plus.iter().zip(&minus).map(|(p, m)| (p - m) / (2.0 * h)),
                );
                assert_rows_agree(&DMatrix::from_column_slice(n, 1, &dfdt), &numeric, "∂f/∂t");
            }
        }
    }
}

/// `∂f/∂t` by central differences at `(t, y)`, each entry's largest
/// magnitude.
fn time_difference(plant: &mut LandingPlant, t: f64, y: &[f64]) -> f64 {
    let n = plant.layout.dimension();
    let h = 1e-7;
    let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
    plant.rhs(t + h, y, &mut plus).unwrap();
    plant.rhs(t - h, y, &mut minus).unwrap();
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| ((p - m) / (2.0 * h)).abs())
        .fold(0.0, f64::max)
}

/// With every input held and the loop's ramp over, nothing depends on `t`
/// itself: `∂f/∂t` is zero, and so is every difference in `t`, bit for
/// bit. While the ramp runs, or with a sinusoid reference, or a moving
/// input, it is not.
#[test]
fn time_derivative_is_zero_exactly_when_nothing_depends_on_time() {
    let mut rng = Random::new(5);
    let base = everything_on();
    let mut sinusoid = base;
    sinusoid.reference.source = flexgear::landing::params::LandingReference::Sinusoid;
    sinusoid.reference.amplitude = 0.01;
    let t = 0.5;
    // (params, engaged at, moving inputs, time-dependent)
    let cases = [
        (base, Some(0.1), false, false),
        (base, None, false, false),
        (base, Some(0.4), false, true),
        (sinusoid, Some(0.1), false, true),
        (base, Some(0.1), true, true),
    ];
    for (params, engaged_at, moving, depends) in cases {
        let mut plant = LandingPlant::new(&params).unwrap();
        if moving {
            moving_inputs(&mut plant);
        }
        plant.engaged_at = engaged_at;
        let mut y = random_state(&plant, &mut rng);
        // A small roll, still: the command inside its limit (a saturated
        // one is constant in time).
        let coordinates = plant.layout.coordinates;
        y[ROLL] = 0.01;
        y[coordinates + ROLL] = 0.0;
        press(&mut plant, t, &mut y, 5e-4);
        let n = plant.layout.dimension();
        let mut dfdt = vec![f64::NAN; n];
        assert!(plant.time_derivative(t, &y, &mut dfdt).unwrap());
        let largest = dfdt.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let difference = time_difference(&mut plant, t, &y);
        let case = format!("engaged at {engaged_at:?}, moving {moving}");
        if depends {
            assert!(largest > 0.0 && difference > 0.0, "{case}: {largest:e}");
        } else {
            assert_eq!((largest, difference), (0.0, 0.0), "{case}");
        }
    }
}
