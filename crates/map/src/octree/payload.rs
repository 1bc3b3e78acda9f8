//! What a node stores: the [`Payload`] trait (occupancy log-odds plus whatever a map
//! kind adds) and the plain occupancy payload [`Occupancy`] (OctoMap's `OcTreeNode`).
//!
//! A new kind of map cell is a payload type plus an integrator (Voxblox's
//! `Layer<VoxelType>` vs its integrators); the storage in [`super::Octree`] never
//! looks inside a payload except through this trait.

use super::params::OccupancyParams;

/// Attributes one scan contributes to a cell it hits, besides "occupied": e.g. the sum
/// of the colours and the label counts of the points that fell into the cell.
pub trait Hit: Default + Clone + Send + Sync {
    /// Adds one measured point with its colour and label (either may be absent).
    fn add_point(&mut self, color: Option<[u8; 3]>, label: Option<u16>);
    /// Adds one measured point whose label carries a weight (the perceiver's score);
    /// payloads that keep no weights count it as [`Hit::add_point`] does.
    fn add_weighted_point(&mut self, color: Option<[u8; 3]>, label: Option<u16>, _weight: f32) {
        self.add_point(color, label);
    }
    /// Adds all points of `other`.
    fn merge(&mut self, other: &Self);
    /// True when integrating this hit would change nothing but the occupancy, so
    /// OctoMap's early abort (cell already clamped) applies.
    fn is_empty(&self) -> bool;
}

/// Occupancy-only maps carry no hit attributes.
impl Hit for () {
    #[inline]
    fn add_point(&mut self, _color: Option<[u8; 3]>, _label: Option<u16>) {}
    #[inline]
    fn merge(&mut self, _other: &Self) {}
    #[inline]
    fn is_empty(&self) -> bool {
        true
    }
}

/// The data of one octree node.
///
/// Every payload carries an occupancy log-odds (OctoMap semantics); the rest is up to
/// the payload. Leaves hold measurements; inner nodes hold a summary of their children
/// ([`Payload::summarize`]); a pruned node is a leaf standing for 8^k identical cells.
pub trait Payload: Clone + Default + Send + Sync {
    /// What one scan adds to a hit cell besides occupancy.
    type Hit: Hit;

    /// Occupancy log-odds (0 = unknown prior, 0.5 probability).
    fn log_odds(&self) -> f32;

    /// Sets the occupancy log-odds.
    fn set_log_odds(&mut self, log_odds: f32);

    /// Integrates the non-occupancy attributes of one scan's hit.
    fn integrate_hit(&mut self, hit: &Self::Hit);

    /// True when eight leaf children may be replaced by one node without losing what
    /// the payload promises to keep (OctoMap `isNodeCollapsible`: equal log-odds).
    fn collapsible(children: &[&Self; 8], params: &OccupancyParams) -> bool;

    /// The payload of the node that replaces eight collapsible children (OctoMap
    /// `pruneNode`: a copy of the first child).
    fn pruned(children: &[&Self; 8], params: &OccupancyParams) -> Self;

    /// The payload of an inner node from its existing children (OctoMap
    /// `updateOccupancyChildren`: the maximum child log-odds).
    fn summarize(children: &[Option<&Self>; 8]) -> Self;

    /// The payload each child receives when a pruned node is expanded (OctoMap
    /// `expandNode`: a copy).
    fn expanded(&self) -> Self {
        self.clone()
    }

    /// Bytes this payload keeps on the heap (for [`super::Octree::memory_usage`]).
    fn heap_bytes(&self) -> usize {
        0
    }
}

/// Maximum log-odds over the existing children (OctoMap `getMaxChildLogOdds`, which
/// starts from `-FLT_MAX`).
pub fn max_child_log_odds<P: Payload>(children: &[Option<&P>; 8]) -> f32 {
    children
        .iter()
        .flatten()
        .map(|c| c.log_odds())
        .fold(-f32::MAX, f32::max)
}

/// Plain occupancy: one `f32` log-odds per node, OctoMap's `OcTreeNode`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Occupancy {
    /// Occupancy log-odds.
    pub log_odds: f32,
}

impl Payload for Occupancy {
    type Hit = ();

    #[inline]
    fn log_odds(&self) -> f32 {
        self.log_odds
    }

    #[inline]
    fn set_log_odds(&mut self, log_odds: f32) {
        self.log_odds = log_odds;
    }

    #[inline]
    fn integrate_hit(&mut self, _hit: &()) {}

    #[inline]
    fn collapsible(children: &[&Self; 8], _params: &OccupancyParams) -> bool {
        let first = children[0].log_odds;
        children.iter().all(|c| c.log_odds == first)
    }

    #[inline]
    fn pruned(children: &[&Self; 8], _params: &OccupancyParams) -> Self {
        *children[0]
    }

    #[inline]
    fn summarize(children: &[Option<&Self>; 8]) -> Self {
        Self {
            log_odds: max_child_log_odds(children),
        }
    }
}
