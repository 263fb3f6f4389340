//! What a reader of the workspace's outputs sees, in one place for build-fmu
//! (its smoke-run SVGs and CSVs) and the root crate's examples
//! (`design_plots.rs`, `nonlinear_effect.rs`, `default_scenario.rs`): tick
//! labels and CSV column headers ([`labels`]), and the font the plots are
//! laid out with ([`register_sans_serif`]).

pub mod labels;

use plotters::style::{register_font, FontStyle};

/// Where the sans-serif font is read from unless `FLEXGEAR_FONT` is set:
/// DejaVu Sans of Debian's `fonts-dejavu-core`.
pub const DEFAULT_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Registers the TrueType font plotters measures and draws `sans-serif`
/// text with (`FLEXGEAR_FONT`, else [`DEFAULT_FONT`]).
pub fn register_sans_serif() -> Result<(), String> {
    let path = std::env::var("FLEXGEAR_FONT").unwrap_or_else(|_| DEFAULT_FONT.to_owned());
    let bytes = std::fs::read(&path).map_err(|e| {
        format!(
            "font {path}: {e} (install the Debian package fonts-dejavu-core or set FLEXGEAR_FONT)"
        )
    })?;
    register_font(
        "sans-serif",
        FontStyle::Normal,
        Box::leak(bytes.into_boxed_slice()),
    )
    .map_err(|_| format!("font {path} is not a TrueType font"))
}
