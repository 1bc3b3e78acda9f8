//! The two-stage pipeline: a [`Segmenter`] run on each detection's crop, masks mapped
//! back to the full image, with depth or box masks for the classes it does not know.

use std::ops::AddAssign;
use std::time::{Duration, Instant};

use semcell_core::{
    BBox, Detection, Image, LabelImage, Mask, PixelWindow, RgbImage, SegmentedObject,
};

use super::lanes::segmenter_masks;
use super::remap::{argmax_mask, foreground_mask, probability_mask};
use super::SegmenterOutput;
use super::{
    depth, DepthView, MaskRule, Method, ResizeMap, SegmentConfig, SegmentError, Segmenter,
};
use crate::backend::{RunWidth, Tensor};

/// One detection with its mask and how the mask was made.
#[derive(Debug, Clone)]
pub struct SegmentedDetection {
    /// The detection, its full-image mask and the mask centroid.
    pub object: SegmentedObject,
    /// The method that produced the mask.
    pub method: Method,
}

/// Wall time of the segmentation stages, summed over the objects.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SegmentTimings {
    /// Cropping each box and stretching/normalising it to the segmenter input.
    pub crop_resize: Duration,
    /// Segmenter runs.
    pub inference: Duration,
    /// Thresholding and mapping masks back to the full image (Eq. 4.1-4.4).
    pub remap: Duration,
    /// Depth-based and box masks.
    pub depth: Duration,
}

impl AddAssign for SegmentTimings {
    fn add_assign(&mut self, o: Self) {
        self.crop_resize += o.crop_resize;
        self.inference += o.inference;
        self.remap += o.remap;
        self.depth += o.depth;
    }
}

impl SegmentTimings {
    /// Sum of the stages.
    pub fn total(&self) -> Duration {
        self.crop_resize + self.inference + self.remap + self.depth
    }
}

/// The masks of one frame's detections.
#[derive(Debug, Clone, Default)]
pub struct Segmented {
    /// One entry per input detection, in input order.
    pub objects: Vec<SegmentedDetection>,
    /// Per-stage wall time.
    pub timings: SegmentTimings,
}

/// The two-stage pipeline on one image: a full-image mask for every detection.
///
/// Each detection's method is `config.methods[label]` when set; otherwise
/// [`Method::Segmenter`] when a segmenter is given and knows the class (through
/// `config.label_map`), else `config.unknown_class`. An automatic [`Method::Depth`]
/// without a depth image, or one that finds no valid depth in the box, falls back to
/// [`Method::Box`] (logged); an explicitly requested method that cannot run is an error.
pub fn segment_detections(
    image: &RgbImage,
    depth: Option<&DepthView>,
    detections: &[Detection],
    segmenter: Option<&Segmenter>,
    config: &SegmentConfig,
) -> Result<Segmented, SegmentError> {
    let (w, h) = image.size();
    if let Some(d) = depth {
        if d.depth.size() != (w, h) {
            return Err(SegmentError::DepthSize {
                width: w,
                height: h,
                depth_width: d.depth.width(),
                depth_height: d.depth.height(),
            });
        }
    }
    // The method of each detection, and the segmenter jobs (run together, below).
    let mut methods = Vec::with_capacity(detections.len());
    let mut jobs = Vec::new();
    for det in detections {
        let explicit = config.methods.get(&det.label).copied();
        let seg_class = segmenter.and_then(|s| config.label_map.resolve(&det.label, s.labels()));
        let method = explicit.unwrap_or(if seg_class.is_some() {
            Method::Segmenter
        } else {
            config.unknown_class
        });
        if method == Method::Segmenter {
            match seg_class {
                Some(class) if segmenter.is_some() => jobs.push((det.bbox, class)),
                _ => {
                    return Err(SegmentError::SegmenterClass {
                        label: det.label.clone(),
                        reason: if segmenter.is_some() {
                            "does not know it (see label_map)".into()
                        } else {
                            "was not given".into()
                        },
                    })
                }
            }
        }
        methods.push((method, explicit));
    }
    let mut out = Segmented::default();
    let mut seg_masks = match segmenter {
        Some(seg) if !jobs.is_empty() => {
            segmenter_masks(image, &jobs, seg, config, &mut out.timings)?.into_iter()
        }
        _ => Vec::new().into_iter(),
    };
    for (det, (mut method, explicit)) in detections.iter().zip(methods) {
        let mask = match method {
            Method::Segmenter => seg_masks.next().expect("one segmenter mask per job"),
            Method::Depth => {
                let t0 = Instant::now();
                let found = match depth {
                    Some(d) => depth::segment_box(d, &det.bbox, &config.depth).map(|s| s.mask),
                    None if explicit == Some(Method::Depth) => {
                        return Err(SegmentError::NoDepth {
                            label: det.label.clone(),
                        })
                    }
                    None => None,
                };
                let mask = found.unwrap_or_else(|| {
                    if depth.is_some() {
                        tracing::warn!(label = %det.label, "no valid depth in the box; using the box as mask");
                    }
                    method = Method::Box;
                    box_mask(&det.bbox, w, h)
                });
                out.timings.depth += t0.elapsed();
                mask
            }
            Method::Box => {
                let t0 = Instant::now();
                let mask = box_mask(&det.bbox, w, h);
                out.timings.depth += t0.elapsed();
                mask
            }
        };
        tracing::debug!(label = %det.label, method = method.name(), pixels = mask.count(), "segmented");
        out.objects.push(SegmentedDetection {
            object: SegmentedObject::new(det.clone(), mask),
            method,
        });
    }
    Ok(out)
}

/// The segmenter's full-image mask of segmenter class `class` inside `bbox`: crop (with
/// `config.margin_frac`, clamped), stretch, run, threshold (`config.mask_rule`) and map
/// back (Eq. 4.1-4.4), clipped to the box when `config.clip_to_box`. Stage times are
/// added to `timings`. An empty mask when the box is outside the image.
pub fn segmenter_mask(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Mask, SegmentError> {
    segmenter_mask_via(image, bbox, seg, class, config, timings, None)
}

/// [`segmenter_mask`] with the crop first resized to `via` (bilinear, as OpenCV's
/// INTER_LINEAR) before the segmenter's own preprocessing stretches it to the model's
/// input: the segmenter then sees the detail of a `via`-sized input (the input-size
/// sweep's emulation). `None` is [`segmenter_mask`]; the resize counts as crop/resize.
pub fn segmenter_mask_via(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
    via: Option<(u32, u32)>,
) -> Result<Mask, SegmentError> {
    let how = (via, RunWidth::Budget);
    crop_mask(image, bbox, seg, class, config, timings, how)
}

/// [`segmenter_mask_via`] with the run's width: `how` = (`via`, threads).
pub(super) fn crop_mask(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
    (via, width): (Option<(u32, u32)>, RunWidth),
) -> Result<Mask, SegmentError> {
    let Some(crop) = crop_input(image, bbox, seg, config, via, timings)? else {
        return Ok(Mask::filled(image.width(), image.height(), false));
    };
    let t0 = Instant::now();
    let output = seg.run_tensor_with(crop.input, width)?;
    timings.inference += t0.elapsed();
    Ok(crop_output_mask(
        &output,
        &crop.window,
        image,
        bbox,
        seg,
        class,
        config,
        timings,
    ))
}

/// One box's segmenter input: the crop window in the image and the prepared tensor.
pub(super) struct CropInput {
    /// The crop (the box with its margin, clamped to the image).
    pub window: PixelWindow,
    /// The crop stretched and normalised to the segmenter's input.
    pub input: Tensor,
}

/// Crops `bbox` (with `config.margin_frac`, clamped), resized to `via` first when given,
/// and prepares it for `seg`; `None` when the box is outside the image. The time counts
/// as crop/resize.
pub(super) fn crop_input(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    config: &SegmentConfig,
    via: Option<(u32, u32)>,
    timings: &mut SegmentTimings,
) -> Result<Option<CropInput>, SegmentError> {
    let (w, h) = image.size();
    let Some(window) = PixelWindow::from_box(bbox, config.margin_frac, w, h) else {
        return Ok(None);
    };
    let t0 = Instant::now();
    let crop = image.crop(&window)?;
    let input = match via {
        None => seg.prepare(&crop),
        Some((vw, vh)) => seg.prepare(&crate::resize_bilinear(&crop, vw, vh)),
    };
    timings.crop_resize += t0.elapsed();
    Ok(Some(CropInput { window, input }))
}

/// The full-image mask of class `class` from a crop's scores: threshold
/// (`config.mask_rule`) and map back (Eq. 4.1-4.4), clipped to the box when
/// `config.clip_to_box`. The time counts as remap.
#[allow(clippy::too_many_arguments)]
pub(super) fn crop_output_mask(
    output: &SegmenterOutput,
    window: &PixelWindow,
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Mask {
    let t0 = Instant::now();
    let (w, h) = image.size();
    let scores = output.scores();
    let map = ResizeMap::new(*window, scores.width() as u32, scores.height() as u32);
    let mut mask = match config.mask_rule {
        MaskRule::Argmax => argmax_mask(&scores, class, &map, config.sampling, w, h),
        MaskRule::Foreground => foreground_mask(&scores, &map, config.sampling, w, h),
        MaskRule::Probability => {
            let grid = if seg.outputs_logits() {
                scores.probability_grid(class)
            } else {
                scores.channel_grid(class)
            };
            probability_mask(
                &scores,
                &grid,
                config.min_probability,
                &map,
                config.sampling,
                w,
                h,
            )
        }
    };
    if config.clip_to_box {
        clip_to_box(&mut mask, bbox, window);
    }
    timings.remap += t0.elapsed();
    mask
}

/// Clears the mask pixels of `window` whose centre lies outside `bbox`.
fn clip_to_box(mask: &mut Mask, bbox: &BBox, window: &PixelWindow) {
    for (x, y) in window.pixels() {
        if !bbox.contains_pixel(x, y) {
            mask.set(x, y, false);
        }
    }
}

/// The pixels whose centre lies inside `bbox`.
pub(crate) fn box_mask(bbox: &BBox, width: u32, height: u32) -> Mask {
    Mask::from_fn(width, height, |x, y| bbox.contains_pixel(x, y))
}

/// A label image of the objects: id `class_index + 1` of the detector's labels (0 =
/// none, as [`semcell_core::LABEL_NONE`]); where masks overlap, the higher score wins.
pub fn label_image(objects: &[SegmentedDetection], width: u32, height: u32) -> LabelImage {
    let mut labels = Image::filled(width, height, semcell_core::LABEL_NONE);
    let mut order: Vec<&SegmentedDetection> = objects.iter().collect();
    order.sort_by(|a, b| {
        a.object
            .detection
            .score
            .total_cmp(&b.object.detection.score)
    });
    for o in order {
        if o.object.mask.size() != (width, height) {
            continue;
        }
        let id = o.object.detection.class_index as u16 + 1;
        for (l, &m) in labels.pixels_mut().iter_mut().zip(o.object.mask.pixels()) {
            if m {
                *l = id;
            }
        }
    }
    labels
}
