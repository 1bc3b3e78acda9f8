//! Atomic writes of files ([`atomic_write`]) and folders ([`atomic_dir`]): a reader
//! never sees a half-written file or folder, and a failed write leaves the previous one
//! (or nothing) in place.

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
    let tmp = TempPath::new(path, "tmp", Kind::File);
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

/// Writes the folder `target` atomically: `fill` writes into a fresh, empty temporary
/// folder beside it (`.NAME.tmp-PID-N`, hidden), which is then renamed to `target`. An
/// existing `target` is first renamed aside (`.NAME.old-PID-N`) and removed after the
/// new folder is in place. On any error the temporary folder is removed and `target`
/// is left as it was. Returns what `fill` returns.
///
/// Readers see the old folder or the new one, never a partly written one. Replacing an
/// existing folder takes two renames (POSIX has no portable atomic swap of
/// directories): between them `target` is briefly absent, and a process killed there
/// leaves the old content, complete, in a `.NAME.old-*` sibling. Readers that go
/// through [`atomic_dir_current`] read that folder then, and the next `atomic_dir` on
/// `target` first moves it back; `.NAME.old-*` folders beside an existing `target`
/// (a kill after the second rename) are removed.
///
/// `fill`'s error type only needs to take an [`IoError`], so callers keep their own.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let target = dir.path().join("run");
/// let n = semcell_io::atomic_dir(&target, |tmp| {
///     std::fs::write(tmp.join("a.txt"), "new").map_err(|e| semcell_io::IoError::os(tmp, e))?;
///     Ok::<_, semcell_io::IoError>(1)
/// })
/// .unwrap();
/// assert_eq!((n, std::fs::read_to_string(target.join("a.txt")).unwrap().as_str()), (1, "new"));
/// // A failing fill leaves the old folder and nothing else.
/// let err = semcell_io::atomic_dir(&target, |tmp| {
///     std::fs::write(tmp.join("a.txt"), "half").map_err(|e| semcell_io::IoError::os(tmp, e))?;
///     Err::<(), _>(semcell_io::IoError::invalid(tmp, "disk full"))
/// });
/// assert!(err.is_err());
/// assert_eq!(std::fs::read_to_string(target.join("a.txt")).unwrap(), "new");
/// assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
/// ```
pub fn atomic_dir<T, E: From<IoError>>(
    target: impl AsRef<Path>,
    fill: impl FnOnce(&Path) -> std::result::Result<T, E>,
) -> std::result::Result<T, E> {
    let target = target.as_ref();
    recover_dir(target)?;
    let tmp = TempPath::new(target, "tmp", Kind::Dir);
    std::fs::create_dir_all(&tmp.0).map_err(|e| IoError::os(&tmp.0, e))?;
    let value = fill(&tmp.0)?;
    if target.exists() {
        let old = TempPath::new(target, "old", Kind::Dir);
        std::fs::rename(target, &old.0).map_err(|e| IoError::os(target, e))?;
        if let Err(e) = std::fs::rename(&tmp.0, target) {
            // Put the old folder back; `old` is then gone and its guard does nothing.
            let _ = std::fs::rename(&old.0, target);
            return Err(IoError::os(target, e).into());
        }
        tmp.disarm();
        // `old` removes the previous folder when dropped.
        drop(old);
    } else {
        std::fs::rename(&tmp.0, target).map_err(|e| IoError::os(target, e))?;
        tmp.disarm();
    }
    tracing::debug!(path = %target.display(), "wrote folder");
    Ok(value)
}

/// The folder to read for `target`, written by [`atomic_dir`]: `target` itself, or,
/// when a writer was killed between moving the old folder aside and renaming the new
/// one in, that complete old folder (`.NAME.old-*`). `target` when neither exists.
pub fn atomic_dir_current(target: impl AsRef<Path>) -> PathBuf {
    let target = target.as_ref();
    if target.exists() {
        return target.to_path_buf();
    }
    old_folders(target)
        .pop()
        .unwrap_or_else(|| target.to_path_buf())
}

/// Undoes what a writer killed inside [`atomic_dir`] left: an old folder set aside with
/// no `target` is moved back; old folders beside an existing `target` are removed.
fn recover_dir(target: &Path) -> Result<()> {
    let mut old = old_folders(target);
    if !target.exists() {
        if let Some(last) = old.pop() {
            std::fs::rename(&last, target).map_err(|e| IoError::os(&last, e))?;
            tracing::warn!(path = %target.display(), from = %last.display(), "restored a folder a killed writer had set aside");
        }
    }
    for stale in old {
        let _ = std::fs::remove_dir_all(stale);
    }
    Ok(())
}

/// The `.NAME.old-*` siblings of `target` (see [`TempPath`]), sorted by name.
fn old_folders(target: &Path) -> Vec<PathBuf> {
    let Some(name) = target.file_name() else {
        return Vec::new();
    };
    let parent = match target.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    let prefix = format!(".{}.old-", name.to_string_lossy());
    let mut found: Vec<PathBuf> = std::fs::read_dir(parent)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .map(|e| e.path())
        .collect();
    found.sort();
    found
}

/// What a [`TempPath`] removes.
#[derive(Clone, Copy)]
enum Kind {
    File,
    Dir,
}

/// A temporary path next to the target (`.NAME.TAG-PID-N`), removed on drop unless
/// disarmed.
struct TempPath(PathBuf, bool, Kind);

impl TempPath {
    fn new(target: &Path, tag: &str, kind: Kind) -> Self {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let name = target
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".into());
        let tmp_name = format!(".{name}.{tag}-{}-{n}", std::process::id());
        let tmp = match target.parent() {
            Some(dir) if !dir.as_os_str().is_empty() => dir.join(tmp_name),
            _ => PathBuf::from(tmp_name),
        };
        Self(tmp, true, kind)
    }

    fn disarm(mut self) {
        self.1 = false;
    }
}

impl Drop for TempPath {
    fn drop(&mut self) {
        if self.1 {
            let _ = match self.2 {
                Kind::File => std::fs::remove_file(&self.0),
                Kind::Dir => std::fs::remove_dir_all(&self.0),
            };
        }
    }
}

/// A temporary file beside a target, for writers that stream into it over time (the
/// rosbag2 recorder): removed on drop unless [`PendingFile::commit`] renames it into place.
pub(crate) struct PendingFile(TempPath);

impl PendingFile {
    /// A fresh temporary name beside `target` (the file is not created).
    pub(crate) fn new(target: &Path) -> Self {
        Self(TempPath::new(target, "tmp", Kind::File))
    }

    /// The temporary file's path.
    pub(crate) fn path(&self) -> &Path {
        &self.0 .0
    }

    /// Syncs the temporary file and renames it to `target`.
    pub(crate) fn commit(self, target: &Path) -> Result<()> {
        let tmp = &self.0 .0;
        File::open(tmp)
            .and_then(|f| f.sync_all())
            .map_err(|e| IoError::os(tmp, e))?;
        std::fs::rename(tmp, target).map_err(|e| IoError::os(target, e))?;
        self.0.disarm();
        Ok(())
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

    fn write(dir: &Path, name: &str, text: &str) -> Result<()> {
        std::fs::write(dir.join(name), text).map_err(|e| IoError::os(dir, e))
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_writer_killed_between_the_renames_leaves_the_old_folder_readable() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("survey");
        atomic_dir(&target, |tmp| write(tmp, "a.json", "old")).unwrap();
        // What a kill after the first rename leaves: no target, the old one aside, and
        // the new one half written under its temporary name.
        let aside = root.path().join(".survey.old-4242-0");
        std::fs::rename(&target, &aside).unwrap();
        std::fs::create_dir_all(root.path().join(".survey.tmp-4242-0")).unwrap();
        assert_eq!(atomic_dir_current(&target), aside);
        let read = |dir: &Path| std::fs::read_to_string(dir.join("a.json")).unwrap();
        assert_eq!(read(&atomic_dir_current(&target)), "old");
        // The next write puts it back first, then replaces it as usual.
        atomic_dir(&target, |tmp| write(tmp, "a.json", "new")).unwrap();
        assert_eq!(atomic_dir_current(&target), target);
        assert_eq!(read(&target), "new");
        // A leftover beside a complete folder (a kill after the second rename) goes.
        std::fs::create_dir_all(root.path().join(".survey.old-77-0")).unwrap();
        atomic_dir(&target, |tmp| write(tmp, "a.json", "newer")).unwrap();
        let old_left = names(root.path())
            .into_iter()
            .filter(|n| n.starts_with(".survey.old-"))
            .count();
        assert_eq!((read(&target).as_str(), old_left), ("newer", 0));
    }

    #[test]
    fn dir_is_created_then_replaced_whole() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("survey");
        atomic_dir(&target, |tmp| {
            assert!(names(tmp).is_empty(), "fill starts in an empty folder");
            write(tmp, "a.json", "1")?;
            write(tmp, "b.png", "2")
        })
        .unwrap();
        assert_eq!(names(&target), ["a.json", "b.png"]);
        // The replacement holds only what the second fill wrote: no file of the old one.
        atomic_dir(&target, |tmp| write(tmp, "a.json", "3")).unwrap();
        assert_eq!(names(&target), ["a.json"]);
        assert_eq!(std::fs::read_to_string(target.join("a.json")).unwrap(), "3");
        assert_eq!(
            names(root.path()),
            ["survey"],
            "no temporary or old folder left"
        );
    }

    #[test]
    fn failed_fill_leaves_old_dir_or_nothing() {
        let root = tempfile::tempdir().unwrap();
        let target = root.path().join("run");
        let err = atomic_dir(&target, |tmp| {
            write(tmp, "half", "x")?;
            Err::<(), _>(IoError::invalid(tmp, "stopped"))
        })
        .unwrap_err();
        assert!(err.to_string().contains("stopped"), "{err}");
        assert!(names(root.path()).is_empty(), "nothing left behind");
        atomic_dir(&target, |tmp| write(tmp, "a", "old")).unwrap();
        let _ = atomic_dir(&target, |tmp| {
            write(tmp, "a", "new")?;
            Err::<(), _>(IoError::invalid(tmp, "stopped"))
        });
        assert_eq!(std::fs::read_to_string(target.join("a")).unwrap(), "old");
        assert_eq!(names(root.path()), ["run"]);
    }

    #[test]
    fn fill_value_and_caller_error_type_pass_through() {
        #[derive(Debug)]
        enum MyError {
            Io,
            Mine(u8),
        }
        impl From<IoError> for MyError {
            fn from(_: IoError) -> Self {
                MyError::Io
            }
        }
        let root = tempfile::tempdir().unwrap();
        let got = atomic_dir(root.path().join("x"), |_| Ok::<_, MyError>(42)).unwrap();
        assert_eq!(got, 42);
        let err = atomic_dir(root.path().join("y"), |_| Err::<(), _>(MyError::Mine(7)));
        assert!(matches!(err, Err(MyError::Mine(7))));
        let made = atomic_dir(root.path().join("no/such/z"), |_| Ok::<_, MyError>(()));
        assert!(
            made.is_ok(),
            "missing parents are created, as for the temporary folder"
        );
        assert!(root.path().join("no/such/z").is_dir());
        let err = atomic_dir("/proc/semcell-no-such/z", |_| Ok::<_, MyError>(()));
        assert!(matches!(err, Err(MyError::Io)));
    }
}
