//! The pseudo-rigid-body chain of one leg (LANDING.md §1): where the joints
//! sit, how long and heavy the segments are, and the joints' springs and
//! dampers. Both legs share one chain (they are mirror images).
//!
//! With `l` the leg length, `EI` and `μ` the composite section's bending
//! stiffness and mass per length (`model::leg::Section`):
//!
//! ```text
//! PRB 3R (Su 2009):  s = l·(0.10, 0.45, 0.85),   k = (EI/l)·(3.51, 2.99, 2.58)
//! uniform (Hencky):  s_j = (j - ½) l/N,          k_j = N EI/l
//! segment j:         [s_j, s_{j+1}], s_{N+1} = l,  L_j = s_{j+1} - s_j,
//!                    mass μ L_j, centroid at its middle, inertia μ L_j³/12
//! root stub:         [0, s_1], welded to the fuselage
//! damping:           c_j = (2ζ/ω₁) k_j,   ω₁ = 3.5160 √(EI/(μ l⁴))
//! ```
//!
//! Su's constants are those of [`crate::design::prb3r::SU_2009`]: the joint
//! positions are the partial sums of its segment factors `γ₀..γ₂`. The
//! Hencky chain (H. Hencky, Der Eisenbau 11 (1920) 437-452) puts a spring
//! of the stiffness of a beam piece `l/N` at the middle of each piece; it
//! converges to the Euler-Bernoulli beam as `N` grows. `3.5160 = 1.8751²` is
//! the clamped-free beam's exact first eigenvalue (e.g. R. D. Blevins,
//! *Formulas for Natural Frequency and Mode Shape*, 1979, table 8-1).
//!
//! Convergence of the uniform chain with the default leg held at the root
//! (`tests/landing_statics.rs`): errors against the Euler-Bernoulli beam,
//! falling as 1/N² (a tip load alone gives exactly `-1/(4N²)` in the sag)
//!
//! ```text
//! N                      2         4        8        16       32
//! first frequency ω₁   +6.08 %   +1.45 %  +0.36 %  +0.090 % +0.023 %
//! static sag (g)      -11.1 %    -2.78 %  -0.69 %  -0.174 % -0.044 %
//! ```
//!
//! and the PRB 3R chain matches `design::prb3r` exactly and the elastica
//! within 2.22 % of the tip deflection for tip loads up to the yield moment.
//! In the default landing a uniform chain of N = 20 gives a peak foot force
//! 2.9 % above the PRB 3R chain's and the same stress ratio to 1 %.

use super::params::{ChainKind, ChainParams};
use crate::design::prb3r::SU_2009;
use crate::model::leg::Section;

/// `λ₁² = 1.87510407²`: `ω₁ = λ₁² √(EI/(μ l⁴))` of the clamped-free beam.
pub const CANTILEVER_FIRST_EIGENVALUE: f64 = 3.5160;

/// One leg's chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// `s_1 .. s_N` \[m\]: arc positions of the joints from the root.
    pub joint_positions: Vec<f64>,
    /// `L_1 .. L_N` \[m\]: segment lengths (segment j from joint j on).
    pub segment_lengths: Vec<f64>,
    /// `μ L_j` \[kg\].
    pub segment_masses: Vec<f64>,
    /// `μ L_j³/12` \[kg·m²\]: about each segment's centroid.
    pub segment_inertias: Vec<f64>,
    /// `k_j` \[N·m/rad\].
    pub stiffness: Vec<f64>,
    /// `c_j = (2ζ/ω₁) k_j` \[N·m·s/rad\].
    pub damping: Vec<f64>,
    /// `s_1` \[m\]: length of the root stub.
    pub stub_length: f64,
    /// `μ s_1` \[kg\].
    pub stub_mass: f64,
    /// `μ s_1³/12` \[kg·m²\].
    pub stub_inertia: f64,
    /// `ω₁` \[rad/s\]: the clamped beam's first frequency (without the foot).
    pub first_frequency: f64,
}

impl Chain {
    /// The chain of `params` for a leg of `section` with damping ratio `ζ`.
    pub fn new(params: &ChainParams, section: &Section, damping_ratio: f64) -> Self {
        let l = section.length;
        let ei = section.bending_stiffness;
        let (joint_positions, stiffness): (Vec<f64>, Vec<f64>) = match params.kind {
            ChainKind::Prb3R => {
                let g = SU_2009.segment_factors;
                let positions = [g[0], g[0] + g[1], g[0] + g[1] + g[2]].map(|f| f * l);
                let springs = SU_2009.spring_stiffnesses(ei, l);
                (positions.to_vec(), springs.to_vec())
            }
            ChainKind::Uniform => {
                let n = params.joints as usize;
                let nf = n as f64;
                (
                    (1..=n).map(|j| (j as f64 - 0.5) * l / nf).collect(),
                    vec![nf * ei / l; n],
                )
            }
        };
        let mu = section.mass_per_length;
        let segment_lengths: Vec<f64> = joint_positions
            .iter()
            .enumerate()
            .map(|(j, s)| joint_positions.get(j + 1).unwrap_or(&l) - s)
            .collect();
        let first_frequency = CANTILEVER_FIRST_EIGENVALUE * (ei / (mu * l.powi(4))).sqrt();
        let damping_factor = 2.0 * damping_ratio / first_frequency;
        let stub_length = joint_positions[0];
        Chain {
            segment_masses: segment_lengths.iter().map(|len| mu * len).collect(),
            segment_inertias: segment_lengths
                .iter()
                .map(|len| mu * len.powi(3) / 12.0)
                .collect(),
            damping: stiffness.iter().map(|k| damping_factor * k).collect(),
            joint_positions,
            segment_lengths,
            stiffness,
            stub_length,
            stub_mass: mu * stub_length,
            stub_inertia: mu * stub_length.powi(3) / 12.0,
            first_frequency,
        }
    }

    /// `N`, the number of joints.
    pub fn joints(&self) -> usize {
        self.joint_positions.len()
    }

    /// The bending moment at the clamp (`s = 0`) from the first two joint
    /// moments `m_1`, `m_2` (`None` with one joint): the line through them,
    /// evaluated at `s = 0`, which is exact for a tip load at rest while the
    /// stub and the first segment are aligned (the moment is then linear in
    /// `s`; at large deflection it errs by the stub's turn against the first
    /// segment, `s_1 |F| sin α_1`); with one joint, that joint's moment.
    ///
    /// ```text
    /// M_root = m_1 - (m_2 - m_1) s_1/(s_2 - s_1)
    /// ```
    pub fn root_moment(&self, first: f64, second: Option<f64>) -> f64 {
        match (second, self.joint_positions.as_slice()) {
            (Some(m2), [s1, s2, ..]) => first - (m2 - first) * s1 / (s2 - s1),
            _ => first,
        }
    }
}
