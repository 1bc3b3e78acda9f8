//! Ray traversal: the cells a sensor ray passes through, exactly as OctoMap's
//! `OcTreeBaseImpl::computeRayKeys` (the 3D DDA of Amanatides & Woo, "A Fast Voxel
//! Traversal Algorithm for Ray Tracing", 1987), including its mix of single and double
//! precision, so the free cells of a scan are the cells OctoMap clears.
//!
//! # Units
//! Origin and end point in metres, single precision (OctoMap's `point3d`).

use super::key::{KeyCoder, OcTreeKey};

/// Fills `out` with the keys of the cells traversed from `origin` to `end`, excluding
/// the cell of `end` (OctoMap `computeRayKeys`). Returns `false` (and leaves `out`
/// empty) when either point is outside the tree.
pub fn compute_ray_keys(
    coder: &KeyCoder,
    origin: [f32; 3],
    end: [f32; 3],
    out: &mut Vec<OcTreeKey>,
) -> bool {
    out.clear();
    let (Some(key_origin), Some(key_end)) =
        (coder.key_checked_f32(origin), coder.key_checked_f32(end))
    else {
        return false;
    };
    if key_origin == key_end {
        return true;
    }
    out.push(key_origin);

    // Initialisation: direction and length in f32, tMax/tDelta in f64 (as OctoMap).
    let mut dir = [end[0] - origin[0], end[1] - origin[1], end[2] - origin[2]];
    let norm_sq: f32 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    let length = (norm_sq as f64).sqrt() as f32;
    for d in &mut dir {
        *d /= length;
    }
    let res = coder.resolution();
    let mut step = [0i32; 3];
    let mut t_max = [f64::MAX; 3];
    let mut t_delta = [f64::MAX; 3];
    let mut current = key_origin;
    for i in 0..3 {
        step[i] = if dir[i] > 0.0 {
            1
        } else if dir[i] < 0.0 {
            -1
        } else {
            0
        };
        if step[i] != 0 {
            // Corner of the voxel in the direction of the ray.
            let border =
                coder.axis_center(current.0[i]) + (step[i] as f64 * res * 0.5) as f32 as f64;
            t_max[i] = (border - origin[i] as f64) / dir[i] as f64;
            t_delta[i] = res / (dir[i] as f64).abs();
        }
    }

    // Incremental phase.
    let length = length as f64;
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
            break;
        }
        // Past the end point without meeting its cell (accumulated rounding): stop.
        let travelled = t_max[0].min(t_max[1]).min(t_max[2]);
        if travelled > length {
            break;
        }
        out.push(current);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_ray_visits_every_cell_but_the_last() {
        let coder = KeyCoder::new(0.1);
        let mut keys = Vec::new();
        assert!(compute_ray_keys(
            &coder,
            [0.05, 0.05, 0.05],
            [0.95, 0.05, 0.05],
            &mut keys
        ));
        let xs: Vec<u16> = keys.iter().map(|k| k.0[0] - 32768).collect();
        assert_eq!(xs, (0..9).collect::<Vec<_>>());
        assert!(keys.iter().all(|k| k.0[1] == 32768 && k.0[2] == 32768));
    }

    #[test]
    fn diagonal_ray_is_face_connected_and_negative_coordinates_work() {
        let coder = KeyCoder::new(0.05);
        let mut keys = Vec::new();
        let (o, e) = ([0.01f32, -0.02, 0.3], [-0.73f32, 0.41, -0.52]);
        assert!(compute_ray_keys(&coder, o, e, &mut keys));
        assert_eq!(keys[0], coder.key_checked_f32(o).unwrap());
        for w in keys.windows(2) {
            let d: i32 = (0..3)
                .map(|a| (w[0].0[a] as i32 - w[1].0[a] as i32).abs())
                .sum();
            assert_eq!(d, 1, "consecutive cells share a face");
        }
        let last = *keys.last().unwrap();
        let end = coder.key_checked_f32(e).unwrap();
        let d: i32 = (0..3)
            .map(|a| (last.0[a] as i32 - end.0[a] as i32).abs())
            .sum();
        assert_eq!(d, 1, "the ray stops next to the end cell");
        assert!(!compute_ray_keys(&coder, o, [1e6, 0.0, 0.0], &mut keys));
        assert!(keys.is_empty());
    }
}
