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
/// target ([`AtomicFile`]).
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

fn f_err(file: &Path, source: io::Error) -> WriteError {
    WriteError {
        file: file.to_path_buf(),
        source,
    }
}

/// A file written atomically, for output produced piece by piece (`sweep -o`): the bytes
/// go to a temporary file in the target's directory; [`AtomicFile::commit`] flushes and
/// syncs it and renames it over the target. Dropped without a commit (any failure on the
/// way), the temporary file is removed and the target keeps its old contents; concurrent
/// writers each rename a complete file, so the target is always one writer's whole
/// output, never a mix. The new file keeps the permissions of the one it replaces (0644
/// for a new file).
pub struct AtomicFile {
    target: PathBuf,
    dir: PathBuf,
    tmp: tempfile::NamedTempFile,
}

impl AtomicFile {
    /// Start writing `file` (its temporary file is created now, so a directory that
    /// cannot take it fails here, before any work).
    pub fn create(file: &Path) -> Result<Self, WriteError> {
        let fail = |source: io::Error| f_err(file, source);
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
        let tmp = tempfile::Builder::new()
            .prefix(&prefix)
            .suffix(".tmp")
            .tempfile_in(dir)
            .map_err(fail)?;
        Ok(AtomicFile {
            target: file.to_path_buf(),
            dir: dir.to_path_buf(),
            tmp,
        })
    }

    /// Flush, sync and rename the temporary file over the target.
    pub fn commit(mut self) -> Result<(), WriteError> {
        let file = self.target.clone();
        let fail = |source: io::Error| f_err(&file, source);
        self.tmp.as_file_mut().flush().map_err(fail)?;
        let perms = match std::fs::metadata(&file) {
            Ok(m) => Some(m.permissions()),
            Err(_) => default_permissions(),
        };
        if let Some(p) = perms {
            self.tmp.as_file().set_permissions(p).map_err(fail)?;
        }
        self.tmp.as_file().sync_all().map_err(fail)?;
        // on error the temporary file is dropped, which deletes it
        self.tmp.persist(&file).map_err(|e| fail(e.error))?;
        // make the rename itself durable (best effort: not every file system syncs
        // directories)
        if let Ok(d) = std::fs::File::open(&self.dir) {
            let _ = d.sync_all();
        }
        Ok(())
    }

    /// The target file.
    pub fn target(&self) -> &Path {
        &self.target
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.tmp.as_file_mut().write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.tmp.as_file_mut().flush()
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
