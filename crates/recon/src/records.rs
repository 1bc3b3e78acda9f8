//! The survey as stored in a cell (`static.json`): the frame it was taken from and,
//! per static object, its label, score, box, mask centroid in pixels and metres, 3D
//! box and, for work surfaces, the plane.
//!
//! # Coordinate system
//! `*_m` fields are in the surveyed frame's camera frame (x right, y down, z forward);
//! `*_world_m` in the world frame when the frame had a pose. Boxes are image pixels
//! `[x0, x1) x [y0, y1)`.
//!
//! # Units
//! Metres, pixels.

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, BBox, Intrinsics, Pose, RgbdFrame};
use semcell_perception::plane::Plane;
use serde::{Deserialize, Serialize};

/// The frame a stage ran on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameRecord {
    /// Frame name (file stem or dataset frame name).
    pub name: String,
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Camera intrinsics.
    pub intrinsics: Intrinsics,
    /// Depth units per metre.
    pub depth_scale: f64,
    /// `world_from_camera` as a row-major 4x4 matrix, when the frame has a pose.
    pub world_from_camera: Option<[[f64; 4]; 4]>,
}

impl FrameRecord {
    /// The record of `frame`.
    pub fn of(frame: &RgbdFrame) -> Self {
        Self {
            name: frame.name.clone(),
            width: frame.color.width(),
            height: frame.color.height(),
            intrinsics: frame.intrinsics,
            depth_scale: frame.depth_scale,
            world_from_camera: frame.world_from_camera.map(|p| p.to_rows()),
        }
    }

    /// The pose, when recorded.
    pub fn pose(&self) -> Option<Pose> {
        self.world_from_camera.map(Pose::from_rows)
    }
}

/// How a static object was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// By the perceiver (a detector and segmenter, or the oracle).
    Perceiver,
    /// By plane fitting on depth (a work surface).
    Plane,
}

/// A plane `normal . p + offset = 0`, normal pointing up (away from the support).
///
/// # Units
/// `offset` in metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlaneRecord {
    /// Unit normal.
    pub normal: [f64; 3],
    /// Offset.
    pub offset: f64,
}

impl PlaneRecord {
    /// The record of a plane.
    pub fn of(p: &Plane) -> Self {
        Self {
            normal: p.normal.to_array(),
            offset: p.offset,
        }
    }

    /// The plane.
    pub fn plane(&self) -> Plane {
        Plane {
            normal: DVec3::from_array(self.normal),
            offset: self.offset,
        }
    }

    /// The plane in the frame `target_from_source` maps to.
    pub fn transformed(&self, target_from_source: &Pose) -> Self {
        let n = target_from_source.transform_vector(DVec3::from_array(self.normal));
        let point = *target_from_source * (DVec3::from_array(self.normal) * -self.offset);
        Self {
            normal: n.to_array(),
            offset: -n.dot(point),
        }
    }
}

/// One surveyed static object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticObject {
    /// Index in the survey, from 1 (`"dining table #2"` in messages).
    pub id: u32,
    /// Class label.
    pub label: String,
    /// Detection score (1 for the oracle and for plane-fitted surfaces).
    pub score: f32,
    /// How it was found.
    pub source: Source,
    /// Box, image pixels.
    pub bbox: BBox,
    /// Pixels of its mask.
    pub pixels: usize,
    /// Mask centroid, pixels.
    pub centroid_px: Option<[f64; 2]>,
    /// Mask centroid in metres, camera frame (when depth covers the mask).
    pub centroid_m: Option<[f64; 3]>,
    /// Trimmed 3D box, camera frame.
    pub aabb_m: Option<Aabb>,
    /// Mask centroid, world frame (posed frames).
    pub centroid_world_m: Option<[f64; 3]>,
    /// Trimmed 3D box, world frame (posed frames).
    pub aabb_world_m: Option<Aabb>,
    /// The supporting plane of a work surface, camera frame.
    pub plane: Option<PlaneRecord>,
    /// The same plane in the world frame (posed frames).
    pub plane_world: Option<PlaneRecord>,
}

impl StaticObject {
    /// `"dining table #2"`.
    pub fn name(&self) -> String {
        format!("{} #{}", self.label, self.id)
    }
}

/// The offline survey of a cell (`static.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Survey {
    /// Store format version ([`crate::store::STORE_VERSION`]).
    pub version: u32,
    /// The surveyed frame.
    pub frame: FrameRecord,
    /// What perceived the objects.
    pub perceiver: String,
    /// Class names of the static label image, ids from 1 in this order.
    pub classes: Vec<String>,
    /// The static objects, in id order.
    pub objects: Vec<StaticObject>,
}

impl Survey {
    /// The objects labelled `label`.
    pub fn with_label<'a>(&'a self, label: &'a str) -> impl Iterator<Item = &'a StaticObject> {
        self.objects.iter().filter(move |o| o.label == label)
    }

    /// The distinct labels present, in first-seen order.
    pub fn labels(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for o in &self.objects {
            if !out.contains(&o.label.as_str()) {
                out.push(&o.label);
            }
        }
        out
    }
}
