//! The live map's settings; the `Default` works for the synthetic cell and for
//! Kinect-like frames at 2 cm.

use semcell_core::glam::DVec3;
use semcell_map::cloud::CloudConfig;
use semcell_map::fusion::FusionConfig;
use serde::{Deserialize, Serialize};

use crate::gate::GateConfig;

/// Everything that decides how frames become a map and instances.
///
/// # Units
/// Metres, pixels, frames.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LiveConfig {
    /// Leaf size of the map, metres.
    pub resolution_m: f64,
    /// Up in the frame of the input poses (`world_from_camera`), any length. The map's
    /// world frame is the poses' frame turned about its origin by the shortest rotation
    /// that takes this to +z ([`crate::LiveMap::world_from_poses`], Eq. L.0): the
    /// octree's columns, the supports, centroids and oriented boxes are along the map's
    /// z. `[0, 0, 1]` (the default) keeps the poses' frame: TUM, the synthetic cell, a
    /// z-up ROS map. 7-Scenes, 3DMatch and apc_shelf pose their frames in the first
    /// camera's, whose up `semcell live --world-up auto` estimates.
    pub poses_up: [f64; 3],
    /// Occupancy and class fusion (its `excluded_classes` is filled from
    /// `person_classes`).
    pub fusion: FusionConfig,
    /// Classes never integrated nor made instances (people).
    pub person_classes: Vec<String>,
    /// Classes fused into the map but never made instances (furniture, structure).
    pub static_classes: Vec<String>,
    /// Objects whose mask has fewer pixels with depth are ignored, pixels.
    pub min_mask_px: usize,
    /// The largest object an instance is made of: an observation whose points span
    /// more (the diagonal of their 5-95 % range per world axis) is a container, a group
    /// or the furniture boxed by the detector as one object (apc_shelf, yolov12n: the
    /// shelf bin as a "book", 0.6 m across), not a hand-held object; it makes no
    /// observation and is painted under the others. Metres.
    pub max_object_m: f64,
    /// An observation joins an instance when their projected masks overlap by at least
    /// this fraction of the smaller one.
    pub min_overlap: f64,
    /// A tentative instance is confirmed after this many frames that observe it.
    pub confirm_frames: u32,
    /// ... and observed in at least this fraction of the frames that had it in view
    /// (Eq. L.3).
    pub confirm_hit_ratio: f64,
    /// A tentative instance not observed for this many frames is dropped.
    pub tentative_timeout_frames: u32,
    /// A confirmed instance is absent after this many consecutive frames whose depth
    /// or labels show its place empty; its leaves are then cleared.
    pub absent_frames: u32,
    /// Measured depth within this distance of a leaf centre is "at the surface";
    /// farther is "seen through" or "in front", metres.
    pub surface_tolerance_m: f64,
    /// A new instance of an absent one's class and size confirmed within this many
    /// frames of it going absent (or an absent one's counterpart found within this
    /// many frames) is reported as that instance moved.
    pub moved_window_frames: u32,
    /// Two instances of one class whose leaves overlap by at least this fraction of
    /// the smaller are merged.
    pub merge_overlap: f64,
    /// Where perception runs ([`crate::gate`]): changed regions, requested objects,
    /// keyframes.
    pub gate: GateConfig,
}

impl Default for LiveConfig {
    fn default() -> Self {
        Self {
            resolution_m: 0.02,
            poses_up: [0.0, 0.0, 1.0],
            fusion: FusionConfig {
                cloud: CloudConfig {
                    max_depth_m: 4.0,
                    stride: 2,
                    to_world: false,
                },
                ..FusionConfig::default()
            },
            person_classes: vec!["person".into()],
            static_classes: [
                "floor",
                "wall",
                "dining table",
                "table",
                "shelf",
                "chair",
                "couch",
                "bed",
                "bench",
                "refrigerator",
            ]
            .map(String::from)
            .to_vec(),
            min_mask_px: 30,
            max_object_m: 0.5,
            min_overlap: 0.3,
            confirm_frames: 3,
            confirm_hit_ratio: 0.5,
            tentative_timeout_frames: 30,
            absent_frames: 3,
            surface_tolerance_m: 0.02,
            moved_window_frames: 200,
            merge_overlap: 0.3,
            gate: GateConfig::default(),
        }
    }
}

impl LiveConfig {
    /// True for the classes that make instances (neither people nor static objects).
    pub fn is_instance_class(&self, class: &str) -> bool {
        !(self.person_classes.iter().any(|c| c == class)
            || self.static_classes.iter().any(|c| c == class))
    }

    /// Checks the values; the message names the field.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.resolution_m.is_finite() && self.resolution_m > 0.0) {
            return Err(format!(
                "resolution_m = {}: must be positive",
                self.resolution_m
            ));
        }
        let up = DVec3::from_array(self.poses_up);
        if !(up.is_finite() && up.length() > 1e-9) {
            return Err(format!(
                "poses_up = {:?}: must be a direction (finite, not zero)",
                self.poses_up
            ));
        }
        if !(0.0..=1.0).contains(&self.min_overlap) || !(0.0..=1.0).contains(&self.merge_overlap) {
            return Err("min_overlap and merge_overlap must be in [0, 1]".into());
        }
        if !(0.0..=1.0).contains(&self.confirm_hit_ratio) {
            return Err(format!(
                "confirm_hit_ratio = {}: must be in [0, 1]",
                self.confirm_hit_ratio
            ));
        }
        if !(self.max_object_m.is_finite() && self.max_object_m > 0.0) {
            return Err(format!(
                "max_object_m = {}: must be positive",
                self.max_object_m
            ));
        }
        if self.confirm_frames == 0 || self.absent_frames == 0 {
            return Err("confirm_frames and absent_frames must be at least 1".into());
        }
        if !(self.surface_tolerance_m.is_finite() && self.surface_tolerance_m > 0.0) {
            return Err(format!(
                "surface_tolerance_m = {}: must be positive",
                self.surface_tolerance_m
            ));
        }
        self.gate.validate()
    }
}
