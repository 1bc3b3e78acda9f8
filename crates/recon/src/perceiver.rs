//! The [`Perceiver`] trait: a frame, the classes wanted and optional regions of interest
//! in, segmented objects in full-image pixels out, with the pixels it examined.
//!
//! Implementations see only crops: [`crate::windows::perceive_windows`] cuts the frame
//! into the regions' pixel windows, hands each crop to the implementation and pastes
//! what it finds back at the crop's anchor (Eq. 4.3-4.4), so no pixel outside the
//! regions can be searched, and [`Perception::examined`] records exactly which were.
//!
//! # Coordinate system
//! Boxes and masks in full-image pixels, `[x0, x1) x [y0, y1)`.

use semcell_core::{BBox, Mask, RgbdFrame, SegmentedObject};

use crate::Result;

/// What a perceiver found in one frame.
#[derive(Debug, Clone)]
pub struct Perception {
    /// Objects by decreasing score, masks and boxes in full-image pixels.
    pub objects: Vec<SegmentedObject>,
    /// The pixels handed to the perceiver (the union of the search windows).
    pub examined: Mask,
}

impl Perception {
    /// Number of pixels examined.
    pub fn examined_px(&self) -> usize {
        self.examined.count()
    }
}

/// Finds objects of given classes in a frame, optionally only inside regions.
///
/// Implementations: [`crate::ModelPerceiver`] (an ONNX detector, then per-box
/// segmentation) and [`crate::OraclePerceiver`] (the synthetic cell's truth labels).
pub trait Perceiver: Send + Sync {
    /// A short description for logs and provenance records (`"yolov12n + deeplabv3"`).
    fn describe(&self) -> String;

    /// The class names it can find.
    fn labels(&self) -> Vec<String>;

    /// Objects of `classes` in `frame`; with `regions`, only inside those boxes
    /// (full-image pixels; clipped to the image).
    fn perceive(
        &self,
        frame: &RgbdFrame,
        classes: &[String],
        regions: Option<&[BBox]>,
    ) -> Result<Perception>;

    /// The smallest side, pixels, of a region window worth a run, for callers that
    /// choose their own regions (the live map's gate grows smaller ones to it): a
    /// network resizes every crop to its input whatever the crop's size, so a small
    /// crop shows its objects enlarged beyond what the network was taught on. 0 (the
    /// default): any size.
    fn min_window_side(&self) -> u32 {
        0
    }
}
