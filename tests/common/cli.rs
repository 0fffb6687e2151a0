//! Running the `graspc` binary from an integration test (included by the tests that
//! run it as `#[path = "common/cli.rs"] mod cli;`; not part of `common`, which the
//! binary's own unit tests also include and which therefore cannot name the binary).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `graspc ARGS` run from the repository's root, its output captured.
pub fn graspc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("graspc runs")
}

/// The command's stdout as JSON (a panic naming stdout and stderr otherwise).
pub fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}): {}\nstderr: {}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

/// The command's stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// A fresh, empty directory `GROUP/NAME` under the test target's temporary directory.
pub fn tmp(group: &str, name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(group)
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// The four-finger test hand (tests/data/four_finger: a metre URDF the project does not
/// ship) placed on a 30 mm ball centred at (0, 0, 60) mm by `graspc place`, written to
/// `dir/four`; the placed model's directory.
pub fn placed_four_finger(dir: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/four_finger");
    let out = dir.join("four");
    let o = graspc(&[
        "place",
        src.to_str().expect("utf-8 path"),
        "--object",
        "sphere",
        "--radius",
        "30",
        "--center",
        "0,0,60",
        "-o",
        out.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(0), "place: {}", stderr(&o));
    out
}
