//! The ray casting of one scan, per worker: each end point keyed once, the rays traced
//! from the sensor origin's key ([`crate::octree::ray`]), repeated free cells filtered
//! through a small cache.

use crate::octree::ray::{lane_keys_between, RayOrigin};
use crate::octree::{KeyCoder, OcTreeKey};

/// Flag of a point's cell code when the point lies beyond the maximum range (its cell
/// is not made occupied by it, but takes its attributes when another point makes it).
pub(super) const OUTSIDE: u64 = 1 << 63;
/// "No cell": the point is outside the tree. Has [`OUTSIDE`] set.
pub(super) const NO_CELL: u64 = u64::MAX;

/// What every worker of a scan shares.
pub(super) struct ScanSettings<'a> {
    pub(super) coder: &'a KeyCoder,
    pub(super) origin: [f32; 3],
    /// The origin and its key, `None` outside the tree (then no ray is cast).
    pub(super) from: Option<RayOrigin>,
    pub(super) max_range: Option<f64>,
    pub(super) ray_casting: bool,
    /// Record one code per point (beyond the range flagged, none = [`NO_CELL`]) for
    /// the attribute pass; else only the codes of the points within range.
    pub(super) keep_outside: bool,
}

/// One worker's share of a scan.
pub(super) struct ScanPart {
    /// Free cells, hashed lane keys ([`unhash_lane`]).
    pub(super) free: Vec<u64>,
    /// End cells, packed keys ([`crate::octree::OcTreeKey::packed`]; Morton codes are
    /// computed for the distinct ones).
    pub(super) hits: Vec<u64>,
    pub(super) rejected: usize,
}

/// Entries of the per-worker cache of recently collected free cells.
pub(super) const RECENT: usize = 1 << 14;

/// Traces the rays to `ends`, filtering repeated free cells through `recent` (a
/// direct-mapped cache of [`RECENT`] lane keys).
pub(super) fn scan_part(
    scan: &ScanSettings<'_>,
    ends: &[[f32; 3]],
    recent: &mut [u64],
) -> ScanPart {
    let (coder, origin) = (scan.coder, scan.origin);
    // A fixed-size view, so that the slot index needs no bounds check.
    let mut recent: Option<&mut [u64; RECENT]> = recent.try_into().ok();
    let mut part = ScanPart {
        free: Vec::new(),
        hits: Vec::with_capacity(ends.len()),
        rejected: 0,
    };
    let mut traced = false;
    for &p in ends {
        let d = [p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]];
        // OctoMap: (p - origin).norm(), a float sum of float squares, in double.
        let norm = ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) as f64).sqrt();
        let within = scan.max_range.is_none_or(|r| norm <= r);
        let (end, key_end) = if within {
            match coder.key_checked_f32(p) {
                Some(k) => {
                    part.hits.push(k.packed());
                    (p, Some(k))
                }
                None => {
                    if scan.keep_outside {
                        part.hits.push(NO_CELL);
                    }
                    part.rejected += 1;
                    continue;
                }
            }
        } else {
            if scan.keep_outside {
                part.hits.push(
                    coder
                        .key_checked_f32(p)
                        .map_or(NO_CELL, |k| k.packed() | OUTSIDE),
                );
            }
            // OctoMap: origin + (p - origin).normalized() * (float) maxrange.
            let r = scan.max_range.unwrap_or(f64::INFINITY) as f32;
            let len = norm as f32;
            let end = [0, 1, 2].map(|a| origin[a] + (d[a] / len) * r);
            (end, coder.key_checked_f32(end))
        };
        let Some(recent) = recent.as_deref_mut().filter(|_| scan.ray_casting) else {
            continue;
        };
        let (Some(from), Some(key_end)) = (scan.from.as_ref(), key_end) else {
            part.rejected += usize::from(!within);
            continue;
        };
        if from.key != key_end {
            traced = true;
            trace_free(from, end, key_end, recent, &mut part.free);
        }
    }
    // OctoMap's rays each start with the origin's cell: it is free when any ray left
    // it.
    if let Some(from) = scan.from.as_ref().filter(|_| traced) {
        part.free.push(from.lane.wrapping_mul(LANE_HASH));
    }
    part
}

/// One ray's free cells into `free` (lane keys times [`LANE_HASH`]), repeats filtered
/// through `recent`. Not inlined:
/// on its own, the traversal keeps its whole state in registers (inlined into
/// [`scan_part`], it was spilled to the stack at every step).
#[inline(never)]
fn trace_free(
    from: &RayOrigin,
    end: [f32; 3],
    key_end: OcTreeKey,
    recent: &mut [u64; RECENT],
    free: &mut Vec<u64>,
) {
    // The lane keys times an odd constant (Fibonacci hashing): the top 16 bits are
    // the cache slot, and stepping stays one addition. Morton codes are computed for
    // the survivors ([`unhash_lane`]).
    lane_keys_between(from, end, key_end, LANE_HASH, |hashed| {
        let slot = &mut recent[(hashed >> 50) as usize];
        if *slot != hashed {
            *slot = hashed;
            free.push(hashed);
        }
    });
}

/// The multiplier of the free cells' lane keys (2^64 / golden ratio, odd).
const LANE_HASH: u64 = 0x9E37_79B9_7F4A_7C15;

/// Its inverse modulo 2^64 (Newton's iteration `x <- x (2 - a x)` doubles the correct
/// low bits; `a` itself is correct to 3 bits for odd `a`).
const LANE_UNHASH: u64 = {
    let mut x = LANE_HASH;
    let mut i = 0;
    while i < 5 {
        x = x.wrapping_mul(2u64.wrapping_sub(LANE_HASH.wrapping_mul(x)));
        i += 1;
    }
    x
};

/// A collected free value back to its lane key.
#[inline]
pub(super) fn unhash_lane(hashed: u64) -> u64 {
    hashed.wrapping_mul(LANE_UNHASH)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::octree::ray::LaneKey;

    #[test]
    fn lane_hash_is_inverted() {
        assert_eq!(LANE_HASH.wrapping_mul(LANE_UNHASH), 1);
        for lane in [0u64, 1, 0x0002_0000_2000_0200, u64::MAX >> 4] {
            assert_eq!(unhash_lane(lane.wrapping_mul(LANE_HASH)), lane);
        }
        // The cache's empty mark is no cell's hashed lane key.
        let empty = LaneKey(unhash_lane(u64::MAX));
        assert_ne!(LaneKey::new(empty.key()), empty);
    }
}
