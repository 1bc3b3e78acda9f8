//! Run-length encoded binary masks, bit for bit as pycocotools' `maskApi.c`.
//!
//! # Coordinate system
//! Runs are **column-major** (down the first column, then the next), alternating
//! background and foreground and starting with background (the first run may be 0).
//! A [`Mask`] is row-major, so [`Rle::from_mask`] and [`Rle::to_mask`] transpose.
//!
//! # Units
//! Pixels; `height` and `width` are the mask size, boxes are COCO `[x, y, w, h]`.

use semcell_core::Mask;

use super::CocoError;

/// A binary mask as COCO run lengths (pycocotools' `RLE` struct).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Rle {
    /// Mask height in pixels (COCO `size[0]`).
    pub height: u32,
    /// Mask width in pixels (COCO `size[1]`).
    pub width: u32,
    /// Alternating background/foreground run lengths, column-major, background first.
    pub counts: Vec<u32>,
}

impl Rle {
    /// Largest mask [`Rle::to_mask`] decodes: 2^28 pixels (16384 x 16384, 256 MB of
    /// flags), far above any camera image.
    pub const MAX_MASK_PIXELS: u64 = 1 << 28;

    /// Encodes a row-major mask (pycocotools `encode`, `rleEncode`).
    pub fn from_mask(mask: &Mask) -> Rle {
        let (w, h) = mask.size();
        let pixels = mask.pixels();
        Self::encode_with(h, w, |x, y| pixels[y as usize * w as usize + x as usize])
    }

    /// Encodes a column-major buffer of `height * width` values (non-zero = foreground),
    /// as pycocotools does with a Fortran-ordered numpy array.
    pub fn from_column_major(height: u32, width: u32, data: &[u8]) -> Result<Rle, CocoError> {
        let expected = height as usize * width as usize;
        if data.len() != expected {
            return Err(CocoError::InvalidRle {
                reason: format!(
                    "{height}x{width} mask needs {expected} values, got {}",
                    data.len()
                ),
            });
        }
        Ok(Self::encode_with(height, width, |x, y| {
            data[x as usize * height as usize + y as usize] != 0
        }))
    }

    fn encode_with(height: u32, width: u32, at: impl Fn(u32, u32) -> bool) -> Rle {
        let mut counts = Vec::new();
        let (mut current, mut run) = (false, 0u32);
        for x in 0..width {
            for y in 0..height {
                let v = at(x, y);
                if v != current {
                    counts.push(run);
                    run = 0;
                    current = v;
                }
                run += 1;
            }
        }
        counts.push(run);
        Rle {
            height,
            width,
            counts,
        }
    }

    /// Decodes to a row-major mask (pycocotools `decode`). Fails when the runs do not
    /// add up to `height * width` (pycocotools raises when they overflow and reads
    /// uninitialised memory when they fall short), or when the mask would have more
    /// than [`Rle::MAX_MASK_PIXELS`] pixels (a few bytes of runs can claim gigapixels).
    pub fn to_mask(&self) -> Result<Mask, CocoError> {
        let total: u64 = self.counts.iter().map(|&c| c as u64).sum();
        let expected = self.height as u64 * self.width as u64;
        if expected > Self::MAX_MASK_PIXELS {
            return Err(CocoError::InvalidRle {
                reason: format!(
                    "a {}x{} mask is over the {} pixels semcell decodes",
                    self.height,
                    self.width,
                    Self::MAX_MASK_PIXELS
                ),
            });
        }
        if total != expected {
            return Err(CocoError::InvalidRle {
                reason: format!(
                    "runs add up to {total} pixels, the {}x{} mask has {expected}",
                    self.height, self.width
                ),
            });
        }
        let (w, h) = (self.width as usize, self.height as usize);
        let mut data = vec![false; w * h];
        let (mut i, mut value) = (0usize, false);
        for &c in &self.counts {
            if value {
                for k in i..i + c as usize {
                    // Column-major index k = x * h + y.
                    data[(k % h) * w + k / h] = true;
                }
            }
            i += c as usize;
            value = !value;
        }
        Ok(Mask::from_vec(self.width, self.height, data).expect("size checked above"))
    }

    /// Number of foreground pixels (pycocotools `area`).
    pub fn area(&self) -> u64 {
        self.counts
            .iter()
            .skip(1)
            .step_by(2)
            .map(|&c| c as u64)
            .sum()
    }

    /// Tight bounding box `[x, y, w, h]` of the foreground (pycocotools `toBbox`, the
    /// version in pycocotools 2.0.7 and later); all zeros for an empty mask.
    pub fn to_bbox(&self) -> [f64; 4] {
        let (h, w) = (self.height as u64, self.width as u64);
        let m = self.counts.len() / 2 * 2;
        if m == 0 || h == 0 {
            return [0.0; 4];
        }
        let (mut xs, mut ys, mut xe, mut ye) = (w, h, 0u64, 0u64);
        let mut cc = 0u64;
        for (j, &run) in self.counts[..m].iter().enumerate() {
            let start = cc;
            cc += run as u64;
            if j % 2 == 0 || run == 0 {
                continue;
            }
            let (x_start, y_start) = (start / h, start % h);
            let (x_end, y_end) = ((cc - 1) / h, (cc - 1) % h);
            xs = xs.min(x_start);
            xe = xe.max(x_end);
            if x_start < x_end {
                // The run wraps to another column: the box spans the full height.
                ys = 0;
                ye = h - 1;
            } else {
                ys = ys.min(y_start);
                ye = ye.max(y_end);
            }
        }
        // With only zero-length foreground runs pycocotools computes these wrapped
        // unsigned differences; keep its answer.
        let bw = (xe as u32).wrapping_sub(xs as u32).wrapping_add(1);
        let bh = (ye as u32).wrapping_sub(ys as u32).wrapping_add(1);
        [xs as f64, ys as f64, bw as f64, bh as f64]
    }

    /// Union (or intersection) of masks of one size (pycocotools `merge`, `rleMerge`).
    /// Masks of different sizes give an empty 0x0 RLE, as in pycocotools.
    pub fn merge(rles: &[Rle], intersect: bool) -> Rle {
        let Some(first) = rles.first() else {
            return Rle::default();
        };
        let (h, w) = (first.height, first.width);
        let mut counts = first.counts.clone();
        for b in &rles[1..] {
            if b.height != h || b.width != w {
                return Rle::default();
            }
            let a = std::mem::take(&mut counts);
            let (mut ca, mut cb) = (run(&a, 0), run(&b.counts, 0));
            let (mut v, mut va, mut vb) = (false, false, false);
            let (mut ia, mut ib, mut cc, mut ct) = (1usize, 1usize, 0u32, 1u64);
            while ct > 0 {
                let c = ca.min(cb);
                cc += c;
                ca -= c;
                if ca == 0 && ia < a.len() {
                    ca = a[ia];
                    ia += 1;
                    va = !va;
                }
                cb -= c;
                if cb == 0 && ib < b.counts.len() {
                    cb = b.counts[ib];
                    ib += 1;
                    vb = !vb;
                }
                ct = ca as u64 + cb as u64;
                // Runs of different totals: stop when either is used up (as in
                // `iou::rle_iou_one`); equal totals give `ct == 0` here anyway.
                if (ca == 0 && ia == a.len()) || (cb == 0 && ib == b.counts.len()) {
                    ct = 0;
                }
                let vp = v;
                v = if intersect { va && vb } else { va || vb };
                if v != vp || ct == 0 {
                    counts.push(cc);
                    cc = 0;
                }
            }
        }
        Rle {
            height: h,
            width: w,
            counts,
        }
    }

    /// The mask of a box `[x, y, w, h]`, rasterised as a polygon (pycocotools `frBbox`).
    pub fn from_bbox(bbox: [f64; 4], height: u32, width: u32) -> Result<Rle, CocoError> {
        let [xs, ys, bw, bh] = bbox;
        let (xe, ye) = (xs + bw, ys + bh);
        super::polygon::rasterize(&[xs, ys, xs, ye, xe, ye, xe, ys], height, width)
    }

    /// The mask of one polygon `[x0, y0, x1, y1, ...]` (pycocotools `frPoly`).
    pub fn from_polygon(xy: &[f64], height: u32, width: u32) -> Result<Rle, CocoError> {
        super::polygon::rasterize(xy, height, width)
    }
}

/// Run `i` of `counts`, 0 past the end (pycocotools reads `cnts[0]` unguarded).
fn run(counts: &[u32], i: usize) -> u32 {
    counts.get(i).copied().unwrap_or(0)
}
