//! `.bt`: OctoMap's binary occupancy tree (`writeBinary` / `readBinary`).
//!
//! Only the maximum-likelihood state survives: every node is written as two bits per
//! child, `01` occupied leaf, `10` free leaf, `11` inner node, `00` unknown, children
//! 0-3 in the first byte and 4-7 in the second (child `i` in bits `2i` and `2i + 1`),
//! depth first. OctoMap's `writeBinary` first converts the tree to maximum likelihood
//! and prunes; the writer does the same on the fly (subtrees whose cells are all
//! occupied, or all free, become one leaf) without modifying the tree. The reader sets
//! leaves to the clamping bounds and inner nodes to their maximum child, as OctoMap's
//! `readBinaryNode` does.

use std::path::Path;

use super::header::{parse_header, write_header, Header, BT_MAGIC};
use super::OctomapError;
use crate::octree::{Occupancy, Octree, Payload};

/// Maximum-likelihood class of a subtree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ml {
    /// Mixed, or a partly unknown subtree: written as an inner node.
    Inner,
    /// Every cell free.
    Free,
    /// Every cell occupied.
    Occupied,
}

/// Serialises `tree` as a `.bt` file (header and node stream).
pub fn encode_bt<P: Payload>(tree: &Octree<P>) -> Vec<u8> {
    let mut classes = vec![Ml::Inner; tree.nodes.len()];
    let mut size = 0;
    if !tree.is_empty() {
        classify(tree, tree.root, &mut classes);
        // The root is always written as an inner node (two bytes for its children).
        size = 1 + count(tree, tree.root, &classes);
    }
    let mut out = Vec::new();
    let header = Header {
        id: "OcTree".into(),
        size,
        resolution_m: tree.resolution(),
    };
    write_header(&mut out, BT_MAGIC, &header);
    if !tree.is_empty() {
        write_node(tree, tree.root, &classes, &mut out);
    }
    out
}

fn classify<P: Payload>(tree: &Octree<P>, node: u32, classes: &mut [Ml]) -> Ml {
    let kids = tree.children(node);
    let class = if !tree.has_children(node) {
        if tree.params().is_occupied(tree.payload(node).log_odds()) {
            Ml::Occupied
        } else {
            Ml::Free
        }
    } else {
        let mut all = None;
        let mut uniform = true;
        for c in kids {
            if c == u32::MAX {
                uniform = false;
                continue;
            }
            let cc = classify(tree, c, classes);
            match (all, cc) {
                (_, Ml::Inner) => uniform = false,
                (None, x) => all = Some(x),
                (Some(a), x) if a != x => uniform = false,
                _ => {}
            }
        }
        match (uniform, all) {
            (true, Some(x)) => x,
            _ => Ml::Inner,
        }
    };
    classes[node as usize] = class;
    class
}

/// Nodes written below `node` (not counting it).
fn count<P: Payload>(tree: &Octree<P>, node: u32, classes: &[Ml]) -> usize {
    tree.children(node)
        .into_iter()
        .filter(|&c| c != u32::MAX)
        .map(|c| {
            if classes[c as usize] == Ml::Inner {
                1 + count(tree, c, classes)
            } else {
                1
            }
        })
        .sum()
}

fn write_node<P: Payload>(tree: &Octree<P>, node: u32, classes: &[Ml], out: &mut Vec<u8>) {
    let kids = tree.children(node);
    let mut bits = [0u8; 2];
    for (i, &c) in kids.iter().enumerate() {
        if c == u32::MAX {
            continue;
        }
        let code = match classes[c as usize] {
            Ml::Occupied => 0b10, // bit 2i = 0, bit 2i + 1 = 1
            Ml::Free => 0b01,     // bit 2i = 1, bit 2i + 1 = 0
            Ml::Inner => 0b11,
        };
        bits[i / 4] |= code << (2 * (i % 4));
    }
    out.extend_from_slice(&bits);
    for c in kids {
        if c != u32::MAX && classes[c as usize] == Ml::Inner {
            write_node(tree, c, classes, out);
        }
    }
}

/// Parses a `.bt` file's bytes (`path` is for messages).
pub fn decode_bt(bytes: &[u8], path: &Path) -> Result<Octree<Occupancy>, OctomapError> {
    let (header, pos) = parse_header(bytes, BT_MAGIC, path)?;
    if header.id != "OcTree" {
        return Err(OctomapError::TreeType {
            path: path.to_path_buf(),
            expected: "OcTree".into(),
            got: header.id,
        });
    }
    let mut tree =
        Octree::<Occupancy>::new(header.resolution_m).map_err(|e| OctomapError::Header {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
    if header.size == 0 {
        return Ok(tree);
    }
    let (root, _) = tree.ensure_root();
    let mut reader = Reader { bytes, pos, path };
    read_node(&mut tree, root, 0, &mut reader)?;
    if tree.has_children(root) {
        tree.summarize_node(root);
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

/// A cursor over the node stream.
pub(super) struct Reader<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) pos: usize,
    pub(super) path: &'a Path,
}

impl Reader<'_> {
    pub(super) fn take(&mut self, n: usize) -> Result<&[u8], OctomapError> {
        if self.pos + n > self.bytes.len() {
            return Err(OctomapError::Corrupt {
                path: self.path.to_path_buf(),
                message: format!("node stream ends early at byte {}", self.bytes.len()),
            });
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
}

fn read_node(
    tree: &mut Octree<Occupancy>,
    node: u32,
    depth: u8,
    r: &mut Reader<'_>,
) -> Result<(), OctomapError> {
    if depth >= crate::octree::TREE_DEPTH {
        return Err(OctomapError::Corrupt {
            path: r.path.to_path_buf(),
            message: "a node below depth 16 has children".into(),
        });
    }
    let b = r.take(2)?;
    let bits = u16::from_le_bytes([b[0], b[1]]);
    let (lo, hi) = (tree.params().clamp_min, tree.params().clamp_max);
    let mut inner = Vec::new();
    for i in 0..8 {
        let code = (bits >> (2 * i)) & 0b11;
        let log_odds = match code {
            0b01 => lo,
            0b10 => hi,
            0b11 => f32::NAN,
            _ => continue,
        };
        let c = tree.create_child_with(node, i, Occupancy { log_odds });
        if code == 0b11 {
            inner.push(c);
        }
    }
    for c in inner {
        read_node(tree, c, depth + 1, r)?;
        tree.summarize_node(c);
    }
    Ok(())
}
