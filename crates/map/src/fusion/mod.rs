//! Per-leaf semantic fusion: occupancy as OctoMap (hit/miss log-odds, clamping) plus a
//! class distribution per leaf fused over frames from the perceiver's per-pixel class
//! and score ([`ClassEvidence`], Eq. F.1-F.4 of ARCHITECTURE.md).
//!
//! - [`FusedPayload`]: the node payload (log-odds and class evidence, no heap);
//!   [`FusedOctree`] the tree;
//! - [`integrate_labelled_frame`]: one posed RGB-D frame with its class and score
//!   images into the tree: OctoMap ray casting for occupancy, class evidence only in
//!   the cells that hold measured points (the surface), pixels of excluded classes
//!   (people) dropped before anything is integrated;
//! - [`render_expected`]: the map seen from a new view (expected depth and labels);
//! - [`save`] / [`load`]: the exact, versioned map file (bit-for-bit round trip);
//! - [`export`]: the OctoMap-readable `.bt` and label-coloured `.ot` with its sidecar.
//!
//! A leaf's evidence is cleared when its log-odds fall to 0 or below (free or unknown
//! space carries no class), which is also how a leaf is cleared on purpose
//! ([`clear_keys`]).
//!
//! ```
//! use semcell_map::fusion::{FusedHit, FusedOctree};
//! use semcell_map::octree::Hit;
//! let mut tree = FusedOctree::new(0.05).unwrap();
//! let key = tree.coder().key_checked([0.1, 0.2, 0.3]).unwrap();
//! let mut hit = FusedHit::default();
//! hit.add_weighted_point(None, Some(4), 1.0);
//! tree.apply_scan(&[], &[(key, hit)]);
//! let (leaf, _) = tree.search_key(key).unwrap();
//! assert_eq!(leaf.evidence.label(), Some(4));
//! ```

mod evidence;
pub mod export;
mod integrate;
mod render;
mod see_through;
mod store;
mod veil;

pub use evidence::{ClassEvidence, EvidenceRule, BACKGROUND_LEAD, CLAMP, STEP, TOP_K};
pub use integrate::{
    dropped_pixels, exclusion_mask, integrate_labelled_frame, integrate_labelled_frame_skipping,
    labelled_cloud, FusionConfig, LabelledCloud,
};
pub use render::{render_expected, ExpectedView};
pub use see_through::{may_be_seen_through, see_through, SeeThroughRays};
pub use store::{decode, encode, load, save, FusionError, MAP_FORMAT_VERSION, MAP_MAGIC};
pub use veil::veil_mask;

use semcell_core::LABEL_NONE;

use crate::octree::payload::max_child_log_odds;
use crate::octree::{Hit, OcTreeKey, OccupancyParams, Octree, Payload};

/// The label of a pixel that was perceived and found to hold no object: evidence for
/// "other" (Eq. F.1's `q_o`), never a class of its own. A pixel that was not perceived
/// is [`LABEL_NONE`] and adds no class evidence.
pub const LABEL_BACKGROUND: u16 = u16::MAX - 1;

/// One scan's contribution to a hit cell: how many labelled (or background) points
/// fell into it, the score sum per class and the background points' weight.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FusedHit {
    labelled: u32,
    scores: Vec<(u16, f32)>,
    background: f32,
}

impl FusedHit {
    /// Eq. F.1: the observation `q_c = (sum of the scores of the points of class c) /
    /// n`, by class id, and `q_o = (background points) / n`, `n` the labelled and
    /// background points.
    pub fn observation(&self) -> (Vec<(u16, f32)>, f32) {
        let n = self.labelled.max(1) as f32;
        let mut q: Vec<(u16, f32)> = self.scores.iter().map(|&(c, s)| (c, s / n)).collect();
        q.sort_unstable_by_key(|&(c, _)| c);
        (q, self.background / n)
    }
}

impl Hit for FusedHit {
    fn add_point(&mut self, color: Option<[u8; 3]>, label: Option<u16>) {
        self.add_weighted_point(color, label, 1.0);
    }

    fn add_weighted_point(&mut self, _color: Option<[u8; 3]>, label: Option<u16>, weight: f32) {
        let Some(l) = label.filter(|&l| l != LABEL_NONE) else {
            return;
        };
        self.labelled += 1;
        let w = weight.clamp(0.0, 1.0);
        if l == LABEL_BACKGROUND {
            self.background += w;
            return;
        }
        match self.scores.iter_mut().find(|(c, _)| *c == l) {
            Some(e) => e.1 += w,
            None => self.scores.push((l, w)),
        }
    }

    fn merge(&mut self, other: &Self) {
        self.labelled += other.labelled;
        self.background += other.background;
        for &(l, w) in &other.scores {
            match self.scores.iter_mut().find(|(c, _)| *c == l) {
                Some(e) => e.1 += w,
                None => self.scores.push((l, w)),
            }
        }
    }

    fn is_empty(&self) -> bool {
        self.labelled == 0
    }
}

/// Node data of the fused map: occupancy log-odds and class evidence.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FusedPayload {
    /// Occupancy log-odds.
    pub log_odds: f32,
    /// Class evidence (empty on inner nodes and on free or unknown leaves).
    pub evidence: ClassEvidence,
}

impl FusedPayload {
    /// The winning class, `None` when unlabelled.
    pub fn label(&self) -> Option<u16> {
        self.evidence.label()
    }
}

impl Payload for FusedPayload {
    type Hit = FusedHit;

    #[inline]
    fn log_odds(&self) -> f32 {
        self.log_odds
    }

    #[inline]
    fn set_log_odds(&mut self, log_odds: f32) {
        self.log_odds = log_odds;
        if log_odds <= 0.0 {
            self.evidence = ClassEvidence::default();
        }
    }

    fn integrate_hit(&mut self, hit: &FusedHit) {
        if hit.labelled > 0 && self.log_odds > 0.0 {
            let (q, q_other) = hit.observation();
            self.evidence.update_with_other(&q, q_other);
        }
    }

    fn collapsible(children: &[&Self; 8], params: &OccupancyParams) -> bool {
        let first = children[0];
        if children.iter().any(|c| c.log_odds != first.log_odds) {
            return false;
        }
        !params.is_occupied(first.log_odds) || children.iter().all(|c| c.evidence == first.evidence)
    }

    fn pruned(children: &[&Self; 8], params: &OccupancyParams) -> Self {
        let first = *children[0];
        Self {
            log_odds: first.log_odds,
            evidence: if params.is_occupied(first.log_odds) {
                first.evidence
            } else {
                ClassEvidence::default()
            },
        }
    }

    fn summarize(children: &[Option<&Self>; 8]) -> Self {
        Self {
            log_odds: max_child_log_odds(children),
            evidence: ClassEvidence::default(),
        }
    }
}

/// The fused map's octree.
pub type FusedOctree = Octree<FusedPayload>;

/// Clears the cells `keys`: each is set to the lower clamping bound (free), which drops
/// its class evidence. For instances found gone by change detection.
pub fn clear_keys(tree: &mut FusedOctree, keys: &[OcTreeKey]) {
    let delta = tree.params().clamp_min - tree.params().clamp_max - 1.0;
    let mut sorted: Vec<OcTreeKey> = keys.to_vec();
    sorted.sort_unstable_by_key(|k| k.morton());
    sorted.dedup();
    for k in sorted {
        tree.update_key_log_odds(k, delta);
    }
}
