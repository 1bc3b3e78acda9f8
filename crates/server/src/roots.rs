//! Path confinement: a path named in a request must lie inside the cell directory or a
//! data root, after resolving symlinks.

use std::path::{Component, Path, PathBuf};

use crate::error::ApiError;

/// The directories requests may read from, canonicalised once at start.
#[derive(Debug, Clone, Default)]
pub struct Roots {
    dirs: Vec<PathBuf>,
}

impl Roots {
    /// Roots from the given directories (the cell directory first); directories that do
    /// not exist are skipped with a warning.
    pub fn new(dirs: impl IntoIterator<Item = PathBuf>) -> Self {
        let mut out = Vec::new();
        for d in dirs {
            match d.canonicalize() {
                Ok(c) if c.is_dir() => out.push(c),
                _ => tracing::warn!("root {} is not a directory; ignored", d.display()),
            }
        }
        Self { dirs: out }
    }

    /// The canonical roots.
    pub fn dirs(&self) -> &[PathBuf] {
        &self.dirs
    }

    /// Resolves `given` (relative to each root in turn, or absolute) to a canonical
    /// existing path inside a root.
    ///
    /// Refuses (403) any `..` component outright, so nothing outside is even probed,
    /// and any path whose canonical form (symlinks resolved) leaves every root.
    pub fn resolve(&self, given: &str) -> Result<PathBuf, ApiError> {
        let outside = || ApiError::PathOutsideRoots {
            path: given.to_string(),
        };
        let p = Path::new(given);
        if given.is_empty() || given.contains('\0') {
            return Err(ApiError::InvalidField {
                field: "path".into(),
                message: format!("{given:?} is not a path"),
            });
        }
        if p.components().any(|c| matches!(c, Component::ParentDir)) {
            return Err(outside());
        }
        let candidates: Vec<PathBuf> = if p.is_absolute() {
            vec![p.to_path_buf()]
        } else {
            self.dirs.iter().map(|d| d.join(p)).collect()
        };
        let mut found_outside = false;
        for c in candidates {
            let Ok(canon) = c.canonicalize() else {
                continue;
            };
            if self.dirs.iter().any(|d| canon.starts_with(d)) {
                return Ok(canon);
            }
            found_outside = true;
        }
        if found_outside || (p.is_absolute() && !self.dirs.iter().any(|d| p.starts_with(d))) {
            Err(outside())
        } else {
            Err(ApiError::PathNotFound {
                path: given.to_string(),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confines_paths_to_roots() {
        let tmp = tempfile::tempdir().unwrap();
        let cell = tmp.path().join("cell");
        let data = tmp.path().join("data");
        let secret = tmp.path().join("secret");
        for d in [&cell, &data, &secret] {
            std::fs::create_dir_all(d).unwrap();
        }
        std::fs::write(data.join("rgb.png"), b"x").unwrap();
        std::fs::write(secret.join("key"), b"x").unwrap();
        let roots = Roots::new([cell.clone(), data.clone()]);

        let ok = roots.resolve("rgb.png").unwrap();
        assert_eq!(ok, data.canonicalize().unwrap().join("rgb.png"));
        let abs = data.join("rgb.png");
        assert!(roots.resolve(abs.to_str().unwrap()).is_ok());

        for bad in ["../secret/key", "a/../../secret/key", "/etc/passwd"] {
            assert!(
                matches!(roots.resolve(bad), Err(ApiError::PathOutsideRoots { .. })),
                "{bad}"
            );
        }
        let via_abs = secret.join("key");
        assert!(matches!(
            roots.resolve(via_abs.to_str().unwrap()),
            Err(ApiError::PathOutsideRoots { .. })
        ));
        assert!(matches!(
            roots.resolve("missing.png"),
            Err(ApiError::PathNotFound { .. })
        ));
    }

    #[cfg(unix)]
    #[test]
    fn symlink_out_of_a_root_is_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let data = tmp.path().join("data");
        let secret = tmp.path().join("secret");
        std::fs::create_dir_all(&data).unwrap();
        std::fs::create_dir_all(&secret).unwrap();
        std::fs::write(secret.join("key"), b"x").unwrap();
        std::os::unix::fs::symlink(&secret, data.join("link")).unwrap();
        let roots = Roots::new([data]);
        assert!(matches!(
            roots.resolve("link/key"),
            Err(ApiError::PathOutsideRoots { .. })
        ));
    }
}
