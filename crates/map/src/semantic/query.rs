//! Label queries on the semantic octree: leaves by label, a label's bounding box and
//! centroid, label counts, and the occupied leaves as a point cloud.

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, PointCloud, LABEL_NONE};

use super::SemanticPayload;
use crate::octree::{Leaf, Octree};

impl Octree<SemanticPayload> {
    /// Occupied leaves whose dominant label is `label`.
    pub fn leaves_with_label(&self, label: u16) -> impl Iterator<Item = Leaf<'_, SemanticPayload>> {
        let params = *self.params();
        self.leaves().filter(move |l| {
            params.is_occupied(l.payload.log_odds) && l.payload.label() == Some(label)
        })
    }

    /// Box around the occupied leaves labelled `label` (their full extent), `None`
    /// when there are none.
    ///
    /// # Units
    /// Metres, map frame.
    pub fn label_bounds(&self, label: u16) -> Option<Aabb> {
        let mut b = Aabb::EMPTY;
        for l in self.leaves_with_label(label) {
            let h = DVec3::splat(l.size_m * 0.5);
            b.grow(l.center - h);
            b.grow(l.center + h);
        }
        (!b.is_empty()).then_some(b)
    }

    /// Volume-weighted centroid of the occupied leaves labelled `label` (a pruned leaf
    /// counts once per cell it stands for), `None` when there are none.
    pub fn label_centroid(&self, label: u16) -> Option<DVec3> {
        let (mut sum, mut w) = (DVec3::ZERO, 0f64);
        for l in self.leaves_with_label(label) {
            let cells = (l.cells_per_edge() as f64).powi(3);
            sum += l.center * cells;
            w += cells;
        }
        (w > 0.0).then(|| sum / w)
    }

    /// Centres of the occupied leaves as a point cloud, with their mean colours (grey
    /// where a leaf has none) and dominant labels ([`LABEL_NONE`] where unlabelled);
    /// labels are included only when `with_labels`. Depth-first leaf order.
    pub fn occupied_cloud(&self, with_labels: bool) -> PointCloud {
        let params = *self.params();
        let mut cloud = PointCloud::with_capacity(0, true, with_labels);
        for l in self.leaves() {
            if params.is_occupied(l.payload.log_odds) {
                cloud.positions.push(l.center);
                cloud
                    .colors
                    .push(l.payload.color().unwrap_or([128, 128, 128]));
                if with_labels {
                    cloud.labels.push(l.payload.label().unwrap_or(LABEL_NONE));
                }
            }
        }
        cloud
    }

    /// `(label, number of occupied leaves)` for every dominant label present, sorted
    /// by label.
    pub fn label_leaf_counts(&self) -> Vec<(u16, usize)> {
        let params = *self.params();
        let mut counts = std::collections::BTreeMap::new();
        for l in self.leaves() {
            if params.is_occupied(l.payload.log_odds) {
                if let Some(label) = l.payload.label() {
                    *counts.entry(label).or_insert(0usize) += 1;
                }
            }
        }
        counts.into_iter().collect()
    }
}
