//! Shared helpers of the landing tests: scenario builders, a small
//! deterministic random generator, finite-difference linearization and a
//! static solver on the plant's own right-hand side.
#![allow(dead_code)] // each test binary uses what it needs

use flexgear::landing::params::ChainKind;
use flexgear::landing::{LandingParams, LandingPlant};
use flexgear::solver::stiff::StiffSystem;
use nalgebra::{DMatrix, DVector};

/// xorshift64* (Vigna 2016): reproducible pseudo-random numbers without a
/// dependency.
pub struct Random(u64);

impl Random {
    pub fn new(seed: u64) -> Self {
        Random(seed.max(1))
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        lo + (hi - lo) * (bits as f64 / (1u64 << 53) as f64)
    }
}

/// No damping of any kind, no friction, no control, no thrust.
pub fn conservative() -> LandingParams {
    let mut p = LandingParams::default();
    p.leg.damping_ratio = 0.0;
    p.contact.damping = 0.0;
    p.friction.static_coefficient = 0.0;
    p.friction.coulomb = 0.0;
    p.friction.sigma1 = 0.0;
    p.friction.sigma2 = 0.0;
    p.activation.enabled = false;
    p
}

/// A uniform Hencky chain of `joints` joints.
pub fn uniform(mut p: LandingParams, joints: i32) -> LandingParams {
    p.chain.kind = ChainKind::Uniform;
    p.chain.joints = joints;
    p
}

/// `∂f/∂y` by central differences, step `1e-7 (1 + |y_k|)`.
pub fn jacobian(plant: &mut LandingPlant, t: f64, y: &[f64]) -> DMatrix<f64> {
    let n = y.len();
    let mut out = DMatrix::zeros(n, n);
    let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
    let mut probe = y.to_vec();
    for k in 0..n {
        let h = 1e-7 * (1.0 + y[k].abs());
        probe[k] = y[k] + h;
        plant.rhs(t, &probe, &mut plus).unwrap();
        probe[k] = y[k] - h;
        plant.rhs(t, &probe, &mut minus).unwrap();
        probe[k] = y[k];
        for i in 0..n {
            out[(i, k)] = (plus[i] - minus[i]) / (2.0 * h);
        }
    }
    out
}

/// The generalized forces `Q` of the coordinates `free` at `y`.
fn generalized_forces(plant: &mut LandingPlant, y: &[f64], free: &[usize]) -> DVector<f64> {
    let q = plant.generalized_forces(0.0, y);
    DVector::from_iterator(free.len(), free.iter().map(|&k| q[k]))
}

/// Static equilibrium: Newton on `Q(q, q̇ = 0) = 0` over the coordinates
/// `free` (finite-difference Jacobian, least-squares steps so that a neutral
/// direction does not stop it; each step halved until the residual falls),
/// from `y`, until `|Q| < tolerance`. Returns
/// the state at rest.
pub fn rest(plant: &mut LandingPlant, y: &[f64], free: &[usize], tolerance: f64) -> Vec<f64> {
    let layout = plant.layout;
    let mut state = y.to_vec();
    state[layout.qd()].fill(0.0);
    for _ in 0..100 {
        let r = generalized_forces(plant, &state, free);
        if r.amax() < tolerance {
            return state;
        }
        let mut jac = DMatrix::zeros(free.len(), free.len());
        for (c, &k) in free.iter().enumerate() {
            let h = 1e-7 * (1.0 + state[k].abs());
            let mut probe = state.clone();
            probe[k] += h;
            let rp = generalized_forces(plant, &probe, free);
            probe[k] -= 2.0 * h;
            let rm = generalized_forces(plant, &probe, free);
            jac.set_column(c, &((rp - rm) / (2.0 * h)));
        }
        let step = jac.svd(true, true).solve(&(-&r), 1e-12).unwrap();
        // Backtracking: halve the step until the residual falls (contact
        // makes Q kinked where a foot lifts off).
        let mut scale = 1.0;
        state = loop {
            let mut trial = state.clone();
            for (c, &k) in free.iter().enumerate() {
                trial[k] += scale * step[c];
            }
            if generalized_forces(plant, &trial, free).norm() < r.norm() || scale < 1e-6 {
                break trial;
            }
            scale /= 2.0;
        };
    }
    panic!("no static equilibrium found");
}

/// The gear at rest on the level still deck at the origin (bristles
/// relaxed, so the feet have slid to where the legs' bending puts them):
/// Newton on all coordinates from the start pose lowered to 0.5 mm
/// penetration, until the generalized forces are below 1e-9 (N, N·m).
pub fn rest_on_deck(plant: &mut LandingPlant) -> Vec<f64> {
    /// Q at rest \[N, N·m\] (loads ~100).
    const STATIC_TOL: f64 = 1e-9;
    let mut y = plant.initial_state(0.0);
    y[1] -= plant.params.init.clearance + 5e-4;
    let free: Vec<usize> = (0..plant.layout.coordinates).collect();
    rest(plant, &y, &free, STATIC_TOL)
}
