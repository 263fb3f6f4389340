//! Statics and small vibrations of one leg on the test rig
//! (`model.holdFuselage`), solved on the plant's own right-hand side:
//! the PRB 3R chain against `design::prb3r` (the same model) and the
//! elastica (Su's accuracy), and the uniform Hencky chain against the
//! Euler-Bernoulli cantilever as N grows (LANDING.md §8).

mod landing_support;

use flexgear::design::elastica::solve_elastica;
use flexgear::design::prb3r::SU_2009;
use flexgear::design::tip::{TipLoad, TipPose};
use flexgear::landing::chain::CANTILEVER_FIRST_EIGENVALUE;
use flexgear::landing::kinematics::{FUSELAGE_COORDINATES, ROLL};
use flexgear::landing::{LandingParams, LandingPlant};
use flexgear::model::leg::Section;
use landing_support::{jacobian, rest, rest_on_deck, uniform};
use nalgebra::{DMatrix, Rotation2};

/// Right leg.
const RIGHT: usize = 0;

/// The rig: fuselage held at roll `roll`, no control, deck far below.
fn rig(mut p: LandingParams, roll: f64) -> LandingParams {
    p.hold_fuselage = true;
    p.activation.enabled = false;
    p.init.roll = roll;
    p.init.clearance = 10.0;
    p
}

/// Joint coordinates of both legs.
fn joints(plant: &LandingPlant) -> Vec<usize> {
    (FUSELAGE_COORDINATES..plant.layout.coordinates).collect()
}

/// The right foot relative to its root, in the undeformed leg's frame,
/// over `l`: the `design::tip` convention (clamp at the origin along +x).
fn tip_in_leg_frame(plant: &mut LandingPlant, y: &[f64]) -> TipPose {
    plant.update_kinematics(y);
    let leg = &plant.legs[RIGHT];
    let mount = plant.mounts()[RIGHT];
    let body = Rotation2::new(y[ROLL]);
    let foot = plant.kinematics().foot(RIGHT).centre.position;
    let local = Rotation2::new(-(y[ROLL] + mount.axis_angle)) * (foot - body * leg.root);
    let k = plant.kinematics();
    let slope: f64 = (0..k.joint_count())
        .map(|j| y[k.coordinate(RIGHT, j)])
        .sum();
    TipPose {
        x: local.x / plant.section.length,
        y: local.y / plant.section.length,
        slope,
    }
}

/// Density factor that makes the legs all but massless, so the foot's
/// weight is a pure tip load: the segments then weigh 1e-9 of the foot.
const MASSLESS: f64 = 1e-12;
/// Newton tolerance on the joint moments \[N·m\] (loads up to ~190 N·m).
const STATIC_TOL: f64 = 1e-9;
/// Joint angles against `design::prb3r` \[rad\]: both Newton solves to
/// ~1e-12 relative, the leftover segment weight 1e-9 of the load.
const SAME_MODEL_TOL: f64 = 1e-7;
/// Su (2009) over these loads: the PRB 3R tip errs by up to 2.21 % of the
/// deflection at small loads (beam theory, `tests/design_prb_accuracy.rs`)
/// and half a point more at large ones.
const SU_ACCURACY: f64 = 0.0221 + 0.005;

/// A tip force of index `α²` at `angle` to the right leg's axis: the
/// weight of a 1 kg foot under `g = F`, with the fuselage rolled so that
/// gravity has that angle to the leg.
fn tip_load_rig(force_index: f64, angle: f64) -> (LandingParams, f64) {
    let mut p = LandingParams::default();
    p.leg.density *= MASSLESS;
    p.foot.mass = 1.0;
    let section = Section::new(&p.leg);
    let force = force_index * section.bending_stiffness / section.length.powi(2);
    p.gravity = force;
    // Gravity points at -90°; the leg's axis is at θ - β.
    let roll = -std::f64::consts::FRAC_PI_2 - angle + p.leg.splay_angle;
    (rig(p, roll), force)
}

#[test]
fn prb3r_chain_statics_match_design_solver_and_elastica() {
    let section = Section::new(&LandingParams::default().leg);
    let yield_index = section.allowable_stress * section.section_modulus * section.length
        / section.bending_stiffness;
    println!("force index at the yield moment F l = M_y: {yield_index:.3}");
    let mut worst_elastica = 0.0f64;
    for angle in [-90f64, -60.0, -30.0].map(f64::to_radians) {
        let mut previous: Option<Vec<f64>> = None;
        for step in 1..=10 {
            let index = yield_index * step as f64 / 10.0;
            let (params, _) = tip_load_rig(index, angle);
            let mut plant = LandingPlant::new(&params).unwrap();
            let free = joints(&plant);
            let start = previous.take().unwrap_or_else(|| plant.initial_state(0.0));
            let y = rest(&mut plant, &start, &free, STATIC_TOL);
            let load = TipLoad::force(index, angle);
            let design = SU_2009.solve(&load).unwrap();
            let k = plant.kinematics();
            for (j, expected) in design.pin_angles.iter().enumerate() {
                let got = y[k.coordinate(RIGHT, j)];
                assert!(
                    (got - expected).abs() < SAME_MODEL_TOL,
                    "angle {angle}, index {index}: joint {j} {got} vs {expected}"
                );
            }
            let tip = tip_in_leg_frame(&mut plant, &y);
            let exact = solve_elastica(&load).unwrap().tip;
            worst_elastica = worst_elastica.max(tip.error_relative_to_deflection(&exact));
            let stress = plant.outputs(0.0, &y).unwrap().legs[RIGHT].stress_ratio;
            assert!(stress <= 1.0 + 1e-9, "stress ratio {stress}");
            previous = Some(y);
        }
    }
    println!(
        "PRB 3R chain vs elastica up to the yield moment: {:.3} % of deflection",
        100.0 * worst_elastica
    );
    assert!(worst_elastica < SU_ACCURACY, "{worst_elastica}");
}

/// legR.rootMoment against the moment of the tip force about the clamp, at
/// a small load: the extrapolation from the first two joints is exact
/// while the stub and the first segment are aligned; here they differ by
/// α₁ ≈ 3e-4 rad, which moves the result by s₁/l · α₁ ≈ 3e-5 of it.
const ROOT_MOMENT_TOL: f64 = 1e-4;

#[test]
fn root_moment_equals_tip_force_moment_at_small_load() {
    let (params, force) = tip_load_rig(1e-3, -std::f64::consts::FRAC_PI_2);
    let mut plant = LandingPlant::new(&params).unwrap();
    let free = joints(&plant);
    let start = plant.initial_state(0.0);
    let y = rest(&mut plant, &start, &free, STATIC_TOL * 1e-3);
    let out = plant.outputs(0.0, &y).unwrap();
    plant.update_kinematics(&y);
    let leg = &plant.legs[RIGHT];
    let root = Rotation2::new(y[ROLL]) * leg.root;
    let arm = plant.kinematics().foot(RIGHT).centre.position - root;
    let expected = arm.x * -force - arm.y * 0.0;
    let got = out.legs[RIGHT].root_moment;
    let relative = (got - expected).abs() / expected.abs();
    assert!(
        relative < ROOT_MOMENT_TOL,
        "{got} vs {expected}: {relative:e}"
    );
}

/// The leg horizontal (roll = β) under gravity: the chain's static tip
/// sag against the Euler-Bernoulli cantilever's
/// `μ g l⁴/(8 EI) + m_foot g l³/(3 EI)`.
fn sag_error(joints: i32) -> f64 {
    let base = LandingParams::default();
    let params = rig(uniform(base, joints), base.leg.splay_angle);
    let mut plant = LandingPlant::new(&params).unwrap();
    let free = self::joints(&plant);
    let start = plant.initial_state(0.0);
    let y = rest(&mut plant, &start, &free, STATIC_TOL * 1e-3);
    let sag = -plant.outputs(0.0, &y).unwrap().legs[RIGHT].tip_deflection;
    let s = &plant.section;
    let (ei, l, g) = (s.bending_stiffness, s.length, params.gravity);
    let beam = s.mass_per_length * g * l.powi(4) / (8.0 * ei)
        + params.foot.mass * g * l.powi(3) / (3.0 * ei);
    sag / beam - 1.0
}

/// The Hencky chain's error falls as 1/N² (a tip load alone gives exactly
/// `-1/(4N²)`); each doubling of N must cut it by 4 within this factor.
const SECOND_ORDER_BAND: (f64, f64) = (3.5, 4.5);
/// At N = 32 the beam is met to 1/(4·32²) ≈ 2.4e-4 plus the geometric
/// nonlinearity of a 1.3 mm sag on 0.4 m, (δ/l)² ≈ 1e-5.
const SAG_TOL: f64 = 5e-4;

#[test]
fn uniform_chain_sag_converges_to_beam() {
    let errors: Vec<(i32, f64)> = [2, 4, 8, 16, 32].map(|n| (n, sag_error(n))).to_vec();
    for (n, e) in &errors {
        println!(
            "uniform chain N = {n:2}: static sag error {:+.5} %",
            100.0 * e
        );
    }
    for pair in errors.windows(2) {
        let ratio = pair[0].1 / pair[1].1;
        assert!(
            (SECOND_ORDER_BAND.0..SECOND_ORDER_BAND.1).contains(&ratio),
            "N {} -> {}: ratio {ratio}",
            pair[0].0,
            pair[1].0
        );
    }
    assert!(errors.last().unwrap().1.abs() < SAG_TOL);
}

/// The lowest circular frequency of the held right leg, from the
/// eigenvalues of the linearized joint dynamics at rest (g = 0, no
/// damping, the foot's mass negligible).
fn first_frequency(joints: i32) -> (f64, f64) {
    let mut base = landing_support::conservative();
    base.gravity = 0.0;
    base.foot.mass = 1e-9;
    let params = rig(uniform(base, joints), 0.0);
    let mut plant = LandingPlant::new(&params).unwrap();
    let y = plant.initial_state(0.0);
    let full = jacobian(&mut plant, 0.0, &y);
    let layout = plant.layout;
    let k = plant.kinematics();
    let rows: Vec<usize> = (0..k.joint_count())
        .map(|j| k.coordinate(RIGHT, j))
        .flat_map(|c| [c, layout.coordinates + c])
        .collect();
    let a = DMatrix::from_fn(rows.len(), rows.len(), |i, j| full[(rows[i], rows[j])]);
    let omega = a
        .complex_eigenvalues()
        .iter()
        .map(|l| l.im.abs())
        .fold(f64::INFINITY, f64::min);
    let s = &plant.section;
    let exact = CANTILEVER_FIRST_EIGENVALUE
        * (s.bending_stiffness / (s.mass_per_length * s.length.powi(4))).sqrt();
    (omega, exact)
}

/// At N = 32 the chain's first frequency is within this of the beam's
/// (second-order convergence from a few per cent at N = 2).
const FREQUENCY_TOL: f64 = 1e-3;

#[test]
fn uniform_chain_first_frequency_converges_to_beam() {
    let mut previous: Option<f64> = None;
    for n in [2, 4, 8, 16, 32] {
        let (omega, exact) = first_frequency(n);
        let error = omega / exact - 1.0;
        println!(
            "uniform chain N = {n:2}: ω₁ = {omega:.4} rad/s (beam {exact:.4}), error {:+.5} %",
            100.0 * error
        );
        if let Some(before) = previous {
            let ratio = before / error;
            assert!(
                (SECOND_ORDER_BAND.0..SECOND_ORDER_BAND.1).contains(&ratio),
                "N = {n}: ratio {ratio}"
            );
        }
        previous = Some(error);
    }
    assert!(previous.unwrap().abs() < FREQUENCY_TOL);
}

/// The normal forces at rest against the weight \[N\]: the static solve's
/// tolerance on the generalized forces.
const WEIGHT_TOL: f64 = 1e-8;

#[test]
fn normal_forces_carry_the_weight_at_rest_on_a_level_deck() {
    for params in [
        LandingParams::default(),
        uniform(LandingParams::default(), 8),
    ] {
        let mut plant = LandingPlant::new(&params).unwrap();
        let y = rest_on_deck(&mut plant);
        let out = plant.outputs(0.0, &y).unwrap();
        let carried: f64 = out.feet.iter().map(|f| f.normal_force).sum();
        println!(
            "at rest: feet {:.4} N + {:.4} N, weight {:.4} N, legs bent to {:.2} mm at the tip",
            out.feet[0].normal_force,
            out.feet[1].normal_force,
            plant.weight(),
            1e3 * out.legs[0].tip_deflection
        );
        assert!((carried - plant.weight()).abs() < WEIGHT_TOL, "{carried}");
        assert!(out.feet.iter().all(|f| f.friction_force == 0.0));
        // The gear holds up the fuselage and its stubs, and nothing else.
        let rigid = params.fuselage.mass + 2.0 * plant.chain.stub_mass;
        let gear = [
            out.gear_force_x,
            out.gear_force_y - rigid * params.gravity,
            out.gear_torque,
        ];
        assert!(gear.iter().all(|g| g.abs() < WEIGHT_TOL), "gear {gear:?}");
        // Level deck, symmetric gear: the centre of mass is midway between
        // the contact points.
        let half_span = (out.feet[0].deck_coordinate - out.feet[1].deck_coordinate) / 2.0;
        assert!((out.stability_margin - half_span).abs() < 1e-12);
    }
}
