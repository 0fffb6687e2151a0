//! Many compliance (or regulation) cases on one model, in parallel (rayon), answered in
//! input order, and an SVG plot of chosen C_g entries over a grid. The `sweep` command's
//! arguments, its progress bar and its JSON-lines/CSV writer belong to the binary.
//!
//! Cases come from a JSON-lines file (each line any of `kq` (a number for every joint, or
//! one per joint), `sigma`, `w`, and optionally a regulation `target` with `vary` and
//! `tol`) or from a grid (`--grid sigma1=-0.5:0.5:21`, several axes make the Cartesian
//! product, the last axis varying fastest). Cases run in contiguous chunks; inside a
//! chunk every equilibrium solve starts from the previous case's equilibrium
//! (continuation, so a sweep follows one branch), the first of a chunk from the model's
//! initial state as a single `compliance` call does; a continuation that fails is
//! retried from the initial state.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

use graspc_runtime::{GraspModel, ModelAllocator};
use nalgebra::{DMatrix, DefaultAllocator};
use serde::Deserialize;
use serde_json::Value;

use crate::api::{self, Evaluation, Inputs, Job};
use crate::errors::{EXIT_NUMERICAL, Error};
use crate::loaded::LoadedModel;
use crate::regulation::{RegulateRequest, TargetSpec, parse_vary};

/// A number for every joint, or one value per joint.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum NumOrVec {
    One(f64),
    Many(Vec<f64>),
}

/// One input line of `--cases`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseLine {
    kq: Option<NumOrVec>,
    sigma: Option<Vec<f64>>,
    w: Option<Vec<f64>>,
    /// Regulation target: the flattening or nested rows.
    target: Option<Value>,
    vary: Option<String>,
    tol: Option<f64>,
}

/// One case of a sweep.
#[derive(Debug, Clone)]
pub struct Case {
    /// The independent variables (`None`: the model's).
    pub inputs: Inputs,
    /// A regulation instead of a compliance solve.
    pub regulate: Option<RegulateRequest>,
    /// The case as given (echoed in the output as `input`).
    pub input: Value,
    /// The grid coordinates (for plots), empty for `--cases`.
    pub coords: Vec<f64>,
}

/// One axis of `--grid`.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// As given: `sigma1`, `kq`, `kq3`, `w2`.
    pub name: String,
    /// 0 w, 1 kq, 2 sigma.
    pub group: usize,
    /// 0-based entry; `None` for every joint (`kq` only).
    pub index: Option<usize>,
    /// The values.
    pub values: Vec<f64>,
}

/// A usage error of the `sweep` command naming its option.
pub fn usage(option: &str, message: String) -> Error {
    Error::Usage {
        option: option.into(),
        message,
    }
}

/// Parse `NAME=START:STOP:N` (N ≥ 1 points, STOP included; N = 1 gives START).
pub fn parse_axis(s: &str) -> Result<Axis, Error> {
    let bad = |m: &str| {
        usage(
            "--grid",
            format!("`{s}`: {m} (expected e.g. sigma1=-0.5:0.5:21)"),
        )
    };
    let (name, range) = s.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let name = name.trim();
    let (group, rest) = if let Some(r) = name.strip_prefix("sigma") {
        (2, r)
    } else if let Some(r) = name.strip_prefix("kq") {
        (1, r)
    } else if let Some(r) = name.strip_prefix('w') {
        (0, r)
    } else {
        return Err(bad("the name must be kq, kqN, sigmaN or wN (N from 1)"));
    };
    let index = if rest.is_empty() {
        if group != 1 {
            return Err(bad("sigma and w need an entry number, e.g. sigma1"));
        }
        None
    } else {
        let k: usize = rest.parse().map_err(|_| bad("bad entry number"))?;
        if k == 0 {
            return Err(bad("entries count from 1"));
        }
        Some(k - 1)
    };
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("the range must be START:STOP:N"));
    }
    let a: f64 = parts[0].trim().parse().map_err(|_| bad("bad START"))?;
    let b: f64 = parts[1].trim().parse().map_err(|_| bad("bad STOP"))?;
    let n: usize = parts[2].trim().parse().map_err(|_| bad("bad N"))?;
    if !a.is_finite() || !b.is_finite() {
        return Err(bad("START and STOP must be finite"));
    }
    if n == 0 || n > 10_000_000 {
        return Err(bad("N must be between 1 and 10 000 000"));
    }
    let values = (0..n)
        .map(|i| {
            if n == 1 {
                a
            } else {
                a + (b - a) * i as f64 / (n - 1) as f64
            }
        })
        .collect();
    Ok(Axis {
        name: name.to_string(),
        group,
        index,
        values,
    })
}

/// The Cartesian product of the axes (the last varying fastest), as cases over the
/// model's initial independent variables (`phi_i0`, sizes from `dims`).
pub fn grid_cases(
    axes: &[Axis],
    dims: &graspc_runtime::Dims,
    phi_i0: &[f64],
) -> Result<Vec<Case>, Error> {
    let sizes = [dims.n_u, dims.n_q, dims.n_s];
    for a in axes {
        if let Some(i) = a.index
            && i >= sizes[a.group]
        {
            return Err(usage(
                "--grid",
                format!(
                    "`{}`: the model has {} such entries",
                    a.name, sizes[a.group]
                ),
            ));
        }
    }
    let total: usize = axes.iter().map(|a| a.values.len()).product();
    if total > 10_000_000 {
        return Err(usage(
            "--grid",
            format!("{total} cases is too many (at most 10 000 000)"),
        ));
    }
    let off = dims.i_offsets();
    let mut cases = Vec::with_capacity(total);
    for k in 0..total {
        let mut phi = phi_i0.to_vec();
        let mut rem = k;
        let mut coords = vec![0.0; axes.len()];
        for (ai, a) in axes.iter().enumerate().rev() {
            let n = a.values.len();
            coords[ai] = a.values[rem % n];
            rem /= n;
        }
        let mut input = serde_json::Map::new();
        for (ai, a) in axes.iter().enumerate() {
            let v = coords[ai];
            match a.index {
                Some(i) => phi[off[a.group] + i] = v,
                None => phi[off[a.group]..off[a.group] + sizes[a.group]].fill(v),
            }
            input.insert(a.name.clone(), Value::from(v));
        }
        cases.push(Case {
            inputs: Inputs {
                w: Some(phi[off[0]..off[0] + sizes[0]].to_vec()),
                kq: Some(phi[off[1]..off[1] + sizes[1]].to_vec()),
                sigma: Some(phi[off[2]..off[2] + sizes[2]].to_vec()),
            },
            regulate: None,
            input: Value::Object(input),
            coords,
        });
    }
    Ok(cases)
}

/// Parse a JSON-lines case file (blank lines and lines starting with `#` skipped).
pub fn read_cases(file: &Path) -> Result<Vec<Case>, Error> {
    let text = std::fs::read_to_string(file).map_err(|e| Error::InputFile {
        file: file.to_path_buf(),
        message: format!("cannot read: {e}"),
    })?;
    cases_from_lines(text.lines(), file)
}

/// Parse cases, one JSON object a line (blank lines and `#` lines skipped); errors name
/// `file` and the line.
pub fn cases_from_lines<'a>(
    lines: impl Iterator<Item = &'a str>,
    file: &Path,
) -> Result<Vec<Case>, Error> {
    let mut cases = Vec::new();
    for (ln, line) in lines.enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let bad = |m: String| Error::InputFile {
            file: file.to_path_buf(),
            message: format!("line {}: {m}", ln + 1),
        };
        let input: Value =
            serde_json::from_str(line).map_err(|e| bad(format!("invalid JSON: {e}")))?;
        let c: CaseLine = serde_json::from_value(input.clone()).map_err(|e| {
            bad(format!(
                "{e} (a case has any of kq, sigma, w, and optionally target, vary, tol)"
            ))
        })?;
        let inputs = Inputs {
            kq: c.kq.map(|k| match k {
                NumOrVec::One(x) => vec![x],
                NumOrVec::Many(v) => v,
            }),
            sigma: c.sigma,
            w: c.w,
        };
        let regulate = match c.target {
            None => {
                if c.vary.is_some() || c.tol.is_some() {
                    return Err(bad("`vary` and `tol` need a `target`".into()));
                }
                None
            }
            Some(t) => {
                let target = match &t {
                    Value::Array(a) if a.iter().all(Value::is_number) => TargetSpec::Text(
                        a.iter()
                            .map(|x| x.to_string())
                            .collect::<Vec<_>>()
                            .join(","),
                    ),
                    Value::Array(a) if a.iter().all(Value::is_array) => {
                        let rows: Vec<Vec<f64>> = serde_json::from_value(t.clone())
                            .map_err(|e| bad(format!("`target`: {e}")))?;
                        let n = rows.len();
                        if rows.iter().any(|r| r.len() != n) {
                            return Err(bad("`target` must be square".into()));
                        }
                        TargetSpec::Matrix(DMatrix::from_fn(n, n, |r, k| rows[r][k]))
                    }
                    _ => {
                        return Err(bad(
                            "`target` must be the flattening (numbers) or nested rows".into(),
                        ));
                    }
                };
                let vary = parse_vary(c.vary.as_deref().unwrap_or("kq,sigma"))
                    .map_err(|e| bad(e.to_string()))?;
                let mut r = RegulateRequest::new(target, vary);
                r.tol = c.tol;
                r.start = inputs.clone();
                Some(r)
            }
        };
        cases.push(Case {
            inputs,
            regulate,
            input,
            coords: Vec::new(),
        });
    }
    Ok(cases)
}

/// The error's kind, as in the CLI's JSON error object ([`Error::kind`]).
pub fn error_kind(e: &Error) -> &'static str {
    e.kind()
}

/// The answer of one case.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The case's index in the input.
    pub case: usize,
    /// The output object: `case`, `input`, then the keys of `compliance --json` (or of
    /// `regulate --json`), or `error` with `kind`, `message`, `exit_status`.
    pub json: Value,
    /// C_g flattened (diagonal, then the upper triangle by rows), when solved.
    pub flat: Option<Vec<f64>>,
    /// The exit status this case alone would give (0 for an answer).
    pub exit_code: i32,
}

/// The flattening C11..Cnn, C12.., C23.. of nested rows.
pub fn flatten(rows: &[Vec<f64>]) -> Vec<f64> {
    let mut v: Vec<f64> = rows.iter().enumerate().map(|(i, r)| r[i]).collect();
    for (i, r) in rows.iter().enumerate() {
        v.extend(r.iter().skip(i + 1));
    }
    v
}

/// Names of the flattening's entries: C11, C22, …, C12, C13, ….
pub fn flat_names(n: usize) -> Vec<String> {
    let mut v: Vec<String> = (1..=n).map(|i| format!("C{i}{i}")).collect();
    for i in 1..=n {
        for j in i + 1..=n {
            v.push(format!("C{i}{j}"));
        }
    }
    v
}

struct ChunkJob<'a> {
    cases: &'a [Case],
    first: usize,
    continuation: bool,
}

fn with_case(mut v: Value, case: usize, input: &Value) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("case".into(), Value::from(case));
    m.insert("input".into(), input.clone());
    if let Value::Object(o) = &mut v {
        m.append(o);
    }
    Value::Object(m)
}

impl Job for ChunkJob<'_> {
    type Output = Vec<CaseResult>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let d = m.dims();
        // the previous case's φ_d and its chart (the orientation its ω = 0 refers to)
        let mut prev: Option<(Vec<f64>, graspc_runtime::Chart)> = None;
        let mut out = Vec::with_capacity(self.cases.len());
        for (k, c) in self.cases.iter().enumerate() {
            let case = self.first + k;
            let res: Result<(Value, Vec<Vec<f64>>), Error> = match &c.regulate {
                Some(req) => req.run_ref(m, ev).and_then(|o| {
                    let rows = o.compliance.clone();
                    Ok((
                        serde_json::to_value(&o).map_err(|e| usage("json", e.to_string()))?,
                        rows,
                    ))
                }),
                None => {
                    let start = if self.continuation {
                        prev.as_ref().map(|(pd, c)| (pd.as_slice(), *c))
                    } else {
                        None
                    };
                    let mut r = api::compliance_from(m, ev, &c.inputs, start);
                    if r.is_err() && start.is_some() {
                        r = api::compliance_from(m, ev, &c.inputs, None);
                    }
                    match r {
                        Ok(o) => {
                            prev = o
                                .state
                                .to_phi(&d, &graspc_runtime::Chart::initial(m))
                                .ok()
                                .map(|(pd, _, chart)| (pd, chart));
                            let rows = o.compliance.clone();
                            serde_json::to_value(&o)
                                .map(|v| (v, rows))
                                .map_err(|e| usage("json", e.to_string()))
                        }
                        Err(e) => {
                            prev = None;
                            Err(e)
                        }
                    }
                }
            };
            out.push(match res {
                Ok((v, rows)) => {
                    let exit_code = match v.get("converged").and_then(Value::as_bool) {
                        Some(true) | None => 0,
                        Some(_) if c.regulate.is_some() => crate::errors::EXIT_UNREACHED,
                        Some(_) => EXIT_NUMERICAL,
                    };
                    CaseResult {
                        case,
                        json: with_case(v, case, &c.input),
                        flat: Some(flatten(&rows)),
                        exit_code,
                    }
                }
                Err(e) => CaseResult {
                    case,
                    json: with_case(
                        // the error object every JSON failure prints (README: `exit_status`)
                        serde_json::json!({"error": crate::errors::error_object(
                            error_kind(&e),
                            &e.to_string(),
                            e.exit_code(),
                        )}),
                        case,
                        &c.input,
                    ),
                    flat: None,
                    exit_code: e.exit_code(),
                },
            });
        }
        out
    }
}

/// Run `cases` on `model` with `jobs` threads (0: one per core), calling `sink` with
/// every answer in input order as soon as it and all before it are done.
pub fn run_cases(
    model: &LoadedModel,
    cases: &[Case],
    jobs: usize,
    continuation: bool,
    mut sink: impl FnMut(CaseResult) -> Result<(), Error>,
) -> Result<(), Error> {
    let jobs = if jobs == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        jobs
    };
    // chunks long enough for continuation to pay, short enough to balance the threads
    // and keep the reorder buffer small
    let chunk = (cases.len() / (8 * jobs)).clamp(1, 64);
    let chunks: Vec<&[Case]> = cases.chunks(chunk).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| usage("--jobs", e.to_string()))?;
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, Result<Vec<CaseResult>, Error>)>();
    let mut result = Ok(());
    std::thread::scope(|s| {
        let chunks = &chunks;
        let next = &next;
        s.spawn(move || {
            pool.scope(|ps| {
                for _ in 0..jobs {
                    let tx = tx.clone();
                    ps.spawn(move |_| {
                        loop {
                            let i = next.fetch_add(1, Ordering::Relaxed);
                            if i >= chunks.len() {
                                break;
                            }
                            let job = ChunkJob {
                                cases: chunks[i],
                                first: i * chunk,
                                continuation,
                            };
                            if tx.send((i, model.run(job))).is_err() {
                                break;
                            }
                        }
                    });
                }
            });
            drop(tx);
        });
        let mut pending: BTreeMap<usize, Vec<CaseResult>> = BTreeMap::new();
        let mut want = 0;
        for (i, r) in rx {
            match r {
                Ok(v) => {
                    pending.insert(i, v);
                }
                Err(e) => {
                    result = Err(e);
                    // stop handing out work
                    next.store(usize::MAX / 2, Ordering::Relaxed);
                    break;
                }
            }
            while let Some(v) = pending.remove(&want) {
                for c in v {
                    if let Err(e) = sink(c) {
                        result = Err(e);
                        next.store(usize::MAX / 2, Ordering::Relaxed);
                    }
                }
                want += 1;
            }
            if result.is_err() {
                break;
            }
        }
    });
    result
}

/// An SVG figure of the chosen C_g entries over a one- or two-axis grid: one panel per
/// entry, x the last (fastest) axis, one curve per value of the first axis for a
/// two-axis grid. Cases without an answer leave gaps.
pub fn plot_svg(
    model: &LoadedModel,
    axes: &[Axis],
    data: &[(Vec<f64>, Option<Vec<f64>>)],
    entries: &[usize],
    names: &[String],
) -> Result<String, Error> {
    use plotters::prelude::*;
    let err = |e: String| usage("--plot", e);
    let panels = entries.len().max(1);
    let (w, h) = (720u32, 260 * panels as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let areas = root.split_evenly((panels, 1));
        let xa = axes.last().ok_or_else(|| err("no grid axis".into()))?;
        let families: Vec<f64> = if axes.len() == 2 {
            axes[0].values.clone()
        } else {
            vec![f64::NAN]
        };
        let (x0, x1) = (
            xa.values.iter().cloned().fold(f64::INFINITY, f64::min),
            xa.values.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        );
        let (x0, x1) = if x0 == x1 {
            (x0 - 0.5, x1 + 0.5)
        } else {
            (x0, x1)
        };
        for (pi, (area, &e)) in areas.iter().zip(entries).enumerate() {
            let ys: Vec<f64> = data
                .iter()
                .filter_map(|(_, f)| f.as_ref().map(|f| f[e]))
                .filter(|y| y.is_finite())
                .collect();
            let (mut y0, mut y1) = (
                ys.iter().cloned().fold(f64::INFINITY, f64::min),
                ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            );
            if !y0.is_finite() {
                (y0, y1) = (0.0, 1.0);
            }
            let pad = if y1 > y0 {
                0.05 * (y1 - y0)
            } else {
                0.5 * y0.abs().max(1e-12)
            };
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{} of {}", names[pi], model.name()),
                    ("sans-serif", 16),
                )
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc(axis_label(&xa.name))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for (fi, &fv) in families.iter().enumerate() {
                let color = Palette99::pick(fi).to_rgba();
                // one curve per family value; a case without an answer breaks it
                let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                for (coords, f) in data {
                    if axes.len() == 2 && coords[0] != fv {
                        continue;
                    }
                    match f {
                        Some(f) if f[e].is_finite() => {
                            if let Some(s) = segments.last_mut() {
                                s.push((coords[coords.len() - 1], f[e]));
                            }
                        }
                        _ => segments.push(Vec::new()),
                    }
                }
                let mut labelled = false;
                for s in segments.into_iter().filter(|s| !s.is_empty()) {
                    let series = chart
                        .draw_series(LineSeries::new(s, color.stroke_width(2)))
                        .map_err(|e| err(e.to_string()))?;
                    if axes.len() == 2 && !labelled {
                        series.label(format!("{} = {fv:.4}", axes[0].name)).legend(
                            move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                            },
                        );
                        labelled = true;
                    }
                }
            }
            if axes.len() == 2 && families.len() <= 12 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

fn axis_label(name: &str) -> String {
    if name.starts_with("sigma") {
        format!("{name} (rad, relative to q0)")
    } else if name.starts_with("kq") {
        format!("{name} (N·mm/rad)")
    } else {
        format!("{name} (N or N·mm)")
    }
}
