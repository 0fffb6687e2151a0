//! The `graspc` command-line tool (see `graspc --help` and docs/cli.md).

use std::process::ExitCode;

use clap::Parser;
use cli::{Cli, execute};

#[macro_use]
extern crate graspc_cli;

mod cli;

/// Standard output was closed (`graspc ... >&-`) when the process started.
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Looks at descriptor 1 before the Rust runtime starts: the runtime reopens a closed
/// standard descriptor on `/dev/null`, after which a closed stdout cannot be told from
/// `>/dev/null`, and a result printed to it would vanish with exit status 0. Run from
/// `.init_array` by the C runtime, before `main` and before the runtime's own start.
#[cfg(target_os = "linux")]
#[used]
#[unsafe(link_section = ".init_array")]
static LOOK_AT_STDOUT: extern "C" fn() = {
    extern "C" fn look() {
        // SAFETY: F_GETFD only reads the descriptor's flags; -1 means it is not open
        if unsafe { libc::fcntl(1, libc::F_GETFD) } == -1 {
            STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::Relaxed);
        }
    }
    look
};

fn main() -> ExitCode {
    graspc_cli::output::stdout_closed_at_start(
        STDOUT_CLOSED.load(std::sync::atomic::Ordering::Relaxed),
    );
    graspc_cli::output::remove_temporaries_on_signals();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            if !e.use_stderr() {
                // --help, --version
                let _ = e.print();
                return ExitCode::from(0);
            }
            let code = graspc::schema::EXIT_INPUT;
            // the JSON promise holds for a command line clap rejects, too
            if std::env::args().any(|a| a == "--json") {
                let msg = e.kind().to_string();
                let detail = e.to_string();
                let first = detail
                    .lines()
                    .next()
                    .unwrap_or(&msg)
                    .trim_start_matches("error: ");
                let v = serde_json::json!({
                    "error": graspc::schema::error_object("usage", first, code)
                });
                graspc_cli::output::stdout_fmt(format_args!(
                    "{}\n",
                    serde_json::to_string_pretty(&v).unwrap_or_default()
                ));
                let _ = graspc_cli::output::finish_stdout();
            }
            let _ = e.print();
            return ExitCode::from(code as u8);
        }
    };
    ExitCode::from(execute(cli) as u8)
}
