//! The RODAS4 integrator: stepping, error control and step-size selection
//! (the method and the choice are in [`crate::solver::stiff`], the
//! coefficients in `tableau.rs`).

use super::iteration::IterationMatrix;
use super::tableau::{A, ALPHA, C, DENSE, GAMMA, GAMMA_SUM, M, STAGES};
use super::{AcceptedStep, StiffSystem};
use crate::dense::{all_finite, axpy};
use crate::solver::control::{FAILED_SHRINK, MIN_SHRINK, SAFETY};
use crate::solver::{SolverError, Tolerances};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Largest growth of the step after an accepted one (the default of
/// Hairer's `rodas.f`).
const MAX_GROWTH: f64 = 6.0;
/// Smallest factor after an accepted step (the default of `rodas.f`).
const MIN_ACCEPTED_FACTOR: f64 = 0.2;
/// Smallest shrink after repeated rejections at the same point, when the
/// observed order of the error can call for more (see
/// [`Rodas4::advance_to`]).
const MIN_REPEATED_SHRINK: f64 = 0.05;
/// Exponent of the error estimate in `h`: the embedded solution has order 3,
/// so `‖u₆‖ = O(h⁴)`.
const ERROR_EXPONENT: f64 = 4.0;
/// Smallest observed exponent the repeated-rejection rule will use: a step
/// across a jump of `f` has an error `O(h)`.
const MIN_OBSERVED_EXPONENT: f64 = 1.0;
/// Floor of a remembered error in the predictive controller, so that one
/// step of tiny error does not make the next growth explode (the value of
/// `rodas.f`).
const MIN_REMEMBERED_ERROR: f64 = 1e-2;
/// Floor of the current error in the controller's powers (an error of
/// exactly 0 would give an infinite factor; the growth limit applies anyway).
const MIN_ERROR: f64 = 1e-10;
/// A step may be stretched by this factor to land on the end time, so that a
/// remainder a little longer than the step is not split in two.
const LANDING_STRETCH: f64 = 1.1;
/// Steps shorter than this many ulps of the current time (with time
/// measured in units of at least 1 s) cannot advance it reliably.
const MIN_STEP_ULPS: f64 = 16.0;
/// First step guess `FIRST_STEP_FRACTION · ‖y‖/‖f‖` (HNW I §II.4, "starting
/// step size", step b): a 1 % relative change.
const FIRST_STEP_FRACTION: f64 = 0.01;
/// Below these weighted norms of `y` or `f` the guess above means nothing,
/// and [`FALLBACK_FIRST_STEP`] is used (HNW I §II.4).
const FIRST_STEP_NORM_FLOOR: f64 = 1e-5;
/// First step when the guess above means nothing \[s\] (HNW I §II.4).
const FALLBACK_FIRST_STEP: f64 = 1e-6;

/// Work counters, cumulative over the integrator's life (or since the
/// [`StepMemory`] they came with).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct StiffStats {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps (error too large, result not finite, or singular
    /// iteration matrix).
    pub rejected_steps: u64,
    /// Evaluations of the right-hand side, including those of finite
    /// differences.
    pub rhs_evaluations: u64,
    /// Jacobians formed (by [`StiffSystem::jacobian`] or by finite
    /// differences): one per accepted step, plus one per advance.
    pub jacobian_evaluations: u64,
    /// Jacobians formed by finite differences (counted in
    /// `jacobian_evaluations` too; each costs `n` right-hand sides, less the
    /// [`StiffSystem::quadrature_states`]).
    pub finite_difference_jacobians: u64,
    /// LU factorizations of `I/(hγ) − J`: one per step attempt.
    pub lu_factorizations: u64,
}

/// What the controller remembers of the last accepted step, for the
/// predictive controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreviousStep {
    /// Its size \[s\].
    pub size: f64,
    /// Its weighted error norm (floored at 1e-2).
    pub error: f64,
}

/// Everything an integrator carries from one advance to the next: a plain
/// value, so that an FMU can save it with its state (`fmi2GetFMUstate`,
/// serialization) and a restored integrator continues bit for bit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StepMemory {
    /// The step size the next advance tries first (`None`: not known yet;
    /// the first advance guesses it).
    pub next_step: Option<f64>,
    /// The last accepted step, for the predictive controller.
    pub previous: Option<PreviousStep>,
    /// Work so far.
    pub stats: StiffStats,
}

/// An accepted step and its dense output as a plain value
/// ([`Rodas4::save_last_step`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SavedStep {
    /// Start and end of the step \[s\].
    pub t_start: f64,
    pub t: f64,
    /// The state at both ends.
    pub y_start: Vec<f64>,
    pub y: Vec<f64>,
    /// `w₁`, `w₂` of the continuous extension.
    pub dense: [Vec<f64>; 2],
}

/// A [`SavedStep`] that does not fit the integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MalformedStep;

impl fmt::Display for MalformedStep {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "saved step does not fit the integrator (lengths or times)"
        )
    }
}

impl std::error::Error for MalformedStep {}

/// Tolerances the integrator cannot work with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvalidTolerances(pub Tolerances);

impl fmt::Display for InvalidTolerances {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = self.0;
        write!(
            f,
            "tolerances need relative > 0, absolute > 0 (finite) and max_step > 0, got \
             relative = {:e}, absolute = {:e}, max_step = {:e}",
            t.relative, t.absolute, t.max_step
        )
    }
}

impl std::error::Error for InvalidTolerances {}

/// Work buffers, allocated once by [`Rodas4::new`].
#[derive(Clone, Debug)]
struct Work {
    /// `f(t₀, y₀)`.
    f0: Vec<f64>,
    /// `∂f/∂t(t₀, y₀)`.
    ft: Vec<f64>,
    /// `∂f/∂y(t₀, y₀)`, row-major.
    jacobian: Vec<f64>,
    /// `f0`, `ft` and `jacobian` belong to the current `(t, y)`.
    point_valid: bool,
    /// A stage's argument (also the perturbed state of finite differences).
    argument: Vec<f64>,
    /// A stage's right-hand side, solved in place into `u`.
    rhs: Vec<f64>,
    /// The stages `u_1..u_6`, `n` each.
    stages: Vec<f64>,
    /// The candidate `y₁`.
    candidate: Vec<f64>,
    /// The tolerances per component.
    scales: Scales,
    /// `I/(hγ) − J` and its factors.
    iteration: IterationMatrix,
    /// The last accepted step: its start, end, and dense-output vectors.
    step_start: Vec<f64>,
    step_end: Vec<f64>,
    dense: [Vec<f64>; 2],
    step_times: Option<(f64, f64)>,
}

/// Where [`Rodas4::advance_to`] stops; a plain `f64` end time converts to
/// [`Stop::At`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// Exactly at this time: the last step is shortened to land on it.
    At(f64),
    /// At the end of the first step that reaches or passes this time, with
    /// the steps the error control chooses (none shortened to land). The
    /// last step and its dense output are then [`Rodas4::last_step`], from
    /// which the state at the time is interpolated (order 3, within the
    /// tolerance): a master that steps an unchanged system in short
    /// communication steps gets them for the price of the natural steps.
    Past(f64),
}

impl From<f64> for Stop {
    fn from(end: f64) -> Self {
        Stop::At(end)
    }
}

/// Outcome of one step attempt.
enum Attempt {
    /// The weighted error norm (NaN or infinite if the result is not
    /// finite).
    Estimated(f64),
    /// `I/(hγ) − J` is singular at this step size.
    Singular,
}

/// The RODAS4 integrator for a [`StiffSystem`] of a fixed dimension; see
/// [`crate::solver::stiff`].
#[derive(Clone, Debug)]
pub struct Rodas4 {
    n: usize,
    tolerances: Tolerances,
    memory: StepMemory,
    work: Work,
}

impl Rodas4 {
    /// An integrator for systems of `dimension` states, with every work
    /// buffer allocated here (nothing is allocated while stepping).
    ///
    /// `tolerances.relative` and `.absolute` must be positive and finite,
    /// `.max_step` positive (it may be infinite).
    pub fn new(dimension: usize, tolerances: Tolerances) -> Result<Self, InvalidTolerances> {
        validate(tolerances)?;
        let n = dimension;
        Ok(Rodas4 {
            n,
            tolerances,
            memory: StepMemory::default(),
            work: Work {
                f0: vec![0.0; n],
                ft: vec![0.0; n],
                jacobian: vec![0.0; n * n],
                point_valid: false,
                argument: vec![0.0; n],
                rhs: vec![0.0; n],
                stages: vec![0.0; STAGES * n],
                candidate: vec![0.0; n],
                scales: Scales {
                    absolute: vec![0.0; n],
                    relative: vec![0.0; n],
                },
                iteration: IterationMatrix::new(n),
                step_start: vec![0.0; n],
                step_end: vec![0.0; n],
                dense: [vec![0.0; n], vec![0.0; n]],
                step_times: None,
            },
        })
    }

    /// The number of states.
    pub fn dimension(&self) -> usize {
        self.n
    }

    /// The error-control settings.
    pub fn tolerances(&self) -> Tolerances {
        self.tolerances
    }

    /// Changes the error-control settings (the step-size memory is kept;
    /// the controller adapts within a few steps).
    pub fn set_tolerances(&mut self, tolerances: Tolerances) -> Result<(), InvalidTolerances> {
        validate(tolerances)?;
        self.tolerances = tolerances;
        Ok(())
    }

    /// Work counters so far.
    pub fn stats(&self) -> StiffStats {
        self.memory.stats
    }

    /// What this integrator carries between advances (see [`StepMemory`]).
    pub fn memory(&self) -> StepMemory {
        self.memory
    }

    /// Continues from a saved [`StepMemory`]: the next advance from the
    /// same `(t, y)` computes bit for bit what the saved integrator would
    /// have. Forgets the last step's dense output.
    pub fn restore(&mut self, memory: StepMemory) {
        self.memory = memory;
        self.work.step_times = None;
        self.work.point_valid = false;
    }

    /// The last accepted step with its dense output, if there was one since
    /// construction or [`Rodas4::restore`].
    pub fn last_step(&self) -> Option<AcceptedStep<'_>> {
        let (start, end) = self.work.step_times?;
        Some(self.work.accepted_step(start, end))
    }

    /// The last accepted step as a plain value, to save with a state that
    /// interpolates in it (after an advance to [`Stop::Past`]).
    pub fn save_last_step(&self) -> Option<SavedStep> {
        let (t_start, t) = self.work.step_times?;
        Some(SavedStep {
            t_start,
            t,
            y_start: self.work.step_start.clone(),
            y: self.work.step_end.clone(),
            dense: self.work.dense.clone(),
        })
    }

    /// Makes `step` the last accepted step again (after
    /// [`Rodas4::restore`], which forgets it).
    ///
    /// # Errors
    ///
    /// If a vector of `step` is not [`Rodas4::dimension`] long or its
    /// times are not an increasing finite pair (a corrupted saved state).
    pub fn restore_last_step(&mut self, step: &SavedStep) -> Result<(), MalformedStep> {
        let n = self.n;
        let lengths_fit = [&step.y_start, &step.y, &step.dense[0], &step.dense[1]]
            .iter()
            .all(|v| v.len() == n);
        let times_fit = step.t_start.is_finite() && step.t.is_finite() && step.t > step.t_start;
        if !(lengths_fit && times_fit) {
            return Err(MalformedStep);
        }
        let work = &mut self.work;
        work.step_start.copy_from_slice(&step.y_start);
        work.step_end.copy_from_slice(&step.y);
        for (w, d) in work.dense.iter_mut().zip(&step.dense) {
            w.copy_from_slice(d);
        }
        work.step_times = Some((step.t_start, step.t));
        Ok(())
    }

    /// Advances `(t, y)` with error control to `stop`: exactly to an end
    /// time (a plain `f64`, [`Stop::At`]), or through the first step that
    /// reaches it ([`Stop::Past`]).
    ///
    /// At an end time the last step lands on `end` (`*t == end` on
    /// return), never beyond it: a remainder up to `LANDING_STRETCH` = 1.1 steps (and at most
    /// `max_step`) is taken in one step, one of up to two steps is split
    /// into two equal halves, so the last step is never tiny. The step size
    /// is remembered across calls (a step shortened to land does not shrink
    /// the memory).
    ///
    /// Each step: `f`, `∂f/∂y` and `∂f/∂t` at the step's start (from
    /// [`StiffSystem::jacobian`] and [`StiffSystem::time_derivative`] or by
    /// forward differences), one LU factorization of `I/(hγ) − J`, six
    /// solves and five more right-hand sides; after a rejection only the LU
    /// and the stages are redone. [`StiffSystem::accepted_step`] is called
    /// after every accepted step.
    ///
    /// Step-size control, with `err` the weighted RMS norm of `u₆`
    /// (`sc_i = atol_i + rtol_i · max(|y₀,i|, |y₁,i|)`, HNW I Eq. 4.11, the
    /// tolerances times the system's per-component factors) and a step
    /// accepted when `err ≤ 1`:
    /// - accepted: `h_new = h · clamp(min(q₁, q₂), 0.2, 6)`,
    ///   `q₁ = 0.9 err^(-1/4)` (HNW I Eq. 4.13) and the predictive
    ///   (Gustafsson) factor `q₂ = q₁ (h/h_prev)(err_prev/err)^(1/4)` (K.
    ///   Gustafsson, "Control-theoretic techniques for stepsize selection in
    ///   implicit Runge-Kutta methods", ACM TOMS 20 (1994) 496-517; HW II
    ///   §IV.8), not above 1 right after a rejection, and at most
    ///   `max_step`;
    /// - rejected: `h_new = h · max(0.9 err^(-1/p), floor)`. On a first
    ///   rejection `p = 4` and the floor 0.2. After a further rejection at
    ///   the same point the exponent is the one observed from the last two
    ///   attempts, `p = ln(err₁/err₂)/ln(h₁/h₂)` clamped to `[1, 4]`, and
    ///   the floor 0.05: a step across a kink of `f` (contact onset,
    ///   stick-slip) has an error `O(h²)`, not `O(h⁴)`, and the nominal rule
    ///   would need many rejections to get below it;
    /// - a result that is not finite, or a singular iteration matrix:
    ///   `h_new = h/4`.
    ///
    /// # Errors
    ///
    /// On error `(t, y)` hold the last accepted state.
    /// - [`SolverError::InvalidEndTime`]: `end` not finite or before `t`;
    /// - [`SolverError::NonFinite`]: `y`, `f`, or the Jacobian at the
    ///   current state are not finite, or the step size fell to the
    ///   resolution of time while the results stayed non-finite;
    /// - [`SolverError::StepSizeTooSmall`]: the step size fell below
    ///   `MIN_STEP_ULPS` = 16 ulps of `max(|t|, 1 s)`;
    /// - [`SolverError::System`]: the system failed (also from its
    ///   `accepted_step`, after `(t, y)` moved to that step's end).
    ///
    /// # Panics
    ///
    /// If `y.len()` or `system.dimension()` differs from
    /// [`Rodas4::dimension`].
    pub fn advance_to<S: StiffSystem>(
        &mut self,
        system: &mut S,
        t: &mut f64,
        y: &mut [f64],
        stop: impl Into<Stop>,
    ) -> Result<(), SolverError<S::Error>> {
        let stop = stop.into();
        let (Stop::At(end) | Stop::Past(end)) = stop;
        self.check_dimensions(system, y);
        if !end.is_finite() || end < *t {
            return Err(SolverError::InvalidEndTime { t: *t, end });
        }
        if end == *t {
            return Ok(());
        }
        self.prepare(system);
        self.evaluate_point(system, *t, y)?;
        // A remembered step that is not a positive finite number (a
        // corrupted saved memory) is as good as none.
        let mut h = match self.memory.next_step {
            Some(h) if h > 0.0 && h.is_finite() => h,
            _ => self.first_step(y),
        }
        .min(self.tolerances.max_step);
        // The last rejected attempt at the current point: size and error
        // (NaN when it failed without an estimate).
        let mut rejected: Option<(f64, f64)> = None;
        while *t < end {
            if !self.work.point_valid {
                self.evaluate_point(system, *t, y)?;
            }
            let remaining = end - *t;
            let longest = (LANDING_STRETCH * h).min(self.tolerances.max_step);
            let (size, lands) = match stop {
                Stop::Past(_) => (h, false),
                Stop::At(_) if remaining <= longest => (remaining, true),
                Stop::At(_) if remaining < 2.0 * h => (0.5 * remaining, false),
                Stop::At(_) => (h, false),
            };
            if !lands && size < MIN_STEP_ULPS * f64::EPSILON * t.abs().max(1.0) {
                return Err(match rejected {
                    Some((_, e)) if !e.is_finite() => SolverError::NonFinite { t: *t },
                    _ => SolverError::StepSizeTooSmall { t: *t, h: size },
                });
            }
            let error = match self.attempt(system, *t, y, size)? {
                Attempt::Estimated(e) if e.is_finite() => e,
                Attempt::Estimated(_) | Attempt::Singular => f64::NAN,
            };
            if error <= 1.0 {
                let t_start = *t;
                *t = if lands { end } else { *t + size };
                self.accept(y, t_start, *t);
                let proposal = size * self.accepted_factor(size, error, rejected.is_some());
                // A step shortened to land says nothing against the
                // remembered size.
                h = if size < h { h.max(proposal) } else { proposal };
                h = h.min(self.tolerances.max_step);
                rejected = None;
                system
                    .accepted_step(&self.work.accepted_step(t_start, *t))
                    .map_err(|source| SolverError::System { t: *t, source })?;
            } else {
                self.memory.stats.rejected_steps += 1;
                h = size * rejection_factor(size, error, rejected);
                rejected = Some((size, error));
            }
        }
        self.memory.next_step = Some(h);
        Ok(())
    }

    /// One step of exactly `h` from `(t, y)`, without error control: for
    /// convergence studies and fixed-step use. Returns the weighted error
    /// norm of the embedded estimate (as [`Rodas4::advance_to`] would judge
    /// it), or `None` if `I/(hγ) − J` is singular at this `h` (then `(t, y)`
    /// are unchanged). Does not touch the step-size memory; counts in the
    /// statistics; calls [`StiffSystem::accepted_step`].
    ///
    /// # Errors
    ///
    /// [`SolverError::NonFinite`] if the state, `f` or the Jacobian at
    /// `(t, y)` or the result are not finite (then `(t, y)` are
    /// unchanged), [`SolverError::System`] if the system failed.
    ///
    /// # Panics
    ///
    /// As [`Rodas4::advance_to`], and if `h` is not positive and finite.
    pub fn step<S: StiffSystem>(
        &mut self,
        system: &mut S,
        t: &mut f64,
        y: &mut [f64],
        h: f64,
    ) -> Result<Option<f64>, SolverError<S::Error>> {
        self.check_dimensions(system, y);
        assert!(
            h > 0.0 && h.is_finite(),
            "step size {h} is not positive and finite"
        );
        self.prepare(system);
        self.evaluate_point(system, *t, y)?;
        let error = match self.attempt(system, *t, y, h)? {
            Attempt::Singular => return Ok(None),
            Attempt::Estimated(e) if !e.is_finite() => {
                return Err(SolverError::NonFinite { t: *t });
            }
            Attempt::Estimated(e) => e,
        };
        let t_start = *t;
        *t += h;
        self.accept(y, t_start, *t);
        system
            .accepted_step(&self.work.accepted_step(t_start, *t))
            .map_err(|source| SolverError::System { t: *t, source })?;
        Ok(Some(error))
    }

    fn check_dimensions<S: StiffSystem>(&self, system: &S, y: &[f64]) {
        assert_eq!(system.dimension(), self.n, "system dimension");
        assert_eq!(y.len(), self.n, "state length");
    }

    /// Per-advance setup: the tolerances per component; `f` and the
    /// Jacobians are re-evaluated (the caller may have changed the state or
    /// the system's inputs since the last call).
    fn prepare<S: StiffSystem>(&mut self, system: &S) {
        self.work.iteration.adopt_structure(system);
        let scales = &mut self.work.scales;
        system.absolute_tolerance_factors(&mut scales.absolute);
        system.relative_tolerance_factors(&mut scales.relative);
        for (a, r) in scales.absolute.iter_mut().zip(&mut scales.relative) {
            *a *= self.tolerances.absolute;
            *r *= self.tolerances.relative;
        }
        self.work.point_valid = false;
    }

    /// `f`, `∂f/∂y` and `∂f/∂t` at `(t, y)`.
    fn evaluate_point<S: StiffSystem>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &[f64],
    ) -> Result<(), SolverError<S::Error>> {
        if !all_finite(y) {
            return Err(SolverError::NonFinite { t });
        }
        let n = self.n;
        let work = &mut self.work;
        let stats = &mut self.memory.stats;
        rhs(system, stats, t, y, &mut work.f0)?;
        if !all_finite(&work.f0) {
            return Err(SolverError::NonFinite { t });
        }
        stats.jacobian_evaluations += 1;
        let provided = system
            .jacobian(t, y, &mut work.jacobian)
            .map_err(|source| SolverError::System { t, source })?;
        if !provided {
            // Forward differences, column j from y + δ_j e_j, with
            // δ_j = √ε · max(|y_j|, min(atol_j/rtol, 1)): the relative
            // perturbation √ε balances truncation and rounding errors for a
            // component of its own size, and below the size at which the
            // error control counts a component as zero it stops shrinking.
            // Columns of quadrature states are zero: nothing depends on them.
            stats.finite_difference_jacobians += 1;
            let root_eps = f64::EPSILON.sqrt();
            let quadratures = system.quadrature_states().min(n);
            let differenced = n - quadratures;
            for row in work.jacobian.chunks_exact_mut(n) {
                row[differenced..].fill(0.0);
            }
            work.argument.copy_from_slice(y);
            for (j, &yj) in y[..differenced].iter().enumerate() {
                let scales = &work.scales;
                let typical = (scales.absolute[j] / scales.relative[j]).min(1.0);
                work.argument[j] = yj + root_eps * yj.abs().max(typical);
                let delta = work.argument[j] - yj;
                rhs(system, stats, t, &work.argument, &mut work.rhs)?;
                for i in 0..n {
                    work.jacobian[i * n + j] = (work.rhs[i] - work.f0[i]) / delta;
                }
                work.argument[j] = yj;
            }
        }
        if !all_finite(&work.jacobian) {
            return Err(SolverError::NonFinite { t });
        }
        let provided = system
            .time_derivative(t, y, &mut work.ft)
            .map_err(|source| SolverError::System { t, source })?;
        if !provided {
            // Forward difference in t, δ = √ε · max(|t|, 1 s).
            let shifted = t + f64::EPSILON.sqrt() * t.abs().max(1.0);
            let delta = shifted - t;
            rhs(system, stats, shifted, y, &mut work.rhs)?;
            for i in 0..n {
                work.ft[i] = (work.rhs[i] - work.f0[i]) / delta;
            }
        }
        if !all_finite(&work.ft) {
            return Err(SolverError::NonFinite { t });
        }
        work.point_valid = true;
        Ok(())
    }

    /// First step guess `0.01 ‖y‖/‖f‖` (weighted RMS norms, HNW I §II.4).
    fn first_step(&self, y: &[f64]) -> f64 {
        let norm_y = weighted_rms(y.iter().copied(), y, y, &self.work.scales);
        let norm_f = weighted_rms(self.work.f0.iter().copied(), y, y, &self.work.scales);
        if norm_y < FIRST_STEP_NORM_FLOOR || norm_f < FIRST_STEP_NORM_FLOOR {
            FALLBACK_FIRST_STEP
        } else {
            FIRST_STEP_FRACTION * norm_y / norm_f
        }
    }

    /// The six stages of one step of size `h` from `(t, y)` (the point data
    /// must be valid) into `work.stages`, the candidate `y₁`, and the
    /// weighted norm of the error estimate `u₆`.
    fn attempt<S: StiffSystem>(
        &mut self,
        system: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<Attempt, SolverError<S::Error>> {
        let n = self.n;
        let work = &mut self.work;
        let stats = &mut self.memory.stats;
        stats.lu_factorizations += 1;
        if work.iteration.factorize(&work.jacobian, h * GAMMA).is_err() {
            return Ok(Attempt::Singular);
        }
        for i in 0..STAGES {
            let (done, rest) = work.stages.split_at_mut(i * n);
            let u_i = &mut rest[..n];
            if i == 0 {
                u_i.copy_from_slice(&work.f0);
            } else {
                work.argument.copy_from_slice(y);
                for (j, u_j) in done.chunks_exact(n).enumerate() {
                    axpy(A[i][j], u_j, &mut work.argument);
                }
                rhs(system, stats, t + ALPHA[i] * h, &work.argument, u_i)?;
            }
            for (j, u_j) in done.chunks_exact(n).enumerate() {
                axpy(C[i][j] / h, u_j, u_i);
            }
            if GAMMA_SUM[i] != 0.0 {
                axpy(GAMMA_SUM[i] * h, &work.ft, u_i);
            }
            work.iteration.solve(&work.jacobian, u_i);
        }
        work.candidate.copy_from_slice(y);
        for (m, u) in M.iter().zip(work.stages.chunks_exact(n)) {
            axpy(*m, u, &mut work.candidate);
        }
        let estimate = &work.stages[(STAGES - 1) * n..];
        let error = weighted_rms(estimate.iter().copied(), y, &work.candidate, &work.scales);
        let finite = all_finite(&work.candidate);
        Ok(Attempt::Estimated(if finite { error } else { f64::NAN }))
    }

    /// Takes the candidate of the last attempt: `y ← y₁`, and keeps the
    /// step for dense output.
    fn accept(&mut self, y: &mut [f64], t_start: f64, t_end: f64) {
        let n = self.n;
        let work = &mut self.work;
        self.memory.stats.accepted_steps += 1;
        work.step_start.copy_from_slice(y);
        y.copy_from_slice(&work.candidate);
        work.step_end.copy_from_slice(y);
        for (w, d) in work.dense.iter_mut().zip(&DENSE) {
            w.fill(0.0);
            for (coefficient, u) in d.iter().zip(work.stages.chunks_exact(n)) {
                axpy(*coefficient, u, w);
            }
        }
        work.step_times = Some((t_start, t_end));
        work.point_valid = false;
    }

    /// The step-size factor after an accepted step of `size` with `error`,
    /// and the predictive controller's memory update.
    fn accepted_factor(&mut self, size: f64, error: f64, after_rejection: bool) -> f64 {
        let error = error.max(MIN_ERROR);
        let standard = SAFETY * error.powf(-1.0 / ERROR_EXPONENT);
        let mut factor = match self.memory.previous {
            // (Only a sane memory: positive finite size and error.)
            Some(previous)
                if previous.size > 0.0
                    && previous.size.is_finite()
                    && previous.error > 0.0
                    && previous.error.is_finite() =>
            {
                let predictive = standard
                    * (size / previous.size)
                    * (previous.error / error).powf(1.0 / ERROR_EXPONENT);
                standard.min(predictive)
            }
            _ => standard,
        };
        factor = factor.clamp(MIN_ACCEPTED_FACTOR, MAX_GROWTH);
        if after_rejection {
            factor = factor.min(1.0);
        }
        self.memory.previous = Some(PreviousStep {
            size,
            error: error.max(MIN_REMEMBERED_ERROR),
        });
        factor
    }
}

impl Work {
    fn accepted_step(&self, start: f64, end: f64) -> AcceptedStep<'_> {
        AcceptedStep::new(
            start,
            end,
            &self.step_start,
            &self.step_end,
            [&self.dense[0], &self.dense[1]],
        )
    }
}

/// The step-size factor after a rejection of a step of `size` with `error`
/// (NaN: no estimate), given the previous rejection at the same point.
fn rejection_factor(size: f64, error: f64, previous: Option<(f64, f64)>) -> f64 {
    if !error.is_finite() {
        return FAILED_SHRINK;
    }
    match previous {
        Some((previous_size, previous_error))
            if previous_error.is_finite() && previous_size > size =>
        {
            let observed = (previous_error / error).ln() / (previous_size / size).ln();
            let exponent = if observed.is_finite() {
                observed.clamp(MIN_OBSERVED_EXPONENT, ERROR_EXPONENT)
            } else {
                MIN_OBSERVED_EXPONENT
            };
            (SAFETY * error.powf(-1.0 / exponent)).max(MIN_REPEATED_SHRINK)
        }
        _ => (SAFETY * error.powf(-1.0 / ERROR_EXPONENT)).max(MIN_SHRINK),
    }
}

fn validate(t: Tolerances) -> Result<(), InvalidTolerances> {
    let positive_finite = |v: f64| v > 0.0 && v.is_finite();
    if positive_finite(t.relative) && positive_finite(t.absolute) && t.max_step > 0.0 {
        Ok(())
    } else {
        Err(InvalidTolerances(t))
    }
}

/// `f(t, y)` into `out`, counted.
fn rhs<S: StiffSystem>(
    system: &mut S,
    stats: &mut StiffStats,
    t: f64,
    y: &[f64],
    out: &mut [f64],
) -> Result<(), SolverError<S::Error>> {
    stats.rhs_evaluations += 1;
    system
        .rhs(t, y, out)
        .map_err(|source| SolverError::System { t, source })
}

/// Absolute and relative tolerance per component: the settings times the
/// system's factors.
#[derive(Clone, Debug)]
struct Scales {
    absolute: Vec<f64>,
    relative: Vec<f64>,
}

/// Weighted RMS norm `√(Σ (e_i/sc_i)²/n)`, `sc_i = atol_i + rtol_i ·
/// max(|a_i|, |b_i|)` (HNW I, Eq. 4.11).
fn weighted_rms(error: impl Iterator<Item = f64>, a: &[f64], b: &[f64], scales: &Scales) -> f64 {
    let mut sum = 0.0;
    let mut count = 0usize;
    let tolerances = scales.absolute.iter().zip(&scales.relative);
    for (((e, a), b), (atol, rtol)) in error.zip(a).zip(b).zip(tolerances) {
        let scale = atol + rtol * a.abs().max(b.abs());
        sum += (e / scale).powi(2);
        count += 1;
    }
    (sum / count.max(1) as f64).sqrt()
}
