//! The up axis of a posed sequence, for datasets whose world frame is not z-up
//! (7-Scenes and 3DMatch poses are in the first camera's frame).
//!
//! Two cues, both in the world frame of the poses:
//! - **cameras**: the mean of every camera's up axis, `R_i * (0, -1, 0)` (image up; a
//!   hand-held or robot camera is held roughly upright), normalised. Always available,
//!   but off by the cameras' mean roll and pitch (a camera looking down at a table is
//!   pitched by tens of degrees).
//! - **planes**: in a few frames spread over the sequence, the largest planes of the
//!   depth points (sequential RANSAC, `semcell_perception::plane::extract_planes`), each
//!   normal oriented towards its camera and taken to the world frame. Those within
//!   `max_tilt_deg` of the camera cue are candidates: floors, table tops and shelf boards
//!   seen from above (walls facing a camera that looks down are further, ceilings seen
//!   from below point away). The direction most of them agree on is the one whose
//!   neighbours within `refine_deg` hold the most inliers (a vote per normal); the mean of
//!   those neighbours, weighted by inlier count and refined twice (Eq. G.1:
//!   `up = normalise(sum_k w_k n_k)` over the normals within `refine_deg` of `up`), is the
//!   estimate when they hold at least `min_support` of the sampled points. The same
//!   surfaces are seen from many frames, so they outvote any one slanted plane.
//!
//! The camera trajectory's plane is not used: hand-held sequences (TUM fr1/desk) move
//! the camera up and down as much as sideways.

use semcell_core::glam::DVec3;
use semcell_core::RgbdFrame;
use semcell_perception::plane::{extract_planes, RansacConfig};

use crate::geometry::strided_points;
use serde::{Deserialize, Serialize};

/// Where an up axis came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UpSource {
    /// Given by a flag, a configuration or the dataset.
    Given,
    /// The horizontal planes of the depth (Eq. G.1).
    Planes,
    /// The cameras' mean up axis only (too few horizontal planes).
    Cameras,
}

impl std::fmt::Display for UpSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Given => "given",
            Self::Planes => "horizontal planes of the depth",
            Self::Cameras => "the cameras' mean up axis",
        })
    }
}

/// An estimated up axis with its evidence.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UpEstimate {
    /// Unit up vector, world frame.
    pub up: DVec3,
    /// Which cue gave it.
    pub source: UpSource,
    /// The cameras' mean up axis (the first cue), unit, world frame.
    pub cameras_up: DVec3,
    /// Horizontal planes that voted (over the sampled frames).
    pub planes: usize,
    /// Fraction of the sampled points on those planes.
    pub support: f64,
    /// Inlier-weighted RMS angle of the voting normals to `up`, degrees.
    pub spread_deg: f64,
}

/// Parameters of [`estimate_up`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GravityConfig {
    /// Frames sampled for planes, evenly over the posed ones.
    pub frames: usize,
    /// Every `stride_px`-th pixel of each row and column is back-projected.
    pub stride_px: u32,
    /// Depth at or beyond this is ignored, metres.
    pub max_depth_m: f64,
    /// Planes up to this far from each frame's plane count, metres (RANSAC threshold).
    pub distance_m: f64,
    /// Planes per frame.
    pub planes_per_frame: usize,
    /// A plane needs at least this fraction of its frame's points.
    pub min_plane_frac: f64,
    /// Normals within this angle of the cameras' up axis are horizontal, degrees.
    pub max_tilt_deg: f64,
    /// The refinement keeps normals within this angle of the running estimate, degrees.
    pub refine_deg: f64,
    /// Horizontal planes must hold this fraction of the sampled points.
    pub min_support: f64,
}

impl Default for GravityConfig {
    fn default() -> Self {
        Self {
            frames: 12,
            stride_px: 4,
            max_depth_m: 4.0,
            distance_m: 0.015,
            planes_per_frame: 4,
            min_plane_frac: 0.05,
            max_tilt_deg: 60.0,
            refine_deg: 10.0,
            min_support: 0.05,
        }
    }
}

/// The up axis of `frames` from their poses and depth; `None` when no frame is posed.
pub fn estimate_up(frames: &[RgbdFrame], config: &GravityConfig) -> Option<UpEstimate> {
    let posed: Vec<&RgbdFrame> = frames
        .iter()
        .filter(|f| f.world_from_camera.is_some())
        .collect();
    let cameras_up = posed
        .iter()
        .filter_map(|f| f.world_from_camera)
        .map(|p| p.rotation * DVec3::NEG_Y)
        .sum::<DVec3>()
        .try_normalize()?;
    let max_tilt = config.max_tilt_deg.to_radians().cos();
    let (mut votes, mut sampled) = (Vec::new(), 0usize);
    let n = config.frames.max(1).min(posed.len());
    for k in 0..n {
        let frame = posed[k * posed.len() / n];
        let points = strided_points(frame, config.stride_px, config.max_depth_m);
        sampled += points.len();
        let min_inliers = ((points.len() as f64 * config.min_plane_frac) as usize).max(50);
        let ransac = RansacConfig {
            distance_m: config.distance_m,
            max_iterations: 300,
            seed: 0x6a1 + k as u64,
            ..RansacConfig::default()
        };
        let rotation = frame.world_from_camera.expect("posed").rotation;
        for fit in extract_planes(&points, &ransac, config.planes_per_frame, min_inliers) {
            let normal = rotation * fit.plane.oriented_towards(DVec3::ZERO).normal;
            if normal.dot(cameras_up) >= max_tilt {
                votes.push((normal, fit.inliers.len() as f64));
            }
        }
    }
    let near = config.refine_deg.to_radians().cos();
    let agreeing = |u: DVec3| -> f64 {
        votes
            .iter()
            .filter(|v| v.0.dot(u) >= near)
            .map(|v| v.1)
            .sum()
    };
    let mode = votes
        .iter()
        .map(|v| (v.0, agreeing(v.0)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    let support = match mode {
        Some((_, w)) if sampled > 0 => w / sampled as f64,
        _ => 0.0,
    };
    let Some((mode, _)) = mode.filter(|_| support >= config.min_support) else {
        return Some(UpEstimate {
            up: cameras_up,
            source: UpSource::Cameras,
            cameras_up,
            planes: votes.len(),
            support,
            spread_deg: 0.0,
        });
    };
    let mut up = mode;
    for _ in 0..3 {
        up = weighted_mean(&votes, |n| n.dot(up) >= near).unwrap_or(up);
    }
    let kept: Vec<_> = votes.iter().filter(|v| v.0.dot(up) >= near).collect();
    let kept_weight: f64 = kept.iter().map(|v| v.1).sum();
    let spread = kept
        .iter()
        .map(|(n, w)| w * n.dot(up).clamp(-1.0, 1.0).acos().powi(2))
        .sum::<f64>()
        / kept_weight.max(f64::MIN_POSITIVE);
    Some(UpEstimate {
        up,
        source: UpSource::Planes,
        cameras_up,
        planes: kept.len(),
        support: kept_weight / sampled as f64,
        spread_deg: spread.sqrt().to_degrees(),
    })
}

/// Eq. G.1 over the votes whose normal passes `keep`.
fn weighted_mean(votes: &[(DVec3, f64)], keep: impl Fn(DVec3) -> bool) -> Option<DVec3> {
    votes
        .iter()
        .filter(|v| keep(v.0))
        .map(|(n, w)| *n * *w)
        .sum::<DVec3>()
        .try_normalize()
}
