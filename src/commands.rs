//! Commands run as the command line runs them, without printing, for the binary and the
//! tests: `regulate`'s arguments and run.

use std::path::PathBuf;

use graspc::api::Inputs;
use graspc::api::{Evaluation, Job};
use graspc::errors::Error;
use graspc::regulation::{
    ConfigSpec, RegulateOutput, RegulateRequest, TargetSpec, TaskSpec, parse_metric, parse_vary,
};
use graspc::runtime::{GraspModel, ModelAllocator};
use graspc::target::{TargetBlock, Weights};
use nalgebra::DefaultAllocator;

/// The `regulate` command's arguments.
#[derive(Debug, Clone)]
pub struct RegulateArgs {
    /// Model directory or compiled-in name.
    pub model: String,
    /// `--target` (`None`: a task alone).
    pub target: Option<String>,
    /// `--task`: a JSON file of directional terms.
    pub task: Option<PathBuf>,
    /// `--vary`.
    pub vary: String,
    /// `--kq-start`.
    pub kq_start: Option<Vec<f64>>,
    /// `--sigma-start`.
    pub sigma_start: Option<Vec<f64>>,
    /// `--tol`: relative compliance residual accepted as reached (default: what the
    /// target's printed digits resolve, at least [`EXACT_TOL`]).
    pub tol: Option<f64>,
    /// `--max-iter`: outer iterations.
    pub max_iter: Option<usize>,
    /// `-v`: one line per outer iteration on stderr.
    pub verbose: bool,
    /// `--config-target`.
    pub config: Option<PathBuf>,
    /// `--force`.
    pub force: bool,
    /// `--weights`: scaled or identity.
    pub weights: String,
    /// `--weights-file`: per-entry weights (replaces `--weights`).
    pub weights_file: Option<PathBuf>,
    /// `--target-block`: full, translational or rotational.
    pub target_block: String,
    /// `--target-stiffness`: the target is K_g.
    pub target_stiffness: bool,
    /// `--contact-constraints` (Some(true)), `--no-contact-constraints` (Some(false)), or
    /// neither (on when the model declares friction).
    pub constraints: Option<bool>,
    /// `--strict`: exit 5 when the answer is not a valid grasp.
    pub strict: bool,
    /// `--json`.
    pub json: bool,
    /// `--plot FILE.svg`: write the convergence plot ([`crate::plots::convergence`]) there.
    pub plot: Option<PathBuf>,
    /// `--metric`: frobenius, log-euclidean or affine-invariant.
    pub metric: String,
}

impl RegulateArgs {
    /// `graspc regulate MODEL --target TARGET --vary VARY` with every other option at the
    /// command's default (weights `scaled`, the full block, the Frobenius metric).
    pub fn new(model: &str, target: &str, vary: &str) -> Self {
        RegulateArgs {
            model: model.into(),
            target: Some(target.into()),
            task: None,
            vary: vary.into(),
            kq_start: None,
            sigma_start: None,
            tol: None,
            max_iter: None,
            verbose: false,
            config: None,
            force: false,
            weights: "scaled".into(),
            weights_file: None,
            target_block: "full".into(),
            target_stiffness: false,
            constraints: None,
            strict: false,
            json: false,
            plot: None,
            metric: "frobenius".into(),
        }
    }
}

/// Run `regulate` as the command does, without printing: the output, or the error.
pub fn regulate_args(a: RegulateArgs) -> Result<RegulateOutput, Error> {
    let job = RegulateRequest {
        tol: a.tol,
        max_iter: a.max_iter,
        target: a.target.map_or(TargetSpec::Free, TargetSpec::Text),
        vary: parse_vary(&a.vary)?,
        start: Inputs {
            kq: a.kq_start,
            sigma: a.sigma_start,
            ..Inputs::default()
        },
        config: a.config.map(ConfigSpec::File),
        force: a.force,
        weights: Weights::parse(&a.weights)?,
        block: TargetBlock::parse(&a.target_block)?,
        stiffness: a.target_stiffness,
        constraints: a.constraints,
        metric: parse_metric(&a.metric)?,
        task: a.task.map(TaskSpec::File),
    };
    match a.weights_file {
        None => crate::models::with_model(&a.model, job)?,
        Some(file) => crate::models::with_model(&a.model, WithWeights { job, file })?,
    }
}

/// A regulation whose weights are read from a file once the model (its n_u) is known.
struct WithWeights {
    job: RegulateRequest,
    file: PathBuf,
}

impl Job for WithWeights {
    type Output = Result<RegulateOutput, Error>;
    fn run<M: GraspModel>(mut self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        self.job.weights = Weights::read(&self.file, m.dims().n_u)?;
        self.job.run(m, ev)
    }
}
