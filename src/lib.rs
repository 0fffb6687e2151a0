//! graspc: grasp compliance regulation for synergistic, variable-stiffness robotic hands.
//!
//! The library facade over the generator ([`graspc_codegen`]), the solvers
//! ([`graspc_runtime`]) and the models compiled in by `build.rs` ([`compiled`]).
#![deny(missing_docs)]

/// Print to stdout, ignoring a closed pipe (`graspc ... | head` must not panic).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout().lock(), $($t)*);
    }};
}
/// [`say!`] with a newline.
macro_rules! sayln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($t)*);
    }};
}

#[macro_use]
pub mod compiled;
pub mod api;
pub mod cli;
pub mod errors;
pub mod example;
pub mod interpreted;
pub mod loaded;
pub mod paper;
pub mod regulation;
pub mod report;
pub mod sweep;

pub use interpreted::InterpretedModel;

pub use graspc_codegen as codegen;
pub use graspc_runtime as runtime;
