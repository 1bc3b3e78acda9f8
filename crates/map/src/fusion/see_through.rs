//! Leaves a frame sees through (Eq. F.5 of ARCHITECTURE.md): a perceived pixel whose
//! measured surface lies behind an occupied, labelled leaf on its ray says that
//! whatever the leaf's class is, it is not in the way of that pixel. Each such leaf
//! (not hit by the frame) gains one frame's background evidence, `q_o = 1`, once per
//! frame however many rays pass through it.
//!
//! OctoMap already lowers such a leaf's occupancy by a miss (`ln(0.4 / 0.6)` = -0.41 per
//! frame against +0.85 per hit, clamped at 3.5), so a leaf occupied by many frames
//! stays occupied for 9 frames that see through it, and without this rule it kept its
//! class all that time: on apc_shelf the map's first leaf on the ray of most cells
//! where it disagreed with a held-back frame lay 3 to 60 cm in front of the measured
//! surface (median 8-21 cm), labelled by earlier frames, while the agreeing cells'
//! leaves lay within 2.5 cm (`semcell_bench::live::held_back::split`).
//!
//! # How it is found
//! Only a leaf that this frame's OctoMap scan updated as free (a ray passed through
//! it, none ended in it) can be seen through, so the scan hands over the occupied,
//! labelled leaves among its free cells (`crate::integrate::insert_world_points_watched`);
//! usually a few hundred of a frame's 10^5 free cells, and none once the map agrees
//! with the view. For each of them the sampled rays that can reach its inscribed
//! sphere are those whose pixels lie in the projection of the sphere's bounding box,
//! found per pixel row in [`SeeThroughRays`]; each of those is tested exactly (centre
//! within half a leaf of the ray, the leaf left before the ray's end). The leaves
//! found are those a walk of every sampled ray through the map visits and tests (the
//! first implementation; kept as the reference of the unit tests), at a small
//! fraction of its cost: the walk visited about 10^6 cells per 640x480 frame.
//!
//! # Coordinate system
//! World frame points and sensor origin (single precision, OctoMap's `point3d`); each
//! sampled ray also keeps the pixel its point came from (pixel centres at integer
//! coordinates, `semcell_core::Intrinsics::project`).
//!
//! # Units
//! Metres, pixels.

use semcell_core::glam::DVec3;
use semcell_core::{Intrinsics, Pose, LABEL_NONE};

use super::{FusedOctree, FusedPayload};
use crate::octree::{OcTreeKey, OccupancyParams, TREE_DEPTH};

/// Whether a leaf the scan missed may be seen through (Eq. F.5): still occupied after
/// the miss, with class evidence. The scan's `watch`.
#[inline]
pub fn may_be_seen_through(leaf: &FusedPayload, params: &OccupancyParams) -> bool {
    params.is_occupied(leaf.log_odds) && !leaf.evidence.is_empty()
}

/// One frame's Eq. F.5 rays: every `every`-th point (perceived ones only: points
/// [`LABEL_NONE`] are skipped), each from the sensor origin to `margin_m` before its
/// point, indexed by the pixel row and column its point came from.
#[derive(Debug, Clone)]
pub struct SeeThroughRays {
    origin: [f32; 3],
    /// Per ray: unit direction, and the length of the walked segment.
    rays: Vec<([f64; 3], f64)>,
    /// `row_start[v]..row_start[v + 1]`: the rays of pixel row `v` in `columns`.
    row_start: Vec<u32>,
    /// (pixel column, ray index), by row then column.
    columns: Vec<(u32, u32)>,
    intrinsics: Intrinsics,
    camera_from_world: Pose,
    size: (u32, u32),
}

impl SeeThroughRays {
    /// The rays of a frame of `size` pixels whose points are `points_world` (posed from
    /// `points_camera` by `world_from_camera`, the sensor at its translation `origin`),
    /// with their `labels`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        points_world: &[[f32; 3]],
        points_camera: &[DVec3],
        labels: &[u16],
        intrinsics: &Intrinsics,
        size: (u32, u32),
        world_from_camera: &Pose,
        origin: [f32; 3],
        every: usize,
        margin_m: f32,
    ) -> Self {
        let (w, h) = size;
        let mut rays = Vec::new();
        let mut pixels: Vec<(u32, u32)> = Vec::new();
        let n = if every == 0 {
            0
        } else {
            points_world
                .len()
                .min(points_camera.len())
                .min(labels.len())
        };
        for i in (0..n).step_by(every.max(1)) {
            if labels[i] == LABEL_NONE {
                continue;
            }
            let p = points_world[i];
            let d = [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]];
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if len <= margin_m {
                continue;
            }
            let Some((u, v)) = intrinsics.project(points_camera[i]) else {
                continue;
            };
            let (u, v) = (u.round(), v.round());
            if u < 0.0 || v < 0.0 || u >= f64::from(w) || v >= f64::from(h) {
                continue;
            }
            // The walked segment ends where the first implementation's walk ended.
            let t = 1.0 - margin_m / len;
            let end = [0, 1, 2].map(|a| origin[a] + t * d[a]);
            let walked = end
                .iter()
                .zip(origin)
                .map(|(&e, o)| f64::from(e - o).powi(2))
                .sum::<f64>()
                .sqrt();
            pixels.push((v as u32, u as u32));
            rays.push((d.map(|x| f64::from(x / len)), walked));
        }
        // Points come in pixel order, so rays are sorted by row then column already;
        // sort anyway, the index must not depend on it.
        let mut order: Vec<u32> = (0..rays.len() as u32).collect();
        order.sort_unstable_by_key(|&r| pixels[r as usize]);
        let mut row_start = vec![0u32; h as usize + 1];
        for &(v, _) in &pixels {
            row_start[v as usize + 1] += 1;
        }
        for v in 0..h as usize {
            row_start[v + 1] += row_start[v];
        }
        let columns = order.iter().map(|&r| (pixels[r as usize].1, r)).collect();
        Self {
            origin,
            rays,
            row_start,
            columns,
            intrinsics: *intrinsics,
            camera_from_world: world_from_camera.inverse(),
            size,
        }
    }

    /// Number of rays.
    pub fn len(&self) -> usize {
        self.rays.len()
    }

    /// Whether the frame casts no ray.
    pub fn is_empty(&self) -> bool {
        self.rays.is_empty()
    }

    /// The pixel window (`u0..=u1`, `v0..=v1`) holding every ray that can cross the
    /// ball of radius `r` about `center` (world): the projection of the ball's
    /// bounding box in the camera frame, one pixel wider each side for rounding. The
    /// whole image when the box reaches behind the camera.
    fn window(&self, center: DVec3, r: f64) -> [u32; 4] {
        let (w, h) = self.size;
        let full = [0, w.saturating_sub(1), 0, h.saturating_sub(1)];
        let c = self.camera_from_world * center;
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for corner in 0..8 {
            let s = |bit: u32| if corner & (1 << bit) == 0 { -r } else { r };
            let p = c + DVec3::new(s(0), s(1), s(2));
            let Some((u, v)) = self.intrinsics.project(p) else {
                return full;
            };
            lo = [lo[0].min(u), lo[1].min(v)];
            hi = [hi[0].max(u), hi[1].max(v)];
        }
        let clamp = |x: f64, max: u32| x.clamp(0.0, f64::from(max)) as u32;
        [
            clamp(lo[0].floor() - 1.0, full[1]),
            clamp(hi[0].ceil() + 1.0, full[1]),
            clamp(lo[1].floor() - 1.0, full[3]),
            clamp(hi[1].ceil() + 1.0, full[3]),
        ]
    }

    /// Whether one of the rays crosses the leaf centred at `center` (world) through its
    /// inscribed sphere (radius `r`, half a leaf) and leaves it before its end (the
    /// walk from the origin visits every cell but the end's: the cell's exit along the
    /// ray comes before the segment's end, and after the origin).
    fn crosses(&self, center: [f64; 3], r: f64) -> bool {
        let [u0, u1, v0, v1] = self.window(DVec3::from_array(center), r);
        let v = [0, 1, 2].map(|i| center[i] - f64::from(self.origin[i]));
        let v2 = v.iter().map(|x| x * x).sum::<f64>();
        for row in v0..=v1 {
            let span = &self.columns
                [self.row_start[row as usize] as usize..self.row_start[row as usize + 1] as usize];
            let first = span.partition_point(|&(u, _)| u < u0);
            for &(_, ray) in span[first..].iter().take_while(|&&(u, _)| u <= u1) {
                let (dir, walked) = self.rays[ray as usize];
                let along = v[0] * dir[0] + v[1] * dir[1] + v[2] * dir[2];
                if v2 - along * along >= r * r {
                    continue;
                }
                // Exit of the cell (the slabs of half-width r about the centre).
                let exit = (0..3)
                    .filter(|&i| dir[i] != 0.0)
                    .map(|i| (v[i] + r.copysign(dir[i])) / dir[i])
                    .fold(f64::INFINITY, f64::min);
                if exit > 0.0 && exit < walked {
                    return true;
                }
            }
        }
        false
    }
}

/// Eq. F.5: each of `candidates` (Morton codes of the leaves this frame's scan missed
/// and [`may_be_seen_through`] held for: occupied, with class evidence, no point of
/// the frame in them) that one of `rays` crosses through its inscribed sphere before
/// the ray's end gains `q_b = 1` once. Returns the leaves updated. Pruned nodes
/// (several leaves with equal evidence) are left alone.
pub fn see_through(tree: &mut FusedOctree, candidates: &[u64], rays: &SeeThroughRays) -> usize {
    if rays.is_empty() {
        return 0;
    }
    let coder = *tree.coder();
    let inner = 0.5 * coder.resolution();
    let params = *tree.params();
    let mut updated = 0;
    for &m in candidates {
        let key = OcTreeKey::from_morton(m);
        if !rays.crosses(coder.center(key), inner) {
            continue;
        }
        let Some((node, depth)) = tree.search_node(key) else {
            continue;
        };
        let leaf = tree.payload_mut(node);
        if depth != TREE_DEPTH || !may_be_seen_through(leaf, &params) {
            continue;
        }
        leaf.evidence.update_with_other(&[], 1.0);
        updated += 1;
    }
    updated
}

#[cfg(test)]
mod tests;
