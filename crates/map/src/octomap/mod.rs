//! OctoMap's files, readable by OctoMap itself (`octovis`, `convert_octree`,
//! `compare_octrees`, pyoctomap, ROS `octomap_server`):
//!
//! - [`write_bt`] / [`read_bt`]: `.bt`, the compact maximum-likelihood occupancy tree;
//! - [`write_ot`] / [`read_ot`]: `.ot`, every node with its full log-odds (`OcTree`
//!   for [`Occupancy`], `ColorOcTree` for [`SemanticPayload`]);
//! - [`write_semantic_ot`] / [`read_semantic_ot`]: `.ot` whose colours are labels,
//!   with the `<file>.labels.json` sidecar mapping colour to label id and name.
//!
//! Files are written to a temporary file in the same folder and renamed, so a reader
//! never sees half a file. The formats follow OctoMap 1.9/1.10 (`AbstractOcTree::write`,
//! `OccupancyOcTreeBase::writeBinaryNode`, `ColorOcTreeNode::writeData`).

pub mod bt;
pub mod header;
pub mod labels;
pub mod ot;

use std::path::{Path, PathBuf};

use semcell_core::ClassTable;

pub use bt::{decode_bt, encode_bt};
pub use labels::{sidecar_path, LabelEntry, LabelSidecar};
pub use ot::{decode_ot, encode_ot, ColorMode, OtColors, OtRecord};

use crate::octree::{Occupancy, Octree, Payload};
use crate::semantic::{SemanticOctree, SemanticPayload};

/// Errors reading or writing OctoMap files.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OctomapError {
    /// The file could not be read or written.
    #[error("{path:?}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The text header is malformed.
    #[error("{path:?}: bad OctoMap header: {message}")]
    Header {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The file holds another tree type than the reader handles.
    #[error("{path:?}: tree type {got:?}, expected {expected:?}")]
    TreeType {
        /// The file.
        path: PathBuf,
        /// The type the reader handles.
        expected: String,
        /// The type in the header.
        got: String,
    },
    /// The node stream is truncated or inconsistent.
    #[error("{path:?}: corrupt node stream: {message}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The header's node count differs from the nodes read.
    #[error("{path:?}: header says {header} nodes, the stream holds {read}")]
    SizeMismatch {
        /// The file.
        path: PathBuf,
        /// Count in the header.
        header: usize,
        /// Nodes read.
        read: usize,
    },
    /// Writing the file failed (nothing was left half-written).
    #[error(transparent)]
    Write(semcell_io::IoError),
    /// The label sidecar is malformed.
    #[error("{path:?}: bad label sidecar: {message}")]
    Sidecar {
        /// The sidecar file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Two labels in the tree have the same display colour, so a label-coloured `.ot`
    /// could not tell them apart.
    #[error("{path:?}: labels {a} and {b} have the same display colour {color:?}")]
    LabelColors {
        /// The file being written.
        path: PathBuf,
        /// First label.
        a: u16,
        /// Second label.
        b: u16,
        /// Their colour.
        color: [u8; 3],
    },
}

fn read_file(path: &Path) -> Result<Vec<u8>, OctomapError> {
    std::fs::read(path).map_err(|source| OctomapError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes `bytes` to `path` atomically (temporary file in the same folder, renamed).
fn write_file(path: &Path, bytes: &[u8]) -> Result<(), OctomapError> {
    semcell_io::atomic_write(path, |w| std::io::Write::write_all(w, bytes))
        .map_err(OctomapError::Write)
}

/// Writes `tree` as a `.bt` file (maximum likelihood, pruned).
pub fn write_bt<P: Payload>(tree: &Octree<P>, path: impl AsRef<Path>) -> Result<(), OctomapError> {
    write_file(path.as_ref(), &encode_bt(tree))
}

/// Reads a `.bt` file.
pub fn read_bt(path: impl AsRef<Path>) -> Result<Octree<Occupancy>, OctomapError> {
    let path = path.as_ref();
    decode_bt(&read_file(path)?, path)
}

/// Writes `tree` as a `.ot` file; a semantic tree is written with its mean colours.
pub fn write_ot<P: OtRecord>(tree: &Octree<P>, path: impl AsRef<Path>) -> Result<(), OctomapError> {
    write_file(path.as_ref(), &encode_ot(tree, &OtColors::default()))
}

/// Reads a `.ot` file of the payload's tree type (colours as mean colours).
pub fn read_ot<P: OtRecord>(path: impl AsRef<Path>) -> Result<Octree<P>, OctomapError> {
    let path = path.as_ref();
    decode_ot(&read_file(path)?, path, &OtColors::default())
}

/// Writes a semantic (or fused) tree as a `ColorOcTree` `.ot`. With
/// [`ColorMode::Labels`] the colours are the dominant labels' and the sidecar
/// `<path>.labels.json` is written (names from `classes`); returns the sidecar path then.
pub fn write_semantic_ot<P: OtRecord>(
    tree: &Octree<P>,
    path: impl AsRef<Path>,
    mode: ColorMode,
    classes: Option<&ClassTable>,
) -> Result<Option<PathBuf>, OctomapError> {
    let path = path.as_ref();
    let colors = OtColors {
        mode,
        ..Default::default()
    };
    let sidecar = if mode == ColorMode::Labels {
        let ids: std::collections::BTreeSet<u16> = tree
            .leaves()
            .filter_map(|l| OtRecord::label(l.payload))
            .collect();
        let mut by_color = std::collections::HashMap::new();
        for &id in &ids {
            if let Some(other) = by_color.insert(ClassTable::color(id), id) {
                return Err(OctomapError::LabelColors {
                    path: path.to_path_buf(),
                    a: other,
                    b: id,
                    color: ClassTable::color(id),
                });
            }
        }
        Some(LabelSidecar::new(path, ids, classes))
    } else {
        None
    };
    write_file(path, &encode_ot(tree, &colors))?;
    match sidecar {
        Some(s) => {
            let side = sidecar_path(path);
            let json = serde_json::to_string_pretty(&s).unwrap_or_default();
            write_file(&side, json.as_bytes())?;
            Ok(Some(side))
        }
        None => Ok(None),
    }
}

/// Reads a `ColorOcTree` `.ot` into a semantic tree. When `<path>.labels.json` exists
/// the colours are read as labels (each labelled leaf gets a histogram of one count
/// for its label, the file keeps no counts) and the sidecar is returned; otherwise as
/// mean colours.
pub fn read_semantic_ot(
    path: impl AsRef<Path>,
) -> Result<(SemanticOctree, Option<LabelSidecar>), OctomapError> {
    let path = path.as_ref();
    let side = sidecar_path(path);
    let sidecar = if side.exists() {
        let text = String::from_utf8(read_file(&side)?).map_err(|_| OctomapError::Sidecar {
            path: side.clone(),
            message: "not UTF-8".into(),
        })?;
        Some(LabelSidecar::from_json(&text, &side)?)
    } else {
        None
    };
    let colors = match &sidecar {
        Some(s) => OtColors {
            mode: ColorMode::Labels,
            label_of_color: s.label_of_color(),
        },
        None => OtColors::default(),
    };
    let tree = decode_ot::<SemanticPayload>(&read_file(path)?, path, &colors)?;
    Ok((tree, sidecar))
}
