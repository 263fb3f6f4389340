//! # FlexGear
//!
//! A co-simulation model of the compliant robotic landing gear of a VTOL UAV:
//! a rigid fuselage rolling about its centre with two flexible legs, each an
//! Euler-Bernoulli beam in the floating frame of reference formulation, and
//! the reference-velocity PD roll controller of the source paper
//! (Drones 2025, 9(6), 434, §4.3-4.4). The equations are those of
//! `spec/MODEL.md`.
//!
//! ## Layout
//!
//! - [`model`]: parameters, leg geometry, the FFRF hub model, the controller
//!   and the derived outputs (MODEL.md §1-§8);
//! - [`solver`]: the exponential integrator that advances it;
//! - [`simulation`]: both together as one plain value, what the FMU wraps;
//! - [`design`]: the paper's design calculations (DESIGN.md);
//! - [`landing`]: the landing model `FlexGearLanding` (LANDING.md): free
//!   fuselage, PRB chains, deck contact and friction, levelling loop;
//! - [`fmi2`]: the generic FMI 2.0 Co-Simulation C-API layer;
//! - [`variables`]: FlexGear's variable table; [`fmu`]: the model behind it.
//!
//! Dependency rule: `model`, `solver` and `design` know nothing about FMI.

pub mod design;
pub mod fmi2;
pub mod fmu;
pub mod landing;
pub mod model;
pub mod simulation;
pub mod solver;
pub mod variables;
