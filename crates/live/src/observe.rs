//! One frame's perception as the live map uses it: per-pixel class and score images
//! for fusion, and one [`Observation`] per object of an instance class, with the map
//! cells its mask's depth falls into.
//!
//! # Coordinate system
//! Masks in image pixels; points and cells in the world frame (the frame's
//! `world_from_camera`).

use semcell_core::glam::DVec3;
use semcell_core::{ClassTable, Image, LabelImage, Mask, RgbdFrame, SegmentedObject, LABEL_NONE};
use semcell_map::fusion::{FusedOctree, LABEL_BACKGROUND};

use super::gate::tolerance_m;
use super::instance::{merge_cells, LeafPoints};
use super::LiveConfig;

mod contain;

pub use contain::{
    containers, mask_points_world, spread_m, spread_of, CONTAINER_MIN_OBJECTS, INSIDE_FRACTION,
};

/// One object of one frame, of a class that makes instances.
#[derive(Debug, Clone)]
pub struct Observation {
    /// Class name.
    pub class: String,
    /// Its pixels, full image.
    pub mask: Mask,
    /// Mean of the back-projected mask pixels, world frame.
    pub centroid_world: DVec3,
    /// The cells those points fall into, with their count and extent, sorted by code.
    pub cells: Vec<LeafPoints>,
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
/// Objects whose mask is not the frame's size are skipped. [`paint_labels_under`]
/// with no class painted under the others.
pub fn paint_labels(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
) -> (LabelImage, Image<f32>) {
    paint_labels_under(frame, objects, classes, &[])
}

/// [`paint_labels`] with the objects of the classes `under` (the static ones: tables,
/// shelves) painted first, below every other object whatever the scores: a tool lies on
/// its support, so where a support's mask covers a tool's (a depth-based mask is the
/// support's whole box, tools and all) the tool is in front. These are the images the
/// live map fuses ([`semcell_map::fusion::integrate_labelled_frame`]).
pub fn paint_labels_under(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
    under: &[String],
) -> (LabelImage, Image<f32>) {
    let below: Vec<bool> = objects
        .iter()
        .map(|o| under.contains(&o.detection.label))
        .collect();
    paint_with_below(frame, objects, classes, &below)
}

/// [`paint_labels_under`] with the objects flagged in `below` painted first.
fn paint_with_below(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
    below: &[bool],
) -> (LabelImage, Image<f32>) {
    let (w, h) = frame.depth.size();
    let mut labels = LabelImage::filled(w, h, LABEL_NONE);
    let mut scores = Image::filled(w, h, 0.0f32);
    let mut order: Vec<(bool, &SegmentedObject)> = objects
        .iter()
        .enumerate()
        .map(|(i, o)| (!below.get(i).copied().unwrap_or(false), o))
        .collect();
    order.sort_by(|a, b| {
        a.0.cmp(&b.0)
            .then(a.1.detection.score.total_cmp(&b.1.detection.score))
    });
    for (_, o) in &order {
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

/// Where a frame was perceived: what [`with_background`] marks as background.
#[derive(Debug, Clone, Copy)]
pub enum Perceived<'a> {
    /// The whole frame.
    Whole,
    /// The pixels set in this row-major mask of the frame's size.
    Pixels(&'a [bool]),
    /// Nowhere: geometry only.
    Nowhere,
}

impl Perceived<'_> {
    /// Whether pixel `i` (row-major) was perceived.
    fn at(&self, i: usize) -> bool {
        match self {
            Perceived::Whole => true,
            Perceived::Pixels(m) => m.get(i).copied().unwrap_or(false),
            Perceived::Nowhere => false,
        }
    }
}

/// The label and score images the map fuses: `labels` and `scores` with every
/// unlabelled pixel that was `perceived` marked [`LABEL_BACKGROUND`] with score 1, the
/// evidence for "no object here" of Eq. F.1. Pixels outside it stay unlabelled:
/// occupancy only.
pub fn with_background(
    labels: &LabelImage,
    scores: &Image<f32>,
    perceived: Perceived<'_>,
) -> (LabelImage, Image<f32>) {
    let (mut l, mut s) = (labels.clone(), scores.clone());
    if matches!(perceived, Perceived::Nowhere) {
        return (l, s);
    }
    for (i, (l, s)) in l.pixels_mut().iter_mut().zip(s.pixels_mut()).enumerate() {
        if *l == LABEL_NONE && perceived.at(i) {
            *l = LABEL_BACKGROUND;
            *s = 1.0;
        }
    }
    (l, s)
}

/// The pixels of an object's mask whose depth lies on the object (Eq. L.2): a
/// detector's box-shaped or bleeding mask also covers what is behind and in front of
/// the object, and those points would give the background the object's class and pull
/// its centroid. With `z_med` the median measured depth under the mask and `s` the
/// diagonal of the mask's pixel box at that depth (`s = z_med sqrt((w_px / fx)^2 +
/// (h_px / fy)^2)`: an object is not deeper than its extent across the view, to within
/// its tilt), a pixel with depth `z` is kept when
/// `|z - z_med| <= s + tau(z_med)` (`tau`: Eq. L.1's tolerance, the sensor noise).
/// Pixels without depth are kept (they add no point). `None` when the mask has no
/// depth at all.
pub fn depth_inliers(frame: &RgbdFrame, mask: &Mask, config: &LiveConfig) -> Option<Mask> {
    let (w, h) = frame.depth.size();
    let mut depths = Vec::new();
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0u32, 0u32);
    for y in 0..h {
        for x in 0..w {
            if !mask.get(x, y) {
                continue;
            }
            (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            if let Some(z) = frame.depth_m(x, y) {
                depths.push(z as f64);
            }
        }
    }
    if depths.is_empty() {
        return None;
    }
    let mid = depths.len() / 2;
    let z_med = *depths.select_nth_unstable_by(mid, f64::total_cmp).1;
    let k = &frame.intrinsics;
    let (w_m, h_m) = (
        f64::from(x1 - x0 + 1) * z_med / k.fx,
        f64::from(y1 - y0 + 1) * z_med / k.fy,
    );
    // Eq. L.2: the depth band of the object.
    let band = (w_m * w_m + h_m * h_m).sqrt() + tolerance_m(&config.gate, z_med);
    let mut out = mask.clone();
    for y in y0..=y1 {
        for x in x0..=x1 {
            if mask.get(x, y)
                && frame
                    .depth_m(x, y)
                    .is_some_and(|z| (z as f64 - z_med).abs() > band)
            {
                out.set(x, y, false);
            }
        }
    }
    Some(out)
}

/// The objects with the masks of the instance classes cut to their depth band
/// ([`depth_inliers`]); people and static objects keep their masks.
pub fn cut_to_depth(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    config: &LiveConfig,
) -> Vec<SegmentedObject> {
    let (w, h) = frame.depth.size();
    objects
        .iter()
        .map(|o| {
            match (config.is_instance_class(&o.detection.label) && o.mask.size() == (w, h))
                .then(|| depth_inliers(frame, &o.mask, config))
                .flatten()
            {
                Some(mask) => SegmentedObject::new(o.detection.clone(), mask),
                None => o.clone(),
            }
        })
        .collect()
}

/// The objects cut to their depth band ([`cut_to_depth`]) and, per object, whether it
/// is painted under the others: the static classes, the [`containers`] and the objects
/// of instance classes that span more than `max_object_m` ([`spread_of`]; neither of
/// these two makes an observation); and the world points of each object of an
/// instance class ([`mask_points_world`], empty for the others), back-projected once
/// for the span and the observation.
fn cut_and_layered(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    config: &LiveConfig,
) -> (Vec<SegmentedObject>, Vec<bool>, Vec<Vec<DVec3>>) {
    let objects = cut_to_depth(frame, objects, config);
    let size = frame.depth.size();
    let inside = containers(&objects, size, |c| config.is_instance_class(c));
    let max_depth = config.fusion.cloud.max_depth_m;
    let points: Vec<Vec<DVec3>> = objects
        .iter()
        .map(|o| {
            if o.mask.size() == size && config.is_instance_class(&o.detection.label) {
                mask_points_world(frame, &o.mask, max_depth)
            } else {
                Vec::new()
            }
        })
        .collect();
    // The span needs a pose (without one the points are in the camera frame).
    let posed = frame.world_from_camera.is_some();
    let below = objects
        .iter()
        .zip(&inside)
        .zip(&points)
        .map(|((o, &c), p)| {
            c || config.static_classes.contains(&o.detection.label)
                || (posed && spread_of(p).is_some_and(|s| s > config.max_object_m))
        })
        .collect();
    (objects, below, points)
}

/// The class and score images the live map fuses for `frame`'s perceived `objects`:
/// [`cut_to_depth`], then painted by score with the static classes and the
/// [`containers`] under the others ([`paint_labels_under`]).
pub fn fused_labels(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
    config: &LiveConfig,
) -> (LabelImage, Image<f32>) {
    let (objects, below, _) = cut_and_layered(frame, objects, config);
    paint_with_below(frame, &objects, classes, &below)
}

/// Paints the objects into label and score images ([`fused_labels`]) and
/// back-projects the instance-class ones, their masks cut to their depth band first
/// ([`cut_to_depth`]); containers ([`containers`]) make no observation.
pub fn prepare(
    frame: &RgbdFrame,
    objects: &[SegmentedObject],
    classes: &mut ClassTable,
    tree: &FusedOctree,
    config: &LiveConfig,
) -> FramePerception {
    let (w, h) = frame.depth.size();
    let (objects, below, points) = cut_and_layered(frame, objects, config);
    let (labels, scores) = paint_with_below(frame, &objects, classes, &below);
    let coder = *tree.coder();
    let mut observations = Vec::new();
    for ((o, &below), points) in objects.iter().zip(&below).zip(&points) {
        let class = &o.detection.label;
        if o.mask.size() != (w, h) || below || !config.is_instance_class(class) {
            continue;
        }
        let mut sum = DVec3::ZERO;
        let mut cells = Vec::new();
        for &p in points {
            if let Some(key) = coder.key_checked(p.to_array()) {
                cells.push(LeafPoints::from_point(key.morton(), p));
            }
            sum += p;
        }
        let n = points.len();
        if n < config.min_mask_px {
            continue;
        }
        let cells = merge_cells(cells);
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

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::{BBox, Detection, Intrinsics, Pose};

    /// A detection of `label` scored `score` whose mask and box are the square of
    /// pixels `x0..x1` on both axes of a 20x20 image.
    pub(super) fn square_object(label: &str, score: f32, x0: u32, x1: u32) -> SegmentedObject {
        let mut mask = Mask::filled(20, 20, false);
        for y in x0..x1 {
            for x in x0..x1 {
                mask.set(x, y, true);
            }
        }
        let bbox = BBox::new(x0 as f32, x0 as f32, x1 as f32, x1 as f32);
        let detection = Detection {
            class_index: 0,
            label: label.into(),
            score,
            bbox,
        };
        SegmentedObject::new(detection, mask)
    }

    /// Eq. L.2 by hand: a 20x20 camera (f = 100 px); a 10x10 px mask whose pixels
    /// measure 1.0 m but for a column at 1.5 m (the background) and one pixel at
    /// 1.1 m. z_med = 1.0; s = 1.0 * sqrt(0.1^2 + 0.1^2) = 0.1414 m; tau(1.0) =
    /// 0.02 + 3 (0.0012 + 0.0019 * 0.36) = 0.02565 m; band 0.1671 m: 1.1 m stays,
    /// 1.5 m goes.
    #[test]
    fn the_background_under_a_box_mask_is_cut() {
        let k = Intrinsics::new(100.0, 100.0, 10.0, 10.0, 20, 20);
        let mut depth = Image::filled(20, 20, 1000u16);
        for y in 5..15 {
            depth.set(14, y, 1500);
        }
        depth.set(6, 6, 1100);
        let frame = RgbdFrame::new(Image::filled(20, 20, [0u8; 3]), depth, 1000.0, k, "f")
            .unwrap()
            .with_pose(Pose::IDENTITY);
        let mut mask = Mask::filled(20, 20, false);
        for y in 5..15 {
            for x in 5..15 {
                mask.set(x, y, true);
            }
        }
        let cut = depth_inliers(&frame, &mask, &LiveConfig::default()).unwrap();
        assert_eq!(cut.count(), 90);
        assert!(cut.get(6, 6), "1.1 m is within the band");
        assert!(!cut.get(14, 7), "1.5 m is not");
        assert!(!cut.get(4, 4), "outside the mask stays out");
    }

    /// Regression (apc_shelf, yolov12n: the shelf bin detected as a "book" joined the
    /// book's instance, jitter 3.44 leaves): a 20x20 camera with f = 10 px (a pixel is
    /// 0.1 m at 1 m); a "book" over the whole view spans 1.7 m along x and y
    /// (5-95 %), a 3x3 px "cup" 0.2 m. The book makes no observation and is painted
    /// under the cup, whatever the scores; with `max_object_m` at 10 m it is observed
    /// and on top (the check without the rule).
    #[test]
    fn an_object_wider_than_max_object_m_is_not_observed() {
        let k = Intrinsics::new(10.0, 10.0, 10.0, 10.0, 20, 20);
        let frame = RgbdFrame::new(
            Image::filled(20, 20, [0u8; 3]),
            Image::filled(20, 20, 1000u16),
            1000.0,
            k,
            "f",
        )
        .unwrap()
        .with_pose(Pose::IDENTITY);
        let object = square_object;
        let objects = [object("book", 0.6, 0, 20), object("cup", 0.4, 9, 12)];
        let tree = FusedOctree::new(0.02).unwrap();
        let mut config = LiveConfig {
            min_mask_px: 1,
            ..LiveConfig::default()
        };
        let run = |config: &LiveConfig| {
            let mut classes = ClassTable::default();
            let p = prepare(&frame, &objects, &mut classes, &tree, config);
            let observed: Vec<String> = p.observations.iter().map(|o| o.class.clone()).collect();
            let on_top = classes.name(p.labels.get(10, 10)).unwrap_or("").to_string();
            (observed, on_top)
        };
        assert_eq!(run(&config), (vec!["cup".to_string()], "cup".to_string()));
        config.max_object_m = 10.0;
        let (observed, on_top) = run(&config);
        assert_eq!(observed, ["book", "cup"]);
        assert_eq!(on_top, "book");
    }

    /// Regression: a depth-based "dining table" mask is its whole box, scored above
    /// the book lying on it; painted by score alone it covered the book, no leaf of the
    /// book took its class and its instance was never confirmed (synthetic seed 22,
    /// taught detector: 78 observations, tentative to the end).
    #[test]
    fn a_tool_is_painted_over_its_support() {
        let k = Intrinsics::new(100.0, 100.0, 10.0, 10.0, 20, 20);
        let frame = RgbdFrame::new(
            Image::filled(20, 20, [0u8; 3]),
            Image::filled(20, 20, 1000u16),
            1000.0,
            k,
            "f",
        )
        .unwrap();
        let object = square_object;
        let objects = [
            object("dining table", 0.9, 0, 20),
            object("book", 0.5, 8, 12),
        ];
        let mut classes = ClassTable::default();
        let (by_score, _) = paint_labels(&frame, &objects, &mut classes);
        let (table, book) = (classes.id("dining table"), classes.id("book"));
        assert_eq!(
            Some(by_score.get(10, 10)),
            table,
            "by score the table is on top"
        );
        let statics = LiveConfig::default().static_classes;
        let (l, s) = paint_labels_under(&frame, &objects, &mut classes, &statics);
        assert_eq!(Some(l.get(10, 10)), book);
        assert_eq!(s.get(10, 10), 0.5);
        assert_eq!(Some(l.get(2, 2)), table);
    }
}
