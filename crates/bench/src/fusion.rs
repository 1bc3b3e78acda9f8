//! Fusion speed (`semcell bench fusion`): a posed RGB-D sequence fused into a fresh map
//! at several leaf sizes, on one thread and on N, timed in-process, so that
//! `bench/fusion_peer.py` can time OctoMap's `insertPointCloud` (pyoctomap) and Open3D's
//! TSDF integration on the same frames, poses and points, side by side.
//!
//! Cases, each the whole sequence into an empty map, frame after frame:
//! - `fusion`: the live map's integrate path,
//!   [`semcell_map::fusion::integrate_labelled_frame`] (occupancy as OctoMap plus the
//!   per-leaf class evidence of Eq. F.1-F.4) with the perceived class and score
//!   images ([`semcell_live::paint_labels`]), people excluded as the live map does;
//! - `occupancy`: the same points into an occupancy-only tree
//!   ([`semcell_map::integrate::insert_frame`]: what OctoMap's `OcTree` stores);
//! - `live`: [`semcell_live::LiveMap::process`], the whole per-frame step after
//!   perception (fusion, association, instances, change tests).
//!
//! Each case runs `warmup` untimed and `repeats` timed passes over the sequence; a
//! pass's figure is its total time divided by its frames (ms per frame), summarised
//! over the passes ([`Summary`]). Perception runs once per frame before any timing.
//!
//! ```
//! use semcell_bench::fusion::{FusionBench, Case};
//! let b = FusionBench::default();
//! assert_eq!(b.resolutions_m, vec![0.01, 0.02, 0.05]);
//! assert_eq!(Case::ALL.len(), 3);
//! ```

pub mod export;
mod measure;

pub use measure::run;

use semcell_core::{ClassTable, Image, LabelImage, RgbdFrame, SegmentedObject, LABEL_NONE};
use semcell_live::{paint_labels, LiveConfig};
use semcell_map::cloud::CloudConfig;
use semcell_map::fusion::FusionConfig;
use semcell_map::integrate::InsertConfig;
use semcell_recon::Perceiver;
use serde::Serialize;

use crate::trials::Summary;

/// Errors of the fusion bench.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FusionBenchError {
    /// Nothing to measure, or a setting out of range.
    #[error("fusion bench: {0}")]
    Config(String),
    /// A frame could not be fused.
    #[error("fusion bench, frame {frame:?}: {message}")]
    Frame {
        /// Frame name.
        frame: String,
        /// What went wrong.
        message: String,
    },
    /// Writing the peers' input failed.
    #[error(transparent)]
    Io(#[from] semcell_io::IoError),
}

fn frame_error(f: &BenchFrame, e: impl std::fmt::Display) -> FusionBenchError {
    FusionBenchError::Frame {
        frame: f.frame.name.clone(),
        message: e.to_string(),
    }
}

/// What is measured and how.
///
/// # Units
/// Metres.
#[derive(Debug, Clone, Serialize)]
pub struct FusionBench {
    /// Leaf sizes.
    pub resolutions_m: Vec<f64>,
    /// Thread counts (each case runs in a rayon pool of that size).
    pub threads: Vec<usize>,
    /// Untimed passes over the sequence per case.
    pub warmup: usize,
    /// Timed passes per case.
    pub repeats: usize,
    /// Back-projection (truncation, stride) and insertion (ray casting, max range), the
    /// live map's settings otherwise.
    pub fusion: FusionConfig,
    /// Classes never integrated (the live map's people).
    pub person_classes: Vec<String>,
}

impl Default for FusionBench {
    fn default() -> Self {
        Self {
            resolutions_m: vec![0.01, 0.02, 0.05],
            threads: vec![1, available_threads()],
            warmup: 1,
            repeats: 3,
            fusion: FusionConfig {
                cloud: CloudConfig {
                    max_depth_m: 4.0,
                    stride: 1,
                    to_world: false,
                },
                insert: InsertConfig {
                    max_range_m: Some(4.0),
                    ..InsertConfig::default()
                },
                ..FusionConfig::default()
            },
            person_classes: LiveConfig::default().person_classes,
        }
    }
}

/// The machine's hardware threads.
pub fn available_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// One frame with its perception, as the live map would fuse it.
#[derive(Debug, Clone)]
pub struct BenchFrame {
    /// The posed frame.
    pub frame: RgbdFrame,
    /// The perceived objects (full-image masks).
    pub objects: Vec<SegmentedObject>,
    /// Class id per pixel ([`LABEL_NONE`] where nothing was perceived).
    pub labels: LabelImage,
    /// Score per pixel.
    pub scores: Image<f32>,
}

impl BenchFrame {
    /// Fraction of the pixels with a label.
    pub fn labelled_fraction(&self) -> f64 {
        let n = self.labels.pixels().len().max(1);
        self.labels
            .pixels()
            .iter()
            .filter(|&&l| l != LABEL_NONE)
            .count() as f64
            / n as f64
    }
}

/// Perceives every frame once with `perceiver` (all its classes) and paints the class
/// and score images, interning class names into `classes`.
pub fn perceive_frames(
    frames: Vec<RgbdFrame>,
    perceiver: &dyn Perceiver,
    classes: &mut ClassTable,
) -> Result<Vec<BenchFrame>, semcell_recon::ReconError> {
    let wanted = perceiver.labels();
    frames
        .into_iter()
        .map(|frame| {
            let objects = perceiver.perceive(&frame, &wanted, None)?.objects;
            let (labels, scores) = paint_labels(&frame, &objects, classes);
            Ok(BenchFrame {
                frame,
                objects,
                labels,
                scores,
            })
        })
        .collect()
}

/// A measured case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Case {
    /// The live map's integrate path: occupancy and class evidence.
    Fusion,
    /// Occupancy only, the same points.
    Occupancy,
    /// The live map's whole step after perception.
    Live,
}

impl Case {
    /// Every case, in report order.
    pub const ALL: [Case; 3] = [Case::Fusion, Case::Occupancy, Case::Live];

    /// The case's name in tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Case::Fusion => "fusion",
            Case::Occupancy => "occupancy",
            Case::Live => "live",
        }
    }
}

/// One case at one leaf size and thread count.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Leaf size, metres.
    pub resolution_m: f64,
    /// Threads of the pool it ran in.
    pub threads: usize,
    /// Milliseconds per frame over the timed passes.
    pub ms_per_frame: Summary,
    /// Points inserted per frame (mean).
    pub points_per_frame: f64,
    /// Leaves of the final map.
    pub leaves: usize,
    /// Occupied leaves of the final map.
    pub occupied_leaves: usize,
    /// Occupied leaves with a class (fusion and live).
    pub labelled_leaves: usize,
}
