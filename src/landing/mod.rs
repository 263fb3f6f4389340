//! `FlexGearLanding`: a free UAV touching down on a rolling, heaving deck
//! on two compliant legs, each a pseudo-rigid-body chain, with penalty
//! contact, LuGre friction and the belt-driven levelling loop (spec
//! `LANDING.md`). Nothing here knows about FMI.
//!
//! | module | job |
//! |---|---|
//! | [`params`] | parameters, defaults (§7), validation |
//! | [`chain`] | joint layout, segment masses, springs, dampers (§1) |
//! | [`kinematics`] | body positions, velocities, accelerations along the chains |
//! | [`dynamics`] | `M(q)`, `Q`, and the solve for `q̈` (§1) |
//! | [`contact`] | deck line, penalty contact, LuGre friction (§2-§3) |
//! | [`inputs`] | the FMU inputs with first-order extrapolation |
//! | [`control`] | reference sources, engagement, the PD law (§4) |
//! | [`gains`] | the default gains and how they were chosen |
//! | [`plant`] | the right-hand side for the stiff integrator |
//! | `linearization` | its Jacobian, from the residual of the equations of motion |
//! | [`start`] | the initial state (§5) |
//! | [`outputs`] | the outputs (§6) |
//! | [`metrics`] | the landing metrics held over the run (§6) |
//! | [`simulation`] | plant, state, inputs and integrator as one value (what the FMU wraps) |
//!
//! The default landing (LANDING.md §7: 0.5 m/s onto a still level deck,
//! PRB 3R legs; `tests/landing_simulation.rs`): touchdown at 62 ms, the
//! fuselage 72.8 mm clear of the deck at the lowest, stress ratio 0.33,
//! peak foot force 437 N held (sampled at most a quarter step apart; 431 N
//! in 1 ms samples; both feet together 4.2 times the weight), at rest after about
//! 0.5 s with 103.1 N on each foot and the feet spread outward by the legs'
//! bending. The prototype of LANDING.md §8 found about 7 cm, 0.3 and
//! 430 N.

pub mod chain;
pub mod contact;
pub mod control;
pub mod dynamics;
pub mod gains;
pub mod inputs;
pub mod kinematics;
mod linearization;
pub mod metrics;
pub mod outputs;
pub mod params;
pub mod plant;
pub mod simulation;
pub mod start;

pub use inputs::LandingInputs;
pub use metrics::LandingMetrics;
pub use outputs::{FuselageMotion, LandingOutputs};
pub use params::LandingParams;
pub use plant::{LandingError, LandingPlant};
pub use simulation::{LandingSimulation, LandingSnapshot};
