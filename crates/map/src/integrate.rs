//! Integrators: point clouds and posed frames into an [`Octree`].
//!
//! [`insert_point_cloud`] follows OctoMap's `insertPointCloud` step for step: each end
//! point within the maximum range marks its cell occupied and the cells its ray
//! traverses free ([`crate::octree::compute_ray_keys`]); a ray longer than the range is cut there and
//! its end is not marked; a cell hit by any point of the scan is not also cleared
//! (occupied wins); each cell is updated once per scan. With `ray_casting` off only
//! the hits are integrated: the cheap insertion for single views.
//!
//! # Precision
//! Points are rounded to `f32` before keys and rays are computed, because OctoMap
//! stores a scan as float `point3d` (pyoctomap converts its input the same way). The
//! rounding moves a point by at most half an f32 ulp (0.12 um at 2 m, 4 um at 60 m),
//! which only matters for points within that distance of a cell boundary, and it
//! makes our free and occupied cells equal OctoMap's for the same cloud, cell for
//! cell (checked against pyoctomap in `tests/octree_octomap.rs`).
//!
//! # Speed
//! Rays are traced in parallel (rayon); each worker traces one ray at a time in a
//! function of its own, so that the traversal's state stays in registers
//! (`scan::trace_free`; the per-scan part of the setup in [`crate::octree::ray`]'s
//! `RayOrigin`), filters repeated cells through a small direct-mapped cache (the lane
//! keys are traced times an odd constant, so each value is its own hash) before
//! collecting them; the survivors are sorted in Morton order and deduplicated
//! (OctoMap hashes every traversed key into a `KeySet`), and the sorted keys are
//! applied in one tree walk ([`Octree::apply_scan`]).

use rayon::prelude::*;
use semcell_core::glam::DVec3;
use semcell_core::{PointCloud, Pose};
use serde::{Deserialize, Serialize};

use crate::cloud::{cloud_from_rgbd, CloudConfig, CloudError};
use crate::octree::ray::{LaneKey, RayOrigin};
use crate::octree::{OcTreeKey, Octree, Payload};
use crate::voxel::voxel_down_sample;
use cells::{count_free_only, occupied_cells, Attributes};
use scan::{scan_part, unhash_lane, ScanPart, ScanSettings, RECENT};

mod cells;
mod scan;
use semcell_core::{LabelImage, RgbdFrame};

/// How a cloud is inserted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InsertConfig {
    /// Rays longer than this are cut here and their end point is not marked occupied
    /// (OctoMap `maxrange`); `None` for unlimited. Metres.
    pub max_range_m: Option<f64>,
    /// Clear the cells between the sensor and each end point; `false` integrates the
    /// hits only.
    pub ray_casting: bool,
    /// OctoMap `discretize`: cast one ray per distinct end cell, from its centre.
    pub discretize: bool,
}

impl Default for InsertConfig {
    fn default() -> Self {
        Self {
            max_range_m: None,
            ray_casting: true,
            discretize: false,
        }
    }
}

/// What one insertion did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct InsertStats {
    /// Points in the input cloud.
    pub points: usize,
    /// Points skipped: outside the tree's range or not finite.
    pub points_rejected: usize,
    /// Distinct cells updated as free.
    pub free_cells: usize,
    /// Distinct cells updated as occupied.
    pub occupied_cells: usize,
}

/// Inserts `cloud` (map frame) measured from `origin` (map frame), OctoMap
/// `insertPointCloud` semantics; colours and labels of the points go into the hit
/// cells' payloads.
///
/// # Units
/// Metres.
pub fn insert_point_cloud<P: Payload>(
    tree: &mut Octree<P>,
    cloud: &PointCloud,
    origin: DVec3,
    config: &InsertConfig,
) -> InsertStats {
    let points: Vec<[f32; 3]> = cloud
        .positions
        .iter()
        .map(|p| p.as_vec3().to_array())
        .collect();
    insert_f32(
        tree,
        &points,
        cloud,
        None,
        origin.as_vec3().to_array(),
        config,
        |_| false,
    )
    .0
}

/// Hits only (no ray casting): the cheaper insertion for a single view.
pub fn insert_hits<P: Payload>(
    tree: &mut Octree<P>,
    cloud: &PointCloud,
    origin: DVec3,
    max_range_m: Option<f64>,
) -> InsertStats {
    let config = InsertConfig {
        max_range_m,
        ray_casting: false,
        discretize: false,
    };
    insert_point_cloud(tree, cloud, origin, &config)
}

/// Inserts a cloud given in the camera frame, posed by `world_from_camera`: points are
/// transformed in double precision ([`posed_points`]), the sensor origin is the camera
/// centre.
pub fn insert_posed_cloud<P: Payload>(
    tree: &mut Octree<P>,
    cloud_camera: &PointCloud,
    world_from_camera: &Pose,
    config: &InsertConfig,
) -> InsertStats {
    let points = posed_points(cloud_camera, world_from_camera);
    let origin = world_from_camera.translation.as_vec3().to_array();
    insert_f32(tree, &points, cloud_camera, None, origin, config, |_| false).0
}

/// The points of a camera-frame cloud in the world frame, as the posed insertions
/// take them: transformed in double precision, then single precision (OctoMap's
/// `point3d`).
pub fn posed_points(cloud_camera: &PointCloud, world_from_camera: &Pose) -> Vec<[f32; 3]> {
    cloud_camera
        .positions
        .iter()
        .map(|&p| (*world_from_camera * p).as_vec3().to_array())
        .collect()
}

/// [`insert_posed_cloud`] on points already posed ([`posed_points`] of `attrs`, the
/// sensor at `origin`), with a weight per point (the score of its label, handed to the
/// hit cells' payloads through [`crate::octree::Hit::add_weighted_point`]; `weights` has one entry
/// per point, or none), also returning the Morton codes, ascending, of
/// the leaves this scan updated as free (not hit) for which `watch` holds after the
/// update: the fused map's labelled leaves a frame passed through (Eq. F.5).
pub fn insert_world_points_watched<P: Payload>(
    tree: &mut Octree<P>,
    points_world: &[[f32; 3]],
    attrs: &PointCloud,
    weights: &[f32],
    origin: [f32; 3],
    config: &InsertConfig,
    watch: impl Fn(&P) -> bool,
) -> (InsertStats, Vec<u64>) {
    let weights = (weights.len() == points_world.len()).then_some(weights);
    insert_f32(tree, points_world, attrs, weights, origin, config, watch)
}

/// Inserts one RGB-D frame (plus an optional label image): back-projects it with
/// `cloud` (in the camera frame; `cloud.to_world` is ignored), optionally downsamples
/// it on a voxel grid of `voxel_size_m` in the camera frame (Open3D's
/// `voxel_down_sample`: centroids, mean colours, majority labels), and inserts it
/// posed by the frame's `world_from_camera` (the identity when it has none, i.e. the
/// map is in the camera frame).
pub fn insert_frame<P: Payload>(
    tree: &mut Octree<P>,
    frame: &RgbdFrame,
    labels: Option<&LabelImage>,
    cloud: &CloudConfig,
    voxel_size_m: Option<f64>,
    config: &InsertConfig,
) -> Result<InsertStats, CloudError> {
    let camera = CloudConfig {
        to_world: false,
        ..*cloud
    };
    let mut points = cloud_from_rgbd(frame, labels, &camera)?;
    if let Some(v) = voxel_size_m {
        points = voxel_down_sample(&points, v)?;
    }
    let pose = frame.world_from_camera.unwrap_or_default();
    Ok(insert_posed_cloud(tree, &points, &pose, config))
}

/// The shared insertion on single-precision points (attributes from `attrs`), with
/// the missed leaves `watch` holds for ([`insert_world_points_watched`]).
fn insert_f32<P: Payload>(
    tree: &mut Octree<P>,
    points: &[[f32; 3]],
    attrs: &PointCloud,
    weights: Option<&[f32]>,
    origin: [f32; 3],
    config: &InsertConfig,
    watch: impl Fn(&P) -> bool,
) -> (InsertStats, Vec<u64>) {
    let coder = *tree.coder();
    let colors = attrs.has_colors().then_some(&attrs.colors[..]);
    let labels = attrs.has_labels().then_some(&attrs.labels[..]);
    let max_range = config.max_range_m.filter(|r| *r >= 0.0);

    // OctoMap computeDiscreteUpdate: one end point per distinct cell, at its centre.
    let mut rejected = 0;
    let discrete: Vec<[f32; 3]>;
    let ends: &[[f32; 3]] = if config.discretize && config.ray_casting {
        // The distinct cells, by sorting their codes (OctoMap uses a KeySet; the order
        // of the rays does not change the key sets).
        let mut cells: Vec<u64> = points
            .par_iter()
            .filter_map(|&p| coder.key_checked_f32(p).map(|k| k.morton()))
            .collect();
        rejected += points.len() - cells.len();
        cells.par_sort_unstable();
        cells.dedup();
        discrete = cells
            .into_iter()
            .map(|m| coder.center(OcTreeKey::from_morton(m)).map(|c| c as f32))
            .collect();
        &discrete
    } else {
        points
    };

    let chunk = (ends.len() / (4 * rayon::current_num_threads().max(1))).max(1024);
    let with_attrs = std::mem::size_of::<P::Hit>() > 0 && (colors.is_some() || labels.is_some());
    // Without `discretize` the ends are the points: each keeps its index, so the hit
    // cells' attributes come from one sort instead of a lookup per point.
    let point_ends = !(config.discretize && config.ray_casting);
    let from = coder
        .key_checked_f32(origin)
        .map(|k| RayOrigin::new(&coder, origin, k));
    let scan = ScanSettings {
        coder: &coder,
        origin,
        from,
        max_range,
        ray_casting: config.ray_casting,
        keep_outside: with_attrs && point_ends,
    };
    let parts: Vec<ScanPart> = ends
        .par_chunks(chunk)
        // One cache per worker job, not per chunk: what it holds only saves pushes, the
        // free set after sorting is the same.
        .map_init(
            || vec![u64::MAX; if config.ray_casting { RECENT } else { 0 }],
            |recent, part| scan_part(&scan, part, recent),
        )
        .collect();

    let mut free: Vec<u64> = Vec::with_capacity(parts.iter().map(|p| p.free.len()).sum());
    let mut codes: Vec<u64> = Vec::with_capacity(parts.iter().map(|p| p.hits.len()).sum());
    for part in parts {
        rejected += part.rejected;
        free.extend(part.free);
        codes.extend(part.hits);
    }
    let attributes = with_attrs.then_some(Attributes {
        colors,
        labels,
        weights,
    });
    let (cells, hits) = occupied_cells::<P::Hit>(&codes, points, &coder, attributes, point_ends);
    let occ: Vec<(u64, u32)> = cells
        .iter()
        .enumerate()
        .map(|(i, &m)| (m, i as u32))
        .collect();
    free.par_iter_mut()
        .for_each(|p| *p = LaneKey(unhash_lane(*p)).key().morton());
    free.par_sort_unstable();
    free.dedup();
    let free_only = count_free_only(&free, &occ);
    let watched = tree.apply_sorted_watched(&free, &occ, &hits, watch);
    let stats = InsertStats {
        points: points.len(),
        points_rejected: rejected,
        free_cells: free_only,
        occupied_cells: occ.len(),
    };
    tracing::debug!(?stats, "inserted scan");
    (stats, watched)
}
