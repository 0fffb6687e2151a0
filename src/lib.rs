//! graspc: grasp compliance regulation for synergistic, variable-stiffness robotic hands.
//!
//! The library facade over the generator ([`graspc_codegen`]), the solvers
//! ([`graspc_runtime`]) and the models compiled in by `build.rs` ([`compiled`]).
#![deny(missing_docs)]

/// Print to stdout; a closed pipe (`graspc ... | head`) is ignored, any other write
/// error is remembered and fails the command ([`output::finish_stdout`]).
#[doc(hidden)]
#[macro_export]
macro_rules! say {
    ($($t:tt)*) => {{
        $crate::output::stdout_fmt(format_args!($($t)*));
    }};
}
/// [`say!`] with a newline.
#[doc(hidden)]
#[macro_export]
macro_rules! sayln {
    () => {{
        $crate::output::stdout_fmt(format_args!("\n"));
    }};
    ($($t:tt)*) => {{
        $crate::output::stdout_fmt(format_args!("{}\n", format_args!($($t)*)));
    }};
}

/// Print a line to stderr; a failing stderr is ignored (`eprintln!` would panic, and the
/// exit status already tells the story).
#[doc(hidden)]
#[macro_export]
macro_rules! note {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr().lock(), $($t)*);
    }};
}

#[macro_use]
pub mod compiled;
pub mod api;
pub mod bench;
pub mod convergence;
pub mod draw;
pub mod errors;
pub mod fk;
pub mod input;
pub mod interpreted;
pub mod loaded;
pub mod output;
pub mod place;
pub mod regulation;
pub mod stop;
pub mod sweep;
pub mod visuals;

pub use graspc_codegen::num;
pub use interpreted::InterpretedModel;

pub use graspc_codegen as codegen;
pub use graspc_runtime as runtime;
