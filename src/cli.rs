//! The command line: argument parsing (clap) and the commands, over the `graspc` library.
//! Private to the binary, with the paper runner, the round trip, the figures and the text
//! tables (the submodules); its tests fuzz the parsed command line.

use std::path::PathBuf;

use clap::{Parser, Subcommand};

use graspc::api::{self, ComplianceJob, EvalJob, Inputs};
use graspc::errors::Error;
use graspc_runtime::regulate::OuterStop;

mod analyze;
mod design;
mod example;
mod export;
mod figures;
mod new_crate;
mod paper;
mod preload;
mod report;
mod sweep;
mod view;

/// The `graspc` command line.
#[derive(Parser, Debug)]
#[command(
    name = "graspc",
    version,
    about = "Grasp compliance regulation for synergistic, variable-stiffness hands"
)]
pub struct Cli {
    /// Exit with status 5 when the answer is not a valid grasp (a contact pulls or
    /// slips, or the equilibrium is unstable); the answer is still printed.
    #[arg(long, global = true)]
    pub strict: bool,
    /// Accept contacts that do not touch the declared object shape at the start (a
    /// warning naming the distance instead of an error).
    #[arg(long, global = true)]
    pub allow_gap: bool,
    /// A folder of ROS packages the URDF's `package://NAME/...` mesh names resolve in
    /// (repeatable; also the colon-separated GRASPC_PACKAGE_PATH). Meshes are read only
    /// from inside these, the URDF's folder and its parent.
    #[arg(long = "package-path", value_name = "DIR", global = true)]
    pub package_path: Vec<PathBuf>,
    /// Lock these joints (comma-separated names): infinite stiffness, q equal to its
    /// reference (`compliance`, `eval`, `regulate`, `analyze`). A compiled-in model runs
    /// in the interpreter on its files unless it already locks them.
    #[arg(long, global = true, value_delimiter = ',', value_name = "JOINT,…")]
    pub lock: Vec<String>,
    /// Accept a model whose hand, contact offsets and object differ in size by more than a
    /// factor of 100 (the signature of a wrong `urdf_length_unit`; a warning instead of
    /// an error), and a `place` object of such a size.
    #[arg(long = "allow-units", global = true)]
    pub allow_units: bool,
    /// Start from the unloaded state (σ = 0) even where the model declares `[operating]
    /// sigma`, which every command otherwise reaches by continuation first.
    #[arg(long = "from-unloaded", global = true)]
    pub from_unloaded: bool,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Solve the equilibrium from the model's initial state and report the state and C_g.
    Compliance {
        /// A models/NAME directory or the name of a compiled-in model.
        model: String,
        /// Joint stiffness, N·mm/rad: one value for every joint or one per joint.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        kq: Option<Vec<f64>>,
        /// Synergy references σ (relative to q0), rad, one per synergy.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        sigma: Option<Vec<f64>>,
        /// External generalized force w on the object (N, N·mm), n_u values.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        w: Option<Vec<f64>>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Run Algorithm 1: change k_q and/or σ until C_g matches the target.
    Regulate(RegulateCommand),
    /// Analyse the grasp at its equilibrium: G and J, rigid-body motions, internal and
    /// controllable internal forces, quality measures (ε, isotropy, ellipsoids) and the
    /// compliance axes (docs/analysis.md).
    Analyze(analyze::AnalyzeCommand),
    /// Find the synergy references (and joint stiffness) inside their bounds that hold
    /// the object best at a total grip force: the smallest friction margin maximised
    /// over the contacts and the wrenches held (docs/design.md, "Preload").
    Preload(preload::PreloadCommand),
    /// Design a synergy: the joint-reference direction whose first-order internal force
    /// holds best without moving the object, added to a copy of the model (docs/design.md,
    /// "Synergy design").
    DesignSynergy(design::DesignCommand),
    /// Evaluate E, Φ_d*, Φ_i*, the named blocks and C_g at a given state (no solve).
    Eval {
        /// A models/NAME directory or the name of a compiled-in model.
        model: String,
        /// JSON file with the state fields u, f, tau, q, eta, w, kq, sigma.
        #[arg(long)]
        state: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Solve many cases on one model (a JSON-lines file or a grid), in parallel, streamed
    /// in input order.
    Sweep(sweep::SweepCommand),
    /// Run the paper's Sec. VI experiments and compare with the printed values.
    Paper {
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// Also write the paper's configuration figures (SVG) into this directory.
        #[arg(long)]
        figures: Option<PathBuf>,
    },
    /// Run the paper's Sec. VI-D round trip (DLR/HIT Hand II grasping a ball).
    Example {
        /// The example: dlr-hit.
        #[arg(default_value = "dlr-hit")]
        name: String,
        /// Run it on another model instead of dlr_hit_ii.
        #[arg(long)]
        model: Option<String>,
        /// Stiffness increment on every joint, N·mm/rad.
        #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
        dkq: f64,
        /// Increment of every synergy reference, rad.
        #[arg(long, default_value_t = 0.6, allow_hyphen_values = true)]
        dsigma: f64,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Export the grasp to another tool's format (`export mjcf`: a MuJoCo model).
    #[command(subcommand)]
    Export(export::ExportCommand),
    /// Write a crate for a model: a build.rs running graspc-codegen's Builder on a copy of
    /// the model, a `#![no_std]` lib exporting the model type, a test solving its start.
    NewCrate(new_crate::NewCrateCommand),
    /// Draw the grasp as SVG: hand, object, contact frames, forces, compliance ellipse,
    /// and the URDF's visuals (meshes as shaded triangles; see --package-path).
    Draw {
        /// A model directory (or the name of a model under models/).
        model: String,
        /// JSON state file to draw (evaluated, not solved); default: the solved start.
        #[arg(long)]
        state: Option<PathBuf>,
        /// Output SVG file (default: `MODEL.svg`, the model directory's name).
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Overlay the friction cone of every closed frictional contact (half-angle
        /// atan μ, axis 0.8 L along the inward normal).
        #[arg(long)]
        cones: bool,
        /// Overlay the controllable internal-force directions of `graspc analyze`
        /// (one colour per basis vector, 1 N drawn as 0.8 L).
        #[arg(long)]
        internal_forces: bool,
    },
    /// Write the grasp as one self-contained interactive 3D HTML page (three.js):
    /// links with their meshes, object, contact frames, forces, friction cones,
    /// compliance ellipsoid; a toggle per layer; a slider through a --history.
    View(view::ViewCommand),
    /// Print every link frame and contact frame in {A}, mm (forward kinematics).
    Fk {
        /// A model directory (or the name of a model under models/).
        model: String,
        /// JSON state file (u and q are used); default: the model's start.
        #[arg(long)]
        state: Option<PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Find a start posture q0 (inside the URDF joint limits) that puts every contact
    /// on an object shape, normals along the surface normal; write the placed model.
    Place {
        /// A model directory (or the name of a model under models/).
        model: String,
        /// The object: sphere, box or cylinder (axis z of {B}).
        #[arg(long)]
        object: String,
        /// Sphere or cylinder radius, mm.
        #[arg(long)]
        radius: Option<f64>,
        /// Box edge lengths, mm (planar 2, spatial 3 values).
        #[arg(long, value_delimiter = ',')]
        size: Option<Vec<f64>>,
        /// Cylinder length, mm.
        #[arg(long)]
        length: Option<f64>,
        /// Object centre in {A}, mm (planar x,y; spatial x,y,z); default: the model's u0.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        center: Option<Vec<f64>>,
        /// Start the search from the zero posture instead of the model's q0.
        #[arg(long, conflicts_with = "start")]
        from_zero: bool,
        /// Start the search from these absolute joint values (q order).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        start: Option<Vec<f64>>,
        /// Write the placed model directory here (its name is the model's name).
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Let the object's centre move too (an unknown of the least squares, starting at
        /// --center or the model's u0); the placed centre is written as u0.
        #[arg(long)]
        free_object: bool,
        /// The search's budget of residual evaluations (deterministic; default 10⁷ over
        /// the number of joints on the contacts' chains, at least 10000).
        #[arg(long)]
        max_evaluations: Option<usize>,
        /// Stop the search after this many seconds of wall-clock time (reported as
        /// `stop: time_limit`).
        #[arg(long, allow_hyphen_values = true)]
        time_limit: Option<f64>,
        /// Search: solve from every start of the sequence, check each distinct solution
        /// (on the surface, normals, links against the object and each other, with the
        /// URDF's collision geometry) and list the K best (`solutions` in --json).
        #[arg(long, value_name = "K")]
        top: Option<usize>,
        /// With --top and -o: write the N-th solution of the list (default: 1, the best).
        #[arg(long, value_name = "N", requires = "top")]
        pick: Option<usize>,
        /// With --top: the largest angle, rad, between a contact's `pad_axis` and the
        /// inward surface normal in an accepted solution (default 1e-4, as for a given
        /// normal, which must always meet it for the written model to load).
        #[arg(long, value_name = "RAD", requires = "top", allow_hyphen_values = true)]
        normal_tolerance: Option<f64>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Time the model's kernel (E + Φ_d* + Φ_i* in one evaluation) and its equilibrium
    /// solve on this machine: min and median ns per kernel evaluation over repeated
    /// batches (inputs varied), median µs per solve. The kernel is timed exactly as the
    /// criterion benchmark's "graspc fused kernel" row times it (`GraspModel::evaluate`
    /// with both Jacobians, at the same 16 states near the start's equilibrium, in the
    /// same chart: `graspc::kernel_inputs`).
    Bench {
        /// A models/NAME directory or the name of a compiled-in model.
        model: String,
        /// Which implementation to time: `compiled` (the code compiled into this binary;
        /// an error when the model is not, or its files changed), `jit` (the model's
        /// files compiled to machine code now; the compile time is reported) or
        /// `interpreted` (the files on the tapes). Default: what every other command
        /// runs (compiled when current, else jit).
        #[arg(long, value_name = "compiled|jit|interpreted")]
        evaluation: Option<graspc_cli::bench::Choice>,
        /// Print JSON (keys kernel_ns_min, kernel_ns_median, solve_us_median, …).
        #[arg(long)]
        json: bool,
    },
    /// Write the generated Rust for a model directory (or every model under models/ with --all).
    Codegen {
        /// Model directories.
        models: Vec<PathBuf>,
        /// Output file (one model) or directory (default: generated/).
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Regenerate every model under models/ into generated/.
        #[arg(long)]
        all: bool,
    },
}

fn print_json<T: serde::Serialize>(v: &T) -> Result<(), Error> {
    let s = serde_json::to_string_pretty(v).map_err(|e| Error::Usage {
        option: "--json".into(),
        message: e.to_string(),
    })?;
    sayln!("{s}");
    Ok(())
}

/// Print a JSON result with an `error` member added (a failure that still has an
/// answer worth seeing: an unreachable target, a round trip that did not recover).
pub fn print_json_with_error<T: serde::Serialize>(
    v: &T,
    kind: &str,
    message: &str,
    exit_status: i32,
) -> Result<(), Error> {
    let mut v = serde_json::to_value(v).map_err(|e| Error::Usage {
        option: "--json".into(),
        message: e.to_string(),
    })?;
    if let Some(o) = v.as_object_mut() {
        o.insert(
            "error".into(),
            graspc::schema::error_object(kind, message, exit_status),
        );
    }
    print_json(&v)
}

/// `graspc regulate`'s arguments.
#[derive(Debug, clap::Args)]
pub struct RegulateCommand {
    /// A models/NAME directory or the name of a compiled-in model.
    model: String,
    /// Target compliance: the flattening C11,C22,..,C12,C13,.. (diagonal, then the
    /// upper triangle row by row), or a JSON file with the full matrix as nested rows;
    /// `null` marks a free entry (not regulated). With --target-block, either the full
    /// matrix or the block's own entries. Optional with --task (a task alone).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "task")]
    target: Option<String>,
    /// JSON file of directional compliance terms in {A}: a list of
    /// {"direction": [x,y,z] | "x"|"y"|"z", "compliance" | "max" | "min": V} and
    /// {"plane_normal": ..., "max" | "min": V} (the largest compliance across the
    /// normal), optionally "rotational": true; equalities join the target's residual,
    /// bounds are constraints (docs/cli.md, "Directions and bounds").
    #[arg(long)]
    task: Option<PathBuf>,
    /// The block of C_g the target states: full, translational (the object's
    /// translations, mm/N) or rotational (its rotations, rad/(N·mm)); entries outside
    /// it are free.
    #[arg(long, default_value = "full")]
    target_block: String,
    /// The target is the grasp stiffness K_g = C_g⁻¹ (N/mm, N/rad, N·mm/rad), and the
    /// residual is on K_g (with --target-block, on that block of K_g).
    #[arg(long)]
    target_stiffness: bool,
    /// What to vary: kq, sigma or kq,sigma.
    #[arg(long, default_value = "kq,sigma")]
    vary: String,
    /// Start stiffness (one value or one per joint); default: the model's kq.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    kq_start: Option<Vec<f64>>,
    /// Start synergy references σ (one per synergy, rad); default: the model's σ.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    sigma_start: Option<Vec<f64>>,
    /// Relative compliance residual accepted as reached; default: what the target's
    /// printed digits resolve (half a unit in the last digit of every entry), at
    /// least 1e-10.
    #[arg(long)]
    tol: Option<f64>,
    /// Maximum number of outer iterations (default 200).
    #[arg(long)]
    max_iter: Option<usize>,
    /// Print one line per outer iteration to stderr.
    #[arg(short, long)]
    verbose: bool,
    /// JSON file with desired values for parts of the state (eq. 52), e.g.
    /// {"q": [...], "f": [...], "weight": 1.0}.
    #[arg(long)]
    config_target: Option<PathBuf>,
    /// Accept a target that is not symmetric positive definite.
    #[arg(long)]
    force: bool,
    /// W_c of eq. (42): `scaled` (rotational entries scaled by the model's length so
    /// every entry counts alike) or `identity` (the paper's plain vec(C) distance).
    #[arg(long, default_value = "scaled", conflicts_with = "weights_file")]
    weights: String,
    /// W_c of eq. (42) as one weight (≥ 0, symmetric) per entry of C_g: a JSON file of
    /// nested rows, n_u × n_u.
    #[arg(long)]
    weights_file: Option<PathBuf>,
    /// Regulate among valid grasps only (contacts pushing, inside their friction cones,
    /// stable equilibrium): the default when the model declares friction.
    #[arg(long, conflicts_with = "no_contact_constraints")]
    contact_constraints: bool,
    /// The paper's unconstrained Algorithm 1, even when the model declares friction.
    #[arg(long)]
    no_contact_constraints: bool,
    /// Write the convergence plot (SVG: compliance residual and trust radius per outer
    /// iteration, the k_q and σ paths) to this file, for any outcome of the run.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// The distance minimised: frobenius (eq. 42, weighted by --weights), log-euclidean
    /// (‖log C_g − log C_des‖_F) or affine-invariant (‖log(C_des^-½ C_g C_des^-½)‖_F,
    /// independent of units); the last two need a full target and take no weights.
    #[arg(long, default_value = "frobenius")]
    metric: String,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

impl RegulateCommand {
    /// The arguments of [`graspc_cli::commands::regulate_args`]; `strict` is the global
    /// `--strict`.
    pub fn into_args(self, strict: bool) -> graspc_cli::commands::RegulateArgs {
        graspc_cli::commands::RegulateArgs {
            model: self.model,
            target: self.target,
            task: self.task,
            vary: self.vary,
            kq_start: self.kq_start,
            sigma_start: self.sigma_start,
            tol: self.tol,
            max_iter: self.max_iter,
            verbose: self.verbose,
            config: self.config_target,
            force: self.force,
            weights: self.weights,
            weights_file: self.weights_file,
            target_block: self.target_block,
            target_stiffness: self.target_stiffness,
            constraints: graspc::regulation::constraint_choice(
                self.contact_constraints,
                self.no_contact_constraints,
            ),
            strict,
            json: self.json,
            plot: self.plot,
            metric: self.metric,
        }
    }
}

impl Cli {
    /// Whether the command asked for JSON output (`--json`).
    pub fn json(&self) -> bool {
        match &self.command {
            Command::Compliance { json, .. }
            | Command::Regulate(RegulateCommand { json, .. })
            | Command::Analyze(analyze::AnalyzeCommand { json, .. })
            | Command::Preload(preload::PreloadCommand { json, .. })
            | Command::DesignSynergy(design::DesignCommand { json, .. })
            | Command::Eval { json, .. }
            | Command::Paper { json, .. }
            | Command::Fk { json, .. }
            | Command::Place { json, .. }
            | Command::Example { json, .. }
            | Command::Bench { json, .. } => *json,
            Command::NewCrate(c) => c.json,
            Command::Codegen { .. }
            | Command::Draw { .. }
            | Command::View(_)
            | Command::Export(_)
            | Command::Sweep(_) => false,
        }
    }
}

impl Cli {
    /// The model the command names, when it names one.
    pub fn model(&self) -> Option<&str> {
        match &self.command {
            Command::Compliance { model, .. }
            | Command::Regulate(RegulateCommand { model, .. })
            | Command::Analyze(analyze::AnalyzeCommand { model, .. })
            | Command::Preload(preload::PreloadCommand { model, .. })
            | Command::DesignSynergy(design::DesignCommand { model, .. })
            | Command::Eval { model, .. }
            | Command::Fk { model, .. }
            | Command::Place { model, .. }
            | Command::Draw { model, .. }
            | Command::Bench { model, .. } => Some(model),
            Command::Sweep(c) => Some(&c.model),
            Command::View(c) => Some(&c.model),
            Command::Export(c) => Some(c.model()),
            Command::Example { model, .. } => Some(model.as_deref().unwrap_or("dlr_hit_ii")),
            Command::Paper { .. } | Command::Codegen { .. } | Command::NewCrate(_) => None,
        }
    }
}

/// Report a failure: one sentence on stderr and, under `--json`, the JSON error object
/// on stdout ([`graspc::schema::error_json`], with `model` when the command names one).
pub fn report_error(e: &Error, json: bool, model: Option<&str>) {
    if json {
        let mut v = graspc::schema::error_json(e);
        if let (Some(m), Some(o)) = (model, v.as_object_mut()) {
            o.insert("model".into(), m.into());
        }
        sayln!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
    }
    note!("graspc: error: {e}");
}

/// Run a parsed command line as the `graspc` binary does: the result is the exit status,
/// failures are reported ([`report_error`]), and a result that could not be written to
/// stdout fails the command with exit status 2.
pub fn execute(cli: Cli) -> i32 {
    let json = cli.json();
    let model = cli.model().map(str::to_string);
    let code = match run(cli) {
        Ok(c) => c,
        Err(e) => {
            let e = graspc_cli::flags::with_flags(e);
            report_error(&e, json, model.as_deref());
            graspc::schema::exit_status(&e)
        }
    };
    match graspc_cli::output::finish_stdout() {
        Ok(()) => code,
        Err(source) => {
            let e = Error::Stdout(source);
            note!("graspc: error: {e}");
            graspc::schema::exit_status(&e)
        }
    }
}

/// Prints one warning line per violated physical condition to stderr; the exit status
/// for an answer that is (`valid`) or is not a valid grasp under `--strict`.
fn physics_status(p: &api::Physics, strict: bool) -> i32 {
    for w in &p.warnings {
        note!("graspc: warning: {w}");
    }
    for n in &p.notes {
        note!("graspc: note: {n}");
    }
    if strict && !p.valid {
        note!("graspc: {}", invalid_message(p));
        graspc::schema::EXIT_INVALID
    } else {
        0
    }
}

fn invalid_message(p: &api::Physics) -> String {
    format!(
        "the answer is not a valid grasp (--strict): {}",
        p.warnings.join("; ")
    )
}

/// Prints `out` as JSON; under `--strict`, an invalid grasp carries the error object
/// (kind `invalid_grasp`, exit status 5) beside the answer.
fn print_json_checked<T: serde::Serialize>(
    out: &T,
    p: &api::Physics,
    strict: bool,
) -> Result<(), Error> {
    if strict && !p.valid {
        print_json_with_error(
            out,
            "invalid_grasp",
            &invalid_message(p),
            graspc::schema::EXIT_INVALID,
        )
    } else {
        print_json(out)
    }
}

/// Run a parsed command line; the result is the exit status.
pub fn run(cli: Cli) -> Result<i32, Error> {
    let strict = cli.strict;
    graspc_codegen::model::set_allow_gap(cli.allow_gap);
    let package_path = cli.package_path.clone();
    if !cli.lock.is_empty()
        && !matches!(
            cli.command,
            Command::Compliance { .. }
                | Command::Eval { .. }
                | Command::Regulate(_)
                | Command::Analyze(_)
        )
    {
        return Err(Error::Usage {
            option: "--lock".into(),
            message: "only `compliance`, `eval`, `regulate` and `analyze` take --lock".into(),
        });
    }
    graspc_cli::models::set_options(
        graspc::codegen::LoadOptions::new()
            .with_lock(&cli.lock)
            .with_allow_units(cli.allow_units)
            .with_from_unloaded(cli.from_unloaded),
    );
    match cli.command {
        Command::Place {
            model,
            object,
            radius,
            size,
            length,
            center,
            from_zero,
            start,
            out,
            free_object,
            max_evaluations,
            time_limit,
            top,
            pick,
            normal_tolerance,
            json,
        } => {
            let p = graspc_cli::placed::run(&graspc_cli::placed::PlaceArgs {
                model,
                object,
                radius,
                size,
                length,
                center,
                from_zero,
                start,
                out,
                free_object,
                max_evaluations,
                time_limit,
                top,
                pick,
                normal_tolerance,
                package_path,
            })?;
            if json {
                print_json(&p)?;
            } else {
                say!("{}", graspc_cli::placed::table(&p));
            }
            Ok(if p.placement.solves == Some(false) || !p.accepted() {
                graspc::schema::EXIT_NUMERICAL
            } else {
                0
            })
        }
        Command::Draw {
            model,
            state,
            out,
            cones,
            internal_forces,
        } => {
            let (doc, physics) = graspc_cli::draw::draw_model_with(
                &model,
                state.as_deref(),
                graspc_cli::draw::Extras {
                    cones,
                    internal_forces,
                    package_path,
                },
            )?;
            let file = out.unwrap_or_else(|| {
                PathBuf::from(format!(
                    "{}.svg",
                    std::path::Path::new(&model)
                        .file_name()
                        .and_then(|n| n.to_str())
                        .unwrap_or("grasp")
                ))
            });
            graspc_cli::draw::save(&doc, &file)?;
            note!("graspc: wrote {}", graspc_cli::output::shown(&file));
            // the picture is written either way; under --strict an invalid grasp (or a
            // state file that is no equilibrium) is status 5, as for compliance and eval
            Ok(physics_status(&physics, strict))
        }
        Command::View(c) => view::run(c, &package_path, strict),
        Command::Fk { model, state, json } => {
            let m = graspc_cli::models::load_model(&model)?;
            let (u, chart, q) = graspc::fk::state_uq(&m, state.as_deref())?;
            let out = graspc::fk::forward(&m, &q, &u, &chart);
            if json {
                print_json(&out)?;
            } else {
                say!("{}", report::fk_table(&out));
            }
            Ok(0)
        }
        Command::Compliance {
            model,
            kq,
            sigma,
            w,
            json,
        } => {
            // a failed solve reports its best state through Error::to_json
            let (out, labels) =
                graspc_cli::models::with_model(&model, ComplianceJob(Inputs { kq, sigma, w }))??;
            if json {
                print_json_checked(&out, &out.physics, strict)?;
            } else {
                say!(
                    "{}{}",
                    report::solve_table(&out, &labels),
                    report::physics_table(&out.physics)
                );
            }
            Ok(physics_status(&out.physics, strict))
        }
        Command::Bench {
            model,
            json,
            evaluation,
        } => {
            let out = graspc_cli::bench::bench_with(&model, evaluation)?;
            if json {
                print_json(&out)?;
            } else {
                sayln!(
                    "{} ({}): kernel (E + Φ_d* + Φ_i*) {:.0} ns min, {:.0} ns median over {} batches of {}; equilibrium solve {:.1} µs median over {}",
                    out.model,
                    out.evaluation,
                    out.kernel_ns_min,
                    out.kernel_ns_median,
                    out.batches,
                    out.calls_per_batch,
                    out.solve_us_median,
                    out.solves
                );
            }
            Ok(0)
        }
        Command::Eval { model, state, json } => {
            let st = api::read_state(&state)?;
            let out = graspc_cli::models::with_model(&model, EvalJob(st, state.clone()))??;
            if json {
                print_json_checked(&out, &out.physics, strict)?;
            } else {
                say!(
                    "{}{}",
                    report::eval_table(&out),
                    report::physics_table(&out.physics)
                );
            }
            Ok(physics_status(&out.physics, strict))
        }
        Command::Regulate(c) => regulate(c.into_args(strict)),
        Command::Analyze(c) => analyze::run(c, strict),
        Command::Preload(c) => preload::run(c, &package_path),
        Command::DesignSynergy(c) => design::run(c, &package_path),
        Command::Sweep(c) => sweep::run_cli(c.into_args(strict)),
        Command::Export(c) => c.run(),
        Command::NewCrate(c) => c.run(&package_path),
        Command::Paper { json, figures } => {
            if let Some(dir) = figures {
                if graspc_cli::output::is_stdout(&dir) {
                    return Err(Error::Usage {
                        option: "--figures".into(),
                        message: "`-` (standard output) cannot take a directory of figures: give a directory".into(),
                    });
                }
                for f in figures::write(&dir)? {
                    note!("graspc: wrote {}", f.display());
                }
            }
            let code = paper::run_cli(json)?;
            if code != 0 {
                note!("graspc: error: a paper row or the round trip is outside its tolerance");
            }
            Ok(code)
        }
        Command::Example {
            name,
            model,
            dkq,
            dsigma,
            json,
        } => {
            if name != "dlr-hit" {
                return Err(Error::Usage {
                    option: "example".into(),
                    message: format!("unknown example `{name}`; the examples are: dlr-hit"),
                });
            }
            for (option, v) in [("--dkq", dkq), ("--dsigma", dsigma)] {
                if !v.is_finite() {
                    return Err(Error::Usage {
                        option: option.into(),
                        message: format!(
                            "the increment must be finite, found {}",
                            graspc::num::Num(v)
                        ),
                    });
                }
            }
            let r = example::run(model.as_deref().unwrap_or("dlr_hit_ii"), dkq, dsigma)?;
            if example::passes(&r) {
                if json {
                    print_json(&r)?;
                } else {
                    say!("{}", example::table(&r));
                }
                return Ok(0);
            }
            let message = format!(
                "the round trip did not recover the loaded state (regulation stopped: {})",
                r.stop.name()
            );
            let code = graspc::schema::EXIT_NUMERICAL;
            if json {
                print_json_with_error(&r, "not_recovered", &message, code)?;
            } else {
                say!("{}", example::table(&r));
            }
            note!("graspc: error: {message}");
            Ok(code)
        }
        Command::Codegen { models, out, all } => {
            let root = PathBuf::from(".");
            let dirs = if all {
                graspc::codegen::model_dirs(&root.join("models"))?
            } else {
                models
            };
            if dirs.is_empty() {
                return Err(Error::Usage {
                    option: "codegen".into(),
                    message: "give model directories or --all".into(),
                });
            }
            // `-o` names a file for one model when it is `-` (standard output), has an
            // extension, or is something other than a directory already (a device, a
            // FIFO, a link to a file); otherwise it is a directory
            let out_is_file = out.as_deref().is_some_and(|o| {
                graspc_cli::output::is_stdout(o)
                    || o.extension().is_some()
                    || std::fs::metadata(o).is_ok_and(|m| !m.is_dir())
            });
            if out_is_file && dirs.len() > 1 {
                return Err(Error::Usage {
                    option: "--out".into(),
                    message: format!(
                        "`{}` is a file and takes one model, but {} are given: give a directory",
                        out.as_deref()
                            .map(graspc_cli::output::shown)
                            .unwrap_or_default(),
                        dirs.len()
                    ),
                });
            }
            for dir in &dirs {
                let code = graspc::codegen::generate(dir)?;
                // the generated file is named by the model's Rust identifier, as build.rs
                // names it (keywords and other characters mangled)
                let name = dir
                    .canonicalize()
                    .ok()
                    .and_then(|c| c.file_name().and_then(|n| n.to_str()).map(str::to_string))
                    .map_or_else(
                        || "model".into(),
                        |n| graspc::codegen::names::rust_identifier(&n),
                    );
                let file = match &out {
                    Some(o) if out_is_file => o.clone(),
                    Some(o) => o.join(format!("{name}.rs")),
                    None => root.join("generated").join(format!("{name}.rs")),
                };
                if !out_is_file
                    && let Some(parent) = file.parent()
                    && !parent.as_os_str().is_empty()
                {
                    std::fs::create_dir_all(parent).map_err(|source| {
                        Error::from(graspc::codegen::CodegenError::Write {
                            file: parent.to_path_buf(),
                            source,
                        })
                    })?;
                }
                // atomic: a failure or a concurrent run never leaves a partial or mixed file
                graspc_cli::output::write_atomic(&file, code.as_bytes())
                    .map_err(graspc_cli::output::write_error)?;
                note!("graspc: wrote {}", graspc_cli::output::shown(&file));
            }
            Ok(0)
        }
    }
}

/// The `regulate` command.
fn regulate(a: graspc_cli::commands::RegulateArgs) -> Result<i32, Error> {
    let json = a.json;
    let strict = a.strict;
    let verbose = a.verbose;
    let plot = a.plot.clone();
    let vary = a.vary.clone();
    let out = graspc_cli::commands::regulate_args(a)?;
    if verbose {
        for h in &out.history {
            note!("graspc: {}", h.line());
        }
    }
    if let Some(file) = &plot {
        // before the answer is printed: a plot that cannot be written fails the command
        // (kind `output`, exit 2) and leaves the old file intact
        let title = format!(
            "{}: regulate --vary {}\n{}, {} outer iterations",
            out.model, vary, out.stop, out.outer_iterations
        );
        graspc_cli::plots::convergence::write(&out.convergence(title), file)?;
        note!("graspc: wrote {}", graspc_cli::output::shown(file));
    }
    let failure = match out.stop.0 {
        OuterStop::Converged if strict && !out.physics.valid => Some((
            "invalid_grasp",
            format!(
                "the answer is not a valid grasp (--strict): {}",
                out.physics.warnings.join("; ")
            ),
            graspc::schema::EXIT_INVALID,
        )),
        OuterStop::Converged => None,
        OuterStop::StationaryOnConstraints => Some((
            "unreachable",
            format!(
                "no valid grasp reaches the target: the state shown is the closest valid one; binding: {}",
                out.binding_constraints.join("; ")
            ),
            graspc::schema::EXIT_UNREACHED,
        )),
        OuterStop::NoValidGrasp => Some((
            "no_valid_grasp",
            format!(
                "no valid grasp found from the start (violated: {}); the state shown violates the least",
                out.binding_constraints.join("; ")
            ),
            graspc::schema::EXIT_UNREACHED,
        )),
        r @ (OuterStop::Stationary | OuterStop::StationaryOnBounds) => Some((
            "unreachable",
            format!(
                "the target is not reachable: {} (the state shown is the closest reachable)",
                r.name()
            ),
            graspc::schema::EXIT_UNREACHED,
        )),
        other => Some((
            "not_converged",
            format!("regulation did not converge: {}", other.name()),
            graspc::schema::EXIT_NUMERICAL,
        )),
    };
    if json {
        match &failure {
            None => {
                let s = serde_json::to_string_pretty(&out).map_err(|e| Error::Usage {
                    option: "--json".into(),
                    message: e.to_string(),
                })?;
                sayln!("{s}");
            }
            Some((kind, message, code)) => {
                print_json_with_error(&out, kind, message, *code)?;
            }
        }
    } else {
        sayln!(
            "model {}: {} after {} outer / {} inner iterations; {} = {:.3e} (tol {:.3e}){}",
            out.model,
            out.stop,
            out.outer_iterations,
            out.inner_iterations,
            match out.metric {
                graspc::runtime::regulate::Metric::Frobenius => "‖C_des − C_g‖/‖C_des‖",
                graspc::runtime::regulate::Metric::LogEuclidean => {
                    "log-euclidean ‖log C_g − log C_des‖"
                }
                _ => "affine-invariant ‖log(C_des^-½ C_g C_des^-½)‖",
            },
            out.compliance_residual,
            out.tol,
            if out.active_bounds.is_empty() {
                String::new()
            } else {
                format!("; on bounds: {}", out.active_bounds.join(", "))
            }
        );
        say!("{}", report::state_table(&out.state));
        let n = out.compliance.nrows();
        let labels: Vec<String> = (1..=n).map(|i| format!("u{i}")).collect();
        say!(
            "{}",
            report::matrix_table("C_g reached", &out.compliance, &labels)
        );
        if let Some(k) = &out.stiffness {
            say!("{}", report::matrix_table("K_g reached", k, &labels));
        }
        let title = match out.target_form {
            graspc::runtime::regulate::TargetForm::Stiffness => "target (K_g)",
            graspc::runtime::regulate::TargetForm::Compliance => "target",
        };
        say!("{}", report::target_table(title, &out.target, &labels));
        for (k, t) in out.task.iter().enumerate() {
            let what = match (&t.direction, &t.plane_normal) {
                (Some(d), _) => format!("dᵀCd along {d:?}"),
                (_, Some(n)) => format!("largest compliance across {n:?}"),
                _ => String::new(),
            };
            let value = t.target.or(t.bound).unwrap_or(f64::NAN);
            sayln!(
                "task term {k}: {}{what} = {:.6e} ({} {:.6e}{})",
                if t.rotational { "rotational " } else { "" },
                t.achieved,
                t.kind,
                value,
                match t.active {
                    Some(true) => ", active",
                    Some(false) => ", inactive",
                    None => "",
                }
            );
        }
        say!("{}", report::physics_table(&out.physics));
    }
    if !json && !out.binding_constraints.is_empty() {
        sayln!(
            "binding contact constraints: {}",
            out.binding_constraints.join("; ")
        );
    }
    for w in &out.physics.warnings {
        note!("graspc: warning: {w}");
    }
    Ok(match failure {
        None => 0,
        Some((_, message, code)) => {
            note!("graspc: {message}");
            code
        }
    })
}

#[cfg(test)]
#[path = "../tests/common/mod.rs"]
mod common;

#[cfg(test)]
mod tests {
    use std::path::Path;
    use std::sync::atomic::{AtomicUsize, Ordering};

    use graspc::api::Job;

    use super::common::Rng;
    use super::common::fuzz::*;
    use super::*;

    const ARGS: &[&str] = &[
        "compliance",
        "regulate",
        "eval",
        "paper",
        "codegen",
        "rrr2d",
        "pinch3d",
        "models/rrr2d",
        "nope",
        "--kq",
        "--sigma",
        "--w",
        "--json",
        "--target",
        "--vary",
        "kq",
        "sigma",
        "kq,sigma",
        "--kq-start",
        "--sigma-start",
        "--tol",
        "--max-iter",
        "-v",
        "--state",
        "--force",
        "300",
        "350,350",
        "-0.3,0.1,0.2",
        "nan",
        "inf",
        "-1",
        "1e308",
        "0",
        "1,2,3,4,5,6",
        "8,6,0.01,0,0.16,0",
        "8.4,6.1,0.0125,0,0.12,0",
        "1e308,1e308,1e308,0,0,0",
        "0,0,0,0,0,0",
        "1000,1000,1,0,0,0",
        "kq,kq",
        "--weights",
        "identity",
        "250",
        "--config-target",
        "x",
        "",
        "--",
        "-h",
    ];

    /// Regulations of the CLI fuzz that returned an answer (the outer loop ran).
    static REGULATED: AtomicUsize = AtomicUsize::new(0);

    struct Check;
    impl Job for Check {
        type Output = Result<bool, graspc::errors::Error>;
        fn run<M: graspc::runtime::GraspModel>(self, _: &M, _: api::Evaluation) -> Self::Output
        where
            nalgebra::DefaultAllocator: graspc::runtime::ModelAllocator<M::D, M::I, M::U>,
        {
            Ok(true)
        }
    }

    #[test]
    fn cli_parsing_and_inputs_never_panic_nor_answer_nan() {
        let n = cases();
        let mut rng = Rng::new(seed() ^ 0xA5A5);
        let mut panics = Vec::new();
        let mut solved = 0usize;
        let prev = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).expect("repo root");
        for case in 0..n {
            let k = (rng.next_u64() % 6) as usize;
            let mut argv = vec!["graspc".to_string()];
            if rng.unit() < 0.8 {
                // mostly well-formed heads, so that the value checks and solves are reached
                argv.push(
                    ["compliance", "compliance", "regulate", "eval"][(rng.next_u64() % 4) as usize]
                        .to_string(),
                );
                argv.push(
                    ["rrr2d", "pinch3d", "models/rrr2d", "nope"][(rng.next_u64() % 4) as usize]
                        .to_string(),
                );
            }
            if argv.get(1).is_some_and(|c| c == "regulate") && rng.unit() < 0.7 {
                // a target that parses, so that most regulations reach the outer loop
                argv.push("--target".into());
                let t = [
                    "8.4,6.1,0.0125,0,0.12,0",
                    "8,6,0.01,0,0.16,0",
                    "5,4,0.02,0,0.1,0",
                ];
                argv.push(t[(rng.next_u64() % 3) as usize].into());
            }
            for _ in 0..k {
                argv.push(ARGS[(rng.next_u64() as usize) % ARGS.len()].to_string());
            }
            let r = guarded(|| {
                let Ok(cli) = Cli::try_parse_from(&argv) else {
                    return Ok(false);
                };
                match cli.command {
                    Command::Compliance {
                        model,
                        kq,
                        sigma,
                        w,
                        ..
                    } => {
                        match graspc_cli::models::with_model(
                            &model,
                            graspc::api::ComplianceJob(Inputs { kq, sigma, w }),
                        ) {
                            Ok(Ok((out, _))) => {
                                assert!(out.compliance.iter().all(|x| x.is_finite()), "NaN in C_g");
                                assert!(all_finite(&out.state.u) && all_finite(&out.state.f));
                                Ok(true)
                            }
                            Ok(Err(e)) | Err(e) => {
                                assert!(!e.to_string().is_empty());
                                Ok(false)
                            }
                        }
                    }
                    Command::Regulate(c) => {
                        graspc_cli::models::with_model(&c.model, Check)??;
                        // the whole command: target checks, start checks, the outer loop
                        let mut a = c.into_args(false);
                        // the fuzzer writes no files: the plot is drawn below, in memory
                        a.plot = None;
                        match graspc_cli::commands::regulate_args(a) {
                            Ok(out) => {
                                assert!(out.compliance.iter().all(|x| x.is_finite()), "NaN in C_g");
                                assert!(all_finite(&out.state.kq) && all_finite(&out.state.q));
                                assert!(out.compliance_residual.is_finite());
                                // every answer has a convergence plot (and drawing it never panics)
                                let svg = graspc_cli::plots::convergence::plot(
                                    &out.convergence("fuzz".into()),
                                )
                                .expect("a convergence plot");
                                assert!(svg.contains("<svg"));
                                REGULATED.fetch_add(1, Ordering::Relaxed);
                                Ok(true)
                            }
                            Err(e) => {
                                assert!(!e.to_string().is_empty());
                                Ok(false)
                            }
                        }
                    }
                    Command::Eval { state, .. } => {
                        api::read_state(Path::new(&state)).map(|_| false)
                    }
                    _ => Ok(false),
                }
            });
            match r {
                Ok(Ok(true)) => solved += 1,
                Ok(_) => {}
                Err(msg) => panics.push(format!("case {case}: {argv:?}: {msg}")),
            }
        }
        std::panic::set_hook(prev);
        eprintln!(
            "cli fuzz: {n} argument vectors, {solved} answered ({} of them regulations that ran the outer loop), {} panics",
            REGULATED.load(Ordering::Relaxed),
            panics.len()
        );
        assert!(
            panics.is_empty(),
            "{} panics, first: {}",
            panics.len(),
            panics[0]
        );
    }
}
