//! Step-size control constants that both integrators of the crate use
//! (the exponential integrator of `etd.rs` and RODAS4 of `stiff/`), from
//! the standard controller of E. Hairer, S. P. Nørsett and G. Wanner,
//! *Solving Ordinary Differential Equations I* (HNW I), §II.4.

/// Safety factor of the step-size controller (HNW I, §II.4, Eq. 4.13).
pub(crate) const SAFETY: f64 = 0.9;
/// Smallest shrink after a (first) rejected step.
pub(crate) const MIN_SHRINK: f64 = 0.2;
/// Shrink after a step whose result or error estimate was not finite (or,
/// in RODAS4, whose iteration matrix was singular): nothing to estimate
/// from.
pub(crate) const FAILED_SHRINK: f64 = 0.25;
