//! The `graspc` command-line tool's library: what the binary (`src/main.rs`) runs over the
//! typed [`graspc`] library — output files ([`output`]), drawings ([`draw`]), plots
//! ([`plots`]), the kernel benchmark command ([`bench`]), the placed model's directory
//! ([`placed`]); the exit statuses and the JSON error object are the library's
//! ([`graspc::schema`]). The command line
//! itself (clap, the commands, the paper and example runners, the tables) is the binary's
//! `cli` module.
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

pub mod bench;
pub mod commands;
pub mod draw;
pub mod flags;
pub mod models;
pub mod output;
pub mod placed;
pub mod plots;
