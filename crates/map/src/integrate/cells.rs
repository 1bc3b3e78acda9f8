//! The occupied cells of one scan: the end cells' codes sorted in Morton order and
//! deduplicated, each with the attributes of every point in it, and the count of free
//! cells that are not also occupied (OctoMap removes those from its free `KeySet`).

use rayon::prelude::*;

use super::scan::{NO_CELL, OUTSIDE};
use crate::octree::{Hit, KeyCoder, OcTreeKey};

/// Per-point attributes handed to the hit cells.
#[derive(Clone, Copy)]
pub(super) struct Attributes<'a> {
    pub(super) colors: Option<&'a [[u8; 3]]>,
    pub(super) labels: Option<&'a [u16]>,
    pub(super) weights: Option<&'a [f32]>,
}

/// The distinct occupied cells of `codes` (one packed key per end point, flagged
/// [`OUTSIDE`] beyond the range, or [`NO_CELL`]), as sorted Morton codes, and their
/// hits: with `attributes`, those of every point in the cell (through `codes` when
/// `point_ends`, i.e. one code per point of `points`; else by keying `points`).
pub(super) fn occupied_cells<H: Hit>(
    codes: &[u64],
    points: &[[f32; 3]],
    coder: &KeyCoder,
    attributes: Option<Attributes<'_>>,
    point_ends: bool,
) -> (Vec<u64>, Vec<H>) {
    // Neighbouring pixels mostly share a cell: dropping repeats in a row first
    // shortens the sort (and the Morton coding, done on the packed keys that remain).
    let mut cells: Vec<u64> = Vec::new();
    let mut last = NO_CELL;
    for &c in codes {
        if c & OUTSIDE == 0 && c != last {
            cells.push(OcTreeKey::from_packed(c).morton());
            last = c;
        }
    }
    cells.par_sort_unstable();
    cells.dedup();
    let mut hits: Vec<H> = vec![H::default(); cells.len()];
    // Occupancy-only payloads keep no attributes: no pass.
    let Some(attributes) = attributes else {
        return (cells, hits);
    };
    if point_ends {
        let packed: Vec<u64> = cells
            .iter()
            .map(|&m| OcTreeKey::from_morton(m).packed())
            .collect();
        let index = CellIndex::new(&packed);
        for (i, &c) in codes.iter().enumerate() {
            if c == NO_CELL {
                continue;
            }
            if let Some(k) = index.get(c & !OUTSIDE) {
                add_attributes(&mut hits[k], i, &attributes);
            }
        }
    } else {
        for (i, p) in points.iter().enumerate() {
            let Some(k) = coder.key_checked_f32(*p) else {
                continue;
            };
            if let Ok(c) = cells.binary_search(&k.morton()) {
                add_attributes(&mut hits[c], i, &attributes);
            }
        }
    }
    (cells, hits)
}

/// Distinct cell codes to their positions: open addressing, linear probing, at
/// most half full (a lookup per point instead of a binary search).
struct CellIndex {
    slots: Vec<(u64, u32)>,
    mask: usize,
}

impl CellIndex {
    fn new(cells: &[u64]) -> Self {
        let size = (2 * cells.len()).next_power_of_two().max(16);
        let mut slots = vec![(NO_CELL, 0u32); size];
        let mask = size - 1;
        for (i, &c) in cells.iter().enumerate() {
            let mut s = Self::slot(c, mask);
            while slots[s].0 != NO_CELL {
                s = (s + 1) & mask;
            }
            slots[s] = (c, i as u32);
        }
        Self { slots, mask }
    }

    #[inline]
    fn slot(code: u64, mask: usize) -> usize {
        (code.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) as usize & mask
    }

    #[inline]
    fn get(&self, code: u64) -> Option<usize> {
        let mut s = Self::slot(code, self.mask);
        loop {
            let (c, i) = self.slots[s];
            if c == code {
                return Some(i as usize);
            }
            if c == NO_CELL {
                return None;
            }
            s = (s + 1) & self.mask;
        }
    }
}

/// Free codes that are not also occupied.
pub(super) fn count_free_only(free: &[u64], occ: &[(u64, u32)]) -> usize {
    let mut j = 0;
    let mut both = 0;
    for &f in free {
        while j < occ.len() && occ[j].0 < f {
            j += 1;
        }
        if j < occ.len() && occ[j].0 == f {
            both += 1;
        }
    }
    free.len() - both
}

/// Adds point `i`'s colour, label and weight to `hit`.
#[inline]
fn add_attributes<H: Hit>(hit: &mut H, i: usize, attributes: &Attributes<'_>) {
    let color = attributes.colors.map(|c| c[i]);
    let label = attributes.labels.map(|l| l[i]);
    match attributes.weights {
        Some(w) => hit.add_weighted_point(color, label, w[i]),
        None => hit.add_point(color, label),
    }
}
