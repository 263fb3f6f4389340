//! # fmi2-export
//!
//! The FMI 2.0 Co-Simulation C API written once, for any model: what an FMU's
//! cdylib links, and nothing heavier (two small hashing crates). A model implements [`Fmi2Model`] (and its [`ModelInfo`](variable::ModelInfo)
//! table), and [`export_fmi2!`] defines the 34 C
//! functions of the standard for it.
//!
//! Layers, from the C boundary inwards (FMI 2.0.4, §2 and §4):
//!
//! | module | job |
//! | --- | --- |
//! | [`export`] | the `#[no_mangle]` symbols, one line each into [`entry`] |
//! | [`entry`] | per function: raw arguments through [`guard`], then [`instance`] |
//! | [`guard`] | `catch_unwind`, state check, `Result` → `fmi2Status`, pointers → slices |
//! | [`state`] | the Co-Simulation state machine as data |
//! | [`instance`] | the semantics of each call on Rust values |
//! | [`access`] | value-reference lookup and the per-variable set rules |
//! | [`fmu_state`] | saved FMU states and their checked byte format |
//! | [`logger`] | the importer's logger, gated by category |
//! | [`warning`] | the model's validity warnings, each sent once per instance |
//! | [`guid`] | the GUID: a hash of the interface |
//! | [`types`] | the C types of the FMI 2.0 headers |
//! | [`units`] | a shared catalogue of SI units and display units |
//! | [`variable`] | the metadata types of the one variable table |
//! | [`table`] | [`variable_table!`]: each variable written once, with where it lives |
//!
//! No global or thread-local state: everything lives in the instance, so any
//! number of instances run at once in any threads.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod access;
pub mod entry;
pub mod export;
pub mod fmu_state;
pub mod guard;
pub mod guid;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state;
pub mod table;
pub mod types;
pub mod units;
pub mod variable;
pub mod warning;

pub use model::{Fmi2Model, ModelError, StepFailure};
pub use table::Table;
