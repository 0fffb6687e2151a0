//! `graspc sweep`: the command-line arguments and the streaming writer (JSON lines on
//! stdout, or a JSON-lines/CSV file written atomically) over the library's
//! [`graspc::sweep::run_cases`].

use std::io::{IsTerminal as _, Write};
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};

use serde_json::Value;

use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::sweep::*;
use graspc_cli::plots::sweep::{MAX_PLOT_CASES, PlotValues, plot_svg};

/// `graspc sweep` on the command line.
#[derive(clap::Args, Debug)]
pub struct SweepCommand {
    /// A models/NAME directory or the name of a compiled-in model.
    pub model: String,
    /// JSON-lines file (`-`: standard input; a FIFO or pipe is read as it comes): one
    /// case a line, with any of `kq` (one number or one per joint), `sigma`, `w`, and
    /// optionally a regulation `target` (flattening or nested rows), `vary`, `tol`.
    #[arg(long)]
    pub cases: Option<PathBuf>,
    /// A grid axis NAME=START:STOP:N (NAME kq, kqN, sigmaN or wN, N from 1); repeat for a
    /// Cartesian product (the last axis varies fastest).
    #[arg(long, allow_hyphen_values = true)]
    pub grid: Vec<String>,
    /// Output file: `.csv` for CSV, anything else JSON lines (default: JSON lines on stdout).
    #[arg(long, short)]
    pub out: Option<PathBuf>,
    /// Threads (default: one per core; at most 4 per core).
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
    Lines(std::io::BufWriter<graspc_cli::output::AtomicFile>),
    Csv(Box<csv::Writer<graspc_cli::output::AtomicFile>>, usize),
}

/// A failed write of the answers: kind `output` (exit status 2), naming the file.
fn write_err(file: &Path, e: impl std::fmt::Display) -> Error {
    graspc_cli::output::output_error(file, e)
}

/// The sweep's answers on their way out: the output, the exit status so far (from the
/// typed results), the plotted values and the progress bar.
struct CliSink {
    out: Out,
    out_name: PathBuf,
    worst: i32,
    invalid: bool,
    plot: Option<PlotValues>,
    bar: indicatif::ProgressBar,
    written: usize,
    /// The reader of standard output went away (`| head`).
    closed: bool,
}

impl CliSink {
    /// One answer as a JSON line; a closed pipe (`| head`) ends the sweep quietly.
    fn line(&mut self, json: &Value) -> Result<ControlFlow<()>, Error> {
        let line = serde_json::to_string(json).map_err(|e| write_err(&self.out_name, e))?;
        let w: &mut dyn Write = match &mut self.out {
            Out::Stdout(w) => w,
            Out::Lines(w) => w,
            Out::Csv(..) => return Ok(ControlFlow::Continue(())),
        };
        match writeln!(w, "{line}") {
            Ok(()) => Ok(ControlFlow::Continue(())),
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(ControlFlow::Break(()))
            }
            Err(e) => Err(write_err(&self.out_name, e)),
        }
    }
}

impl SweepSink for CliSink {
    fn case(&mut self, r: CaseResult) -> Result<ControlFlow<()>, Error> {
        self.worst = self.worst.max(r.exit_code);
        if r.valid == Some(false) {
            self.invalid = true;
        }
        if let Some(p) = &mut self.plot {
            p.push(r.flat.as_deref());
        }
        self.written += 1;
        self.bar.inc(1);
        if let Out::Csv(w, n) = &mut self.out {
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
            w.write_record(&rec)
                .map_err(|e| write_err(&self.out_name, e))?;
            return Ok(ControlFlow::Continue(()));
        }
        self.line(&r.json)
    }

    fn between_chunks(&mut self) -> Result<ControlFlow<()>, Error> {
        // answers on standard output go out chunk by chunk, not when a buffer fills: a
        // reader of a slow sweep sees every answer as soon as it is in order
        if let Out::Stdout(w) = &mut self.out {
            match w.flush() {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                    self.closed = true;
                    return Ok(ControlFlow::Break(()));
                }
                Err(e) => return Err(write_err(&self.out_name, e)),
            }
        }
        Ok(ControlFlow::Continue(()))
    }
}

/// The `sweep` command.
pub fn run_cli(a: SweepArgs) -> Result<i32, Error> {
    // refused at once, before the model is loaded or any thread exists
    let jobs = match a.jobs {
        Some(0) => return Err(usage("--jobs", "needs at least 1".into())),
        Some(j) => resolve_jobs(j)?,
        None => resolve_jobs(0)?,
    };
    let axes = a
        .grid
        .iter()
        .map(|g| parse_axis(g))
        .collect::<Result<Vec<_>, _>>()?;
    match (&a.cases, axes.is_empty()) {
        (Some(_), false) => {
            return Err(usage(
                "--grid",
                "give either --cases or --grid, not both".into(),
            ));
        }
        (None, true) => {
            return Err(usage(
                "sweep",
                "give --cases FILE.jsonl (or - for standard input) or --grid".into(),
            ));
        }
        _ => {}
    }
    if a.plot.is_some() && axes.is_empty() {
        return Err(usage(
            "--plot",
            "a plot needs a --grid (its axes are the plot's)".into(),
        ));
    }
    if a.plot.is_some() && axes.len() > 2 {
        return Err(usage(
            "--plot",
            "a plot takes a one- or two-axis grid".into(),
        ));
    }
    if a.plot.is_some() {
        let n = grid_len(&axes)?;
        if n > MAX_PLOT_CASES {
            return Err(usage(
                "--plot",
                format!(
                    "a plot takes at most {MAX_PLOT_CASES} cases (every point is drawn); this grid has {n}"
                ),
            ));
        }
    }
    // the command line's load options: --allow-units, --from-unloaded
    let model = LoadedModel::load_with(&a.model, &graspc_cli::models::options())?;
    let (dims, phi_i0) = (model.dims()?, model.initial_phi_i()?);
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
    // the cases: a grid generated lazily, or lines read as they come
    enum Source {
        Grid(GridCases),
        Lines(FileCases),
    }
    let source = match &a.cases {
        Some(f) => Source::Lines(FileCases::open(f)?),
        None => Source::Grid(GridCases::new(&axes, &dims, &phi_i0)?),
    };
    let len_hint = match &source {
        Source::Grid(g) => g.len_hint(),
        Source::Lines(l) => l.len_hint(),
    };
    let out = match &a.out {
        Some(p) if p.extension().is_some_and(|e| e == "csv") => {
            let f = graspc_cli::output::AtomicFile::create(p)
                .map_err(graspc_cli::output::write_error)?;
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
            graspc_cli::output::AtomicFile::create(p).map_err(graspc_cli::output::write_error)?,
        )),
        None => {
            // a standard output closed at the start fails now, not after the work
            graspc_cli::output::check_stdout().map_err(|e| write_err(Path::new("-"), e))?;
            Out::Stdout(std::io::BufWriter::new(std::io::stdout()))
        }
    };
    let bar = if std::io::stderr().is_terminal() {
        let (b, template) = match len_hint {
            Some(n) => (
                indicatif::ProgressBar::new(n as u64),
                "{bar:40} {pos}/{len} cases  {per_sec}  ETA {eta}",
            ),
            None => (
                indicatif::ProgressBar::no_length(),
                "{spinner} {pos} cases  {per_sec}",
            ),
        };
        if let Ok(st) = indicatif::ProgressStyle::with_template(template) {
            b.set_style(st);
        }
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut sink = CliSink {
        out,
        out_name: a.out.clone().unwrap_or_else(|| PathBuf::from("stdout")),
        worst: 0,
        invalid: false,
        plot: a.plot.as_ref().map(|_| PlotValues::new(plot_idx.clone())),
        bar,
        written: 0,
        closed: false,
    };
    let t0 = std::time::Instant::now();
    let continuation = !a.no_continuation;
    match source {
        Source::Grid(g) => run_stream(&model, g, jobs, continuation, &mut sink)?,
        Source::Lines(l) => run_stream(&model, l, jobs, continuation, &mut sink)?,
    };
    sink.bar.finish_and_clear();
    let out_name = sink.out_name.clone();
    match sink.out {
        Out::Stdout(mut w) => match w.flush() {
            Ok(()) => {}
            // a closed pipe (`| head`): the reader wanted no more
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => sink.closed = true,
            Err(e) => return Err(write_err(&out_name, e)),
        },
        Out::Lines(w) => {
            let f = w
                .into_inner()
                .map_err(|e| write_err(&out_name, e.into_error()))?;
            f.commit().map_err(graspc_cli::output::write_error)?;
        }
        Out::Csv(w, _) => {
            let f = w
                .into_inner()
                .map_err(|e| write_err(&out_name, e.into_error()))?;
            f.commit().map_err(graspc_cli::output::write_error)?;
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    note!(
        "graspc: {} cases in {:.3} s ({:.0} cases/s){}",
        sink.written,
        secs,
        sink.written as f64 / secs.max(1e-9),
        if sink.closed {
            " (the reader of the output went away)"
        } else {
            ""
        }
    );
    if let (Some(p), Some(data)) = (&a.plot, &sink.plot) {
        let sel: Vec<String> = plot_idx.iter().map(|&i| names[i].clone()).collect();
        let svg = plot_svg(&model, &axes, data, &sel)?;
        graspc_cli::output::write_atomic(p, svg.as_bytes())
            .map_err(graspc_cli::output::write_error)?;
        note!("graspc: wrote {}", graspc_cli::output::shown(p));
    }
    let worst = sink.worst;
    if a.strict && sink.invalid {
        note!("graspc: some answers are not valid grasps (--strict)");
        return Ok(graspc::schema::EXIT_INVALID.max(worst));
    }
    if worst != 0 {
        note!(
            "graspc: some cases have no answer (their lines carry `error` or `converged: false`)"
        );
    }
    Ok(worst)
}
