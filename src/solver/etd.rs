//! A five-stage exponential Runge-Kutta method of stiff order four, with
//! step doubling (see the module documentation of [`crate::solver`] for the
//! choice and its sources).
//!
//! For `ż = A z + G(t, z)` with block-diagonal `A` and `G = (0, g)`, one
//! step of size `h` from `z` (M. Hochbruck and A. Ostermann, "Explicit
//! exponential Runge-Kutta methods for semilinear parabolic problems", SIAM J.
//! Numer. Anal. 43 (2005) 1069-1090, Eq. 5.19; also Acta Numerica 19 (2010),
//! Eq. 2.39). With `φ_j = φ_j(hA)`, `ψ_j = φ_j(hA/2)` and `G_i = G(t + c_i h, Z_i)`,
//! `c = (0, ½, ½, 1, ½)`:
//!
//! ```text
//! Z₂ = e^{hA/2} z + h ½ψ₁ G₁
//! Z₃ = e^{hA/2} z + h [(½ψ₁ - ψ₂) G₁ + ψ₂ G₂]
//! Z₄ = e^{hA}   z + h [(φ₁ - 2φ₂) G₁ + φ₂ (G₂ + G₃)]
//! Z₅ = e^{hA/2} z + h [(½ψ₁ - 2a₅₂ - a₅₄) G₁ + a₅₂ (G₂ + G₃) + a₅₄ G₄]
//!      a₅₂ = ½ψ₂ - φ₃ + ¼φ₂ - ½ψ₃,   a₅₄ = ¼ψ₂ - a₅₂
//! z⁺ = e^{hA}   z + h [(φ₁ - 3φ₂ + 4φ₃) G₁ + (4φ₃ - φ₂) G₄ + (4φ₂ - 8φ₃) G₅]
//! ```
//!
//! The classical fourth-order ETDRK4 of Cox and Matthews (2002) was tried
//! first: its stiff order is only two (Hochbruck and Ostermann 2005, §5), and
//! on this model the error of the quasi-static response of the stiff leg
//! modes to the controller torque kept its steps near 7 ms for the whole run.
//!
//! A double step of size `H` takes one step of `H` and two of `H/2` from the
//! same start (14 evaluations of `g`), estimates the error of the half steps
//! as `(z_half - z_full) / 15` and accepts `z_half` plus that estimate.

use super::control::{FAILED_SHRINK, MIN_SHRINK, SAFETY};
use super::phi::{phi_blocks, Block};
use super::{ModalOscillator, ModalSystem, SolverError, Stats, Tolerances};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Largest growth of the step after an accepted step.
const MAX_GROWTH: f64 = 5.0;
/// Order of the error estimate: the local error of a fourth-order step is `O(h⁵)`.
const ERROR_ORDER: f64 = 5.0;
/// `2^4 - 1`: the Richardson denominator of a fourth-order method.
const RICHARDSON: f64 = 15.0;
/// First step when nothing is remembered yet \[s\]; the controller corrects
/// it within a few steps.
const FIRST_STEP: f64 = 1e-3;
/// Steps shorter than this many ulps of the current time cannot advance it.
const MIN_STEP_ULPS: f64 = 16.0;
/// A step at most this fraction of the remembered step size is short: the
/// error controller has shown that steps this much longer meet the
/// tolerance, so a single step checked by the embedded estimate suffices
/// (see [`Integrator::advance`]).
const SHORT_STEP_FRACTION: f64 = 0.25;
/// Two step sizes closer than this many ulps of the current time are the
/// same step (see [`Integrator::advance`]).
const SAME_STEP_ULPS: f64 = 8.0;

/// Modal state `z = (η, η̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modal<const N: usize> {
    pub eta: SVector<f64, N>,
    pub rate: SVector<f64, N>,
}

impl<const N: usize> Modal<N> {
    fn propagate(&self, blocks: &[Block; N]) -> Self {
        let mut out = *self;
        for (k, block) in blocks.iter().enumerate() {
            let (x, y) = block.apply(self.eta[k], self.rate[k]);
            out.eta[k] = x;
            out.rate[k] = y;
        }
        out
    }

    /// `self += B (0, g)` for each mode.
    fn add_forced(&mut self, blocks: &[Block; N], g: &SVector<f64, N>) {
        for (k, block) in blocks.iter().enumerate() {
            let (x, y) = block.force_column();
            self.eta[k] += x * g[k];
            self.rate[k] += y * g[k];
        }
    }

    fn axpy(&self, alpha: f64, other: &Self) -> Self {
        Modal {
            eta: self.eta + other.eta * alpha,
            rate: self.rate + other.rate * alpha,
        }
    }
}

/// The matrix functions one step of size `h` needs, each already
/// multiplied by `h` where the formula has it.
#[derive(Clone, Copy, Debug)]
struct StepCoefficients<const N: usize> {
    /// Step size these belong to; NaN when the slot is empty.
    h: f64,
    half_exp: [Block; N],
    full_exp: [Block; N],
    a21: [Block; N],
    a31: [Block; N],
    a32: [Block; N],
    a41: [Block; N],
    a42: [Block; N],
    a51: [Block; N],
    a52: [Block; N],
    a54: [Block; N],
    b1: [Block; N],
    b4: [Block; N],
    b5: [Block; N],
}

impl<const N: usize> StepCoefficients<N> {
    fn empty() -> Self {
        let zero = [Block::default(); N];
        StepCoefficients {
            h: f64::NAN,
            half_exp: zero,
            full_exp: zero,
            a21: zero,
            a31: zero,
            a32: zero,
            a41: zero,
            a42: zero,
            a51: zero,
            a52: zero,
            a54: zero,
            b1: zero,
            b4: zero,
            b5: zero,
        }
    }

    fn compute(&mut self, oscillators: &[ModalOscillator; N], h: f64) {
        self.h = h;
        for (k, osc) in oscillators.iter().enumerate() {
            let [psi0, psi1, psi2, psi3] = phi_blocks(osc.omega_squared, osc.damping, 0.5 * h);
            let [phi0, phi1, phi2, phi3] = phi_blocks(osc.omega_squared, osc.damping, h);
            let a52 = Block::combine(&[
                (0.5 * h, &psi2),
                (-h, &phi3),
                (0.25 * h, &phi2),
                (-0.5 * h, &psi3),
            ]);
            let a54 = Block::combine(&[(0.25 * h, &psi2), (-1.0, &a52)]);
            self.half_exp[k] = psi0;
            self.full_exp[k] = phi0;
            self.a21[k] = psi1.scaled(0.5 * h);
            self.a31[k] = Block::combine(&[(0.5 * h, &psi1), (-h, &psi2)]);
            self.a32[k] = psi2.scaled(h);
            self.a41[k] = Block::combine(&[(h, &phi1), (-2.0 * h, &phi2)]);
            self.a42[k] = phi2.scaled(h);
            self.a51[k] = Block::combine(&[(0.5 * h, &psi1), (-2.0, &a52), (-1.0, &a54)]);
            self.a52[k] = a52;
            self.a54[k] = a54;
            self.b1[k] = Block::combine(&[(h, &phi1), (-3.0 * h, &phi2), (4.0 * h, &phi3)]);
            self.b4[k] = Block::combine(&[(-h, &phi2), (4.0 * h, &phi3)]);
            self.b5[k] = Block::combine(&[(4.0 * h, &phi2), (-8.0 * h, &phi3)]);
        }
    }
}

/// Coefficients for the two step sizes of a double step, kept between steps
/// (constant communication steps reuse them).
#[derive(Clone, Copy, Debug)]
struct CoefficientCache<const N: usize> {
    slots: [StepCoefficients<N>; 2],
}

impl<const N: usize> Default for CoefficientCache<N> {
    fn default() -> Self {
        CoefficientCache {
            slots: [StepCoefficients::empty(); 2],
        }
    }
}

impl<const N: usize> CoefficientCache<N> {
    /// Makes sure slot 0 holds step `h` and slot 1 step `h/2`.
    fn prepare(&mut self, oscillators: &[ModalOscillator; N], h: f64) {
        for (slot, size) in self.slots.iter_mut().zip([h, 0.5 * h]) {
            if slot.h.to_bits() != size.to_bits() {
                slot.compute(oscillators, size);
            }
        }
    }
}

/// The exponential integrator; see [`crate::solver`].
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Integrator<const N: usize> {
    /// Step-size memory: the size of the next double step \[s\].
    step: Option<f64>,
    /// The step size the last double step was computed with (see
    /// [`Integrator::advance`]); part of the state so that a restored
    /// integrator continues bit for bit.
    last_step: Option<f64>,
    stats: Stats,
    /// Derived from the step sizes alone; rebuilt on demand after
    /// deserialization, with bit-identical values.
    #[serde(skip)]
    cache: CoefficientCache<N>,
}

impl<const N: usize> Integrator<N> {
    /// An integrator with no step-size memory.
    pub fn new() -> Self {
        Self::default()
    }

    /// An integrator resumed from its step-size memory and counters (what
    /// [`Integrator::next_step`], [`Integrator::last_step`] and
    /// [`Integrator::stats`] returned).
    pub fn resume(step: Option<f64>, last_step: Option<f64>, stats: Stats) -> Self {
        Integrator {
            step,
            last_step,
            stats,
            cache: CoefficientCache::default(),
        }
    }

    /// Work counters so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The step size the next advance will try first, if any.
    pub fn next_step(&self) -> Option<f64> {
        self.step
    }

    /// The size of the last double step taken, if any.
    pub fn last_step(&self) -> Option<f64> {
        self.last_step
    }

    /// Advances `(t, z)` to exactly `end`.
    ///
    /// A step that differs from the last one by no more than the resolution
    /// of time itself (`SAME_STEP_ULPS` ulps of `t`) is taken as the last one,
    /// with its coefficients: a master stepping at a constant communication
    /// step gives `end - t` that differ in their last bits from step to step,
    /// and recomputing the matrix functions for each would cost more than the
    /// step. The state then advances by the remembered size while time lands
    /// exactly on `end`, a mismatch at the rounding level of `t`.
    ///
    /// A short step (at most `SHORT_STEP_FRACTION` of the remembered size, as
    /// when a master's communication steps are shorter than the integrator
    /// would take) is taken once, not doubled, and accepted when the
    /// difference between its result and its fourth stage (a second-order
    /// approximation at the same time, stiff order 2) is within the
    /// tolerance: that difference estimates the error of the lower-order
    /// stage, so it over-estimates the error of the accepted fourth-order
    /// result. Otherwise the step goes on as a double step, whose full step is
    /// that same single step.
    ///
    /// On error the state stays at the last accepted time, which `t` holds.
    pub fn advance<S: ModalSystem<N>>(
        &mut self,
        system: &S,
        tolerances: &Tolerances,
        t: &mut f64,
        z: &mut Modal<N>,
        end: f64,
    ) -> Result<(), SolverError<S::Error>> {
        self.advance_observed(system, tolerances, t, z, end, |_, _| {})
    }

    /// [`Integrator::advance`], calling `accepted(t, z)` after each accepted
    /// step with the state it ends at (the last one at `end`): what a caller
    /// checks between its own points, e.g. a limit the state may pass and
    /// leave again inside one long advance.
    pub fn advance_observed<S: ModalSystem<N>>(
        &mut self,
        system: &S,
        tolerances: &Tolerances,
        t: &mut f64,
        z: &mut Modal<N>,
        end: f64,
        mut accepted: impl FnMut(f64, &Modal<N>),
    ) -> Result<(), SolverError<S::Error>> {
        if !end.is_finite() || end < *t {
            return Err(SolverError::InvalidEndTime { t: *t, end });
        }
        let oscillators = system.oscillators();
        let mut h = self.step.unwrap_or(FIRST_STEP).min(tolerances.max_step);
        let mut start_forcing = None;
        let mut last_failure_non_finite = false;
        while *t < end {
            let remaining = end - *t;
            let (size, lands) = if remaining <= h {
                (remaining, true)
            } else if remaining < 2.0 * h {
                (0.5 * remaining, false)
            } else {
                (h, false)
            };
            if size < MIN_STEP_ULPS * f64::EPSILON * t.abs().max(1.0) {
                return Err(if last_failure_non_finite {
                    SolverError::NonFinite { t: *t }
                } else {
                    SolverError::StepSizeTooSmall { t: *t, h: size }
                });
            }
            let g0 = match start_forcing {
                Some(g) => g,
                None => {
                    let g = forcing(system, &mut self.stats, *t, z)?;
                    start_forcing = Some(g);
                    g
                }
            };
            let resolution = SAME_STEP_ULPS * f64::EPSILON * t.abs().max(end.abs());
            let size = match self.last_step {
                Some(last) if (size - last).abs() <= resolution => last,
                _ => size,
            };
            self.last_step = Some(size);
            self.cache.prepare(oscillators, size);
            let [full, half] = &self.cache.slots;
            let stats = &mut self.stats;
            let (coarse, coarse_stage) = step_once(system, stats, full, *t, z, &g0)?;
            if size <= SHORT_STEP_FRACTION * h {
                let estimate = coarse.axpy(-1.0, &coarse_stage);
                let norm = error_norm(system, tolerances, z, &coarse, &estimate);
                if norm.is_finite() && norm <= 1.0 {
                    stats.accepted_steps += 1;
                    stats.single_steps += 1;
                    *t = if lands { end } else { *t + size };
                    *z = coarse;
                    accepted(*t, z);
                    start_forcing = None;
                    last_failure_non_finite = false;
                    continue;
                }
            }
            let (middle, _) = step_once(system, stats, half, *t, z, &g0)?;
            let t_middle = *t + 0.5 * size;
            let g_middle = forcing(system, stats, t_middle, &middle)?;
            let (fine, _) = step_once(system, stats, half, t_middle, &middle, &g_middle)?;
            let error = fine.axpy(-1.0, &coarse);
            let error = Modal {
                eta: error.eta / RICHARDSON,
                rate: error.rate / RICHARDSON,
            };
            let candidate = fine.axpy(1.0, &error);
            let norm = error_norm(system, tolerances, z, &candidate, &error);
            if norm.is_finite() && norm <= 1.0 {
                self.stats.accepted_steps += 1;
                *t = if lands { end } else { *t + size };
                *z = candidate;
                accepted(*t, z);
                start_forcing = None;
                let growth = (SAFETY * norm.powf(-1.0 / ERROR_ORDER)).min(MAX_GROWTH);
                let proposal = size * growth.max(1.0);
                // A step shortened to land on `end` says nothing against the
                // remembered size.
                h = if size < h { h.max(proposal) } else { proposal };
                h = h.min(tolerances.max_step);
                last_failure_non_finite = false;
            } else {
                self.stats.rejected_steps += 1;
                last_failure_non_finite = !norm.is_finite();
                let shrink = if norm.is_finite() {
                    (SAFETY * norm.powf(-1.0 / ERROR_ORDER)).max(MIN_SHRINK)
                } else {
                    FAILED_SHRINK
                };
                h = size * shrink;
            }
        }
        self.step = Some(h);
        Ok(())
    }
}

/// `g(t, z)`, counted.
fn forcing<S: ModalSystem<N>, const N: usize>(
    system: &S,
    stats: &mut Stats,
    t: f64,
    z: &Modal<N>,
) -> Result<SVector<f64, N>, SolverError<S::Error>> {
    stats.forcing_evaluations += 1;
    system
        .forcing(t, &z.eta, &z.rate)
        .map_err(|source| SolverError::System { t, source })
}

/// One step of size `c.h` from `(t, z)` with `g1 = g(t, z)`: the result and
/// the fourth stage `Z₄`, a lower-order approximation at the same time.
fn step_once<S: ModalSystem<N>, const N: usize>(
    system: &S,
    stats: &mut Stats,
    c: &StepCoefficients<N>,
    t: f64,
    z: &Modal<N>,
    g1: &SVector<f64, N>,
) -> Result<(Modal<N>, Modal<N>), SolverError<S::Error>> {
    let h = c.h;
    let z_half = z.propagate(&c.half_exp);
    let z_full = z.propagate(&c.full_exp);

    let mut z2 = z_half;
    z2.add_forced(&c.a21, g1);
    let g2 = forcing(system, stats, t + 0.5 * h, &z2)?;

    let mut z3 = z_half;
    z3.add_forced(&c.a31, g1);
    z3.add_forced(&c.a32, &g2);
    let g3 = forcing(system, stats, t + 0.5 * h, &z3)?;

    let mut z4 = z_full;
    z4.add_forced(&c.a41, g1);
    z4.add_forced(&c.a42, &(g2 + g3));
    let g4 = forcing(system, stats, t + h, &z4)?;

    let mut z5 = z_half;
    z5.add_forced(&c.a51, g1);
    z5.add_forced(&c.a52, &(g2 + g3));
    z5.add_forced(&c.a54, &g4);
    let g5 = forcing(system, stats, t + 0.5 * h, &z5)?;

    let mut next = z_full;
    next.add_forced(&c.b1, g1);
    next.add_forced(&c.b4, &g4);
    next.add_forced(&c.b5, &g5);
    Ok((next, z4))
}

/// Weighted RMS norm of the error in physical coordinates (HNW I, Eq. 4.11):
/// `sc_i = atol + rtol · max(|y_old,i|, |y_new,i|)`.
fn error_norm<S: ModalSystem<N>, const N: usize>(
    system: &S,
    tolerances: &Tolerances,
    old: &Modal<N>,
    new: &Modal<N>,
    error: &Modal<N>,
) -> f64 {
    let pairs = [
        (old.eta, new.eta, error.eta),
        (old.rate, new.rate, error.rate),
    ];
    let mut sum = 0.0;
    for (old, new, err) in pairs {
        let (old, new, err) = (
            system.to_physical(&old),
            system.to_physical(&new),
            system.to_physical(&err),
        );
        for i in 0..N {
            let scale = tolerances.absolute + tolerances.relative * old[i].abs().max(new[i].abs());
            sum += (err[i] / scale).powi(2);
        }
    }
    (sum / (2 * N) as f64).sqrt()
}
