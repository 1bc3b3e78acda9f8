//! Mapping a segmenter's fixed-size output back to the crop and the full image (the
//! design's Eq. 4.1-4.4).
//!
//! A detection box becomes a whole-pixel [`CropWindow`]; the crop is stretched to the
//! segmenter's `W_r x H_r` input, so each axis has its own scale (`W_c / W_r` and
//! `H_c / H_r`): that per-axis scale *is* the aspect-ratio correction for non-square
//! crops and non-square inputs. The forward maps are
//!
//! - Eq. 4.1: `x_crop = x_resized / W_resized * W_crop`
//! - Eq. 4.2: `y_crop = y_resized / H_resized * H_crop`
//! - Eq. 4.3: `x_orig = x_crop + x_anchor`
//! - Eq. 4.4: `y_orig = y_crop + y_anchor`
//!
//! # Sampling back
//! Masks are produced by *inverse* mapping, so every full-image pixel inside the window
//! gets exactly one value and no holes appear when upsampling: the centre of pixel
//! `(i, j)`, `(i + 0.5, j + 0.5)`, is taken to resized coordinates by inverting
//! Eq. 4.3 then Eq. 4.1 (likewise 4.4, 4.2). Resized cell `(a, b)` has its centre at
//! `(a + 0.5, b + 0.5)`; so [`Sampling::Nearest`] reads the cell containing the point
//! (`floor`, clamped) and [`Sampling::Bilinear`] interpolates the four cells around it
//! with edge clamping, which is OpenCV's `INTER_LINEAR` half-pixel convention.
//!
//! # Coordinate system
//! Continuous pixel coordinates as in [`BBox`]: pixel column `i` spans `[i, i + 1)`.
//!
//! # Units
//! Pixels of the respective frame (resized, crop, original).

use semcell_core::{BBox, Image, LabelImage, Mask};

use super::ScoreMap;

mod sample;

use sample::{argmax_of_sampled_cells, fill_window, interpolated_argmax};
use serde::{Deserialize, Serialize};

/// How a full-image pixel reads the segmenter's output grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Sampling {
    /// The resized cell containing the pixel centre (blocky when upsampling).
    Nearest,
    /// Bilinear interpolation of the class scores, then the decision (smooth edges,
    /// what OpenCV's `resize(..., INTER_LINEAR)` of the scores gives).
    #[default]
    Bilinear,
}

/// A whole-pixel window of the full image: the crop fed to the segmenter.
///
/// # Coordinate system
/// `[x0, x0 + width) x [y0, y0 + height)` in full-image pixels; `(x0, y0)` is the
/// crop's anchor (`x_anchor`, `y_anchor` of Eq. 4.3-4.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct CropWindow {
    /// Left column (`x_anchor`).
    pub x0: u32,
    /// Top row (`y_anchor`).
    pub y0: u32,
    /// Width in pixels (`W_crop`), at least 1.
    pub width: u32,
    /// Height in pixels (`H_crop`), at least 1.
    pub height: u32,
}

impl CropWindow {
    /// The window covering `bbox` grown by `margin_frac` of its width (left and right)
    /// and height (top and bottom), clamped to a `image_width x image_height` image:
    /// `floor` of the low edges, `ceil` of the high edges. `None` when nothing of it
    /// lies inside the image.
    pub fn from_box(
        bbox: &BBox,
        margin_frac: f32,
        image_width: u32,
        image_height: u32,
    ) -> Option<Self> {
        let (mx, my) = (bbox.width() * margin_frac, bbox.height() * margin_frac);
        let grown = BBox::new(bbox.x0 - mx, bbox.y0 - my, bbox.x1 + mx, bbox.y1 + my);
        let (x0, y0, width, height) = grown.pixel_window(image_width, image_height)?;
        Some(Self {
            x0,
            y0,
            width,
            height,
        })
    }

    /// The whole `width x height` image (raw mode).
    pub fn full(width: u32, height: u32) -> Self {
        Self {
            x0: 0,
            y0: 0,
            width,
            height,
        }
    }

    /// Number of pixels, `width * height`.
    pub fn area(&self) -> usize {
        self.width as usize * self.height as usize
    }

    /// True when full-image pixel `(x, y)` lies in the window.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        x >= self.x0 && x - self.x0 < self.width && y >= self.y0 && y - self.y0 < self.height
    }
}

/// The geometry between a crop and the segmenter's `W_r x H_r` input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResizeMap {
    /// The crop in full-image pixels.
    pub crop: CropWindow,
    /// Segmenter input width (`W_resized`).
    pub resized_width: u32,
    /// Segmenter input height (`H_resized`).
    pub resized_height: u32,
}

impl ResizeMap {
    /// The map for `crop` stretched to `resized_width x resized_height`.
    pub fn new(crop: CropWindow, resized_width: u32, resized_height: u32) -> Self {
        Self {
            crop,
            resized_width,
            resized_height,
        }
    }

    /// Eq. 4.1-4.2: a resized-frame point in crop pixels.
    pub fn crop_from_resized(&self, x_resized: f64, y_resized: f64) -> (f64, f64) {
        (
            x_resized / self.resized_width as f64 * self.crop.width as f64,
            y_resized / self.resized_height as f64 * self.crop.height as f64,
        )
    }

    /// Eq. 4.3-4.4: a crop-frame point in full-image pixels.
    pub fn orig_from_crop(&self, x_crop: f64, y_crop: f64) -> (f64, f64) {
        (x_crop + self.crop.x0 as f64, y_crop + self.crop.y0 as f64)
    }

    /// Eq. 4.1-4.4 composed: a resized-frame point in full-image pixels.
    pub fn orig_from_resized(&self, x_resized: f64, y_resized: f64) -> (f64, f64) {
        let (xc, yc) = self.crop_from_resized(x_resized, y_resized);
        self.orig_from_crop(xc, yc)
    }

    /// The inverse of Eq. 4.1-4.4: a full-image point in resized-frame pixels.
    pub fn resized_from_orig(&self, x_orig: f64, y_orig: f64) -> (f64, f64) {
        let (xc, yc) = (x_orig - self.crop.x0 as f64, y_orig - self.crop.y0 as f64);
        (
            xc * self.resized_width as f64 / self.crop.width as f64,
            yc * self.resized_height as f64 / self.crop.height as f64,
        )
    }

    /// The two resized cells and the weight of the second one that bilinear sampling
    /// reads for each crop column (`x`) or row, with OpenCV's half-pixel centres and edge
    /// clamping; nearest sampling uses the cell containing the centre.
    fn taps(crop_len: u32, resized_len: u32, sampling: Sampling) -> Vec<(usize, usize, f32)> {
        let scale = resized_len as f64 / crop_len as f64;
        let last = resized_len as usize - 1;
        (0..crop_len)
            .map(|i| {
                // Inverse Eq. 4.1: centre of crop pixel i in resized coordinates.
                let pos = (i as f64 + 0.5) * scale;
                match sampling {
                    Sampling::Nearest => {
                        let a = (pos.floor() as usize).min(last);
                        (a, a, 0.0)
                    }
                    Sampling::Bilinear => {
                        let u = pos - 0.5;
                        if u <= 0.0 {
                            (0, 0, 0.0)
                        } else if u >= last as f64 {
                            (last, last, 0.0)
                        } else {
                            let a = u.floor() as usize;
                            (a, a + 1, (u - a as f64) as f32)
                        }
                    }
                }
            })
            .collect()
    }
}

/// Per-pixel decision read back through a [`ResizeMap`].
enum Decision<'a> {
    /// `argmax == class`, from the cell arg-max grid and the scores.
    Argmax { class: usize, grid: &'a [u16] },
    /// Interpolated probability of the class `>= min`.
    Probability { grid: &'a [f32], min: f32 },
}

/// The full-image mask of pixels whose (interpolated) arg-max class is `class`, inside
/// `map.crop` only. See the module docs for the sampling.
pub fn argmax_mask(
    scores: &ScoreMap,
    class: usize,
    map: &ResizeMap,
    sampling: Sampling,
    image_width: u32,
    image_height: u32,
) -> Mask {
    let grid = argmax_of_sampled_cells(scores, map, sampling);
    remap_mask(
        scores,
        &Decision::Argmax { class, grid: &grid },
        map,
        sampling,
        (image_width, image_height),
    )
}

/// The full-image mask of pixels whose interpolated class probability is at least
/// `min_probability`, inside `map.crop` only. `probabilities` is the class's grid,
/// row-major `W_r x H_r` ([`ScoreMap::probability_grid`] for logits,
/// [`ScoreMap::channel_grid`] for outputs that already are probabilities).
pub fn probability_mask(
    scores: &ScoreMap,
    probabilities: &[f32],
    min_probability: f32,
    map: &ResizeMap,
    sampling: Sampling,
    image_width: u32,
    image_height: u32,
) -> Mask {
    remap_mask(
        scores,
        &Decision::Probability {
            grid: probabilities,
            min: min_probability,
        },
        map,
        sampling,
        (image_width, image_height),
    )
}

fn remap_mask(
    scores: &ScoreMap,
    decision: &Decision,
    map: &ResizeMap,
    sampling: Sampling,
    (image_width, image_height): (u32, u32),
) -> Mask {
    let mut mask = Mask::filled(image_width, image_height, false);
    let w = scores.width();
    fill_window(&mut mask, map, scores, sampling, |t| match decision {
        Decision::Probability { grid, min } => {
            let at = |a: usize, b: usize| grid[b * w + a];
            t.interpolate(at) >= *min
        }
        Decision::Argmax { class, grid } => interpolated_argmax(scores, grid, t) as usize == *class,
    });
    mask
}

/// The interpolated arg-max class of every pixel of `map.crop` (label = channel index)
/// in a full-size image; pixels outside the crop get `outside`.
pub fn argmax_labels(
    scores: &ScoreMap,
    map: &ResizeMap,
    sampling: Sampling,
    image_width: u32,
    image_height: u32,
    outside: u16,
) -> LabelImage {
    let grid = argmax_of_sampled_cells(scores, map, sampling);
    let mut labels = Image::filled(image_width, image_height, outside);
    fill_window(&mut labels, map, scores, sampling, |t| {
        interpolated_argmax(scores, &grid, t)
    });
    labels
}

#[cfg(test)]
mod tests;
