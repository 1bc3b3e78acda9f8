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

mod regions;
pub use regions::{covered_mask, covered_px, grid_box, grow_to, merge_boxes, regions};
use regions::{dilate, erode};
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
    /// At most this many regions per frame (0: no limit, the default): more are
    /// replaced by their bounding box. A detector runs once per region window, each
    /// crop resized to its network input whatever its size
    /// (`semcell_recon::windows::SearchWindows`), so with 1 a frame's perception never
    /// costs more than one whole-frame run; but the bounding boxes perceive more of the
    /// frame (the synthetic static frames of `live_gating`: 30.8 and 48.9 % of the
    /// pixels against 6.7 and 12.6 %), so it is not the default.
    pub max_regions: usize,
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
            max_regions: 0,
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
    /// Per grid sample: changed before the cleanup (Eq. L.1 alone).
    pub changed_before_cleanup: Vec<bool>,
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
        changed_before_cleanup: raw,
        measured,
        changed_raw,
        boxes,
    }
}

/// The pixels whose depth a frame does not integrate yet: those within one sample
/// spacing (Chebyshev, `stride` pixels) of a sample that disagrees with the map (Eq.
/// L.1, before the cleanup: `changed`, `grid` columns and rows) and that perception did
/// not cover (`perceived`, row-major of the frame's size; `None` = nowhere). What
/// changed and was not perceived may be a person entering at the border or the part of
/// one a region cut off; it is integrated once perceived (a later region or keyframe),
/// so that nothing unexplained becomes occupied leaves. Row-major, `w` by `h`.
pub fn unexplained_mask(
    changed: &[bool],
    grid: (u32, u32),
    stride: u32,
    perceived: Option<&[bool]>,
    w: u32,
    h: u32,
) -> Vec<bool> {
    let mut out = vec![false; (w * h) as usize];
    let (gw, gh) = (grid.0 as usize, grid.1 as usize);
    for j in 0..gh {
        for i in 0..gw {
            if !changed[j * gw + i] {
                continue;
            }
            let (u, v) = (i as u32 * stride, j as u32 * stride);
            for y in v.saturating_sub(stride)..(v + stride + 1).min(h) {
                for x in u.saturating_sub(stride)..(u + stride + 1).min(w) {
                    let k = (y * w + x) as usize;
                    out[k] = !perceived.is_some_and(|p| p[k]);
                }
            }
        }
    }
    out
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
    fn unexplained_pixels_are_those_near_a_changed_sample_not_perceived() {
        // A 3 x 2 grid of samples 4 pixels apart over a 12 x 8 frame; sample (1, 0), at
        // pixel (4, 0), disagrees with the map.
        let changed = [false, true, false, false, false, false];
        let (w, h) = (12, 8);
        let set = |m: &[bool]| -> Vec<(u32, u32)> {
            (0..w * h)
                .filter(|&k| m[k as usize])
                .map(|k| (k % w, k / w))
                .collect()
        };
        // Nothing perceived: the pixels within 4 (Chebyshev) of (4, 0), x 0..=8, y 0..=4.
        let all = unexplained_mask(&changed, (3, 2), 4, None, w, h);
        let expected: Vec<(u32, u32)> =
            (0..=4).flat_map(|y| (0..=8).map(move |x| (x, y))).collect();
        assert_eq!(set(&all), expected);
        // Perceived: the pixels with x < 6; what is left is x 6..=8.
        let perceived: Vec<bool> = (0..w * h).map(|k| k % w < 6).collect();
        let left = unexplained_mask(&changed, (3, 2), 4, Some(&perceived), w, h);
        assert_eq!(
            set(&left),
            expected
                .into_iter()
                .filter(|&(x, _)| x >= 6)
                .collect::<Vec<_>>()
        );
        // No changed sample: nothing.
        let none = unexplained_mask(&[false; 6], (3, 2), 4, None, w, h);
        assert!(!none.contains(&true));
    }
}
