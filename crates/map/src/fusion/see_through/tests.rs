//! Eq. F.5 unit tests, and the walk of every ray as the reference.

use semcell_core::PointCloud;

use super::*;
use crate::fusion::integrate::{integrate_labelled_frame, labelled_cloud, LabelledCloud};
use crate::fusion::{encode, FusedHit, FusionConfig, LABEL_BACKGROUND};
use crate::integrate::{insert_world_points_watched, posed_points, InsertConfig};
use crate::octree::{for_each_ray_key, Hit};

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

/// One frame of `points` (world frame) with `labels`, seen by a camera at `origin`
/// looking along +z (100x100 pixels, f = 100): the scan, then Eq. F.5 on every
/// point's ray. Returns the leaves seen through.
fn frame(tree: &mut FusedOctree, points: &[[f32; 3]], labels: &[u16], origin: [f32; 3]) -> usize {
    let pose = Pose::from_translation(DVec3::from_array(origin.map(f64::from)));
    let mut cloud = PointCloud::with_capacity(points.len(), false, true);
    cloud.positions = points
        .iter()
        .map(|p| DVec3::from_array(p.map(f64::from)) - pose.translation)
        .collect();
    cloud.labels = labels.to_vec();
    let params = *tree.params();
    let (_, missed) = insert_world_points_watched(
        tree,
        points,
        &cloud,
        &[],
        origin,
        &InsertConfig::default(),
        |leaf| may_be_seen_through(leaf, &params),
    );
    let k = Intrinsics {
        fx: 100.0,
        fy: 100.0,
        cx: 50.0,
        cy: 50.0,
        width: 100,
        height: 100,
    };
    let rays = SeeThroughRays::new(
        points,
        &cloud.positions,
        labels,
        &k,
        (100, 100),
        &pose,
        origin,
        1,
        0.06,
    );
    see_through(tree, &missed, &rays)
}

#[test]
fn a_leaf_seen_through_loses_its_class_in_three_frames() {
    let mut tree = labelled_leaf(10);
    let (origin, behind) = ([0.01f32, 0.01, 0.0], [0.01f32, 0.01, 1.5]);
    for k in 0..3 {
        assert_eq!(label(&tree), Some(4), "after {k} frames");
        // Many rays through it in one frame count once.
        let n = frame(&mut tree, &[behind; 5], &[LABEL_BACKGROUND; 5], origin);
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
        assert_eq!(frame(&mut tree, &[behind], &[LABEL_NONE], origin), 0);
        // The leaf itself holds a point of this frame: it is a surface here.
        let at = [0.01f32, 0.01, 1.0];
        assert_eq!(frame(&mut tree, &[behind, at], &[7, LABEL_NONE], origin), 0);
        // Within the margin of the point: not seen through.
        let near = [0.01f32, 0.01, 1.05];
        assert_eq!(frame(&mut tree, &[near], &[7], origin), 0);
        // A ray through the leaf's corner (1.27 cm from its centre; half a leaf
        // is 1 cm): it may pass beside the surface the leaf holds.
        let (o2, b2) = ([0.001f32, 0.001, 0.0], [0.001f32, 0.001, 1.5]);
        assert_eq!(frame(&mut tree, &[b2], &[7], o2), 0);
    }
    assert_eq!(label(&tree), Some(4));
}

/// The first implementation of Eq. F.5, the reference: every sampled perceived
/// ray walked through the map cell by cell, each occupied labelled leaf not hit
/// by the frame whose centre lies within half a leaf of the ray updated once.
fn walked_see_through(
    tree: &mut FusedOctree,
    points: &[[f32; 3]],
    labels: &[u16],
    origin: [f32; 3],
    every: usize,
    margin_m: f32,
) -> usize {
    let coder = *tree.coder();
    let inner = 0.5 * coder.resolution();
    let mut hit: Vec<u64> = points
        .iter()
        .filter_map(|&p| coder.key_checked_f32(p).map(|k| k.morton()))
        .collect();
    hit.sort_unstable();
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
        let end = [0, 1, 2].map(|a| origin[a] + t * d[a]);
        let u = d.map(|v| f64::from(v / len));
        for_each_ray_key(&coder, origin, end, |k| {
            let c = coder.center(k);
            let v = [0, 1, 2].map(|i| c[i] - f64::from(origin[i]));
            let along = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
            if v.iter().map(|x| x * x).sum::<f64>() - along * along < inner * inner {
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
        let Some((node, depth)) = tree.search_node(OcTreeKey::from_morton(m)) else {
            continue;
        };
        let leaf = tree.payload_mut(node);
        if depth == TREE_DEPTH && may_be_seen_through(leaf, &params) {
            leaf.evidence.update_with_other(&[], 1.0);
            updated += 1;
        }
    }
    updated
}

/// A synthetic sequence with its exact labels (a tool removed, one moved, a
/// person walking through): the map after every frame is the same bit for bit
/// whether Eq. F.5 walks every sampled ray (the reference) or tests only the
/// leaves the scan missed, and the frames do see leaves through.
#[test]
fn the_scan_s_missed_leaves_give_the_walk_s_updates_on_a_sequence() {
    let mut sc = semcell_synth::SequenceConfig::with_seed(2);
    sc.visit_frames = 4;
    sc.laps = 3;
    sc.occlusion_frames = 6;
    let seq = semcell_synth::Sequence::generate(&sc).unwrap();
    let mut config = FusionConfig::default();
    config.cloud.stride = 2;
    config.see_through_every = 4;
    let mut ours = FusedOctree::new(0.02).unwrap();
    let mut walked = FusedOctree::new(0.02).unwrap();
    let mut seen_through = 0;
    for (i, f) in seq.cell.frames.iter().enumerate() {
        integrate_labelled_frame(&mut ours, &f.frame, &f.class_labels, None, &config).unwrap();
        // The reference: the same scan, then the walk.
        let LabelledCloud { cloud, weights } =
            labelled_cloud(&f.frame, &f.class_labels, None, &config).unwrap();
        let pose = f.frame.world_from_camera.unwrap_or_default();
        let points = posed_points(&cloud, &pose);
        let origin = pose.translation.as_vec3().to_array();
        insert_world_points_watched(
            &mut walked,
            &points,
            &cloud,
            &weights,
            origin,
            &config.insert,
            |_| false,
        );
        seen_through += walked_see_through(
            &mut walked,
            &points,
            &cloud.labels,
            origin,
            config.see_through_every as usize,
            config.see_through_margin_m,
        );
        assert!(
            encode(&ours) == encode(&walked),
            "maps differ after frame {i}"
        );
    }
    assert!(
        seen_through > 100,
        "only {seen_through} leaves seen through"
    );
}
