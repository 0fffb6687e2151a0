//! `graspc view`: the grasp as one self-contained interactive 3D HTML page
//! ([`graspc::view::html`] of a [`graspc::scene::Scene`]): the solved start, a state file
//! (evaluated, not solved) or a history (a regulation's iterations, a sweep's answers),
//! with the URDF's visuals resolved as `graspc draw` resolves them (missing meshes are
//! named on stderr and the page is still written).

use std::path::{Path, PathBuf};

use graspc::api::{ComplianceJob, EvalJob, Inputs, Physics};
use graspc::errors::Error;
use graspc::scene::{FrameInput, HistoryEntry};

/// `graspc view` on the command line.
#[derive(clap::Args, Debug)]
pub struct ViewCommand {
    /// A model directory (or the name of a model under models/).
    pub model: String,
    /// JSON state file to view (evaluated, not solved); default: the solved start.
    #[arg(long, conflicts_with = "history")]
    pub state: Option<PathBuf>,
    /// A history to step through with a slider: the JSON of `regulate --json` (one
    /// frame per iteration, re-solved from its k_q and σ), the JSON lines of `sweep`
    /// (one frame per answer), or a JSON array of states.
    #[arg(long)]
    pub history: Option<PathBuf>,
    /// Output HTML file (default: `MODEL.html`, the model directory's name).
    #[arg(long, short)]
    pub out: Option<PathBuf>,
}

/// What a page shows.
#[derive(Debug, Clone)]
pub enum Source {
    /// The equilibrium solved from the model's start at these inputs, with its label.
    Solve(Inputs, String),
    /// A state file, evaluated.
    State(PathBuf),
    /// A history file.
    History(PathBuf),
}

fn solve(arg: &str, inputs: Inputs, label: String) -> Result<FrameInput, Error> {
    let (out, _) = graspc_cli::models::with_model(arg, ComplianceJob(inputs))??;
    Ok(FrameInput {
        label,
        state: out.state,
        physics: out.physics,
        compliance: out.compliance,
    })
}

fn eval(
    arg: &str,
    st: graspc::api::State,
    label: String,
    file: &Path,
) -> Result<FrameInput, Error> {
    let out = graspc_cli::models::with_model(arg, EvalJob(st.clone(), file.to_path_buf()))??;
    Ok(FrameInput {
        label,
        state: st,
        physics: out.physics,
        compliance: out.compliance,
    })
}

/// A file as the page names it: its name, without the folders (a page is shared).
fn shown(file: &Path) -> String {
    file.file_name().map_or_else(
        || file.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// The frames of `source`.
fn frames(arg: &str, source: &Source) -> Result<Vec<FrameInput>, Error> {
    match source {
        Source::Solve(inputs, label) => Ok(vec![solve(arg, inputs.clone(), label.clone())?]),
        Source::State(file) => {
            let st = graspc::api::read_state(file)?;
            Ok(vec![eval(arg, st, format!("state {}", shown(file)), file)?])
        }
        Source::History(file) => {
            let text = graspc_codegen::limits::read_bounded(file, graspc::input::MAX_INPUT_BYTES)
                .map_err(|e| Error::InputFile {
                file: file.clone(),
                message: format!("cannot read the history: {e}"),
            })?;
            let (entries, warnings) = graspc::scene::read_history(&text, file)?;
            for w in warnings {
                note!("graspc: warning: {}: {w}", file.display());
            }
            entries
                .into_iter()
                .map(|e| match e {
                    HistoryEntry::State { label, state } => eval(arg, state, label, file),
                    HistoryEntry::Solve { label, inputs } => solve(arg, inputs, label),
                })
                .collect()
        }
    }
}

/// The page of `arg` showing `source` (its title `MODEL: what`), the URDF's meshes
/// resolved in `package_path` too; the physical checks of every frame. The visuals not
/// drawn (missing meshes, …) are named on stderr.
pub fn page(
    arg: &str,
    source: &Source,
    package_path: &[PathBuf],
    what: &str,
) -> Result<(String, Vec<Physics>), Error> {
    let model = graspc_cli::models::load_model(arg)?;
    let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, package_path);
    let visuals = graspc::visuals::read_in(&model, &roots)?;
    for w in &visuals.warnings {
        note!("graspc: warning: {w}");
    }
    if visuals.over_budget > 0 {
        note!(
            "graspc: warning: {} of the URDF's visuals are not drawn: a view draws at most {} (the first in the URDF)",
            visuals.over_budget,
            graspc::visuals::MAX_DRAWN_VISUALS
        );
    }
    let frames = frames(arg, source)?;
    let title = format!("{}: {what}", model.name);
    let scene = graspc::scene::build(&model, &visuals, &frames, &title)?;
    Ok((
        graspc::view::html(&scene),
        frames.into_iter().map(|f| f.physics).collect(),
    ))
}

/// Write a page atomically (an `output` error, exit status 2, on failure).
pub fn save(html: &str, file: &Path) -> Result<(), Error> {
    graspc_cli::output::write_atomic(file, html.as_bytes()).map_err(graspc_cli::output::write_error)
}

/// Run `graspc view`; the exit status (under `--strict`, 5 when the state viewed, or the
/// history's last, is not a valid grasp).
pub fn run(c: ViewCommand, package_path: &[PathBuf], strict: bool) -> Result<i32, Error> {
    let (source, what) = match (&c.state, &c.history) {
        (Some(f), _) => (Source::State(f.clone()), format!("state {}", shown(f))),
        (None, Some(h)) => (Source::History(h.clone()), format!("history {}", shown(h))),
        (None, None) => (
            Source::Solve(
                Inputs {
                    kq: None,
                    sigma: None,
                    w: None,
                },
                "start equilibrium".into(),
            ),
            "start equilibrium".into(),
        ),
    };
    let (html, physics) = page(&c.model, &source, package_path, &what)?;
    let file = c.out.unwrap_or_else(|| {
        PathBuf::from(format!(
            "{}.html",
            Path::new(&c.model)
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("grasp")
        ))
    });
    save(&html, &file)?;
    note!(
        "graspc: wrote {} ({} frame{})",
        graspc_cli::output::shown(&file),
        physics.len(),
        if physics.len() == 1 { "" } else { "s" }
    );
    Ok(physics
        .last()
        .map_or(0, |p| super::physics_status(p, strict)))
}
