//! The command line's model resolver: [`graspc::api::with_model_options`] and
//! [`graspc::fk::load_model_with`] with the command line's load options, the model's
//! load warnings printed to stderr.

use graspc::api::Job;
use graspc::codegen::{LoadOptions, Model};
use graspc::errors::Error;

/// The load options of this command line (`--lock`, `--allow-units`): set once by
/// [`set_options`] before the command runs; the defaults otherwise. The library takes
/// them per load; this is the command line's own record of its flags.
static OPTIONS: std::sync::Mutex<Option<LoadOptions>> = std::sync::Mutex::new(None);

/// Set the load options [`with_model`] and [`load_model`] use (the command line's
/// `--lock` and `--allow-units`).
pub fn set_options(opts: LoadOptions) {
    *OPTIONS.lock().unwrap_or_else(|e| e.into_inner()) = Some(opts);
}

/// The command line's load options ([`set_options`]; the defaults when none were set).
pub fn options() -> LoadOptions {
    OPTIONS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .clone()
        .unwrap_or_default()
}

/// Run `job` on the model named by `arg` with the command line's load options
/// ([`graspc::api::with_model_options`]), printing the model's load warnings to stderr.
pub fn with_model<J: Job>(arg: &str, job: J) -> Result<J::Output, Error> {
    graspc::api::with_model_options(arg, &options(), job, &mut |w| note!("graspc: warning: {w}"))
}

/// Load the model directory `arg` names ([`graspc::fk::load_model_with`], with the
/// command line's `--allow-units`; `--lock` is for the commands that solve), printing
/// its load warnings to stderr.
pub fn load_model(arg: &str) -> Result<Model, Error> {
    let opts = LoadOptions::new().with_allow_units(options().allow_units);
    let m = graspc::fk::load_model_with(arg, &opts)?;
    for w in &m.warnings {
        note!("graspc: warning: {w}");
    }
    Ok(m)
}
