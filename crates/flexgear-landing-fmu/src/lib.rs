//! # FlexGearLanding.fmu
//!
//! The landing model of the `flexgear` crate (docs/LANDING.md: a free UAV
//! touching down on a rolling, heaving deck on two pseudo-rigid-body legs,
//! with penalty contact, LuGre friction and the belt-driven levelling loop)
//! as an FMI 2.0 Co-Simulation FMU (docs/FMU.md): [`variables`] is the one
//! variable table, [`fmu`] the [`fmi2_export::Fmi2Model`] around a
//! [`flexgear::landing::LandingSimulation`], and the crate's cdylib exports
//! the 34 `fmi2*` functions for it; [`validity`] warns when a leg yields.
#![allow(non_snake_case)] // the library is named `FlexGearLanding` so the binary is `libFlexGearLanding.so`

pub mod fmu;
pub mod validity;
pub mod variables;

pub use fmu::FlexGearLandingFmu;

fmi2_export::export_fmi2!(FlexGearLandingFmu);
