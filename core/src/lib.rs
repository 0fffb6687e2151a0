//! graspc: grasp compliance regulation for synergistic, variable-stiffness robotic hands.
//!
//! The typed library: the models (compiled in by `build.rs` ([`compiled`]), loaded from
//! a directory and interpreted ([`interpreted`]), resolved by name ([`api::with_model`])),
//! the facade over the solvers of [`graspc_runtime`] ([`api`], [`regulation`]), the grasp
//! search ([`place`]), forward kinematics ([`fk`]), parallel sweeps ([`sweep`]) and the
//! interactive 3D view of a grasp ([`scene`], [`view`]: one self-contained HTML page). It
//! prints nothing and owns no process state; the `graspc` command line (the
//! `graspc-cli` crate) is built on it, and so is the Python package. docs/design.md,
//! "Architecture", draws the house.
#![deny(missing_docs)]

#[macro_use]
pub mod compiled;
pub mod analysis;
pub mod api;
pub mod design;
pub mod errors;
pub mod fk;
pub mod geometry;
pub mod input;
pub mod interpreted;
pub mod kernel_inputs;
pub mod loaded;
pub mod mjcf;
pub mod operating;
pub mod place;
pub mod preload;
pub mod regulation;
pub mod scene;
pub mod schema;
pub mod stop;
pub mod sweep;
pub mod target;
pub mod view;
pub mod visuals;

pub use analysis::{AnalyzeOptions, analyze};
pub use graspc_codegen::num;
pub use interpreted::InterpretedModel;

pub use graspc_codegen as codegen;
/// The just-in-time compiler (`jit` feature): models loaded at run time as machine code.
#[cfg(feature = "jit")]
pub use graspc_jit as jit;
pub use graspc_runtime as runtime;
