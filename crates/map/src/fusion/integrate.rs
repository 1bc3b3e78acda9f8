//! One posed, labelled frame into the fused map: OctoMap ray casting for occupancy
//! ([`crate::integrate::insert_world_points_watched`]), the per-pixel class and score
//! as the hit cells' observation (Eq. F.1), and no pixel of an excluded class (people)
//! integrated at all, within a margin around them.
//!
//! # Coordinate system
//! Points are back-projected in the camera frame and posed by the frame's
//! `world_from_camera` (the identity without one).

use semcell_core::{Image, LabelImage, PointCloud, RgbdFrame, LABEL_NONE};
use serde::{Deserialize, Serialize};

use super::see_through::{may_be_seen_through, see_through, SeeThroughRays};
use super::veil_mask;
use super::FusedOctree;
use crate::cloud::{for_each_point, CloudConfig, CloudError};
use crate::integrate::{insert_world_points_watched, posed_points, InsertConfig, InsertStats};

/// How labelled frames are fused.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FusionConfig {
    /// Back-projection (depth truncation, pixel stride).
    pub cloud: CloudConfig,
    /// Ray casting and range.
    pub insert: InsertConfig,
    /// Class ids never integrated (people): their pixels add neither occupancy, nor
    /// free space, nor class evidence.
    pub excluded_classes: Vec<u16>,
    /// Pixels within this many pixels (Chebyshev) of an excluded pixel are dropped too
    /// (mask borders mix the person with the background), pixels.
    pub exclusion_margin_px: u32,
    /// Labels scored below this are integrated as unlabelled points.
    pub min_score: f32,
    /// Eq. F.5 ([`super::see_through`]): every this many perceived points cast a ray
    /// that gives the labelled leaves it passes through background evidence; 0 = off.
    pub see_through_every: u32,
    /// How far before its point a see-through ray stops, metres: the point's own
    /// leaf and the one the ray enters before it (2 leaves of 2 cm) plus the axial
    /// noise of a Kinect-like sensor (3 sigma = 1.8 cm at 2 m, Nguyen et al. 2012),
    /// so a surface's own leaves are not seen through.
    pub see_through_margin_m: f32,
    /// Eq. F.0 ([`super::veil_mask`]): depth pixels at a jump whose surface to a
    /// neighbour within `veil_radius_px` makes an angle under this with the ray are
    /// dropped, degrees; 0 = off, the default (3 suits a stereo camera's bleeding
    /// edges: ARCHITECTURE.md, "Veil pixels").
    pub veil_angle_deg: f32,
    /// How far from a jump Eq. F.0 drops pixels, pixels (Chebyshev).
    pub veil_radius_px: u32,
}

impl Default for FusionConfig {
    fn default() -> Self {
        Self {
            cloud: CloudConfig {
                max_depth_m: 4.0,
                ..CloudConfig::default()
            },
            insert: InsertConfig::default(),
            excluded_classes: Vec::new(),
            exclusion_margin_px: 2,
            min_score: 0.3,
            see_through_every: 16,
            see_through_margin_m: 0.06,
            veil_angle_deg: 0.0,
            veil_radius_px: 2,
        }
    }
}

/// The points one labelled frame puts into the map, in the camera frame: every kept
/// depth pixel (truncation and stride of `config.cloud`) that is not dropped
/// ([`dropped_pixels`]: an excluded pixel or within `exclusion_margin_px` of one, or a
/// veil pixel), with its label (scores below `min_score`
/// count as unlabelled) and, with `scores`, one weight per point (its score).
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledCloud {
    /// The points in pixel order, camera frame, with colours and labels.
    pub cloud: PointCloud,
    /// One score per point (empty without scores).
    pub weights: Vec<f32>,
}

/// The points [`integrate_labelled_frame`] inserts for `frame` (see [`LabelledCloud`]).
pub fn labelled_cloud(
    frame: &RgbdFrame,
    labels: &LabelImage,
    scores: Option<&Image<f32>>,
    config: &FusionConfig,
) -> Result<LabelledCloud, CloudError> {
    labelled_cloud_skipping(frame, labels, scores, config, &[])
}

/// [`labelled_cloud`] without the pixels set in `skip` (row-major; empty: none), as if
/// their depth were 0.
fn labelled_cloud_skipping(
    frame: &RgbdFrame,
    labels: &LabelImage,
    scores: Option<&Image<f32>>,
    config: &FusionConfig,
    skip: &[bool],
) -> Result<LabelledCloud, CloudError> {
    config.cloud.validate()?;
    let (w, h) = frame.depth.size();
    if labels.size() != (w, h) {
        return Err(CloudError::LabelSize {
            frame: frame.name.clone(),
            label_width: labels.width(),
            label_height: labels.height(),
            width: w,
            height: h,
        });
    }
    let dropped = dropped_pixels(frame, labels, config);
    let dropped = dropped.pixels();
    let scores = scores.filter(|s| s.size() == (w, h)).map(|s| s.pixels());
    let (labels, colors) = (labels.pixels(), frame.color.pixels());
    let n_max = (w as usize).div_ceil(config.cloud.stride.max(1) as usize)
        * (h as usize).div_ceil(config.cloud.stride.max(1) as usize);
    let mut cloud = PointCloud::with_capacity(n_max, true, true);
    let mut weights = Vec::with_capacity(if scores.is_some() { n_max } else { 0 });
    // One pass over the kept pixels (dropped ones have no point, as if their depth
    // were 0): position, colour, the label (unlabelled below `min_score`) and the
    // score, quantised to 1 / 65534 (the resolution of the first implementation,
    // which carried scores as a second 16-bit label image).
    for_each_point(frame, &config.cloud, |i, p| {
        if dropped[i] || skip.get(i) == Some(&true) {
            return;
        }
        cloud.positions.push(p);
        cloud.colors.push(colors[i]);
        match scores {
            Some(s) => {
                let v = s[i];
                cloud.labels.push(if v >= config.min_score {
                    labels[i]
                } else {
                    LABEL_NONE
                });
                weights.push(quantised_score(v));
            }
            None => cloud.labels.push(labels[i]),
        }
    });
    Ok(LabelledCloud { cloud, weights })
}

/// A score clamped to `[0, 1]` and rounded to a multiple of 1 / 65534 (round half away
/// from zero, as `f32::round`, without its libm call: for `x` in `[0, 65534]` the
/// fraction `x - trunc(x)` is exact in f32). NaN gives 0, as `round` then `as u16`.
#[inline]
fn quantised_score(v: f32) -> f32 {
    let x = v.clamp(0.0, 1.0) * 65534.0;
    let t = x as u16;
    let q = t + u16::from(x - t as f32 >= 0.5);
    q as f32 / 65534.0
}

/// Fuses `frame` with its per-pixel `labels` ([`LABEL_NONE`] = no label) and `scores`
/// (in `[0, 1]`; `None` = 1 everywhere) into `tree`: the points of [`labelled_cloud`],
/// posed by the frame's `world_from_camera`, OctoMap ray casting for occupancy and
/// each point's label and score as its hit cell's observation.
pub fn integrate_labelled_frame(
    tree: &mut FusedOctree,
    frame: &RgbdFrame,
    labels: &LabelImage,
    scores: Option<&Image<f32>>,
    config: &FusionConfig,
) -> Result<InsertStats, CloudError> {
    integrate_labelled_frame_skipping(tree, frame, labels, scores, config, &[])
}

/// [`integrate_labelled_frame`] without the pixels set in `skip` (row-major; empty:
/// none): they add neither occupancy nor free space, as if their depth were 0 (the
/// live map's deferred pixels, which changed and were not perceived).
pub fn integrate_labelled_frame_skipping(
    tree: &mut FusedOctree,
    frame: &RgbdFrame,
    labels: &LabelImage,
    scores: Option<&Image<f32>>,
    config: &FusionConfig,
    skip: &[bool],
) -> Result<InsertStats, CloudError> {
    let LabelledCloud { cloud, weights } =
        labelled_cloud_skipping(frame, labels, scores, config, skip)?;
    let pose = frame.world_from_camera.unwrap_or_default();
    let points = posed_points(&cloud, &pose);
    let origin = pose.translation.as_vec3().to_array();
    // Eq. F.5 looks at the labelled leaves the perceived rays pass through, among the
    // leaves the scan misses.
    let perceived = cloud.labels.iter().any(|&l| l != LABEL_NONE);
    let see_through_on = config.see_through_every > 0 && perceived;
    let params = *tree.params();
    let (stats, missed) = insert_world_points_watched(
        tree,
        &points,
        &cloud,
        &weights,
        origin,
        &config.insert,
        |leaf| see_through_on && may_be_seen_through(leaf, &params),
    );
    if !missed.is_empty() {
        let rays = SeeThroughRays::new(
            &points,
            &cloud.positions,
            &cloud.labels,
            &frame.intrinsics,
            frame.depth.size(),
            &pose,
            origin,
            config.see_through_every as usize,
            config.see_through_margin_m,
        );
        see_through(tree, &missed, &rays);
    }
    Ok(stats)
}

/// The pixels of `frame` the fusion drops: those of the excluded classes in `labels`
/// grown by `exclusion_margin_px` ([`exclusion_mask`]) and the veil pixels (Eq. F.0,
/// [`super::veil_mask`]).
pub fn dropped_pixels(
    frame: &RgbdFrame,
    labels: &LabelImage,
    config: &FusionConfig,
) -> Image<bool> {
    let mut dropped = exclusion_mask(labels, &config.excluded_classes, config.exclusion_margin_px);
    if let Some(veil) = veil_mask(frame, config.veil_angle_deg, config.veil_radius_px) {
        for (d, &v) in dropped.pixels_mut().iter_mut().zip(veil.pixels()) {
            *d |= v;
        }
    }
    dropped
}

/// Pixels of `classes` grown by `margin` pixels (a square neighbourhood): the pixels
/// the fusion drops.
pub fn exclusion_mask(labels: &LabelImage, classes: &[u16], margin: u32) -> Image<bool> {
    let (w, h) = labels.size();
    let hit = labels.map(|l| l != LABEL_NONE && classes.contains(&l));
    if margin == 0 || !hit.pixels().iter().any(|&b| b) {
        return hit;
    }
    let m = margin as i64;
    // Separable dilation: rows, then columns.
    let rows = Image::from_fn(w, h, |x, y| {
        (-m..=m).any(|d| hit.get_checked(x as i64 + d, y as i64) == Some(true))
    });
    Image::from_fn(w, h, |x, y| {
        (-m..=m).any(|d| rows.get_checked(x as i64, y as i64 + d) == Some(true))
    })
}

#[cfg(test)]
mod tests {
    use super::quantised_score;

    #[test]
    fn quantised_score_equals_round_on_every_f32_in_range() {
        let round = |v: f32| (v.clamp(0.0, 1.0) * 65534.0).round() as u16 as f32 / 65534.0;
        // Every f32 in [0, 1], then the clamped and the odd ones.
        let unit = (0..=1.0f32.to_bits()).map(f32::from_bits);
        let odd = [-0.0, -1e-30, -3.0, 1.0000001, 7.5, f32::INFINITY, f32::NAN];
        for v in unit.chain(odd) {
            assert_eq!(quantised_score(v).to_bits(), round(v).to_bits(), "{v:e}");
        }
    }
}
