//! The hash table behind voxel downsampling.

/// An open-addressing hash table from voxel key to slot (linear probing, Fibonacci
/// hashing, at most half full). It stores only the slots, 4 bytes each, so that it
/// stays in the L2 cache; a slot's key is read from the caller's accumulators, which
/// the caller touches next anyway.
pub(super) struct KeyTable {
    slots: Vec<u32>,
    shift: u32,
    len: usize,
}

impl KeyTable {
    /// Marks an empty entry.
    const EMPTY: u32 = u32::MAX;

    pub(super) fn with_capacity(n: usize) -> Self {
        let cap = (2 * n).next_power_of_two().max(1024);
        Self {
            slots: vec![Self::EMPTY; cap],
            shift: 64 - cap.trailing_zeros(),
            len: 0,
        }
    }

    #[inline]
    fn home(&self, key: u64) -> usize {
        (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> self.shift) as usize
    }

    /// The slot of `key`, inserting `new_slot` for it when absent. `key_of(s)` is the
    /// key of a slot already in the table.
    #[inline]
    pub(super) fn get_or_insert(
        &mut self,
        key: u64,
        new_slot: u32,
        key_of: impl Fn(u32) -> u64,
    ) -> u32 {
        let mask = self.slots.len() - 1;
        let mut i = self.home(key);
        loop {
            let s = self.slots[i];
            if s == Self::EMPTY {
                break;
            }
            if key_of(s) == key {
                return s;
            }
            i = (i + 1) & mask;
        }
        if 2 * (self.len + 1) > self.slots.len() {
            // Grow before inserting, so that rehashing only sees slots the caller knows.
            self.grow(&key_of);
            return self.get_or_insert(key, new_slot, key_of);
        }
        self.slots[i] = new_slot;
        self.len += 1;
        new_slot
    }

    fn grow(&mut self, key_of: &impl Fn(u32) -> u64) {
        let mut bigger = Self::with_capacity(self.slots.len());
        let mask = bigger.slots.len() - 1;
        for &s in &self.slots {
            if s != Self::EMPTY {
                let mut i = bigger.home(key_of(s));
                while bigger.slots[i] != Self::EMPTY {
                    i = (i + 1) & mask;
                }
                bigger.slots[i] = s;
                bigger.len += 1;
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
        let key_of = |s: u32| keys[s as usize];
        for (s, &k) in keys.iter().enumerate() {
            assert_eq!(t.get_or_insert(k, s as u32, key_of), s as u32);
        }
        assert!(t.slots.len() >= 2 * keys.len());
        for (s, &k) in keys.iter().enumerate() {
            assert_eq!(
                t.get_or_insert(k, u32::MAX - 1, key_of),
                s as u32,
                "key {k}"
            );
        }
        assert_eq!(t.len, keys.len());
    }
}
