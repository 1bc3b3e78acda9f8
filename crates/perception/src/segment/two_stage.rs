//! The two-stage pipeline: a [`Segmenter`] run on each detection's crop, masks mapped
//! back to the full image, with depth or box masks for the classes it does not know.

use std::ops::AddAssign;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use semcell_core::{
    BBox, Detection, Image, LabelImage, Mask, PixelWindow, RgbImage, SegmentedObject,
};

use super::remap::{argmax_mask, probability_mask};
use super::{
    depth, DepthView, MaskRule, Method, ResizeMap, SegmentConfig, SegmentError, Segmenter,
};
use crate::backend::RunWidth;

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

/// The segmenter's full-image masks of `jobs` (box, segmenter class), in order, each as
/// [`segmenter_mask`] makes it. The crops run side by side on the segmenter's lanes
/// ([`Segmenter::lanes`], one worker thread each, a lane's share of the threads): while
/// one crop is in inference the next one is cropped and stretched, or the last one
/// mapped back. A crop that would run alone (one job, or the last of an odd count on
/// two lanes: `jobs % lanes == 1`) runs after them with the whole budget instead of
/// leaving the other lanes' cores idle. Stage times are summed over the crops into
/// `timings` (so with several lanes they add up to more than the wall time).
pub fn segmenter_masks(
    image: &RgbImage,
    jobs: &[(BBox, usize)],
    seg: &Segmenter,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Vec<Mask>, SegmentError> {
    let lanes = seg.lanes();
    let alone = usize::from(lanes > 1 && jobs.len() % lanes == 1);
    let (side_by_side, last) = jobs.split_at(jobs.len() - alone);
    let mut masks = masks_in_lanes(image, side_by_side, seg, config, timings)?;
    for (bbox, class) in last {
        masks.push(crop_mask(
            image,
            bbox,
            seg,
            *class,
            config,
            timings,
            (None, RunWidth::Budget),
        )?);
    }
    Ok(masks)
}

/// [`segmenter_masks`]' side-by-side part: `jobs` on `lanes.min(jobs)` workers, each
/// crop with a lane's threads (the whole budget when one worker is all there is).
fn masks_in_lanes(
    image: &RgbImage,
    jobs: &[(BBox, usize)],
    seg: &Segmenter,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Vec<Mask>, SegmentError> {
    let workers = seg.lanes().min(jobs.len());
    if workers <= 1 {
        return jobs
            .iter()
            .map(|(bbox, class)| {
                let how = (None, RunWidth::Budget);
                crop_mask(image, bbox, seg, *class, config, timings, how)
            })
            .collect();
    }
    let next = AtomicUsize::new(0);
    let work = || {
        let mut t = SegmentTimings::default();
        let mut done = Vec::new();
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some((bbox, class)) = jobs.get(i) else {
                break;
            };
            let how = (None, RunWidth::Lane);
            let mask = crop_mask(image, bbox, seg, *class, config, &mut t, how);
            let failed = mask.is_err();
            done.push((i, mask));
            if failed {
                // The others stop at their next crop.
                next.store(jobs.len(), Ordering::Relaxed);
                break;
            }
        }
        (done, t)
    };
    let results: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers).map(|_| scope.spawn(work)).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a segmentation worker panicked"))
            .collect()
    });
    let mut masks: Vec<Option<Result<Mask, SegmentError>>> = jobs.iter().map(|_| None).collect();
    for (done, t) in results {
        *timings += t;
        for (i, mask) in done {
            masks[i] = Some(mask);
        }
    }
    // Crops are taken in order, so every crop before a failed one ran: the first error
    // in job order is the one a sequential loop reports.
    masks
        .into_iter()
        .map(|m| m.expect("every crop before a failure ran"))
        .collect()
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
fn crop_mask(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
    (via, width): (Option<(u32, u32)>, RunWidth),
) -> Result<Mask, SegmentError> {
    let (w, h) = image.size();
    let Some(window) = PixelWindow::from_box(bbox, config.margin_frac, w, h) else {
        return Ok(Mask::filled(w, h, false));
    };
    let t0 = Instant::now();
    let crop = image.crop(&window)?;
    let input = match via {
        None => seg.prepare(&crop),
        Some((vw, vh)) => seg.prepare(&crate::resize_bilinear(&crop, vw, vh)),
    };
    let t1 = Instant::now();
    let output = seg.run_tensor_with(input, width)?;
    let t2 = Instant::now();
    let scores = output.scores();
    let map = ResizeMap::new(window, scores.width() as u32, scores.height() as u32);
    let mut mask = match config.mask_rule {
        MaskRule::Argmax => argmax_mask(&scores, class, &map, config.sampling, w, h),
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
        clip_to_box(&mut mask, bbox, &window);
    }
    timings.crop_resize += t1 - t0;
    timings.inference += t2 - t1;
    timings.remap += t2.elapsed();
    Ok(mask)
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
