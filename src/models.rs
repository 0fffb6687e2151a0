//! The command line's model resolver: [`graspc::api::with_model_warned`] and
//! [`graspc::fk::load_model`], with the model's load warnings printed to stderr.

use graspc::api::Job;
use graspc::codegen::Model;
use graspc::errors::Error;

/// The joints the command line's `--lock` names (process-wide; none by default).
static LOCK: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// Set the joints [`with_model`] locks (the command line's `--lock`).
pub fn set_lock(joints: Vec<String>) {
    *LOCK.lock().unwrap_or_else(|e| e.into_inner()) = joints;
}

/// Run `job` on the model named by `arg` ([`graspc::api::with_model`]; with the joints
/// of [`set_lock`] locked, [`graspc::api::with_model_locked`]), printing the model's load
/// warnings to stderr.
pub fn with_model<J: Job>(arg: &str, job: J) -> Result<J::Output, Error> {
    let lock = LOCK.lock().unwrap_or_else(|e| e.into_inner()).clone();
    graspc::api::with_model_locked(arg, &lock, job, &mut |w| note!("graspc: warning: {w}"))
}

/// Load the model directory `arg` names ([`graspc::fk::load_model`]), printing its load
/// warnings to stderr.
pub fn load_model(arg: &str) -> Result<Model, Error> {
    let m = graspc::fk::load_model(arg)?;
    for w in &m.warnings {
        note!("graspc: warning: {w}");
    }
    Ok(m)
}
