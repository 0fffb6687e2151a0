//! Output that is never lost silently: files are written atomically (a temporary file
//! in the target's directory, flushed, synced and renamed over the target), and a failed
//! write to standard output is remembered so that the command fails (exit 2) instead of
//! reporting success with a truncated result. A closed pipe (`graspc ... | head`) is not
//! an error: the reader wanted no more.

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The first failed write to standard output (a closed pipe excluded).
static STDOUT_ERROR: Mutex<Option<io::ErrorKind>> = Mutex::new(None);

fn record(e: &io::Error) {
    if e.kind() == io::ErrorKind::BrokenPipe {
        return;
    }
    if let Ok(mut g) = STDOUT_ERROR.lock()
        && g.is_none()
    {
        *g = Some(e.kind());
    }
}

/// Write formatted text to standard output, remembering a failure (see [`finish_stdout`]).
pub fn stdout_fmt(args: std::fmt::Arguments<'_>) {
    let mut out = io::stdout().lock();
    if let Err(e) = out.write_fmt(args) {
        record(&e);
    }
}

/// Flush standard output and report whether everything written to it arrived: `Err`
/// with the operating system's reason when a write or the flush failed (a closed pipe
/// counts as success).
pub fn finish_stdout() -> Result<(), io::ErrorKind> {
    if let Err(e) = io::stdout().lock().flush() {
        record(&e);
    }
    match STDOUT_ERROR.lock() {
        Ok(g) => g.map_or(Ok(()), Err),
        Err(_) => Ok(()),
    }
}

/// Why an atomic write failed.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", file.display())]
pub struct WriteError {
    /// The target file.
    pub file: PathBuf,
    /// The operating-system error.
    pub source: io::Error,
}

/// The error a failed write of an output file is reported as: kind `output`, exit
/// status 2, naming the file and the operating system's reason.
pub fn write_error(e: WriteError) -> crate::errors::Error {
    crate::errors::Error::from(graspc_codegen::CodegenError::Write {
        file: e.file,
        source: e.source,
    })
}

/// Write `contents` to `file` atomically; see [`write_atomic_with`].
pub fn write_atomic(file: &Path, contents: &[u8]) -> Result<(), WriteError> {
    write_atomic_with(file, |w| w.write_all(contents))
}

/// Write `file` atomically: `fill` writes the contents into a temporary file created in
/// the target's directory, which is then flushed, synced to disk and renamed over the
/// target. On any failure (of `fill`, of the disk, of the rename) the target keeps its
/// old contents and the temporary file is removed; concurrent writers each rename a
/// complete file, so the target is always one writer's whole output, never a mix. The
/// new file keeps the permissions of the one it replaces (0644 for a new file).
pub fn write_atomic_with(
    file: &Path,
    fill: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), WriteError> {
    let fail = |source: io::Error| WriteError {
        file: file.to_path_buf(),
        source,
    };
    let dir = match file.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| {
            fail(io::Error::new(
                io::ErrorKind::InvalidInput,
                "the path names no file",
            ))
        })?;
    let prefix = format!(".{name}.");
    let mut tmp = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(fail)?;
    {
        let mut w = io::BufWriter::new(tmp.as_file_mut());
        fill(&mut w).map_err(fail)?;
        w.flush().map_err(fail)?;
    }
    let perms = match std::fs::metadata(file) {
        Ok(m) => Some(m.permissions()),
        Err(_) => default_permissions(),
    };
    if let Some(p) = perms {
        tmp.as_file().set_permissions(p).map_err(fail)?;
    }
    tmp.as_file().sync_all().map_err(fail)?;
    // on error the temporary file is dropped, which deletes it
    tmp.persist(file).map_err(|e| fail(e.error))?;
    // make the rename itself durable (best effort: not every file system syncs directories)
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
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
