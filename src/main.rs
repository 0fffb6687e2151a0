//! The `graspc` command-line tool (see `graspc --help` and docs/cli.md).

use std::process::ExitCode;

use clap::Parser;
use cli::{Cli, execute};

#[macro_use]
extern crate graspc;

mod cli;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            if !e.use_stderr() {
                // --help, --version
                let _ = e.print();
                return ExitCode::from(0);
            }
            let code = graspc::errors::EXIT_INPUT;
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
                    "error": graspc::errors::error_object("usage", first, code)
                });
                graspc::output::stdout_fmt(format_args!(
                    "{}\n",
                    serde_json::to_string_pretty(&v).unwrap_or_default()
                ));
                let _ = graspc::output::finish_stdout();
            }
            let _ = e.print();
            return ExitCode::from(code as u8);
        }
    };
    ExitCode::from(execute(cli) as u8)
}
