//! The JSON shapes of the API: what a [`crate::CellService`] returns and what clients
//! send. Owned, serialisable types, independent of the engine's internals. A relation
//! is the ontology's own [`semcell_ontology::Relation`] (its JSON is the API's).
//!
//! # Coordinate system
//! 3D values (`centroid_m`, `aabb_m`, cloud points, octree leaves) are in the camera frame
//! of the processed frame: x right, y down, z forward; `centroid_world_m` and
//! `aabb_world_m` are in the world frame of a posed frame (`null` otherwise). Boxes are image pixels
//! `[x0, x1) x [y0, y1)`.
//!
//! # Units
//! Metres for 3D values, pixels for boxes and pixel centroids, scores in `[0, 1]`.

use semcell_core::{BBox, ClassTable, PointCloud};
use semcell_recon::geometry::{optional_fields, MaskGeometry};
use serde::{Deserialize, Serialize};

/// The models' label lists.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Labels {
    /// Classes the offline survey can find (tables, shelves, `surface`, ...).
    pub static_objects: Vec<String>,
    /// Classes the online stage can find (tools, parts).
    pub dynamic_objects: Vec<String>,
}

/// What a cell's service runs on: shown in the page's header and logged at start.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CellInfo {
    /// The cell directory.
    pub cell: String,
    /// What perceives, e.g. `"yolov12n + deeplabv3 (two-stage; ...)"` or
    /// `"oracle (synthetic ground-truth labels)"`.
    pub perception: String,
    /// Where the frames come from, e.g. `"the synthetic work cell (seed 1)"`.
    pub data: String,
    /// Why this perception was chosen when it was not asked for (e.g. the default
    /// detector is not installed).
    pub note: Option<String>,
}

/// A frame named in a request body. JSON, tagged by `kind`:
/// `{"kind": "current"}`, `{"kind": "dataset", "path": "tum_fr1_desk", "index": 0}`,
/// `{"kind": "files", "color": "a/rgb.png", "depth": "a/depth.png"}`. Relative paths are
/// resolved against the cell directory, then each data root.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FrameRef {
    /// The service's current frame.
    Current,
    /// Frame `index` of a dataset directory.
    Dataset {
        /// Dataset directory.
        path: String,
        /// Frame index (default 0).
        #[serde(default)]
        index: usize,
    },
    /// A colour and a depth image file.
    Files {
        /// Colour image file.
        color: String,
        /// 16-bit depth image file.
        depth: String,
        /// Intrinsics JSON file.
        #[serde(default)]
        intrinsics: Option<String>,
        /// Depth units per metre.
        #[serde(default)]
        depth_scale: Option<f64>,
    },
}

/// An entry of the page's frame picker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameOption {
    /// What the picker shows, e.g. `"tum_fr1_desk, frame 0"`.
    pub title: String,
    /// What the page sends back to use it.
    pub frame: FrameRef,
}

/// The processed frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameInfo {
    /// Frame name (file stem or dataset index).
    pub name: String,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// A surveyed static object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StaticObject {
    /// Class label (`"dining table"`, `"surface"`).
    pub label: String,
    /// Detection score in `[0, 1]` (1 for geometric surfaces).
    pub score: f32,
    /// Box in image pixels.
    pub bbox: BBox,
    /// Mask centroid in pixels, when the mask is not empty.
    pub centroid_px: Option<[f64; 2]>,
    /// The mask's 3D geometry when depth covers it, flattened: `centroid_m` and `aabb_m`
    /// (camera frame), `centroid_world_m` and `aabb_world_m` (world frame, posed frames
    /// only); all `null` without depth.
    #[serde(flatten, with = "optional_fields")]
    pub geometry: Option<MaskGeometry>,
}

/// Whether a detection came from the static (offline) or dynamic (online) model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectKind {
    /// A static object of the survey.
    Static,
    /// A dynamic object found online.
    Dynamic,
}

/// A 2D detection drawn in the overlays.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detected {
    /// Class label.
    pub label: String,
    /// Score in `[0, 1]`.
    pub score: f32,
    /// Box in image pixels.
    pub bbox: BBox,
    /// Static or dynamic.
    pub kind: ObjectKind,
}

/// The answer for one requested dynamic object: where, on what, for which task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Answer {
    /// The dynamic object asked for.
    pub object: String,
    /// True when it was found in its regions (or by the fallback search).
    pub found: bool,
    /// Detection score, when found.
    pub score: Option<f32>,
    /// Box in image pixels, when found.
    pub bbox: Option<BBox>,
    /// The best instance's 3D geometry, flattened as in [`StaticObject`]; all `null`
    /// when not found or without depth.
    #[serde(flatten, with = "optional_fields")]
    pub geometry: Option<MaskGeometry>,
    /// The static object it lies on or in (from the ontology and the survey).
    pub on: Option<String>,
    /// The task it serves (from the ontology).
    pub task: Option<String>,
    /// The static objects whose regions were searched.
    pub searched: Vec<String>,
    /// A one-line human summary, e.g. `"screwdriver on table at (0.12, 0.05, 1.31) m"`.
    pub summary: String,
}

/// Images a job produced, as PNG file bytes (not in the JSON; served by URL).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Images {
    /// The frame with boxes and labels drawn.
    pub detections_png: Vec<u8>,
    /// The frame with the label image blended over it.
    pub masks_png: Vec<u8>,
    /// The label image itself, 16-bit greyscale class ids.
    pub labels_png: Vec<u8>,
}

/// One occupied octree leaf.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OctreeLeaf {
    /// Leaf centre, metres (camera frame).
    pub center_m: [f32; 3],
    /// Edge length, metres.
    pub size_m: f32,
    /// Class id in the scene's [`ClassTable`] (0 = unlabelled).
    pub label: u16,
}

/// The 3D part of a result: semantic cloud and octree leaves, labels from `classes`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene3d {
    /// The label space of `cloud.labels` and `leaves[..].label`.
    pub classes: ClassTable,
    /// Semantic point cloud (camera frame, metres) with colours and labels.
    pub cloud: PointCloud,
    /// Finest octree resolution, metres.
    pub resolution_m: f64,
    /// Occupied leaves.
    pub leaves: Vec<OctreeLeaf>,
}

/// The result of an offline survey.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurveyResult {
    /// The frame surveyed.
    pub frame: FrameInfo,
    /// The static objects found.
    pub objects: Vec<StaticObject>,
    /// Overlays (served under `/api/results/survey/*.png`).
    #[serde(skip)]
    pub images: Images,
    /// The static scene in 3D, when the service builds one.
    #[serde(skip)]
    pub scene: Option<Scene3d>,
}

/// The result of an online reconstruction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OnlineResult {
    /// The frame processed.
    pub frame: FrameInfo,
    /// The object asked for, `None` for "every dynamic object in the ontology".
    pub request: Option<String>,
    /// One answer per object searched.
    pub answers: Vec<Answer>,
    /// Every detection in the overlays (static and dynamic).
    pub detections: Vec<Detected>,
    /// Overlays (served under `/api/results/online/*.png`).
    #[serde(skip)]
    pub images: Images,
    /// The semantic cloud and octree.
    #[serde(skip)]
    pub scene: Scene3d,
}

/// The cell's live map as the page shows it (`GET /api/live`): what
/// [`semcell_live::LiveMap::view`] gives of the map `semcell live` saved in
/// `<cell>/live`, and its occupied leaves (`GET /api/live/leaves.bin`).
///
/// # Coordinate system
/// World frame of the posed frames the map was built from (z up), metres.
#[derive(Debug, Clone, Serialize)]
pub struct LiveSnapshot {
    /// Changes whenever the saved map does: its instances file's modification time,
    /// nanoseconds since the Unix epoch.
    pub version: u64,
    /// Counts, classes and instances.
    #[serde(flatten)]
    pub view: semcell_live::LiveView,
    /// The occupied leaves with their labels.
    #[serde(skip)]
    pub leaves: Vec<semcell_live::LiveLeaf>,
}
