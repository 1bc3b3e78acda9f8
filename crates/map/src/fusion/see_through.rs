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
//! # Coordinate system
//! World frame points and sensor origin, as [`crate::octree::for_each_ray_key`] takes
//! them (single precision, OctoMap's `point3d`).
//!
//! # Units
//! Metres.

use semcell_core::LABEL_NONE;

use super::FusedOctree;
use crate::octree::{for_each_ray_key, TREE_DEPTH};

/// Eq. F.5: every `every`-th point of `points` (world frame, with `labels`; points
/// [`LABEL_NONE`] were not perceived and are skipped) casts its ray from `origin` to
/// `margin_m` before the point; each occupied leaf with class evidence whose centre
/// lies within half a leaf of one of those rays (the ray crosses its inscribed sphere)
/// and that no point of `points` falls into gains `q_b = 1` once. Returns the leaves
/// updated. Pruned nodes (several leaves with equal evidence) are left alone.
pub fn see_through(
    tree: &mut FusedOctree,
    points: &[[f32; 3]],
    labels: &[u16],
    origin: [f32; 3],
    every: usize,
    margin_m: f32,
) -> usize {
    if every == 0 || labels.len() != points.len() {
        return 0;
    }
    let coder = *tree.coder();
    let inner = 0.5 * coder.resolution();
    let mut hit: Vec<u64> = points
        .iter()
        .filter_map(|&p| coder.key_checked_f32(p).map(|k| k.morton()))
        .collect();
    hit.sort_unstable();
    hit.dedup();
    let mut passed: Vec<u64> = Vec::new();
    for (p, _) in points
        .iter()
        .zip(labels)
        .step_by(every)
        .filter(|(_, &l)| l != LABEL_NONE)
    {
        let d = [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if len <= margin_m {
            continue;
        }
        let t = 1.0 - margin_m / len;
        let end = [
            origin[0] + t * d[0],
            origin[1] + t * d[1],
            origin[2] + t * d[2],
        ];
        let u = d.map(|v| f64::from(v / len));
        for_each_ray_key(&coder, origin, end, |k| {
            // Only leaves the ray crosses through their inscribed sphere (centre
            // within half a leaf of the ray): one that the ray clips at a corner or an
            // edge may hold the surface right beside the ray (an object's silhouette).
            let c = coder.center(k);
            let v = [0, 1, 2].map(|i| c[i] - f64::from(origin[i]));
            let along = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
            let off2 = v.iter().map(|x| x * x).sum::<f64>() - along * along;
            if off2 < inner * inner {
                passed.push(k.morton());
            }
        });
    }
    passed.sort_unstable();
    passed.dedup();
    let params = *tree.params();
    let mut updated = 0;
    for m in passed {
        if hit.binary_search(&m).is_ok() {
            continue;
        }
        let key = crate::octree::OcTreeKey::from_morton(m);
        let Some((node, depth)) = tree.search_node(key) else {
            continue;
        };
        let leaf = tree.payload_mut(node);
        if depth != TREE_DEPTH || !params.is_occupied(leaf.log_odds) || leaf.evidence.is_empty() {
            continue;
        }
        leaf.evidence.update_with_other(&[], 1.0);
        updated += 1;
    }
    updated
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fusion::{FusedHit, LABEL_BACKGROUND};
    use crate::octree::Hit;

    /// A leaf at (0, 0, 1) m labelled class 4 by `frames` frames of score 1.
    fn labelled_leaf(frames: usize) -> FusedOctree {
        let mut tree = FusedOctree::new(0.02).unwrap();
        let key = tree.coder().key_checked([0.0, 0.0, 1.0]).unwrap();
        for _ in 0..frames {
            let mut hit = FusedHit::default();
            hit.add_weighted_point(None, Some(4), 1.0);
            tree.apply_scan(&[], &[(key, hit)]);
        }
        tree
    }

    fn label(tree: &FusedOctree) -> Option<u16> {
        let key = tree.coder().key_checked([0.0, 0.0, 1.0]).unwrap();
        tree.search_key(key).and_then(|(p, _)| p.label())
    }

    #[test]
    fn a_leaf_seen_through_loses_its_class_in_three_frames() {
        let mut tree = labelled_leaf(10);
        let (origin, behind) = ([0.01f32, 0.01, 0.0], [0.01f32, 0.01, 1.5]);
        for k in 0..3 {
            assert_eq!(label(&tree), Some(4), "after {k} frames");
            // Many rays through it in one frame count once.
            let n = see_through(
                &mut tree,
                &[behind; 5],
                &[LABEL_BACKGROUND; 5],
                origin,
                1,
                0.06,
            );
            assert_eq!(n, 1);
        }
        assert_eq!(label(&tree), None);
    }

    #[test]
    fn unperceived_rays_and_hit_leaves_are_not_seen_through() {
        let mut tree = labelled_leaf(10);
        let (origin, behind) = ([0.01f32, 0.01, 0.0], [0.01f32, 0.01, 1.5]);
        for _ in 0..5 {
            // Not perceived: no class evidence.
            assert_eq!(
                see_through(&mut tree, &[behind], &[LABEL_NONE], origin, 1, 0.06),
                0
            );
            // The leaf itself holds a point of this frame: it is a surface here.
            let at = [0.01f32, 0.01, 1.0];
            let n = see_through(&mut tree, &[behind, at], &[7, LABEL_NONE], origin, 1, 0.06);
            assert_eq!(n, 0);
            // Within the margin of the point: not seen through.
            let near = [0.01f32, 0.01, 1.05];
            assert_eq!(see_through(&mut tree, &[near], &[7], origin, 1, 0.06), 0);
            // A ray through the leaf's corner (1.27 cm from its centre; half a leaf
            // is 1 cm): it may pass beside the surface the leaf holds.
            let (o2, b2) = ([0.001f32, 0.001, 0.0], [0.001f32, 0.001, 1.5]);
            assert_eq!(see_through(&mut tree, &[b2], &[7], o2, 1, 0.06), 0);
        }
        assert_eq!(label(&tree), Some(4));
    }
}
