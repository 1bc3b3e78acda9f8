//! What a viewer shows of a live map ([`LiveMap::view`]): its counts, its classes with
//! display colours, every instance with its state, box and times, and the occupied
//! leaves with their labels (what the operator page's "Live map" tab draws).
//!
//! # Coordinate system
//! World frame of the posed frames (z up for the oriented boxes).

use std::collections::HashMap;

use semcell_core::glam::DVec3;
use semcell_core::ClassTable;
use semcell_map::octree::TREE_DEPTH;
use serde::Serialize;

use crate::instance::{InstanceState, OrientedBox};
use crate::LiveMap;

/// A live map's state for display.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiveView {
    /// Frames fused so far.
    pub frames: usize,
    /// Leaf edge, metres.
    pub resolution_m: f64,
    /// Leaves in the map (any state).
    pub leaves: usize,
    /// Occupied leaves.
    pub occupied_leaves: usize,
    /// Classes of the map's labels: id (as in [`LiveLeaf::label`]), name, colour.
    pub classes: Vec<LiveClass>,
    /// Every instance the map keeps, live ones first (most recently seen first), then
    /// absent ones.
    pub instances: Vec<LiveInstance>,
}

/// One class of the map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiveClass {
    /// Id (1..); 0 is unlabelled.
    pub id: u16,
    /// Name.
    pub name: String,
    /// Display colour `[r, g, b]` ([`ClassTable::color`]).
    pub color: [u8; 3],
}

/// One instance as shown.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiveInstance {
    /// Stable id.
    pub id: u32,
    /// Class name.
    pub class: String,
    /// State.
    pub state: InstanceState,
    /// Centroid, world frame, metres.
    pub centroid_world: DVec3,
    /// Full extents of its oriented box, metres.
    pub extent_m: DVec3,
    /// Its oriented box.
    pub oriented_box: OrientedBox,
    /// Core cells (occupied with its class when last observed).
    pub cells: usize,
    /// First and last frame that observed it.
    pub first_seen_frame: usize,
    /// Last frame that observed it.
    pub last_seen_frame: usize,
    /// Timestamp of the last observation, seconds, when the frames have stamps.
    pub last_seen_s: Option<f64>,
    /// Frames that observed it.
    pub observations: u32,
    /// For a moved instance: where it was.
    pub moved_from_world: Option<DVec3>,
}

/// One occupied leaf.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveLeaf {
    /// Centre, world frame, metres.
    pub center_m: [f32; 3],
    /// Edge, metres.
    pub size_m: f32,
    /// Class id of its winning label (0 = unlabelled).
    pub label: u16,
    /// Id of the live instance whose core cells hold it (0 = none).
    pub instance: u32,
}

impl LiveMap {
    /// The map as a viewer shows it.
    pub fn view(&self) -> LiveView {
        let classes = self
            .classes()
            .iter()
            .map(|(id, name)| LiveClass {
                id,
                name: name.to_string(),
                color: ClassTable::color(id),
            })
            .collect();
        let mut instances: Vec<LiveInstance> = self
            .instances()
            .iter()
            .map(|i| LiveInstance {
                id: i.id,
                class: i.class.clone(),
                state: i.state,
                centroid_world: i.centroid_world,
                extent_m: i.extent_m,
                oriented_box: i.oriented_box,
                cells: i.core_leaves.len(),
                first_seen_frame: i.first_seen_frame,
                last_seen_frame: i.last_seen_frame,
                last_seen_s: i.last_seen_s,
                observations: i.observations,
                moved_from_world: i.moved_from_world,
            })
            .collect();
        instances.sort_by_key(|i| {
            let absent = i.state == InstanceState::Absent;
            (absent, std::cmp::Reverse(i.last_seen_frame), i.id)
        });
        LiveView {
            frames: self.frames(),
            resolution_m: self.tree().resolution(),
            leaves: self.tree().leaf_count(),
            occupied_leaves: self.tree().occupied_leaf_count(),
            classes,
            instances,
        }
    }

    /// The occupied leaves with their labels and live instances, depth first.
    pub fn occupied_leaves(&self) -> Vec<LiveLeaf> {
        let mut owner: HashMap<u64, u32> = HashMap::new();
        for i in self.instances().iter().filter(|i| i.state.is_live()) {
            owner.extend(i.core_leaves.iter().map(|&m| (m, i.id)));
        }
        let params = *self.tree().params();
        self.tree()
            .leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds))
            .map(|l| LiveLeaf {
                center_m: l.center.as_vec3().to_array(),
                size_m: l.size_m as f32,
                label: l.payload.label().unwrap_or(semcell_core::LABEL_NONE),
                // Core cells are finest-level cells: a pruned leaf holds none.
                instance: (l.depth == TREE_DEPTH)
                    .then(|| owner.get(&l.key.morton()).copied())
                    .flatten()
                    .unwrap_or(0),
            })
            .collect()
    }
}
