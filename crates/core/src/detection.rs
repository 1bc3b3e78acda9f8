use serde::{Deserialize, Serialize};

use crate::{BBox, Mask};

/// One detected object, in original image pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// Index into the detector's label list.
    pub class_index: usize,
    /// The label name (`"dining table"`).
    pub label: String,
    /// Confidence in `[0, 1]`.
    pub score: f32,
    /// Box in original image pixels.
    pub bbox: BBox,
}

/// A detection with its full-image mask: the result of the two-stage pipeline.
#[derive(Debug, Clone)]
pub struct SegmentedObject {
    /// The detection the mask belongs to.
    pub detection: Detection,
    /// Full-image binary mask (same size as the frame).
    pub mask: Mask,
    /// Mean `(x, y)` pixel of the mask, `None` when the mask is empty.
    pub centroid_px: Option<[f64; 2]>,
}

impl SegmentedObject {
    /// Wraps a detection and its mask, computing the mask centroid.
    pub fn new(detection: Detection, mask: Mask) -> Self {
        let centroid_px = mask.centroid();
        Self {
            detection,
            mask,
            centroid_px,
        }
    }
}
