//! COCO-style results of segmentation: one JSON object per detection with its box,
//! score and RLE mask (pycocotools' `loadRes` reads them; the extra fields are ignored).

use semcell_io::coco::{Rle, RleJson};
use serde::Serialize;

use super::{Method, RawSegmentation, SegmentedDetection};
use crate::labels::category_id;

/// One entry of a segmentation results file.
///
/// # Units
/// `bbox` is COCO `[x, y, w, h]` in pixels; `area` is the mask's pixel count;
/// `centroid_px` the mean `(x, y)` of the mask pixels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SegmentResult {
    /// The image's id.
    pub image_id: i64,
    /// COCO category id (original 91-id numbering for COCO-80 detectors).
    pub category_id: u32,
    /// Detector label.
    pub label: String,
    /// Detection score.
    pub score: f32,
    /// Detection box.
    pub bbox: [f32; 4],
    /// Mask as compressed COCO RLE.
    pub segmentation: RleJson,
    /// Mask area in pixels.
    pub area: u64,
    /// Mask centroid, `None` for an empty mask.
    pub centroid_px: Option<[f64; 2]>,
    /// How the mask was made.
    pub method: Method,
}

/// The results entries of one image's segmented detections, in input order.
/// `detector_labels` decides the category ids (see [`category_id`]).
pub fn coco_results(
    image_id: i64,
    objects: &[SegmentedDetection],
    detector_labels: &[String],
) -> Vec<SegmentResult> {
    objects
        .iter()
        .map(|o| {
            let d = &o.object.detection;
            let rle = Rle::from_mask(&o.object.mask);
            SegmentResult {
                image_id,
                category_id: category_id(detector_labels, d.class_index),
                label: d.label.clone(),
                score: d.score,
                bbox: d.bbox.to_xywh(),
                area: rle.area(),
                segmentation: rle.to_json(),
                centroid_px: o.object.centroid_px,
                method: o.method,
            }
        })
        .collect()
}

/// The results entries of a raw (full-frame) segmentation: one per class present, with
/// the class index as category id, score 1 (the segmenter gives no instance score) and
/// the class mask's bounding box.
pub fn raw_results(image_id: i64, raw: &RawSegmentation) -> Vec<SegmentResult> {
    raw.class_masks()
        .into_iter()
        .map(|(class, mask)| {
            let rle = Rle::from_mask(&mask);
            let b = rle.to_bbox();
            SegmentResult {
                image_id,
                category_id: class as u32,
                label: raw
                    .class_names
                    .get(class as usize)
                    .cloned()
                    .unwrap_or_default(),
                score: 1.0,
                bbox: [b[0] as f32, b[1] as f32, b[2] as f32, b[3] as f32],
                area: rle.area(),
                segmentation: rle.to_json(),
                centroid_px: mask.centroid(),
                method: Method::Segmenter,
            }
        })
        .collect()
}
