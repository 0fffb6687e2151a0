//! The `graspc` command-line tool (see `graspc --help` and the README).

use std::process::ExitCode;

use clap::Parser;
use graspc::cli::{Cli, run};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() {
                graspc::errors::EXIT_INPUT
            } else {
                0
            };
            let _ = e.print();
            return ExitCode::from(code as u8);
        }
    };
    match run(cli) {
        Ok(code) => ExitCode::from(code as u8),
        Err(e) => {
            eprintln!("graspc: error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
