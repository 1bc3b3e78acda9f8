//! Seeded, deterministic augmentation of one training image and its boxes.
//!
//! In this order, each draw from one SplitMix64 stream per (seed, image, copy), so a
//! copy is the same whatever the thread or run order:
//! 1. **Scale jitter**: a factor `s` uniform in `[scale_min, scale_max]`. `s < 1` puts
//!    the image on a grey (114, YOLOX's pad) canvas `W/s x H/s` at a uniform offset, so
//!    after the letterbox the objects are `s` times smaller; `s > 1` cuts a uniform
//!    window `W/s x H/s` (objects `s` times larger), boxes clipped to it and dropped
//!    when less than `min_visible` of their area stays in.
//! 2. **Horizontal flip** with probability `flip`: `x' = W - x`.
//! 3. **Colour jitter**: brightness `b`, contrast `c`, saturation `a`, each uniform in
//!    `[1 - colour, 1 + colour]`: `v' = clamp(a (c (b v - m) + m) + (1 - a) g)` with
//!    `m` the image's mean grey after brightness and `g` the pixel's grey (Rec. 601
//!    weights 0.299, 0.587, 0.114), per channel, rounded.
//!
//! Copy 0 of an image is never augmented (the image as it is).

use semcell_core::rng::SplitMix64;
use semcell_core::RgbImage;
use serde::{Deserialize, Serialize};

/// The augmentation's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AugmentConfig {
    /// Probability of a horizontal flip.
    pub flip: f64,
    /// Smallest scale factor.
    pub scale_min: f64,
    /// Largest scale factor.
    pub scale_max: f64,
    /// Half-width of the brightness, contrast and saturation factors' range.
    pub colour: f64,
    /// Fraction of a box's area that must stay inside a zoomed window.
    pub min_visible: f64,
}

impl Default for AugmentConfig {
    fn default() -> Self {
        Self {
            flip: 0.5,
            scale_min: 0.6,
            scale_max: 1.4,
            colour: 0.3,
            min_visible: 0.4,
        }
    }
}

/// A box `[x0, y0, x1, y1]` in pixels with its class index.
pub type ClassBox = ([f64; 4], usize);

/// The augmented image and its boxes for copy `copy` of image `image`.
pub fn augment(
    img: &RgbImage,
    boxes: &[ClassBox],
    config: &AugmentConfig,
    seed: u64,
    image: usize,
    copy: usize,
) -> (RgbImage, Vec<ClassBox>) {
    if copy == 0 {
        return (img.clone(), boxes.to_vec());
    }
    let mut rng = SplitMix64::stream(seed, ((image as u64) << 16) | copy as u64);
    let (w, h) = (img.width() as f64, img.height() as f64);
    let s = rng.uniform(config.scale_min, config.scale_max);
    let (nw, nh) = (
        ((w / s).round() as u32).max(1),
        ((h / s).round() as u32).max(1),
    );
    let (mut out, mut boxes): (RgbImage, Vec<ClassBox>) = if s < 1.0 {
        let ox = rng.range(0, (nw - img.width()) as usize) as u32;
        let oy = rng.range(0, (nh - img.height()) as usize) as u32;
        let canvas = RgbImage::from_fn(nw, nh, |x, y| {
            if x >= ox && y >= oy && x - ox < img.width() && y - oy < img.height() {
                img.get(x - ox, y - oy)
            } else {
                [114, 114, 114]
            }
        });
        let (dx, dy) = (ox as f64, oy as f64);
        let moved = boxes
            .iter()
            .map(|&([x0, y0, x1, y1], c)| ([x0 + dx, y0 + dy, x1 + dx, y1 + dy], c))
            .collect();
        (canvas, moved)
    } else {
        let (nw, nh) = (nw.min(img.width()), nh.min(img.height()));
        let ox = rng.range(0, (img.width() - nw) as usize) as u32;
        let oy = rng.range(0, (img.height() - nh) as usize) as u32;
        let window = RgbImage::from_fn(nw, nh, |x, y| img.get(x + ox, y + oy));
        let (dx, dy, ww, wh) = (ox as f64, oy as f64, nw as f64, nh as f64);
        let kept = boxes
            .iter()
            .filter_map(|&([x0, y0, x1, y1], c)| {
                let b = [
                    (x0 - dx).clamp(0.0, ww),
                    (y0 - dy).clamp(0.0, wh),
                    (x1 - dx).clamp(0.0, ww),
                    (y1 - dy).clamp(0.0, wh),
                ];
                let area = (x1 - x0) * (y1 - y0);
                let visible = (b[2] - b[0]) * (b[3] - b[1]);
                (visible >= config.min_visible * area && b[2] - b[0] >= 2.0 && b[3] - b[1] >= 2.0)
                    .then_some((b, c))
            })
            .collect();
        (window, kept)
    };
    if rng.chance(config.flip) {
        let ow = out.width();
        out = RgbImage::from_fn(ow, out.height(), |x, y| out.get(ow - 1 - x, y));
        let wf = ow as f64;
        for (b, _) in &mut boxes {
            *b = [wf - b[2], b[1], wf - b[0], b[3]];
        }
    }
    let c = config.colour;
    let (bright, contrast, sat) = (
        rng.uniform(1.0 - c, 1.0 + c),
        rng.uniform(1.0 - c, 1.0 + c),
        rng.uniform(1.0 - c, 1.0 + c),
    );
    colour_jitter(&mut out, bright, contrast, sat);
    (out, boxes)
}

fn grey(p: [f64; 3]) -> f64 {
    0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]
}

/// Brightness, contrast about the mean grey, saturation against each pixel's grey.
fn colour_jitter(img: &mut RgbImage, bright: f64, contrast: f64, sat: f64) {
    let n = img.pixels().len().max(1) as f64;
    let mean = img
        .pixels()
        .iter()
        .map(|p| grey(p.map(|v| v as f64 * bright)))
        .sum::<f64>()
        / n;
    for p in img.pixels_mut() {
        let v = p.map(|v| contrast * (v as f64 * bright - mean) + mean);
        let g = grey(v);
        *p = v.map(|v| (sat * v + (1.0 - sat) * g).round().clamp(0.0, 255.0) as u8);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copies_are_deterministic_and_boxes_follow_the_pixels() {
        // A white 10x6 block at (20, 10) on black: its box must stay on the white pixels.
        let img = RgbImage::from_fn(64, 40, |x, y| {
            if (20..30).contains(&x) && (10..16).contains(&y) {
                [255, 255, 255]
            } else {
                [0, 0, 0]
            }
        });
        let boxes = [([20.0, 10.0, 30.0, 16.0], 3)];
        let config = AugmentConfig {
            colour: 0.0,
            min_visible: 0.0,
            ..AugmentConfig::default()
        };
        assert_eq!(
            augment(&img, &boxes, &config, 7, 0, 0),
            (img.clone(), boxes.to_vec())
        );
        for copy in 1..20 {
            let a = augment(&img, &boxes, &config, 7, 1, copy);
            assert_eq!(a, augment(&img, &boxes, &config, 7, 1, copy));
            let (out, b) = a;
            for &([x0, y0, x1, y1], c) in &b {
                assert_eq!(c, 3);
                // Pixels just inside the box are white (the box is pixel-exact).
                let (cx, cy) = (((x0 + x1) / 2.0) as u32, ((y0 + y1) / 2.0) as u32);
                assert_eq!(out.get(cx, cy), [255, 255, 255], "copy {copy}: {b:?}");
                assert_eq!(
                    out.get(x0 as u32, y0 as u32),
                    [255, 255, 255],
                    "copy {copy}"
                );
                assert_eq!(out.get(x1 as u32 - 1, y1 as u32 - 1), [255, 255, 255]);
            }
        }
    }
}
