//! The hash table behind voxel downsampling.

/// An open-addressing hash table from voxel key to slot (linear probing, Fibonacci
/// hashing, at most half full), with keys and slots side by side.
pub(super) struct KeyTable {
    /// `(key, slot)`, side by side so that a probe touches one cache line.
    entries: Vec<(u64, u32)>,
    shift: u32,
    len: usize,
}

impl KeyTable {
    /// Marks an empty entry; never a key, as keys are below the cell count.
    const EMPTY: u64 = u64::MAX;

    pub(super) fn with_capacity(n: usize) -> Self {
        let cap = (2 * n).next_power_of_two().max(1024);
        Self {
            entries: vec![(Self::EMPTY, 0); cap],
            shift: 64 - cap.trailing_zeros(),
            len: 0,
        }
    }

    /// The slot of `key`, inserting `new_slot` for it when absent.
    #[inline]
    pub(super) fn get_or_insert(&mut self, key: u64, new_slot: u32) -> u32 {
        let mask = self.entries.len() - 1;
        let mut i = (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> self.shift) as usize;
        loop {
            let (k, s) = self.entries[i];
            if k == key {
                return s;
            }
            if k == Self::EMPTY {
                self.entries[i] = (key, new_slot);
                self.len += 1;
                if 2 * self.len > self.entries.len() {
                    self.grow();
                }
                return new_slot;
            }
            i = (i + 1) & mask;
        }
    }

    fn grow(&mut self) {
        let mut bigger = Self::with_capacity(self.entries.len());
        for &(k, s) in &self.entries {
            if k != Self::EMPTY {
                bigger.get_or_insert(k, s);
            }
        }
        *self = bigger;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_table_grows_and_keeps_every_key() {
        let mut t = KeyTable::with_capacity(1);
        let keys: Vec<u64> = (0..5000u64).map(|i| i * 7919 % 100_003).collect();
        for (s, &k) in keys.iter().enumerate() {
            assert_eq!(t.get_or_insert(k, s as u32), s as u32);
        }
        assert!(t.entries.len() >= 2 * keys.len());
        for (s, &k) in keys.iter().enumerate() {
            assert_eq!(t.get_or_insert(k, u32::MAX), s as u32, "key {k}");
        }
        assert_eq!(t.len, keys.len());
    }
}
