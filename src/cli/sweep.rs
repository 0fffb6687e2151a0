//! `graspc sweep`: the command-line arguments and the streaming writer (JSON lines on
//! stdout, or a JSON-lines/CSV file written atomically) over the library's
//! [`graspc::sweep::run_cases`].

use std::io::{IsTerminal as _, Write};
use std::path::{Path, PathBuf};

use serde_json::Value;

use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::sweep::*;

/// `graspc sweep` on the command line.
#[derive(clap::Args, Debug)]
pub struct SweepCommand {
    /// A models/NAME directory or the name of a compiled-in model.
    pub model: String,
    /// JSON-lines file: one case a line, with any of `kq` (one number or one per joint),
    /// `sigma`, `w`, and optionally a regulation `target` (flattening or nested rows),
    /// `vary`, `tol`.
    #[arg(long)]
    pub cases: Option<PathBuf>,
    /// A grid axis NAME=START:STOP:N (NAME kq, kqN, sigmaN or wN, N from 1); repeat for a
    /// Cartesian product (the last axis varies fastest).
    #[arg(long, allow_hyphen_values = true)]
    pub grid: Vec<String>,
    /// Output file: `.csv` for CSV, anything else JSON lines (default: JSON lines on stdout).
    #[arg(long, short)]
    pub out: Option<PathBuf>,
    /// Threads (default: one per core).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Start every case from the model's initial state instead of the previous case's
    /// equilibrium.
    #[arg(long)]
    pub no_continuation: bool,
    /// Draw the chosen C_g entries over the grid into this SVG file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// The entries to plot, e.g. C11,C13 (default: the diagonal).
    #[arg(long)]
    pub plot_entries: Option<String>,
}

impl SweepCommand {
    /// The arguments of [`run_cli`].
    pub fn into_args(self, strict: bool) -> SweepArgs {
        SweepArgs {
            model: self.model,
            cases: self.cases,
            grid: self.grid,
            out: self.out,
            jobs: self.jobs,
            no_continuation: self.no_continuation,
            plot: self.plot,
            plot_entries: self.plot_entries,
            strict,
        }
    }
}

/// The `sweep` command's arguments.
#[derive(Debug, Clone)]
pub struct SweepArgs {
    /// Model directory or compiled-in name.
    pub model: String,
    /// `--cases FILE.jsonl`.
    pub cases: Option<PathBuf>,
    /// `--grid NAME=START:STOP:N` (repeatable).
    pub grid: Vec<String>,
    /// `-o OUT.jsonl|OUT.csv` (default: JSON lines on stdout).
    pub out: Option<PathBuf>,
    /// `--jobs N` (default: one per core).
    pub jobs: Option<usize>,
    /// `--no-continuation`: every case from the model's initial state.
    pub no_continuation: bool,
    /// `--plot FILE.svg`.
    pub plot: Option<PathBuf>,
    /// `--plot-entries C11,C22` (default: the diagonal).
    pub plot_entries: Option<String>,
    /// `--strict`: exit 5 when an answer is not a valid grasp.
    pub strict: bool,
}

/// Where the answers go: standard output (JSON lines), or a file written atomically
/// (JSON lines or CSV), renamed over its target only once every case is written.
enum Out {
    Stdout(std::io::BufWriter<std::io::Stdout>),
    Lines(std::io::BufWriter<graspc::output::AtomicFile>),
    Csv(Box<csv::Writer<graspc::output::AtomicFile>>, usize),
}

/// A failed write of the answers: kind `output` (exit status 2), naming the file.
fn write_err(file: &Path, e: impl std::fmt::Display) -> Error {
    graspc::output::output_error(file, e)
}

/// One answer as a JSON line; a closed pipe (`| head`) ends the output quietly.
fn write_line(w: &mut dyn Write, json: &Value, out_name: &Path) -> Result<(), Error> {
    let line = serde_json::to_string(json).map_err(|e| write_err(out_name, e))?;
    match writeln!(w, "{line}") {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(write_err(out_name, e)),
    }
}

/// The `sweep` command.
pub fn run_cli(a: SweepArgs) -> Result<i32, Error> {
    let model = LoadedModel::load(&a.model)?;
    let (dims, phi_i0) = (model.dims()?, model.initial_phi_i()?);
    let cases = match (&a.cases, a.grid.is_empty()) {
        (Some(f), true) => read_cases(f)?,
        (None, false) => {
            let axes = a
                .grid
                .iter()
                .map(|g| parse_axis(g))
                .collect::<Result<Vec<_>, _>>()?;
            grid_cases(&axes, &dims, &phi_i0)?
        }
        (Some(_), false) => {
            return Err(usage(
                "--grid",
                "give either --cases or --grid, not both".into(),
            ));
        }
        (None, true) => return Err(usage("sweep", "give --cases FILE.jsonl or --grid".into())),
    };
    if a.plot.is_some() && a.grid.is_empty() {
        return Err(usage(
            "--plot",
            "a plot needs a --grid (its axes are the plot's)".into(),
        ));
    }
    if a.plot.is_some() && a.grid.len() > 2 {
        return Err(usage(
            "--plot",
            "a plot takes a one- or two-axis grid".into(),
        ));
    }
    let names = flat_names(dims.n_u);
    let plot_idx: Vec<usize> = match &a.plot_entries {
        None => (0..dims.n_u).collect(),
        Some(s) => s
            .split(',')
            .map(|e| {
                names.iter().position(|n| n == e.trim()).ok_or_else(|| {
                    usage(
                        "--plot-entries",
                        format!("`{e}` is not one of {}", names.join(", ")),
                    )
                })
            })
            .collect::<Result<_, _>>()?,
    };
    if a.jobs == Some(0) {
        return Err(usage("--jobs", "needs at least 1".into()));
    }
    let mut out = match &a.out {
        Some(p) if p.extension().is_some_and(|e| e == "csv") => {
            let f = graspc::output::AtomicFile::create(p).map_err(graspc::output::write_error)?;
            let mut w = csv::Writer::from_writer(f);
            let mut head = vec!["case".to_string(), "input".into(), "converged".into()];
            head.extend(
                ["stop_reason", "valid", "stable", "equilibrium_residual"].map(String::from),
            );
            head.extend(names.iter().cloned());
            head.push("error".into());
            w.write_record(&head).map_err(|e| write_err(p, e))?;
            Out::Csv(Box::new(w), names.len())
        }
        Some(p) => Out::Lines(std::io::BufWriter::new(
            graspc::output::AtomicFile::create(p).map_err(graspc::output::write_error)?,
        )),
        None => {
            // a standard output closed at the start fails now, not after the work
            graspc::output::check_stdout().map_err(|e| write_err(Path::new("-"), e))?;
            Out::Stdout(std::io::BufWriter::new(std::io::stdout()))
        }
    };
    let out_name = a.out.clone().unwrap_or_else(|| PathBuf::from("stdout"));
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(cases.len() as u64);
        if let Ok(st) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases  {per_sec}  ETA {eta}",
        ) {
            b.set_style(st);
        }
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut worst = 0;
    let mut invalid = false;
    let mut plot_data: Vec<(Vec<f64>, Option<Vec<f64>>)> = Vec::new();
    let keep_plot = a.plot.is_some();
    let t0 = std::time::Instant::now();
    run_cases(
        &model,
        &cases,
        a.jobs.unwrap_or(0),
        !a.no_continuation,
        |r| {
            worst = worst.max(r.exit_code);
            if r.json.get("valid") == Some(&Value::Bool(false)) {
                invalid = true;
            }
            match &mut out {
                Out::Stdout(w) => write_line(w, &r.json, &out_name)?,
                Out::Lines(w) => write_line(w, &r.json, &out_name)?,
                Out::Csv(w, n) => {
                    let g = |k: &str| r.json.get(k).map(|v| v.to_string()).unwrap_or_default();
                    let mut rec = vec![
                        r.case.to_string(),
                        r.json
                            .get("input")
                            .map(|v| v.to_string())
                            .unwrap_or_default(),
                        g("converged"),
                        r.json
                            .get("stop_reason")
                            .and_then(Value::as_str)
                            .unwrap_or("")
                            .to_string(),
                        g("valid"),
                        g("stable"),
                        g("equilibrium_residual"),
                    ];
                    match &r.flat {
                        Some(f) => rec.extend(f.iter().map(|x| format!("{x:e}"))),
                        None => rec.extend((0..*n).map(|_| String::new())),
                    }
                    rec.push(
                        r.json
                            .pointer("/error/message")
                            .and_then(Value::as_str)
                            .unwrap_or("")
                            .to_string(),
                    );
                    w.write_record(&rec).map_err(|e| write_err(&out_name, e))?;
                }
            }
            if keep_plot {
                plot_data.push((cases[r.case].coords.clone(), r.flat.clone()));
            }
            bar.inc(1);
            Ok(())
        },
    )?;
    bar.finish_and_clear();
    match out {
        Out::Stdout(mut w) => match w.flush() {
            Ok(()) => {}
            // a closed pipe (`| head`): the reader wanted no more
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
            Err(e) => return Err(write_err(&out_name, e)),
        },
        Out::Lines(w) => {
            let f = w
                .into_inner()
                .map_err(|e| write_err(&out_name, e.error()))?;
            f.commit().map_err(graspc::output::write_error)?;
        }
        Out::Csv(w, _) => {
            let f = w
                .into_inner()
                .map_err(|e| write_err(&out_name, e.error()))?;
            f.commit().map_err(graspc::output::write_error)?;
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    note!(
        "graspc: {} cases in {:.3} s ({:.0} cases/s)",
        cases.len(),
        secs,
        cases.len() as f64 / secs.max(1e-9)
    );
    if let Some(p) = &a.plot {
        let axes = a
            .grid
            .iter()
            .map(|g| parse_axis(g))
            .collect::<Result<Vec<_>, _>>()?;
        let sel: Vec<String> = plot_idx.iter().map(|&i| names[i].clone()).collect();
        let svg = plot_svg(&model, &axes, &plot_data, &plot_idx, &sel)?;
        graspc::output::write_atomic(p, svg.as_bytes()).map_err(graspc::output::write_error)?;
        note!("graspc: wrote {}", graspc::output::shown(p));
    }
    if a.strict && invalid {
        note!("graspc: some answers are not valid grasps (--strict)");
        return Ok(graspc::errors::EXIT_INVALID.max(worst));
    }
    if worst != 0 {
        note!(
            "graspc: some cases have no answer (their lines carry `error` or `converged: false`)"
        );
    }
    Ok(worst)
}
