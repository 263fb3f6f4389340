//! # FlexGear.fmu
//!
//! The hub model of the `flexgear` crate (docs/MODEL.md) as an FMI 2.0
//! Co-Simulation FMU (docs/FMU.md): [`variables`] is the one variable table,
//! [`fmu`] the [`fmi2_export::Fmi2Model`] around a
//! [`flexgear::simulation::Simulation`], and the crate's cdylib exports the
//! 34 `fmi2*` functions for it; [`validity`] says when the model leaves
//! the range it is good for (warnings, once per cause).

#![allow(non_snake_case)] // the library is named `FlexGear` so the binary is `libFlexGear.so`

pub mod fmu;
pub mod validity;
pub mod variables;

pub use fmu::FlexGearFmu;

fmi2_export::export_fmi2!(FlexGearFmu);
