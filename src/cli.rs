//! The command line: argument parsing (clap) and the commands, usable as a library so
//! that tests and fuzzers drive exactly what the `graspc` binary runs.

use std::io::Write as _;
use std::path::PathBuf;

use clap::{Parser, Subcommand};

use graspc_runtime::ModelAllocator;

use crate::api::{self, Evaluation, Inputs};
use crate::errors::Error;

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
    Regulate {
        /// A models/NAME directory or the name of a compiled-in model.
        model: String,
        /// Target compliance: the flattening C11,C22,..,C12,C13,.. (diagonal, then the
        /// upper triangle row by row), or a JSON file with the full matrix as nested rows.
        #[arg(long, allow_hyphen_values = true)]
        target: String,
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
        #[arg(long, default_value = "scaled")]
        weights: String,
        /// Regulate among valid grasps only (contacts pushing, inside their friction cones,
        /// stable equilibrium): the default when the model declares friction.
        #[arg(long, conflicts_with = "no_contact_constraints")]
        contact_constraints: bool,
        /// The paper's unconstrained Algorithm 1, even when the model declares friction.
        #[arg(long)]
        no_contact_constraints: bool,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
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
    Sweep(crate::sweep::SweepCommand),
    /// Run the paper's Sec. VI experiments and compare with the printed values.
    Paper {
        /// Print JSON.
        #[arg(long)]
        json: bool,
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
    let _ = writeln!(std::io::stdout().lock(), "{s}");
    Ok(())
}

/// `compliance` as a [`api::Job`].
pub struct ComplianceJob(pub Inputs);
impl api::Job for ComplianceJob {
    type Output = Result<(api::SolveOutput, Vec<String>), Error>;
    fn run<M: crate::runtime::GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        Ok((api::compliance(m, ev, &self.0)?, crate::report::u_labels(m)))
    }
}

/// `eval` as a [`api::Job`].
pub struct EvalJob(pub api::State, pub PathBuf);
impl api::Job for EvalJob {
    type Output = Result<api::EvalOutput, Error>;
    fn run<M: crate::runtime::GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        api::eval(m, ev, &self.0, &self.1)
    }
}

/// Prints one warning line per violated physical condition to stderr; the exit status
/// for an answer that is (`valid`) or is not a valid grasp under `--strict`.
fn physics_status(p: &api::Physics, strict: bool) -> i32 {
    for w in &p.warnings {
        eprintln!("graspc: warning: {w}");
    }
    if strict && !p.valid {
        eprintln!("graspc: the answer is not a valid grasp (--strict)");
        crate::errors::EXIT_INVALID
    } else {
        0
    }
}

/// Run a parsed command line; the result is the exit status.
pub fn run(cli: Cli) -> Result<i32, Error> {
    let strict = cli.strict;
    match cli.command {
        Command::Compliance {
            model,
            kq,
            sigma,
            w,
            json,
        } => {
            let (out, labels) =
                match api::with_model(&model, ComplianceJob(Inputs { kq, sigma, w }))? {
                    Ok(o) => o,
                    Err(Error::NoEquilibrium {
                        reason,
                        groups,
                        best,
                    }) => {
                        // the answer is not valid, but the best state is still worth seeing
                        if let (true, Some(state)) = (json, &best) {
                            print_json(&serde_json::json!({
                                "model": model,
                                "converged": false,
                                "stop_reason": reason,
                                "state": state,
                            }))?;
                        }
                        return Err(Error::NoEquilibrium {
                            reason,
                            groups,
                            best,
                        });
                    }
                    Err(e) => return Err(e),
                };
            if json {
                print_json(&out)?;
            } else {
                let _ = write!(
                    std::io::stdout().lock(),
                    "{}{}",
                    crate::report::solve_table(&out, &labels),
                    out.physics.table()
                );
            }
            Ok(physics_status(&out.physics, strict))
        }
        Command::Eval { model, state, json } => {
            let st = api::read_state(&state)?;
            let out = api::with_model(&model, EvalJob(st, state.clone()))??;
            if json {
                print_json(&out)?;
            } else {
                let _ = write!(
                    std::io::stdout().lock(),
                    "{}{}",
                    crate::report::eval_table(&out),
                    out.physics.table()
                );
            }
            Ok(physics_status(&out.physics, strict))
        }
        Command::Regulate {
            model,
            target,
            vary,
            kq_start,
            sigma_start,
            tol,
            max_iter,
            verbose,
            config_target,
            force,
            weights,
            contact_constraints,
            no_contact_constraints,
            json,
        } => crate::regulation::run_cli(crate::regulation::RegulateArgs {
            model,
            target,
            vary,
            kq_start,
            sigma_start,
            tol,
            max_iter,
            verbose,
            config: config_target,
            force,
            weights,
            constraints: if contact_constraints {
                Some(true)
            } else if no_contact_constraints {
                Some(false)
            } else {
                None
            },
            strict,
            json,
        }),
        Command::Sweep(c) => crate::sweep::run_cli(c.into_args(strict)),
        Command::Paper { json } => crate::paper::run_cli(json),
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
            if !dkq.is_finite() || !dsigma.is_finite() {
                return Err(Error::Usage {
                    option: "--dkq/--dsigma".into(),
                    message: "increments must be finite".into(),
                });
            }
            let r = crate::example::run(model.as_deref().unwrap_or("dlr_hit_ii"), dkq, dsigma)?;
            if json {
                print_json(&r)?;
            } else {
                let _ = write!(std::io::stdout().lock(), "{}", crate::example::table(&r));
            }
            Ok(if crate::example::passes(&r) {
                0
            } else {
                crate::errors::EXIT_NUMERICAL
            })
        }
        Command::Codegen { models, out, all } => {
            let root = PathBuf::from(".");
            let dirs = if all {
                crate::codegen::model_dirs(&root.join("models"))?
            } else {
                models
            };
            if dirs.is_empty() {
                return Err(Error::Usage {
                    option: "codegen".into(),
                    message: "give model directories or --all".into(),
                });
            }
            for dir in &dirs {
                let code = crate::codegen::generate(dir)?;
                let name = dir
                    .canonicalize()
                    .ok()
                    .and_then(|c| c.file_name().and_then(|n| n.to_str()).map(str::to_string))
                    .unwrap_or_else(|| "model".into());
                let file = match (&out, dirs.len()) {
                    (Some(o), 1) if o.extension().is_some() => o.clone(),
                    (Some(o), _) => o.join(format!("{name}.rs")),
                    (None, _) => root.join("generated").join(format!("{name}.rs")),
                };
                if let Some(parent) = file.parent() {
                    std::fs::create_dir_all(parent).map_err(|source| {
                        Error::from(crate::codegen::CodegenError::Write {
                            file: parent.to_path_buf(),
                            source,
                        })
                    })?;
                }
                std::fs::write(&file, code).map_err(|source| {
                    Error::from(crate::codegen::CodegenError::Write {
                        file: file.clone(),
                        source,
                    })
                })?;
                eprintln!("graspc: wrote {}", file.display());
            }
            Ok(0)
        }
    }
}
