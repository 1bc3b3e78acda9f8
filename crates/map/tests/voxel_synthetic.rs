//! `VoxelGrid` on synthetic clouds with exact answers.

use semcell_core::{glam::DVec3, PointCloud};
use semcell_map::cloud::CloudError;
use semcell_map::voxel::{voxel_down_sample, VoxelGrid};

/// Points every half voxel along x from 0: with the origin at -v/2, voxel 0 holds the
/// point at 0 and voxel k >= 1 the points (2k - 1) v/2 and 2k v/2.
#[test]
fn lattice_centroids_and_counts() {
    let v = 0.25;
    let n = 9;
    let cloud = PointCloud {
        positions: (0..n)
            .map(|i| DVec3::new(i as f64 * v / 2.0, 1.0, -1.0))
            .collect(),
        colors: (0..n).map(|i| [i as u8 * 10, 0, 255]).collect(),
        labels: vec![],
    };
    let g = VoxelGrid::from_cloud(&cloud, v).unwrap();
    assert_eq!(
        g.origin,
        DVec3::new(-v / 2.0, 1.0 - v / 2.0, -1.0 - v / 2.0)
    );
    assert_eq!(g.len(), 5);
    assert_eq!(g.counts, vec![1, 2, 2, 2, 2]);
    assert_eq!(g.indices, (0..5).map(|k| [k, 0, 0]).collect::<Vec<_>>());
    for k in 1..5 {
        // Exact: multiples of v/8 = 1/32 are exact binary fractions.
        assert_eq!(g.cloud.positions[k].x, (2.0 * k as f64 - 0.5) * v / 2.0);
        // Mean of colours (2k - 1) * 10 and 2k * 10, i.e. 20k - 5.
        assert_eq!(g.cloud.colors[k], [(20 * k - 5) as u8, 0, 255]);
    }
    assert!(g.cloud.labels.is_empty());
    assert_eq!(g.index_of(DVec3::new(0.3, 1.0, -1.0)), [1, 0, 0]);
}

#[test]
fn majority_label_with_ties_to_the_smallest_id() {
    let p = |x: f64| DVec3::new(x, 0.0, 0.0);
    // Voxel size 1, origin -0.5: voxels around x = 0, 2, 4, 6.
    let positions = vec![
        p(0.0),
        p(0.1),
        p(0.2),
        p(2.0),
        p(2.1),
        p(4.0),
        p(4.1),
        p(4.2),
        p(6.0),
    ];
    let labels = vec![5, 2, 5, 7, 3, 0, 0, 9, 4];
    let cloud = PointCloud {
        positions,
        colors: vec![],
        labels,
    };
    let g = VoxelGrid::from_cloud(&cloud, 1.0).unwrap();
    assert_eq!(
        g.cloud.labels,
        vec![5, 3, 0, 4],
        "majority 5; tie 7/3 -> 3; majority 0; single 4"
    );
    assert!(g.cloud.colors.is_empty());
}

#[test]
fn output_does_not_depend_on_input_order() {
    // A seeded cloud, then the same points reversed and interleaved.
    let mut s = 12345u64;
    let mut r = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let n = 5000;
    let mut a = PointCloud::default();
    for _ in 0..n {
        a.positions.push(DVec3::new(r(), r() * 0.5, r() * 2.0));
        a.colors.push([(r() * 255.0) as u8, 3, 4]);
        a.labels.push((r() * 4.0) as u16);
    }
    let order: Vec<usize> = (0..n)
        .rev()
        .step_by(2)
        .chain((0..n).step_by(2).filter(|i| (n - 1 - i) % 2 != 0))
        .collect();
    assert_eq!(order.len(), n);
    let b = PointCloud {
        positions: order.iter().map(|&i| a.positions[i]).collect(),
        colors: order.iter().map(|&i| a.colors[i]).collect(),
        labels: order.iter().map(|&i| a.labels[i]).collect(),
    };
    let (ga, gb) = (
        VoxelGrid::from_cloud(&a, 0.1).unwrap(),
        VoxelGrid::from_cloud(&b, 0.1).unwrap(),
    );
    assert_eq!(ga.indices, gb.indices);
    assert!(
        ga.indices.windows(2).all(|w| w[0] < w[1]),
        "sorted by voxel index"
    );
    assert_eq!((ga.counts.iter().sum::<u32>()) as usize, n);
    assert_eq!(
        (&ga.counts, &ga.cloud.colors, &ga.cloud.labels),
        (&gb.counts, &gb.cloud.colors, &gb.cloud.labels)
    );
    for (p, q) in ga.cloud.positions.iter().zip(&gb.cloud.positions) {
        // Tolerance 1e-15 m: only the summation order differs (a few ulps of values < 2).
        assert!((*p - *q).abs().max_element() < 1e-15);
    }
    for (k, p) in ga.cloud.positions.iter().enumerate() {
        assert_eq!(
            ga.index_of(*p),
            ga.indices[k],
            "a centroid lies in its voxel"
        );
    }
}

#[test]
fn bad_sizes_and_empty_clouds() {
    let cloud = PointCloud {
        positions: vec![DVec3::ZERO, DVec3::splat(100.0)],
        ..Default::default()
    };
    for v in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = voxel_down_sample(&cloud, v).unwrap_err();
        assert!(
            matches!(err, CloudError::InvalidConfig { .. }),
            "{v}: {err}"
        );
    }
    let err = voxel_down_sample(&cloud, 1e-9).unwrap_err();
    assert!(matches!(err, CloudError::TooManyVoxels { .. }), "{err}");
    assert!(voxel_down_sample(&PointCloud::default(), 0.01)
        .unwrap()
        .is_empty());
}
