//! Hostile inputs of `graspc sweep`: memory bounded whatever the number of cases, cases
//! streamed from FIFOs and pipes, `--cases` under the limits of every JSON input, and
//! `--jobs` refused before any thread exists.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use common::limits::{current_rss, run_measured};

const MB: u64 = 1 << 20;

fn graspc() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_graspc"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// The number of lines of a file, read in blocks (the outputs here are hundreds of MB:
/// never held whole).
fn count_lines(p: &Path) -> u64 {
    let mut f = std::fs::File::open(p).expect("open the output");
    let mut block = vec![0u8; 1 << 16];
    let mut n = 0;
    loop {
        let k = f.read(&mut block).expect("read the output");
        if k == 0 {
            return n;
        }
        n += block[..k].iter().filter(|&&b| b == b'\n').count() as u64;
    }
}

/// The last line of a file, read from its end.
fn last_line(p: &Path) -> serde_json::Value {
    use std::io::{Seek, SeekFrom};
    let mut f = std::fs::File::open(p).expect("open the output");
    let len = f.metadata().expect("size").len();
    f.seek(SeekFrom::Start(len.saturating_sub(16 << 10)))
        .expect("seek");
    let mut tail = String::new();
    f.read_to_string(&mut tail).expect("read the tail");
    serde_json::from_str(tail.lines().last().expect("a line")).expect("JSON")
}

#[test]
fn a_200k_case_grid_into_a_file_peaks_below_64_mb() {
    let d = tempfile::tempdir().expect("tmp dir");
    let out = d.path().join("grid.jsonl");
    let m = run_measured(
        graspc().args([
            "sweep",
            "rrr2d",
            "--grid",
            "sigma1=0:0.6:200000",
            "--jobs",
            "1",
            "-o",
            out.to_str().expect("path"),
        ]),
        // about 10 s on a 2-core machine shared with other builds; 120 s is a hang
        Duration::from_secs(120),
    );
    assert_eq!(m.code, Some(0), "{}", m.stderr_text());
    // the limit: before streaming, 200 000 cases held ≈ 230 MB (1.1 kB each)
    assert!(m.peak_rss < 64 * MB, "peak resident {} MB", m.peak_rss / MB);
    eprintln!(
        "200 000 cases, --jobs 1, -o: peak {:.1} MB in {:.1} s",
        m.peak_rss as f64 / MB as f64,
        m.elapsed.as_secs_f64()
    );
    assert_eq!(count_lines(&out), 200_000);
    // the last line is the last case, its input the grid's end
    let last = last_line(&out);
    assert_eq!(last["case"], 199_999);
    assert_eq!(last["input"]["sigma1"].as_f64(), Some(0.6));
    // no temporary file left beside the output
    let names: Vec<_> = std::fs::read_dir(d.path())
        .expect("list")
        .map(|e| e.expect("entry").file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

/// Run `cmd` with its standard output counted (lines), not kept; `probe(lines, rss)`
/// is called about every 20 ms and returns `true` to stop the run (the child is then
/// killed). Returns the lines counted.
fn run_counting(
    cmd: &mut Command,
    timeout: Duration,
    mut probe: impl FnMut(u64, u64) -> bool,
) -> u64 {
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn graspc");
    let mut out = child.stdout.take().expect("stdout");
    let lines = Arc::new(AtomicU64::new(0));
    let counter = {
        let lines = lines.clone();
        std::thread::spawn(move || {
            let mut block = vec![0u8; 1 << 16];
            while let Ok(k) = out.read(&mut block) {
                if k == 0 {
                    break;
                }
                let n = block[..k].iter().filter(|&&b| b == b'\n').count() as u64;
                lines.fetch_add(n, Ordering::Relaxed);
            }
        })
    };
    let start = Instant::now();
    loop {
        if let Ok(Some(_)) = child.try_wait() {
            break;
        }
        let n = lines.load(Ordering::Relaxed);
        let rss = current_rss(child.id()).unwrap_or(0);
        if probe(n, rss) || start.elapsed() > timeout {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.wait();
    let _ = counter.join();
    lines.load(Ordering::Relaxed)
}

#[test]
fn the_10m_case_grid_to_stdout_stays_flat() {
    // "flat": every resident-memory sample from the 10 000th answer on is within 16 MB
    // of the one at the 10 000th (before streaming every case cost 1.1 kB: 100 MB more
    // at 100 000, 1.1 GB at 1 000 000; measured here: +4 MB at most, allocator arenas
    // settling). The run goes to 1 000 000 answers or 60 s, whichever comes first: rrr2d
    // gave ≈ 5 000 answers/s on this 2-core machine while other builds ran, so the 60 s
    // usually end it; it must get past 100 000 answers, ten times the first point, for
    // the comparison to mean something.
    const EARLY: u64 = 10_000;
    const LATE: u64 = 1_000_000;
    const ENOUGH: u64 = 100_000;
    let (mut at_early, mut last, mut peak) = (None, (0u64, 0u64), 0u64);
    let t0 = Instant::now();
    run_counting(
        graspc().args(["sweep", "rrr2d", "--grid", "sigma1=0:0.6:10000000"]),
        Duration::from_secs(60),
        |lines, rss| {
            if lines >= EARLY && at_early.is_none() {
                at_early = Some(rss);
            }
            if at_early.is_some() && rss > 0 {
                peak = peak.max(rss);
                last = (lines, rss);
            }
            lines >= LATE
        },
    );
    let early = at_early.expect("10 000 answers within 60 s");
    let (n, late) = last;
    eprintln!(
        "10M grid to stdout: {n} answers in {:.1} s; resident {:.1} MB at 10 000, {:.1} MB at {n}, peak {:.1} MB between",
        t0.elapsed().as_secs_f64(),
        early as f64 / MB as f64,
        late as f64 / MB as f64,
        peak as f64 / MB as f64
    );
    assert!(n >= ENOUGH, "only {n} answers within 60 s");
    assert!(
        peak <= early + 16 * MB,
        "resident {early} B at 10 000 answers, {late} B at {n}, peak {peak} B"
    );
}

#[test]
fn a_closed_stdout_pipe_ends_the_sweep() {
    // `graspc sweep … | head`: the sweep stops when its reader goes away, instead of
    // solving the remaining ten million cases
    let mut child = graspc()
        .args(["sweep", "rrr2d", "--grid", "sigma1=0:0.6:10000000"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut r = BufReader::new(child.stdout.take().expect("stdout"));
    let mut line = String::new();
    for _ in 0..10 {
        line.clear();
        r.read_line(&mut line).expect("a line");
    }
    drop(r);
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "still running 20 s after its reader left"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.code(), Some(0));
}

/// Lines of `r` sent to a channel as they arrive.
fn line_channel(r: impl Read + Send + 'static) -> mpsc::Receiver<String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for l in BufReader::new(r).lines() {
            let Ok(l) = l else { break };
            if tx.send(l).is_err() {
                break;
            }
        }
    });
    rx
}

/// `n` answers from `rx` within `t`, each a JSON object with its case number.
fn answers(rx: &mpsc::Receiver<String>, n: usize, t: Duration) -> Vec<serde_json::Value> {
    let end = Instant::now() + t;
    let mut v = Vec::new();
    while v.len() < n {
        let left = end.saturating_duration_since(Instant::now());
        match rx.recv_timeout(left) {
            Ok(l) => v.push(serde_json::from_str(&l).expect("a JSON line")),
            Err(_) => panic!("{} of {n} answers after {t:?}", v.len()),
        }
    }
    v
}

const CASE_LINES: [&str; 3] = [
    "{\"kq\": 300}\n",
    "# a comment\n{\"kq\": 320, \"sigma\": [0.05, 0, 0]}\n",
    "{\"kq\": 340}\n",
];

#[cfg(unix)]
#[test]
fn cases_from_a_fifo_are_answered_before_the_writer_closes() {
    use std::os::unix::fs::OpenOptionsExt as _;
    let d = tempfile::tempdir().expect("tmp dir");
    let fifo = d.path().join("cases.fifo");
    let c = std::ffi::CString::new(fifo.to_str().expect("path")).expect("c path");
    // SAFETY: a valid NUL-terminated path
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "mkfifo");
    let mut child = graspc()
        .args(["sweep", "rrr2d", "--cases", fifo.to_str().expect("path")])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let rx = line_channel(child.stdout.take().expect("stdout"));
    // open the writing end once graspc has opened the reading end (non-blocking: no
    // reader yet is ENXIO, retried)
    let t = Instant::now();
    let mut w = loop {
        match std::fs::OpenOptions::new()
            .write(true)
            .custom_flags(libc::O_NONBLOCK)
            .open(&fifo)
        {
            Ok(f) => break f,
            Err(e) if e.raw_os_error() == Some(libc::ENXIO) => {
                assert!(
                    t.elapsed() < Duration::from_secs(20),
                    "graspc never opened the FIFO"
                );
                assert!(child.try_wait().expect("wait").is_none(), "graspc ended");
                std::thread::sleep(Duration::from_millis(10));
            }
            Err(e) => panic!("open the FIFO: {e}"),
        }
    };
    for l in CASE_LINES {
        w.write_all(l.as_bytes()).expect("write a case");
    }
    // the writer is still open: the three answers must come anyway
    let v = answers(&rx, 3, Duration::from_secs(20));
    for (k, a) in v.iter().enumerate() {
        assert_eq!(a["case"], k);
        assert!(a["error"].is_null(), "{a}");
    }
    assert_eq!(v[1]["state"]["kq"][0].as_f64(), Some(320.0));
    assert!(
        child.try_wait().expect("wait").is_none(),
        "graspc ended early"
    );
    w.write_all(b"{\"kq\": 360}\n").expect("write");
    drop(w);
    let v = answers(&rx, 1, Duration::from_secs(20));
    assert_eq!(v[0]["case"], 3);
    let status = child.wait().expect("wait");
    assert_eq!(status.code(), Some(0));
}

#[test]
fn cases_from_an_open_stdin_pipe_stream_and_equal_a_file() {
    let mut child = graspc()
        .args(["sweep", "rrr2d", "--cases", "-", "--no-continuation"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let rx = line_channel(child.stdout.take().expect("stdout"));
    let mut w = child.stdin.take().expect("stdin");
    for l in CASE_LINES {
        w.write_all(l.as_bytes()).expect("write a case");
    }
    w.flush().expect("flush");
    let streamed = answers(&rx, 3, Duration::from_secs(20));
    drop(w);
    assert_eq!(child.wait().expect("wait").code(), Some(0));
    // the same cases from a regular file: the same answers (no continuation: every
    // case from the initial state, whatever the chunks)
    let d = tempfile::tempdir().expect("tmp dir");
    let f = d.path().join("cases.jsonl");
    std::fs::write(&f, CASE_LINES.concat()).expect("write");
    let o = graspc()
        .args([
            "sweep",
            "rrr2d",
            "--cases",
            f.to_str().expect("path"),
            "--no-continuation",
        ])
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(0));
    let from_file: Vec<serde_json::Value> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON"))
        .collect();
    assert_eq!(streamed, from_file);
}

#[test]
fn dev_zero_as_cases_is_a_named_line_error_within_a_bound() {
    let m = run_measured(
        graspc().args(["sweep", "rrr2d", "--cases", "/dev/zero"]),
        Duration::from_secs(30),
    );
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let err = m.stderr_text();
    assert!(
        err.contains("/dev/zero")
            && err.contains("line 1")
            && err.contains("longer than 67108864 bytes"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    // the line is held up to the 64 MiB limit (plus one byte), then refused: before,
    // the read went on to 4.2 GB
    assert!(
        m.peak_rss < 64 * MB + 48 * MB,
        "peak resident {} MB",
        m.peak_rss / MB
    );
    eprintln!("/dev/zero: peak {:.1} MB", m.peak_rss as f64 / MB as f64);
    assert!(m.stdout.is_empty());
}

#[test]
fn a_case_line_with_a_repeated_key_is_refused() {
    let d = tempfile::tempdir().expect("tmp dir");
    let f = d.path().join("dup.jsonl");
    std::fs::write(
        &f,
        "{\"kq\": 300}\n{\"kq\": 300, \"sigma\": [0, 0, 0], \"kq\": 350}\n",
    )
    .expect("write");
    let out = d.path().join("out.jsonl");
    let m = run_measured(
        graspc().args([
            "sweep",
            "rrr2d",
            "--cases",
            f.to_str().expect("path"),
            "-o",
            out.to_str().expect("path"),
        ]),
        Duration::from_secs(30),
    );
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    let err = m.stderr_text();
    assert!(
        err.contains("dup.jsonl") && err.contains("line 2") && err.contains("duplicate key `kq`"),
        "{err}"
    );
    // a failed sweep leaves no output file and no temporary one
    assert_eq!(std::fs::read_dir(d.path()).expect("list").count(), 1);
    // to stdout, the answers before the bad line are out, then the error
    let o = graspc()
        .args(["sweep", "rrr2d", "--cases", f.to_str().expect("path")])
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(2));
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON"))
        .collect();
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0]["case"], 0);
    // the library refuses it the same way
    let e =
        graspc::sweep::parse_case_line("{\"w\": [0, 0, 0], \"w\": [1, 0, 0]}", 7, Path::new("c"))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
    assert!(
        e.contains("line 7") && e.contains("duplicate key `w`"),
        "{e}"
    );
}

#[test]
fn too_many_jobs_are_refused_at_once() {
    for jobs in ["10000", "1000000"] {
        let m = run_measured(
            graspc().args([
                "sweep",
                "rrr2d",
                "--grid",
                "sigma1=0:0.6:1000",
                "--jobs",
                jobs,
            ]),
            Duration::from_secs(10),
        );
        assert_eq!(m.code, Some(2), "{}", m.stderr_text());
        let err = m.stderr_text();
        assert!(err.contains("--jobs") && err.contains("per core"), "{err}");
        // before, 10 000 threads took 15 s to create; refused before any, a process
        // start (≈ 10 ms) is all: 1 s leaves room for a busy machine
        assert!(m.elapsed < Duration::from_secs(1), "{:?}", m.elapsed);
        eprintln!("--jobs {jobs}: refused in {:.3} s", m.elapsed.as_secs_f64());
    }
    let max = graspc::sweep::max_jobs();
    assert_eq!(
        max,
        graspc::sweep::cores() * graspc::sweep::MAX_JOBS_PER_CORE
    );
    assert_eq!(graspc::sweep::resolve_jobs(max).ok(), Some(max));
    assert!(graspc::sweep::resolve_jobs(max + 1).is_err());
    assert_eq!(
        graspc::sweep::resolve_jobs(0).ok(),
        Some(graspc::sweep::cores())
    );
}

#[test]
fn a_plot_beyond_its_cap_is_refused_before_solving() {
    let d = tempfile::tempdir().expect("tmp dir");
    let svg = d.path().join("p.svg");
    let m = run_measured(
        graspc().args([
            "sweep",
            "rrr2d",
            "--grid",
            "sigma1=0:0.6:1000001",
            "--plot",
            svg.to_str().expect("path"),
        ]),
        Duration::from_secs(10),
    );
    assert_eq!(m.code, Some(2), "{}", m.stderr_text());
    assert!(m.stderr_text().contains("at most 1000000 cases"));
    assert!(m.stdout.is_empty(), "no case was solved");
    assert!(!svg.exists());
}

#[test]
fn a_directory_as_cases_is_named() {
    let d = tempfile::tempdir().expect("tmp dir");
    let m = run_measured(
        graspc().args([
            "sweep",
            "rrr2d",
            "--cases",
            d.path().to_str().expect("path"),
        ]),
        Duration::from_secs(10),
    );
    assert_eq!(m.code, Some(2));
    assert!(
        m.stderr_text().contains("a directory"),
        "{}",
        m.stderr_text()
    );
}
