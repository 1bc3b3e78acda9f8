//! The segmenter's training data: a split of a `semcell dataset crops` folder
//! (`SPLIT/JPEGImages/*.png` with `SPLIT/SegmentationClass/*.png` VOC palette masks of
//! the same names, `class_names.txt` at the root, `_background_` first), and each
//! crop's frozen features, computed once and kept as `f16`.
//!
//! # Coordinate system
//! A feature cell `(x, y)` of the `w x h` grid is what output pixel
//! `(x W / w, y H / h)` reads through the model's final `Resize` (ONNX `asymmetric`
//! coordinates: output `o` reads input `o w / W`), so its training target is the
//! mask's label at the nearest pixel, `round(x W / w)`, clamped.

use std::path::{Path, PathBuf};

use half::f16;
use semcell_core::LabelImage;
use semcell_perception::{prepare, Backend, InputSpec};

use crate::{Result, TrainError};

/// Label of the pixels that count for nothing (VOC's "void").
pub const IGNORE: u16 = 255;

/// One split of a crops folder.
#[derive(Debug, Clone)]
pub struct CropSet {
    /// Class names, index = label (0 = `_background_`).
    pub classes: Vec<String>,
    /// `(image, mask)` files, sorted by name.
    pub pairs: Vec<(PathBuf, PathBuf)>,
}

impl CropSet {
    /// Reads split `split` (empty: the root) of the crops folder `root`.
    pub fn read(root: &Path, split: &str) -> Result<Self> {
        let bad = |path: &Path, reason: String| TrainError::Data {
            path: path.to_path_buf(),
            reason,
        };
        let names = root.join("class_names.txt");
        let text = std::fs::read_to_string(&names).map_err(|e| bad(&names, e.to_string()))?;
        let classes: Vec<String> = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .map(String::from)
            .collect();
        if classes.len() < 2 || classes[0] != "_background_" {
            return Err(bad(
                &names,
                "expected `_background_` then at least one class".into(),
            ));
        }
        let dir = root.join(split);
        let images = dir.join("JPEGImages");
        let mut pairs = Vec::new();
        let entries = std::fs::read_dir(&images).map_err(|e| bad(&images, e.to_string()))?;
        for e in entries {
            let path = e.map_err(|e| bad(&images, e.to_string()))?.path();
            if path.extension().and_then(|x| x.to_str()) != Some("png") {
                continue;
            }
            let mask = dir
                .join("SegmentationClass")
                .join(path.file_name().unwrap_or_default());
            if !mask.is_file() {
                return Err(bad(&mask, "missing: every crop needs its mask".into()));
            }
            pairs.push((path, mask));
        }
        if pairs.is_empty() {
            return Err(bad(&images, "no crops (PNG files) here".into()));
        }
        pairs.sort();
        Ok(Self { classes, pairs })
    }
}

/// One crop: its frozen features and targets.
#[derive(Debug, Clone)]
pub struct CropSample {
    /// `cells x channels`, row `y * w + x`.
    pub features: Vec<f16>,
    /// One label per cell (or [`IGNORE`]).
    pub targets: Vec<u16>,
}

/// Runs the features graph on every crop of `set`; `step` is called after each.
pub fn samples(
    set: &CropSet,
    backend: &dyn Backend,
    input: &InputSpec,
    channels: usize,
    mut step: impl FnMut(),
) -> Result<Vec<CropSample>> {
    let mut out = Vec::with_capacity(set.pairs.len());
    for (image, mask) in &set.pairs {
        let img = semcell_io::read_color(image)?;
        let labels = semcell_io::labels::palette::read_label_png(mask)?;
        let outputs = backend.run(prepare(&img, input).0)?;
        let t = outputs
            .iter()
            .next()
            .map(|(_, t)| t)
            .ok_or_else(|| TrainError::Data {
                path: image.clone(),
                reason: "the features graph gave no output".into(),
            })?;
        let (c, h, w) = match t.shape() {
            &[1, c, h, w] => (c, h, w),
            s => {
                return Err(TrainError::Data {
                    path: image.clone(),
                    reason: format!("features of shape {s:?}, expected [1, {channels}, h, w]"),
                })
            }
        };
        if c != channels {
            return Err(TrainError::Data {
                path: image.clone(),
                reason: format!("features of {c} channels, the classifier reads {channels}"),
            });
        }
        let data = t.data();
        let mut features = vec![f16::ZERO; w * h * c];
        for ch in 0..c {
            for cell in 0..w * h {
                features[cell * c + ch] = f16::from_f32(data[ch * w * h + cell]);
            }
        }
        out.push(CropSample {
            features,
            targets: cell_targets(&labels, w, h, set.classes.len()),
        });
        step();
    }
    Ok(out)
}

/// The label at the pixel each cell of a `w x h` grid stands for (module docs);
/// labels outside `0..classes` become [`IGNORE`].
pub fn cell_targets(labels: &LabelImage, w: usize, h: usize, classes: usize) -> Vec<u16> {
    let (lw, lh) = labels.size();
    let at = |i: usize, n: usize, len: u32| {
        ((i as f64 * len as f64 / n as f64).round() as u32).min(len - 1)
    };
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let v = labels.get(at(x, w, lw), at(y, h, lh));
            out.push(if (v as usize) < classes { v } else { IGNORE });
        }
    }
    out
}
