//! The library's error type: everything that can go wrong, each with a stable kind
//! ([`Error::kind`]); the exit status and JSON object the CLI gives each are in
//! [`crate::schema`].

use std::path::PathBuf;

use graspc_codegen::{CodegenError, ModelError};
use graspc_runtime::RuntimeError;

/// An error of the graspc library.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The model directory or its files are invalid.
    #[error(transparent)]
    Model(Box<ModelError>),
    /// Code generation failed.
    #[error(transparent)]
    Codegen(Box<CodegenError>),
    /// No compiled-in model and no model directory of that name.
    #[error("unknown model `{name}`: not a directory with a model.toml and not a compiled-in model ({})", known.join(", "))]
    UnknownModel {
        /// What was given.
        name: String,
        /// The compiled-in models.
        known: Vec<String>,
    },
    /// An argument is invalid.
    #[error("{option}: {message}")]
    Usage {
        /// The argument, as the library names it (`kq`, `kq_start`, `target`, ...; the
        /// command line shows its flag, `--kq`).
        option: String,
        /// What is wrong.
        message: String,
    },
    /// An input file (state, target, configuration target) is invalid.
    #[error("{}: {message}", file.display())]
    InputFile {
        /// The file.
        file: PathBuf,
        /// What is wrong (field, expected vs found).
        message: String,
    },
    /// The solvers failed (singular Φ_d*, non-finite values, ...).
    #[error("numerical failure: {0}")]
    Numerical(#[from] RuntimeError),
    /// Φ_d* is singular or too ill-conditioned at the state: the grasp does not
    /// determine these variables.
    #[error("the grasp is singular at this state: Φ_d* has estimated rcond {rcond:.1e}; the equilibrium does not determine {}", variables.join(", "))]
    Singular {
        /// Estimated reciprocal condition number of the scaled Φ_d*.
        rcond: f64,
        /// Names of the φ_d entries dominating the near-null direction.
        variables: Vec<String>,
    },
    /// NaN or ∞ was produced while evaluating the model.
    #[error("the model produced a non-finite {what} (entry {entry}) at the state {state}")]
    NonFinite {
        /// The quantity (`residual`, `jacobian_d`, ...).
        what: String,
        /// The entry, named where possible.
        entry: String,
        /// The state where it happened (a short summary).
        state: String,
    },
    /// The equilibrium solve did not converge.
    #[error(
        "the equilibrium solve did not converge ({reason}{detail}); residual per row group: {groups}"
    )]
    NoEquilibrium {
        /// The solver's stop reason.
        reason: String,
        /// What the stop means (empty, or `": "` and an explanation).
        detail: &'static str,
        /// ‖E‖_∞ per row group, in the rows' units.
        groups: String,
        /// The best (last accepted) state of the solve, when there is one.
        best: Option<Box<crate::api::State>>,
    },
    /// Writing the result to standard output failed (a full disk, an I/O error); the
    /// result is lost, so the command fails.
    #[error("cannot write the result to standard output: {0}")]
    Stdout(std::io::Error),
    /// A mesh of the URDF cannot be used: its name leaves the package roots, names an
    /// unknown package, or the file cannot be parsed.
    #[error("{}: link `{link}`'s mesh `{mesh}`: {message}", file.display())]
    Mesh {
        /// The URDF.
        file: PathBuf,
        /// The link.
        link: String,
        /// The mesh name as the URDF gives it.
        mesh: String,
        /// What is wrong.
        message: String,
    },
    /// `graspc place` found no posture that puts every contact on the object.
    #[error("{message}")]
    Placement {
        /// The worst contact.
        contact: String,
        /// Why the search ended (`finished`, `evaluation_budget`, `time_limit`).
        stop_reason: &'static str,
        /// What was reached (distance, normal error, penetration).
        message: String,
    },
    /// The operation needs a part of graspc this build was compiled without (a cargo
    /// feature of the `graspc` crate; the command line and the Python package have all).
    #[error(
        "{what} needs graspc built with its `{feature}` feature (the command line and the Python package have it; a library user adds `features = [\"{feature}\"]` to the graspc dependency)"
    )]
    FeatureDisabled {
        /// The cargo feature (`hull`, `collision`).
        feature: &'static str,
        /// What needs it.
        what: &'static str,
    },
}

impl From<ModelError> for Error {
    fn from(e: ModelError) -> Self {
        Error::Model(Box::new(e))
    }
}

impl From<CodegenError> for Error {
    fn from(e: CodegenError) -> Self {
        match e {
            CodegenError::Model(m) => Error::Model(Box::new(m)),
            other => Error::Codegen(Box::new(other)),
        }
    }
}

impl Error {
    /// [`Error::UnknownModel`] for `name`, listing the compiled-in models.
    pub fn unknown_model(name: impl Into<String>) -> Self {
        Error::UnknownModel {
            name: name.into(),
            known: crate::compiled::MODELS
                .iter()
                .map(|s| s.to_string())
                .collect(),
        }
    }

    /// A stable one-word name of the error's kind, the `error.kind` of the JSON error
    /// object (docs/cli.md, "Exit status and errors").
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Model(m) => match **m {
                ModelError::Limit { .. } => "limit",
                _ => "model",
            },
            Error::Codegen(c) => match **c {
                CodegenError::Write { .. } => "output",
                _ => "internal",
            },
            Error::UnknownModel { .. } => "unknown_model",
            Error::Usage { .. } => "usage",
            Error::InputFile { .. } => "input_file",
            Error::Numerical(_) => "numerical",
            Error::Singular { .. } => "singular",
            Error::NonFinite { .. } => "non_finite",
            Error::NoEquilibrium { .. } => "no_equilibrium",
            Error::Stdout(_) => "output",
            Error::Placement { .. } => "placement",
            Error::Mesh { .. } => "mesh",
            Error::FeatureDisabled { .. } => "feature_disabled",
        }
    }
}
