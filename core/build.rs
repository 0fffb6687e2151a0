//! Runs the graspc generator on every model under `models/` and writes the code into
//! OUT_DIR through `graspc_codegen::Builder` (the one implementation a user's own
//! `build.rs` uses too): one `<id>.rs` per model and the index `graspc_models.rs`, which
//! `core/src/compiled.rs` includes, and `with_compiled_model.rs`, the core's dispatch
//! macro over them.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    // invariant: cargo always sets both for build scripts
    let root = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    // the shipped models sit at the repository root, beside this crate; the folder is
    // watched so that an added or removed model regenerates
    let models = Path::new(&root).join("..").join("models");
    println!("cargo::rerun-if-changed={}", models.display());
    let dirs = match graspc_codegen::model_dirs(&models) {
        Ok(d) => d,
        Err(e) => fail(&e.to_string()),
    };
    let builder = dirs
        .iter()
        .fold(graspc_codegen::Builder::new(), |b, d| b.model(d))
        .out_dir(&out)
        .emit_rerun_if_changed(true);
    let generated = match builder.generate_models() {
        Ok(g) => g,
        Err(e) => fail(&e.to_string()),
    };
    let arms: Vec<String> = generated
        .iter()
        .map(|g| {
            format!(
                "{:?} => {{ let $m = $crate::compiled::{}; Some($body) }}",
                g.name, g.type_name
            )
        })
        .collect();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "/// Run `$body` with `$m` bound to the compiled model named `$name` (None if there is none).\n\
         #[macro_export]\nmacro_rules! with_compiled_model {{ ($name:expr, |$m:ident| $body:expr) => {{ match $name {{ {} _ => None }} }}; }}",
        arms.join(", ")
    );
    let file = Path::new(&out).join("with_compiled_model.rs");
    if let Err(e) = std::fs::write(&file, text) {
        fail(&format!("cannot write {}: {e}", file.display()));
    }
}

fn fail(msg: &str) -> ! {
    eprintln!("graspc build: {msg}");
    std::process::exit(1)
}
