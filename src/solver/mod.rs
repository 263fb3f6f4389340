//! The integrator: an exponential Runge-Kutta method on modal coordinates,
//! with step-doubling error control.
//!
//! # Why an exponential integrator
//!
//! The gear's equations split into a constant linear part, the undamped and
//! stiffness-proportionally damped leg modes together with the free roll
//! mode, and a small, smooth remainder: controller torque, gravity and the
//! FFRF coupling terms. In the modal coordinates of the linear part
//! (`η = Φᵀ M₀ q`) every mode is a scalar oscillator
//!
//! ```text
//! η̈_k + c_k η̇_k + ω_k² η_k = g_k(t, η, η̇)
//! ```
//!
//! The leg modes are fast (ω₂ ≈ 1955 rad/s for the default legs, 12 000 rad/s
//! for `leg.length = 0.1`, more for stiffer ones) and lightly damped. An
//! explicit method is stability-limited to steps of about `3/ω₂`, and even
//! an L-stable implicit method (Radau IIA, Rosenbrock) must *resolve* the
//! free leg vibration that the default initial condition releases (5 mm at
//! 31.6 Hz, decaying over seconds) to reach a relative tolerance of 1e-8:
//! tens of thousands of steps either way. An exponential integrator solves the
//! linear part exactly, whatever ω and ζ, and integrates only the remainder
//! `g` numerically, so its step size is set by how fast `g` varies (the
//! reference and the controller, a few Hz), not by the leg frequencies.
//!
//! The scheme is the five-stage exponential Runge-Kutta method of stiff
//! order four of M. Hochbruck and A. Ostermann, "Explicit exponential
//! Runge-Kutta methods for semilinear parabolic problems", SIAM J. Numer.
//! Anal. 43 (2005) 1069-1090 (see also their survey "Exponential
//! integrators", Acta Numerica 19 (2010) 209-286). The φ-functions of each
//! modal block are evaluated in closed form ([`phi`]), so a step costs the
//! same for any leg stiffness.
//! The local error is estimated by step
//! doubling and the two-half-step result is locally extrapolated to fifth
//! order (E. Hairer, S. P. Nørsett and G. Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed., Springer 1993, §II.4); the step size
//! follows the standard controller of the same section.
//!
//! The remainder `g` still depends on the fast leg coordinates (the
//! controller feeds back `θ̇`, gravity and the FFRF terms see `q`), which is
//! what limits the step in practice (about 20 ms for the default run).
//!
//! The integrator is a plain value (a step-size memory, counters and a cache
//! of step coefficients, all fixed-size): cheap to clone, serializable, and
//! it allocates nothing while stepping.
//!
//! The landing model, whose stiffness switches with contact and friction,
//! has its own integrator: RODAS4 in [`stiff`].

mod control;
mod etd;
pub mod phi;
pub mod stiff;

pub use etd::{Integrator, Modal};

use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use std::fmt;

/// One decoupled linear mode `η̈ + c η̇ + ω² η = g`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModalOscillator {
    /// `ω²` \[1/s²\], `≥ 0` (0 for a rigid-body mode).
    pub omega_squared: f64,
    /// `c = 2 ζ ω` \[1/s\], `≥ 0`.
    pub damping: f64,
}

/// A second-order system in the modal coordinates of its linear part.
pub trait ModalSystem<const N: usize> {
    /// What the forcing can fail with.
    type Error;

    /// The linear part, one oscillator per coordinate.
    fn oscillators(&self) -> &[ModalOscillator; N];

    /// The remainder `g(t, η, η̇)`: everything not in the linear part.
    fn forcing(
        &self,
        t: f64,
        eta: &SVector<f64, N>,
        eta_rate: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, Self::Error>;

    /// Maps modal coordinates (or rates, or errors of either) to the physical
    /// coordinates in which the tolerances are stated.
    fn to_physical(&self, modal: &SVector<f64, N>) -> SVector<f64, N>;
}

/// Error control settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerances {
    pub relative: f64,
    pub absolute: f64,
    /// Largest step \[s\].
    pub max_step: f64,
}

/// Work counters, cumulative over the integrator's life.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected (double) steps.
    pub rejected_steps: u64,
    /// Accepted short steps taken once, not doubled (counted in
    /// `accepted_steps` too).
    pub single_steps: u64,
    /// Evaluations of the forcing `g`.
    pub forcing_evaluations: u64,
}

/// Why an advance failed. The state is left at `t`, the last accepted time.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError<E> {
    /// The step size fell below what the time resolution allows.
    StepSizeTooSmall { t: f64, h: f64 },
    /// The forcing or the state became NaN or infinite.
    NonFinite { t: f64 },
    /// The system itself failed.
    System { t: f64, source: E },
    /// The requested end time is before the current time or not finite.
    InvalidEndTime { t: f64, end: f64 },
}

impl<E: fmt::Display> fmt::Display for SolverError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::StepSizeTooSmall { t, h } => {
                write!(f, "step size {h:e} s too small at t = {t} s")
            }
            SolverError::NonFinite { t } => write!(f, "state not finite after t = {t} s"),
            SolverError::System { t, source } => write!(f, "at t = {t} s: {source}"),
            SolverError::InvalidEndTime { t, end } => {
                write!(f, "end time {end} s is not a finite time after t = {t} s")
            }
        }
    }
}

impl<E: fmt::Debug + fmt::Display> std::error::Error for SolverError<E> {}
