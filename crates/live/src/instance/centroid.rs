//! What an instance keeps of the object points in each of its cells ([`LeafPoints`]),
//! and the centroid of the solid its core cells imply ([`column_centroid`], Eq. L.4).
//!
//! # Coordinate system
//! World frame, z up: objects rest on horizontal supports.
//!
//! # Units
//! Metres.

use std::collections::{BTreeMap, BTreeSet};

use semcell_core::glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// The object points that fell into one map cell, over one observation or all of
/// them: how many, and their axis-aligned extent. A thin part (a screwdriver's 7 mm
/// blade) fills a small part of its cells, and the extent says how small.
///
/// # Coordinate system
/// World frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LeafPoints {
    /// Morton code of the cell.
    pub code: u64,
    /// Points that fell into it.
    pub points: u32,
    /// The points' smallest x, y and z, world frame, metres.
    pub min_world: DVec3,
    /// Their largest x, y and z, world frame, metres.
    pub max_world: DVec3,
}

impl LeafPoints {
    /// One point `p_world` in the cell `code`.
    pub fn from_point(code: u64, p_world: DVec3) -> Self {
        Self {
            code,
            points: 1,
            min_world: p_world,
            max_world: p_world,
        }
    }

    /// Adds the points of `other` (the same cell): counts summed, extents joined.
    pub fn merge(&mut self, other: &LeafPoints) {
        self.points = self.points.saturating_add(other.points);
        self.min_world = self.min_world.min(other.min_world);
        self.max_world = self.max_world.max(other.max_world);
    }
}

/// `cells` sorted by code, the entries of one cell merged into one
/// ([`LeafPoints::merge`]; counts, minima and maxima do not depend on the order).
pub fn merge_cells(mut cells: Vec<LeafPoints>) -> Vec<LeafPoints> {
    cells.sort_unstable_by_key(|c| c.code);
    let mut out: Vec<LeafPoints> = Vec::with_capacity(cells.len());
    for c in cells {
        match out.last_mut() {
            Some(last) if last.code == c.code => last.merge(&c),
            _ => out.push(c),
        }
    }
    out
}

/// The xy column (leaf edge `res`) that holds the point `p`.
fn column(p: DVec3, res: f64) -> (i64, i64) {
    ((p.x / res).floor() as i64, (p.y / res).floor() as i64)
}

/// The support's height under the core cells `core` (`(leaf centre, its points)`,
/// leaf edge `res`), Eq. L.4's `b`: the lowest object point among `leaves` (all the
/// instance's cells, same pairs) in the core cells' columns, from the leaf below the
/// lowest core cell up. The map sees an object's sides down to its support, and the
/// leaf that straddles the support holds those lowest points even when it carries the
/// support's class (more of the support's points fall in it) and is not core.
pub fn support_z(core: &[(DVec3, LeafPoints)], leaves: &[(DVec3, LeafPoints)], res: f64) -> f64 {
    let columns: BTreeSet<(i64, i64)> = core.iter().map(|c| column(c.0, res)).collect();
    let lowest = core.iter().map(|c| c.0.z).fold(f64::MAX, f64::min);
    leaves
        .iter()
        .chain(core)
        .filter(|(c, _)| c.z > lowest - 1.5 * res && columns.contains(&column(*c, res)))
        .map(|(_, pts)| pts.min_world.z)
        .fold(f64::MAX, f64::min)
}

/// The centroid of the solid under the core cells (`(leaf centre, its points)`, leaf
/// edge `res`) standing on a support at height `bottom` ([`support_z`]). The map sees
/// an object's top and sides, not its bottom, so the solid is what the observed points
/// shadow downwards: in each xy column, each cell's points cover at least their xy
/// extent from there down to the support (a 7 mm blade covers a third of a 2 cm
/// column's width; counted as a full column, as before this rule, it pulled seed 1's
/// screwdriver centroid 1.2 leaves along the tool), and a bottle's neck covers less of
/// its columns than the shoulder below it. In column `j`, with its cells `k = 0, 1, ..`
/// from the top, `F_k` the xy box of the points in cells `0..=k` (`[x0, x1] x [y0,
/// y1]`), slab `k` from `u_k` (the highest point for `k = 0`, else cell `k`'s top
/// face) down to `l_k = u_{k+1}` (`b` for the lowest):
///
/// Eq. L.4: `w_jk = (x1 - x0) (y1 - y0) (u_k - l_k)`, centroid `sum w_jk m_jk / sum
/// w_jk` with `m_jk = ((x0 + x1) / 2, (y0 + y1) / 2, (u_k + l_k) / 2)`.
///
/// When every footprint is degenerate (one point per column, a first glimpse) the
/// slabs count as full (`(x1 - x0) (y1 - y0) = res^2`), and when every height is
/// too, as equal. Weighing the columns by the points observed in them was tried:
/// points come mostly from the sides the cameras face, which pulled centroids towards
/// the cameras by up to 2 cm.
pub fn column_centroid(cells: &[(DVec3, LeafPoints)], bottom: f64, res: f64) -> DVec3 {
    let mut columns: BTreeMap<(i64, i64), Vec<(DVec3, LeafPoints)>> = BTreeMap::new();
    for c in cells {
        columns.entry(column(c.0, res)).or_default().push(*c);
    }
    let (mut sum, mut weight) = (DVec3::ZERO, 0.0);
    let (mut full_sum, mut full_weight) = (DVec3::ZERO, 0.0);
    let (mut mid_sum, mut slabs) = (DVec3::ZERO, 0usize);
    for stack in columns.values_mut() {
        stack.sort_by(|a, b| b.0.z.total_cmp(&a.0.z));
        let (mut lo, mut hi) = (DVec2::splat(f64::MAX), DVec2::splat(f64::MIN));
        let mut upper = stack[0].1.max_world.z;
        for (k, (_, pts)) in stack.iter().enumerate() {
            lo = lo.min(pts.min_world.truncate());
            hi = hi.max(pts.max_world.truncate());
            let lower = stack
                .get(k + 1)
                .map_or(bottom, |next| next.0.z + 0.5 * res)
                .min(upper);
            // Eq. L.4: slab k of the column, its footprint F_k times its height.
            let (size, height) = (hi - lo, upper - lower);
            let mid = ((lo + hi) * 0.5).extend((upper + lower) * 0.5);
            let w = size.x * size.y * height;
            sum += mid * w;
            weight += w;
            full_sum += mid * height;
            full_weight += height;
            mid_sum += mid;
            slabs += 1;
            upper = lower;
        }
    }
    if weight > 0.0 {
        sum / weight
    } else if full_weight > 0.0 {
        full_sum / full_weight
    } else {
        mid_sum / slabs.max(1) as f64
    }
}
