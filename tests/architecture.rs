//! The house (docs/design.md, "Architecture"): the typed library `graspc` (core/) and the
//! Python package built on it carry none of the command line's crates. Read from the lock
//! files: the closure of a package's locked dependencies over-approximates its normal
//! dependency tree (it also holds build and dev dependencies), so a crate absent from it
//! is certainly absent from `cargo tree -p graspc -e normal`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// What the command line owns: argument parsing, progress bars, CSV, plots and SVG.
const CLI_ONLY: &[&str] = &["clap", "indicatif", "csv", "plotters", "svg", "signal-hook"];

/// Every package the lock file `lock` resolves for `root`, `root` included.
fn closure(lock: &Path, root: &str) -> BTreeSet<String> {
    let text = std::fs::read_to_string(lock).expect("lock file");
    let t: toml::Table = toml::from_str(&text).expect("lock file is TOML");
    let mut deps: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for p in t["package"].as_array().expect("packages") {
        let name = p["name"].as_str().expect("name").to_string();
        let d = p.get("dependencies").and_then(|d| d.as_array());
        // an entry is `name` or `name version` (when two versions are locked)
        let list = d
            .into_iter()
            .flatten()
            .filter_map(|v| v.as_str())
            .map(|s| s.split(' ').next().unwrap_or(s).to_string());
        deps.entry(name).or_default().extend(list);
    }
    assert!(
        deps.contains_key(root),
        "{root} is not in {}",
        lock.display()
    );
    let mut seen = BTreeSet::new();
    let mut todo = vec![root.to_string()];
    while let Some(n) = todo.pop() {
        if seen.insert(n.clone()) {
            todo.extend(deps.get(&n).into_iter().flatten().cloned());
        }
    }
    seen
}

#[test]
fn the_core_library_has_none_of_the_command_lines_crates() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let core = closure(&root.join("Cargo.lock"), "graspc");
    // the closure is real: the core's own dependencies are in it
    for needed in ["graspc-runtime", "graspc-codegen", "nalgebra", "serde_json"] {
        assert!(
            core.contains(needed),
            "{needed} missing from graspc's closure"
        );
    }
    for c in CLI_ONLY {
        assert!(!core.contains(*c), "the core library depends on {c}");
    }
    assert!(!core.contains("graspc-cli"));
    // and the command line does carry them (the test reads the right graph)
    let cli = closure(&root.join("Cargo.lock"), "graspc-cli");
    for c in CLI_ONLY {
        assert!(cli.contains(*c), "graspc-cli does not depend on {c}");
    }
}

#[test]
fn the_python_package_builds_against_the_core_only() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // one lock file: the package is a workspace member (built by maturin in its target/)
    assert!(
        !root.join("python/Cargo.lock").exists(),
        "python/ has its own lock file again: its dependencies would not be the workspace's"
    );
    let py = closure(&root.join("Cargo.lock"), "graspc-python");
    assert!(py.contains("graspc"), "the Python package binds the core");
    assert!(
        !py.contains("graspc-cli"),
        "the Python package links the CLI"
    );
    for c in CLI_ONLY {
        assert!(!py.contains(*c), "the Python package depends on {c}");
    }
}
