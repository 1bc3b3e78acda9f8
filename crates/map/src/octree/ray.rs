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
    for_each_ray_key(coder, origin, end, |k| out.push(k))
}

/// [`compute_ray_keys`] without the buffer: calls `visit` with each traversed key, in
/// order from the origin's cell. Returns `false` (visiting nothing) when either point
/// is outside the tree.
#[inline]
pub fn for_each_ray_key(
    coder: &KeyCoder,
    origin: [f32; 3],
    end: [f32; 3],
    mut visit: impl FnMut(OcTreeKey),
) -> bool {
    for_each_ray_lane_key(coder, origin, end, |p| visit(LaneKey(p).key()))
}

/// A key packed in three 20-bit lanes, each axis biased by 2^17, so that stepping one
/// cell is one integer addition and can never carry into the next axis (OctoMap's
/// 16-bit keys wrap on their own; [`LaneKey::key`] wraps the same way).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct LaneKey(pub(crate) u64);

const LANE_BITS: u32 = 20;
const LANE_MASK: u64 = (1 << LANE_BITS) - 1;
const LANE_BIAS: u64 = 1 << 17;

impl LaneKey {
    #[inline]
    pub(crate) fn new(k: OcTreeKey) -> Self {
        let [x, y, z] = k.0.map(|v| v as u64 + LANE_BIAS);
        Self(x | (y << LANE_BITS) | (z << (2 * LANE_BITS)))
    }

    #[inline]
    pub(crate) fn key(self) -> OcTreeKey {
        let lane =
            |a: u32| (((self.0 >> (a * LANE_BITS)) & LANE_MASK).wrapping_sub(LANE_BIAS)) as u16;
        OcTreeKey([lane(0), lane(1), lane(2)])
    }
}

/// The traversal on [`LaneKey`] values (the integrators' hot loop).
#[inline]
pub(crate) fn for_each_ray_lane_key(
    coder: &KeyCoder,
    origin: [f32; 3],
    end: [f32; 3],
    mut visit: impl FnMut(u64),
) -> bool {
    let (Some(key_origin), Some(key_end)) =
        (coder.key_checked_f32(origin), coder.key_checked_f32(end))
    else {
        return false;
    };
    let from = RayOrigin::new(coder, origin, key_origin);
    if key_origin != key_end {
        visit(from.lane);
        lane_keys_between(&from, end, key_end, 1, visit);
    }
    true
}

/// What every ray of a scan shares: the sensor origin, its key, and per axis the
/// numerator of OctoMap's first tMax for a positive and a negative step,
/// `voxelBorder - origin(i)` with `voxelBorder = keyToCoord(key_origin[i]) + (float)
/// (step * resolution * 0.5)` (computed once per scan instead of once per ray).
#[derive(Debug, Clone, Copy)]
pub(crate) struct RayOrigin {
    pub(crate) origin: [f32; 3],
    pub(crate) key: OcTreeKey,
    /// The origin's lane key.
    pub(crate) lane: u64,
    /// `[positive step, negative step]` per axis.
    border_offset: [[f64; 2]; 3],
    resolution: f64,
}

impl RayOrigin {
    pub(crate) fn new(coder: &KeyCoder, origin: [f32; 3], key: OcTreeKey) -> Self {
        let res = coder.resolution();
        let border_offset = [0, 1, 2].map(|i| {
            [1.0f64, -1.0].map(|s| {
                let border = coder.axis_center(key.0[i]) + (s * res * 0.5) as f32 as f64;
                border - origin[i] as f64
            })
        });
        Self {
            origin,
            key,
            lane: LaneKey::new(key).0,
            border_offset,
            resolution: res,
        }
    }
}

/// The cells after the origin's on the ray from `from` to `end` (key `key_end`, not
/// the origin's key), as [`LaneKey`] values times `scale` (wrapping; an odd `scale`
/// is invertible, and makes the value its own hash) in order: OctoMap's
/// `computeRayKeys` less its first key (an integrator visits the origin's cell once
/// per scan, and keys each end point once).
#[inline]
pub(crate) fn lane_keys_between(
    from: &RayOrigin,
    end: [f32; 3],
    key_end: OcTreeKey,
    scale: u64,
    mut visit: impl FnMut(u64),
) {
    let origin = from.origin;
    // Initialisation: direction and length in f32, tMax/tDelta in f64 (as OctoMap).
    let mut dir = [end[0] - origin[0], end[1] - origin[1], end[2] - origin[2]];
    let norm_sq: f32 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    let length = (norm_sq as f64).sqrt() as f32;
    for d in &mut dir {
        *d /= length;
    }
    // Per axis: the lane increment of one step (two's complement for -1).
    let mut step = [0u64; 3];
    let mut t_max = [f64::MAX; 3];
    let mut t_delta = [f64::MAX; 3];
    for i in 0..3 {
        let (sign, offset) = if dir[i] > 0.0 {
            (1i64, from.border_offset[i][0])
        } else if dir[i] < 0.0 {
            (-1, from.border_offset[i][1])
        } else {
            continue;
        };
        t_max[i] = offset / dir[i] as f64;
        t_delta[i] = from.resolution / (dir[i] as f64).abs();
        step[i] = (sign << (i as u32 * LANE_BITS)) as u64;
    }

    // Incremental phase. OctoMap, per step: choose the axis of the smallest tMax (x
    // if tMax x < y and x < z, else y if y < z, else z, ties as written), step it;
    // stop at the end cell; stop when min(tMax) > length (the ray left its length
    // without meeting the end cell, accumulated rounding); else the cell is free.
    // The min after a step is the tMax the next step chooses, so the check of a cell
    // is made by the next step's choice, in its branch: one comparison tree per step.
    // tMax, tDelta and the lane steps stay in registers.
    let length = length as f64;
    let end_lane = LaneKey::new(key_end).0.wrapping_mul(scale);
    let mut current = from.lane.wrapping_mul(scale);
    let [mut tx, mut ty, mut tz] = t_max;
    let [dx, dy, dz] = t_delta;
    let [sx, sy, sz] = step.map(|s| s.wrapping_mul(scale));
    // `$check`: whether the cell entered by the previous step is checked and visited
    // (not the origin's cell: the caller visits it).
    macro_rules! step {
        ($check:expr) => {
            if tx < ty {
                if tx < tz {
                    step!(@axis $check, tx, dx, sx);
                } else {
                    step!(@axis $check, tz, dz, sz);
                }
            } else if ty < tz {
                step!(@axis $check, ty, dy, sy);
            } else {
                step!(@axis $check, tz, dz, sz);
            }
            if current == end_lane {
                return;
            }
        };
        (@axis $check:expr, $t:ident, $d:ident, $s:ident) => {
            if $check {
                if $t > length {
                    return;
                }
                visit(current);
            }
            current = current.wrapping_add($s);
            $t += $d;
        };
    }
    step!(false);
    loop {
        step!(true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_keys_wrap_like_sixteen_bit_keys() {
        let k = OcTreeKey::new(0, 65535, 32768);
        assert_eq!(LaneKey::new(k).key(), k);
        // One step down from 0 and one up from 65535 wrap per axis, without touching
        // the other axes.
        let down = LaneKey(LaneKey::new(k).0.wrapping_add(u64::MAX)).key();
        assert_eq!(down, OcTreeKey::new(65535, 65535, 32768));
        let up = LaneKey(LaneKey::new(k).0 + (1 << 20)).key();
        assert_eq!(up, OcTreeKey::new(0, 0, 32768));
    }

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
