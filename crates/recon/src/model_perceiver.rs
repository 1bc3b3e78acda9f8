//! The real perception pipeline: an ONNX detector on each region's crop, boxes mapped
//! back to the full frame by adding the crop's anchor (Eq. 4.3-4.4), then per-box
//! segmentation inside the same crop: DeepLabV3 for the classes it knows (through the
//! COCO -> VOC label map), depth-based segmentation for the others
//! ([`semcell_perception::segment::segment_detections`]).
//!
//! Segmentation runs on the crop too, so even its context margin never reaches a
//! pixel outside the regions.
//!
//! The pipeline times its own stages ([`StageTimings`] per detector run,
//! [`SegmentTimings`] per segmentation call); a [`StageObserver`] given with
//! [`ModelPerceiver::with_observer`] receives them as they happen (the timing trials
//! sum them per run).

use std::sync::Arc;

use semcell_core::{BBox, RgbdFrame};
use semcell_perception::backend::BackendOptions;
use semcell_perception::segment::{
    segment_detections, DepthView, SegmentConfig, SegmentTimings, Segmented, Segmenter,
};
use semcell_perception::{Detector, ModelDirs, StageTimings};

use crate::perceiver::{Perceiver, Perception};
use crate::windows::{perceive_windows, CropObject};
use crate::Result;

/// The default detector's spec name (`semcell models fetch` installs it).
pub const DEFAULT_DETECTOR: &str = "yolov12n";
/// The detector committed with the repository (YOLOX-nano, Apache-2.0, `models/`): the
/// default when [`DEFAULT_DETECTOR`] has not been fetched.
pub const EMBEDDED_DETECTOR: &str = "yolox-nano";
/// The default segmenter's spec name (from the shared models, when present).
pub const DEFAULT_SEGMENTER: &str = "deeplabv3";

/// A mask with fewer pixels than this fraction of its box is a failed segmentation
/// (depth-based masks can collapse onto a few pixels) and is replaced by the box.
pub const MIN_MASK_FRAC: f32 = 0.02;

/// Receives the stage times of a [`ModelPerceiver`] as it runs, from whichever thread
/// calls [`Perceiver::perceive`] (hence `Send + Sync` and `&self`).
pub trait StageObserver: Send + Sync {
    /// One detector run (one per search window).
    fn detected(&self, timings: &StageTimings);
    /// One segmentation call: the wanted boxes of one window (not called for a window
    /// without any).
    fn segmented(&self, timings: &SegmentTimings);
}

/// A detector with an optional segmenter, loaded once and used for many frames.
pub struct ModelPerceiver {
    detector: Detector,
    segmenter: Option<Arc<Segmenter>>,
    config: SegmentConfig,
    name: String,
    observer: Option<Arc<dyn StageObserver>>,
}

impl std::fmt::Debug for ModelPerceiver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ModelPerceiver")
            .field("name", &self.name)
            .finish_non_exhaustive()
    }
}

/// True when the spec `name` and its model and label files are on the models path.
fn installed(dirs: &ModelDirs, name: &str) -> bool {
    dirs.find(name)
        .is_ok_and(|m| m.model_present() && m.labels_path.is_some())
}

impl ModelPerceiver {
    /// Wraps loaded models (the segmenter may be shared, e.g. with a raw-mode perceiver).
    pub fn new(
        detector: Detector,
        segmenter: Option<Arc<Segmenter>>,
        config: SegmentConfig,
    ) -> Self {
        let name = match &segmenter {
            Some(s) => format!(
                "{} + {} (two-stage; depth-based for classes {} lacks)",
                file_stem(&detector.model().path),
                file_stem(&s.model().path),
                file_stem(&s.model().path)
            ),
            None => format!(
                "{} + depth-based box segmentation",
                file_stem(&detector.model().path)
            ),
        };
        Self {
            detector,
            segmenter,
            config,
            name,
            observer: None,
        }
    }

    /// The same perceiver, with its stage times sent to `observer`.
    pub fn with_observer(mut self, observer: Arc<dyn StageObserver>) -> Self {
        self.observer = Some(observer);
        self
    }

    /// Loads the detector `detector` and, when given, the segmenter `segmenter` (spec
    /// names or spec paths) from the models search path.
    pub fn load(
        dirs: &ModelDirs,
        detector: &str,
        segmenter: Option<&str>,
        backend: &BackendOptions,
        config: SegmentConfig,
    ) -> Result<Self> {
        let detector = Detector::load(&dirs.find(detector)?, backend)?;
        let segmenter = match segmenter {
            Some(name) => Some(Arc::new(Segmenter::load(&dirs.find(name)?, backend)?)),
            None => None,
        };
        Ok(Self::new(detector, segmenter, config))
    }

    /// True when the default detector's model file is installed.
    pub fn default_installed(dirs: &ModelDirs) -> bool {
        installed(dirs, DEFAULT_DETECTOR)
    }

    /// The detector the default perception runs: [`DEFAULT_DETECTOR`] when it has been
    /// fetched, else the committed [`EMBEDDED_DETECTOR`]; `None` when neither is on the
    /// models path.
    pub fn default_detector(dirs: &ModelDirs) -> Option<&'static str> {
        [DEFAULT_DETECTOR, EMBEDDED_DETECTOR]
            .into_iter()
            .find(|name| installed(dirs, name))
    }

    /// The detector.
    pub fn detector(&self) -> &Detector {
        &self.detector
    }

    /// The segmenter, when there is one.
    pub fn segmenter(&self) -> Option<&Arc<Segmenter>> {
        self.segmenter.as_ref()
    }

    /// The segmentation config.
    pub fn config(&self) -> &SegmentConfig {
        &self.config
    }
}

fn file_stem(p: &std::path::Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

impl Perceiver for ModelPerceiver {
    fn describe(&self) -> String {
        self.name.clone()
    }

    fn labels(&self) -> Vec<String> {
        self.detector.labels().to_vec()
    }

    /// Half the detector input's shorter side: no crop is enlarged more than 2x.
    fn min_window_side(&self) -> u32 {
        let input = self.detector.input();
        input.width.min(input.height) / 2
    }

    fn perceive(
        &self,
        frame: &RgbdFrame,
        classes: &[String],
        regions: Option<&[BBox]>,
    ) -> Result<Perception> {
        perceive_windows(frame, regions, |crop, _window| {
            let found = self.detector.detect(&crop.color)?;
            if let Some(o) = &self.observer {
                o.detected(&found.timings);
            }
            let wanted: Vec<_> = found
                .detections
                .into_iter()
                .filter(|d| classes.contains(&d.label))
                .collect();
            if wanted.is_empty() {
                return Ok(Vec::new());
            }
            let segmented = segment_detections(
                &crop.color,
                crop_depth(crop).as_ref(),
                &wanted,
                self.segmenter.as_deref(),
                &self.config,
            )?;
            if let Some(o) = &self.observer {
                o.segmented(&segmented.timings);
            }
            tracing::debug!(
                frame = %frame.name,
                found = segmented.objects.len(),
                "model perception in a window"
            );
            Ok(crop_objects(segmented))
        })
    }
}

/// The depth of a crop for depth-based segmentation, `None` when it holds no
/// measurement at all (a colour-only frame).
fn crop_depth(crop: &RgbdFrame) -> Option<DepthView<'_>> {
    let has_depth = crop.depth.pixels().iter().any(|&d| d != 0 && d != u16::MAX);
    has_depth.then(|| DepthView::from_frame(crop))
}

/// The crop objects of a two-stage result. A mask covering almost none of its box
/// ([`MIN_MASK_FRAC`]) is a failed segmentation (depth-based masks can collapse onto a
/// few pixels): the box is a better estimate of where the object is.
fn crop_objects(segmented: Segmented) -> Vec<CropObject> {
    segmented
        .objects
        .into_iter()
        .map(|s| {
            let d = s.object.detection;
            let mut mask = s.object.mask;
            if (mask.count() as f32) < MIN_MASK_FRAC * d.bbox.area() {
                tracing::warn!(label = %d.label, pixels = mask.count(), "mask collapsed; using the box");
                let (w, h) = mask.size();
                mask = semcell_core::Mask::from_fn(w, h, |x, y| d.bbox.contains_pixel(x, y));
            }
            CropObject {
                detection: d,
                mask,
                key: None,
            }
        })
        .collect()
}
