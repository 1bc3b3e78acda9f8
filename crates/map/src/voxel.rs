//! Voxel-grid downsampling, voxel for voxel as Open3D's `PointCloud.voxel_down_sample`.
//!
//! Open3D 0.20 (`PointCloud::VoxelDownSample`), and so [`VoxelGrid::from_cloud`]:
//!
//! 1. the grid origin is the cloud's minimum corner minus half a voxel,
//!    `origin = min_bound - voxel_size * 0.5`, so the grid depends on the data;
//! 2. a point's voxel index is `floor((p - origin) / voxel_size)` per axis;
//! 3. a voxel's position is the centroid of its points, summed in point order and
//!    divided by the count, so it is bit-identical to Open3D's;
//! 4. its colour is the mean of its points' colours (rounded half up to an 8-bit
//!    value, where Open3D keeps the double mean).
//!
//! Additions: a voxel's label is the majority label of its points (ties go to the
//! smallest id; [`semcell_core::LABEL_NONE`] counts like any other label), and the
//! output is sorted by voxel index (lexicographic in `(ix, iy, iz)`) rather than in
//! hash order, so it is deterministic.
//!
//! ```
//! use semcell_core::{PointCloud, glam::DVec3};
//! use semcell_map::voxel::VoxelGrid;
//! let cloud = PointCloud {
//!     positions: vec![DVec3::ZERO, DVec3::new(0.2, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0)],
//!     colors: vec![[10, 0, 0], [20, 0, 0], [0, 0, 0]],
//!     labels: vec![3, 3, 1],
//! };
//! let grid = VoxelGrid::from_cloud(&cloud, 1.0).unwrap();
//! assert_eq!(grid.len(), 2);
//! assert_eq!(grid.cloud.positions[0], DVec3::new(0.1, 0.0, 0.0));
//! assert_eq!(grid.cloud.colors[0], [15, 0, 0]);
//! assert_eq!((grid.cloud.labels[0], grid.counts[0]), (3, 2));
//! assert_eq!(grid.indices, vec![[0, 0, 0], [2, 0, 0]]);
//! ```
//!
//! # Coordinate system
//! The input cloud's frame; voxel `[i, j, k]` spans `origin + [i, j, k] * voxel_size`
//! to `origin + [i + 1, j + 1, k + 1] * voxel_size`.
//!
//! # Units
//! Metres.

use semcell_core::{glam::DVec3, PointCloud};

use crate::cloud::CloudError;

mod key_table;

use key_table::KeyTable;

/// A downsampled cloud with the voxel bookkeeping behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct VoxelGrid {
    /// Edge length of a voxel, metres.
    pub voxel_size_m: f64,
    /// Corner of voxel `[0, 0, 0]`: the input's minimum corner minus half a voxel.
    pub origin: DVec3,
    /// Index of each occupied voxel, sorted lexicographically.
    pub indices: Vec<[i32; 3]>,
    /// Number of input points in each voxel.
    pub counts: Vec<u32>,
    /// One point per voxel: centroid, mean colour, majority label (where the input has
    /// colours and labels), in the order of `indices`.
    pub cloud: PointCloud,
}

/// Downsamples `cloud` to one point per occupied voxel of `voxel_size_m`; see
/// [`VoxelGrid::from_cloud`].
pub fn voxel_down_sample(cloud: &PointCloud, voxel_size_m: f64) -> Result<PointCloud, CloudError> {
    Ok(VoxelGrid::from_cloud(cloud, voxel_size_m)?.cloud)
}

/// Accumulated sums of one voxel.
#[derive(Clone, Copy)]
struct Acc {
    key: u64,
    sum: DVec3,
    color: [u32; 3],
    count: u32,
    /// The first point's label.
    label: u16,
    /// True once a point with another label arrived.
    mixed: bool,
}

impl VoxelGrid {
    /// Bins `cloud` into voxels of `voxel_size_m` as Open3D does (see the module docs).
    /// An empty cloud gives an empty grid.
    pub fn from_cloud(cloud: &PointCloud, voxel_size_m: f64) -> Result<Self, CloudError> {
        if !(voxel_size_m.is_finite() && voxel_size_m > 0.0) {
            return Err(CloudError::InvalidConfig {
                what: "voxel size (m)",
                value: voxel_size_m.to_string(),
            });
        }
        cloud.check().map_err(|e| CloudError::InvalidConfig {
            what: "point cloud",
            value: e,
        })?;
        let mut grid = VoxelGrid {
            voxel_size_m,
            origin: DVec3::ZERO,
            indices: Vec::new(),
            counts: Vec::new(),
            cloud: PointCloud::default(),
        };
        if cloud.is_empty() {
            return Ok(grid);
        }
        let bounds = cloud.bounds();
        let half = DVec3::splat(voxel_size_m) * 0.5;
        grid.origin = bounds.min - half;
        let extent = (bounds.max + half) - grid.origin;
        // Open3D's own limit, then ours: the linear key must fit in 64 bits.
        let dims = (extent / voxel_size_m).floor() + 1.0;
        let cells = dims.x as u128 * dims.y as u128 * dims.z as u128;
        let max_index = i32::MAX as f64;
        if voxel_size_m * max_index < extent.max_element() || cells > u64::MAX as u128 {
            return Err(CloudError::TooManyVoxels {
                voxel_size_m,
                extent_m: (bounds.max - bounds.min).to_array(),
            });
        }
        let (ny, nz) = (dims.y as u64, dims.z as u64);
        let origin = grid.origin;
        let key_of = |p: DVec3| {
            // The voxel index. The quotient is non-negative (p >= min > origin), so
            // truncation by `as` equals Open3D's floor, and is much cheaper.
            let i = (p - origin) / voxel_size_m;
            (i.x as u64 * ny + i.y as u64) * nz + i.z as u64
        };
        let (slots, accs) = accumulate(cloud, key_of, cloud.has_labels());
        let mut order: Vec<(u64, u32)> = accs
            .iter()
            .enumerate()
            .map(|(s, a)| (a.key, s as u32))
            .collect();
        order.sort_unstable();
        let labels = cloud
            .has_labels()
            .then(|| majority_labels(&cloud.labels, &slots, &accs));
        let n = accs.len();
        grid.indices.reserve(n);
        grid.counts.reserve(n);
        grid.cloud = PointCloud::with_capacity(n, cloud.has_colors(), labels.is_some());
        for &(_, s) in &order {
            let a = &accs[s as usize];
            let iz = a.key % nz;
            let iy = (a.key / nz) % ny;
            let ix = a.key / nz / ny;
            grid.indices.push([ix as i32, iy as i32, iz as i32]);
            grid.counts.push(a.count);
            let n = a.count as f64;
            grid.cloud.positions.push(a.sum / n);
            if cloud.has_colors() {
                // The mean rounded half up, in integers: floor((2 sum + n) / 2n).
                let n2 = 2 * a.count as u64;
                let mean = |c: u32| ((2 * c as u64 + a.count as u64) / n2) as u8;
                grid.cloud.colors.push(a.color.map(mean));
            }
            if let Some(l) = &labels {
                grid.cloud.labels.push(l[s as usize]);
            }
        }
        tracing::trace!(
            points = cloud.len(),
            voxels = n,
            voxel_size_m,
            "voxel downsampling"
        );
        Ok(grid)
    }

    /// Number of occupied voxels.
    pub fn len(&self) -> usize {
        self.indices.len()
    }

    /// True when no voxel is occupied.
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    /// The voxel index of `p` in this grid: `floor((p - origin) / voxel_size)`.
    pub fn index_of(&self, p: DVec3) -> [i32; 3] {
        let i = ((p - self.origin) / self.voxel_size_m).floor();
        [i.x as i32, i.y as i32, i.z as i32]
    }
}

/// Entries of the direct-mapped cache in front of the key table (a power of two).
const RECENT: usize = 1024;

/// Sums per voxel in point order; returns the accumulators and, when `want_slots`,
/// each point's slot.
fn accumulate(
    cloud: &PointCloud,
    key_of: impl Fn(DVec3) -> u64,
    want_slots: bool,
) -> (Vec<u32>, Vec<Acc>) {
    // Depth-image clouds at centimetre voxels have about one voxel per 10 points.
    let mut table = KeyTable::with_capacity(cloud.len() / 8);
    let mut accs: Vec<Acc> = Vec::with_capacity(cloud.len() / 8);
    let mut slots = Vec::with_capacity(if want_slots { cloud.len() } else { 0 });
    let colors = cloud.has_colors();
    // Points of a depth image come row by row: the previous point usually shares the
    // voxel, and the voxels of the previous row come back. A small direct-mapped cache
    // (16 KiB, L1-resident) catches those before the big table.
    let mut last = (u64::MAX, 0u32);
    let mut recent = vec![(u64::MAX, 0u32); RECENT];
    for (i, &p) in cloud.positions.iter().enumerate() {
        let key = key_of(p);
        let slot = if key == last.0 {
            last.1
        } else {
            let r = (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - RECENT.trailing_zeros()))
                as usize;
            let s = if recent[r].0 == key {
                recent[r].1
            } else {
                let s = table.get_or_insert(key, accs.len() as u32, |s| accs[s as usize].key);
                if s as usize == accs.len() {
                    accs.push(Acc {
                        key,
                        sum: DVec3::ZERO,
                        color: [0; 3],
                        count: 0,
                        label: if want_slots { cloud.labels[i] } else { 0 },
                        mixed: false,
                    });
                }
                recent[r] = (key, s);
                s
            };
            last = (key, s);
            s
        };
        let a = &mut accs[slot as usize];
        a.sum += p;
        a.count += 1;
        if colors {
            let c = cloud.colors[i];
            a.color[0] += c[0] as u32;
            a.color[1] += c[1] as u32;
            a.color[2] += c[2] as u32;
        }
        if want_slots {
            a.mixed |= cloud.labels[i] != a.label;
            slots.push(slot);
        }
    }
    (slots, accs)
}

/// The most frequent label per slot, ties to the smallest id. Most voxels hold one
/// label only; the others are counted by sorting their `(slot, label)` pairs.
fn majority_labels(labels: &[u16], slots: &[u32], accs: &[Acc]) -> Vec<u16> {
    let mut out: Vec<u16> = accs.iter().map(|a| a.label).collect();
    let mut pairs: Vec<u64> = slots
        .iter()
        .zip(labels)
        .filter(|(&s, _)| accs[s as usize].mixed)
        .map(|(&s, &l)| (s as u64) << 16 | l as u64)
        .collect();
    pairs.sort_unstable();
    let mut best_run = 0u32;
    let mut i = 0;
    while i < pairs.len() {
        let mut j = i;
        while j < pairs.len() && pairs[j] == pairs[i] {
            j += 1;
        }
        let (slot, label) = ((pairs[i] >> 16) as usize, pairs[i] as u16);
        if i == 0 || pairs[i] >> 16 != pairs[i - 1] >> 16 {
            best_run = 0; // first run of a new slot
        }
        let run = (j - i) as u32;
        // Labels of a slot arrive in increasing order, so `>` keeps the smallest on ties.
        if run > best_run {
            best_run = run;
            out[slot] = label;
        }
        i = j;
    }
    out
}
