//! Per-model crates (issue 31, item 3): `graspc new-crate` writes a crate outside the
//! workspace for a hand the test writes itself; the crate's build.rs runs
//! `graspc_codegen::Builder`, its `#![no_std]` library builds, and its own test solves
//! the start state to the answer `graspc compliance` gives for the same hand.
//!
//! The crate depends on this repository's crates by path (`--path-deps`) with the
//! workspace's Cargo.lock copied in, and builds `--offline` into one target directory
//! kept under the workspace's target/ (`target/new-crate`), so a second run compiles only
//! the crate itself.

#[path = "common/cli.rs"]
mod cli;
#[path = "common/mesh.rs"]
mod mesh;
#[path = "common/pinch.rs"]
mod pinch;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use cli::{graspc, json, stderr};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The two-finger planar pinch of tests/common/pinch.rs, with a visual mesh on its left
/// finger (an ASCII STL beside the URDF), in `dir/two-finger`.
fn hand(dir: &Path) -> PathBuf {
    let model = pinch::pinch(&dir.join("two-finger"), "", "");
    let urdf = model.join("pinch.urdf");
    let text = std::fs::read_to_string(&urdf).expect("urdf");
    let with_mesh = text.replace(
        r#"<link name="lf"/>"#,
        r#"<link name="lf"><visual><geometry><mesh filename="meshes/pad.stl"/></geometry></visual></link>"#,
    );
    assert_ne!(text, with_mesh, "the pinch's URDF has its left finger link");
    std::fs::write(&urdf, with_mesh).expect("urdf");
    std::fs::create_dir_all(model.join("meshes")).expect("meshes/");
    let pad = mesh::ascii_stl(&mesh::box_triangles([-2.0, -3.0, -3.0], [0.0, 3.0, 3.0]));
    std::fs::write(model.join("meshes/pad.stl"), pad).expect("stl");
    model
}

/// `cargo ARGS` in the crate `dir`, offline, into the shared target directory.
fn cargo(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO"))
        .arg(args[0])
        .arg("--offline")
        .args(&args[1..])
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", root().join("target/new-crate"))
        .output()
        .expect("cargo runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The numbers after `graspc-start KEY` in the crate test's output (`[a, b, …]`).
fn printed(out: &str, key: &str) -> Vec<f64> {
    let prefix = format!("graspc-start {key} ");
    let line = out
        .lines()
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("no `{prefix}` line in the crate test's output:\n{out}"));
    line.trim_matches(|c| c == '[' || c == ']')
        .split(',')
        .map(|x| x.trim().parse().expect("a number"))
        .collect()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    let mut out = Vec::new();
    match v {
        serde_json::Value::Array(a) => a.iter().for_each(|x| out.extend(numbers(x))),
        serde_json::Value::Number(n) => out.push(n.as_f64().expect("f64")),
        other => panic!("not a number: {other}"),
    }
    out
}

/// Entries agree within `tol` of the larger vector's largest entry (at least 1).
fn assert_close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let scale = a.iter().chain(b).fold(1.0_f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * scale,
            "{what}[{k}]: crate {x:e} vs graspc {y:e}"
        );
    }
}

#[test]
fn a_new_crate_outside_the_workspace_builds_no_std_and_solves_its_start_state() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let base = tmp.path().canonicalize().expect("temp dir");
    assert!(
        !base.starts_with(root()),
        "the crate must lie outside the workspace"
    );
    let model = hand(&base);
    let krate = base.join("two_finger_crate");
    let o = graspc(&[
        "new-crate",
        "--model",
        model.to_str().expect("utf-8"),
        "-o",
        krate.to_str().expect("utf-8"),
        "--path-deps",
        root().to_str().expect("utf-8"),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "new-crate: {}", stderr(&o));
    let j = json(&o);
    assert_eq!(j["package"], "two_finger_crate");
    assert_eq!(j["model"], "two-finger");
    assert_eq!(j["module"], "two_finger");
    assert_eq!(j["type"], "TwoFinger");

    // the files, and the model copied whole: the mesh under its new name, byte for byte
    let read =
        |p: &str| std::fs::read_to_string(krate.join(p)).unwrap_or_else(|e| panic!("{p}: {e}"));
    let manifest = read("Cargo.toml");
    assert!(
        manifest.contains("name = \"two_finger_crate\""),
        "{manifest}"
    );
    assert!(
        manifest.contains(&format!(
            "graspc-runtime = {{ version = \"{}\"",
            env!("CARGO_PKG_VERSION")
        )),
        "{manifest}"
    );
    assert!(manifest.contains("default-features = false"), "{manifest}");
    assert!(manifest.contains("[build-dependencies]\n") && manifest.contains("graspc-codegen"));
    assert!(
        !manifest.contains("graspc = "),
        "no facade without --facade: {manifest}"
    );
    assert!(read("build.rs").contains("Builder::new()"));
    assert!(read("src/lib.rs").contains("#![no_std]"));
    let urdf_copy = read("models/two-finger/pinch.urdf");
    assert!(
        urdf_copy.contains(r#"filename="meshes/1_pad.stl""#),
        "{urdf_copy}"
    );
    assert_eq!(
        std::fs::read(krate.join("models/two-finger/meshes/1_pad.stl")).expect("mesh copy"),
        std::fs::read(model.join("meshes/pad.stl")).expect("mesh")
    );
    assert_eq!(
        read("models/two-finger/model.toml"),
        std::fs::read_to_string(model.join("model.toml")).expect("model.toml"),
        "the model.toml copy is the source's (its urdf already names a file beside it)"
    );
    std::fs::copy(root().join("Cargo.lock"), krate.join("Cargo.lock")).expect("Cargo.lock");

    // its own test: build.rs generates, the lib builds, the start state solves
    let t = cargo(&krate, &["test", "--", "--nocapture"]);
    let out = text(&t.stdout);
    assert!(
        t.status.success(),
        "cargo test in the new crate failed:\n{out}\n{}",
        text(&t.stderr)
    );
    assert!(out.contains("test the_start_state_solves ... ok"), "{out}");
    let residual = printed(&out, "residual_inf");
    assert!(residual[0] <= 1e-9, "residual {residual:?}");

    // build.rs told cargo to rerun on the model's files
    let build = root().join("target/new-crate/debug/build");
    let outputs: Vec<String> = std::fs::read_dir(&build)
        .expect("target/new-crate/debug/build")
        .filter_map(|e| e.ok())
        .filter(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with("two_finger_crate-")
        })
        .filter_map(|e| std::fs::read_to_string(e.path().join("output")).ok())
        .collect();
    for line in [
        "cargo::rerun-if-changed=models/two-finger\n",
        "cargo::rerun-if-changed=models/two-finger/model.toml\n",
        "cargo::rerun-if-changed=models/two-finger/pinch.urdf\n",
    ] {
        assert!(
            outputs.iter().any(|o| o.contains(line)),
            "no {line:?} in the build script's output: {outputs:?}"
        );
    }

    // the same hand through graspc: the same equilibrium and C_g to 1e-9
    let c = graspc(&["compliance", model.to_str().expect("utf-8"), "--json"]);
    assert_eq!(c.status.code(), Some(0), "compliance: {}", stderr(&c));
    let cj = json(&c);
    let mut phi_d = Vec::new();
    for k in ["u", "f", "tau", "q", "eta"] {
        phi_d.extend(numbers(&cj["state"][k]));
    }
    assert_close("phi_d", &printed(&out, "phi_d"), &phi_d, 1e-9);
    let cg = numbers(&cj["compliance"]);
    assert_eq!(cg.len(), 9, "a planar C_g");
    assert!(cg.iter().any(|x| x.abs() > 1e-3), "a C_g that is not zero");
    assert_close("C_g", &printed(&out, "C_g"), &cg, 1e-9);

    // the no_std library on its own (a host build, as examples/nostd-check), with the
    // runtime's std feature off
    let b = cargo(&krate, &["build", "--lib"]);
    assert!(b.status.success(), "cargo build: {}", text(&b.stderr));
    let tree = cargo(&krate, &["tree", "-e", "normal", "-f", "{p} [{f}]"]);
    assert!(tree.status.success(), "cargo tree: {}", text(&tree.stderr));
    let tree = text(&tree.stdout);
    let runtime = tree
        .lines()
        .find(|l| l.contains("graspc-runtime"))
        .unwrap_or_else(|| panic!("no graspc-runtime in\n{tree}"));
    let features = runtime.rsplit_once('[').map_or("", |(_, f)| f);
    assert!(
        !features
            .split([',', ']'])
            .any(|f| f.trim() == "std" || f.trim() == "alloc"),
        "the runtime is built with std or alloc: {runtime}"
    );
    assert!(
        !tree.contains("graspc-codegen"),
        "codegen is a build-dependency only:\n{tree}"
    );
}

#[test]
fn new_crate_refuses_a_non_empty_directory_and_writes_nothing() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let model = hand(tmp.path());
    let krate = tmp.path().join("taken");
    std::fs::create_dir_all(&krate).expect("dir");
    std::fs::write(krate.join("notes.txt"), "mine").expect("a file");
    let o = graspc(&[
        "new-crate",
        "--model",
        model.to_str().expect("utf-8"),
        "-o",
        krate.to_str().expect("utf-8"),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let j = json(&o);
    assert_eq!(j["error"]["kind"], "output", "{j}");
    let msg = j["error"]["message"].as_str().expect("message");
    assert!(msg.contains("not empty") && msg.contains("taken"), "{msg}");
    let left: Vec<_> = std::fs::read_dir(&krate)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("notes.txt")]);
    assert_eq!(
        std::fs::read_to_string(krate.join("notes.txt")).expect("kept"),
        "mine"
    );

    // an empty directory is filled; a package name cargo would refuse is refused
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    let o = graspc(&[
        "new-crate",
        "--model",
        model.to_str().expect("utf-8"),
        "-o",
        empty.to_str().expect("utf-8"),
        "--name",
        "Bad Name",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--name"), "{}", stderr(&o));
    let o = graspc(&[
        "new-crate",
        "--model",
        model.to_str().expect("utf-8"),
        "-o",
        empty.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(empty.join("Cargo.toml").is_file() && empty.join("tests/start.rs").is_file());
}

/// `--facade`: the typed library as an optional dependency behind the feature `facade`;
/// the manifest resolves offline against the workspace's lock (no build: the facade's
/// dependencies are many).
#[test]
fn new_crate_facade_is_an_optional_dependency_that_resolves() {
    let tmp = tempfile::tempdir().expect("temp dir");
    let model = hand(tmp.path());
    let krate = tmp.path().join("with-facade");
    let o = graspc(&[
        "new-crate",
        "--model",
        model.to_str().expect("utf-8"),
        "-o",
        krate.to_str().expect("utf-8"),
        "--facade",
        "--path-deps",
        root().to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    std::fs::copy(root().join("Cargo.lock"), krate.join("Cargo.lock")).expect("Cargo.lock");
    let m = cargo(&krate, &["metadata", "--format-version", "1"]);
    assert!(m.status.success(), "cargo metadata: {}", text(&m.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&m.stdout).expect("metadata JSON");
    let pkg = meta["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .find(|p| p["name"] == "with-facade")
        .expect("the new package");
    assert_eq!(pkg["features"]["facade"][0], "dep:graspc");
    let facade = pkg["dependencies"]
        .as_array()
        .expect("dependencies")
        .iter()
        .find(|d| d["name"] == "graspc")
        .expect("graspc among the dependencies");
    assert_eq!(facade["optional"], true);
    assert!(read_lib(&krate).contains("#[cfg(feature = \"facade\")]\npub use graspc;"));
}

fn read_lib(krate: &Path) -> String {
    std::fs::read_to_string(krate.join("src/lib.rs")).expect("lib.rs")
}
