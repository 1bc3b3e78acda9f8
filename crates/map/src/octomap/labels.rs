//! The JSON sidecar of a label-coloured `.ot` file, `<file>.labels.json`: which colour
//! stands for which label id and name, so any OctoMap viewer shows the labels and
//! semcell can read them back.
//!
//! ```json
//! {"format": "semcell-octree-labels", "version": 1, "tree": "shelf.ot",
//!  "labels": [{"id": 1, "name": "table", "color": [242, 96, 61]}]}
//! ```

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use semcell_core::ClassTable;
use serde::{Deserialize, Serialize};

use super::OctomapError;

/// Value of the `format` field.
pub const SIDECAR_FORMAT: &str = "semcell-octree-labels";

/// One label entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelEntry {
    /// Class id as stored in label images, clouds and the octree.
    pub id: u16,
    /// Class name, when the class table knows it.
    pub name: Option<String>,
    /// The colour the `.ot` file uses for this label.
    pub color: [u8; 3],
}

/// The sidecar document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelSidecar {
    /// Always [`SIDECAR_FORMAT`].
    pub format: String,
    /// Format version (1).
    pub version: u32,
    /// File name of the tree this sidecar describes.
    pub tree: String,
    /// The labels present in the tree, by id.
    pub labels: Vec<LabelEntry>,
}

impl LabelSidecar {
    /// The sidecar for `ids` (the labels present), named from `classes`.
    pub fn new(
        tree_file: &Path,
        ids: impl IntoIterator<Item = u16>,
        classes: Option<&ClassTable>,
    ) -> Self {
        let mut ids: Vec<u16> = ids.into_iter().collect();
        ids.sort_unstable();
        ids.dedup();
        Self {
            format: SIDECAR_FORMAT.into(),
            version: 1,
            tree: tree_file
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            labels: ids
                .into_iter()
                .map(|id| LabelEntry {
                    id,
                    name: classes.and_then(|c| c.name(id)).map(str::to_string),
                    color: ClassTable::color(id),
                })
                .collect(),
        }
    }

    /// Colour to label id.
    pub fn label_of_color(&self) -> HashMap<[u8; 3], u16> {
        self.labels.iter().map(|e| (e.color, e.id)).collect()
    }

    /// Parses and checks a sidecar (`path` for messages).
    pub fn from_json(text: &str, path: &Path) -> Result<Self, OctomapError> {
        let bad = |message: String| OctomapError::Sidecar {
            path: path.to_path_buf(),
            message,
        };
        let s: LabelSidecar = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        if s.format != SIDECAR_FORMAT {
            return Err(bad(format!(
                "format is {:?}, expected {SIDECAR_FORMAT:?}",
                s.format
            )));
        }
        if s.version != 1 {
            return Err(bad(format!(
                "version {} is not supported (1 is)",
                s.version
            )));
        }
        let mut seen = HashMap::new();
        for e in &s.labels {
            if let Some(other) = seen.insert(e.color, e.id) {
                return Err(bad(format!(
                    "labels {other} and {} share colour {:?}",
                    e.id, e.color
                )));
            }
        }
        Ok(s)
    }
}

/// `<tree>.labels.json` next to `tree`.
pub fn sidecar_path(tree: &Path) -> PathBuf {
    let mut name = tree
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(".labels.json");
    tree.with_file_name(name)
}
