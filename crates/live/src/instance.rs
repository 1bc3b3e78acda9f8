//! Object instances: what the live map remembers about each object it has seen.
//!
//! # Coordinate system
//! World frame (z up, as the posed frames give it). The oriented box turns about world
//! z only: objects rest on horizontal surfaces.
//!
//! # Units
//! Metres, radians, frames.

use std::collections::BTreeMap;

use semcell_core::glam::{DVec2, DVec3};
use semcell_map::fusion::FusedOctree;
use semcell_map::octree::OcTreeKey;
use serde::{Deserialize, Serialize};

mod centroid;
pub use centroid::{column_centroid, merge_cells, support_z, LeafPoints};

/// Where an instance is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InstanceState {
    /// Seen in fewer than `confirm_frames` frames.
    Tentative,
    /// Seen often enough; in the live map.
    Confirmed,
    /// Its place was seen empty: out of the live map, its leaves cleared.
    Absent,
    /// It was found elsewhere after its place was seen empty; in the live map at its
    /// new place.
    Moved,
}

impl InstanceState {
    /// True for the states that are in the live map (confirmed or moved).
    pub fn is_live(self) -> bool {
        matches!(self, InstanceState::Confirmed | InstanceState::Moved)
    }
}

/// A box turned about world z: centre, yaw of its local x axis, half extents.
///
/// # Coordinate system
/// World frame; local x at `yaw` from world x, local z = world z.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrientedBox {
    /// Centre, world frame.
    pub center_world: DVec3,
    /// Rotation about world z, radians.
    pub yaw: f64,
    /// Half extents along local x, y, z, metres.
    pub half_extent: DVec3,
}

/// One object instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// Stable id (never reused).
    pub id: u32,
    /// The class it is (the histogram's most frequent).
    pub class: String,
    /// Observations per class name.
    pub class_histogram: BTreeMap<String, u32>,
    /// The map cells observed as this object with the points that fell into each over
    /// all observations (count and extent), sorted by code.
    pub leaves: Vec<LeafPoints>,
    /// Morton codes of its core cells (occupied with its class) when it was last
    /// observed, sorted: what change detection tests and clears.
    pub core_leaves: Vec<u64>,
    /// Centroid of its leaves that the map holds occupied with its class, world frame.
    pub centroid_world: DVec3,
    /// Size of those leaves' oriented box (full extents), metres.
    pub extent_m: DVec3,
    /// The oriented box of those leaves.
    pub oriented_box: OrientedBox,
    /// First and last frame that observed it.
    pub first_seen_frame: usize,
    /// Last frame that observed it.
    pub last_seen_frame: usize,
    /// Timestamps of those frames, when the frames have them (seconds).
    pub first_seen_s: Option<f64>,
    /// Timestamp of the last observation, seconds.
    pub last_seen_s: Option<f64>,
    /// Frames that observed it.
    pub observations: u32,
    /// Its state.
    pub state: InstanceState,
    /// Frame of the last state change.
    pub state_frame: usize,
    /// Consecutive frames whose change test found its place empty.
    pub absent_votes: u32,
    /// While tentative: frames that had it in view (its cells at or behind the measured
    /// surface, not occluded) and did not observe it (Eq. L.3).
    pub misses: u32,
    /// For a moved instance: its centroid before the move.
    pub moved_from_world: Option<DVec3>,
    /// The most cells one observation gave it: the share of its surface one view
    /// sees at best. Unlike the extent of its cells over all observations, this does
    /// not grow with the number of sides it was seen from, so a place seen from one
    /// side and one seen all round compare (the move test, `change::similar_size`).
    /// 0 in files written before it was kept.
    #[serde(default)]
    pub most_cells_per_view: usize,
    /// The last frame whose depth met its cells (its change test counted some, in
    /// front included); with `last_seen_frame`, when its place was last in view. 0 in
    /// files written before it was kept.
    #[serde(default)]
    pub in_view_frame: usize,
}

impl Instance {
    /// A tentative instance from its first observation.
    pub fn new(id: u32, class: &str, frame: usize, time_s: Option<f64>) -> Self {
        Self {
            id,
            class: class.to_string(),
            class_histogram: BTreeMap::from([(class.to_string(), 1)]),
            leaves: Vec::new(),
            core_leaves: Vec::new(),
            centroid_world: DVec3::ZERO,
            extent_m: DVec3::ZERO,
            oriented_box: OrientedBox {
                center_world: DVec3::ZERO,
                yaw: 0.0,
                half_extent: DVec3::ZERO,
            },
            first_seen_frame: frame,
            last_seen_frame: frame,
            first_seen_s: time_s,
            last_seen_s: time_s,
            observations: 1,
            state: InstanceState::Tentative,
            state_frame: frame,
            absent_votes: 0,
            misses: 0,
            moved_from_world: None,
            most_cells_per_view: 0,
            in_view_frame: frame,
        }
    }

    /// True when the gate ([`crate::LiveMap::plan`]) is to perceive it in frame
    /// `frame` (where its cells project into the view): a tentative one until it is
    /// confirmed; a live one whose place comes into view (not met by the previous
    /// frame's depth: [`Instance::in_view_frame`]), and one whose change test found its
    /// place empty and has not yet decided (fewer than `absent_frames` such frames in a
    /// row). Without perception the change test has the depth alone, which cannot tell a
    /// flat tool (within the surface tolerance of its support) from the support it lay
    /// on: the frames that did not perceive it say "present" and start the count again.
    pub fn needs_perception(&self, frame: usize) -> bool {
        match self.state {
            InstanceState::Tentative => true,
            InstanceState::Confirmed | InstanceState::Moved => {
                self.absent_votes > 0 || self.in_view_frame.max(self.last_seen_frame) + 1 < frame
            }
            InstanceState::Absent => false,
        }
    }

    /// Adds the cells of one observation (one view: counted in
    /// [`Instance::most_cells_per_view`]).
    pub fn add_leaves(&mut self, cells: &[LeafPoints]) {
        self.most_cells_per_view = self.most_cells_per_view.max(cells.len());
        self.merge_leaves(cells);
    }

    /// Adds cells gathered over several views (another instance's, when two merge): no
    /// view of their own.
    pub fn merge_leaves(&mut self, cells: &[LeafPoints]) {
        let mut all = std::mem::take(&mut self.leaves);
        all.extend_from_slice(cells);
        self.leaves = merge_cells(all);
    }

    /// The keys of its cells, in code order.
    pub fn leaf_keys(&self) -> impl Iterator<Item = OcTreeKey> + '_ {
        self.leaves.iter().map(|l| OcTreeKey::from_morton(l.code))
    }

    /// The points observed in cell `code` (`None` for a cell not of this instance).
    pub fn points_in(&self, code: u64) -> Option<&LeafPoints> {
        self.leaves
            .binary_search_by_key(&code, |c| c.code)
            .ok()
            .map(|i| &self.leaves[i])
    }

    /// Counts one more observation of class `class` and re-derives the class.
    pub fn count_class(&mut self, class: &str) {
        *self.class_histogram.entry(class.to_string()).or_insert(0) += 1;
        self.recompute_class();
    }

    /// The ids in `classes` of the classes it was observed as.
    pub fn class_ids(&self, classes: &semcell_core::ClassTable) -> Vec<u16> {
        self.class_histogram
            .keys()
            .filter_map(|c| classes.id(c))
            .collect()
    }

    /// Re-derives the class: the histogram's most frequent (the first name on ties).
    pub fn recompute_class(&mut self) {
        if let Some((c, _)) = self
            .class_histogram
            .iter()
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
        {
            self.class = c.clone();
        }
    }

    /// Its cells that `tree` holds occupied with one of the class ids `class_ids` (the
    /// classes it was observed as: a detector that flips an object's class labels some
    /// of its cells with the other; the core of the instance: cells on its outline that
    /// hold more of the background drop out).
    pub fn core_keys(&self, tree: &FusedOctree, class_ids: &[u16]) -> Vec<OcTreeKey> {
        let params = *tree.params();
        self.leaf_keys()
            .filter(|&k| {
                tree.search_key(k).is_some_and(|(p, _)| {
                    params.is_occupied(p.log_odds)
                        && p.label().is_some_and(|l| class_ids.contains(&l))
                })
            })
            .collect()
    }

    /// Re-derives the centroid from the core cells (of the classes `class_ids`,
    /// [`Instance::core_keys`]) and the points in them ([`column_centroid`], Eq. L.4),
    /// extent and oriented box from the core cells' centres; keeps the old values when
    /// there are none.
    pub fn update_geometry(&mut self, tree: &FusedOctree, class_ids: &[u16]) {
        let coder = tree.coder();
        let core = self.core_keys(tree, class_ids);
        let cells: Vec<(DVec3, LeafPoints)> = core
            .iter()
            .filter_map(|&k| {
                let points = self.points_in(k.morton())?;
                Some((DVec3::from_array(coder.center(k)), *points))
            })
            .collect();
        if cells.is_empty() {
            return;
        }
        self.core_leaves = core.iter().map(|k| k.morton()).collect();
        let centers: Vec<DVec3> = cells.iter().map(|c| c.0).collect();
        let res = coder.resolution();
        let leaves: Vec<(DVec3, LeafPoints)> = self
            .leaves
            .iter()
            .map(|l| {
                let k = OcTreeKey::from_morton(l.code);
                (DVec3::from_array(coder.center(k)), *l)
            })
            .collect();
        // Eq. L.4: the solid under the core cells, on the support below them.
        let mean = column_centroid(&cells, support_z(&cells, &leaves, res), res);
        // Yaw: principal axis of the centres in xy (2x2 covariance).
        let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
        for c in &centers {
            let d = *c - mean;
            sxx += d.x * d.x;
            sxy += d.x * d.y;
            syy += d.y * d.y;
        }
        let yaw = 0.5 * (2.0 * sxy).atan2(sxx - syy);
        let (ax, ay) = (DVec2::from_angle(yaw), DVec2::from_angle(yaw).perp());
        let (mut lo, mut hi) = (DVec3::splat(f64::MAX), DVec3::splat(f64::MIN));
        for c in &centers {
            let d = *c - mean;
            let local = DVec3::new(ax.dot(d.truncate()), ay.dot(d.truncate()), d.z);
            lo = lo.min(local);
            hi = hi.max(local);
        }
        let half = (hi - lo) * 0.5 + DVec3::splat(res * 0.5);
        let mid = (hi + lo) * 0.5;
        let center = mean + (ax * mid.x + ay * mid.y).extend(mid.z);
        self.centroid_world = mean;
        self.extent_m = half * 2.0;
        self.oriented_box = OrientedBox {
            center_world: center,
            yaw,
            half_extent: half,
        };
    }
}
