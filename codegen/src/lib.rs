//! graspc's model compiler: loads a hand model (`model.toml` + URDF), builds the grasp's
//! equilibrium E(φ) (paper eq. 17) in a symbolic expression graph, differentiates it
//! exactly into Φ* (eqs. 29, 32), and emits straight-line Rust for both, or evaluates
//! them with the interpreter.
#![deny(missing_docs)]

pub mod builder;
pub mod emit;
pub mod errors;
pub mod expr;
pub mod grasp;
pub mod interp;
pub mod kinematics;
pub mod limits;
pub mod model;
pub mod names;
pub mod num;
pub mod shape;

use std::path::{Path, PathBuf};

pub use builder::Builder;
pub use errors::{CodegenError, ModelError};
pub use grasp::GraspSystem;
pub use interp::Interpreted;
pub use model::{LoadOptions, Model};

/// Load a model directory and build its grasp system.
pub fn build_system(dir: &Path) -> Result<GraspSystem, ModelError> {
    build_system_locked(dir, &[])
}

/// [`build_system`] with the joints `lock` locked in addition to those the model file
/// locks ([`Model::lock`]; the CLI's `--lock`).
pub fn build_system_locked(dir: &Path, lock: &[String]) -> Result<GraspSystem, ModelError> {
    build_system_with(dir, &LoadOptions::new().with_lock(lock))
}

/// [`build_system`] of the model read with the options `opts` ([`model::load_with`]).
pub fn build_system_with(dir: &Path, opts: &LoadOptions) -> Result<GraspSystem, ModelError> {
    let m = model::load_with(dir, opts)?;
    let sys = GraspSystem::build(m);
    if sys.graph.overflowed() {
        return Err(limits::exceeded(
            &dir.join("model.toml"),
            "number of expression-graph nodes",
            limits::MAX_GRAPH_NODES as u64 + 1,
            limits::MAX_GRAPH_NODES as u64,
        ));
    }
    Ok(sys)
}

/// Generate the Rust source for the model in `dir`.
pub fn generate(dir: &Path) -> Result<String, CodegenError> {
    let sys = build_system(dir)?;
    emit::emit(&sys)
}

/// A content hash (SHA-256, hex) of everything the generator reads for the model in
/// `dir` — the generator's version, `model.toml` and the URDF it names — so that a
/// binary can tell whether its compiled-in code is that model's without generating it
/// again. A file that is missing, not a regular file, or larger than 64 MiB enters the
/// hash as unreadable (so it never matches; loading the model then names the problem).
pub fn input_hash(dir: &Path) -> String {
    use sha2::{Digest, Sha256};
    #[derive(serde::Deserialize)]
    struct UrdfField {
        urdf: Option<String>,
    }
    fn read_bounded(p: &Path) -> Option<Vec<u8>> {
        let md = std::fs::metadata(p).ok()?;
        if !md.is_file() || md.len() > 64 << 20 {
            return None;
        }
        std::fs::read(p).ok()
    }
    let mut h = Sha256::new();
    let mut part = |name: &str, bytes: Option<&[u8]>| {
        h.update(name.as_bytes());
        match bytes {
            Some(b) => {
                h.update((b.len() as u64).to_le_bytes());
                h.update(b);
            }
            None => h.update(b"unreadable"),
        }
    };
    part(emit::GENERATOR, Some(b""));
    let toml_bytes = read_bounded(&dir.join("model.toml"));
    part("model.toml", toml_bytes.as_deref());
    let urdf = toml_bytes
        .as_deref()
        .and_then(|b| std::str::from_utf8(b).ok())
        .and_then(|t| toml::from_str::<UrdfField>(t).ok())
        .and_then(|u| u.urdf);
    if let Some(u) = urdf {
        part("urdf", read_bounded(&dir.join(u)).as_deref());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// The model directories (those with a `model.toml`) under `models_dir`, sorted by name.
pub fn model_dirs(models_dir: &Path) -> Result<Vec<PathBuf>, ModelError> {
    let rd = std::fs::read_dir(models_dir).map_err(|source| ModelError::Io {
        file: models_dir.to_path_buf(),
        source,
    })?;
    let mut dirs: Vec<PathBuf> = rd
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.join("model.toml").is_file())
        .collect();
    dirs.sort();
    Ok(dirs)
}
