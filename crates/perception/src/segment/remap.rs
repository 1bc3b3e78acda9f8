//! Mapping a segmenter's fixed-size output back to the crop and the full image (the
//! design's Eq. 4.1-4.4).
//!
//! A detection box becomes a whole-pixel [`PixelWindow`] (`semcell_core`'s, built by
//! [`PixelWindow::from_box`]); the crop is stretched to the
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
//! Continuous pixel coordinates as in [`semcell_core::BBox`]: pixel column `i` spans `[i, i + 1)`.
//!
//! # Units
//! Pixels of the respective frame (resized, crop, original).

use semcell_core::{Image, LabelImage, Mask, PixelWindow};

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

/// The geometry between a crop and the segmenter's `W_r x H_r` input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResizeMap {
    /// The crop in full-image pixels.
    pub crop: PixelWindow,
    /// Segmenter input width (`W_resized`).
    pub resized_width: u32,
    /// Segmenter input height (`H_resized`).
    pub resized_height: u32,
}

impl ResizeMap {
    /// The map for `crop` stretched to `resized_width x resized_height`.
    pub fn new(crop: PixelWindow, resized_width: u32, resized_height: u32) -> Self {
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
        self.crop.orig_from_crop(x_crop, y_crop)
    }

    /// Eq. 4.1-4.4 composed: a resized-frame point in full-image pixels.
    pub fn orig_from_resized(&self, x_resized: f64, y_resized: f64) -> (f64, f64) {
        let (xc, yc) = self.crop_from_resized(x_resized, y_resized);
        self.orig_from_crop(xc, yc)
    }

    /// The inverse of Eq. 4.1-4.4: a full-image point in resized-frame pixels.
    pub fn resized_from_orig(&self, x_orig: f64, y_orig: f64) -> (f64, f64) {
        let (xc, yc) = self.crop.crop_from_orig(x_orig, y_orig);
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
    /// `argmax == class` (`None`: `argmax != 0`, not the background), from the cell
    /// arg-max grid and the scores.
    Argmax {
        class: Option<usize>,
        grid: &'a [u16],
    },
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
    sampled_argmax_mask(
        scores,
        Some(class),
        map,
        sampling,
        (image_width, image_height),
    )
}

/// The full-image mask of pixels whose (interpolated) arg-max class is not the
/// background (class 0), inside `map.crop` only ([`super::MaskRule::Foreground`]).
pub fn foreground_mask(
    scores: &ScoreMap,
    map: &ResizeMap,
    sampling: Sampling,
    image_width: u32,
    image_height: u32,
) -> Mask {
    sampled_argmax_mask(scores, None, map, sampling, (image_width, image_height))
}

/// [`argmax_mask`] for `Some(class)`, [`foreground_mask`] for `None`.
fn sampled_argmax_mask(
    scores: &ScoreMap,
    class: Option<usize>,
    map: &ResizeMap,
    sampling: Sampling,
    size: (u32, u32),
) -> Mask {
    let grid = argmax_of_sampled_cells(scores, map, sampling);
    remap_mask(
        scores,
        &Decision::Argmax { class, grid: &grid },
        map,
        sampling,
        size,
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
        Decision::Argmax { class, grid } => {
            let a = interpolated_argmax(scores, grid, t) as usize;
            class.map_or(a != 0, |c| a == c)
        }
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
