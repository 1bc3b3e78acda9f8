//! One posed, labelled frame into the fused map: OctoMap ray casting for occupancy
//! ([`crate::integrate::insert_posed_cloud_weighted`]), the per-pixel class and score
//! as the hit cells' observation (Eq. F.1), and no pixel of an excluded class (people)
//! integrated at all, within a margin around them.
//!
//! # Coordinate system
//! Points are back-projected in the camera frame and posed by the frame's
//! `world_from_camera` (the identity without one).

use semcell_core::{Image, LabelImage, RgbdFrame, LABEL_NONE};
use serde::{Deserialize, Serialize};

use super::FusedOctree;
use crate::cloud::{cloud_from_rgbd, CloudConfig, CloudError};
use crate::integrate::{insert_posed_cloud_weighted, InsertConfig, InsertStats};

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
        }
    }
}

/// Fuses `frame` with its per-pixel `labels` ([`LABEL_NONE`] = no label) and `scores`
/// (in `[0, 1]`; `None` = 1 everywhere) into `tree`.
pub fn integrate_labelled_frame(
    tree: &mut FusedOctree,
    frame: &RgbdFrame,
    labels: &LabelImage,
    scores: Option<&Image<f32>>,
    config: &FusionConfig,
) -> Result<InsertStats, CloudError> {
    let camera = CloudConfig {
        to_world: false,
        ..config.cloud
    };
    let (w, h) = frame.depth.size();
    let mut kept = frame.clone();
    let excluded = exclusion_mask(labels, &config.excluded_classes, config.exclusion_margin_px);
    for (d, &x) in kept.depth.pixels_mut().iter_mut().zip(excluded.pixels()) {
        if x {
            *d = 0;
        }
    }
    let gated = match scores {
        Some(s) if s.size() == (w, h) => Image::from_fn(w, h, |x, y| {
            if s.get(x, y) >= config.min_score {
                labels.get(x, y)
            } else {
                LABEL_NONE
            }
        }),
        _ => labels.clone(),
    };
    let cloud = cloud_from_rgbd(&kept, Some(&gated), &camera)?;
    // The scores reach the points through a second back-projection of the same pixels
    // (same order), scores quantised to 1 / 65534.
    let weights: Vec<f32> = match scores {
        Some(s) if s.size() == (w, h) => {
            let q = s.map(|v| (v.clamp(0.0, 1.0) * 65534.0).round() as u16);
            cloud_from_rgbd(&kept, Some(&q), &camera)?
                .labels
                .iter()
                .map(|&v| v as f32 / 65534.0)
                .collect()
        }
        _ => Vec::new(),
    };
    let pose = frame.world_from_camera.unwrap_or_default();
    Ok(insert_posed_cloud_weighted(
        tree,
        &cloud,
        &weights,
        &pose,
        &config.insert,
    ))
}

/// Pixels of `classes` grown by `margin` pixels (a square neighbourhood).
pub(crate) fn exclusion_mask(labels: &LabelImage, classes: &[u16], margin: u32) -> Image<bool> {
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
