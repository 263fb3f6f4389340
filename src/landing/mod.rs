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
//! | [`start`] | the initial state (§5) |
//! | [`outputs`] | the outputs (§6) |
//! | [`metrics`] | the landing metrics held over the run (§6) |
//! | [`simulation`] | plant, state, inputs and integrator as one value (what the FMU wraps) |

pub mod chain;
pub mod contact;
pub mod control;
pub mod dynamics;
pub mod gains;
pub mod inputs;
pub mod kinematics;
pub mod metrics;
pub mod outputs;
pub mod params;
pub mod plant;
pub mod simulation;
pub mod start;

pub use inputs::LandingInputs;
pub use metrics::LandingMetrics;
pub use outputs::LandingOutputs;
pub use params::LandingParams;
pub use plant::{LandingError, LandingPlant};
pub use simulation::{LandingSimulation, LandingSnapshot};
