//! Helpers shared by the integration tests: running the `rackdrill` binary, and the shipped URDF
//! files' check.
//!
//! Every test file that declares `mod common;` compiles this module and uses only some of it, so
//! the unused rest is not dead code of the project: hence the allowance.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

/// Runs the `rackdrill` binary with `args` from the crate root (the scenarios' relative paths).
pub fn rackdrill(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rackdrill"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("binary runs")
}

/// The JSON document a successful [`rackdrill`] run prints; fails the test with the run's
/// stderr otherwise.
pub fn rackdrill_json(args: &[&str]) -> serde_json::Value {
    let out = rackdrill(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

/// Asserts that every `(name, text)` of `files` is the file `dir/name` as shipped; with
/// `RACKDRILL_WRITE_URDF` set it writes them first (regenerating the shipped rig).
pub fn shipped_files_are_current(dir: &Path, files: Vec<(&str, String)>) {
    for (name, text) in files {
        let path = dir.join(name);
        if std::env::var_os("RACKDRILL_WRITE_URDF").is_some() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &text).unwrap();
        }
        let shipped = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            shipped == text,
            "{} is stale or missing: regenerate with RACKDRILL_WRITE_URDF=1 cargo test --no-default-features --test prototype_urdf --test rig_urdf",
            path.display()
        );
    }
}
