//! The clamped leg: Ritz frequencies from simulated free vibration, the static
//! sag under gravity, and the derived figures of docs/MODEL.md §8.

mod common;

use flexgear::model::Params;
use flexgear::simulation::Simulation;
use nalgebra::{Matrix2, SymmetricEigen, Vector2};

/// Composite `E I_c / (μ l⁴)` for the given legs, from docs/MODEL.md §1.
fn frequency_scale(p: &Params) -> f64 {
    let l = &p.leg;
    let n = f64::from(l.links);
    let ei = l.youngs_modulus * n * l.width * l.thickness.powi(3) / 12.0;
    let mu = l.density * n * l.width * l.thickness;
    (ei / (mu * l.length.powi(4))).sqrt()
}

/// The Ritz mode shapes of the clamped leg (`K φ = ω² m φ`), written out from
/// docs/MODEL.md §3 independently of the library.
fn ritz_modes() -> [Vector2<f64>; 2] {
    let m = Matrix2::new(1.0 / 5.0, 1.0 / 6.0, 1.0 / 6.0, 1.0 / 7.0);
    let k = Matrix2::new(4.0, 6.0, 6.0, 12.0);
    let chol = m.cholesky().unwrap();
    let l_inv = chol.l().try_inverse().unwrap();
    let eig = SymmetricEigen::new(l_inv * k * l_inv.transpose());
    let mut modes: [(f64, Vector2<f64>); 2] = [0, 1].map(|i| {
        (
            eig.eigenvalues[i],
            l_inv.transpose() * eig.eigenvectors.column(i),
        )
    });
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    modes.map(|(_, v)| v)
}

/// Period of the right leg's tip deflection from the mean spacing of its
/// upward zero crossings (linear interpolation between samples).
fn measured_frequency(p: Params, stop: f64, samples: usize) -> f64 {
    let mut sim = Simulation::new(p, 0.0).unwrap();
    let dt = stop / samples as f64;
    let mut crossings = Vec::new();
    let mut previous = sim.outputs().unwrap().legs[0].tip_deflection;
    for k in 1..=samples {
        sim.advance_to(k as f64 * dt).unwrap();
        let now = sim.outputs().unwrap().legs[0].tip_deflection;
        if previous < 0.0 && now >= 0.0 {
            crossings.push((k as f64 - 1.0 + previous / (previous - now)) * dt);
        }
        previous = now;
    }
    let periods = (crossings.len() - 1) as f64;
    std::f64::consts::TAU * periods / (crossings.last().unwrap() - crossings[0])
}

/// A leg released from mode shape `shape` (scaled to `amplitude` m at the
/// tip) with the roll held, no gravity and no damping.
fn free_vibration(shape: Vector2<f64>, amplitude: f64) -> Params {
    let mut p = common::uncontrolled();
    p.hold_roll = true;
    p.gravity = 0.0;
    p.leg.damping_ratio = 0.0;
    p.solver.relative_tolerance = 1e-11;
    p.solver.absolute_tolerance = 1e-15;
    let q = shape * (amplitude / (shape.x + shape.y));
    p.init.leg_r = [q.x, q.y];
    p.init.leg_l = [q.x, q.y];
    p
}

/// The exact Ritz coefficients `ω_k l² √(μ / E I_c)`: the square roots of
/// the roots of `det(K̂ - λ m̂) = 0` with the nondimensional matrices of
/// docs/MODEL.md §3, `K̂ = [[4, 6], [6, 12]]`, `m̂ = [[1/5, 1/6], [1/6, 1/7]]`.
fn ritz_coefficients() -> [f64; 2] {
    // det = (4 - λ/5)(12 - λ/7) - (6 - λ/6)² = a λ² + b λ + c.
    let a: f64 = 1.0 / 35.0 - 1.0 / 36.0;
    let b: f64 = -(4.0 / 7.0 + 12.0 / 5.0) + 2.0;
    let c: f64 = 48.0 - 36.0;
    let root = (b * b - 4.0 * a * c).sqrt();
    [
        ((-b - root) / (2.0 * a)).sqrt(),
        ((-b + root) / (2.0 * a)).sqrt(),
    ]
}

/// The zero-crossing estimate over tens of periods with 40+ samples per
/// period resolves the frequency to better than this.
const MEASURED_FREQUENCY: f64 = 1e-6;

/// docs/MODEL.md §5 quotes the coefficients as 3.5327 and 34.80; the exact values
/// are 3.53273 and 34.8069, so 34.80 is truncated, not rounded: the quoted
/// digits are checked to within one unit of their last place.
const QUOTED_LAST_DIGIT: [f64; 2] = [1e-4, 1e-2];

#[test]
fn ritz_coefficients_agree_with_the_quoted_values() {
    let exact = ritz_coefficients();
    for (i, quoted) in [3.5327, 34.80].iter().enumerate() {
        assert!(
            (exact[i] - quoted).abs() < QUOTED_LAST_DIGIT[i],
            "coefficient {} exact {} quoted {quoted}",
            i + 1,
            exact[i]
        );
    }
}

#[test]
fn first_leg_mode_vibrates_at_the_ritz_frequency() {
    let p = free_vibration(ritz_modes()[0], 1e-3);
    let omega = measured_frequency(p, 0.5, 20_000);
    let expected = ritz_coefficients()[0] * frequency_scale(&p);
    assert!(
        ((omega - expected) / expected).abs() < MEASURED_FREQUENCY,
        "ω₁ measured {omega}, Ritz {expected}"
    );
}

#[test]
fn second_leg_mode_vibrates_at_the_ritz_frequency() {
    let p = free_vibration(ritz_modes()[1], 1e-4);
    let omega = measured_frequency(p, 0.05, 20_000);
    let expected = ritz_coefficients()[1] * frequency_scale(&p);
    assert!(
        ((omega - expected) / expected).abs() < MEASURED_FREQUENCY,
        "ω₂ measured {omega}, Ritz {expected}"
    );
}

#[test]
fn ritz_frequencies_of_the_plant_match_the_closed_form() {
    let p = Params::default();
    let plant = flexgear::model::Plant::new(&p).unwrap();
    let scale = frequency_scale(&p);
    for (i, c) in ritz_coefficients().iter().enumerate() {
        let expected = c * scale;
        let got = plant.leg_frequencies[i];
        // Two evaluations of the same closed form differ by rounding only.
        assert!(
            ((got - expected) / expected).abs() < 1e-12,
            "ω{} {got} vs {expected}",
            i + 1
        );
    }
}

/// Static sag reached after the transient has decayed (heavy damping): the
/// transient is below e^-40 of its start, so rounding dominates.
const SAG_RELATIVE: f64 = 1e-9;

#[test]
fn static_sag_under_gravity_is_the_ritz_static_solution() {
    for roll in [0.0, 0.4] {
        let mut p = common::uncontrolled();
        p.hold_roll = true;
        p.init.roll = roll;
        p.init.leg_r = [0.0; 2];
        p.init.leg_l = [0.0; 2];
        p.leg.damping_ratio = 0.5;
        p.solver.relative_tolerance = 1e-10;
        p.solver.absolute_tolerance = 1e-14;
        let mut sim = Simulation::new(p, 0.0).unwrap();
        sim.advance_to(1.0).unwrap();
        let q = sim.state().q;
        // K q = -g (ŷ·A(θ) n) s for each leg, from docs/MODEL.md §3-§5.
        let l = &p.leg;
        let n = f64::from(l.links);
        let ei = l.youngs_modulus * n * l.width * l.thickness.powi(3) / 12.0;
        let mu = l.density * n * l.width * l.thickness;
        let k = (ei / l.length.powi(3)) * Matrix2::new(4.0, 6.0, 6.0, 12.0);
        let s = mu * l.length * Vector2::new(1.0 / 3.0, 1.0 / 4.0);
        for (leg, normal) in [(0, Vector2::new(0.0, 1.0)), (1, Vector2::new(0.0, -1.0))] {
            // ŷ·A(θ) n = sin θ n_x + cos θ n_y.
            let y_of_normal = roll.sin() * normal.x + roll.cos() * normal.y;
            let expected = k.lu().solve(&(-p.gravity * y_of_normal * s)).unwrap();
            let got = Vector2::new(q[1 + 2 * leg], q[2 + 2 * leg]);
            assert!(
                (got - expected).norm() < SAG_RELATIVE * expected.norm().max(1e-300) + 1e-18,
                "roll {roll} leg {leg}: {got:?} vs {expected:?}"
            );
        }
        // Held up to the rounding of the modal transform.
        assert!(
            (q[0] - roll).abs() <= 4.0 * f64::EPSILON,
            "the held roll moved to {}",
            q[0]
        );
    }
}

#[test]
fn derived_figures_of_the_defaults() {
    let p = Params::default();
    let sim = Simulation::new(p, 0.0).unwrap();
    let plant = sim.plant();
    // docs/MODEL.md §8 quotes each figure to the digits compared here.
    assert!(
        (plant.gear_inertia - 0.24448083).abs() < 0.5e-8,
        "J {}",
        plant.gear_inertia
    );
    assert!(
        (plant.leg_frequencies[0] - 198.385).abs() < 0.5e-3,
        "ω₁ {}",
        plant.leg_frequencies[0]
    );
    assert!(
        (plant.leg_frequencies[0] / std::f64::consts::TAU - 31.574).abs() < 0.5e-3,
        "f₁ {}",
        plant.leg_frequencies[0] / std::f64::consts::TAU
    );
    assert!(
        (plant.leg_frequencies[1] - 1954.63).abs() < 0.5e-2,
        "ω₂ {}",
        plant.leg_frequencies[1]
    );
    let o = sim.outputs().unwrap();
    for leg in &o.legs {
        assert!(
            (leg.root_stress - 34.2e6).abs() < 0.05e6,
            "σ {}",
            leg.root_stress
        );
        assert!(
            (leg.stress_ratio - 0.0292).abs() < 0.00005,
            "ratio {}",
            leg.stress_ratio
        );
    }
    // Both tips 5 mm up: +δ along the right leg's normal (up), -δ along the
    // left leg's (down).
    assert!(
        (o.legs[0].tip_deflection - 0.005).abs() < 1e-15,
        "δ_R {}",
        o.legs[0].tip_deflection
    );
    assert!(
        (o.legs[1].tip_deflection + 0.005).abs() < 1e-15,
        "δ_L {}",
        o.legs[1].tip_deflection
    );
}
