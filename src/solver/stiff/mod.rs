//! The stiff integrator of the landing model: RODAS4, a linearly implicit
//! (Rosenbrock) method of order 4 with an embedded order-3 error estimate,
//! L-stable and stiffly accurate, for a first-order system `y' = f(t, y)` of
//! a dimension known only at run time (the legs' joint count is a
//! parameter), integrated with error control to exact end times, allocating
//! nothing while stepping.
//!
//! # The problem
//!
//! The landing model (`LANDING.md` §1-§3) is a planar multibody system with
//! penalty contact and LuGre friction: a foot on the deck is a 2000 rad/s
//! spring with a 10⁴ 1/s damper, a sticking bristle state relaxes at about
//! 6000 rad/s, the chain modes of a uniform leg reach tens of thousands of
//! rad/s, and all of these switch on and off as the feet touch, lift, stick
//! and slip: `f` is continuous but has kinks. The motion that matters (free
//! fall, bounces, the legs' first mode near 200 rad/s, the controller)
//! is a thousand times slower.
//!
//! # Why RODAS4
//!
//! - Stiff and L-stable: the fast, damped modes are damped out in one step
//!   of any size (`R(∞) = 0`), instead of limiting the step to about
//!   `3/ω` as an explicit method would; the step follows the accuracy of
//!   the slow motion.
//! - Stiffly accurate (the solution is the last stage's argument plus a
//!   last correction, all at `t₀ + h`): quasi-static components (a sticking
//!   foot, a pressed contact spring) are on their slow manifold after each
//!   step, and very stiff ones do not force short steps: Prothero-Robinson
//!   with λ = −10⁶ reaches the tolerance in 10 to 73 steps over 10 s at
//!   1e-4 to 1e-8 (`tests/stiff_solver.rs`). At 1e-10 the embedded estimate
//!   turns pessimistic on it (4400 steps for an actual error of 1.4e-11):
//!   RODAS4 does not meet the extra conditions of Steinebach's RODASP,
//!   which a run at such tolerances would favour.
//! - Linearly implicit: one LU factorization of `I/(hγ) − J` per step and
//!   six solves, no Newton iteration that could fail to converge at a kink.
//!   A step across a kink of `f` only has a larger error (`O(h²)`), which
//!   the embedded estimate sees, and the controller shrinks the step with
//!   the order it observes (see [`Rodas4::advance_to`]), so contact onset
//!   and stick/slip transitions cost a few rejections, not a stall.
//! - Cheap Jacobians for small dense systems: `n` = 22 to 90 here, so the
//!   LU costs microseconds, and the Jacobian comes from
//!   [`StiffSystem::jacobian`] or from `n` forward differences.
//! - Order 4 with a continuous extension of order 3 (dense output over each
//!   step, [`AcceptedStep::interpolate`]), for the plant's event detection
//!   between steps.
//!
//! The project's exponential integrator ([`crate::solver::Integrator`])
//! solves a *constant* linear part exactly and only integrates a smooth
//! remainder. Here the stiff linear part is not constant: the contact
//! spring and damper exist only while a foot touches, the bristle
//! stiffness `F_n σ₀` changes with the normal force and vanishes in flight
//! or when sliding, and the chain's stiffness matrix in absolute
//! coordinates rotates with the legs' large deflections. Splitting off any
//! fixed linear part would leave a stiff, switching remainder for an
//! explicit method. A Rosenbrock method re-linearizes at every step, which
//! is exactly what the switching needs.
//!
//! The method's coefficients, their source and a test of their order
//! conditions are in `tableau.rs`; the LU (in place, on a buffer allocated
//! once, because nalgebra's dynamic LU allocates per factorization) in
//! `lu.rs`; the stepping, error norm and step-size control in
//! [`Rodas4::advance_to`].
//!
//! # Cost, measured
//!
//! A step costs one Jacobian, one LU of an `n × n` matrix, six solves and
//! six right-hand sides (the start and five stages; a rejection redoes the
//! LU and five); a finite-difference Jacobian adds `n` right-hand sides,
//! less the [`StiffSystem::quadrature_states`], and a finite-difference
//! `∂f/∂t` one more. For the landing's `n` = 22 to 90 the difference
//! Jacobian is most of the right-hand sides, so a plant that supplies
//! [`StiffSystem::jacobian`] (even partly analytic: `∂q̇/∂v = I`, and the
//! velocity columns of `M(q)⁻¹ Q` reuse the factorization of `M(q)`) saves
//! most of the work.
//!
//! `cargo bench --bench stiff` (release build, one core of the development
//! machine; best of five runs), integrating to the end in one advance:
//!
//! | problem (span) | tolerance | accepted | rejected | CPU |
//! |---|---|---|---|---|
//! | bouncing foot, undamped 2000 rad/s contact (5 s, 6 bounces), n = 2 | 1e-4 / 1e-6 / 1e-8 / 1e-10 | 218 / 353 / 721 / 1741 | 109 / 117 / 157 / 174 | 0.13 / 0.19 / 0.37 / 0.76 ms |
//! | LuGre stick-slip foot (5 s, 26 cycles), n = 3 | same | 1115 / 2822 / 8709 / 28321 | 330 / 444 / 515 / 494 | 0.78 / 1.9 / 5.1 / 16 ms |
//! | miniature landing (`tests/stiff_problems.rs`: 20 kg on two splayed legs, contact, LuGre; 5 s), n = 14 | same | 276 / 962 / 3437 / 13070 | 82 / 160 / 243 / 459 | 0.96 / 3.1 / 11 / 39 ms |
//! | the same in 1-ms advances | same | 5056 / 5385 / 7342 / 16268 | 19 / 73 / 160 / 351 | 15 / 16 / 22 / 48 ms |
//!
//! The miniature landing's positions at 1e-6 are within 5e-10 m of a run at
//! 1e-12 (`tests/stiff_solver.rs`). Per step on dense stiff linear systems
//! (eigenvalues −1 to −10⁴, cheap right-hand side, so this is the
//! integrator's own cost: LU, solves, stages): 5.0 / 26 / 114 µs for
//! n = 22 / 50 / 90 with the analytic Jacobian, 8.1 / 64 / 387 µs with
//! finite differences.
//!
//! On the landing plant itself (`src/landing` of the plant's branch at
//! commit 889fcea, finite-difference Jacobian, `rtol` 1e-6, `atol` 1e-8,
//! `max_step` 1e-2, the 5-s default landing in one advance): PRB 3R
//! (n = 22) takes 4706 steps (105 ms); most of them resolve a fast, lightly
//! damped vibration of the tip joints whose *velocities* exceed the
//! tolerance while its positions are far below it. Relaxing the velocity
//! components by 100 ([`StiffSystem::absolute_tolerance_factors`] and
//! [`StiffSystem::relative_tolerance_factors`]) gives 1319 steps (29 ms);
//! sampled every 10 ms (1557 steps), the fuselage positions stay within
//! 1.3e-8 m of a run at 1e-11 (1.4e-10 m unrelaxed). The uniform chain with
//! N = 10 (n = 50) takes 8555 steps (1.6 s), relaxed 1305 (0.24 s): there
//! the 48 right-hand sides of each difference Jacobian are nearly 90 % of
//! the work, which an analytic [`StiffSystem::jacobian`] removes.
//!
//! The plant now supplies both derivatives (`src/landing/linearization.rs`:
//! the Jacobian of the residual `Q − M a₀`, one O(N) pass a column, solved
//! with `M`'s Cholesky factor) and declares its structure
//! ([`StiffSystem::second_order_coordinates`], the quadratures), so each
//! step factorizes an `(N·2 + 5)`-row matrix instead of `(4N + 10)`
//! (`iteration.rs`). `cargo bench --bench landing`, same defaults but
//! `solver.maxStep` 0.05 s and `atol` 1e-6: PRB 3R 716 steps in 8.9 ms
//! (23.3 ms with the difference Jacobian and the full matrix at 1012
//! steps), uniform N = 3 / 5 / 10 / 20 in 8.9 / 13.8 / 32 / 116 ms
//! (24 / 46 / 179 / 1194 ms before). With the bristle states weighted
//! against the foot's diameter instead of the leg length (`LandingPlant`'s
//! tolerance factors; the bristles had set seven steps in ten): PRB 3R 491
//! steps in 6.4 ms, uniform N = 3 / 5 / 10 / 20 in 6.2 / 9.7 / 22 / 67 ms.
//! With every Jacobian column assembled (one residual pass a Jacobian),
//! `M` factored in arrowhead order and `solver.maxStep` 0.2 s: PRB 3R 447
//! steps in 4.9 ms, uniform N = 3 / 5 / 10 / 20 in 7.0 / 7.8 / 14.7 /
//! 35.7 ms.
//!
//! # Use
//!
//! ```
//! use flexgear::solver::stiff::{Rodas4, StiffSystem};
//! use flexgear::solver::Tolerances;
//!
//! /// y' = -1000 (y - cos t) - sin t, with the solution y = cos t
//! struct Relaxation;
//!
//! impl StiffSystem for Relaxation {
//!     type Error = std::convert::Infallible;
//!     fn dimension(&self) -> usize {
//!         1
//!     }
//!     fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error> {
//!         dy[0] = -1000.0 * (y[0] - t.cos()) - t.sin();
//!         Ok(())
//!     }
//! }
//!
//! let tolerances = Tolerances { relative: 1e-6, absolute: 1e-9, max_step: 0.1 };
//! let mut integrator = Rodas4::new(1, tolerances).unwrap();
//! let (mut t, mut y) = (0.0, [1.0]);
//! integrator.advance_to(&mut Relaxation, &mut t, &mut y, 2.0).unwrap();
//! assert_eq!(t, 2.0);
//! assert!((y[0] - 2.0f64.cos()).abs() < 1e-5);
//! // Save the step-size memory with the state; restore it to continue.
//! let memory = integrator.memory();
//! integrator.restore(memory);
//! ```

mod iteration;
mod lu;
mod rodas4;
mod tableau;

pub use rodas4::{
    InvalidTolerances, MalformedStep, PreviousStep, Rodas4, SavedStep, StepMemory, StiffStats, Stop,
};

/// A first-order system `y' = f(t, y)` for the stiff integrator.
///
/// The dimension is fixed for the life of the system; every slice passed in
/// has that length. Implementations keep whatever scratch space they need
/// inside `self` (allocated once, at construction), so that `rhs` and
/// `jacobian` never allocate.
///
/// Only `dimension` and `rhs` are required. The other methods (added for
/// the landing model; each has a default that is always correct) let a
/// system supply derivatives, scale the error control per component and
/// observe accepted steps.
pub trait StiffSystem {
    /// What the right-hand side can fail with (a singular mass matrix, ...).
    type Error;

    /// `n`, the number of states.
    fn dimension(&self) -> usize;

    /// `dy = f(t, y)`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), Self::Error>;

    /// Writes `∂f/∂y` at `(t, y)` into `jacobian` (row-major, `n × n`:
    /// entry `(i, j)` at `i * n + j`) and returns `Ok(true)`; the default
    /// returns `Ok(false)`, and the integrator then forms the Jacobian by
    /// finite differences of [`StiffSystem::rhs`].
    fn jacobian(&mut self, t: f64, y: &[f64], jacobian: &mut [f64]) -> Result<bool, Self::Error> {
        let _ = (t, y, jacobian);
        Ok(false)
    }

    /// Writes `∂f/∂t` at `(t, y)` into `dfdt` and returns `Ok(true)`; the
    /// default returns `Ok(false)`, and the integrator then forms it by a
    /// forward difference (one more evaluation of [`StiffSystem::rhs`] per
    /// step). An autonomous system writes zeros.
    fn time_derivative(
        &mut self,
        t: f64,
        y: &[f64],
        dfdt: &mut [f64],
    ) -> Result<bool, Self::Error> {
        let _ = (t, y, dfdt);
        Ok(false)
    }

    /// How many of the last states are quadratures (default 0): integrals
    /// such as `energy.input` and `energy.dissipated` that `f` does not
    /// depend on. Their Jacobian columns are zero, so finite differences
    /// skip them (one right-hand side each per step); they are still
    /// integrated and error-controlled like any state.
    fn quadrature_states(&self) -> usize {
        0
    }

    /// How many of the first states are coordinates `q` whose derivatives
    /// are the next as many states, exactly: `y'[..k] = y[k..2k]` (default
    /// 0). A mechanical system in first-order form declares its `k`
    /// coordinates; the rows `..k` of its Jacobian are then taken to be
    /// `[0, I, 0]` (not read), and each step factorizes a matrix of
    /// `n − k − m` rows instead of `n` (`m` the quadratures; see
    /// `iteration.rs`). Read once at the start of every advance.
    fn second_order_coordinates(&self) -> usize {
        0
    }

    /// Writes a factor per component by which the absolute tolerance is
    /// multiplied (default 1 for all): for states of very different natural
    /// sizes, such as LuGre bristle deflections (`z` stays below
    /// `μ_s/σ₀ ≈ 7e-5 m`) next to positions in metres and energies in
    /// joules. Read once at the start of every advance.
    fn absolute_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
    }

    /// Writes a factor per component by which the relative tolerance is
    /// multiplied (default 1 for all); read once at the start of every
    /// advance. With [`StiffSystem::absolute_tolerance_factors`] it scales a
    /// component's whole error weight: a mechanical system whose results are
    /// its positions can relax the velocities (factor ~100 on both: a
    /// velocity error `ε` at frequency `ω` moves the position by about
    /// `ε/ω`), which is what keeps the step from resolving fast, lightly
    /// damped vibrations whose positions are far below the tolerance.
    fn relative_tolerance_factors(&self, factors: &mut [f64]) {
        factors.fill(1.0);
    }

    /// Called after every accepted step, with the step and its dense output
    /// (for maxima over the run, or to locate an event between steps). The
    /// default does nothing. An error stops the advance (reported as
    /// [`crate::solver::SolverError::System`] at the step's end, where the
    /// state then is).
    fn accepted_step(&mut self, step: &AcceptedStep<'_>) -> Result<(), Self::Error> {
        let _ = step;
        Ok(())
    }
}

/// An accepted step from `(t_start, y_start)` to `(t, y)`, with the
/// continuous extension of RODAS4 over it (order 3, see `tableau.rs`).
#[derive(Clone, Copy, Debug)]
pub struct AcceptedStep<'a> {
    /// Start of the step \[s\].
    pub t_start: f64,
    /// End of the step \[s\].
    pub t: f64,
    /// The state at `t_start`.
    pub y_start: &'a [f64],
    /// The state at `t`.
    pub y: &'a [f64],
    /// `w₁`, `w₂` of the continuous extension.
    dense: [&'a [f64]; 2],
}

impl<'a> AcceptedStep<'a> {
    fn new(t_start: f64, t: f64, y_start: &'a [f64], y: &'a [f64], dense: [&'a [f64]; 2]) -> Self {
        AcceptedStep {
            t_start,
            t,
            y_start,
            y,
            dense,
        }
    }

    /// The state at `time` (within `[t_start, t]`; outside it this
    /// extrapolates the cubic) into `out`:
    /// `y(t₀ + s h) = y₀ + s ((y₁ − y₀) + (1 − s)(w₁ + s w₂))`, the form of
    /// `(1 − s) y₀ + s (y₁ + (1 − s)(w₁ + s w₂))` that keeps a component
    /// that did not move (`y₁ = y₀`, `w = 0`: a held coordinate) exactly
    /// where it was. Exact at both ends (`s = 1` gives `y₁` itself); error
    /// `O(h⁴)` in between.
    pub fn interpolate(&self, time: f64, out: &mut [f64]) {
        if time == self.t {
            out.copy_from_slice(self.y);
            return;
        }
        let s = (time - self.t_start) / (self.t - self.t_start);
        let [w1, w2] = self.dense;
        for ((((o, y0), y1), a), b) in out.iter_mut().zip(self.y_start).zip(self.y).zip(w1).zip(w2)
        {
            *o = y0 + s * ((y1 - y0) + (1.0 - s) * (a + s * b));
        }
    }

    /// The times `t_start + s h` at `s = 1/4, 1/2, 3/4` and `t` itself (the
    /// end exactly), in order: where a function of the state is looked at
    /// inside the step ([`AcceptedStep::first_crossing`], the landing's
    /// held peaks).
    pub fn sample_times(&self) -> impl Iterator<Item = f64> + '_ {
        let spacing = self.sample_spacing();
        (1..=STEP_SAMPLES).map(move |k| {
            if k == STEP_SAMPLES {
                self.t
            } else {
                self.t_start + spacing * k as f64
            }
        })
    }

    /// A quarter of the step: the spacing of [`AcceptedStep::sample_times`].
    pub fn sample_spacing(&self) -> f64 {
        (self.t - self.t_start) / STEP_SAMPLES as f64
    }

    /// The [`AcceptedStep::sample_times`] strictly between `since` and
    /// `until` that a function sampled at `since` and `until` also needs
    /// there to be sampled at most [`AcceptedStep::sample_spacing`] apart,
    /// in order: the first ones after `since`, while `until` is more than
    /// a quarter step after the last sample. None when `until - since` is
    /// at most a quarter step.
    pub fn samples_between(&self, since: f64, until: f64) -> impl Iterator<Item = f64> + '_ {
        let spacing = self.sample_spacing();
        let mut last = since;
        self.sample_times()
            .filter(move |&s| s > since && s < until)
            .take_while(move |&s| {
                let needed = until - last > spacing;
                last = s;
                needed
            })
    }

    /// The first time in `(t_start, t]` at which `g(time, y(time))`, a
    /// scalar function of time and the state on the dense output (a contact
    /// gap to a moving deck, a slip velocity), has left the sign it has at
    /// `t_start`: where it is zero
    /// or of the other sign. `None` if `g(y_start)` is zero (the crossing
    /// was at the step's start, the previous step's end) or if `g` keeps
    /// its sign at the [`AcceptedStep::sample_times`] (a double crossing
    /// between two of these samples is missed; the step controller keeps steps short where
    /// the state changes fast). `scratch` (`n` long) holds the interpolated
    /// states passed to `g`.
    ///
    /// The sign change is bracketed at the samples and the bracket narrowed
    /// by regula falsi with the Illinois modification (M. Dowell and
    /// P. Jarratt, BIT 11 (1971) 168-174) to the resolution of time
    /// (`CROSSING_RESOLUTION_ULPS` ulps of `max(|t|, 1 s)`), at most
    /// `CROSSING_ITERATIONS` = 100 evaluations; the end of the bracket on
    /// the far side is returned, so `g` has changed sign there.
    pub fn first_crossing(
        &self,
        mut g: impl FnMut(f64, &[f64]) -> f64,
        scratch: &mut [f64],
    ) -> Option<f64> {
        let mut at = |time: f64, scratch: &mut [f64]| {
            self.interpolate(time, scratch);
            g(time, scratch)
        };
        let (mut a, mut ga) = (self.t_start, at(self.t_start, scratch));
        if ga == 0.0 || ga.is_nan() {
            return None;
        }
        let start_side = ga > 0.0;
        let crossed = |v: f64| (v > 0.0) != start_side || v == 0.0;
        let (mut b, mut gb) = (a, ga);
        let mut bracketed = false;
        for sample in self.sample_times() {
            b = sample;
            gb = at(b, scratch);
            if crossed(gb) {
                bracketed = true;
                break;
            }
            (a, ga) = (b, gb);
        }
        if !bracketed {
            return None;
        }
        let resolution = CROSSING_RESOLUTION_ULPS * f64::EPSILON * self.t.abs().max(1.0);
        // Which end moved last (true: b), for the Illinois halving.
        let mut last_moved_b: Option<bool> = None;
        for _ in 0..CROSSING_ITERATIONS {
            if b - a <= resolution || gb == 0.0 {
                break;
            }
            let mut c = b - gb * (b - a) / (gb - ga);
            if !(c > a && c < b) {
                c = 0.5 * (a + b);
            }
            let gc = at(c, scratch);
            if crossed(gc) {
                (b, gb) = (c, gc);
                if last_moved_b == Some(true) {
                    ga *= 0.5;
                }
                last_moved_b = Some(true);
            } else {
                (a, ga) = (c, gc);
                if last_moved_b == Some(false) {
                    gb *= 0.5;
                }
                last_moved_b = Some(false);
            }
        }
        Some(b)
    }
}

/// Samples per step of [`AcceptedStep::sample_times`] (at `s = k/4`).
const STEP_SAMPLES: usize = 4;
/// Most evaluations of the regula falsi in [`AcceptedStep::first_crossing`]
/// (it converges superlinearly; bisection alone would need about 50 to
/// reach the resolution of time from a step of 1 s).
const CROSSING_ITERATIONS: usize = 100;
/// A crossing is located to this many ulps of the time.
const CROSSING_RESOLUTION_ULPS: f64 = 4.0;
