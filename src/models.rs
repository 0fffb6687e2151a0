//! The command line's model resolver: [`graspc::api::with_model_warned`] and
//! [`graspc::fk::load_model`], with the model's load warnings printed to stderr.

use graspc::api::Job;
use graspc::codegen::Model;
use graspc::errors::Error;

/// Run `job` on the model named by `arg` ([`graspc::api::with_model`]), printing the
/// model's load warnings to stderr.
pub fn with_model<J: Job>(arg: &str, job: J) -> Result<J::Output, Error> {
    graspc::api::with_model_warned(arg, job, &mut |w| note!("graspc: warning: {w}"))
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
