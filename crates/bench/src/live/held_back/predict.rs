//! The predictions of a held-back frame's labels besides the splatted map: the
//! previous frame warped in (Eq. H.1), the map ray cast (Eq. H.3) and the map at the
//! frame's measured surface (Eq. H.4); see the parent module's docs.
//!
//! # Coordinate system
//! Camera frames posed by `world_from_camera`; grid cell `(i, j)` samples pixel
//! `(i s, j s)`.

use semcell_core::{Pose, RgbdFrame, LABEL_NONE};
use semcell_map::fusion::{FusedOctree, FusedPayload};
use semcell_map::octree::OcTreeKey;

use super::split::CastLeaf;

/// Eq. H.1: `previous`'s labels warped into `frame`'s grid.
pub(super) fn warp(
    previous: &RgbdFrame,
    labels: &[u16],
    frame: &RgbdFrame,
    stride: u32,
) -> Vec<u16> {
    let (gw, gh) = (
        frame.intrinsics.width.div_ceil(stride),
        frame.intrinsics.height.div_ceil(stride),
    );
    let mut depth = vec![f64::INFINITY; (gw * gh) as usize];
    let mut out = vec![LABEL_NONE; (gw * gh) as usize];
    let (Some(from), Some(to)) = (previous.world_from_camera, frame.world_from_camera) else {
        return out;
    };
    let camera_from_previous = to.inverse() * from;
    let (w, h) = previous.depth.size();
    let s = f64::from(stride);
    for y in 0..h {
        for x in 0..w {
            let Some(z) = previous.depth_m(x, y) else {
                continue;
            };
            let p = camera_from_previous
                * previous
                    .intrinsics
                    .unproject(f64::from(x), f64::from(y), f64::from(z));
            let Some((u, v)) = frame.intrinsics.project(p) else {
                continue;
            };
            let (i, j) = ((u / s).round(), (v / s).round());
            if p.z <= 0.0 || i < 0.0 || j < 0.0 || i >= f64::from(gw) || j >= f64::from(gh) {
                continue;
            }
            let c = (j as u32 * gw + i as u32) as usize;
            if p.z < depth[c] {
                depth[c] = p.z;
                out[c] = labels[(y * w + x) as usize];
            }
        }
    }
    out
}

/// Eq. H.3: the first occupied leaf of `tree` on the ray of each of `cells` (grid cell
/// `c` is pixel `((c % gw) s, (c / gw) s)`), up to `max_depth_m`, with its camera depth
/// offset from the frame's measured depth there; its winning class is the prediction.
pub(super) fn ray_cast(
    tree: &FusedOctree,
    frame: &RgbdFrame,
    pose: &Pose,
    cells: &[usize],
    gw: u32,
    stride: u32,
    max_depth_m: f64,
) -> Vec<Option<CastLeaf>> {
    let mut out = vec![None; (gw * frame.intrinsics.height.div_ceil(stride)) as usize];
    let step = 0.5 * tree.resolution();
    let k = &frame.intrinsics;
    for &c in cells {
        let (x, y) = ((c as u32 % gw) * stride, (c as u32 / gw) * stride);
        let mut z = step;
        while z < max_depth_m {
            let p = *pose * k.unproject(f64::from(x), f64::from(y), z);
            if let Some((_, leaf)) = occupied_leaf(tree, p.to_array()) {
                let measured = frame.depth_m(x, y).map_or(z, f64::from);
                out[c] = Some(CastLeaf {
                    payload: *leaf,
                    depth_offset_m: z - measured,
                });
                break;
            }
            z += step;
        }
    }
    out
}

/// Eq. H.4: the winning class of the map's leaf at each of `cells`' measured points
/// (grid cell `c` is pixel `((c % gw) s, (c / gw) s)`, posed by `pose`): the leaf
/// holding the point when it is occupied, else the occupied one of its 26 neighbours
/// whose centre lies nearest the point, else none.
pub(super) fn at_surface(
    tree: &FusedOctree,
    frame: &RgbdFrame,
    pose: &Pose,
    cells: &[usize],
    gw: u32,
    stride: u32,
) -> Vec<u16> {
    let mut out = vec![LABEL_NONE; (gw * frame.intrinsics.height.div_ceil(stride)) as usize];
    let r = tree.resolution();
    let occupied_label = |p: [f64; 3]| {
        occupied_leaf(tree, p)
            .map(|(key, leaf)| (tree.coder().center(key), leaf.label().unwrap_or(LABEL_NONE)))
    };
    for &c in cells {
        let (x, y) = ((c as u32 % gw) * stride, (c as u32 / gw) * stride);
        let Some(z) = frame.depth_m(x, y) else {
            continue;
        };
        let p = (*pose
            * frame
                .intrinsics
                .unproject(f64::from(x), f64::from(y), f64::from(z)))
        .to_array();
        if let Some((_, label)) = occupied_label(p) {
            out[c] = label;
            continue;
        }
        let mut best: Option<(f64, u16)> = None;
        for dx in [-1.0, 0.0, 1.0] {
            for dy in [-1.0, 0.0, 1.0] {
                for dz in [-1.0, 0.0, 1.0] {
                    let q = [p[0] + dx * r, p[1] + dy * r, p[2] + dz * r];
                    if let Some((centre, label)) = occupied_label(q) {
                        let d2: f64 = (0..3).map(|i| (centre[i] - p[i]).powi(2)).sum();
                        if best.is_none_or(|(b, _)| d2 < b) {
                            best = Some((d2, label));
                        }
                    }
                }
            }
        }
        out[c] = best.map_or(LABEL_NONE, |(_, label)| label);
    }
    out
}

/// The occupied leaf of `tree` holding `p` (metres, map frame) and its key; `None` in
/// free or unknown space or outside the tree.
fn occupied_leaf(tree: &FusedOctree, p: [f64; 3]) -> Option<(OcTreeKey, &FusedPayload)> {
    let key = tree.coder().key_checked(p)?;
    let (leaf, _) = tree.search_key(key)?;
    tree.params()
        .is_occupied(leaf.log_odds)
        .then_some((key, leaf))
}
