//! The fast ray casting against a literal port of OctoMap's `computeRayKeys` and
//! `computeUpdate` (`OcTreeBaseImpl.hxx`, `OccupancyOcTreeBase.hxx`: the
//! same float/double mix, array-indexed axes, the explicit `min(min(tMax))` length
//! check; the algorithm before the traversal was specialised), on seeded random rays
//! and scans, exact: the same keys in the same order, and the same trees leaf for
//! leaf, log-odds bit for bit.

use semcell_core::glam::DVec3;
use semcell_core::rng::SplitMix64;
use semcell_core::PointCloud;
use semcell_map::integrate::{insert_point_cloud, InsertConfig};
use semcell_map::octree::{compute_ray_keys, KeyCoder, OcTreeKey, Occupancy, Octree};
use std::collections::BTreeSet;

/// OctoMap `computeRayKeys(origin, end, ray)`; `None` when either point is outside.
fn octomap_ray_keys(coder: &KeyCoder, origin: [f32; 3], end: [f32; 3]) -> Option<Vec<OcTreeKey>> {
    let key_origin = coder.key_checked_f32(origin)?;
    let key_end = coder.key_checked_f32(end)?;
    let mut ray = Vec::new();
    if key_origin == key_end {
        return Some(ray);
    }
    ray.push(key_origin);
    let mut direction = [0, 1, 2].map(|i| end[i] - origin[i]);
    let norm_sq: f32 = direction.iter().map(|d| d * d).sum();
    let length = (norm_sq as f64).sqrt() as f32;
    direction = direction.map(|d| d / length);
    let res = coder.resolution();
    let (mut step, mut t_max, mut t_delta) = ([0i32; 3], [f64::MAX; 3], [f64::MAX; 3]);
    let mut current = key_origin;
    for i in 0..3 {
        step[i] = if direction[i] > 0.0 {
            1
        } else if direction[i] < 0.0 {
            -1
        } else {
            0
        };
        if step[i] != 0 {
            let mut border = coder.axis_center(current.0[i]);
            border += (step[i] as f64 * res * 0.5) as f32 as f64;
            t_max[i] = (border - origin[i] as f64) / direction[i] as f64;
            t_delta[i] = res / (direction[i] as f64).abs();
        }
    }
    loop {
        let dim = if t_max[0] < t_max[1] {
            if t_max[0] < t_max[2] {
                0
            } else {
                2
            }
        } else if t_max[1] < t_max[2] {
            1
        } else {
            2
        };
        current.0[dim] = (current.0[dim] as i32 + step[dim]) as u16;
        t_max[dim] += t_delta[dim];
        if current == key_end {
            return Some(ray);
        }
        let min = |a: f64, b: f64| if b < a { b } else { a };
        if min(min(t_max[0], t_max[1]), t_max[2]) > length as f64 {
            return Some(ray);
        }
        ray.push(current);
    }
}

/// OctoMap `computeUpdate(scan, origin, free, occupied, maxrange)` without
/// discretisation: the free cells (occupied ones removed) and the occupied cells.
fn octomap_update(
    coder: &KeyCoder,
    points: &[[f32; 3]],
    origin: [f32; 3],
    max_range: f64,
) -> (BTreeSet<OcTreeKey>, BTreeSet<OcTreeKey>) {
    let (mut free, mut occupied) = (BTreeSet::new(), BTreeSet::new());
    for &p in points {
        let d = [0, 1, 2].map(|i| p[i] - origin[i]);
        let norm = ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) as f64).sqrt();
        if norm <= max_range {
            free.extend(octomap_ray_keys(coder, origin, p).unwrap_or_default());
            occupied.extend(coder.key_checked_f32(p));
        } else {
            let len = norm as f32;
            let end = [0, 1, 2].map(|i| origin[i] + (d[i] / len) * max_range as f32);
            free.extend(octomap_ray_keys(coder, origin, end).unwrap_or_default());
        }
    }
    let free = free.difference(&occupied).copied().collect();
    (free, occupied)
}

/// A coordinate: uniform, or (one time in four) on a cell boundary of `res`, where
/// the DDA's ties and roundings are decided.
fn coordinate(rng: &mut SplitMix64, lo: f64, hi: f64, res: f64) -> f32 {
    let c = rng.uniform(lo, hi);
    if rng.chance(0.25) {
        ((c / res).round() * res) as f32
    } else {
        c as f32
    }
}

#[test]
fn ray_keys_equal_octomap_compute_ray_keys_on_random_rays() {
    let mut rng = SplitMix64::new(12);
    let mut keys = Vec::new();
    let (mut rays, mut cells) = (0usize, 0usize);
    for res in [0.01, 0.02, 0.05, 0.1, 0.3] {
        let coder = KeyCoder::new(res);
        for n in 0..4000 {
            let mut origin = [0; 3].map(|_| coordinate(&mut rng, -2.0, 2.0, res));
            let mut end = [0; 3].map(|_| coordinate(&mut rng, -6.0, 6.0, res));
            if n % 3 == 0 {
                // Diagonals from a cell centre: equal tMax on two or three axes, where
                // OctoMap's tie-breaks decide.
                origin = origin.map(|c| ((c as f64 / res).floor() + 0.5) as f32 * res as f32);
                let k = rng.range(1, 60) as f32 * res as f32;
                let sign = |r: &mut SplitMix64| if r.chance(0.5) { k } else { -k };
                let z = if n % 2 == 0 {
                    sign(&mut rng)
                } else {
                    rng.range(0, 60) as f32 * res as f32
                };
                end = [
                    origin[0] + sign(&mut rng),
                    origin[1] + sign(&mut rng),
                    origin[2] + z,
                ];
            }
            // Rays in a coordinate plane or along an axis: zero direction components.
            for a in 0..3 {
                if n % 5 == a + 1 || (n % 7 == 0 && a != 2) {
                    end[a] = origin[a];
                }
            }
            let expected = octomap_ray_keys(&coder, origin, end);
            let inside = compute_ray_keys(&coder, origin, end, &mut keys);
            assert_eq!(inside, expected.is_some(), "{origin:?} -> {end:?} at {res}");
            assert_eq!(
                keys,
                expected.unwrap_or_default(),
                "{origin:?} -> {end:?} at {res}"
            );
            rays += 1;
            cells += keys.len();
        }
    }
    // The rays are long enough to exercise the traversal (not only the first cells).
    assert!(cells > 40 * rays, "{cells} cells over {rays} rays");
}

#[test]
fn scans_equal_octomap_compute_update_leaf_for_leaf() {
    let mut rng = SplitMix64::new(7);
    for res in [0.02, 0.05] {
        let coder = KeyCoder::new(res);
        let mut ours = Octree::<Occupancy>::new(res).unwrap();
        let mut reference = Octree::<Occupancy>::new(res).unwrap();
        for scan in 0..3 {
            let origin = [0; 3].map(|_| coordinate(&mut rng, -0.5, 0.5, res));
            // A camera-like scan: a grid of directions, ranges from 0.3 to 6 m (some
            // beyond the 4 m range), neighbours often in the same end cell.
            let mut points = Vec::new();
            for i in 0..60 {
                for j in 0..50 {
                    let dir = DVec3::new(i as f64 / 60.0 - 0.5, j as f64 / 50.0 - 0.5, 1.0);
                    let range = if rng.chance(0.1) {
                        rng.uniform(4.0, 6.0)
                    } else {
                        rng.uniform(0.3, 2.5)
                    };
                    let p = DVec3::from(origin.map(|c| c as f64)) + dir.normalize() * range;
                    points.push(p.as_vec3().to_array());
                }
            }
            let cloud = PointCloud {
                positions: points
                    .iter()
                    .map(|p| DVec3::from(p.map(|c| c as f64)))
                    .collect(),
                ..PointCloud::default()
            };
            let config = InsertConfig {
                max_range_m: Some(4.0),
                ..InsertConfig::default()
            };
            let origin64 = DVec3::from(origin.map(|c| c as f64));
            let stats = insert_point_cloud(&mut ours, &cloud, origin64, &config);
            let (free, occupied) = octomap_update(&coder, &points, origin, 4.0);
            assert_eq!(
                (stats.free_cells, stats.occupied_cells),
                (free.len(), occupied.len()),
                "scan {scan} at {res}"
            );
            let free: Vec<OcTreeKey> = free.into_iter().collect();
            let occupied: Vec<(OcTreeKey, ())> = occupied.into_iter().map(|k| (k, ())).collect();
            reference.apply_scan(&free, &occupied);
            let leaves = |t: &Octree<Occupancy>| -> Vec<(OcTreeKey, u8, u32)> {
                t.leaves()
                    .map(|l| (l.key, l.depth, l.payload.log_odds.to_bits()))
                    .collect()
            };
            assert_eq!(leaves(&ours), leaves(&reference), "scan {scan} at {res}");
            assert!(ours.leaf_count() > 1000, "scan {scan} at {res}");
        }
    }
}
