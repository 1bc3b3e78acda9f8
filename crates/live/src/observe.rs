//! One frame's perception as the live map uses it: per-pixel class and score images
//! for fusion, and one [`Observation`] per object of an instance class, with the map
//! cells its mask's depth falls into.
//!
//! # Coordinate system
//! Masks in image pixels; points and cells in the world frame (the frame's
//! `world_from_camera`).

use semcell_core::glam::DVec3;
use semcell_core::{ClassTable, Image, LabelImage, Mask, RgbdFrame, SegmentedObject, LABEL_NONE};
use semcell_map::fusion::FusedOctree;

use super::LiveConfig;

/// One object of one frame, of a class that makes instances.
#[derive(Debug, Clone)]
pub struct Observation {
    /// Class name.
    pub class: String,
    /// Its pixels, full image.
    pub mask: Mask,
    /// Mean of the back-projected mask pixels, world frame.
    pub centroid_world: DVec3,
    /// The cells those points fall into: `(Morton code, points)`, sorted by code.
    pub cells: Vec<(u64, u32)>,
}

/// The frame's perception prepared for fusion and association.
#[derive(Debug, Clone)]
pub struct FramePerception {
    /// Class id per pixel (higher-scored objects on top; [`LABEL_NONE`] elsewhere).
    pub labels: LabelImage,
    /// Score per pixel (0 where unlabelled).
    pub scores: Image<f32>,
    /// The objects that can make instances.
    pub observations: Vec<Observation>,
}

/// The class id and score per pixel of `frame` from its perceived `objects` (class
/// names interned into `classes`): objects painted by ascending score, so the
/// higher-scored one is on top where masks overlap; [`LABEL_NONE`] and 0 elsewhere.
/// Objects whose mask is not the frame's size are skipped. These are the images the
/// live map fuses ([`semcell_map::fusion::integrate_labelled_frame`]).
pub fn paint_labels(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
) -> (LabelImage, Image<f32>) {
    let (w, h) = frame.depth.size();
    let mut labels = LabelImage::filled(w, h, LABEL_NONE);
    let mut scores = Image::filled(w, h, 0.0f32);
    let mut order: Vec<&SegmentedObject> = objects.iter().collect();
    order.sort_by(|a, b| a.detection.score.total_cmp(&b.detection.score));
    for o in &order {
        if o.mask.size() != (w, h) {
            continue;
        }
        let id = classes.intern(&o.detection.label);
        for (i, &m) in o.mask.pixels().iter().enumerate() {
            if m {
                labels.pixels_mut()[i] = id;
                scores.pixels_mut()[i] = o.detection.score;
            }
        }
    }
    (labels, scores)
}

/// Paints the objects into label and score images ([`paint_labels`]) and
/// back-projects the instance-class ones.
pub fn prepare(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
    tree: &FusedOctree,
    config: &LiveConfig,
) -> FramePerception {
    let (w, h) = frame.depth.size();
    let (labels, scores) = paint_labels(frame, objects, classes);
    let pose = frame.world_from_camera.unwrap_or_default();
    let k = &frame.intrinsics;
    let coder = *tree.coder();
    let mut observations = Vec::new();
    for o in objects {
        let class = &o.detection.label;
        if o.mask.size() != (w, h)
            || config.person_classes.contains(class)
            || config.static_classes.contains(class)
        {
            continue;
        }
        let mut sum = DVec3::ZERO;
        let mut cells = Vec::new();
        let mut n = 0usize;
        for y in 0..h {
            for x in 0..w {
                if !o.mask.get(x, y) {
                    continue;
                }
                let Some(z) = frame.depth_m(x, y) else {
                    continue;
                };
                if z as f64 >= config.fusion.cloud.max_depth_m {
                    continue;
                }
                let p = pose * k.unproject(x as f64, y as f64, z as f64);
                if let Some(key) = coder.key_checked(p.to_array()) {
                    cells.push(key.morton());
                }
                sum += p;
                n += 1;
            }
        }
        if n < config.min_mask_px {
            continue;
        }
        cells.sort_unstable();
        let mut counted: Vec<(u64, u32)> = Vec::new();
        for m in cells {
            match counted.last_mut() {
                Some(last) if last.0 == m => last.1 += 1,
                _ => counted.push((m, 1)),
            }
        }
        let cells = counted;
        observations.push(Observation {
            class: class.clone(),
            mask: o.mask.clone(),
            centroid_world: sum / n as f64,
            cells,
        });
    }
    FramePerception {
        labels,
        scores,
        observations,
    }
}
