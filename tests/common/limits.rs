//! Running a command under a time limit while measuring its memory: the hostile-input
//! tests use these to show that an input cannot make graspc run or grow without bound.

use std::io::Read;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// What a measured run of a command did.
#[derive(Debug)]
pub struct Measured {
    /// The exit code (`None` when a signal ended it, the timeout's included).
    pub code: Option<i32>,
    /// Whether the timeout ended the run.
    pub timed_out: bool,
    /// The peak resident set size of the process, in bytes (the kernel's `ru_maxrss`).
    pub peak_rss: u64,
    /// Standard output (empty when it was not captured).
    pub stdout: Vec<u8>,
    /// Standard error (empty when it was not captured).
    pub stderr: Vec<u8>,
    /// The wall-clock time of the run.
    pub elapsed: Duration,
}

impl Measured {
    /// Standard error as text.
    pub fn stderr_text(&self) -> String {
        String::from_utf8_lossy(&self.stderr).into_owned()
    }
    /// Standard output as text.
    pub fn stdout_text(&self) -> String {
        String::from_utf8_lossy(&self.stdout).into_owned()
    }
}

/// Run `cmd` (its stdout and stderr captured unless set already), killing it after
/// `timeout`; the peak resident memory is read from `wait4`'s resource usage, exact for
/// the process whatever its lifetime. `sample` is called about every 20 ms with the
/// process's current resident set size in bytes (from `/proc/PID/status`), for tests of
/// memory that must stay flat while a run goes on.
pub fn run_measured_sampling(
    cmd: &mut Command,
    timeout: Duration,
    mut sample: impl FnMut(Duration, u64),
) -> Measured {
    let start = Instant::now();
    let mut child: Child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the command under test");
    let pid = child.id() as libc::pid_t;
    // drain the pipes on threads so that a chatty child cannot block on a full pipe
    let mut out = child.stdout.take().expect("piped stdout");
    let mut err = child.stderr.take().expect("piped stderr");
    let t_out = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let mut timed_out = false;
    let (status, usage) = loop {
        let mut status: libc::c_int = 0;
        // SAFETY: an all-zero rusage is a valid value of this plain C struct
        let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
        // SAFETY: pid is our own child; status and usage point to live locals
        let r = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut usage) };
        if r == pid {
            break (status, usage);
        }
        assert!(r == 0, "wait4 failed: {}", std::io::Error::last_os_error());
        if let Some(rss) = current_rss(pid as u32) {
            sample(start.elapsed(), rss);
        }
        if !timed_out && start.elapsed() > timeout {
            timed_out = true;
            // SAFETY: sending a signal to our own child
            unsafe { libc::kill(pid, libc::SIGKILL) };
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    // the child was reaped by wait4: std's handle must not wait for it again
    std::mem::forget(child);
    let code = if libc::WIFEXITED(status) {
        Some(libc::WEXITSTATUS(status))
    } else {
        None
    };
    Measured {
        code,
        timed_out,
        peak_rss: usage.ru_maxrss as u64 * 1024,
        stdout: t_out.join().unwrap_or_default(),
        stderr: t_err.join().unwrap_or_default(),
        elapsed: start.elapsed(),
    }
}

/// [`run_measured_sampling`] without samples.
pub fn run_measured(cmd: &mut Command, timeout: Duration) -> Measured {
    run_measured_sampling(cmd, timeout, |_, _| {})
}

/// The resident set size of a running process in bytes (`VmRSS`), if it can be read.
pub fn current_rss(pid: u32) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = s.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}
