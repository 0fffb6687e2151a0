//! Runs the graspc generator on every model under `models/` and writes the code into
//! OUT_DIR: one `<name>.rs` per model and `models.rs`, which `core/src/compiled.rs` includes.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    // invariant: cargo always sets both for build scripts
    let root = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    // the shipped models sit at the repository root, beside this crate
    let models = Path::new(&root).join("..").join("models");
    println!("cargo::rerun-if-changed={}", models.display());
    let dirs = match graspc_codegen::model_dirs(&models) {
        Ok(d) => d,
        Err(e) => fail(&e.to_string()),
    };
    let mut index = String::new();
    let mut names = Vec::new();
    for dir in &dirs {
        println!("cargo::rerun-if-changed={}", dir.display());
        if let Ok(rd) = std::fs::read_dir(dir) {
            let mut files: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
            files.sort();
            for f in files {
                println!("cargo::rerun-if-changed={}", f.display());
            }
        }
        let code = match graspc_codegen::generate(dir) {
            Ok(c) => c,
            Err(e) => fail(&e.to_string()),
        };
        let name = dir
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default()
            .to_string();
        // the module and its file are named by the model's Rust identifier (keywords and
        // other characters mangled, graspc_codegen::names); the name itself only appears
        // in string literals, escaped
        let id = graspc_codegen::names::rust_identifier(&name);
        if let Some((other, _, _)) = names.iter().find(|(_, i, _)| *i == id) {
            fail(&format!(
                "models {other:?} and {name:?} both have the Rust identifier `{id}`: rename one"
            ));
        }
        let file = Path::new(&out).join(format!("{id}.rs"));
        if let Err(e) = std::fs::write(&file, &code) {
            fail(&format!("cannot write {}: {e}", file.display()));
        }
        let ty = graspc_codegen::emit::type_name(&name);
        let _ = writeln!(
            index,
            "/// Generated code of model {name:?} (its directory under models/).\n\
             #[allow(clippy::all, clippy::pedantic, unused)]\n\
             pub mod {id} {{ include!(concat!(env!(\"OUT_DIR\"), \"/{id}.rs\")); }}\n\
             pub use {id}::{ty};"
        );
        names.push((name, id, ty));
    }
    let list: Vec<String> = names.iter().map(|(n, _, _)| format!("{n:?}")).collect();
    let _ = writeln!(
        index,
        "/// Names of the compiled-in models.\npub const MODELS: &[&str] = &[{}];",
        list.join(", ")
    );
    let srcs: Vec<String> = names
        .iter()
        .map(|(n, id, _)| {
            format!("({n:?}, include_str!(concat!(env!(\"OUT_DIR\"), \"/{id}.rs\")))")
        })
        .collect();
    let _ = writeln!(
        index,
        "/// The generated source of every compiled-in model, as built.\npub const SOURCES: &[(&str, &str)] = &[{}];",
        srcs.join(", ")
    );
    let hashes: Vec<String> = dirs
        .iter()
        .zip(&names)
        .map(|(d, (n, _, _))| format!("({n:?}, \"{}\")", graspc_codegen::input_hash(d)))
        .collect();
    let _ = writeln!(
        index,
        "/// The content hash of every compiled-in model's inputs (`graspc_codegen::input_hash`), as built.\npub const INPUT_HASHES: &[(&str, &str)] = &[{}];",
        hashes.join(", ")
    );
    let arms: Vec<String> = names
        .iter()
        .map(|(n, _, t)| format!("{n:?} => {{ let $m = $crate::compiled::{t}; Some($body) }}"))
        .collect();
    let _ = writeln!(
        index,
        "/// Run `$body` with `$m` bound to the compiled model named `$name` (None if there is none).\n\
         #[macro_export]\nmacro_rules! with_compiled_model {{ ($name:expr, |$m:ident| $body:expr) => {{ match $name {{ {} _ => None }} }}; }}",
        arms.join(", ")
    );
    let file = Path::new(&out).join("models.rs");
    if let Err(e) = std::fs::write(&file, index) {
        fail(&format!("cannot write {}: {e}", file.display()));
    }
}

fn fail(msg: &str) -> ! {
    eprintln!("graspc build: {msg}");
    std::process::exit(1)
}
