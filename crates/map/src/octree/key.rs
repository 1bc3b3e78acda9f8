//! Octree keys: the discrete address of a leaf cell, computed exactly as OctoMap's
//! `OcTreeBaseImpl::coordToKey` / `keyToCoord` with tree depth 16.
//!
//! # Coordinate system
//!
//! The tree is centred on the world origin: key `32768` (`TREE_MAX_VAL`) is the cell
//! whose minimum corner is at coordinate 0, so a coordinate `c` maps to
//! `floor(c / resolution) + 32768` and the tree spans `[-32768, 32768) * resolution` on
//! each axis (about +/- 327 m at 1 cm).
//!
//! # Units
//!
//! Coordinates in metres, keys in cells.
//!
//! # Precision
//!
//! Query coordinates are `f64` and use OctoMap's double formula
//! (`floor(resolution_factor * c)` with `resolution_factor = 1 / resolution`), so
//! [`KeyCoder::key_checked`] agrees with OctoMap's `search(x, y, z)` bit for bit.
//! Inserted points are first rounded to `f32`, because OctoMap stores scans as float
//! `point3d`; see [`crate::integrate`].

use std::fmt;

/// Depth of the tree: 16 levels below the root, as in OctoMap.
pub const TREE_DEPTH: u8 = 16;
/// Key of the cell whose minimum corner is at coordinate 0 (OctoMap `tree_max_val`).
pub const TREE_MAX_VAL: u32 = 32768;

/// The address of a cell at the finest level: one 16-bit index per axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct OcTreeKey(pub [u16; 3]);

impl OcTreeKey {
    /// A key from its three indices.
    #[inline]
    pub const fn new(x: u16, y: u16, z: u16) -> Self {
        Self([x, y, z])
    }

    /// Index of the child containing this key below a node at `depth` (0 = root),
    /// OctoMap's `computeChildIdx(key, TREE_DEPTH - 1 - depth)`: bit 0 from x, bit 1
    /// from y, bit 2 from z.
    #[inline]
    pub fn child_index(self, depth: u8) -> usize {
        let shift = TREE_DEPTH - 1 - depth;
        let [x, y, z] = self.0;
        (((x >> shift) & 1) | (((y >> shift) & 1) << 1) | (((z >> shift) & 1) << 2)) as usize
    }

    /// The Morton (Z-order) code: bits interleaved x, y, z from the least significant
    /// end, so sorting by it visits cells in the tree's depth-first child order.
    #[inline]
    pub fn morton(self) -> u64 {
        spread(self.0[0]) | (spread(self.0[1]) << 1) | (spread(self.0[2]) << 2)
    }

    /// Inverse of [`OcTreeKey::morton`].
    #[inline]
    pub fn from_morton(m: u64) -> Self {
        Self([compact(m), compact(m >> 1), compact(m >> 2)])
    }

    /// The three indices packed into one integer (x in the low bits), for hashing.
    #[inline]
    pub fn packed(self) -> u64 {
        self.0[0] as u64 | (self.0[1] as u64) << 16 | (self.0[2] as u64) << 32
    }

    /// Inverse of [`OcTreeKey::packed`].
    #[inline]
    pub fn from_packed(p: u64) -> Self {
        Self([p as u16, (p >> 16) as u16, (p >> 32) as u16])
    }

    /// The key with the low `TREE_DEPTH - depth` bits cleared: the minimum corner of
    /// the node at `depth` containing this cell.
    #[inline]
    pub fn floor_at_depth(self, depth: u8) -> Self {
        let shift = TREE_DEPTH - depth;
        if shift >= 16 {
            return Self([0; 3]);
        }
        let mask = !((1u16 << shift) - 1);
        Self([self.0[0] & mask, self.0[1] & mask, self.0[2] & mask])
    }
}

impl fmt::Display for OcTreeKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {}, {})", self.0[0], self.0[1], self.0[2])
    }
}

/// Spreads the 16 bits of `v` to every third bit of a u64.
#[inline]
fn spread(v: u16) -> u64 {
    let mut x = v as u64;
    x = (x | (x << 16)) & 0x0000_ff00_00ff;
    x = (x | (x << 8)) & 0x100f_00f0_0f00_f00f;
    x = (x | (x << 4)) & 0x10c3_0c30_c30c_30c3;
    x = (x | (x << 2)) & 0x1249_2492_4924_9249;
    x
}

/// Inverse of [`spread`].
#[inline]
fn compact(m: u64) -> u16 {
    let mut x = m & 0x1249_2492_4924_9249;
    x = (x | (x >> 2)) & 0x10c3_0c30_c30c_30c3;
    x = (x | (x >> 4)) & 0x100f_00f0_0f00_f00f;
    x = (x | (x >> 8)) & 0x001f_0000_ff00_00ff;
    x = (x | (x >> 16)) & 0xffff;
    x as u16
}

/// Converts between coordinates and keys for one resolution (OctoMap's
/// `coordToKey`, `coordToKeyChecked`, `keyToCoord`).
///
/// # Units
/// `resolution` is the edge length of a leaf cell in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyCoder {
    resolution: f64,
    resolution_factor: f64,
}

impl KeyCoder {
    /// A coder for leaf cells of `resolution` metres (must be finite and positive; the
    /// tree checks that).
    pub fn new(resolution: f64) -> Self {
        Self {
            resolution,
            resolution_factor: 1.0 / resolution,
        }
    }

    /// Leaf edge length, metres.
    #[inline]
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// One axis: `floor(resolution_factor * c) + 32768`, `None` outside the tree
    /// (OctoMap `coordToKeyChecked(double, key)`). NaN maps to `None`.
    #[inline]
    pub fn axis_key_checked(&self, c: f64) -> Option<u16> {
        let scaled = self.resolution_factor * c;
        // Range check on the float first (`floor(v) >= -m` iff `v >= -m`, `floor(v) < m`
        // iff `v < m` for the integer m; NaN fails both): `as i32` saturates, which
        // would wrap huge values into range.
        if !(scaled >= -(TREE_MAX_VAL as f64) && scaled < TREE_MAX_VAL as f64) {
            return None;
        }
        // floor without the libm call (x86-64's baseline has no rounding instruction):
        // truncation toward zero, one less for negative non-integers; exact here.
        let t = scaled as i32;
        let floor = t - i32::from((t as f64) > scaled);
        Some((floor + TREE_MAX_VAL as i32) as u16)
    }

    /// The key of the cell containing `p`, `None` outside the tree.
    #[inline]
    pub fn key_checked(&self, p: [f64; 3]) -> Option<OcTreeKey> {
        Some(OcTreeKey([
            self.axis_key_checked(p[0])?,
            self.axis_key_checked(p[1])?,
            self.axis_key_checked(p[2])?,
        ]))
    }

    /// The key of the cell containing the single-precision point `p` (how OctoMap
    /// keys its float `point3d` scan points: each coordinate widened to double).
    #[inline]
    pub fn key_checked_f32(&self, p: [f32; 3]) -> Option<OcTreeKey> {
        self.key_checked([p[0] as f64, p[1] as f64, p[2] as f64])
    }

    /// Centre of a leaf cell along one axis:
    /// `(key - 32768 + 0.5) * resolution` (OctoMap `keyToCoord(key)`).
    #[inline]
    pub fn axis_center(&self, key: u16) -> f64 {
        ((key as i32 - TREE_MAX_VAL as i32) as f64 + 0.5) * self.resolution
    }

    /// Centre of the leaf cell `key`, metres.
    #[inline]
    pub fn center(&self, key: OcTreeKey) -> [f64; 3] {
        [
            self.axis_center(key.0[0]),
            self.axis_center(key.0[1]),
            self.axis_center(key.0[2]),
        ]
    }

    /// Centre of the node at `depth` containing `key` (OctoMap
    /// `keyToCoord(key, depth)`; depth 0 is the root, centred on 0).
    pub fn center_at_depth(&self, key: OcTreeKey, depth: u8) -> [f64; 3] {
        if depth == 0 {
            return [0.0; 3];
        }
        if depth >= TREE_DEPTH {
            return self.center(key);
        }
        let cells = (1u32 << (TREE_DEPTH - depth)) as f64;
        let size = self.node_size(depth);
        key.0
            .map(|k| (((k as f64 - TREE_MAX_VAL as f64) / cells).floor() + 0.5) * size)
    }

    /// Edge length of a node at `depth`: `resolution * 2^(16 - depth)`, metres.
    #[inline]
    pub fn node_size(&self, depth: u8) -> f64 {
        self.resolution * (1u32 << (TREE_DEPTH - depth.min(TREE_DEPTH))) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn morton_roundtrip_and_order_follow_child_index() {
        let k = OcTreeKey::new(0xa5c3, 0x0f0f, 0xfff0);
        assert_eq!(OcTreeKey::from_morton(k.morton()), k);
        assert_eq!(OcTreeKey::from_packed(k.packed()), k);
        // The top 3 bits of the 48-bit Morton code are the root's child index.
        assert_eq!((k.morton() >> 45) as usize, k.child_index(0));
        assert_eq!((k.morton() & 7) as usize, k.child_index(15));
    }

    #[test]
    fn floor_at_depth_clears_low_bits() {
        let k = OcTreeKey::new(32771, 32768, 1);
        assert_eq!(k.floor_at_depth(16), k);
        assert_eq!(k.floor_at_depth(15), OcTreeKey::new(32770, 32768, 0));
        assert_eq!(k.floor_at_depth(0), OcTreeKey::new(0, 0, 0));
    }
}
