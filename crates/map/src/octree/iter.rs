//! Leaf iteration, over the whole tree or an axis-aligned box (OctoMap's
//! `leaf_iterator` and `leaf_bbx_iterator`).

use semcell_core::glam::DVec3;
use semcell_core::Aabb;

use super::key::{KeyCoder, OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};
use super::payload::Payload;
use super::tree::{Octree, NONE};

/// A leaf: a cell at the finest level (depth 16) or a pruned node standing for all the
/// cells below it.
///
/// # Units
/// `center` and `size_m` in metres, in the map's frame.
#[derive(Debug, Clone, Copy)]
pub struct Leaf<'a, P> {
    /// Minimum-corner key of the leaf (the key of its first finest-level cell).
    pub key: OcTreeKey,
    /// Depth: 16 for a finest-level cell, less for a pruned node.
    pub depth: u8,
    /// Centre of the leaf.
    pub center: DVec3,
    /// Edge length of the leaf.
    pub size_m: f64,
    /// The leaf's data.
    pub payload: &'a P,
}

impl<P> Leaf<'_, P> {
    /// Number of finest-level cells along one edge (`2^(16 - depth)`).
    #[inline]
    pub fn cells_per_edge(&self) -> u32 {
        1 << (TREE_DEPTH - self.depth)
    }
}

/// Depth-first iterator over leaves (children in index order), optionally restricted
/// to those overlapping a key box.
pub struct Leaves<'a, P: Payload> {
    tree: &'a Octree<P>,
    coder: KeyCoder,
    stack: Vec<(u32, OcTreeKey, u8)>,
    bounds: Option<([u16; 3], [u16; 3])>,
}

impl<'a, P: Payload> Iterator for Leaves<'a, P> {
    type Item = Leaf<'a, P>;

    fn next(&mut self) -> Option<Self::Item> {
        while let Some((node, key, depth)) = self.stack.pop() {
            if !self.tree.has_children(node) {
                return Some(make_leaf(&self.coder, self.tree.payload(node), key, depth));
            }
            let half = 1u16 << (TREE_DEPTH - depth - 1);
            let kids = self.tree.children(node);
            for i in (0..8).rev() {
                let c = kids[i];
                if c == NONE {
                    continue;
                }
                let ck = OcTreeKey([
                    key.0[0] + if i & 1 != 0 { half } else { 0 },
                    key.0[1] + if i & 2 != 0 { half } else { 0 },
                    key.0[2] + if i & 4 != 0 { half } else { 0 },
                ]);
                if let Some((lo, hi)) = self.bounds {
                    let last = (half - 1) as u32;
                    let overlaps = (0..3).all(|a| {
                        ck.0[a] as u32 <= hi[a] as u32 && ck.0[a] as u32 + last >= lo[a] as u32
                    });
                    if !overlaps {
                        continue;
                    }
                }
                self.stack.push((c, ck, depth + 1));
            }
        }
        None
    }
}

fn make_leaf<'a, P>(coder: &KeyCoder, payload: &'a P, key: OcTreeKey, depth: u8) -> Leaf<'a, P> {
    let size_m = coder.node_size(depth);
    let half_cells = if depth >= TREE_DEPTH {
        0.5
    } else {
        (1u32 << (TREE_DEPTH - depth - 1)) as f64
    };
    // The centre as in OctoMap keyToCoord(key, depth): (corner - 32768 + half) * res.
    let c = key
        .0
        .map(|k| (k as f64 - TREE_MAX_VAL as f64 + half_cells) * coder.resolution());
    Leaf {
        key,
        depth,
        center: DVec3::from_array(c),
        size_m,
        payload,
    }
}

impl<P: Payload> Octree<P> {
    /// All leaves, depth first.
    pub fn leaves(&self) -> Leaves<'_, P> {
        let stack = if self.root == NONE {
            Vec::new()
        } else {
            vec![(self.root, OcTreeKey([0; 3]), 0)]
        };
        Leaves {
            tree: self,
            coder: *self.coder(),
            stack,
            bounds: None,
        }
    }

    /// Leaves that overlap the box (a pruned leaf counts when any of its cells lies in
    /// the box). Parts of the box outside the tree's range are ignored.
    pub fn leaves_in_box(&self, aabb: &Aabb) -> Leaves<'_, P> {
        let mut it = self.leaves();
        let coder = *self.coder();
        // The key formula of `KeyCoder` (times 1 / resolution, as OctoMap), unclamped.
        let factor = 1.0 / coder.resolution();
        let scaled = |c: f64| (c * factor).floor() + TREE_MAX_VAL as f64;
        let top = (2 * TREE_MAX_VAL - 1) as f64;
        let (lo_f, hi_f) = (
            aabb.min.to_array().map(scaled),
            aabb.max.to_array().map(scaled),
        );
        if aabb.is_empty() || (0..3).any(|a| hi_f[a] < 0.0 || lo_f[a] > top) {
            it.stack.clear();
            return it;
        }
        let lo = lo_f.map(|v| v.clamp(0.0, top) as u16);
        let hi = hi_f.map(|v| v.clamp(0.0, top) as u16);
        it.bounds = Some((lo, hi));
        it
    }

    /// Number of leaves (OctoMap `getNumLeafNodes`).
    pub fn leaf_count(&self) -> usize {
        self.leaves().count()
    }

    /// Number of occupied leaves.
    pub fn occupied_leaf_count(&self) -> usize {
        let params = *self.params();
        self.leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds()))
            .count()
    }

    /// Box around all known space (every leaf, free or occupied); empty for an empty
    /// tree (OctoMap `getMetricMin/Max`).
    pub fn bounds(&self) -> Aabb {
        let mut b = Aabb::EMPTY;
        for l in self.leaves() {
            let h = DVec3::splat(l.size_m * 0.5);
            b.grow(l.center - h);
            b.grow(l.center + h);
        }
        b
    }
}
