//! The fused map seen from a camera: the expected depth and label of every pixel of a
//! new view, rendered from the map's occupied leaves (a z-buffered splat of each
//! occupied leaf, the nearest one winning), on a grid of one sample every `stride`
//! pixels. The live map compares it with the measured depth to find what changed
//! (`semcell-live`'s gate).
//!
//! The tree walk skips every subtree that holds no occupied leaf (an inner node
//! carries the largest log-odds below it, as OctoMap's `updateInnerOccupancy` keeps it)
//! and every subtree whose bounding sphere lies behind the camera, beyond the depth
//! range or outside the image, so its cost follows the occupied surface in view.
//!
//! A leaf of edge `s` at camera depth `z` covers about `f s / z` pixels; it is drawn
//! as a square of that size around its centre's projection, at the depth of its
//! centre. The expected depth is therefore within half a leaf diagonal
//! (`sqrt(3) s / 2`) of the map's surface.
//!
//! # Coordinate system
//! Leaves in the world frame, seen through `world_from_camera` and the intrinsics
//! (pixel centres at integer coordinates). Grid cell `(i, j)` samples pixel
//! `(i * stride, j * stride)`.
//!
//! # Units
//! Metres, pixels.

use semcell_core::glam::DVec3;
use semcell_core::{Intrinsics, Pose, LABEL_NONE};

use super::FusedOctree;
use crate::octree::{OcTreeKey, TREE_DEPTH, TREE_MAX_VAL};

/// The map rendered into one view, on the sample grid.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpectedView {
    /// Grid columns (`ceil(width / stride)`).
    pub width: u32,
    /// Grid rows.
    pub height: u32,
    /// Pixels between samples.
    pub stride: u32,
    /// Expected depth per grid cell (camera z of the nearest occupied leaf), metres;
    /// 0 where no occupied leaf projects (nothing known there).
    pub depth_m: Vec<f32>,
    /// The winning class of that leaf ([`LABEL_NONE`] when unlabelled or nothing).
    pub labels: Vec<u16>,
    /// Occupied leaves drawn.
    pub leaves_drawn: usize,
}

impl ExpectedView {
    /// Expected depth at grid cell `(i, j)`, `None` when nothing is known there.
    pub fn depth_at(&self, i: u32, j: u32) -> Option<f32> {
        let d = self.depth_m[(j * self.width + i) as usize];
        (d > 0.0).then_some(d)
    }

    /// Expected label at grid cell `(i, j)`.
    pub fn label_at(&self, i: u32, j: u32) -> u16 {
        self.labels[(j * self.width + i) as usize]
    }
}

/// Renders `tree` into a view of `intrinsics` at `world_from_camera`, sampling every
/// `stride` pixels (at least 1) and drawing only leaves nearer than `max_depth_m`.
pub fn render_expected(
    tree: &FusedOctree,
    intrinsics: &Intrinsics,
    world_from_camera: &Pose,
    stride: u32,
    max_depth_m: f64,
) -> ExpectedView {
    let stride = stride.max(1);
    let (gw, gh) = (
        intrinsics.width.div_ceil(stride),
        intrinsics.height.div_ceil(stride),
    );
    let mut view = ExpectedView {
        width: gw,
        height: gh,
        stride,
        depth_m: vec![0.0; (gw * gh) as usize],
        labels: vec![LABEL_NONE; (gw * gh) as usize],
        leaves_drawn: 0,
    };
    if tree.is_empty() {
        return view;
    }
    let camera_from_world = world_from_camera.inverse();
    let params = *tree.params();
    let coder = *tree.coder();
    let res = coder.resolution();
    let k = intrinsics;
    let s = stride as f64;
    let (w, h) = (k.width as f64, k.height as f64);
    let near = 0.05;
    // Depth-first over (node, minimum-corner key, depth).
    let mut stack: Vec<(u32, OcTreeKey, u8)> = vec![(tree.root, OcTreeKey([0; 3]), 0)];
    while let Some((node, key, depth)) = stack.pop() {
        let payload = tree.payload(node);
        if !params.is_occupied(payload.log_odds) {
            continue; // no occupied leaf below (inner nodes hold the maximum)
        }
        let cells = 1u32 << (TREE_DEPTH - depth);
        let size = cells as f64 * res;
        let center = DVec3::from_array(
            key.0
                .map(|c| (c as f64 - TREE_MAX_VAL as f64 + 0.5 * cells as f64) * res),
        );
        let p = camera_from_world * center;
        let radius = 0.5 * size * 3f64.sqrt();
        if p.z + radius < near || p.z - radius > max_depth_m {
            continue;
        }
        if p.z > radius + near {
            // The sphere's image lies within this box around the centre's projection.
            let reach = radius / (p.z - radius);
            let (u, v) = (k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy);
            let (ru, rv) = (k.fx * reach * 1.5, k.fy * reach * 1.5);
            if u + ru < 0.0 || v + rv < 0.0 || u - ru > w - 1.0 || v - rv > h - 1.0 {
                continue;
            }
        }
        if tree.has_children(node) {
            let half = (cells / 2) as u16;
            for i in 0..8 {
                let Some(c) = tree.child(node, i) else {
                    continue;
                };
                let ck = OcTreeKey([
                    key.0[0] + if i & 1 != 0 { half } else { 0 },
                    key.0[1] + if i & 2 != 0 { half } else { 0 },
                    key.0[2] + if i & 4 != 0 { half } else { 0 },
                ]);
                stack.push((c, ck, depth + 1));
            }
            continue;
        }
        // An occupied leaf: splat it.
        if p.z <= near || p.z > max_depth_m {
            continue;
        }
        let z = p.z as f32;
        let label = payload.label().unwrap_or(LABEL_NONE);
        let (u, v) = (k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy);
        let (hu, hv) = (0.5 * k.fx * size / p.z, 0.5 * k.fy * size / p.z);
        let i0 = ((u - hu) / s).ceil().max(0.0) as i64;
        let i1 = ((u + hu) / s).floor().min(gw as f64 - 1.0) as i64;
        let j0 = ((v - hv) / s).ceil().max(0.0) as i64;
        let j1 = ((v + hv) / s).floor().min(gh as f64 - 1.0) as i64;
        // A leaf smaller than a grid step still marks its nearest sample.
        let (i0, i1) = if i0 > i1 {
            let i = (u / s).round() as i64;
            (i, i)
        } else {
            (i0, i1)
        };
        let (j0, j1) = if j0 > j1 {
            let j = (v / s).round() as i64;
            (j, j)
        } else {
            (j0, j1)
        };
        let mut drawn = false;
        for j in j0.max(0)..=j1.min(gh as i64 - 1) {
            for i in i0.max(0)..=i1.min(gw as i64 - 1) {
                let idx = (j as u32 * gw + i as u32) as usize;
                let d = &mut view.depth_m[idx];
                if *d == 0.0 || z < *d {
                    *d = z;
                    view.labels[idx] = label;
                    drawn = true;
                }
            }
        }
        view.leaves_drawn += usize::from(drawn);
    }
    view
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fusion::FusedHit;
    use crate::octree::Hit;

    #[test]
    fn a_wall_of_leaves_renders_at_its_depth_with_its_label() {
        // A 1 m x 1 m wall of 5 cm leaves at z = 2 m (cell centres 2.025 m), class 7;
        // a camera at the origin looking along +z sees it in the middle of the image.
        let mut tree = FusedOctree::new(0.05).unwrap();
        let mut hits = Vec::new();
        for a in -10..10 {
            for b in -10..10 {
                let p = [a as f64 * 0.05 + 0.01, b as f64 * 0.05 + 0.01, 2.01];
                let key = tree.coder().key_checked(p).unwrap();
                let mut h = FusedHit::default();
                h.add_weighted_point(None, Some(7), 1.0);
                hits.push((key, h));
            }
        }
        tree.apply_scan(&[], &hits);
        let k = Intrinsics::new(100.0, 100.0, 50.0, 50.0, 101, 101);
        let view = render_expected(&tree, &k, &Pose::IDENTITY, 2, 4.0);
        assert_eq!((view.width, view.height), (51, 51));
        // Pixel (50, 50) = grid (25, 25): the leaf centre depth, exactly (f32).
        assert_eq!(view.depth_at(25, 25), Some(2.025));
        assert_eq!(view.label_at(25, 25), 7);
        // The leftmost leaf's centre, x = -0.475 m at 2.025 m, projects to
        // u = 50 - 100 * 0.475 / 2.025 = 26.54 and is drawn 100 * 0.025 / 2.025 =
        // 1.23 px to each side: from 25.31, so pixel 26 (grid 13) is drawn, pixel 24
        // (grid 12) is not.
        assert!(view.depth_at(13, 25).is_some());
        assert_eq!(view.depth_at(12, 25), None);
        assert_eq!(view.label_at(12, 25), LABEL_NONE);
        // Beyond the depth range, nothing is drawn.
        let far = render_expected(&tree, &k, &Pose::IDENTITY, 2, 1.5);
        assert!(far.depth_m.iter().all(|&d| d == 0.0));
        assert_eq!(far.leaves_drawn, 0);
    }
}
