//! `graspc design-synergy`: a new synergy column whose first-order internal force holds
//! best, written into a copy of the model ([`graspc::design`], docs/design.md "Synergy
//! design").

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use graspc::design::DesignedSynergy;
use graspc::errors::Error;
use graspc::num::Num;

/// `graspc design-synergy`'s arguments.
#[derive(Debug, clap::Args)]
pub struct DesignCommand {
    /// A models/NAME directory (its files are read and copied).
    pub model: String,
    /// The new synergy's name.
    #[arg(long, default_value = "squeeze")]
    pub name: String,
    /// The new synergy's upper bound, rad (its lower bound is 0).
    #[arg(long, default_value_t = 0.2)]
    pub sigma_max: f64,
    /// The σ of the new synergy at which the forces are predicted, rad.
    #[arg(long, default_value_t = 0.1)]
    pub at: f64,
    /// Start joint stiffness, N·mm/rad (one for every joint, or one per joint).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub kq: Option<Vec<f64>>,
    /// Start synergy references σ of the model's own synergies, rad.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub sigma: Option<Vec<f64>>,
    /// Write the model with the new synergy into this directory (new, empty, or an
    /// earlier graspc output).
    #[arg(short = 'o', long = "out")]
    pub out: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Run the command; the result is the exit status.
pub fn run(c: DesignCommand, package_path: &[PathBuf]) -> Result<i32, Error> {
    let model = graspc_cli::models::load_model(&c.model)?;
    let d = graspc::design::design_model(&model, &c.name, c.sigma_max, c.at, c.kq, c.sigma)?;
    if let Some(out) = &c.out {
        write(&model, &d, package_path, out)?;
        note!("graspc: wrote {}", graspc_cli::output::shown(out));
    }
    if c.json {
        super::print_json(&d)?;
    } else {
        say!("{}", table(&d));
    }
    Ok(0)
}

/// Write the model with the designed synergy into `out`.
pub fn write(
    model: &graspc::codegen::Model,
    d: &DesignedSynergy,
    package_path: &[PathBuf],
    out: &Path,
) -> Result<(), Error> {
    let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, package_path);
    let files = graspc::design::designed_model(model, d, &roots)?;
    graspc_cli::placed::check_out_dir(out)?;
    graspc_cli::placed::write_model_files(&files, out)
}

/// The text report.
pub fn table(d: &DesignedSynergy) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "model {}: synergy `{}` (bounds [{}, {}] rad)",
        d.model,
        d.name,
        Num(d.sigma_bounds[0]),
        Num(d.sigma_bounds[1])
    );
    let _ = writeln!(s, "criterion: {}", d.criterion);
    for (j, v) in d.joints.iter().zip(&d.column) {
        let _ = writeln!(s, "  {j:<16} {v:>10.6}");
    }
    let _ = writeln!(
        s,
        "object motion per rad: {:.3e}; largest first-order usage: {}",
        d.object_motion,
        d.max_first_order_usage
            .map_or("—".to_string(), |u| format!("{u:.4}"))
    );
    let _ = writeln!(s, "predicted at σ = {} rad:", Num(d.at_sigma));
    for c in &d.predicted {
        let _ = writeln!(
            s,
            "  {:<16} f_n {:>12.6} N  |f_t| {:>12.6} N  usage {}",
            c.name,
            c.normal_force,
            c.tangential_force,
            c.friction_usage
                .map_or("—".to_string(), |u| format!("{u:.4}"))
        );
    }
    s
}
