//! The pixels of a box as a small depth grid: back-projected points, connected regions
//! under the depth-step rule, the choice of the object's region and hole filling.

use std::collections::VecDeque;

use semcell_core::glam::DVec3;
use semcell_core::{BBox, PixelWindow};

use super::DepthView;

/// Depths and camera-frame points of the pixels of a window, row-major.
pub(super) struct WindowDepth {
    pub(super) window: PixelWindow,
    z: Vec<f32>,
    pub(super) points: Vec<Option<DVec3>>,
}

impl WindowDepth {
    pub(super) fn new(view: &DepthView, window: &PixelWindow) -> Self {
        let n = window.width as usize * window.height as usize;
        let (mut z, mut points) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for y in window.y0..window.y0 + window.height {
            for x in window.x0..window.x0 + window.width {
                let d = view.z(x, y);
                z.push(d.unwrap_or(0.0));
                points.push(d.map(|d| view.point(x, y, d)));
            }
        }
        Self {
            window: *window,
            z,
            points,
        }
    }

    pub(super) fn len(&self) -> usize {
        self.z.len()
    }

    /// Full-image pixel of local index `i`.
    pub(super) fn pixel(&self, i: usize) -> (u32, u32) {
        let w = self.window.width as usize;
        (
            self.window.x0 + (i % w) as u32,
            self.window.y0 + (i / w) as u32,
        )
    }

    /// Connected regions of the candidate pixels: region index per pixel, `None` for
    /// non-candidates. Two candidates are connected when they are 4-neighbours, or on
    /// one row or column with only pixels without depth between them (at most
    /// `max_gap` of them), and their depths differ by at most `max_step_frac * z` per
    /// pixel of distance (Eq. B.2). Registered depth (a depth camera's image warped to
    /// the colour camera) scatters single missing pixels over every surface; without
    /// the gaps, a surface falls apart into specks.
    pub(super) fn regions(
        &self,
        candidate: &[bool],
        max_step_frac: f32,
        max_gap: usize,
    ) -> Vec<Option<usize>> {
        let (w, h) = (self.window.width as usize, self.window.height as usize);
        let mut label = vec![None; self.len()];
        let mut queue = VecDeque::new();
        let mut next = 0;
        for start in 0..self.len() {
            if !candidate[start] || label[start].is_some() {
                continue;
            }
            label[start] = Some(next);
            queue.push_back(start);
            while let Some(i) = queue.pop_front() {
                let (x, y) = (i % w, i / w);
                for (dx, dy) in [(-1isize, 0isize), (1, 0), (0, -1), (0, 1)] {
                    for k in 1..=max_gap + 1 {
                        let (nx, ny) = (x as isize + dx * k as isize, y as isize + dy * k as isize);
                        if nx < 0 || ny < 0 || nx >= w as isize || ny >= h as isize {
                            break;
                        }
                        let j = ny as usize * w + nx as usize;
                        if self.points[j].is_none() {
                            continue;
                        }
                        // Eq. B.2: |z_i - z_j| <= s * k * min(z_i, z_j).
                        if candidate[j]
                            && label[j].is_none()
                            && (self.z[i] - self.z[j]).abs()
                                <= max_step_frac * k as f32 * self.z[i].min(self.z[j])
                        {
                            label[j] = Some(next);
                            queue.push_back(j);
                        }
                        break;
                    }
                }
            }
            next += 1;
        }
        label
    }
}

/// Adds to `mask` the runs of at most `max_gap` pixels without depth that lie between
/// two mask pixels on one row or column (the gaps [`WindowDepth::regions`] bridged).
pub(super) fn fill_depth_gaps(mask: &mut [bool], grid: &WindowDepth, max_gap: usize) {
    if max_gap == 0 {
        return;
    }
    let (w, h) = (grid.window.width as usize, grid.window.height as usize);
    let before = mask.to_vec();
    // Lines of the window: (first index, step, length), rows then columns.
    let rows = (0..h).map(|y| (y * w, 1, w));
    let cols = (0..w).map(|x| (x, w, h));
    for (first, step, len) in rows.chain(cols) {
        let mut last_in: Option<usize> = None;
        for k in 0..len {
            let i = first + k * step;
            if before[i] {
                if let Some(l) = last_in {
                    let gap = k - l - 1;
                    let missing = |m: usize| grid.points[first + m * step].is_none();
                    if gap > 0 && gap <= max_gap && (l + 1..k).all(missing) {
                        for m in l + 1..k {
                            mask[first + m * step] = true;
                        }
                    }
                }
                last_in = Some(k);
            }
        }
    }
}

/// The region with the greatest centre-weighted area: each of its pixels counts
/// `w(x) * w(y)`, where `w` falls linearly from 1 at the box centre to 0 at the box's
/// edges (Eq. B.1 below). The detector centres its box on the object, so the object
/// outweighs the bits of neighbours and clutter near the edges, yet a large object off
/// the centre (a box twice as wide as a keyboard) still beats a small fragment at the
/// centre. Ties go to the lower region index (the first in scan order). `None` when
/// there is no region at all.
pub(super) fn pick_region(
    regions: &[Option<usize>],
    grid: &WindowDepth,
    bbox: &BBox,
) -> Option<usize> {
    let count = regions.iter().flatten().max()? + 1;
    let [cx, cy] = bbox.center();
    let (hw, hh) = (bbox.width() / 2.0, bbox.height() / 2.0);
    // Eq. B.1: w(x) = max(0, 1 - |x + 0.5 - cx| / (W / 2)), at the pixel centre.
    let tent = |d: f32, half: f32| {
        if half > 0.0 {
            (1.0 - d.abs() / half).max(0.0)
        } else {
            1.0
        }
    };
    let mut weight = vec![0f64; count];
    for (i, r) in regions.iter().enumerate() {
        if let Some(r) = *r {
            let (x, y) = grid.pixel(i);
            weight[r] += (tent(x as f32 + 0.5 - cx, hw) * tent(y as f32 + 0.5 - cy, hh)) as f64;
        }
    }
    weight
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
        .map(|(r, _)| r)
}

/// Adds to `mask` the pixels without depth that the mask encloses: those not reachable
/// from the window border through pixels outside the mask.
pub(super) fn fill_missing_depth_holes(mask: &mut [bool], grid: &WindowDepth) {
    let (w, h) = (grid.window.width as usize, grid.window.height as usize);
    let mut outside = vec![false; mask.len()];
    let mut queue: VecDeque<usize> = (0..mask.len())
        .filter(|&i| {
            let (x, y) = (i % w, i / w);
            (x == 0 || y == 0 || x + 1 == w || y + 1 == h) && !mask[i]
        })
        .collect();
    for &i in &queue {
        outside[i] = true;
    }
    while let Some(i) = queue.pop_front() {
        let (x, y) = (i % w, i / w);
        let neighbours = [
            (x > 0).then(|| i - 1),
            (x + 1 < w).then(|| i + 1),
            (y > 0).then(|| i - w),
            (y + 1 < h).then(|| i + w),
        ];
        for j in neighbours.into_iter().flatten() {
            if !mask[j] && !outside[j] {
                outside[j] = true;
                queue.push_back(j);
            }
        }
    }
    for i in 0..mask.len() {
        if !mask[i] && !outside[i] && grid.points[i].is_none() {
            mask[i] = true;
        }
    }
}
