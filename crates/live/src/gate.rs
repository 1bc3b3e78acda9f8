//! Perception only where it is needed: each new view is compared with the map, and the
//! regions where the measured depth finds no surface in the map are the changed ones;
//! perception runs on them, on the regions of the requested objects (where the map,
//! rendered into the view by [`semcell_map::fusion::render_expected`], shows them or
//! the static objects they live on, by the ontology) and on the tentative instances not
//! yet confirmed; every `keyframe_every` frames on the whole frame. The rest of the
//! frame only updates geometry.
//!
//! Per grid sample (one every `stride` pixels) with a measured depth `d` (valid, nearer
//! than the fusion's truncation):
//!
//! - Eq. L.1: unchanged when the map holds an occupied leaf on the sample's ray within
//!   `tau(d)` of the measured depth (camera z in `[d - tau, d + tau]`, looked up every
//!   half leaf, nearest to `d` first), changed otherwise (free or unknown space there:
//!   something new, or something gone that uncovers unseen space), with
//!   `tau(d) = tolerance_m + 3 sigma(d)`: a margin and three standard deviations of a
//!   structured-light sensor's axial noise, `sigma(d) = 0.0012 + 0.0019 (d - 0.4)^2` m
//!   (Nguyen, Izadi, Lovell, "Modeling Kinect Sensor Noise for Improved 3D
//!   Reconstruction and Tracking", 3DIMPVT 2012, Eq. 2). The noise is axial, so the
//!   search runs along the ray; a surface seen at a grazing angle still meets the ray
//!   there. (Comparing with the rendered depth instead flagged a third of the samples
//!   of real apc_shelf frames right after fusing them: on grazing surfaces the nearest
//!   splatted leaf lies up to 0.3 m in front of the measurement.)
//!
//! The changed samples are cleaned by a morphological opening (3x3 erosion, then 3x3
//! dilation: lone samples go), grouped into 8-connected regions; regions of fewer than
//! `min_region_samples` samples are dropped, and the boxes of the rest (grown by
//! `margin_px`) are merged while they overlap.
//!
//! # Coordinate system
//! Boxes in full-image pixels, `[x0, x1) x [y0, y1)`.

use semcell_core::{BBox, RgbdFrame};
use semcell_map::fusion::FusedOctree;
use serde::{Deserialize, Serialize};

/// How perception is gated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GateConfig {
    /// Perceive the whole frame every this many frames (the first frame always);
    /// 1 = every frame (no gating).
    pub keyframe_every: u32,
    /// Pixels between samples of the comparison grid.
    pub stride: u32,
    /// The margin of Eq. L.1, metres.
    pub tolerance_m: f64,
    /// Changed regions with fewer samples (after the opening) are dropped.
    pub min_region_samples: usize,
    /// Regions are grown by this many pixels on each side.
    pub margin_px: u32,
    /// When the regions cover more than this fraction of the frame, the whole frame is
    /// perceived instead (the perceiver runs once per region).
    pub max_region_fraction: f64,
}

impl Default for GateConfig {
    fn default() -> Self {
        Self {
            keyframe_every: 10,
            stride: 4,
            tolerance_m: 0.02,
            min_region_samples: 6,
            margin_px: 12,
            max_region_fraction: 0.5,
        }
    }
}

impl GateConfig {
    /// Checks the values; the message names the field.
    pub fn validate(&self) -> Result<(), String> {
        if self.keyframe_every == 0 || self.stride == 0 {
            return Err("gate.keyframe_every and gate.stride must be at least 1".into());
        }
        if !(self.tolerance_m.is_finite() && self.tolerance_m >= 0.0) {
            return Err(format!(
                "gate.tolerance_m = {}: must be at least 0",
                self.tolerance_m
            ));
        }
        Ok(())
    }
}

/// Eq. L.1's tolerance at measured depth `d_m`.
pub fn tolerance_m(config: &GateConfig, d_m: f64) -> f64 {
    let sigma = 0.0012 + 0.0019 * (d_m - 0.4).powi(2);
    config.tolerance_m + 3.0 * sigma
}

/// Eq. L.1 for one sample: an occupied leaf of `tree` on the ray of pixel `(u, v)`
/// within `tau_m` of depth `d_m`.
fn surface_near(
    tree: &FusedOctree,
    frame: &RgbdFrame,
    u: u32,
    v: u32,
    d_m: f64,
    tau_m: f64,
) -> bool {
    let pose = frame.world_from_camera.unwrap_or_default();
    let k = &frame.intrinsics;
    let (coder, params) = (tree.coder(), tree.params());
    let half_leaf = 0.5 * tree.resolution();
    let steps = (tau_m / half_leaf).ceil() as i64;
    // d, then outwards: d + h, d - h, d + 2h, ...
    (0..=2 * steps).any(|i| {
        let offset = if i % 2 == 1 { (i + 1) / 2 } else { -(i / 2) };
        let z = (d_m + offset as f64 * half_leaf).clamp(d_m - tau_m, d_m + tau_m);
        let p = pose * k.unproject(u as f64, v as f64, z);
        coder
            .key_checked(p.to_array())
            .and_then(|key| tree.search_key(key))
            .is_some_and(|(leaf, _)| params.is_occupied(leaf.log_odds))
    })
}

/// The comparison of one frame with the map.
#[derive(Debug, Clone)]
pub struct Changes {
    /// Grid columns and rows.
    pub grid: (u32, u32),
    /// Per grid sample: changed after the cleanup.
    pub changed: Vec<bool>,
    /// Samples with a measured depth.
    pub measured: usize,
    /// Changed samples before the cleanup.
    pub changed_raw: usize,
    /// Boxes of the changed regions (grown, merged), full-image pixels.
    pub boxes: Vec<BBox>,
}

/// Compares `frame` with `tree` (Eq. L.1, cleanup, regions); `max_depth_m` is the
/// fusion's truncation.
pub fn changes(
    tree: &FusedOctree,
    frame: &RgbdFrame,
    config: &GateConfig,
    max_depth_m: f64,
) -> Changes {
    let s = config.stride;
    let (w, h) = frame.depth.size();
    let (gw, gh) = (w.div_ceil(s) as usize, h.div_ceil(s) as usize);
    let mut raw = vec![false; gw * gh];
    let mut measured = 0;
    for j in 0..gh {
        for i in 0..gw {
            let (u, v) = (i as u32 * s, j as u32 * s);
            let Some(d) = frame.depth_m(u, v) else {
                continue;
            };
            let d = d as f64;
            if d >= max_depth_m {
                continue;
            }
            measured += 1;
            raw[j * gw + i] =
                tree.is_empty() || !surface_near(tree, frame, u, v, d, tolerance_m(config, d));
        }
    }
    let changed_raw = raw.iter().filter(|&&c| c).count();
    let changed = dilate(&erode(&raw, gw, gh), gw, gh);
    let boxes = merge_boxes(
        regions(&changed, gw, gh, config.min_region_samples)
            .into_iter()
            .map(|(i0, j0, i1, j1)| grid_box(i0, j0, i1, j1, s, config.margin_px, w, h))
            .collect(),
    );
    Changes {
        grid: (gw as u32, gh as u32),
        changed,
        measured,
        changed_raw,
        boxes,
    }
}

/// The full-image box of grid cells `[i0, i1] x [j0, j1]`, grown by `margin` pixels and
/// clipped to the `w x h` image.
#[allow(clippy::too_many_arguments)]
pub fn grid_box(
    i0: usize,
    j0: usize,
    i1: usize,
    j1: usize,
    stride: u32,
    margin: u32,
    w: u32,
    h: u32,
) -> BBox {
    let (s, m) = (stride as f32, margin as f32);
    BBox::new(
        (i0 as f32 * s - m).max(0.0),
        (j0 as f32 * s - m).max(0.0),
        ((i1 + 1) as f32 * s + m).min(w as f32),
        ((j1 + 1) as f32 * s + m).min(h as f32),
    )
}

/// 3x3 erosion (a sample stays when it and its 8 neighbours inside the grid are set).
fn erode(m: &[bool], w: usize, h: usize) -> Vec<bool> {
    morph(m, w, h, true)
}

/// 3x3 dilation.
fn dilate(m: &[bool], w: usize, h: usize) -> Vec<bool> {
    morph(m, w, h, false)
}

fn morph(m: &[bool], w: usize, h: usize, all: bool) -> Vec<bool> {
    let mut out = vec![false; w * h];
    for j in 0..h {
        for i in 0..w {
            let mut acc = all;
            for (dj, di) in [
                (-1i64, -1i64),
                (-1, 0),
                (-1, 1),
                (0, -1),
                (0, 0),
                (0, 1),
                (1, -1),
                (1, 0),
                (1, 1),
            ] {
                let (y, x) = (j as i64 + dj, i as i64 + di);
                if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                    continue;
                }
                let v = m[y as usize * w + x as usize];
                acc = if all { acc && v } else { acc || v };
            }
            out[j * w + i] = acc;
        }
    }
    out
}

/// The bounding boxes `(i0, j0, i1, j1)` (inclusive) of the 8-connected regions of
/// set samples with at least `min_samples` samples, in scan order of their first
/// sample.
pub fn regions(
    m: &[bool],
    w: usize,
    h: usize,
    min_samples: usize,
) -> Vec<(usize, usize, usize, usize)> {
    let mut seen = vec![false; w * h];
    let mut out = Vec::new();
    let mut stack = Vec::new();
    for start in 0..w * h {
        if !m[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let (mut i0, mut j0, mut i1, mut j1) = (usize::MAX, usize::MAX, 0, 0);
        let mut n = 0;
        while let Some(p) = stack.pop() {
            let (i, j) = (p % w, p / w);
            n += 1;
            (i0, j0, i1, j1) = (i0.min(i), j0.min(j), i1.max(i), j1.max(j));
            for dj in -1i64..=1 {
                for di in -1i64..=1 {
                    let (x, y) = (i as i64 + di, j as i64 + dj);
                    if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                        continue;
                    }
                    let q = y as usize * w + x as usize;
                    if m[q] && !seen[q] {
                        seen[q] = true;
                        stack.push(q);
                    }
                }
            }
        }
        if n >= min_samples {
            out.push((i0, j0, i1, j1));
        }
    }
    out
}

/// Merges boxes while any two overlap (into their union).
pub fn merge_boxes(mut boxes: Vec<BBox>) -> Vec<BBox> {
    let overlaps = |a: &BBox, b: &BBox| a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
    loop {
        let mut merged = None;
        'find: for a in 0..boxes.len() {
            for b in a + 1..boxes.len() {
                if overlaps(&boxes[a], &boxes[b]) {
                    merged = Some((a, b));
                    break 'find;
                }
            }
        }
        let Some((a, b)) = merged else {
            return boxes;
        };
        let (x, y) = (boxes[a], boxes[b]);
        boxes[a] = BBox::new(
            x.x0.min(y.x0),
            x.y0.min(y.y0),
            x.x1.max(y.x1),
            x.y1.max(y.y1),
        );
        boxes.remove(b);
    }
}

/// Pixels covered by the union of `boxes` in a `w x h` image.
pub fn covered_px(boxes: &[BBox], w: u32, h: u32) -> usize {
    let mut m = vec![false; (w * h) as usize];
    for b in boxes {
        let (x0, y0) = (b.x0.max(0.0) as u32, b.y0.max(0.0) as u32);
        let (x1, y1) = (
            b.x1.min(w as f32).ceil() as u32,
            b.y1.min(h as f32).ceil() as u32,
        );
        for y in y0..y1 {
            for x in x0..x1 {
                m[(y * w + x) as usize] = true;
            }
        }
    }
    m.iter().filter(|&&b| b).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_worked_by_hand() {
        let c = GateConfig::default();
        // d = 1 m: 0.02 + 3 * (0.0012 + 0.0019 * 0.36) = 0.02 + 0.005652.
        assert!((tolerance_m(&c, 1.0) - 0.025652).abs() < 1e-9);
    }

    #[test]
    fn opening_drops_lone_samples_and_regions_get_boxes() {
        // 10x6 grid: a lone sample at (0, 0) and a 3x3 block at (5..8, 2..5).
        let (w, h) = (10, 6);
        let mut m = vec![false; w * h];
        m[0] = true;
        for j in 2..5 {
            for i in 5..8 {
                m[j * w + i] = true;
            }
        }
        let clean = dilate(&erode(&m, w, h), w, h);
        assert!(!clean[0], "the lone sample is gone");
        assert_eq!(regions(&clean, w, h, 1), vec![(5, 2, 7, 4)]);
        // At stride 4 with a 2 px margin: x [18, 34), y [6, 22) in a 40x24 image.
        let b = grid_box(5, 2, 7, 4, 4, 2, 40, 24);
        assert_eq!((b.x0, b.y0, b.x1, b.y1), (18.0, 6.0, 34.0, 22.0));
        assert_eq!(regions(&clean, w, h, 10), vec![], "9 samples < 10");
    }

    #[test]
    fn overlapping_boxes_merge() {
        let b = merge_boxes(vec![
            BBox::new(0.0, 0.0, 10.0, 10.0),
            BBox::new(20.0, 0.0, 30.0, 10.0),
            BBox::new(5.0, 5.0, 25.0, 8.0),
        ]);
        assert_eq!(b.len(), 1);
        assert_eq!((b[0].x0, b[0].x1), (0.0, 30.0));
        assert_eq!(covered_px(&b, 40, 40), 300);
    }
}
