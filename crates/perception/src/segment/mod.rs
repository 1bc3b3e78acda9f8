//! Segmentation: the design's two-stage pipeline (detect, then segment inside each box),
//! the raw full-frame baseline, and depth-based box segmentation.
//!
//! - [`Segmenter`]: a semantic segmentation model (DeepLabV3 MobileNetV2 VOC) loaded from
//!   its spec; it runs on an image and returns per-cell class scores ([`ScoreMap`]).
//! - [`segment_detections`] (two-stage): for each detection, crop its box (with a margin,
//!   clamped), stretch the crop to the segmenter's input, run, read the detection's
//!   class through the [`LabelMap`], threshold ([`MaskRule`]), and map the mask back to
//!   the full image ([`remap`], Eq. 4.1-4.4); [`segmenter_mask`] is that path for one
//!   box. Classes the segmenter does not know use depth ([`depth::segment_box`]) or the
//!   box itself ([`Method`]); [`SegmentConfig`] chooses per class.
//! - [`segment_raw`]: the segmenter on the whole frame, a label image and per-class masks.
//! - Masks go into COCO results files as run-length encodings with
//!   [`semcell_io::coco::Rle`] (pycocotools' format); see [`coco_results`]. A label image
//!   of the objects is [`label_image`]; overlays are in [`crate::draw`].
//!
//! ```
//! use semcell_core::{BBox, PixelWindow};
//! use semcell_perception::segment::ResizeMap;
//! // A 6x3 crop anchored at (10, 20), stretched to a 3x4 segmenter input.
//! let crop = PixelWindow::from_box(&BBox::new(10.3, 20.7, 15.2, 22.9), 0.0, 640, 480).unwrap();
//! let map = ResizeMap::new(crop, 3, 4);
//! // Eq. 4.1-4.4: x = 1.5 / 3 * 6 + 10, y = 2 / 4 * 3 + 20.
//! assert_eq!(map.orig_from_resized(1.5, 2.0), (13.0, 21.5));
//! ```

pub mod depth;
mod label_map;
mod lanes;
mod raw;
pub mod remap;
mod results;
mod scores;
mod segmenter;
mod two_stage;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use thiserror::Error;

pub use self::depth::{DepthSegConfig, DepthView};
pub use self::label_map::LabelMap;
pub use self::lanes::segmenter_masks;
pub use self::raw::{segment_raw, RawSegmentation};
pub use self::remap::{ResizeMap, Sampling};
pub use self::results::{coco_results, raw_results, SegmentResult};
pub use self::scores::ScoreMap;
pub use self::segmenter::{Segmenter, SegmenterOutput};
pub use self::two_stage::{
    label_image, segment_detections, segmenter_mask, segmenter_mask_via, SegmentTimings, Segmented,
    SegmentedDetection,
};
use crate::PerceptionError;

/// How one detection gets its mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The segmenter on the box crop (two-stage).
    Segmenter,
    /// Depth inside the box: support plane removed, connected region kept.
    Depth,
    /// The box itself, filled.
    Box,
}

impl Method {
    /// `"segmenter"`, `"depth"` or `"box"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Segmenter => "segmenter",
            Self::Depth => "depth",
            Self::Box => "box",
        }
    }
}

/// How the segmenter's class scores become a binary mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MaskRule {
    /// The pixel's (interpolated) arg-max class is the detection's class. The default:
    /// it is how DeepLab's own output is decoded, and it needs no tuned threshold.
    #[default]
    Argmax,
    /// The (interpolated) softmax probability of the class is at least
    /// [`SegmentConfig::min_probability`].
    Probability,
    /// The pixel's (interpolated) arg-max class is not the background (class 0): for a
    /// segmenter trained on the detector's own classes (`semcell train segmenter`), the
    /// detector names the class and the segmenter gives the extent, so a tool pixel
    /// the segmenter takes for another tool still counts.
    Foreground,
}

/// Everything the two-stage and raw segmentation need besides the models. The
/// defaults work; a TOML file (`semcell segment --config`) may override any field.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SegmentConfig {
    /// The crop is the box grown by this fraction of its width and height on each side
    /// (context for the segmenter), clamped to the image.
    pub margin_frac: f32,
    /// Keep only mask pixels inside the detection box (the margin is context only).
    pub clip_to_box: bool,
    /// Arg-max or probability threshold.
    pub mask_rule: MaskRule,
    /// Threshold for [`MaskRule::Probability`].
    pub min_probability: f32,
    /// How full-image pixels read the segmenter's grid (see [`remap`]).
    pub sampling: Sampling,
    /// Detector label to segmenter label.
    pub label_map: LabelMap,
    /// Per detector label, the method to use, overriding the automatic choice
    /// (segmenter when it knows the class, else `unknown_class`).
    pub methods: BTreeMap<String, Method>,
    /// Method for classes the segmenter does not know (or when there is no segmenter).
    /// [`Method::Depth`] falls back to [`Method::Box`] when the frame has no depth.
    pub unknown_class: Method,
    /// Depth-based segmentation parameters.
    pub depth: DepthSegConfig,
}

impl Default for SegmentConfig {
    fn default() -> Self {
        Self {
            margin_frac: 0.1,
            clip_to_box: true,
            mask_rule: MaskRule::Argmax,
            min_probability: 0.5,
            sampling: Sampling::Bilinear,
            label_map: LabelMap::default(),
            methods: BTreeMap::new(),
            unknown_class: Method::Depth,
            depth: DepthSegConfig::default(),
        }
    }
}

impl SegmentConfig {
    /// Reads a TOML config; unknown keys are errors naming the key and the file.
    pub fn from_file(path: &Path) -> Result<Self, SegmentError> {
        let text = std::fs::read_to_string(path).map_err(|e| SegmentError::Config {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        toml::from_str(&text).map_err(|e| {
            // One line: "line N: <message>" (toml's Display draws the source lines).
            let line = e.span().map(|s| text[..s.start].matches('\n').count() + 1);
            SegmentError::Config {
                path: path.to_path_buf(),
                message: match line {
                    Some(n) => format!("line {n}: {}", e.message()),
                    None => e.message().to_string(),
                },
            }
        })
    }
}

/// Errors of segmentation.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// Loading or running the model failed.
    #[error(transparent)]
    Model(#[from] PerceptionError),
    /// The model is not a segmenter, or its output does not fit its spec.
    #[error("segmenter {path:?}: {message}")]
    Segmenter {
        /// The model file.
        path: PathBuf,
        /// What is wrong, with the shapes involved.
        message: String,
    },
    /// A class is set to the segmenter, which is absent or does not know the class.
    #[error("class {label:?} is set to the segmenter, which {reason}")]
    SegmenterClass {
        /// The detector label.
        label: String,
        /// "was not given" or "does not know it".
        reason: String,
    },
    /// An image operation failed (a crop outside the image).
    #[error(transparent)]
    Image(#[from] semcell_core::CoreError),
    /// A segmentation config file is unreadable or invalid.
    #[error("segmentation config {path:?}: {message}")]
    Config {
        /// The config file.
        path: PathBuf,
        /// The parser's message (naming an unknown key, with its line).
        message: String,
    },
    /// A class is set to depth segmentation but there is no depth image.
    #[error("class {label:?} is set to depth segmentation, but the input has no depth image")]
    NoDepth {
        /// The detector label.
        label: String,
    },
    /// The depth image does not match the colour image.
    #[error("depth image is {depth_width}x{depth_height}, colour image {width}x{height}")]
    DepthSize {
        /// Colour width.
        width: u32,
        /// Colour height.
        height: u32,
        /// Depth width.
        depth_width: u32,
        /// Depth height.
        depth_height: u32,
    },
}

impl SegmentError {
    /// True when the error is caused by the user's input (a bad file, spec, config or
    /// argument), not by a runtime failure; the CLI maps these to exit code 2.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Self::Model(e) => e.is_bad_input(),
            _ => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_round_trips_through_toml_and_names_unknown_keys() {
        let config = SegmentConfig::default();
        let text = toml::to_string(&config).unwrap();
        let back: SegmentConfig = toml::from_str(&text).unwrap();
        assert_eq!(back, config);
        let dir = std::env::temp_dir().join(format!("semcell-segcfg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("seg.toml");
        std::fs::write(
            &path,
            "mask_rule = \"probability\"\n[depth]\nmax_step = 0.1\n",
        )
        .unwrap();
        let err = SegmentConfig::from_file(&path).unwrap_err().to_string();
        assert!(err.contains("seg.toml") && err.contains("line 3"), "{err}");
        assert!(err.contains("max_step") && !err.contains('\n'), "{err}");
        std::fs::write(&path, "[methods]\ncup = \"depth\"\n").unwrap();
        let c = SegmentConfig::from_file(&path).unwrap();
        assert_eq!(c.methods["cup"], Method::Depth);
        assert_eq!(c.margin_frac, SegmentConfig::default().margin_frac);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
