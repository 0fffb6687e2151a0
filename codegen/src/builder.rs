//! The generator as a build-dependency: a user's `build.rs` compiles their own hand
//! models into the crate, as `prost-build` does for protocol buffers.
//!
//! ```no_run
//! // build.rs of the user's crate (graspc-codegen in [build-dependencies])
//! fn main() {
//!     if let Err(e) = graspc_codegen::Builder::new().model("hands/leap").generate() {
//!         eprintln!("{e}");
//!         std::process::exit(1);
//!     }
//! }
//! ```
//!
//! [`Builder::generate`] writes one `<id>.rs` per model into `OUT_DIR` (`<id>` the
//! model's [`rust_identifier`](crate::names::rust_identifier)) and an index file,
//! `graspc_models.rs` by default, which the crate includes once (it needs neither `std`
//! nor `alloc`, so the crate may be `#![no_std]`; the generated code's one dependency is
//! `graspc-runtime`, which goes in `[dependencies]` with `default-features = false`):
//!
//! ```text
//! // src/lib.rs of the user's crate (tests/new_crate.rs builds one)
//! #![no_std]
//! include!(concat!(env!("OUT_DIR"), "/graspc_models.rs"));
//! // now `leap` is the generated module and `Leap` its model type, which implements
//! // graspc_runtime::GraspModel
//! ```
//!
//! The index holds, per model, `pub mod <id> { include!(…/<id>.rs) }` and `pub use
//! <id>::<Type>;` ([`type_name`](crate::emit::type_name)), then `MODELS` (the models'
//! names), `SOURCES` (name, generated source) and `INPUT_HASHES` (name,
//! [`input_hash`](crate::input_hash)). A build-dependency cannot export a macro to the
//! crate it builds, so the `include!` line above is the pattern, not a macro.
//!
//! Under cargo (when `CARGO` is set, as it is for build scripts) it prints
//! `cargo::rerun-if-changed` for each model's directory (cargo then watches every file
//! in it), its `model.toml`, the URDF and the SRDF it names (which may lie outside the
//! directory). Those are all the files the generator reads: it reads no meshes (they
//! shape collisions and drawings, not E), so a changed mesh does not regenerate.

// the example is a whole build.rs, whose `fn main` is the point
#![allow(clippy::needless_doctest_main)]

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::errors::CodegenError;

/// The default name of the index file in the output directory.
pub const INDEX_FILE: &str = "graspc_models.rs";

/// Compiles model directories into Rust files for a crate's `build.rs` (see the module).
#[derive(Debug, Clone, Default)]
pub struct Builder {
    models: Vec<PathBuf>,
    out_dir: Option<PathBuf>,
    index_file: Option<String>,
    rerun: Option<bool>,
}

/// One model [`Builder::generate_models`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeneratedModel {
    /// The model's name (its directory's name), as the generated `NAME` has it.
    pub name: String,
    /// Its Rust identifier: the generated module's and file's name.
    pub id: String,
    /// The model type's name (`pub use <id>::<type_name>;` in the index).
    pub type_name: String,
    /// The model directory, as given to [`Builder::model`].
    pub dir: PathBuf,
    /// The file written, `<out_dir>/<id>.rs`.
    pub file: PathBuf,
    /// The content hash of the model's inputs ([`crate::input_hash`]).
    pub input_hash: String,
    /// The generator's warnings on loading the model (as `graspc` prints them).
    pub warnings: Vec<String>,
}

impl Builder {
    /// A builder with no models, writing into `OUT_DIR`.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add the model in directory `dir` (its `model.toml` and the URDF it names);
    /// repeatable, one generated file per model. A relative path is taken from the
    /// current directory, which for a build script is the crate's root.
    pub fn model(mut self, dir: impl AsRef<Path>) -> Self {
        self.models.push(dir.as_ref().to_path_buf());
        self
    }

    /// Write into `dir` instead of the environment's `OUT_DIR`.
    pub fn out_dir(mut self, dir: impl AsRef<Path>) -> Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Name the index file `name` (in the output directory) instead of [`INDEX_FILE`].
    pub fn index_file(mut self, name: impl Into<String>) -> Self {
        self.index_file = Some(name.into());
        self
    }

    /// Print the `cargo::rerun-if-changed` lines (`true`) or not (`false`); by default
    /// they are printed when the `CARGO` environment variable is set, i.e. under cargo.
    pub fn emit_rerun_if_changed(mut self, yes: bool) -> Self {
        self.rerun = Some(yes);
        self
    }

    /// Generate every model and write the files (see the module); the first model that
    /// does not load stops it with that model's error.
    pub fn generate(self) -> Result<(), CodegenError> {
        self.generate_models().map(|_| ())
    }

    /// [`Builder::generate`], returning what it wrote, in the order the models were
    /// added.
    pub fn generate_models(self) -> Result<Vec<GeneratedModel>, CodegenError> {
        let out = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(CodegenError::NoOutDir)?,
        };
        let rerun = self
            .rerun
            .unwrap_or_else(|| std::env::var_os("CARGO").is_some());
        let mut done: Vec<GeneratedModel> = Vec::new();
        for dir in &self.models {
            let m = generate_one(dir, &out, rerun)?;
            if let Some(other) = done.iter().find(|g| g.id == m.id) {
                return Err(CodegenError::SameIdentifier {
                    first: other.name.clone(),
                    second: m.name,
                    id: m.id,
                });
            }
            done.push(m);
        }
        let file = out.join(self.index_file.as_deref().unwrap_or(INDEX_FILE));
        std::fs::write(&file, index(&done)).map_err(|source| CodegenError::Write {
            file: file.clone(),
            source,
        })?;
        Ok(done)
    }
}

/// Generate the model in `dir` into `out/<id>.rs`, printing its rerun lines when `rerun`.
fn generate_one(dir: &Path, out: &Path, rerun: bool) -> Result<GeneratedModel, CodegenError> {
    let watch = |p: &Path| {
        if rerun {
            println!("cargo::rerun-if-changed={}", p.display());
        }
    };
    // before loading: a model that fails to load is watched too
    watch(dir);
    watch(&dir.join("model.toml"));
    let sys = crate::build_system(dir)?;
    watch(&sys.model.urdf_file);
    if let Some(srdf) = &sys.model.srdf_file {
        watch(srdf);
    }
    let code = crate::emit::emit(&sys)?;
    let name = sys.model.name.clone();
    let id = crate::names::rust_identifier(&name);
    let file = out.join(format!("{id}.rs"));
    std::fs::write(&file, &code).map_err(|source| CodegenError::Write {
        file: file.clone(),
        source,
    })?;
    Ok(GeneratedModel {
        type_name: crate::emit::type_name(&name),
        input_hash: crate::input_hash(dir),
        warnings: sys.model.warnings.clone(),
        dir: dir.to_path_buf(),
        file,
        name,
        id,
    })
}

/// The index file's text: a module and a re-export per model, then `MODELS`, `SOURCES`
/// and `INPUT_HASHES`. The generated files are included by paths relative to the index
/// (they sit beside it), so the index works from any output directory.
fn index(models: &[GeneratedModel]) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "// @generated by {}: the index of the generated models. Do not edit.\n",
        crate::emit::GENERATOR
    ));
    for g in models {
        let _ = writeln!(
            s,
            "/// Generated code of model {name:?}.\n\
             #[allow(clippy::all, clippy::pedantic, unused, missing_docs, rustdoc::broken_intra_doc_links)]\n\
             pub mod {id} {{ include!(\"{id}.rs\"); }}\n\
             pub use {id}::{ty};",
            name = g.name,
            id = g.id,
            ty = g.type_name
        );
    }
    let list: Vec<String> = models.iter().map(|g| format!("{:?}", g.name)).collect();
    let _ = writeln!(
        s,
        "/// Names of the generated models.\npub const MODELS: &[&str] = &[{}];",
        list.join(", ")
    );
    let srcs: Vec<String> = models
        .iter()
        .map(|g| format!("({:?}, include_str!(\"{}.rs\"))", g.name, g.id))
        .collect();
    let _ = writeln!(
        s,
        "/// The generated source of every model, as built.\npub const SOURCES: &[(&str, &str)] = &[{}];",
        srcs.join(", ")
    );
    let hashes: Vec<String> = models
        .iter()
        .map(|g| format!("({:?}, \"{}\")", g.name, g.input_hash))
        .collect();
    let _ = writeln!(
        s,
        "/// The content hash of every model's inputs (`graspc_codegen::input_hash`), as built.\npub const INPUT_HASHES: &[(&str, &str)] = &[{}];",
        hashes.join(", ")
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../models")
            .join(name)
    }

    /// A fresh directory under the system's temporary directory.
    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("graspc-builder-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("scratch dir");
        d
    }

    #[test]
    fn writes_each_model_as_generate_does_and_an_index_of_them() {
        let out = scratch("two");
        let done = Builder::new()
            .model(shipped("rrr2d"))
            .model(shipped("pinch3d"))
            .out_dir(&out)
            .emit_rerun_if_changed(false)
            .generate_models()
            .expect("the shipped models generate");
        let names: Vec<_> = done
            .iter()
            .map(|g| (g.id.as_str(), g.type_name.as_str()))
            .collect();
        assert_eq!(names, [("rrr2d", "Rrr2d"), ("pinch3d", "Pinch3d")]);
        for g in &done {
            let written = std::fs::read_to_string(out.join(format!("{}.rs", g.id))).expect("file");
            assert_eq!(written, crate::generate(&g.dir).expect("generates"));
            assert_eq!(g.input_hash, crate::input_hash(&g.dir));
        }
        let index = std::fs::read_to_string(out.join(INDEX_FILE)).expect("index");
        assert!(index.contains("pub mod rrr2d { include!(\"rrr2d.rs\"); }\npub use rrr2d::Rrr2d;"));
        assert!(index.contains("pub const MODELS: &[&str] = &[\"rrr2d\", \"pinch3d\"];"));
        assert!(index.contains("include_str!(\"pinch3d.rs\")"));
        // the index parses as Rust items
        syn::parse_file(&index).expect("the index is Rust");
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn refuses_two_models_of_one_identifier_and_reports_a_bad_model() {
        let base = scratch("same");
        for n in ["a-b", "a_b"] {
            let d = base.join(n);
            std::fs::create_dir_all(&d).expect("dir");
            for f in ["model.toml", "rrr2d.urdf"] {
                std::fs::copy(shipped("rrr2d").join(f), d.join(f)).expect("copy");
            }
        }
        let e = Builder::new()
            .model(base.join("a-b"))
            .model(base.join("a_b"))
            .out_dir(base.join("a-b"))
            .emit_rerun_if_changed(false)
            .generate()
            .expect_err("one identifier");
        assert!(
            matches!(&e, CodegenError::SameIdentifier { id, .. } if id == "a_b"),
            "{e}"
        );
        assert!(e.to_string().contains("rename one"));
        let e = Builder::new()
            .model(base.join("missing"))
            .out_dir(&base)
            .emit_rerun_if_changed(false)
            .generate()
            .expect_err("no model there");
        assert!(matches!(e, CodegenError::Model(_)), "{e}");
        let _ = std::fs::remove_dir_all(&base);
    }
}
