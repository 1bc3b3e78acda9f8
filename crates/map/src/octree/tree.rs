//! The octree storage: a flat arena of nodes with 32-bit child links, generic over the
//! node [`Payload`].
//!
//! A node holds its payload and the index of its child block (eight node indices, or
//! none). Nodes and blocks freed by pruning go to free lists and are reused, so a long
//! mapping run does not grow the arena beyond its peak size. The structure mirrors
//! OctoMap's (a node exists only where something was measured; a leaf above the finest
//! level is a pruned node standing for all cells below it), so the tree can be written
//! node for node as OctoMap's `.bt` and `.ot` files.

use super::key::{KeyCoder, OcTreeKey, TREE_DEPTH};
use super::params::{OccupancyConfig, OccupancyParams};
use super::payload::Payload;
use super::OctreeError;

/// "No node" / "no children" in the arena.
pub(crate) const NONE: u32 = u32::MAX;

/// One node: payload and child block index.
#[derive(Debug, Clone)]
pub(crate) struct Node<P> {
    pub(crate) payload: P,
    pub(crate) children: u32,
}

/// An occupancy octree of depth 16 with OctoMap's semantics, storing `P` per node.
///
/// # Coordinate system
/// Cells are axis-aligned in the map's frame (the world frame for posed data); see
/// [`super::key`] for the key layout.
///
/// # Units
/// Resolution and coordinates in metres.
#[derive(Debug, Clone)]
pub struct Octree<P: Payload> {
    coder: KeyCoder,
    params: OccupancyParams,
    config: OccupancyConfig,
    pub(crate) nodes: Vec<Node<P>>,
    pub(crate) blocks: Vec<[u32; 8]>,
    free_nodes: Vec<u32>,
    free_blocks: Vec<u32>,
    pub(crate) root: u32,
    size: usize,
}

impl<P: Payload> Octree<P> {
    /// An empty tree with leaves of `resolution_m` metres and OctoMap's default sensor
    /// model.
    pub fn new(resolution_m: f64) -> Result<Self, OctreeError> {
        Self::with_config(resolution_m, OccupancyConfig::default())
    }

    /// An empty tree with the given sensor model.
    pub fn with_config(resolution_m: f64, config: OccupancyConfig) -> Result<Self, OctreeError> {
        if !(resolution_m.is_finite() && resolution_m > 0.0) {
            return Err(OctreeError::Resolution { resolution_m });
        }
        config.validate().map_err(OctreeError::Config)?;
        Ok(Self {
            coder: KeyCoder::new(resolution_m),
            params: config.log_odds(),
            config,
            nodes: Vec::new(),
            blocks: Vec::new(),
            free_nodes: Vec::new(),
            free_blocks: Vec::new(),
            root: NONE,
            size: 0,
        })
    }

    /// Leaf edge length, metres.
    #[inline]
    pub fn resolution(&self) -> f64 {
        self.coder.resolution()
    }

    /// Coordinate/key conversion for this resolution.
    #[inline]
    pub fn coder(&self) -> &KeyCoder {
        &self.coder
    }

    /// The sensor model in log-odds.
    #[inline]
    pub fn params(&self) -> &OccupancyParams {
        &self.params
    }

    /// The sensor model as probabilities.
    #[inline]
    pub fn config(&self) -> &OccupancyConfig {
        &self.config
    }

    /// Number of nodes (inner nodes and leaves), OctoMap `size()`.
    #[inline]
    pub fn size(&self) -> usize {
        self.size
    }

    /// True when nothing was ever inserted.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.root == NONE
    }

    /// Removes every node.
    pub fn clear(&mut self) {
        self.nodes.clear();
        self.blocks.clear();
        self.free_nodes.clear();
        self.free_blocks.clear();
        self.root = NONE;
        self.size = 0;
    }

    /// Bytes held by the tree: arena capacity plus what payloads keep on the heap.
    pub fn memory_usage(&self) -> usize {
        let heap: usize = self.nodes.iter().map(|n| n.payload.heap_bytes()).sum();
        std::mem::size_of::<Self>()
            + self.nodes.capacity() * std::mem::size_of::<Node<P>>()
            + self.blocks.capacity() * std::mem::size_of::<[u32; 8]>()
            + (self.free_nodes.capacity() + self.free_blocks.capacity()) * 4
            + heap
    }

    // --- arena -------------------------------------------------------------------

    pub(crate) fn alloc_node(&mut self, payload: P) -> u32 {
        self.size += 1;
        let node = Node {
            payload,
            children: NONE,
        };
        if let Some(i) = self.free_nodes.pop() {
            self.nodes[i as usize] = node;
            i
        } else {
            self.nodes.push(node);
            (self.nodes.len() - 1) as u32
        }
    }

    fn free_node(&mut self, i: u32) {
        self.size -= 1;
        self.nodes[i as usize].payload = P::default();
        self.free_nodes.push(i);
    }

    fn alloc_block(&mut self) -> u32 {
        if let Some(b) = self.free_blocks.pop() {
            self.blocks[b as usize] = [NONE; 8];
            b
        } else {
            self.blocks.push([NONE; 8]);
            (self.blocks.len() - 1) as u32
        }
    }

    /// The root, creating it when the tree is empty; the flag tells whether it is new.
    pub(crate) fn ensure_root(&mut self) -> (u32, bool) {
        if self.root == NONE {
            self.root = self.alloc_node(P::default());
            (self.root, true)
        } else {
            (self.root, false)
        }
    }

    /// Child `i` of `node`, if it exists.
    #[inline]
    pub(crate) fn child(&self, node: u32, i: usize) -> Option<u32> {
        let b = self.nodes[node as usize].children;
        if b == NONE {
            return None;
        }
        let c = self.blocks[b as usize][i];
        (c != NONE).then_some(c)
    }

    /// All eight child slots of `node` (`NONE` where absent).
    #[inline]
    pub(crate) fn children(&self, node: u32) -> [u32; 8] {
        let b = self.nodes[node as usize].children;
        if b == NONE {
            [NONE; 8]
        } else {
            self.blocks[b as usize]
        }
    }

    /// True when `node` has at least one child (OctoMap `nodeHasChildren`).
    #[inline]
    pub(crate) fn has_children(&self, node: u32) -> bool {
        self.nodes[node as usize].children != NONE
    }

    /// Payload of a node.
    #[inline]
    pub(crate) fn payload(&self, node: u32) -> &P {
        &self.nodes[node as usize].payload
    }

    /// Mutable payload of a node.
    #[inline]
    pub(crate) fn payload_mut(&mut self, node: u32) -> &mut P {
        &mut self.nodes[node as usize].payload
    }

    /// Creates child `i` of `node` with a default payload (OctoMap `createNodeChild`).
    pub(crate) fn create_child(&mut self, node: u32, i: usize) -> u32 {
        let mut b = self.nodes[node as usize].children;
        if b == NONE {
            b = self.alloc_block();
            self.nodes[node as usize].children = b;
        }
        let c = self.alloc_node(P::default());
        self.blocks[b as usize][i] = c;
        c
    }

    /// Creates child `i` with the given payload (file readers).
    pub(crate) fn create_child_with(&mut self, node: u32, i: usize, payload: P) -> u32 {
        let c = self.create_child(node, i);
        self.nodes[c as usize].payload = payload;
        c
    }

    /// Gives a childless node eight children carrying its payload (OctoMap
    /// `expandNode`).
    pub(crate) fn expand_node(&mut self, node: u32) {
        debug_assert!(!self.has_children(node));
        let child = self.payload(node).expanded();
        let b = self.alloc_block();
        self.nodes[node as usize].children = b;
        for i in 0..8 {
            let c = self.alloc_node(child.clone());
            self.blocks[b as usize][i] = c;
        }
    }

    /// Replaces eight identical leaf children by their parent (OctoMap `pruneNode`);
    /// returns whether it did.
    pub(crate) fn prune_node(&mut self, node: u32) -> bool {
        let b = self.nodes[node as usize].children;
        if b == NONE {
            return false;
        }
        let kids = self.blocks[b as usize];
        if kids.iter().any(|&c| c == NONE || self.has_children(c)) {
            return false;
        }
        let refs: [&P; 8] = kids.map(|c| &self.nodes[c as usize].payload);
        if !P::collapsible(&refs, &self.params) {
            return false;
        }
        let merged = P::pruned(&refs, &self.params);
        self.nodes[node as usize].payload = merged;
        self.nodes[node as usize].children = NONE;
        for c in kids {
            self.free_node(c);
        }
        self.free_blocks.push(b);
        true
    }

    /// Sets an inner node's payload from its children (OctoMap
    /// `updateOccupancyChildren`).
    pub(crate) fn summarize_node(&mut self, node: u32) {
        let kids = self.children(node);
        let refs: [Option<&P>; 8] =
            kids.map(|c| (c != NONE).then(|| &self.nodes[c as usize].payload));
        let summary = P::summarize(&refs);
        self.nodes[node as usize].payload = summary;
    }

    /// Prunes `node` if possible, else refreshes its summary: what OctoMap does on the
    /// way back up after each update.
    #[inline]
    pub(crate) fn finish_node(&mut self, node: u32) {
        if self.has_children(node) && !self.prune_node(node) {
            self.summarize_node(node);
        }
    }

    /// The deepest existing node on the path to `key` and its depth: a leaf at depth 16
    /// or a pruned node above it; `None` in unknown space (OctoMap `search(key)`).
    pub fn search_key(&self, key: OcTreeKey) -> Option<(&P, u8)> {
        let (n, d) = self.search_node(key)?;
        Some((self.payload(n), d))
    }

    pub(crate) fn search_node(&self, key: OcTreeKey) -> Option<(u32, u8)> {
        if self.root == NONE {
            return None;
        }
        let mut node = self.root;
        for depth in 0..TREE_DEPTH {
            match self.child(node, key.child_index(depth)) {
                Some(c) => node = c,
                None if !self.has_children(node) => return Some((node, depth)),
                None => return None,
            }
        }
        Some((node, TREE_DEPTH))
    }
}
