//! The committed `modelDescription/<Id>/` files are what the variable table
//! gives (rewrite them with `UPDATE_MODEL_DESCRIPTIONS=1 cargo test --workspace
//! --test model_description`).

fmi2_describe::committed_files_test!(FlexGearLanding::FlexGearLandingFmu, "../doc");
