//! Where model specs, label files and model files are found: a search path of models
//! directories.
//!
//! The path is, in order: the directories given explicitly (`--models DIR`), those in
//! `SEMCELL_MODELS` (`:`-separated), `./models`, the `models/` folder of the workspace
//! the binary was built in, and the shared models folder (`$SEMCELL_SHARED/models`, or
//! `../shared/models` next to the workspace). Every relative path in a spec (`file`,
//! `labels`) resolves to the first directory where it exists, so the specs and label
//! files shipped in the repository can point at weights kept elsewhere.

use std::path::{Path, PathBuf};

use crate::spec::ModelSpec;
use crate::PerceptionError;

/// The models search path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelDirs {
    dirs: Vec<PathBuf>,
}

/// A spec found on the search path, with its files resolved.
#[derive(Debug, Clone)]
pub struct ResolvedModel {
    /// The spec's name (its file stem).
    pub name: String,
    /// The spec file.
    pub spec_path: PathBuf,
    /// The parsed spec.
    pub spec: ModelSpec,
    /// The model file: where it was found, or where it would be written (first dir).
    pub model_path: PathBuf,
    /// The label file, if found.
    pub labels_path: Option<PathBuf>,
}

impl ResolvedModel {
    /// True when the model file exists.
    pub fn model_present(&self) -> bool {
        self.model_path.is_file()
    }
}

fn push_unique(dirs: &mut Vec<PathBuf>, dir: PathBuf) {
    let dir = dir.canonicalize().unwrap_or(dir);
    if !dirs.contains(&dir) {
        dirs.push(dir);
    }
}

impl ModelDirs {
    /// Exactly these directories, in this order.
    pub fn new(dirs: Vec<PathBuf>) -> Self {
        Self { dirs }
    }

    /// The standard search path (see the module docs), with `explicit` first.
    pub fn discover(explicit: &[PathBuf]) -> Self {
        let mut dirs = Vec::new();
        for d in explicit {
            push_unique(&mut dirs, d.clone());
        }
        if let Some(env) = std::env::var_os("SEMCELL_MODELS") {
            for d in std::env::split_paths(&env).filter(|d| !d.as_os_str().is_empty()) {
                push_unique(&mut dirs, d);
            }
        }
        let mut roots = Vec::new();
        if let Ok(exe) = std::env::current_exe() {
            // <workspace>/target/<profile>/semcell
            if let Some(root) = exe.ancestors().nth(3) {
                roots.push(root.to_path_buf());
            }
        }
        roots.push(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."));
        let mut candidates = vec![PathBuf::from("models")];
        candidates.extend(roots.iter().map(|r| r.join("models")));
        if let Some(shared) = std::env::var_os("SEMCELL_SHARED") {
            candidates.push(PathBuf::from(shared).join("models"));
        }
        candidates.extend(roots.iter().map(|r| r.join("../shared/models")));
        for c in candidates {
            if c.join("coco80.txt").is_file() || c.is_dir() && has_specs_or_models(&c) {
                push_unique(&mut dirs, c);
            }
        }
        Self { dirs }
    }

    /// The directories, in search order.
    pub fn dirs(&self) -> &[PathBuf] {
        &self.dirs
    }

    /// The first directory where `rel` exists (absolute paths are returned as they are).
    pub fn resolve(&self, rel: &Path) -> Option<PathBuf> {
        if rel.is_absolute() {
            return rel.exists().then(|| rel.to_path_buf());
        }
        self.dirs.iter().map(|d| d.join(rel)).find(|p| p.exists())
    }

    /// Finds a model by spec name (`yolox-nano` -> `yolox-nano.toml` on the path) or
    /// by the path of a spec file, and resolves its files.
    pub fn find(&self, name: &str) -> Result<ResolvedModel, PerceptionError> {
        let as_path = Path::new(name);
        let spec_path = if as_path.extension().is_some_and(|e| e == "toml") && as_path.is_file() {
            as_path.to_path_buf()
        } else {
            self.resolve(Path::new(&format!("{name}.toml")))
                .ok_or_else(|| PerceptionError::UnknownModel {
                    name: name.to_string(),
                    searched: self.dirs.clone(),
                })?
        };
        self.load(&spec_path)
    }

    /// Reads the spec at `spec_path` and resolves its files; the spec's own directory
    /// is searched first.
    pub fn load(&self, spec_path: &Path) -> Result<ResolvedModel, PerceptionError> {
        let spec = ModelSpec::from_file(spec_path)?;
        let mut dirs = self.dirs.clone();
        if let Some(parent) = spec_path.parent() {
            let parent = if parent.as_os_str().is_empty() {
                Path::new(".")
            } else {
                parent
            };
            dirs.insert(0, parent.to_path_buf());
        }
        let local = ModelDirs::new(dirs);
        let model_path = local.resolve(&spec.file).unwrap_or_else(|| {
            // Not found: where `semcell models fetch` would put it.
            self.dirs
                .first()
                .map_or_else(|| spec.file.clone(), |d| d.join(&spec.file))
        });
        let labels_path = local.resolve(&spec.labels);
        let name = spec_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        Ok(ResolvedModel {
            name,
            spec_path: spec_path.to_path_buf(),
            spec,
            model_path,
            labels_path,
        })
    }

    /// Every spec on the path (the first of each name wins), sorted by name, each
    /// resolved or with the error that stopped it.
    pub fn list(&self) -> Vec<(String, Result<ResolvedModel, PerceptionError>)> {
        let mut seen = std::collections::BTreeMap::new();
        for dir in &self.dirs {
            let Ok(entries) = std::fs::read_dir(dir) else {
                continue;
            };
            for path in entries.filter_map(|e| e.ok().map(|e| e.path())) {
                if path.extension().is_some_and(|e| e == "toml") {
                    if let Some(stem) = path.file_stem().map(|s| s.to_string_lossy().into_owned()) {
                        seen.entry(stem).or_insert(path);
                    }
                }
            }
        }
        seen.into_iter()
            .map(|(name, path)| (name, self.load(&path)))
            .collect()
    }
}

/// True when `dir` holds a spec or a model folder (used to skip unrelated `models/`).
fn has_specs_or_models(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut it| {
        it.any(|e| {
            e.ok().is_some_and(|e| {
                let p = e.path();
                p.extension().is_some_and(|x| x == "toml" || x == "onnx") || p.is_dir()
            })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolves_across_directories() {
        let a = tempfile::tempdir().unwrap();
        let b = tempfile::tempdir().unwrap();
        std::fs::write(
            a.path().join("m.toml"),
            "file = \"m/m.onnx\"\nlabels = \"l.txt\"\n[decoder]\nkind = \"ultralytics\"\n",
        )
        .unwrap();
        std::fs::create_dir(b.path().join("m")).unwrap();
        std::fs::write(b.path().join("m/m.onnx"), b"\x08").unwrap();
        std::fs::write(b.path().join("l.txt"), "x\n").unwrap();
        let dirs = ModelDirs::new(vec![a.path().to_path_buf(), b.path().to_path_buf()]);
        let m = dirs.find("m").unwrap();
        assert_eq!(m.model_path, b.path().join("m/m.onnx"));
        assert_eq!(m.labels_path, Some(b.path().join("l.txt")));
        assert!(m.model_present());
        let names: Vec<String> = dirs.list().into_iter().map(|(n, _)| n).collect();
        assert_eq!(names, vec!["m"]);
        let err = dirs.find("nope").unwrap_err().to_string();
        assert!(
            err.contains("nope") && err.contains("semcell models list"),
            "{err}"
        );
    }
}
