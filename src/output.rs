//! Every file graspc writes goes through this module, by one rule of what an output path
//! may be (README, CLI reference, "Output files"):
//!
//! - `-` is standard output (for file outputs; a directory output refuses it);
//! - a regular file, or a path where nothing is yet, is written atomically: the bytes go
//!   to a temporary file in the target's directory — an unnamed one (Linux `O_TMPFILE`)
//!   where the file system allows, linked in at the end, else a hidden named one — which
//!   is flushed, synced and renamed over the target, keeping the target's permissions
//!   (0644 for a new file). A file with other hard links is replaced under the given name
//!   only; its other names keep the previous contents, as `mv` does;
//! - a symbolic link is followed to the end of its chain (a dangling link's target path
//!   is created) and that target is written atomically beside it; the link stays a link;
//! - a character device or a FIFO is written through, as shell redirection does (opened
//!   for writing, no temporary file, no rename): `-o /dev/null` discards, `/dev/full`
//!   fails with an `output` error;
//! - a block device, a socket or a directory where a file is expected is a named error
//!   and is never replaced.
//!
//! A temporary file or directory is removed when the process receives SIGINT, SIGTERM
//! or SIGHUP (one not ignored at the start, as under `nohup`), which then ends it with
//! status 128 + the signal's number ([`remove_temporaries_on_signals`]); an unnamed temporary file vanishes even on
//! SIGKILL. A failed write to standard output is remembered so that the command fails
//! (exit 2) instead of reporting success with a truncated result, and so is a result
//! printed to a standard output that was closed when the process started
//! ([`stdout_closed_at_start`]). A closed pipe (`graspc ... | head`) is not an error: the
//! reader wanted no more.

use std::fs::File;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The first failed write to standard output (a closed pipe excluded): its kind and,
/// when the operating system gave one, its error number.
static STDOUT_ERROR: Mutex<Option<(io::ErrorKind, Option<i32>)>> = Mutex::new(None);
/// Standard output was closed (EBADF) when the process started.
static STDOUT_CLOSED: AtomicBool = AtomicBool::new(false);
/// Something was printed to standard output.
static STDOUT_USED: AtomicBool = AtomicBool::new(false);

fn record(e: &io::Error) {
    if e.kind() == io::ErrorKind::BrokenPipe {
        return;
    }
    if let Ok(mut g) = STDOUT_ERROR.lock()
        && g.is_none()
    {
        *g = Some((e.kind(), e.raw_os_error()));
    }
}

/// Tell the module that standard output was closed when the process started. The Rust
/// runtime reopens a closed descriptor 1 on `/dev/null` before `main`, so what is
/// printed would vanish with a success status; the `graspc` binary checks descriptor 1
/// before the runtime does and reports it here, and every later use of standard output
/// fails with EBADF.
pub fn stdout_closed_at_start(closed: bool) {
    STDOUT_CLOSED.store(closed, Ordering::Relaxed);
}

/// `Ok` when standard output can take a result: `Err` (EBADF) when it was closed when
/// the process started ([`stdout_closed_at_start`]).
pub fn check_stdout() -> io::Result<()> {
    STDOUT_USED.store(true, Ordering::Relaxed);
    if STDOUT_CLOSED.load(Ordering::Relaxed) {
        Err(ebadf())
    } else {
        Ok(())
    }
}

fn ebadf() -> io::Error {
    #[cfg(unix)]
    {
        io::Error::from_raw_os_error(libc::EBADF)
    }
    #[cfg(not(unix))]
    {
        io::Error::other("standard output is closed")
    }
}

/// Write formatted text to standard output, remembering a failure (see [`finish_stdout`]).
pub fn stdout_fmt(args: std::fmt::Arguments<'_>) {
    STDOUT_USED.store(true, Ordering::Relaxed);
    let mut out = io::stdout().lock();
    if let Err(e) = out.write_fmt(args) {
        record(&e);
    }
}

/// Flush standard output and report whether everything written to it arrived: `Err`
/// with the operating system's reason when a write or the flush failed, or when a
/// result was printed to a standard output closed at the start (a closed pipe counts as
/// success).
pub fn finish_stdout() -> Result<(), io::Error> {
    if let Err(e) = io::stdout().lock().flush() {
        record(&e);
    }
    if STDOUT_USED.load(Ordering::Relaxed) && STDOUT_CLOSED.load(Ordering::Relaxed) {
        return Err(ebadf());
    }
    match STDOUT_ERROR.lock() {
        Ok(g) => g.map_or(Ok(()), |(kind, raw)| {
            Err(raw.map_or_else(|| io::Error::from(kind), io::Error::from_raw_os_error))
        }),
        Err(_) => Ok(()),
    }
}

/// Whether `path` is `-`, standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// The name of an output for messages ("wrote ..."): the path, or `standard output`
/// for `-`.
pub fn shown(path: &Path) -> String {
    if is_stdout(path) {
        "standard output".into()
    } else {
        path.display().to_string()
    }
}

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", file.display())]
pub struct WriteError {
    /// The output path as given (`standard output` for `-`).
    pub file: PathBuf,
    /// The operating-system error, or what is wrong with the path.
    pub source: io::Error,
}

/// The error a failed write of an output is reported as: kind `output`, exit status 2,
/// naming the file and the operating system's reason.
pub fn write_error(e: WriteError) -> graspc::errors::Error {
    graspc::errors::Error::from(graspc_codegen::CodegenError::Write {
        file: e.file,
        source: e.source,
    })
}

/// An `output` error (exit status 2) for `file` with a reason that is not an
/// operating-system error (a CSV writer's, a serializer's).
pub fn output_error(file: &Path, reason: impl std::fmt::Display) -> graspc::errors::Error {
    write_error(f_err(file, io::Error::other(reason.to_string())))
}

fn f_err(file: &Path, source: io::Error) -> WriteError {
    WriteError {
        file: if is_stdout(file) {
            PathBuf::from("standard output")
        } else {
            file.to_path_buf()
        },
        source,
    }
}

fn refused(what: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, what)
}

/// Write `contents` to `file` by the module's rule; see [`write_atomic_with`].
pub fn write_atomic(file: &Path, contents: &[u8]) -> Result<(), WriteError> {
    write_atomic_with(file, |w| w.write_all(contents))
}

/// Write `file` by the module's rule ([`AtomicFile`]): `fill` writes the contents,
/// which reach a regular file only whole, by a rename at the end.
pub fn write_atomic_with(
    file: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    let mut f = AtomicFile::create(file)?;
    {
        let mut w = io::BufWriter::new(&mut f);
        fill(&mut w).map_err(|e| f_err(file, e))?;
        w.flush().map_err(|e| f_err(file, e))?;
    }
    f.commit()
}

/// The most symbolic links followed from an output path: Linux's own limit
/// (`MAXSYMLINKS`, 40), past which the kernel fails a path with ELOOP as well.
const MAX_SYMLINKS: usize = 40;

/// Follow `path` while it is a symbolic link: the path of the chain's end (which may
/// not exist yet: a dangling link's target is created).
fn resolve(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..=MAX_SYMLINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let t = std::fs::read_link(&p)?;
                p = if t.is_absolute() {
                    t
                } else {
                    p.parent().unwrap_or(Path::new("")).join(t)
                };
            }
            _ => return Ok(p),
        }
    }
    Err(refused(format!(
        "more than {MAX_SYMLINKS} symbolic links in a chain (a loop?)"
    )))
}

/// What an existing path is, for the refusals.
fn file_type_name(ft: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_fifo() {
            return "a FIFO";
        }
    }
    if ft.is_dir() {
        "a directory"
    } else if ft.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}

#[cfg(unix)]
fn is_write_through(ft: &std::fs::FileType) -> bool {
    use std::os::unix::fs::FileTypeExt as _;
    ft.is_char_device() || ft.is_fifo()
}

#[cfg(not(unix))]
fn is_write_through(_: &std::fs::FileType) -> bool {
    false
}

/// The sentence for a path whose type is refused: names the type and the link it was
/// reached through.
fn type_refusal(given: &Path, target: &Path, ft: &std::fs::FileType) -> io::Error {
    let via = if given == target {
        String::new()
    } else {
        format!(" (the symbolic link's target {})", target.display())
    };
    refused(format!(
        "it is {}{via}; an output file must be a regular file, a new path, a character device, a FIFO or `-` (standard output), and graspc never replaces anything else",
        file_type_name(ft)
    ))
}

/// Set (to anything), this environment variable makes output files use the named
/// temporary file where they would use an unnamed one: the path a file system without
/// `O_TMPFILE` takes, for the tests of its signal cleanup.
pub const NAMED_TEMPORARY_VAR: &str = "GRASPC_OUTPUT_NAMED_TEMP";

/// An output file ([`AtomicFile::create`]); see the module's rule.
pub struct AtomicFile {
    target: PathBuf,
    sink: Sink,
}

enum Sink {
    /// `-`; `closed` once the reader closed the pipe (the rest is discarded).
    Stdout { closed: bool },
    /// A character device or FIFO, written as it is; `closed` as for standard output.
    Through { file: File, closed: bool },
    /// An unnamed temporary file in `dir`, linked in as `final_path` at the commit.
    #[cfg(target_os = "linux")]
    Unnamed {
        file: File,
        dir: PathBuf,
        final_path: PathBuf,
    },
    /// A hidden named temporary file in `dir`, registered for the signal cleanup.
    Named {
        tmp: tempfile::NamedTempFile,
        dir: PathBuf,
        final_path: PathBuf,
        reg: u64,
    },
}

impl AtomicFile {
    /// Start writing `file` by the module's rule. The path is checked and a temporary
    /// file is created now, so an output that cannot be written fails here, before any
    /// work. A FIFO is opened now, which waits for its reader, as a shell's `>` does.
    pub fn create(file: &Path) -> Result<Self, WriteError> {
        let fail = |source: io::Error| f_err(file, source);
        if is_stdout(file) {
            check_stdout().map_err(fail)?;
            return Ok(AtomicFile {
                target: file.to_path_buf(),
                sink: Sink::Stdout { closed: false },
            });
        }
        let final_path = resolve(file).map_err(fail)?;
        match std::fs::symlink_metadata(&final_path) {
            Ok(m) if m.file_type().is_file() => {}
            Ok(m) if is_write_through(&m.file_type()) => {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(&final_path)
                    .map_err(fail)?;
                // the path may have changed between the look and the open
                let ft = f.metadata().map_err(fail)?.file_type();
                if !is_write_through(&ft) {
                    return Err(fail(refused(format!(
                        "it changed to {} while being opened",
                        file_type_name(&ft)
                    ))));
                }
                return Ok(AtomicFile {
                    target: file.to_path_buf(),
                    sink: Sink::Through {
                        file: f,
                        closed: false,
                    },
                });
            }
            Ok(m) => return Err(fail(type_refusal(file, &final_path, &m.file_type()))),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(fail(e)),
        }
        let dir = match final_path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if final_path.file_name().is_none() {
            return Err(fail(refused("the path names no file".into())));
        }
        install_signal_cleanup();
        #[cfg(target_os = "linux")]
        if std::env::var_os(NAMED_TEMPORARY_VAR).is_none()
            && let Ok(f) = open_unnamed(&dir)
        {
            return Ok(AtomicFile {
                target: file.to_path_buf(),
                sink: Sink::Unnamed {
                    file: f,
                    dir,
                    final_path,
                },
            });
        }
        let (tmp, reg) = named_temp(&dir, &final_path).map_err(fail)?;
        Ok(AtomicFile {
            target: file.to_path_buf(),
            sink: Sink::Named {
                tmp,
                dir,
                final_path,
                reg,
            },
        })
    }

    /// Finish the output: a temporary file is flushed, given the target's permissions,
    /// synced and renamed over the target (the end of a symbolic link's chain); standard
    /// output, a device or a FIFO is flushed.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let file = self.target.clone();
        let fail = |source: io::Error| f_err(&file, source);
        let sink = std::mem::replace(&mut self.sink, Sink::Stdout { closed: true });
        match sink {
            Sink::Stdout { closed } => {
                if !closed {
                    match io::stdout().lock().flush() {
                        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => return Err(fail(e)),
                        _ => {}
                    }
                }
                Ok(())
            }
            Sink::Through { mut file, closed } => {
                if !closed {
                    file.flush().map_err(fail)?;
                }
                Ok(())
            }
            #[cfg(target_os = "linux")]
            Sink::Unnamed {
                mut file,
                dir,
                final_path,
            } => {
                file.flush().map_err(fail)?;
                prepare(&file, &final_path).map_err(fail)?;
                link_unnamed(file, &dir, &final_path).map_err(fail)?;
                sync_dir(&dir);
                Ok(())
            }
            Sink::Named {
                mut tmp,
                dir,
                final_path,
                reg,
            } => {
                let ready = tmp
                    .as_file_mut()
                    .flush()
                    .and_then(|()| prepare(tmp.as_file(), &final_path));
                let r = {
                    // the signal cleanup waits for the rename (and removes nothing after it)
                    let mut g = registry();
                    // on error the temporary file is dropped, which deletes it
                    let r = ready.and_then(|()| tmp.persist(&final_path).map_err(|e| e.error));
                    g.retain(|t| t.id != reg);
                    r
                };
                r.map_err(fail)?;
                sync_dir(&dir);
                Ok(())
            }
        }
    }

    /// The output path as given.
    pub fn target(&self) -> &Path {
        &self.target
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if let Sink::Named { reg, .. } = &self.sink {
            // the temporary file itself is removed by its own drop, after this
            let reg = *reg;
            registry().retain(|t| t.id != reg);
        }
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match &mut self.sink {
            Sink::Stdout { closed } => {
                if *closed {
                    return Ok(buf.len());
                }
                match io::stdout().lock().write(buf) {
                    Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                        // the reader wanted no more
                        *closed = true;
                        Ok(buf.len())
                    }
                    r => r,
                }
            }
            Sink::Through { file, closed } => {
                if *closed {
                    return Ok(buf.len());
                }
                match file.write(buf) {
                    Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                        *closed = true;
                        Ok(buf.len())
                    }
                    r => r,
                }
            }
            #[cfg(target_os = "linux")]
            Sink::Unnamed { file, .. } => file.write(buf),
            Sink::Named { tmp, .. } => tmp.as_file_mut().write(buf),
        }
    }
    fn flush(&mut self) -> io::Result<()> {
        match &mut self.sink {
            Sink::Stdout { closed: false } => match io::stdout().lock().flush() {
                Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
                r => r,
            },
            Sink::Stdout { closed: true } | Sink::Through { closed: true, .. } => Ok(()),
            Sink::Through { file, .. } => file.flush(),
            #[cfg(target_os = "linux")]
            Sink::Unnamed { file, .. } => file.flush(),
            Sink::Named { tmp, .. } => tmp.as_file_mut().flush(),
        }
    }
}

/// Give the finished temporary file the target's permissions (0644 for a new file) and
/// sync it to disk.
fn prepare(f: &File, final_path: &Path) -> io::Result<()> {
    let perms = match std::fs::metadata(final_path) {
        Ok(m) => Some(m.permissions()),
        Err(_) => default_permissions(),
    };
    if let Some(p) = perms {
        f.set_permissions(p)?;
    }
    f.sync_all()
}

/// Make the renames durable (best effort: not every file system syncs directories).
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

fn temp_prefix(final_path: &Path) -> String {
    let name = final_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!(".{name}.")
}

/// A hidden named temporary file beside `final_path`, registered for the signal cleanup.
fn named_temp(dir: &Path, final_path: &Path) -> io::Result<(tempfile::NamedTempFile, u64)> {
    let tmp = tempfile::Builder::new()
        .prefix(&temp_prefix(final_path))
        .suffix(".tmp")
        .tempfile_in(dir)?;
    let reg = register(tmp.path().to_path_buf(), false);
    Ok((tmp, reg))
}

/// An unnamed temporary file in `dir` (`O_TMPFILE`): it has no name until it is linked
/// in, so even SIGKILL leaves nothing behind. Fails where the file system does not
/// support it (the caller falls back to a named temporary file).
#[cfg(target_os = "linux")]
fn open_unnamed(dir: &Path) -> io::Result<File> {
    use std::os::unix::ffi::OsStrExt as _;
    use std::os::unix::io::FromRawFd as _;
    let c = std::ffi::CString::new(dir.as_os_str().as_bytes()).map_err(io::Error::other)?;
    // SAFETY: a valid NUL-terminated path; the descriptor returned is owned by the File
    let fd = unsafe {
        libc::open(
            c.as_ptr(),
            libc::O_TMPFILE | libc::O_RDWR | libc::O_CLOEXEC,
            0o600 as libc::c_uint,
        )
    };
    if fd < 0 {
        return Err(io::Error::last_os_error());
    }
    // SAFETY: fd is a fresh descriptor that nothing else owns
    Ok(unsafe { File::from_raw_fd(fd) })
}

/// Link the unnamed file in: `linkat` through `/proc/self/fd` (or `AT_EMPTY_PATH`) to a
/// hidden name beside the target, then a rename over it. Where neither link works (no
/// `/proc`, no privilege), the contents are copied into a named temporary file that is
/// renamed the same way.
#[cfg(target_os = "linux")]
fn link_unnamed(mut file: File, dir: &Path, final_path: &Path) -> io::Result<()> {
    use std::os::unix::ffi::OsStrExt as _;
    use std::os::unix::io::AsRawFd as _;
    let fd = file.as_raw_fd();
    let cpath =
        |p: &Path| std::ffi::CString::new(p.as_os_str().as_bytes()).map_err(io::Error::other);
    let proc = cpath(Path::new(&format!("/proc/self/fd/{fd}")))?;
    let empty = cpath(Path::new(""))?;
    // the signal cleanup waits until the link has its final name
    let guard = registry();
    let linked = tempfile::Builder::new()
        .prefix(&temp_prefix(final_path))
        .suffix(".tmp")
        .make_in(dir, |p| {
            let to = cpath(p)?;
            // SAFETY: valid NUL-terminated paths and an open descriptor
            let r = unsafe {
                libc::linkat(
                    libc::AT_FDCWD,
                    proc.as_ptr(),
                    libc::AT_FDCWD,
                    to.as_ptr(),
                    libc::AT_SYMLINK_FOLLOW,
                )
            };
            if r == 0 {
                return Ok(());
            }
            let first = io::Error::last_os_error();
            if first.kind() == io::ErrorKind::AlreadyExists {
                return Err(first);
            }
            // SAFETY: as above; AT_EMPTY_PATH links the descriptor itself
            let r = unsafe {
                libc::linkat(
                    fd,
                    empty.as_ptr(),
                    libc::AT_FDCWD,
                    to.as_ptr(),
                    libc::AT_EMPTY_PATH,
                )
            };
            if r == 0 { Ok(()) } else { Err(first) }
        });
    match linked {
        Ok(t) => t.persist(final_path).map(|_| ()).map_err(|e| e.error),
        Err(_) => {
            drop(guard);
            use std::io::Seek as _;
            file.seek(io::SeekFrom::Start(0))?;
            let (mut tmp, reg) = named_temp(dir, final_path)?;
            let r = io::copy(&mut file, tmp.as_file_mut())
                .and_then(|_| prepare(tmp.as_file(), final_path));
            let mut g = registry();
            let r = r.and_then(|()| tmp.persist(final_path).map(|_| ()).map_err(|e| e.error));
            g.retain(|t| t.id != reg);
            r
        }
    }
}

#[cfg(unix)]
fn default_permissions() -> Option<std::fs::Permissions> {
    use std::os::unix::fs::PermissionsExt as _;
    Some(std::fs::Permissions::from_mode(0o644))
}

#[cfg(not(unix))]
fn default_permissions() -> Option<std::fs::Permissions> {
    None
}

// ------------------------------------------------------------------ directory outputs

/// A directory written atomically (`place -o OUT_DIR`): every file is written into a
/// hidden temporary directory beside the target, which is then renamed into place — an
/// existing target is exchanged with it in one step (Linux `renameat2(RENAME_EXCHANGE)`;
/// elsewhere moved aside first) and removed only after the new one is in place. Dropped
/// without a commit (any failure on the way), the temporary directory is removed and the
/// target is as it was; on SIGINT, SIGTERM or SIGHUP as well.
pub struct AtomicDir {
    target: PathBuf,
    final_path: PathBuf,
    tmp: Option<tempfile::TempDir>,
    reg: u64,
}

/// Check an output path for a directory: `-` is refused (the caller reports it as a
/// usage error), a symbolic link is followed to the end of its chain, and anything there
/// but a directory is refused. The result is the directory's path (the chain's end),
/// and whether it exists.
pub fn directory_target(dir: &Path) -> Result<(PathBuf, bool), WriteError> {
    let fail = |source: io::Error| f_err(dir, source);
    if is_stdout(dir) {
        return Err(fail(refused(
            "`-` (standard output) cannot take a directory".into(),
        )));
    }
    let final_path = resolve(dir).map_err(fail)?;
    match std::fs::symlink_metadata(&final_path) {
        Ok(m) if m.is_dir() => Ok((final_path, true)),
        Ok(m) => {
            let via = if final_path == dir {
                String::new()
            } else {
                format!(" (the symbolic link's target {})", final_path.display())
            };
            Err(fail(refused(format!(
                "it is {}{via}, not a directory; graspc never replaces it",
                file_type_name(&m.file_type())
            ))))
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok((final_path, false)),
        Err(e) => Err(fail(e)),
    }
}

impl AtomicDir {
    /// Start writing the directory `dir` ([`directory_target`]'s rule): its temporary
    /// directory is created now, beside the target.
    pub fn create(dir: &Path) -> Result<Self, WriteError> {
        let fail = |source: io::Error| f_err(dir, source);
        let (final_path, _) = directory_target(dir)?;
        let parent = match final_path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if final_path.file_name().is_none() {
            return Err(fail(refused("the path names no directory".into())));
        }
        install_signal_cleanup();
        let tmp = tempfile::Builder::new()
            .prefix(&temp_prefix(&final_path))
            .suffix(".tmp")
            .tempdir_in(&parent)
            .map_err(fail)?;
        let reg = register(tmp.path().to_path_buf(), true);
        Ok(AtomicDir {
            target: dir.to_path_buf(),
            final_path,
            tmp: Some(tmp),
            reg,
        })
    }

    /// Write `name` (a file name, or a relative path whose folders are created) into the
    /// new directory: an `output` error names the file under the target's name.
    pub fn write_file(&self, name: &str, contents: &[u8]) -> Result<(), WriteError> {
        let shown = self.target.join(name);
        let fail = |source: io::Error| f_err(&shown, source);
        let Some(tmp) = &self.tmp else {
            return Err(fail(refused("the directory is already committed".into())));
        };
        let path = tmp.path().join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(fail)?;
        }
        let mut f = File::create(&path).map_err(fail)?;
        f.write_all(contents).map_err(fail)?;
        if let Some(p) = default_permissions() {
            f.set_permissions(p).map_err(fail)?;
        }
        f.sync_all().map_err(fail)?;
        Ok(())
    }

    /// Put the new directory in place of the target; the old one, if any, is removed
    /// once the new one is there.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let target = self.target.clone();
        let fail = |source: io::Error| f_err(&target, source);
        let Some(tmp) = self.tmp.take() else {
            return Ok(());
        };
        sync_dir(tmp.path());
        let tmp_path = tmp.path().to_path_buf();
        let parent = tmp_path.parent().map(Path::to_path_buf);
        let mut g = registry();
        let exists = std::fs::symlink_metadata(&self.final_path).is_ok();
        if !exists {
            let r = std::fs::rename(&tmp_path, &self.final_path);
            if r.is_ok() {
                let _ = tmp.keep();
                g.retain(|t| t.id != self.reg);
            }
            drop(g);
            r.map_err(fail)?;
        } else {
            // the target was checked to be a directory when this began; whatever is
            // there now is exchanged, never removed unless it is a directory
            directory_target(&self.target)?;
            let r = exchange(&tmp_path, &self.final_path);
            drop(g);
            r.map_err(fail)?;
            // tmp_path holds the old directory now: removed here (and by the signal
            // cleanup if one comes first)
            drop(tmp);
            registry().retain(|t| t.id != self.reg);
        }
        if let Some(p) = parent {
            sync_dir(&p);
        }
        Ok(())
    }

    /// The output path as given.
    pub fn target(&self) -> &Path {
        &self.target
    }
}

impl Drop for AtomicDir {
    fn drop(&mut self) {
        // the temporary directory is removed by its own drop, after this
        let reg = self.reg;
        registry().retain(|t| t.id != reg);
    }
}

/// Swap the directories `a` and `b` (both exist): atomically where the system can,
/// else `b` is moved aside, `a` renamed to `b`, and the old `b` moved to `a`.
fn exchange(a: &Path, b: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::ffi::OsStrExt as _;
        let ca = std::ffi::CString::new(a.as_os_str().as_bytes()).map_err(io::Error::other)?;
        let cb = std::ffi::CString::new(b.as_os_str().as_bytes()).map_err(io::Error::other)?;
        // SAFETY: valid NUL-terminated paths
        let r = unsafe {
            libc::renameat2(
                libc::AT_FDCWD,
                ca.as_ptr(),
                libc::AT_FDCWD,
                cb.as_ptr(),
                libc::RENAME_EXCHANGE,
            )
        };
        if r == 0 {
            return Ok(());
        }
        let e = io::Error::last_os_error();
        if !matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS)) {
            return Err(e);
        }
    }
    let aside = a.with_extension("old");
    std::fs::rename(b, &aside)?;
    if let Err(e) = std::fs::rename(a, b) {
        let _ = std::fs::rename(&aside, b);
        return Err(e);
    }
    std::fs::rename(&aside, a)
}

// ------------------------------------------------------------------ signal cleanup

struct Temporary {
    id: u64,
    path: PathBuf,
    dir: bool,
}

static REGISTRY: Mutex<Vec<Temporary>> = Mutex::new(Vec::new());
static NEXT_ID: AtomicU64 = AtomicU64::new(1);
static CLEANUP_WANTED: AtomicBool = AtomicBool::new(false);
static CLEANUP_INSTALLED: std::sync::Once = std::sync::Once::new();

fn registry() -> std::sync::MutexGuard<'static, Vec<Temporary>> {
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

fn register(path: PathBuf, dir: bool) -> u64 {
    let id = NEXT_ID.fetch_add(1, Ordering::Relaxed);
    registry().push(Temporary { id, path, dir });
    id
}

/// Remove the temporary outputs on SIGINT, SIGTERM and SIGHUP and then end the process
/// with status 128 + the signal's number. Called by the `graspc` binary; the handlers
/// are installed when the first output with a temporary file starts, so a library user
/// (the Python module) keeps its own signal handling unless it asks for this.
pub fn remove_temporaries_on_signals() {
    CLEANUP_WANTED.store(true, Ordering::Relaxed);
}

fn install_signal_cleanup() {
    #[cfg(unix)]
    if CLEANUP_WANTED.load(Ordering::Relaxed) {
        CLEANUP_INSTALLED.call_once(|| {
            use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
            // a signal ignored when graspc started stays ignored (`nohup`, a shell
            // script's background job): catching it would end a run its caller shielded
            let wanted: Vec<libc::c_int> = [SIGINT, SIGTERM, SIGHUP]
                .into_iter()
                .filter(|&s| !ignored(s))
                .collect();
            if wanted.is_empty() {
                return;
            }
            let Ok(mut signals) = signal_hook::iterator::Signals::new(wanted) else {
                return;
            };
            let _ = std::thread::Builder::new()
                .name("graspc-signals".into())
                .spawn(move || {
                    if let Some(sig) = signals.forever().next() {
                        // an output being renamed into place holds the lock: it finishes
                        // first, and nothing is removed after it
                        let g = registry();
                        for t in g.iter() {
                            let _ = if t.dir {
                                std::fs::remove_dir_all(&t.path)
                            } else {
                                std::fs::remove_file(&t.path)
                            };
                        }
                        let msg = format!(
                            "graspc: interrupted by signal {sig}; temporary output removed\n"
                        );
                        // straight to the descriptor: the stderr lock may be held
                        // SAFETY: writing a valid buffer to descriptor 2
                        let _ = unsafe { libc::write(2, msg.as_ptr().cast(), msg.len()) };
                        std::process::exit(128 + sig);
                    }
                });
        });
    }
}

/// Whether the signal `sig` is ignored (`SIG_IGN`) in this process now.
#[cfg(unix)]
fn ignored(sig: libc::c_int) -> bool {
    // SAFETY: sigaction with a null new action only reads the current one into `old`
    unsafe {
        let mut old: libc::sigaction = std::mem::zeroed();
        libc::sigaction(sig, std::ptr::null(), &mut old) == 0 && old.sa_sigaction == libc::SIG_IGN
    }
}
