//! `graspc export mjcf`: the grasp as a MuJoCo model (docs/mujoco.md). The writer is the
//! library's [`graspc::mjcf`]; this file parses the arguments and writes the file.

use std::path::PathBuf;

use graspc::errors::Error;
use graspc::mjcf::{ContactMode, Options};

/// `graspc export`'s formats.
#[derive(Debug, clap::Subcommand)]
pub enum ExportCommand {
    /// An MJCF model (MuJoCo) of the hand, the object and the grasp at a state: joints
    /// driven by position actuators (kp = k_q, ctrl = q_r), the contacts as graspc's
    /// springs or as MuJoCo contacts, SI units (docs/mujoco.md).
    Mjcf(MjcfArgs),
}

/// `graspc export mjcf`'s arguments.
#[derive(Debug, clap::Args)]
pub struct MjcfArgs {
    /// A models/NAME directory or the name of a shipped model.
    model: String,
    /// JSON state file (a state or a `compliance`/`regulate` answer); default: the
    /// model's start.
    #[arg(long)]
    state: Option<PathBuf>,
    /// How the contacts are exported: `springs` (graspc's contact springs; the static
    /// equilibrium is graspc's) or `contacts` (MuJoCo contacts with the model's μ).
    #[arg(long, default_value = "springs")]
    contacts: String,
    /// Gravity in {A}, m/s², three values (default 0,0,0).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    gravity: Option<Vec<f64>>,
    /// Output file (`-` for standard output).
    #[arg(long, short)]
    out: PathBuf,
}

impl ExportCommand {
    /// Run it; the exit status.
    pub fn run(self) -> Result<i32, Error> {
        match self {
            ExportCommand::Mjcf(a) => {
                let mut opts = Options {
                    contacts: ContactMode::parse(&a.contacts)?,
                    ..Options::default()
                };
                if let Some(g) = a.gravity {
                    let g: [f64; 3] = g.as_slice().try_into().map_err(|_| Error::Usage {
                        option: "gravity".into(),
                        message: format!("expected 3 values (X,Y,Z in m/s²), found {}", g.len()),
                    })?;
                    opts.gravity = g;
                }
                let model = graspc_cli::models::load_model(&a.model)?;
                let st = match a.state.as_deref() {
                    Some(f) => graspc::mjcf::ExportState::read(&model, f)?,
                    None => graspc::mjcf::ExportState::start(&model),
                };
                let xml = graspc::mjcf::export(&model, &st, &opts)?;
                if graspc_cli::output::is_stdout(&a.out) {
                    say!("{xml}");
                } else {
                    graspc_cli::output::write_atomic(&a.out, xml.as_bytes())
                        .map_err(graspc_cli::output::write_error)?;
                    note!("graspc: wrote {}", graspc_cli::output::shown(&a.out));
                }
                Ok(0)
            }
        }
    }

    /// The model it names.
    pub fn model(&self) -> &str {
        match self {
            ExportCommand::Mjcf(a) => &a.model,
        }
    }
}
