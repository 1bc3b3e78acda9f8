//! The semantic payload: colours average, labels accumulate per leaf, label queries,
//! and the pruning rule (occupied leaves merge only with equal histograms; free leaves
//! merge on log-odds alone and drop their labels).

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, PointCloud};
use semcell_map::integrate::{insert_hits, insert_point_cloud, InsertConfig};
use semcell_map::octree::OcTreeKey;
use semcell_map::semantic::{LabelHistogram, SemanticOctree};

fn cloud(points: &[(DVec3, [u8; 3], u16)]) -> PointCloud {
    PointCloud {
        positions: points.iter().map(|p| p.0).collect(),
        colors: points.iter().map(|p| p.1).collect(),
        labels: points.iter().map(|p| p.2).collect(),
    }
}

#[test]
fn colours_average_and_labels_accumulate_per_leaf() {
    let mut t = SemanticOctree::new(0.1).unwrap();
    let p = DVec3::new(0.51, 0.52, 0.53);
    let c = cloud(&[
        (p, [10, 20, 30], 2),
        (p + DVec3::splat(0.01), [30, 40, 50], 2),
        (p + DVec3::splat(0.02), [20, 30, 40], 5),
    ]);
    insert_hits(&mut t, &c, DVec3::ZERO, None);
    insert_hits(&mut t, &c, DVec3::ZERO, None);
    let (leaf, depth) = t.search(p).unwrap();
    assert_eq!(depth, 16);
    // One hit per scan for the cell, however many points: 2 x log-odds(0.7).
    assert_eq!(leaf.log_odds, 2.0 * t.params().hit);
    assert_eq!(leaf.color(), Some([20, 30, 40]));
    assert_eq!(leaf.color_weight(), 6.0);
    assert_eq!(leaf.labels.counts(), &[(2, 4), (5, 2)]);
    assert_eq!(leaf.label(), Some(2));
    // Hits only: no free space.
    assert!(t.state_at(DVec3::new(0.25, 0.25, 0.25)).is_unknown());
}

#[test]
fn label_queries_find_leaves_bounds_and_centroid() {
    let mut t = SemanticOctree::new(0.1).unwrap();
    let mut pts = Vec::new();
    // Label 3: a row of 4 cells along x at y = z = 0.05; label 4: one cell.
    for i in 0..4 {
        pts.push((DVec3::new(0.05 + 0.1 * i as f64, 0.05, 0.05), [0, 0, 0], 3));
    }
    pts.push((DVec3::new(-0.35, 0.05, 0.05), [0, 0, 0], 4));
    insert_point_cloud(
        &mut t,
        &cloud(&pts),
        DVec3::new(0.0, 0.0, 2.0),
        &InsertConfig::default(),
    );
    assert_eq!(t.leaves_with_label(3).count(), 4);
    let b = t.label_bounds(3).unwrap();
    // Tolerance 1e-12: cell faces are multiples of 0.1 computed in double.
    assert!(
        (b.min - DVec3::new(0.0, 0.0, 0.0)).abs().max_element() < 1e-12,
        "{b:?}"
    );
    assert!(
        (b.max - DVec3::new(0.4, 0.1, 0.1)).abs().max_element() < 1e-12,
        "{b:?}"
    );
    let c = t.label_centroid(3).unwrap();
    assert!((c - DVec3::new(0.2, 0.05, 0.05)).length() < 1e-12, "{c}");
    assert_eq!(t.label_leaf_counts(), vec![(3, 4), (4, 1)]);
    assert!(t.label_bounds(9).is_none() && t.label_centroid(9).is_none());
    let in_box: Vec<_> = t
        .leaves_in_box(&Aabb::new(
            DVec3::new(0.15, 0.0, 0.0),
            DVec3::new(0.25, 0.09, 0.09),
        ))
        .filter(|l| l.payload.label() == Some(3))
        .collect();
    assert_eq!(
        in_box.len(),
        2,
        "cells x in [0.1, 0.2) and [0.2, 0.3) overlap the box"
    );
}

/// The 8 cells of one depth-15 node.
fn siblings() -> Vec<OcTreeKey> {
    (0..8u16)
        .map(|i| {
            OcTreeKey::new(
                40000 + (i & 1),
                40000 + ((i >> 1) & 1),
                40000 + ((i >> 2) & 1),
            )
        })
        .collect()
}

#[test]
fn occupied_leaves_prune_only_with_equal_label_histograms() {
    let mut t = SemanticOctree::new(0.1).unwrap();
    let coder = *t.coder();
    let scan = |label_of: &dyn Fn(usize) -> u16| {
        let pts: Vec<_> = siblings()
            .iter()
            .enumerate()
            .map(|(i, k)| {
                (
                    DVec3::from_array(coder.center(*k)),
                    [100, 100, 100],
                    label_of(i),
                )
            })
            .collect();
        cloud(&pts)
    };
    // Equal log-odds, different labels: not identical, so no pruning.
    insert_hits(&mut t, &scan(&|i| 1 + (i % 2) as u16), DVec3::ZERO, None);
    assert_eq!(t.search_key(siblings()[0]).unwrap().1, 16);
    let mut t2 = SemanticOctree::new(0.1).unwrap();
    insert_hits(&mut t2, &scan(&|_| 7), DVec3::ZERO, None);
    let (p, depth) = t2.search_key(siblings()[3]).unwrap();
    assert_eq!(depth, 15, "equal log-odds and labels prune");
    assert_eq!(p.labels, LabelHistogram::from_counts([(7, 1)]));
    assert_eq!(p.color(), Some([100, 100, 100]));
    assert_eq!(t2.size(), 16);
}

#[test]
fn free_leaves_prune_on_log_odds_and_drop_labels() {
    let mut t = SemanticOctree::new(0.1).unwrap();
    let k = siblings();
    let coder = *t.coder();
    let hit = cloud(&[(DVec3::from_array(coder.center(k[0])), [9, 9, 9], 4)]);
    insert_hits(&mut t, &hit, DVec3::ZERO, None);
    // Eight misses on every sibling: all reach the lower clamping bound (the hit
    // cell too: 0.847 - 8 x 0.405 < -2).
    for _ in 0..8 {
        t.apply_scan(&k, &[]);
    }
    let (p, depth) = t.search_key(k[0]).unwrap();
    assert_eq!(depth, 15);
    assert_eq!(p.log_odds, t.params().clamp_min);
    assert!(p.labels.is_empty());
    assert_eq!(t.size(), 16);
}

#[test]
fn boxes_outside_the_tree_or_empty_select_nothing() {
    let mut t = SemanticOctree::new(0.1).unwrap();
    let c = cloud(&[(DVec3::new(0.05, 0.05, 0.05), [1, 2, 3], 1)]);
    insert_hits(&mut t, &c, DVec3::ZERO, None);
    let far = Aabb::new(DVec3::splat(5000.0), DVec3::splat(6000.0));
    assert_eq!(t.leaves_in_box(&far).count(), 0);
    assert_eq!(t.leaves_in_box(&Aabb::EMPTY).count(), 0);
    // A box reaching past the tree's range still finds the leaf inside it.
    let huge = Aabb::new(DVec3::splat(-1e9), DVec3::splat(1e9));
    assert_eq!(t.leaves_in_box(&huge).count(), 1);
    // Face-exact: the cell [0, 0.1) is selected by a box ending at 0.0 and not by one
    // starting at 0.1 (keys computed as OctoMap's, times 1 / resolution).
    let touching = Aabb::new(DVec3::splat(-0.5), DVec3::splat(0.0));
    assert_eq!(t.leaves_in_box(&touching).count(), 1);
    let after = Aabb::new(DVec3::splat(0.1), DVec3::splat(0.5));
    assert_eq!(t.leaves_in_box(&after).count(), 0);
}
