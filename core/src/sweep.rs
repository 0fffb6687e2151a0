//! Many compliance (or regulation) cases on one model, in parallel, answered in input
//! order as they complete, and an SVG plot of chosen C_g entries over a grid. The `sweep`
//! command's arguments, its progress bar and its JSON-lines/CSV writer belong to the
//! binary.
//!
//! Cases come from JSON lines (each line any of `kq` (a number for every joint, or one
//! per joint), `sigma`, `w`, and optionally a regulation `target` with `vary` and `tol`)
//! or from a grid (`--grid sigma1=-0.5:0.5:21`, several axes make the Cartesian product,
//! the last axis varying fastest). Cases run in contiguous chunks; inside a chunk every
//! equilibrium solve starts from the previous case's equilibrium (continuation, so a
//! sweep follows one branch), the first of a chunk from the model's initial state as a
//! single `compliance` call does; a continuation that fails is retried from the initial
//! state.
//!
//! A sweep streams ([`run_stream`]): a reader thread takes the cases one by one from
//! their [`CaseSource`] (a grid is generated lazily, a file or pipe is read line by line),
//! a dispatcher groups them into chunks, `jobs` workers solve the chunks, and the calling
//! thread hands the answers to a [`SweepSink`] in input order. The reorder window is
//! bounded: a chunk is handed out only while fewer than [`WINDOW_PER_JOB`] × `jobs` chunks
//! are handed out and not yet written, so at most (`WINDOW_PER_JOB` × `jobs` + 2) ×
//! [`MAX_CHUNK`] cases (the window, the chunk being formed and the reader's queue) and
//! their answers are in memory at any time, whatever the number of cases.

use std::collections::BTreeMap;
use std::io::{BufRead, Read as _};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError, TryRecvError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use graspc_runtime::layout::GridNameError;
use graspc_runtime::{Dims, GraspModel, ModelAllocator, Part};
use nalgebra::{DMatrix, DefaultAllocator};
use serde::Deserialize;
use serde_json::Value;

use crate::api::{self, Evaluation, Inputs, Job};
use crate::errors::Error;
use crate::loaded::LoadedModel;
use crate::regulation::{RegulateRequest, TargetSpec, parse_vary};
use crate::schema::EXIT_NUMERICAL;

/// Most cases of one sweep, from a grid or from `--cases` (10 000 000: about 10 GB of
/// JSON lines for rrr2d, hours of work; a larger study is several sweeps).
pub const MAX_CASES: usize = 10_000_000;
/// Longest case line of `--cases`, bytes: one line is one JSON input, under the limit of
/// every JSON input file ([`crate::input::MAX_INPUT_BYTES`], 64 MiB; a case of the
/// largest model, 256 joints, is a few kB).
pub const MAX_LINE_BYTES: u64 = crate::input::MAX_INPUT_BYTES;
/// Threads per core `jobs` may ask for: the solves are CPU-bound, so more threads than
/// cores only add switching; 4 per core leaves room for cores the count does not see
/// (a shared machine's quota) and refuses a typing slip such as `--jobs 10000` before
/// any thread exists.
pub const MAX_JOBS_PER_CORE: usize = 4;
/// Chunks handed out and not yet written, per worker: the reorder window (a slow chunk
/// lets the other workers run this far ahead before they wait for it).
pub const WINDOW_PER_JOB: usize = 4;
/// Most cases of a chunk: long enough for continuation to pay and for the per-chunk
/// hand-over (a few µs) to be small beside its solves (≥ 10 µs each), short enough to
/// balance the workers and keep the window small.
pub const MAX_CHUNK: usize = 64;
/// How often a waiting sweep calls [`SweepSink::between_chunks`] (a Python caller checks
/// for Ctrl-C there; a worker checks for a stop between its cases, so a stop waits at
/// most for the cases being solved).
pub const POLL_INTERVAL: Duration = Duration::from_millis(50);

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

/// One axis of `--grid`: `n` points from `start` to `stop` (included), computed when
/// asked for ([`Axis::value`]), so a 10 000 000-point axis costs nothing to hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// As given: `sigma1`, `kq`, `kq3`, `w2`.
    pub name: String,
    /// The input it varies: [`Part::W`], [`Part::Kq`] or [`Part::Sigma`].
    pub part: Part,
    /// 0-based entry; `None` for every joint (`kq` only).
    pub index: Option<usize>,
    /// The first value.
    pub start: f64,
    /// The last value (the first when `n` is 1).
    pub stop: f64,
    /// The number of points (≥ 1).
    pub n: usize,
}

impl Axis {
    /// The `i`-th point: `start + (stop − start) i / (n − 1)`.
    pub fn value(&self, i: usize) -> f64 {
        if self.n <= 1 {
            self.start
        } else {
            self.start + (self.stop - self.start) * i as f64 / (self.n - 1) as f64
        }
    }
    /// Every point, in order.
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.n).map(|i| self.value(i))
    }
}

/// A usage error of the `sweep` command naming its option.
pub fn usage(option: &str, message: String) -> Error {
    Error::Usage {
        option: option.into(),
        message,
    }
}

/// The number of cores this process may use (the affinity mask and cgroup quota
/// included, as [`std::thread::available_parallelism`] counts them; 1 if unknown).
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The most threads a sweep takes: [`cores`] × [`MAX_JOBS_PER_CORE`].
pub fn max_jobs() -> usize {
    cores().saturating_mul(MAX_JOBS_PER_CORE)
}

/// `jobs` as a thread count: 0 is one per core; more than [`max_jobs`] is a usage error
/// of `--jobs`, given before any thread is created.
pub fn resolve_jobs(jobs: usize) -> Result<usize, Error> {
    if jobs == 0 {
        return Ok(cores());
    }
    let max = max_jobs();
    if jobs > max {
        return Err(usage(
            "jobs",
            format!(
                "{jobs} threads is more than {MAX_JOBS_PER_CORE} per core ({} cores here: at most {max})",
                cores()
            ),
        ));
    }
    Ok(jobs)
}

/// Parse `NAME=START:STOP:N` (N ≥ 1 points, STOP included; N = 1 gives START).
pub fn parse_axis(s: &str) -> Result<Axis, Error> {
    let bad = |m: &str| {
        usage(
            "grid",
            format!("`{s}`: {m} (expected e.g. sigma1=-0.5:0.5:21)"),
        )
    };
    let (name, range) = s.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let name = name.trim();
    let (part, index) = Part::parse_grid(name).map_err(|e| match e {
        GridNameError::UnknownPart => bad("the name must be kq, kqN, sigmaN or wN (N from 1)"),
        GridNameError::BadNumber => bad("bad entry number"),
        GridNameError::FromOne => bad("entries count from 1"),
    })?;
    if index.is_none() && part != Part::Kq {
        return Err(bad("sigma and w need an entry number, e.g. sigma1"));
    }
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
    if n == 0 || n > MAX_CASES {
        return Err(bad("N must be between 1 and 10 000 000"));
    }
    Ok(Axis {
        name: name.to_string(),
        part,
        index,
        start: a,
        stop: if n == 1 { a } else { b },
        n,
    })
}

/// Where a sweep's cases come from, one at a time, on the sweep's reader thread.
pub trait CaseSource: Send + 'static {
    /// The next case (`None` at the end); an error ends the cases (the answers before it
    /// are still delivered, then the sweep fails with it).
    fn next_case(&mut self) -> Option<Result<Case, Error>>;
    /// How many cases there are, when known beforehand (it sets the chunk length).
    fn len_hint(&self) -> Option<usize>;
    /// Whether the cases arrive over time (a pipe, a FIFO, a terminal): then a chunk is
    /// handed out as soon as no further case is waiting, so every answer comes without
    /// waiting for later input. Otherwise chunks are always full (up to the last), and
    /// the answers do not depend on timing.
    fn streams(&self) -> bool {
        false
    }
}

/// The Cartesian product of grid axes (the last varying fastest), generated one case at
/// a time over the model's initial independent variables.
pub struct GridCases {
    axes: Vec<Axis>,
    dims: Dims,
    phi_i0: Vec<f64>,
    next: usize,
    total: usize,
}

impl GridCases {
    /// The grid of `axes` on a model of `dims` whose initial φ_i is `phi_i0`; an axis
    /// entry the model does not have, or more than [`MAX_CASES`] cases, is a usage error.
    pub fn new(axes: &[Axis], dims: &Dims, phi_i0: &[f64]) -> Result<GridCases, Error> {
        for a in axes {
            if let Some(i) = a.index
                && i >= a.part.len(dims)
            {
                return Err(usage(
                    "grid",
                    format!(
                        "`{}`: the model has {} such entries",
                        a.name,
                        a.part.len(dims)
                    ),
                ));
            }
        }
        let total = grid_len(axes)?;
        Ok(GridCases {
            axes: axes.to_vec(),
            dims: *dims,
            phi_i0: phi_i0.to_vec(),
            next: 0,
            total,
        })
    }

    /// The case of index `k` (< the number of cases).
    pub fn case(&self, k: usize) -> Case {
        let d = &self.dims;
        let mut phi = self.phi_i0.clone();
        let coords = grid_coords(&self.axes, k);
        let mut input = serde_json::Map::new();
        for (a, &v) in self.axes.iter().zip(&coords) {
            match a.index {
                Some(i) => phi[a.part.offset(d) + i] = v,
                None => phi[a.part.range(d)].fill(v),
            }
            input.insert(a.name.clone(), Value::from(v));
        }
        Case {
            inputs: Inputs {
                w: Some(phi[Part::W.range(d)].to_vec()),
                kq: Some(phi[Part::Kq.range(d)].to_vec()),
                sigma: Some(phi[Part::Sigma.range(d)].to_vec()),
            },
            regulate: None,
            input: Value::Object(input),
            coords,
        }
    }
}

/// The number of cases of a grid (the product of the axes' lengths); more than
/// [`MAX_CASES`] is a usage error.
pub fn grid_len(axes: &[Axis]) -> Result<usize, Error> {
    let total = axes
        .iter()
        .try_fold(1usize, |t, a| t.checked_mul(a.n))
        .filter(|&t| t <= MAX_CASES);
    total.ok_or_else(|| {
        usage(
            "grid",
            format!(
                "{} cases is too many (at most 10 000 000)",
                axes.iter()
                    .map(|a| a.n.to_string())
                    .collect::<Vec<_>>()
                    .join(" × ")
            ),
        )
    })
}

/// The coordinates of grid case `k` (one per axis, the last axis varying fastest).
pub fn grid_coords(axes: &[Axis], k: usize) -> Vec<f64> {
    let mut rem = k;
    let mut coords = vec![0.0; axes.len()];
    for (ai, a) in axes.iter().enumerate().rev() {
        coords[ai] = a.value(rem % a.n);
        rem /= a.n;
    }
    coords
}

impl CaseSource for GridCases {
    fn next_case(&mut self) -> Option<Result<Case, Error>> {
        if self.next >= self.total {
            return None;
        }
        let c = self.case(self.next);
        self.next += 1;
        Some(Ok(c))
    }
    fn len_hint(&self) -> Option<usize> {
        Some(self.total)
    }
}

/// The whole grid as a list (see [`GridCases`], which generates it one case at a time).
pub fn grid_cases(
    axes: &[Axis],
    dims: &graspc_runtime::Dims,
    phi_i0: &[f64],
) -> Result<Vec<Case>, Error> {
    let g = GridCases::new(axes, dims, phi_i0)?;
    Ok((0..g.total).map(|k| g.case(k)).collect())
}

/// Cases already in memory.
pub struct VecCases(std::vec::IntoIter<Case>);

impl VecCases {
    /// The cases, in order.
    pub fn new(cases: Vec<Case>) -> Self {
        VecCases(cases.into_iter())
    }
}

impl CaseSource for VecCases {
    fn next_case(&mut self) -> Option<Result<Case, Error>> {
        self.0.next().map(Ok)
    }
    fn len_hint(&self) -> Option<usize> {
        Some(self.0.len())
    }
}

/// Case lines given as strings (one JSON object each; blank and `#` lines skipped),
/// parsed one at a time; errors name `label` and the line counted from `first_line`.
pub struct StringCases {
    lines: std::vec::IntoIter<String>,
    label: PathBuf,
    line: usize,
    count: usize,
    done: bool,
}

impl StringCases {
    /// Lines numbered from `first_line` (1 for the first line of a whole input).
    pub fn new(lines: Vec<String>, label: &Path, first_line: usize) -> Self {
        StringCases {
            lines: lines.into_iter(),
            label: label.to_path_buf(),
            line: first_line.saturating_sub(1),
            count: 0,
            done: false,
        }
    }
}

impl CaseSource for StringCases {
    fn next_case(&mut self) -> Option<Result<Case, Error>> {
        while !self.done {
            let l = self.lines.next()?;
            self.line += 1;
            match counted_case(&l, self.line, &self.label, &mut self.count) {
                Ok(None) => continue,
                Ok(Some(c)) => return Some(Ok(c)),
                Err(e) => {
                    self.done = true;
                    return Some(Err(e));
                }
            }
        }
        None
    }
    fn len_hint(&self) -> Option<usize> {
        Some(self.lines.len())
    }
}

/// Cases given as JSON values (a binding's dicts, say), converted one at a time; errors
/// name `label` and the case counted from `first_line` as "line N", like
/// [`StringCases`].
pub struct ValueCases {
    cases: std::vec::IntoIter<Value>,
    label: PathBuf,
    line: usize,
    count: usize,
    done: bool,
}

impl ValueCases {
    /// Cases numbered from `first_line` (1 for the first case of a whole input).
    pub fn new(cases: Vec<Value>, label: &Path, first_line: usize) -> Self {
        ValueCases {
            cases: cases.into_iter(),
            label: label.to_path_buf(),
            line: first_line.saturating_sub(1),
            count: 0,
            done: false,
        }
    }
}

impl CaseSource for ValueCases {
    fn next_case(&mut self) -> Option<Result<Case, Error>> {
        if self.done {
            return None;
        }
        let v = self.cases.next()?;
        self.line += 1;
        self.count += 1;
        let c = if self.count > MAX_CASES {
            Err(too_many_cases(&self.label, self.line))
        } else {
            case_from_value(v, self.line, &self.label)
        };
        self.done = c.is_err();
        Some(c)
    }
    fn len_hint(&self) -> Option<usize> {
        Some(self.cases.len())
    }
}

fn counted_case(
    line: &str,
    ln: usize,
    file: &Path,
    count: &mut usize,
) -> Result<Option<Case>, Error> {
    let c = parse_case_line(line, ln, file)?;
    if c.is_some() {
        *count += 1;
        if *count > MAX_CASES {
            return Err(too_many_cases(file, ln));
        }
    }
    Ok(c)
}

/// The error of the case on line `ln` that is one more than [`MAX_CASES`].
fn too_many_cases(file: &Path, ln: usize) -> Error {
    Error::InputFile {
        file: file.to_path_buf(),
        message: format!("line {ln}: more than 10 000 000 cases (the most a sweep takes)"),
    }
}

/// JSON-lines cases read line by line from a file, a FIFO, a pipe or standard input:
/// nothing is read ahead beyond the sweep's queue, a line is held only while it is
/// parsed, and every line is one JSON input under the limits of any JSON input file
/// (at most [`MAX_LINE_BYTES`], UTF-8, valid JSON, no repeated key); the total is not
/// limited in bytes (it is never held), only in cases ([`MAX_CASES`]).
pub struct FileCases {
    reader: Box<dyn BufRead + Send>,
    label: PathBuf,
    line: usize,
    count: usize,
    buf: Vec<u8>,
    done: bool,
    hint: Option<usize>,
    streams: bool,
}

impl FileCases {
    /// Open `file` (`-`: standard input). A directory, or a path that cannot be opened,
    /// is an input-file error naming it. A regular file is counted first (its lines,
    /// for the chunk length; no line is kept); anything else (a FIFO, a pipe, a
    /// terminal, a device) is read as it comes. Opening a FIFO waits for its writer.
    pub fn open(file: &Path) -> Result<FileCases, Error> {
        let bad = |message: String| Error::InputFile {
            file: file.to_path_buf(),
            message,
        };
        let (f, label) = if file.as_os_str() == "-" {
            let fd = stdin_file().map_err(|e| bad(format!("cannot read standard input: {e}")))?;
            (fd, PathBuf::from("stdin"))
        } else {
            let meta = std::fs::metadata(file).map_err(|e| bad(format!("cannot read: {e}")))?;
            if meta.is_dir() {
                return Err(bad("a directory, not a file of cases".into()));
            }
            let f = std::fs::File::open(file).map_err(|e| bad(format!("cannot read: {e}")))?;
            (f, file.to_path_buf())
        };
        let meta = f.metadata().map_err(|e| bad(format!("cannot read: {e}")))?;
        if meta.is_dir() {
            return Err(bad("a directory, not a file of cases".into()));
        }
        let regular = meta.is_file();
        let hint = if regular {
            Some(count_lines(&f).map_err(|e| bad(format!("cannot read: {e}")))?)
        } else {
            None
        };
        Ok(FileCases {
            reader: Box::new(std::io::BufReader::with_capacity(64 << 10, f)),
            label,
            line: 0,
            count: 0,
            buf: Vec::new(),
            done: false,
            hint,
            streams: !regular,
        })
    }

    /// Cases read from any reader (`streams`: see [`CaseSource::streams`]); errors name
    /// `label`.
    pub fn from_reader(reader: Box<dyn BufRead + Send>, label: &Path, streams: bool) -> Self {
        FileCases {
            reader,
            label: label.to_path_buf(),
            line: 0,
            count: 0,
            buf: Vec::new(),
            done: false,
            hint: None,
            streams,
        }
    }

    fn fail(&mut self, message: String) -> Option<Result<Case, Error>> {
        self.done = true;
        self.buf = Vec::new();
        Some(Err(Error::InputFile {
            file: self.label.clone(),
            message,
        }))
    }
}

/// Standard input as an owned file (a duplicate of its descriptor), so that a reader
/// thread can own it.
#[cfg(unix)]
fn stdin_file() -> std::io::Result<std::fs::File> {
    use std::os::fd::AsFd as _;
    Ok(std::fs::File::from(
        std::io::stdin().as_fd().try_clone_to_owned()?,
    ))
}

#[cfg(not(unix))]
fn stdin_file() -> std::io::Result<std::fs::File> {
    Err(std::io::Error::new(
        std::io::ErrorKind::Unsupported,
        "reading the cases from standard input needs a Unix system",
    ))
}

/// The number of lines of a regular file (a last line without a newline counted), read
/// through a second handle in 64 kB blocks.
fn count_lines(f: &std::fs::File) -> std::io::Result<usize> {
    use std::io::Seek as _;
    // the clone shares the file offset: read from where the reader starts, then rewind
    let mut f = f.try_clone()?;
    let start = f.stream_position()?;
    let (mut n, mut last) = (0usize, b'\n');
    let mut block = vec![0u8; 64 << 10];
    loop {
        let k = match f.read(&mut block) {
            Ok(k) => k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if k == 0 {
            break;
        }
        n += block[..k].iter().filter(|&&b| b == b'\n').count();
        last = block[k - 1];
    }
    f.seek(std::io::SeekFrom::Start(start))?;
    Ok(n + usize::from(last != b'\n'))
}

impl CaseSource for FileCases {
    fn next_case(&mut self) -> Option<Result<Case, Error>> {
        while !self.done {
            self.buf.clear();
            let ln = self.line + 1;
            // one byte more than the limit tells a line at the limit from a longer one
            let read = (&mut self.reader)
                .take(MAX_LINE_BYTES + 1)
                .read_until(b'\n', &mut self.buf);
            match read {
                Err(e) => return self.fail(format!("line {ln}: cannot read: {e}")),
                Ok(0) => {
                    self.done = true;
                    return None;
                }
                Ok(_) => {}
            }
            self.line = ln;
            if self.buf.last() == Some(&b'\n') {
                self.buf.pop();
            } else if self.buf.len() as u64 > MAX_LINE_BYTES {
                return self.fail(format!(
                    "line {ln}: longer than {MAX_LINE_BYTES} bytes, the limit of a JSON input (a case is one line)"
                ));
            }
            let text = match std::str::from_utf8(&self.buf) {
                Ok(t) => t,
                Err(e) => {
                    let at = e.valid_up_to();
                    return self.fail(format!("line {ln}: not UTF-8 text (byte {})", at + 1));
                }
            };
            match counted_case(text, ln, &self.label, &mut self.count) {
                Ok(None) => {}
                Ok(Some(c)) => {
                    if self.buf.capacity() > 1 << 20 {
                        // do not keep a huge line's buffer for the small ones after it
                        self.buf = Vec::new();
                    }
                    return Some(Ok(c));
                }
                Err(e) => {
                    self.done = true;
                    self.buf = Vec::new();
                    return Some(Err(e));
                }
            }
        }
        None
    }
    fn len_hint(&self) -> Option<usize> {
        self.hint
    }
    fn streams(&self) -> bool {
        self.streams
    }
}

/// Parse a JSON-lines case file (blank lines and lines starting with `#` skipped) into a
/// list ([`FileCases`] reads it one case at a time).
pub fn read_cases(file: &Path) -> Result<Vec<Case>, Error> {
    let mut src = FileCases::open(file)?;
    let mut cases = Vec::new();
    while let Some(c) = src.next_case() {
        cases.push(c?);
    }
    Ok(cases)
}

/// Parse cases, one JSON object a line (blank lines and `#` lines skipped); errors name
/// `file` and the line.
pub fn cases_from_lines<'a>(
    lines: impl Iterator<Item = &'a str>,
    file: &Path,
) -> Result<Vec<Case>, Error> {
    let mut cases = Vec::new();
    let mut count = 0;
    for (ln, line) in lines.enumerate() {
        if let Some(c) = counted_case(line, ln + 1, file, &mut count)? {
            cases.push(c);
        }
    }
    Ok(cases)
}

/// A serde_json message without its ` at line L column C` (a case is one line: the
/// caller names the file's line and the column).
fn json_message(e: &serde_json::Error) -> String {
    let m = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    match m.strip_suffix(&suffix) {
        Some(s) => s.to_string(),
        None => m,
    }
}

/// One case line (line number `ln`, counted from 1): `None` for a blank or `#` line.
/// The line is JSON without repeated keys, like every JSON input of graspc.
pub fn parse_case_line(line: &str, ln: usize, file: &Path) -> Result<Option<Case>, Error> {
    let line = line.trim();
    if line.is_empty() || line.starts_with('#') {
        return Ok(None);
    }
    let bad = |m: String| Error::InputFile {
        file: file.to_path_buf(),
        message: format!("line {ln}: {m}"),
    };
    let input: Value = crate::input::parse_json_text(line).map_err(|e| {
        bad(format!(
            "invalid JSON at column {}: {}",
            e.column(),
            json_message(&e)
        ))
    })?;
    case_from_value(input, ln, file).map(Some)
}

/// One case given as a JSON value (case number `ln`, counted from 1; `file` names the
/// input in messages): the fields of a case line ([`parse_case_line`]).
pub fn case_from_value(input: Value, ln: usize, file: &Path) -> Result<Case, Error> {
    let bad = |m: String| Error::InputFile {
        file: file.to_path_buf(),
        message: format!("line {ln}: {m}"),
    };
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
    Ok(Case {
        inputs,
        regulate,
        input,
        coords: Vec::new(),
    })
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
    /// Whether the answer is a valid grasp (`None`: no answer).
    pub valid: Option<bool>,
    /// The exit status this case alone would give (0 for an answer), from the typed
    /// result: 0, 3 for a solve that did not converge or failed numerically, 4 for an
    /// unreached regulation target, 2 for bad input.
    pub exit_code: i32,
}

/// The flattening C11..Cnn, C12.., C23.. of a square matrix.
pub fn flatten(m: &DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut v: Vec<f64> = (0..n).map(|i| m[(i, i)]).collect();
    for i in 0..n {
        v.extend((i + 1..n).map(|j| m[(i, j)]));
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
    stop: &'a AtomicBool,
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

/// A solved case before it becomes a [`CaseResult`]: its JSON, C_g, validity and
/// whether its solve converged.
type Solved = (Value, DMatrix<f64>, bool, bool);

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
            if self.stop.load(Ordering::Relaxed) {
                // the sweep ended (an error or an interrupt): nobody wants the rest
                break;
            }
            let case = self.first + k;
            let json_err = |e: serde_json::Error| usage("json", e.to_string());
            let res: Result<Solved, Error> = match &c.regulate {
                Some(req) => req.run_ref(m, ev).and_then(|o| {
                    let (valid, converged) = (o.physics.valid, o.stop.converged());
                    let rows = o.compliance.clone();
                    Ok((
                        serde_json::to_value(&o).map_err(json_err)?,
                        rows,
                        valid,
                        converged,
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
                            let (valid, converged) = (o.physics.valid, o.stop.converged());
                            let rows = o.compliance.clone();
                            serde_json::to_value(&o)
                                .map(|v| (v, rows, valid, converged))
                                .map_err(json_err)
                        }
                        Err(e) => {
                            prev = None;
                            Err(e)
                        }
                    }
                }
            };
            out.push(match res {
                Ok((v, rows, valid, converged)) => {
                    let exit_code = match converged {
                        true => 0,
                        false if c.regulate.is_some() => crate::schema::EXIT_UNREACHED,
                        false => EXIT_NUMERICAL,
                    };
                    CaseResult {
                        case,
                        json: with_case(v, case, &c.input),
                        flat: Some(flatten(&rows)),
                        valid: Some(valid),
                        exit_code,
                    }
                }
                Err(e) => CaseResult {
                    case,
                    json: with_case(
                        // the error object every JSON failure prints (README: `exit_status`)
                        serde_json::json!({"error": crate::schema::error_object(
                            error_kind(&e),
                            &e.to_string(),
                            crate::schema::exit_status(&e),
                        )}),
                        case,
                        &c.input,
                    ),
                    flat: None,
                    valid: None,
                    exit_code: crate::schema::exit_status(&e),
                },
            });
        }
        out
    }
}

/// Where a sweep's answers go, on the thread that called [`run_stream`].
pub trait SweepSink {
    /// The next answer, in input order. `Break` ends the sweep early without an error
    /// (the reader of the output went away).
    fn case(&mut self, r: CaseResult) -> Result<std::ops::ControlFlow<()>, Error>;
    /// Called after every chunk of answers and at least every [`POLL_INTERVAL`] while
    /// the sweep waits for answers: flush an output, look for an interrupt. `Break` ends
    /// the sweep early without an error.
    fn between_chunks(&mut self) -> Result<std::ops::ControlFlow<()>, Error> {
        Ok(std::ops::ControlFlow::Continue(()))
    }
}

struct FnSink<F>(F);

impl<F: FnMut(CaseResult) -> Result<(), Error>> SweepSink for FnSink<F> {
    fn case(&mut self, r: CaseResult) -> Result<std::ops::ControlFlow<()>, Error> {
        (self.0)(r).map(std::ops::ControlFlow::Continue)
    }
}

/// Run `cases` on `model` with `jobs` threads (0: one per core), calling `sink` with
/// every answer in input order as soon as it and all before it are done (see
/// [`run_stream`]).
pub fn run_cases(
    model: &LoadedModel,
    cases: &[Case],
    jobs: usize,
    continuation: bool,
    sink: impl FnMut(CaseResult) -> Result<(), Error>,
) -> Result<(), Error> {
    let jobs = resolve_jobs(jobs)?;
    run_stream(
        model,
        VecCases::new(cases.to_vec()),
        jobs,
        continuation,
        &mut FnSink(sink),
    )
    .map(|_| ())
}

/// One message to the collector: a chunk's answers, or the error that ends the sweep
/// at that point of the input.
enum Msg {
    Done(Vec<CaseResult>),
    Fail(Error),
}

/// Run the cases of `source` on `model` with `jobs` threads (0: one per core; more than
/// [`max_jobs`] is refused before any thread exists), handing every answer to `sink` in
/// input order as soon as it and all before it are done. Returns the number of answers
/// delivered.
///
/// Memory is bounded independently of the number of cases: at most
/// (`WINDOW_PER_JOB` × `jobs` + 2) chunks of at most `MAX_CHUNK` cases are read and not yet
/// delivered. The chunk length is `len / (8 jobs)` clamped to 1..=`MAX_CHUNK` when the
/// source knows its length (so even a small sweep keeps every thread busy), `MAX_CHUNK`
/// otherwise; a streaming source ([`CaseSource::streams`]) also hands out a shorter chunk
/// when no further case is waiting. An input error ends the sweep after the answers of
/// the cases before it; a failed or `Break`ing sink ends it at once (the workers stop
/// between cases, the reader thread is left to end with its input).
pub fn run_stream(
    model: &LoadedModel,
    source: impl CaseSource,
    jobs: usize,
    continuation: bool,
    sink: &mut dyn SweepSink,
) -> Result<usize, Error> {
    let jobs = resolve_jobs(jobs)?;
    let chunk = source
        .len_hint()
        .map_or(MAX_CHUNK, |n| (n / (8 * jobs)).clamp(1, MAX_CHUNK));
    let streams = source.streams();
    let window = WINDOW_PER_JOB * jobs;
    let stop = Arc::new(AtomicBool::new(false));
    // the reader's queue of single cases
    let (case_tx, case_rx) = mpsc::sync_channel::<Result<Case, Error>>(chunk);
    // one token per chunk that may be handed out: the reorder window
    let (token_tx, token_rx) = mpsc::sync_channel::<()>(window);
    for _ in 0..window {
        token_tx
            .send(())
            .map_err(|_| usage("sweep", "internal: the window queue closed".into()))?;
    }
    let (work_tx, work_rx) = mpsc::channel::<(usize, usize, Vec<Case>)>();
    let (res_tx, res_rx) = mpsc::channel::<(usize, Msg)>();
    let spawn = |name: &str, f: Box<dyn FnOnce() + Send>| {
        std::thread::Builder::new()
            .name(name.into())
            .spawn(f)
            .map(|_| ())
            .map_err(|e| usage("jobs", format!("cannot start a thread: {e}")))
    };
    // the reader and the dispatcher are not joined: a read from a pipe can wait for
    // ever, and the sweep must be able to end (an error, an interrupt) regardless
    spawn(
        "sweep-reader",
        Box::new(move || {
            let mut source = source;
            while let Some(c) = source.next_case() {
                let last = c.is_err();
                if case_tx.send(c).is_err() || last {
                    break;
                }
            }
        }),
    )?;
    {
        let res_tx = res_tx.clone();
        let stop = stop.clone();
        spawn(
            "sweep-dispatch",
            Box::new(move || {
                let (mut index, mut first) = (0usize, 0usize);
                loop {
                    let mut cases = Vec::with_capacity(chunk);
                    let mut fail = None;
                    let mut ended = false;
                    match case_rx.recv() {
                        Ok(Ok(c)) => cases.push(c),
                        Ok(Err(e)) => fail = Some(e),
                        Err(_) => ended = true,
                    }
                    while fail.is_none() && !ended && cases.len() < chunk {
                        let next = if streams {
                            match case_rx.try_recv() {
                                Ok(c) => Some(c),
                                Err(TryRecvError::Empty) => break,
                                Err(TryRecvError::Disconnected) => None,
                            }
                        } else {
                            case_rx.recv().ok()
                        };
                        match next {
                            Some(Ok(c)) => cases.push(c),
                            Some(Err(e)) => fail = Some(e),
                            None => ended = true,
                        }
                    }
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    if !cases.is_empty() {
                        // wait for room in the window (the collector gave up: end)
                        if token_rx.recv().is_err() {
                            return;
                        }
                        let n = cases.len();
                        if work_tx.send((index, first, cases)).is_err() {
                            return;
                        }
                        index += 1;
                        first += n;
                    }
                    if let Some(e) = fail {
                        let _ = res_tx.send((index, Msg::Fail(e)));
                        return;
                    }
                    if ended {
                        return;
                    }
                }
            }),
        )?;
    }
    let work_rx = Mutex::new(work_rx);
    std::thread::scope(|s| {
        for w in 0..jobs {
            let (work_rx, res_tx, stop) = (&work_rx, res_tx.clone(), &*stop);
            let started = std::thread::Builder::new()
                .name(format!("sweep-{w}"))
                .spawn_scoped(s, move || {
                    loop {
                        if stop.load(Ordering::Relaxed) {
                            return;
                        }
                        // a short wait, so that a stop is seen even while the
                        // dispatcher waits for input
                        let got = match work_rx.lock() {
                            Ok(rx) => rx.recv_timeout(POLL_INTERVAL),
                            Err(_) => return,
                        };
                        let (i, first, cases) = match got {
                            Ok(x) => x,
                            Err(RecvTimeoutError::Timeout) => continue,
                            Err(RecvTimeoutError::Disconnected) => return,
                        };
                        let job = ChunkJob {
                            cases: &cases,
                            first,
                            continuation,
                            stop,
                        };
                        let msg = match model.run(job) {
                            Ok(v) => Msg::Done(v),
                            Err(e) => Msg::Fail(e),
                        };
                        if res_tx.send((i, msg)).is_err() {
                            return;
                        }
                    }
                });
            if let Err(e) = started {
                stop.store(true, Ordering::Relaxed);
                return Err(usage("jobs", format!("cannot start a thread: {e}")));
            }
        }
        drop(res_tx);
        let result = collect(&res_rx, &token_tx, sink);
        // end the workers (between cases), the dispatcher (no more tokens) and, once its
        // input allows, the reader
        stop.store(true, Ordering::Relaxed);
        drop(token_tx);
        drop(res_rx);
        result
    })
}

/// The collector: answers in input order to `sink`, one window token back per chunk.
fn collect(
    res_rx: &mpsc::Receiver<(usize, Msg)>,
    token_tx: &mpsc::SyncSender<()>,
    sink: &mut dyn SweepSink,
) -> Result<usize, Error> {
    use std::ops::ControlFlow::Break;
    let mut pending: BTreeMap<usize, Msg> = BTreeMap::new();
    let (mut want, mut written) = (0usize, 0usize);
    loop {
        match res_rx.recv_timeout(POLL_INTERVAL) {
            Ok((i, m)) => {
                pending.insert(i, m);
            }
            Err(RecvTimeoutError::Timeout) => {
                if let Break(()) = sink.between_chunks()? {
                    return Ok(written);
                }
                continue;
            }
            Err(RecvTimeoutError::Disconnected) => break,
        }
        while let Some(m) = pending.remove(&want) {
            match m {
                Msg::Done(v) => {
                    for r in v {
                        written += 1;
                        if let Break(()) = sink.case(r)? {
                            return Ok(written);
                        }
                    }
                    want += 1;
                    // never blocks: at most `window` tokens are out
                    let _ = token_tx.try_send(());
                    if let Break(()) = sink.between_chunks()? {
                        return Ok(written);
                    }
                }
                Msg::Fail(e) => return Err(e),
            }
        }
    }
    if pending.is_empty() {
        Ok(written)
    } else {
        // every sender is gone with answers still missing: a worker ended abnormally
        Err(usage(
            "sweep",
            "internal: a worker ended before its answers were delivered".into(),
        ))
    }
}
