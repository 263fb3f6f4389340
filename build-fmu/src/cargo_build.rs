//! Running cargo as a subprocess: the workspace layout and the release cdylib
//! of one FMU package.
//!
//! Each FMU is built by its own `cargo build -p <package>`, so each shared
//! object holds its own package and dependencies only.

use std::path::PathBuf;
use std::process::{Command, Stdio};

use serde_json::Value;

/// The cargo that runs this tool (`CARGO` is set by `cargo run`), else `cargo`.
fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// The workspace's target directory, from `cargo metadata`, so
/// `CARGO_TARGET_DIR` and config are honoured.
pub fn target_dir() -> Result<PathBuf, String> {
    let output = cargo()
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run `cargo metadata`: {e}"))?;
    if !output.status.success() {
        return Err(format!("`cargo metadata` failed ({})", output.status));
    }
    let metadata: Value = serde_json::from_slice(&output.stdout)
        .map_err(|e| format!("`cargo metadata` printed no JSON: {e}"))?;
    metadata["target_directory"]
        .as_str()
        .map(PathBuf::from)
        .ok_or_else(|| "`cargo metadata` has no `target_directory`".to_owned())
}

/// The cargo profile of a build.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Profile {
    /// What FMUs ship with.
    Release,
    /// Quicker to build, for tests of the packaging itself.
    Dev,
}

/// Builds `package`'s library and returns the path of its shared object (`lib<lib_name>.so`), read from
/// cargo's artifact messages.
pub fn build_cdylib(package: &str, lib_name: &str, profile: Profile) -> Result<PathBuf, String> {
    let mut command = cargo();
    command.args(["build", "--lib", "-p", package]);
    if profile == Profile::Release {
        command.arg("--release");
    }
    let output = command
        .arg("--message-format=json-render-diagnostics")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run `cargo build -p {package}`: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "`cargo build --lib -p {package}` ({profile:?}) failed ({}); see the compiler output above",
            output.status
        ));
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    shared_object(&stdout, lib_name).ok_or_else(|| {
        format!(
            "`cargo build -p {package}` built no cdylib named `{lib_name}`; \
             does the package have `crate-type = [\"cdylib\", ...]` and `name = \"{lib_name}\"` in [lib]?"
        )
    })
}

/// Runs `package`'s `tests/model_description.rs` with
/// [`fmi2_describe::committed::PUBLISH_VARIABLE`] set to `dir`: the test
/// checks the committed model description against the crate's variable
/// table and writes the description and documentation to publish into
/// `dir` (build-fmu links no FMU crate, so the crate's own test writes them).
pub fn publish_description(
    package: &str,
    profile: Profile,
    dir: &std::path::Path,
) -> Result<(), String> {
    let mut command = cargo();
    command.args(["test", "-p", package, "--test", "model_description"]);
    if profile == Profile::Release {
        command.arg("--release");
    }
    let status = command
        .arg("--quiet")
        .env(fmi2_describe::committed::PUBLISH_VARIABLE, dir)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .status()
        .map_err(|e| {
            format!("cannot run `cargo test -p {package} --test model_description`: {e}")
        })?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "`cargo test -p {package} --test model_description` failed ({status}): see its message above; after a change of the variable table run `{}`",
            fmi2_describe::committed::REGENERATE_COMMAND
        ))
    }
}

/// The `.so` of the cdylib target `lib_name` among cargo's JSON messages.
fn shared_object(messages: &str, lib_name: &str) -> Option<PathBuf> {
    messages
        .lines()
        .filter_map(|line| serde_json::from_str::<Value>(line).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["target"]["name"] == lib_name)
        .filter(|m| {
            m["target"]["kind"]
                .as_array()
                .is_some_and(|kinds| kinds.iter().any(|k| k == "cdylib"))
        })
        .flat_map(|m| {
            m["filenames"]
                .as_array()
                .cloned()
                .unwrap_or_default()
                .into_iter()
        })
        .filter_map(|f| f.as_str().map(PathBuf::from))
        .find(|f| f.extension().is_some_and(|e| e == "so"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_cdylib_among_artifact_messages() {
        let messages = r#"{"reason":"compiler-artifact","target":{"name":"nalgebra","kind":["lib"]},"filenames":["/t/release/libnalgebra.rlib"]}
not json
{"reason":"compiler-artifact","target":{"name":"Baseline","kind":["cdylib","rlib"]},"filenames":["/t/release/libBaseline.so","/t/release/libBaseline.rlib"]}
{"reason":"build-finished","success":true}"#;
        assert_eq!(
            shared_object(messages, "Baseline"),
            Some(PathBuf::from("/t/release/libBaseline.so"))
        );
        assert_eq!(shared_object(messages, "nalgebra"), None, "rlib only");
        assert_eq!(shared_object(messages, "FlexGear"), None, "not built");
    }

    #[test]
    fn target_dir_is_the_workspace_target() {
        let dir = target_dir().expect("cargo metadata works in the workspace");
        assert!(dir.is_absolute(), "{dir:?}");
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap();
        assert!(
            dir.starts_with(root) || std::env::var_os("CARGO_TARGET_DIR").is_some(),
            "{dir:?}"
        );
    }
}
