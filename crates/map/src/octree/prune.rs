//! Whole-tree maintenance: pruning (OctoMap `prune`), inner-node refresh (OctoMap
//! `updateInnerOccupancy`) and node counting.
//!
//! Insertion already prunes and refreshes every node it touches
//! ([`super::update`]); these passes are for trees built by other means (files, direct
//! payload edits).

use super::payload::Payload;
use super::tree::{Octree, NONE};

impl<P: Payload> Octree<P> {
    /// Prunes bottom-up until no node can be pruned: every node whose eight children
    /// are identical leaves (in the payload's sense) becomes a leaf.
    pub fn prune(&mut self) {
        if self.root != NONE {
            self.prune_recurs(self.root);
        }
    }

    fn prune_recurs(&mut self, node: u32) {
        for c in self.children(node) {
            if c != NONE && self.has_children(c) {
                self.prune_recurs(c);
            }
        }
        self.prune_node(node);
    }

    /// Recomputes every inner node's summary from its children, bottom-up.
    pub fn update_inner(&mut self) {
        if self.root != NONE {
            self.update_inner_recurs(self.root);
        }
    }

    fn update_inner_recurs(&mut self, node: u32) {
        if !self.has_children(node) {
            return;
        }
        for c in self.children(node) {
            if c != NONE {
                self.update_inner_recurs(c);
            }
        }
        self.summarize_node(node);
    }

    /// Counts the nodes by walking the tree (OctoMap `calcNumNodes`); equals
    /// [`Octree::size`] unless the arena is corrupt.
    pub fn count_nodes(&self) -> usize {
        if self.root == NONE {
            return 0;
        }
        let mut stack = vec![self.root];
        let mut n = 0;
        while let Some(node) = stack.pop() {
            n += 1;
            stack.extend(self.children(node).into_iter().filter(|&c| c != NONE));
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use crate::octree::{OcTreeKey, Occupancy, Octree};

    #[test]
    fn eight_equal_siblings_prune_to_their_parent() {
        let mut t = Octree::<Occupancy>::new(0.1).unwrap();
        // The 8 cells of one depth-15 node: keys 2k and 2k+1 on each axis.
        for i in 0..8u16 {
            let k = OcTreeKey::new(100 + (i & 1), 200 + ((i >> 1) & 1), 300 + ((i >> 2) & 1));
            t.update_key(k, true);
        }
        // After the 8th update the depth-15 node is a leaf: 16 nodes on the path (root
        // to depth 15), not 16 + 8.
        assert_eq!(t.size(), 16);
        assert_eq!(t.count_nodes(), 16);
        let (p, depth) = t.search_key(OcTreeKey::new(101, 201, 301)).unwrap();
        assert_eq!(depth, 15);
        assert_eq!(p.log_odds, t.params().hit);
        // A different update to one cell expands the node again.
        t.update_key(OcTreeKey::new(100, 200, 300), true);
        assert_eq!(t.size(), 24);
        let (p, depth) = t.search_key(OcTreeKey::new(100, 200, 300)).unwrap();
        assert_eq!(depth, 16);
        assert_eq!(p.log_odds, 2.0 * t.params().hit);
        let (p, _) = t.search_key(OcTreeKey::new(101, 201, 301)).unwrap();
        assert_eq!(p.log_odds, t.params().hit);
    }

    #[test]
    fn seven_siblings_do_not_prune() {
        let mut t = Octree::<Occupancy>::new(0.1).unwrap();
        for i in 0..7u16 {
            let k = OcTreeKey::new(100 + (i & 1), 200 + ((i >> 1) & 1), 300 + ((i >> 2) & 1));
            t.update_key(k, false);
        }
        assert_eq!(t.size(), 16 + 7);
        t.prune();
        assert_eq!(t.size(), 16 + 7);
        assert!(t.search_key(OcTreeKey::new(101, 201, 301)).is_none());
    }
}
