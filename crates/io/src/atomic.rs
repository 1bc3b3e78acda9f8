//! Atomic file writes: a reader never sees a half-written file, and a failed write
//! leaves the previous file (or nothing) in place.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::{IoError, Result};

/// Writes `path` atomically: `write` fills a buffered temporary file in the same
/// directory, which is flushed, synced and then renamed over `path`. On any error the
/// temporary file is removed and `path` is untouched.
///
/// Every writer in semcell goes through this function.
///
/// ```
/// use std::io::Write;
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("hello.txt");
/// semcell_io::atomic_write(&path, |w| w.write_all(b"hello")).unwrap();
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello");
/// // A failing writer leaves the old content and no temporary file behind.
/// let err = semcell_io::atomic_write(&path, |w| {
///     w.write_all(b"half")?;
///     Err(std::io::Error::other("disk full"))
/// });
/// assert!(err.is_err());
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello");
/// assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
/// ```
pub fn atomic_write(
    path: impl AsRef<Path>,
    write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>,
) -> Result<()> {
    let path = path.as_ref();
    let tmp = TempPath::new(path);
    let file = File::create(&tmp.0).map_err(|e| IoError::os(&tmp.0, e))?;
    let mut w = BufWriter::with_capacity(1 << 20, file);
    write(&mut w).map_err(|e| IoError::os(path, e))?;
    w.flush().map_err(|e| IoError::os(path, e))?;
    let file = w
        .into_inner()
        .map_err(|e| IoError::os(path, e.into_error()))?;
    file.sync_all().map_err(|e| IoError::os(path, e))?;
    drop(file);
    std::fs::rename(&tmp.0, path).map_err(|e| IoError::os(path, e))?;
    tmp.disarm();
    tracing::debug!(path = %path.display(), "wrote");
    Ok(())
}

/// A temporary path next to the target, removed on drop unless disarmed.
struct TempPath(PathBuf, bool);

impl TempPath {
    fn new(target: &Path) -> Self {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let name = target
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let tmp_name = format!(".{name}.tmp-{}-{n}", std::process::id());
        let tmp = match target.parent() {
            Some(dir) if !dir.as_os_str().is_empty() => dir.join(tmp_name),
            _ => PathBuf::from(tmp_name),
        };
        Self(tmp, true)
    }

    fn disarm(mut self) {
        self.1 = false;
    }
}

impl Drop for TempPath {
    fn drop(&mut self) {
        if self.1 {
            let _ = std::fs::remove_file(&self.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_directory_names_the_temp_file() {
        let err = atomic_write("/nonexistent-dir-semcell/x.ply", |_| Ok(())).unwrap_err();
        assert!(err.to_string().contains("nonexistent-dir-semcell"), "{err}");
    }

    #[test]
    fn replaces_existing_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        std::fs::write(&p, "old").unwrap();
        atomic_write(&p, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "new");
    }
}
