//! # FlexGear
//!
//! The physics of a compliant robotic landing gear of a VTOL UAV: a rigid
//! fuselage rolling about its centre with two flexible legs, each an
//! Euler-Bernoulli beam in the floating frame of reference formulation, and
//! the reference-velocity PD roll controller of the source paper
//! (Drones 2025, 9(6), 434, §4.3-4.4); the equations are those of
//! `docs/MODEL.md`. This crate knows nothing about FMI: the FMU around it is
//! the `flexgear-fmu` crate, on the generic layer of `fmi2-export`.
//!
//! ## Layout
//!
//! - [`model`]: parameters, leg geometry, the FFRF hub model, the controller
//!   and the derived outputs (docs/MODEL.md §1-§8);
//! - [`solver`]: the exponential integrator that advances it;
//! - [`simulation`]: both together as one plain value, what the FMU wraps;
//! - [`design`]: the paper's design calculations (docs/DESIGN.md);
//! - [`landing`]: the landing model `FlexGearLanding` (docs/LANDING.md): free
//!   fuselage, PRB chains, deck contact and friction, levelling loop, on the
//!   stiff integrator of [`solver::stiff`];
//! - [`trig`]: the sine and cosine of the landing's kinematics.

mod dense;
pub mod design;
pub mod landing;
pub mod model;
pub mod simulation;
pub mod solver;
pub mod trig;
