//! graspc's model compiler: loads a hand model (`model.toml` + URDF), builds the grasp's
//! equilibrium E(φ) (paper eq. 17) in a symbolic expression graph, differentiates it
//! exactly into Φ* (eqs. 29, 32), and emits straight-line Rust for both, or evaluates
//! them with the interpreter.
#![deny(missing_docs)]

pub mod emit;
pub mod errors;
pub mod expr;
pub mod grasp;
pub mod interp;
pub mod kinematics;
pub mod model;
pub mod shape;

use std::path::{Path, PathBuf};

pub use errors::{CodegenError, ModelError};
pub use grasp::GraspSystem;
pub use interp::Interpreted;
pub use model::Model;

/// Load a model directory and build its grasp system.
pub fn build_system(dir: &Path) -> Result<GraspSystem, ModelError> {
    Ok(GraspSystem::build(model::load(dir)?))
}

/// Generate the Rust source for the model in `dir`.
pub fn generate(dir: &Path) -> Result<String, CodegenError> {
    let sys = build_system(dir)?;
    emit::emit(&sys)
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
