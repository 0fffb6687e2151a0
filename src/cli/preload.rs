//! `graspc preload`: the synergy references (and joint stiffness) that hold the object
//! best at a total grip force ([`graspc::preload`], docs/design.md "Preload").

use std::fmt::Write as _;
use std::path::PathBuf;

use graspc::api::Inputs;
use graspc::errors::Error;
use graspc::num::Num;
use graspc::preload::{PreloadJob, PreloadOptions, PreloadOutput, Wrench};

/// `graspc preload`'s arguments.
#[derive(Debug, clap::Args)]
pub struct PreloadCommand {
    /// A models/NAME directory or the name of a compiled-in model.
    pub model: String,
    /// The inputs moved: sigma or kq,sigma.
    #[arg(long, default_value = "sigma")]
    pub vary: String,
    /// Total grip force Σ f_n at the unloaded equilibrium, N. Default: twice the largest
    /// load's force over the smallest friction coefficient (2 |F| / μ_min); without a
    /// load, the start's grip.
    #[arg(long)]
    pub grip: Option<f64>,
    /// The external wrench held (N, N·mm), n_u values (e.g. the object's weight).
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        conflicts_with = "wrench_set"
    )]
    pub w: Option<Vec<f64>>,
    /// A JSON list of wrenches in {A} (n_u numbers each, or {"name", "w"}): the worst
    /// margin over all of them is maximised.
    #[arg(long)]
    pub wrench_set: Option<PathBuf>,
    /// Start joint stiffness, N·mm/rad (one for every joint, or one per joint).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub kq: Option<Vec<f64>>,
    /// Start synergy references σ, rad.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub sigma: Option<Vec<f64>>,
    /// Most outer iterations.
    #[arg(long, default_value_t = 100)]
    pub max_iter: usize,
    /// Write the convergence plot (SVG: largest friction usage and trust radius per
    /// iteration, the σ path).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Write the model with the answer as its operating state (`[operating] sigma`, and
    /// `[stiffness] kq` with --vary kq,sigma) into this directory (new, empty, or an
    /// earlier graspc output); only for a converged answer.
    #[arg(short = 'o', long = "out")]
    pub out: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Run the command; the result is the exit status.
pub fn run(c: PreloadCommand, package_path: &[PathBuf]) -> Result<i32, Error> {
    if let Some(out) = &c.out {
        graspc_cli::placed::check_out_dir(out)?;
    }
    let vary = graspc::regulation::parse_vary(&c.vary)?;
    let wrenches = match (&c.wrench_set, &c.w) {
        (Some(file), _) => graspc::preload::read_wrench_set(file)?,
        (None, Some(w)) => vec![Wrench {
            name: "w".into(),
            w: w.clone(),
        }],
        (None, None) => Vec::new(),
    };
    if c.max_iter == 0 || c.max_iter > 10_000 {
        return Err(Error::Usage {
            option: "max-iter".into(),
            message: format!("{} is outside 1..=10000", c.max_iter),
        });
    }
    // the URDF's joint and effort limits, from the model's files (a compiled-in model
    // without its files runs without them, said so)
    let files = graspc_cli::models::load_model(&c.model);
    let limits = match &files {
        Ok(m) => graspc::preload::limits_of(m),
        Err(_) => {
            note!(
                "graspc: note: the files of `{}` are not found: joint and effort limits are not checked",
                c.model
            );
            Default::default()
        }
    };
    let opts = PreloadOptions {
        vary,
        grip: c.grip,
        wrenches,
        start: Inputs {
            kq: c.kq,
            sigma: c.sigma,
            w: None,
        },
        max_iter: c.max_iter,
        limits,
    };
    let out = graspc_cli::models::with_model(&c.model, PreloadJob(opts))??;
    if let Some(file) = &c.plot {
        let title = format!(
            "{}: preload --vary {} at grip {} N\n{}, {} iterations",
            out.model,
            out.varied,
            Num(out.grip_target),
            out.stop_reason,
            out.history.len()
        );
        graspc_cli::plots::convergence::write(&convergence(&out, title), file)?;
        note!("graspc: wrote {}", graspc_cli::output::shown(file));
    }
    if let Some(dir) = &c.out {
        if out.stop_reason != "converged" {
            note!(
                "graspc: not writing {}: the preload did not converge ({})",
                graspc_cli::output::shown(dir),
                out.stop_reason
            );
        } else {
            let model = files?;
            let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, package_path);
            let written = graspc::preload::operating_model(&model, &out, &roots)?;
            graspc_cli::placed::write_model_files(&written, dir)?;
            note!("graspc: wrote {}", graspc_cli::output::shown(dir));
        }
    }
    let failure = match out.stop_reason.as_str() {
        "converged" => None,
        "no_valid_grasp" => Some(("no_valid_grasp", graspc::schema::EXIT_UNREACHED)),
        _ => Some(("not_converged", graspc::schema::EXIT_NUMERICAL)),
    };
    if c.json {
        match failure {
            None => super::print_json(&out)?,
            Some((kind, code)) => super::print_json_with_error(&out, kind, &out.stop_detail, code)?,
        }
    } else {
        say!("{}", table(&out));
        if failure.is_some() {
            note!("graspc: {}: {}", out.stop_reason, out.stop_detail);
        }
    }
    Ok(failure.map_or(0, |(_, code)| code))
}

/// The history as a convergence plot: the largest friction usage 1 − t in the residual
/// panel.
fn convergence(out: &PreloadOutput, title: String) -> graspc::regulation::Convergence {
    // a failed trial shows the usage of the point it started from
    let mut last = out.min_friction_margin.unwrap_or(0.0);
    let history = out
        .history
        .iter()
        .map(|h| graspc::regulation::IterationOutput {
            iteration: h.iteration,
            compliance_residual: {
                last = h.min_friction_margin.unwrap_or(last);
                (1.0 - last).max(1e-12)
            },
            config_residual: 0.0,
            objective: 0.0,
            trust_radius: h.radius,
            stationarity: 0.0,
            active_bounds: Vec::new(),
            active_constraints: Vec::new(),
            constraint_violation: None,
            valid: h.accepted,
            kq: Vec::new(),
            sigma: h.sigma.clone(),
        })
        .collect();
    graspc::regulation::Convergence {
        title,
        history,
        tol: None,
        kq_names: Vec::new(),
        sigma_names: out.sigma_names.clone(),
        residual_labels: Some([
            "largest friction usage 1 − t".into(),
            "largest friction usage over the contacts and wrenches (trial points), log scale"
                .into(),
            "usage (1)".into(),
        ]),
    }
}

/// The text report.
pub fn table(o: &PreloadOutput) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "model {}: preload --vary {}: {} after {} iterations ({})",
        o.model,
        o.varied,
        o.stop_reason,
        o.history.len(),
        o.stop_detail
    );
    let _ = writeln!(
        s,
        "grip Σ f_n (unloaded) = {} N, asked {} N ({})",
        Num(o.grip),
        Num(o.grip_target),
        o.grip_source
    );
    let _ = writeln!(s, "sigma = {:?}", o.state.sigma);
    match (o.min_friction_margin, &o.binding_wrench) {
        (Some(t), Some(w)) => {
            let _ = writeln!(
                s,
                "smallest friction margin 1 − usage = {} (binding: {w})",
                Num(t)
            );
        }
        _ => {
            let _ = writeln!(
                s,
                "smallest friction margin: none ({})",
                o.margin_note.as_deref().unwrap_or("")
            );
        }
    }
    for w in &o.margins {
        let _ = writeln!(
            s,
            "  wrench {} {:?}: {}{}",
            w.name,
            w.w,
            if w.valid { "valid" } else { "NOT valid" },
            w.max_load
                .map(|l| format!(", holds up to {} N along it", Num(l)))
                .unwrap_or_default()
        );
        for c in &w.contacts {
            let _ = writeln!(
                s,
                "    {:<16} {:<6} friction margin {:>12}  f_n − f_min {:>12} N",
                c.name,
                if c.closed { "closed" } else { "open" },
                c.friction_margin.map_or("—".into(), |v| format!("{v:.6}")),
                c.normal_force_margin
                    .map_or("—".into(), |v| format!("{v:.6}"))
            );
        }
    }
    s
}
