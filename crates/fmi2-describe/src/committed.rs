//! An FMU's published files, written from its variable table by its own
//! test `tests/model_description.rs` (one line,
//! [`committed_files_test!`](crate::committed_files_test)):
//!
//! - the committed `modelDescription/<Id>/modelDescription.xml`, which the
//!   test checks (fails while it is stale) or, with
//!   `UPDATE_MODEL_DESCRIPTIONS=1`, rewrites:
//!
//!   ```text
//!   UPDATE_MODEL_DESCRIPTIONS=1 cargo test --workspace --test model_description
//!   ```
//!
//! - with `FMI2_PUBLISH_DIR=<dir>`, also `<dir>/modelDescription.xml` and
//!   `<dir>/documentation/index.html`, laid out as inside the `.fmu`: what
//!   `build-fmu` packs.
//!
//! The FMU crates export their `fmi2*` symbols unconditionally, so no binary
//! can link two of them; `build-fmu` therefore runs each FMU crate's test to
//! publish its files instead of linking its table.

use std::path::{Path, PathBuf};

use fmi2_export::guid::guid;
use fmi2_export::Fmi2Model;

use crate::documentation::{write_documentation, ModelDocumentation};
use crate::model_description::write_model_description;

/// The command that rewrites every committed description.
pub const REGENERATE_COMMAND: &str =
    "UPDATE_MODEL_DESCRIPTIONS=1 cargo test --workspace --test model_description";

/// The environment variable that turns the check into a rewrite.
pub const UPDATE_VARIABLE: &str = "UPDATE_MODEL_DESCRIPTIONS";

/// The environment variable naming a folder to publish the files into.
pub const PUBLISH_VARIABLE: &str = "FMI2_PUBLISH_DIR";

/// The committed `modelDescription.xml` of model `id`.
pub fn model_description_path(workspace_root: &Path, id: &str) -> PathBuf {
    workspace_root
        .join("modelDescription")
        .join(id)
        .join("modelDescription.xml")
}

/// Where in a published folder (and in the `.fmu`) each file goes.
pub const PUBLISHED_DESCRIPTION: &str = "modelDescription.xml";
/// See [`PUBLISHED_DESCRIPTION`].
pub const PUBLISHED_DOCUMENTATION: &str = "documentation/index.html";

/// The workspace root: the nearest ancestor of `start` with a
/// `modelDescription/` folder.
pub fn workspace_root(start: &Path) -> Result<PathBuf, String> {
    start
        .ancestors()
        .find(|dir| dir.join("modelDescription").is_dir())
        .map(Path::to_path_buf)
        .ok_or_else(|| {
            format!(
                "no modelDescription/ folder above {}: not inside the workspace",
                start.display()
            )
        })
}

/// Checks (or, with [`UPDATE_VARIABLE`] set to `1`, rewrites) the committed
/// description of `M` below the workspace that contains `crate_dir`, and
/// with [`PUBLISH_VARIABLE`] set publishes description and documentation.
pub fn check_or_update<M: Fmi2Model>(
    crate_dir: &Path,
    prose: &ModelDocumentation,
) -> Result<(), String> {
    let info = M::info();
    let id = info.model_identifier;
    let guid = guid(info);
    let xml = write_model_description(info, &guid).map_err(|e| format!("{id}: {e}"))?;
    let html = write_documentation(info, &guid, prose).map_err(|e| format!("{id}: {e}"))?;
    let root = workspace_root(crate_dir)?;
    let committed = model_description_path(&root, id);
    if std::env::var(UPDATE_VARIABLE).is_ok_and(|v| v == "1") {
        write(&committed, &xml)?;
    } else {
        check_committed(&committed, &xml, REGENERATE_COMMAND)?;
    }
    if let Some(dir) = std::env::var_os(PUBLISH_VARIABLE) {
        let dir = PathBuf::from(dir);
        write(&dir.join(PUBLISHED_DESCRIPTION), &xml)?;
        write(&dir.join(PUBLISHED_DOCUMENTATION), &html)?;
    }
    Ok(())
}

fn write(path: &Path, contents: &str) -> Result<(), String> {
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    }
    std::fs::write(path, contents).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The test of an FMU crate that keeps its committed files current:
/// `committed_files_test!(Model, "../doc")` in `tests/model_description.rs`,
/// with the model's prose in `<dir>/{overview,equations,assumptions}.html`
/// (relative to the test file).
#[macro_export]
macro_rules! committed_files_test {
    ($model:ty, $doc_dir:literal) => {
        #[test]
        fn committed_model_description_and_documentation_are_current() {
            let prose = $crate::documentation::ModelDocumentation {
                overview_html: include_str!(concat!($doc_dir, "/overview.html")),
                equations_html: include_str!(concat!($doc_dir, "/equations.html")),
                assumptions_html: include_str!(concat!($doc_dir, "/assumptions.html")),
            };
            let crate_dir = ::std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
            if let Err(e) = $crate::committed::check_or_update::<$model>(crate_dir, &prose) {
                panic!("{e}");
            }
        }
    };
}

/// Compares the committed model description at `path` with `expected`; the
/// error says what differs and the command that regenerates the file.
pub fn check_committed(
    path: &Path,
    expected: &str,
    regenerate_command: &str,
) -> Result<(), String> {
    let committed = std::fs::read_to_string(path).map_err(|e| {
        format!(
            "cannot read the committed {}: {e}; create it with `{regenerate_command}`",
            path.display()
        )
    })?;
    if committed == expected {
        return Ok(());
    }
    let mut committed_lines = committed.lines();
    let mut expected_lines = expected.lines();
    let mut line = 1;
    let (was, now) = loop {
        match (committed_lines.next(), expected_lines.next()) {
            (Some(c), Some(e)) if c == e => line += 1,
            (None, None) => {
                return Err(format!(
                    "{} differs from the variable table only in line endings or the final newline; regenerate it with `{regenerate_command}` and commit it",
                    path.display()
                ))
            }
            (c, e) => break (c.unwrap_or("<end of file>"), e.unwrap_or("<end of file>")),
        }
    };
    Err(format!(
        "{} is stale: line {line} is\n    {}\nbut the variable table gives\n    {}\nregenerate it with `{regenerate_command}` and commit it",
        path.display(),
        was.trim(),
        now.trim()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_committed_accepts_fresh_and_explains_stale_or_missing() {
        const COMMAND: &str = REGENERATE_COMMAND;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("modelDescription.xml");
        let xml = "<fmiModelDescription>\n  <DefaultExperiment stopTime=\"20\"/>\n</fmiModelDescription>\n".to_owned();

        std::fs::write(&path, &xml).unwrap();
        assert_eq!(check_committed(&path, &xml, COMMAND), Ok(()));

        let stale = xml.replace("stopTime=\"20\"", "stopTime=\"10\"");
        std::fs::write(&path, &stale).unwrap();
        let e = check_committed(&path, &xml, COMMAND).unwrap_err();
        assert!(e.contains("is stale: line"), "{e}");
        assert!(
            e.contains("stopTime=\"10\"") && e.contains("stopTime=\"20\""),
            "{e}"
        );
        assert!(e.contains(COMMAND), "{e}");

        std::fs::write(&path, xml.replace('\n', "\r\n")).unwrap();
        let e = check_committed(&path, &xml, COMMAND).unwrap_err();
        assert!(e.contains("line endings"), "{e}");

        std::fs::remove_file(&path).unwrap();
        let e = check_committed(&path, &xml, COMMAND).unwrap_err();
        assert!(e.contains("cannot read") && e.contains(COMMAND), "{e}");
    }
}
