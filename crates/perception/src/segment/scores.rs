//! A segmenter's raw output viewed as a `H_r x W_r x C` grid of class scores.

/// A segmenter's per-cell class scores for one image, `H_r x W_r x C`.
///
/// Indexing is through strides, so channel-last (NHWC) and channel-first (NCHW) outputs
/// are both read in place.
#[derive(Debug, Clone, Copy)]
pub struct ScoreMap<'a> {
    data: &'a [f32],
    width: usize,
    height: usize,
    channels: usize,
    stride_x: usize,
    stride_y: usize,
    stride_c: usize,
}

impl<'a> ScoreMap<'a> {
    /// Scores laid out `[height][width][channels]` (NHWC without the batch axis).
    /// `None` when `data` has the wrong length.
    pub fn nhwc(data: &'a [f32], width: usize, height: usize, channels: usize) -> Option<Self> {
        (data.len() == width * height * channels && width > 0 && height > 0).then_some(Self {
            data,
            width,
            height,
            channels,
            stride_x: channels,
            stride_y: width * channels,
            stride_c: 1,
        })
    }

    /// Scores laid out `[channels][height][width]` (NCHW without the batch axis).
    pub fn nchw(data: &'a [f32], width: usize, height: usize, channels: usize) -> Option<Self> {
        (data.len() == width * height * channels && width > 0 && height > 0).then_some(Self {
            data,
            width,
            height,
            channels,
            stride_x: 1,
            stride_y: width,
            stride_c: width * height,
        })
    }

    /// Grid width (`W_r`).
    pub fn width(&self) -> usize {
        self.width
    }

    /// Grid height (`H_r`).
    pub fn height(&self) -> usize {
        self.height
    }

    /// Number of classes.
    pub fn channels(&self) -> usize {
        self.channels
    }

    /// Score of class `c` at cell `(x, y)`.
    #[inline]
    pub fn get(&self, x: usize, y: usize, c: usize) -> f32 {
        self.data[y * self.stride_y + x * self.stride_x + c * self.stride_c]
    }

    /// The arg-max class of every cell (first maximum on ties, as numpy's `argmax`).
    pub fn argmax_grid(&self) -> Vec<u16> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for y in 0..self.height {
            for x in 0..self.width {
                out.push(self.argmax_at(|c| self.get(x, y, c)) as u16);
            }
        }
        out
    }

    /// Softmax probability of class `class` at every cell, row-major.
    pub fn probability_grid(&self, class: usize) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for y in 0..self.height {
            for x in 0..self.width {
                let max = (0..self.channels)
                    .map(|c| self.get(x, y, c))
                    .fold(f32::NEG_INFINITY, f32::max);
                let sum: f32 = (0..self.channels)
                    .map(|c| (self.get(x, y, c) - max).exp())
                    .sum();
                out.push((self.get(x, y, class) - max).exp() / sum);
            }
        }
        out
    }

    /// The values of channel `class` at every cell, row-major.
    pub fn channel_grid(&self, class: usize) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for y in 0..self.height {
            for x in 0..self.width {
                out.push(self.get(x, y, class));
            }
        }
        out
    }

    /// Index of the largest `score(c)` over the channels (the first on ties).
    pub(crate) fn argmax_at(&self, score: impl Fn(usize) -> f32) -> usize {
        let mut best = 0;
        let mut best_v = score(0);
        for c in 1..self.channels {
            let v = score(c);
            if v > best_v {
                best = c;
                best_v = v;
            }
        }
        best
    }
}
