//! graspc: grasp compliance regulation for synergistic, variable-stiffness robotic hands.
//!
//! The library facade over the generator ([`graspc_codegen`]), the solvers
//! ([`graspc_runtime`]) and the models compiled in by `build.rs` ([`compiled`]).
#![deny(missing_docs)]

pub mod compiled;
pub mod interpreted;

pub use interpreted::InterpretedModel;

pub use graspc_codegen as codegen;
pub use graspc_runtime as runtime;
