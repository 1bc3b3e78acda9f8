//! Hand-computed checks of Eq. 4.1-4.4 and of the sampling back, on a non-square crop
//! (6x3) and a non-square segmenter input (3 wide, 4 high).

use super::*;

/// Crop anchored at (10, 20), 6 wide and 3 high, from a 3x4 segmenter input.
fn map() -> ResizeMap {
    let crop = PixelWindow::new(10, 20, 6, 3);
    ResizeMap::new(crop, 3, 4)
}

/// Two-class NHWC scores: class 1 where `f(a, b) > 0`, with score `f`, class 0 = 0.
fn two_class(w: usize, h: usize, f: impl Fn(usize, usize) -> f32) -> Vec<f32> {
    let mut data = Vec::new();
    for b in 0..h {
        for a in 0..w {
            data.extend([0.0, f(a, b)]);
        }
    }
    data
}

/// The crop window of `mask` as rows of '0'/'1' (crop-frame, Eq. 4.3-4.4 inverted).
fn crop_rows(mask: &Mask, m: &ResizeMap) -> Vec<String> {
    (0..m.crop.height)
        .map(|j| {
            (0..m.crop.width)
                .map(|i| {
                    if mask.get(m.crop.x0 + i, m.crop.y0 + j) {
                        '1'
                    } else {
                        '0'
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn forward_equations_on_non_square_crop_and_input() {
    let m = map();
    // Eq. 4.1: 1.5 / 3 * 6 = 3; Eq. 4.2: 2 / 4 * 3 = 1.5; Eq. 4.3-4.4 add (10, 20).
    // Exact in binary floating point, so compared exactly.
    assert_eq!(m.crop_from_resized(1.5, 2.0), (3.0, 1.5));
    assert_eq!(m.orig_from_crop(3.0, 1.5), (13.0, 21.5));
    assert_eq!(m.orig_from_resized(1.5, 2.0), (13.0, 21.5));
    // The far corner of the input lands on the far corner of the crop.
    assert_eq!(m.orig_from_resized(3.0, 4.0), (16.0, 23.0));
    assert_eq!(m.resized_from_orig(13.0, 21.5), (1.5, 2.0));
    assert_eq!(m.resized_from_orig(10.0, 20.0), (0.0, 0.0));
}

#[test]
fn nearest_sampling_reads_the_cell_under_each_pixel_centre() {
    // Crop columns 0..6 have centres 0.5..5.5 -> resized x = (i + 0.5) * 3 / 6 =
    // 0.25, 0.75, 1.25, 1.75, 2.25, 2.75 -> cells 0, 0, 1, 1, 2, 2.
    // Crop rows 0..3 -> resized y = (j + 0.5) * 4 / 3 = 0.67, 2.0, 3.33 -> cells 0, 2, 3
    // (row 1 of the input is never read: the crop is shorter than the input).
    let class_grid = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]];
    let data = two_class(3, 4, |a, b| if class_grid[b][a] == 1 { 1.0 } else { -1.0 });
    let scores = ScoreMap::nhwc(&data, 3, 4, 2).unwrap();
    let m = map();
    let mask = argmax_mask(&scores, 1, &m, Sampling::Nearest, 18, 24);
    assert_eq!(crop_rows(&mask, &m), ["110000", "000011", "111100"]);
    // Nothing outside the crop window.
    assert_eq!(mask.count(), 2 + 2 + 4);
    // Class 0 is the complement inside the window only.
    let bg = argmax_mask(&scores, 0, &m, Sampling::Nearest, 18, 24);
    assert_eq!(crop_rows(&bg, &m), ["001111", "111100", "000011"]);
    assert_eq!(bg.count(), 18 - 8);
}

#[test]
fn bilinear_sampling_interpolates_scores_along_x() {
    // Score of class 1 = a - 1.2 (a = input column). Crop column i samples
    // u = (i + 0.5) * 0.5 - 0.5, so the interpolated score is u - 1.2 inside the grid:
    // i = 2: u = 0.75 -> 0.25 * -1.2 + 0.75 * -0.2 = -0.45 (class 0);
    // i = 3: u = 1.25 -> 0.75 * -0.2 + 0.25 * 0.8 = 0.05 (class 1).
    // Nearest reads cells 0, 0, 1, 1, 2, 2 with scores -1.2, -1.2, -0.2, -0.2, 0.8, 0.8.
    let data = two_class(3, 4, |a, _| a as f32 - 1.2);
    let scores = ScoreMap::nhwc(&data, 3, 4, 2).unwrap();
    let m = map();
    let bilinear = argmax_mask(&scores, 1, &m, Sampling::Bilinear, 18, 24);
    assert_eq!(crop_rows(&bilinear, &m), ["000111"; 3]);
    let nearest = argmax_mask(&scores, 1, &m, Sampling::Nearest, 18, 24);
    assert_eq!(crop_rows(&nearest, &m), ["000011"; 3]);
}

#[test]
fn bilinear_sampling_interpolates_scores_along_y() {
    // Score of class 1 = b - 1.6. Crop row j samples v = (j + 0.5) * 4 / 3 - 0.5 =
    // 0.17, 1.5, 2.83 -> interpolated scores -1.43, -0.1, 1.23: only row 2 is class 1.
    // Nearest reads rows 0, 2, 3 with scores -1.6, 0.4, 1.4: rows 1 and 2.
    let data = two_class(3, 4, |_, b| b as f32 - 1.6);
    let scores = ScoreMap::nhwc(&data, 3, 4, 2).unwrap();
    let m = map();
    let bilinear = argmax_mask(&scores, 1, &m, Sampling::Bilinear, 18, 24);
    assert_eq!(crop_rows(&bilinear, &m), ["000000", "000000", "111111"]);
    let nearest = argmax_mask(&scores, 1, &m, Sampling::Nearest, 18, 24);
    assert_eq!(crop_rows(&nearest, &m), ["000000", "111111", "111111"]);
    // The label image agrees with the per-class masks, and is `outside` elsewhere.
    let labels = argmax_labels(&scores, &m, Sampling::Bilinear, 18, 24, 99);
    assert_eq!(labels.get(12, 22), 1);
    assert_eq!(labels.get(12, 21), 0);
    assert_eq!(labels.get(0, 0), 99);
}

#[test]
fn probability_threshold_uses_the_interpolated_softmax() {
    // Class 1 score = ln 3 everywhere in column 2, else 0: softmax p1 = 3 / 4 there,
    // 1 / 2 elsewhere. Bilinear at crop column 3 (u = 1.25, 25 % of column 2):
    // 0.75 * 0.5 + 0.25 * 0.75 = 0.5625.
    let data = two_class(3, 4, |a, _| if a == 2 { 3f32.ln() } else { 0.0 });
    let scores = ScoreMap::nhwc(&data, 3, 4, 2).unwrap();
    let m = map();
    let at = |min: f32| {
        let grid = scores.probability_grid(1);
        let mask = probability_mask(&scores, &grid, min, &m, Sampling::Bilinear, 18, 24);
        crop_rows(&mask, &m)[0].clone()
    };
    // Columns 4 and 5 (u = 1.75, 2.25): 0.6875 and 0.75. Tolerance: f32 rounding of
    // the softmax (~1e-7) is far from the thresholds chosen between these values.
    assert_eq!(at(0.56), "000111");
    assert_eq!(at(0.57), "000011");
    assert_eq!(at(0.70), "000001");
    assert_eq!(at(0.49), "111111");
}

#[test]
fn nchw_and_nhwc_views_agree() {
    let nhwc = two_class(3, 4, |a, b| a as f32 - b as f32);
    let mut nchw = vec![0.0; 24];
    for b in 0..4 {
        for a in 0..3 {
            for c in 0..2 {
                nchw[c * 12 + b * 3 + a] = nhwc[(b * 3 + a) * 2 + c];
            }
        }
    }
    let s1 = ScoreMap::nhwc(&nhwc, 3, 4, 2).unwrap();
    let s2 = ScoreMap::nchw(&nchw, 3, 4, 2).unwrap();
    assert_eq!(s1.argmax_grid(), s2.argmax_grid());
    assert!(ScoreMap::nhwc(&nhwc, 3, 3, 2).is_none());
}

// `crop_window_from_box_floors_ceils_and_clamps` moved with the window type to
// `semcell_core::PixelWindow` (crates/core/src/window.rs), every assertion kept.

#[test]
fn large_input_to_small_crop_keeps_the_stripe_width() {
    // A 257x257 input with class 1 in columns 64..192, mapped to a 100x50 crop with
    // nearest sampling: crop column i reads input column floor((i + 0.5) * 2.57), which
    // is in 64..192 exactly for i in 25..=74 (24.5 * 2.57 = 62.97, 25.5 * 2.57 = 65.5,
    // 74.5 * 2.57 = 191.5, 75.5 * 2.57 = 194.0).
    let data = two_class(
        257,
        257,
        |a, _| if (64..192).contains(&a) { 1.0 } else { -1.0 },
    );
    let scores = ScoreMap::nhwc(&data, 257, 257, 2).unwrap();
    let m = ResizeMap::new(PixelWindow::full(100, 50), 257, 257);
    let mask = argmax_mask(&scores, 1, &m, Sampling::Nearest, 100, 50);
    for x in 0..100 {
        assert_eq!(mask.get(x, 10), (25..=74).contains(&x), "column {x}");
    }
    assert_eq!(mask.count(), 50 * 50);
}

#[test]
fn foreground_is_every_class_but_the_background() {
    // Three classes: the cells of class 1 and of class 2 together, by hand.
    let grid = [[1, 0, 2], [0, 2, 0], [0, 0, 1], [2, 1, 0]];
    let mut data = Vec::new();
    for row in grid {
        for c in row {
            let mut cell = [0.0f32; 3];
            cell[c] = 1.0;
            data.extend(cell);
        }
    }
    let scores = ScoreMap::nhwc(&data, 3, 4, 3).unwrap();
    let m = map();
    let fg = foreground_mask(&scores, &m, Sampling::Nearest, 18, 24);
    // Cells read (module docs): columns 0,0,1,1,2,2 of rows 0, 2, 3.
    assert_eq!(crop_rows(&fg, &m), ["110011", "000011", "111100"]);
    let one = argmax_mask(&scores, 1, &m, Sampling::Nearest, 18, 24);
    let two = argmax_mask(&scores, 2, &m, Sampling::Nearest, 18, 24);
    assert_eq!(fg.count(), one.count() + two.count());
}
