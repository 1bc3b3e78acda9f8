//! `.ot`: OctoMap's full tree file (`AbstractOcTree::write` / `read`): every node, depth
//! first, as its data record followed by one byte whose bit `i` says child `i` exists.
//! The record is the `f32` log-odds for `OcTree`, the log-odds plus `r, g, b` bytes for
//! `ColorOcTree` (little-endian, as OctoMap writes on x86 and ARM).
//!
//! Semantic trees are written as `ColorOcTree`. With [`ColorMode::Rgb`] a node's
//! colour is its mean point colour; with [`ColorMode::Labels`] a leaf's colour is the
//! display colour of its dominant label ([`semcell_core::ClassTable::color`]) and the
//! JSON sidecar ([`super::labels`]) maps colours back to labels. Nodes without a colour
//! are written white, OctoMap's "colour not set".

use std::collections::HashMap;
use std::path::Path;

use semcell_core::ClassTable;

use super::bt::Reader;
use super::header::{parse_header, write_header, Header, OT_MAGIC};
use super::OctomapError;
use crate::octree::{Occupancy, Octree, Payload, TREE_DEPTH};
use crate::semantic::{LabelHistogram, SemanticPayload};

/// What the colour of a `ColorOcTree` node means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ColorMode {
    /// The mean colour of the points in the cell.
    #[default]
    Rgb,
    /// The display colour of the cell's dominant label.
    Labels,
}

/// Colour interpretation used while encoding or decoding.
#[derive(Debug, Clone, Default)]
pub struct OtColors {
    /// What colours mean.
    pub mode: ColorMode,
    /// For decoding in [`ColorMode::Labels`]: label id of each label colour.
    pub label_of_color: HashMap<[u8; 3], u16>,
}

/// OctoMap's "no colour" (ColorOcTreeNode::isColorSet is false for white).
pub const UNSET_COLOR: [u8; 3] = [255, 255, 255];

/// A payload that has a `.ot` node record.
pub trait OtRecord: Payload {
    /// Tree type in the header.
    const TREE_TYPE: &'static str;
    /// Bytes per node record.
    const RECORD_BYTES: usize;
    /// Appends the record.
    fn encode(&self, colors: &OtColors, out: &mut Vec<u8>);
    /// Parses a record of [`OtRecord::RECORD_BYTES`] bytes.
    fn decode(record: &[u8], colors: &OtColors) -> Self;
    /// The label a label-coloured file shows for this node (none by default).
    fn label(&self) -> Option<u16> {
        None
    }
}

impl OtRecord for Occupancy {
    const TREE_TYPE: &'static str = "OcTree";
    const RECORD_BYTES: usize = 4;

    fn encode(&self, _: &OtColors, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.log_odds.to_le_bytes());
    }

    fn decode(record: &[u8], _: &OtColors) -> Self {
        Occupancy {
            log_odds: f32::from_le_bytes([record[0], record[1], record[2], record[3]]),
        }
    }
}

impl OtRecord for SemanticPayload {
    const TREE_TYPE: &'static str = "ColorOcTree";
    const RECORD_BYTES: usize = 7;

    fn encode(&self, colors: &OtColors, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.log_odds.to_le_bytes());
        let c = match colors.mode {
            ColorMode::Rgb => self.color(),
            ColorMode::Labels => self.label().map(ClassTable::color),
        };
        out.extend_from_slice(&c.unwrap_or(UNSET_COLOR));
    }

    fn label(&self) -> Option<u16> {
        SemanticPayload::label(self)
    }

    fn decode(record: &[u8], colors: &OtColors) -> Self {
        let log_odds = f32::from_le_bytes([record[0], record[1], record[2], record[3]]);
        let c = [record[4], record[5], record[6]];
        match colors.mode {
            _ if c == UNSET_COLOR => {
                SemanticPayload::new(log_odds, None, LabelHistogram::default())
            }
            ColorMode::Rgb => SemanticPayload::new(log_odds, Some(c), LabelHistogram::default()),
            ColorMode::Labels => {
                let labels = colors
                    .label_of_color
                    .get(&c)
                    .map(|&l| LabelHistogram::from_counts([(l, 1)]))
                    .unwrap_or_default();
                SemanticPayload::new(log_odds, None, labels)
            }
        }
    }
}

/// Serialises `tree` as a `.ot` file. Inner nodes are written as stored (insertion
/// keeps them at the maximum child log-odds, as OctoMap does).
pub fn encode_ot<P: OtRecord>(tree: &Octree<P>, colors: &OtColors) -> Vec<u8> {
    let mut out = Vec::with_capacity(200 + tree.size() * (P::RECORD_BYTES + 1));
    let header = Header {
        id: P::TREE_TYPE.into(),
        size: tree.size(),
        resolution_m: tree.resolution(),
    };
    write_header(&mut out, OT_MAGIC, &header);
    if !tree.is_empty() {
        // Explicit stack: pre-order, children in index order.
        let mut stack = vec![tree.root];
        while let Some(node) = stack.pop() {
            tree.payload(node).encode(colors, &mut out);
            let kids = tree.children(node);
            let mut bits = 0u8;
            for (i, &c) in kids.iter().enumerate() {
                if c != u32::MAX {
                    bits |= 1 << i;
                }
            }
            out.push(bits);
            stack.extend(kids.iter().rev().filter(|&&c| c != u32::MAX));
        }
    }
    out
}

/// Parses a `.ot` file's bytes (`path` is for messages).
pub fn decode_ot<P: OtRecord>(
    bytes: &[u8],
    path: &Path,
    colors: &OtColors,
) -> Result<Octree<P>, OctomapError> {
    let (header, pos) = parse_header(bytes, OT_MAGIC, path)?;
    if header.id != P::TREE_TYPE {
        return Err(OctomapError::TreeType {
            path: path.to_path_buf(),
            expected: P::TREE_TYPE.into(),
            got: header.id,
        });
    }
    let mut tree = Octree::<P>::new(header.resolution_m).map_err(|e| OctomapError::Header {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    if header.size == 0 {
        return Ok(tree);
    }
    let mut r = Reader { bytes, pos, path };
    let (root, _) = tree.ensure_root();
    // Stack of (node, depth); each popped node reads its record and child bits, then
    // its children are pushed in reverse so they are read in index order.
    let mut stack = vec![(root, 0u8)];
    while let Some((node, depth)) = stack.pop() {
        let record = r.take(P::RECORD_BYTES)?;
        *tree.payload_mut(node) = P::decode(record, colors);
        let bits = r.take(1)?[0];
        if bits != 0 && depth >= TREE_DEPTH {
            return Err(OctomapError::Corrupt {
                path: path.to_path_buf(),
                message: "a node below depth 16 has children".into(),
            });
        }
        let mut kids = Vec::new();
        for i in 0..8 {
            if bits & (1 << i) != 0 {
                kids.push(tree.create_child(node, i));
            }
        }
        stack.extend(kids.into_iter().rev().map(|c| (c, depth + 1)));
    }
    if tree.size() != header.size {
        return Err(OctomapError::SizeMismatch {
            path: path.to_path_buf(),
            header: header.size,
            read: tree.size(),
        });
    }
    Ok(tree)
}
