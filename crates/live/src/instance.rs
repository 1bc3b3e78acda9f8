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
    /// The map cells observed as this object: `(Morton code, points that fell into
    /// it over all observations)`, sorted by code.
    pub leaves: Vec<(u64, u32)>,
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
        }
    }

    /// Adds the cells of one observation.
    pub fn add_leaves(&mut self, cells: &[(u64, u32)]) {
        self.leaves.extend_from_slice(cells);
        self.leaves.sort_unstable_by_key(|c| c.0);
        let mut merged: Vec<(u64, u32)> = Vec::with_capacity(self.leaves.len());
        for &(m, n) in &self.leaves {
            match merged.last_mut() {
                Some(last) if last.0 == m => last.1 = last.1.saturating_add(n),
                _ => merged.push((m, n)),
            }
        }
        self.leaves = merged;
    }

    /// Points observed in cell `code` (0 for a cell not of this instance).
    pub fn points_in(&self, code: u64) -> u32 {
        self.leaves
            .binary_search_by_key(&code, |c| c.0)
            .map_or(0, |i| self.leaves[i].1)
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
        self.leaves
            .iter()
            .map(|&(m, _)| OcTreeKey::from_morton(m))
            .filter(|&k| {
                tree.search_key(k).is_some_and(|(p, _)| {
                    params.is_occupied(p.log_odds)
                        && p.label().is_some_and(|l| class_ids.contains(&l))
                })
            })
            .collect()
    }

    /// Re-derives centroid, extent and oriented box from the core cells' centres (of
    /// the classes `class_ids`, [`Instance::core_keys`]);
    /// keeps the old values when there are none.
    pub fn update_geometry(&mut self, tree: &FusedOctree, class_ids: &[u16]) {
        let coder = tree.coder();
        let core = self.core_keys(tree, class_ids);
        if core.is_empty() {
            return;
        }
        self.core_leaves = core.iter().map(|k| k.morton()).collect();
        let centers: Vec<DVec3> = core
            .into_iter()
            .map(|k| DVec3::from_array(coder.center(k)))
            .collect();
        let res = coder.resolution();
        let mean = column_centroid(&centers, res);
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

/// The centroid of the solid under the cells (leaf centres, edge `res`): the objects rest on a support and the map sees their top
/// and sides, not their bottom, so each column of cells is taken as filled from the
/// support up to its highest cell. The support is taken three quarters of a leaf below
/// the lowest cell centre: the leaf that straddles the support holds more of the
/// support's points and carries its class. A column weighs its height (weighing it by
/// the points observed in it too was tried: points come mostly from the sides the
/// cameras face, which pulled centroids towards the cameras by up to 2 cm). The
/// centroid is the weighted mean of the columns' mid-points.
fn column_centroid(centers: &[DVec3], res: f64) -> DVec3 {
    let bottom = centers.iter().map(|c| c.z).fold(f64::MAX, f64::min) - 0.75 * res;
    let mut columns: BTreeMap<(i64, i64), (DVec2, f64)> = BTreeMap::new();
    for c in centers {
        let key = ((c.x / res).floor() as i64, (c.y / res).floor() as i64);
        let e = columns.entry(key).or_insert((c.truncate(), c.z));
        e.1 = e.1.max(c.z);
    }
    let (mut sum, mut weight) = (DVec3::ZERO, 0.0);
    for (xy, top) in columns.values() {
        let w = top - bottom;
        sum += xy.extend((top + bottom) * 0.5) * w;
        weight += w;
    }
    sum / weight
}
