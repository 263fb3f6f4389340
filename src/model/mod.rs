//! The physics of the gear: parameters, leg geometry, the FFRF hub model and
//! the roll controller. Nothing here knows about FMI.

pub mod controller;
pub mod inputs;
pub mod leg;
pub mod outputs;
pub mod params;
pub mod plant;

pub use inputs::{Inputs, Signal};
pub use params::{ParamError, Params, ReferenceSource};
pub use plant::{Coordinates, ModelError, Plant};
