//! # fmi2-describe
//!
//! What an FMU says about itself, written from its variable table
//! ([`fmi2_export::variable::ModelInfo`]): the FMI 2.0 `modelDescription.xml`
//! ([`model_description`]) and the `documentation/index.html` page
//! ([`documentation`]), both deterministic, and the check that keeps the
//! committed copies of both in `modelDescription/` current ([`committed`]).
//!
//! Only tests and tools link this crate; an FMU's binary never does.

pub mod committed;
pub mod documentation;
pub mod model_description;
