//! The changed samples to boxes: 3x3 opening, 8-connected regions, boxes in full-image
//! pixels grown by a margin, merged while they overlap (see [`super`]).

use semcell_core::BBox;

/// The full-image box of grid cells `[i0, i1] x [j0, j1]`, grown by `margin` pixels and
/// clipped to the `w x h` image.
#[allow(clippy::too_many_arguments)]
pub fn grid_box(
    i0: usize,
    j0: usize,
    i1: usize,
    j1: usize,
    stride: u32,
    margin: u32,
    w: u32,
    h: u32,
) -> BBox {
    let (s, m) = (stride as f32, margin as f32);
    BBox::new(
        (i0 as f32 * s - m).max(0.0),
        (j0 as f32 * s - m).max(0.0),
        ((i1 + 1) as f32 * s + m).min(w as f32),
        ((j1 + 1) as f32 * s + m).min(h as f32),
    )
}

/// `b` grown around its centre, on each axis shorter than `min_side` pixels, to
/// `min_side` (the image's size at most), shifted to stay inside the `w x h` image.
pub fn grow_to(b: &BBox, min_side: u32, w: u32, h: u32) -> BBox {
    let axis = |lo: f32, hi: f32, size: u32| -> (f32, f32) {
        let (side, size) = ((min_side.min(size)) as f32, size as f32);
        if hi - lo >= side {
            return (lo, hi);
        }
        let lo = (0.5 * (lo + hi) - 0.5 * side).clamp(0.0, size - side);
        (lo, lo + side)
    };
    let (x0, x1) = axis(b.x0, b.x1, w);
    let (y0, y1) = axis(b.y0, b.y1, h);
    BBox::new(x0, y0, x1, y1)
}

/// 3x3 erosion (a sample stays when it and its 8 neighbours inside the grid are set).
pub(super) fn erode(m: &[bool], w: usize, h: usize) -> Vec<bool> {
    morph(m, w, h, true)
}

/// 3x3 dilation.
pub(super) fn dilate(m: &[bool], w: usize, h: usize) -> Vec<bool> {
    morph(m, w, h, false)
}

fn morph(m: &[bool], w: usize, h: usize, all: bool) -> Vec<bool> {
    let mut out = vec![false; w * h];
    for j in 0..h {
        for i in 0..w {
            let mut acc = all;
            for (dj, di) in [
                (-1i64, -1i64),
                (-1, 0),
                (-1, 1),
                (0, -1),
                (0, 0),
                (0, 1),
                (1, -1),
                (1, 0),
                (1, 1),
            ] {
                let (y, x) = (j as i64 + dj, i as i64 + di);
                if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                    continue;
                }
                let v = m[y as usize * w + x as usize];
                acc = if all { acc && v } else { acc || v };
            }
            out[j * w + i] = acc;
        }
    }
    out
}

/// The bounding boxes `(i0, j0, i1, j1)` (inclusive) of the 8-connected regions of
/// set samples with at least `min_samples` samples, in scan order of their first
/// sample.
pub fn regions(
    m: &[bool],
    w: usize,
    h: usize,
    min_samples: usize,
) -> Vec<(usize, usize, usize, usize)> {
    let mut seen = vec![false; w * h];
    let mut out = Vec::new();
    let mut stack = Vec::new();
    for start in 0..w * h {
        if !m[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let (mut i0, mut j0, mut i1, mut j1) = (usize::MAX, usize::MAX, 0, 0);
        let mut n = 0;
        while let Some(p) = stack.pop() {
            let (i, j) = (p % w, p / w);
            n += 1;
            (i0, j0, i1, j1) = (i0.min(i), j0.min(j), i1.max(i), j1.max(j));
            for dj in -1i64..=1 {
                for di in -1i64..=1 {
                    let (x, y) = (i as i64 + di, j as i64 + dj);
                    if x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                        continue;
                    }
                    let q = y as usize * w + x as usize;
                    if m[q] && !seen[q] {
                        seen[q] = true;
                        stack.push(q);
                    }
                }
            }
        }
        if n >= min_samples {
            out.push((i0, j0, i1, j1));
        }
    }
    out
}

/// Merges boxes while any two overlap (into their union).
pub fn merge_boxes(mut boxes: Vec<BBox>) -> Vec<BBox> {
    let overlaps = |a: &BBox, b: &BBox| a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
    loop {
        let mut merged = None;
        'find: for a in 0..boxes.len() {
            for b in a + 1..boxes.len() {
                if overlaps(&boxes[a], &boxes[b]) {
                    merged = Some((a, b));
                    break 'find;
                }
            }
        }
        let Some((a, b)) = merged else {
            return boxes;
        };
        boxes[a] = boxes[a].union(&boxes[b]);
        boxes.remove(b);
    }
}

/// Pixels covered by the union of `boxes` in a `w x h` image.
pub fn covered_px(boxes: &[BBox], w: u32, h: u32) -> usize {
    covered_mask(boxes, w, h).iter().filter(|&&b| b).count()
}

/// The union of `boxes` in a `w x h` image, row-major (true = covered).
pub fn covered_mask(boxes: &[BBox], w: u32, h: u32) -> Vec<bool> {
    let mut m = vec![false; (w * h) as usize];
    for b in boxes {
        let (x0, y0) = (b.x0.max(0.0) as u32, b.y0.max(0.0) as u32);
        let (x1, y1) = (
            b.x1.min(w as f32).ceil() as u32,
            b.y1.min(h as f32).ceil() as u32,
        );
        for y in y0..y1 {
            for x in x0..x1 {
                m[(y * w + x) as usize] = true;
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opening_drops_lone_samples_and_regions_get_boxes() {
        // 10x6 grid: a lone sample at (0, 0) and a 3x3 block at (5..8, 2..5).
        let (w, h) = (10, 6);
        let mut m = vec![false; w * h];
        m[0] = true;
        for j in 2..5 {
            for i in 5..8 {
                m[j * w + i] = true;
            }
        }
        let clean = dilate(&erode(&m, w, h), w, h);
        assert!(!clean[0], "the lone sample is gone");
        assert_eq!(regions(&clean, w, h, 1), vec![(5, 2, 7, 4)]);
        // At stride 4 with a 2 px margin: x [18, 34), y [6, 22) in a 40x24 image.
        let b = grid_box(5, 2, 7, 4, 4, 2, 40, 24);
        assert_eq!((b.x0, b.y0, b.x1, b.y1), (18.0, 6.0, 34.0, 22.0));
        assert_eq!(regions(&clean, w, h, 10), vec![], "9 samples < 10");
    }

    #[test]
    fn overlapping_boxes_merge() {
        let b = merge_boxes(vec![
            BBox::new(0.0, 0.0, 10.0, 10.0),
            BBox::new(20.0, 0.0, 30.0, 10.0),
            BBox::new(5.0, 5.0, 25.0, 8.0),
        ]);
        assert_eq!(b.len(), 1);
        assert_eq!((b[0].x0, b[0].x1), (0.0, 30.0));
        assert_eq!(covered_px(&b, 40, 40), 300);
    }

    #[test]
    fn a_small_box_grows_around_its_centre_and_stays_in_the_image() {
        // (box, min side, grown) in a 320 x 240 image.
        let cases = [
            // 20 x 10 at (100, 100), to 64 a side around its centre.
            ([100.0, 100.0, 120.0, 110.0], 64, [78.0, 73.0, 142.0, 137.0]),
            // A side already long enough is kept.
            ([10.0, 100.0, 210.0, 110.0], 64, [10.0, 73.0, 210.0, 137.0]),
            // At the border: shifted inside.
            ([0.0, 230.0, 10.0, 240.0], 64, [0.0, 176.0, 64.0, 240.0]),
            // Larger than the image: the image's side.
            ([5.0, 5.0, 10.0, 10.0], 400, [0.0, 0.0, 320.0, 240.0]),
            // 0: unchanged.
            ([5.0, 5.0, 10.0, 10.0], 0, [5.0, 5.0, 10.0, 10.0]),
        ];
        let b = |[x0, y0, x1, y1]: [f32; 4]| BBox::new(x0, y0, x1, y1);
        for (from, side, to) in cases {
            assert_eq!(
                grow_to(&b(from), side, 320, 240),
                b(to),
                "{from:?} to {side}"
            );
        }
    }
}
