//! The two-stage segmenter at a chosen input size.
//!
//! A model whose graph runs at `N x N` is run at `N` directly. DeepLabV3's ONNX file does
//! not: its input is declared `1x257x257x3`, and the graph bakes that size in (the image
//! pooling branch is a 33x33 average pool, the feature map of a 257 input, followed by
//! fixed upsampling factors 33 and 257/33), so neither tract nor ONNX Runtime can run it
//! at another size by overriding the input shape (ONNX Runtime refuses the shape;
//! with the declared shape relaxed, the concatenation after the pooling branch fails).
//!
//! A copy of the graph with those numbers recomputed for `N` does run natively
//! (`bench/deeplab_at_size.py` writes one per size, with a spec `deeplabv3-N`); without
//! one, size `N` is **emulated**: the crop is resized to `N x N` with the
//! preprocessing's bilinear resize (OpenCV's `INTER_LINEAR`), then stretched to the
//! model's input as usual. The segmenter sees the detail of an `N x N` input; sizes
//! above the model's cannot add detail beyond it, and the inference time is the
//! model's at every `N`. The mask goes back through the same Eq. 4.1-4.4 mapping (every
//! step is a stretch of the crop, so the model's grid still covers the crop exactly).

use std::time::Instant;

use semcell_core::{BBox, Mask, RgbImage};
use semcell_perception::resize_bilinear;
use semcell_perception::segment::remap::{argmax_mask, probability_mask};
use semcell_perception::segment::{
    CropWindow, MaskRule, ResizeMap, SegmentConfig, SegmentError, SegmentTimings, Segmenter,
};

/// The emulation, in one paragraph for reports.
pub const EMULATION: &str = "Emulated sizes: the model's ONNX graph is fixed at its \
input size (DeepLabV3: 257x257, with a 33x33 average pool and fixed upsampling factors), \
so neither tract nor ONNX Runtime can run it at another size by overriding the input \
shape. Each crop is resized to NxN (bilinear, OpenCV's INTER_LINEAR), then stretched to \
the model's input: the segmenter sees the detail of an NxN input, sizes above the \
model's cannot add detail beyond it, and the inference time is the model's at every N. \
For native runs at N, make copies of the graph for each size with \
bench/deeplab_at_size.py and pass their folder with --models.";

/// How input size `n` is realised for `segmenter`: natively when it is the model's own
/// (square) input size, else emulated (see the module docs).
pub fn is_native(segmenter: &Segmenter, n: u32) -> bool {
    segmenter.input_size() == (n, n)
}

/// The full-image mask of segmenter class `class` inside `bbox`, with the segmenter
/// seeing the crop at `n x n` (see the module docs). The steps and the result are those
/// of [`semcell_perception::segment::segmenter_mask`] when `n` is the model's size;
/// stage times are added to `timings` (the resize to `n` counts as crop/resize).
pub fn mask_at_size(
    image: &RgbImage,
    bbox: &BBox,
    segmenter: &Segmenter,
    class: usize,
    n: u32,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Mask, SegmentError> {
    let (w, h) = image.size();
    let Some(window) = CropWindow::from_box(bbox, config.margin_frac, w, h) else {
        return Ok(Mask::filled(w, h, false));
    };
    let t0 = Instant::now();
    let crop = image.crop(window.x0, window.y0, window.width, window.height)?;
    let input = if is_native(segmenter, n) {
        segmenter.prepare(&crop)
    } else {
        segmenter.prepare(&resize_bilinear(&crop, n, n))
    };
    let t1 = Instant::now();
    let output = segmenter.run_tensor(input)?;
    let t2 = Instant::now();
    let scores = output.scores();
    let map = ResizeMap::new(window, scores.width() as u32, scores.height() as u32);
    let mut mask = match config.mask_rule {
        MaskRule::Argmax => argmax_mask(&scores, class, &map, config.sampling, w, h),
        MaskRule::Probability => {
            let grid = if segmenter.outputs_logits() {
                scores.probability_grid(class)
            } else {
                scores.channel_grid(class)
            };
            probability_mask(
                &scores,
                &grid,
                config.min_probability,
                &map,
                config.sampling,
                w,
                h,
            )
        }
    };
    if config.clip_to_box {
        for y in window.y0..window.y0 + window.height {
            for x in window.x0..window.x0 + window.width {
                if !bbox.contains_pixel(x, y) {
                    mask.set(x, y, false);
                }
            }
        }
    }
    timings.crop_resize += t1 - t0;
    timings.inference += t2 - t1;
    timings.remap += t2.elapsed();
    Ok(mask)
}
