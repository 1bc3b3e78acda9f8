//! A small seedable random number generator for RANSAC sampling.

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast, seedable; plenty for sampling.
pub(super) struct SplitMix64(u64);

impl SplitMix64 {
    pub(super) fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub(super) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (Lemire's multiply-shift; bias below 2^-32 for our sizes).
    pub(super) fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    /// Three distinct indices in `0..n`, `n >= 3`.
    pub(super) fn distinct_triple(&mut self, n: usize) -> (usize, usize, usize) {
        let i = self.below(n);
        let mut j = self.below(n - 1);
        if j >= i {
            j += 1;
        }
        let mut k = self.below(n - 2);
        for m in [i.min(j), i.max(j)] {
            if k >= m {
                k += 1;
            }
        }
        (i, j, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distinct_triples_are_distinct() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..10_000 {
            let (i, j, k) = rng.distinct_triple(4);
            assert!(i != j && j != k && i != k && i < 4 && j < 4 && k < 4);
        }
    }
}
