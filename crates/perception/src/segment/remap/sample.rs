//! Reading the segmenter's grid at every full-image pixel of a crop: the taps of each
//! pixel centre (see the parent module's "Sampling back"), bilinear interpolation, and
//! the arg-max of interpolated scores.

use semcell_core::Image;

use super::{ResizeMap, Sampling, ScoreMap};

/// The arg-max class of the grid cells that sampling `map.crop` reads (a small crop reads
/// few of them); other cells are left 0 and never read.
pub(super) fn argmax_of_sampled_cells(
    scores: &ScoreMap,
    map: &ResizeMap,
    sampling: Sampling,
) -> Vec<u16> {
    let (w, h) = (scores.width(), scores.height());
    let mark = |len: usize, taps: Vec<(usize, usize, f32)>| {
        let mut used = vec![false; len];
        for (a0, a1, _) in taps {
            used[a0] = true;
            used[a1] = true;
        }
        used
    };
    let cols = mark(w, ResizeMap::taps(map.crop.width, w as u32, sampling));
    let rows = mark(h, ResizeMap::taps(map.crop.height, h as u32, sampling));
    let mut grid = vec![0u16; w * h];
    for (y, _) in rows.iter().enumerate().filter(|(_, &u)| u) {
        for (x, _) in cols.iter().enumerate().filter(|(_, &u)| u) {
            grid[y * w + x] = scores.argmax_at(|c| scores.get(x, y, c)) as u16;
        }
    }
    grid
}

/// The cells and weights one full-image pixel reads: columns `a0, a1` with weight `fx`
/// on `a1`, rows `b0, b1` with weight `fy` on `b1`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Taps {
    a0: usize,
    a1: usize,
    b0: usize,
    b1: usize,
    fx: f32,
    fy: f32,
}

impl Taps {
    /// Bilinear interpolation in the order OpenCV evaluates it: along each row first,
    /// then between the two rows.
    #[inline]
    pub(super) fn interpolate(&self, at: impl Fn(usize, usize) -> f32) -> f32 {
        let top = at(self.a0, self.b0) * (1.0 - self.fx) + at(self.a1, self.b0) * self.fx;
        let bottom = at(self.a0, self.b1) * (1.0 - self.fx) + at(self.a1, self.b1) * self.fx;
        top * (1.0 - self.fy) + bottom * self.fy
    }
}

/// Calls `value` for every full-image pixel of `map.crop` (Eq. 4.3-4.4 give its place)
/// with the taps of its centre in the score grid, and stores the result.
pub(super) fn fill_window<T: Copy>(
    out: &mut Image<T>,
    map: &ResizeMap,
    scores: &ScoreMap,
    sampling: Sampling,
    value: impl Fn(&Taps) -> T,
) {
    let cols = ResizeMap::taps(map.crop.width, scores.width() as u32, sampling);
    let rows = ResizeMap::taps(map.crop.height, scores.height() as u32, sampling);
    let width = out.width() as usize;
    for (j, &(b0, b1, fy)) in rows.iter().enumerate() {
        // Eq. 4.4: full-image row of crop row j.
        let y = map.crop.y0 + j as u32;
        if y >= out.height() {
            break;
        }
        let row = out.row_mut(y);
        for (i, &(a0, a1, fx)) in cols.iter().enumerate() {
            // Eq. 4.3: full-image column of crop column i.
            let x = map.crop.x0 as usize + i;
            if x >= width {
                break;
            }
            row[x] = value(&Taps {
                a0,
                a1,
                b0,
                b1,
                fx,
                fy,
            });
        }
    }
}

/// The arg-max class of the interpolated scores. Exact shortcut: when all four cells
/// have arg-max `k`, every convex combination of them does too (each inequality
/// `s_k >= s_c` survives interpolation), so the scores are only read at class borders.
pub(super) fn interpolated_argmax(scores: &ScoreMap, grid: &[u16], t: &Taps) -> u16 {
    let w = scores.width();
    let k = grid[t.b0 * w + t.a0];
    if grid[t.b0 * w + t.a1] == k && grid[t.b1 * w + t.a0] == k && grid[t.b1 * w + t.a1] == k {
        return k;
    }
    scores.argmax_at(|c| t.interpolate(|a, b| scores.get(a, b, c))) as u16
}
