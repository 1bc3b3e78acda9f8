//! Loading and saving ontology files. Saves are atomic: the new content goes to a
//! temporary file in the same directory, which is then renamed over the old one, so a
//! reader sees either the old file or the new one, never half of it.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::{Ontology, OntologyError};

/// The ontology's file name inside a cell directory.
pub const CELL_FILE_NAME: &str = "ontology.json";

/// The ontology file of the cell directory `cell_dir`: `cell_dir/ontology.json`.
pub fn cell_file(cell_dir: impl AsRef<Path>) -> PathBuf {
    cell_dir.as_ref().join(CELL_FILE_NAME)
}

impl Ontology {
    /// Reads and validates the ontology file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, OntologyError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| OntologyError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json_str(&text).map_err(|problem| OntologyError::Invalid {
            path: path.to_path_buf(),
            problem,
        })
    }

    /// Like [`Ontology::load`], but a file that does not exist yet is an empty ontology
    /// (so that the first `set` creates it).
    pub fn load_or_empty(path: impl AsRef<Path>) -> Result<Self, OntologyError> {
        let path = path.as_ref();
        match std::fs::metadata(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                tracing::debug!(?path, "no ontology file yet; starting empty");
                Ok(Self::new())
            }
            _ => Self::load(path),
        }
    }

    /// Writes the ontology to `path` atomically (temporary file, then rename), creating
    /// the parent directory when needed.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), OntologyError> {
        let path = path.as_ref();
        let err = |source| OntologyError::Write {
            path: path.to_path_buf(),
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| err(semcell_io::IoError::os(dir, e)))?;
        }
        let text = self.to_json_string();
        semcell_io::atomic_write(path, |w| w.write_all(text.as_bytes())).map_err(err)?;
        tracing::info!(?path, relations = self.len(), "ontology saved");
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Relation;

    #[test]
    fn save_load_and_bad_file_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let path = cell_file(dir.path().join("cell"));
        assert!(Ontology::load_or_empty(&path).unwrap().is_empty());
        let mut o = Ontology::new();
        o.set(Relation::new("cup", "dining table", "drinking").unwrap());
        o.save(&path).unwrap();
        assert_eq!(Ontology::load(&path).unwrap(), o);
        let leftovers: Vec<_> = std::fs::read_dir(path.parent().unwrap())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers, [CELL_FILE_NAME], "no temporary file left behind");

        std::fs::write(&path, "{\"ontologies\": [").unwrap();
        let err = Ontology::load_or_empty(&path).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("ontology.json") && msg.contains("not valid JSON"),
            "{msg}"
        );
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "{\"ontologies\": ["
        );
    }
}
