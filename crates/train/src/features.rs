//! The frozen network's features, computed once per (augmented) image and kept in
//! memory as `f16`: for every level the classification and regression branch features
//! feeding the 1x1 predictions, the stem feature both branches read when their
//! convolutions are trained, or the stem's input when the stems are trained too
//! ([`crate::Depth`]), anchor-major (`[gh * gw, channels]`, row `gy * gw + gx`,
//! the output's row order).
//!
//! The features graph ([`HeadGraph::features_model`]) is written into the run folder
//! and run through semcell-perception's backend (ONNX Runtime when found, else tract),
//! on the tensor [`semcell_perception::prepare`] makes with the base model's input spec.

use std::path::Path;

use half::f16;
use semcell_core::RgbImage;
use semcell_perception::{backend, prepare, Backend, BackendOptions, InputSpec, Letterbox};

use crate::augment::ClassBox;
use crate::head_graph::HeadGraph;
use crate::{Depth, Result, TrainError};

/// One training or validation sample: features and its boxes in input pixels.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Index of the image in its set.
    pub image: usize,
    /// Augmented copy (0: the image as it is).
    pub copy: usize,
    /// Boxes `[x0, y0, x1, y1]` in input (letterboxed) pixels, with class indices.
    pub boxes: Vec<ClassBox>,
    /// The letterbox of the (augmented) image.
    pub letterbox: Letterbox,
    /// Per level its features (`[cls, reg]`, `[stem]` or `[stem input]`), each
    /// `anchors x channels` row-major.
    pub features: Vec<Vec<Vec<f16>>>,
}

/// Runs the features graph of a head.
pub struct FeatureExtractor {
    backend: Box<dyn Backend>,
    input: InputSpec,
    levels: Vec<(usize, usize)>,
    names: Vec<Vec<String>>,
}

impl FeatureExtractor {
    /// Writes the features graph of `head` for a run of `depth` to `path` and loads it.
    pub fn new(
        head: &HeadGraph,
        depth: Depth,
        input: &InputSpec,
        path: &Path,
        options: &BackendOptions,
    ) -> Result<Self> {
        let model = head.features_model(depth)?;
        let features = head.features(depth)?;
        let bytes = semcell_onnx::Model(model).to_bytes();
        semcell_io::atomic_write(path, |w| std::io::Write::write_all(w, &bytes))?;
        let backend = backend::load(path, &input.name, &input.shape(), options)?;
        Ok(Self {
            backend,
            input: input.clone(),
            levels: head
                .levels
                .iter()
                .zip(&features)
                .map(|(l, (_, channels))| (l.grid.0 * l.grid.1, *channels))
                .collect(),
            names: features
                .iter()
                .map(|(names, _)| names.iter().map(|s| s.to_string()).collect())
                .collect(),
        })
    }

    /// The backend in use (`tract` or `ort`).
    pub fn backend(&self) -> &dyn Backend {
        self.backend.as_ref()
    }

    /// Features of `img`, with `boxes` (original pixels) mapped into input pixels.
    pub fn sample(
        &self,
        img: &RgbImage,
        boxes: &[ClassBox],
        image: usize,
        copy: usize,
    ) -> Result<Sample> {
        let (raw, letterbox) = self.features_f32(img)?;
        let features = raw
            .into_iter()
            .map(|level| level.iter().map(|f| to_f16(f)).collect())
            .collect();
        Ok(Sample {
            image,
            copy,
            boxes: boxes
                .iter()
                .map(|&(b, c)| (to_input(&letterbox, b), c))
                .collect(),
            letterbox,
            features,
        })
    }

    /// The features of `img` in `f32`, per level anchor-major, and the letterbox (what
    /// [`FeatureExtractor::sample`] rounds to `f16`).
    pub fn features_f32(&self, img: &RgbImage) -> Result<(Vec<Vec<Vec<f32>>>, Letterbox)> {
        let (tensor, letterbox) = prepare(img, &self.input);
        let outputs = self.backend.run(tensor)?;
        let mut features = Vec::with_capacity(self.levels.len());
        for (l, &(anchors, channels)) in self.levels.iter().enumerate() {
            let mut level = Vec::with_capacity(self.names[l].len());
            for name in &self.names[l] {
                let t = outputs.get(name).ok_or_else(|| TrainError::Data {
                    path: "features graph".into(),
                    reason: format!("output {name:?} missing"),
                })?;
                if t.data().len() != anchors * channels {
                    return Err(TrainError::Data {
                        path: "features graph".into(),
                        reason: format!("output {name:?} has shape {:?}", t.shape()),
                    });
                }
                level.push(to_anchor_major(t.data(), channels, anchors));
            }
            features.push(level);
        }
        Ok((features, letterbox))
    }
}

fn to_f16(v: &[f32]) -> Vec<f16> {
    v.iter().map(|&x| f16::from_f32(x)).collect()
}

/// `[channels, anchors]` (NCHW without N) to `[anchors, channels]`.
fn to_anchor_major(data: &[f32], channels: usize, anchors: usize) -> Vec<f32> {
    let mut out = vec![0.0; data.len()];
    for c in 0..channels {
        for a in 0..anchors {
            out[a * channels + c] = data[c * anchors + a];
        }
    }
    out
}

/// The inverse of Eq. P.2: `x_in = left + x_orig * resized_width / orig_width`.
pub fn to_input(lb: &Letterbox, [x0, y0, x1, y1]: [f64; 4]) -> [f64; 4] {
    let sx = lb.resized_width as f64 / lb.orig_width as f64;
    let sy = lb.resized_height as f64 / lb.orig_height as f64;
    let (l, t) = (lb.left as f64, lb.top as f64);
    [l + x0 * sx, t + y0 * sy, l + x1 * sx, t + y1 * sy]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn input_boxes_invert_eq_p2() {
        let lb = Letterbox {
            orig_width: 640,
            orig_height: 480,
            resized_width: 416,
            resized_height: 312,
            left: 0,
            top: 0,
        };
        let b = to_input(&lb, [64.0, 48.0, 640.0, 480.0]);
        // 416 / 640 = 0.65 and 312 / 480 = 0.65: exact up to f64 rounding (1e-12).
        for (got, want) in b.iter().zip([41.6, 31.2, 416.0, 312.0]) {
            assert!((got - want).abs() < 1e-12, "{b:?}");
        }
        let (x, y) = lb.to_original(b[0] as f32, b[1] as f32);
        assert!((x - 64.0).abs() < 1e-4 && (y - 48.0).abs() < 1e-4);
        assert_eq!(
            to_anchor_major(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 2, 3),
            [1.0, 4.0, 2.0, 5.0, 3.0, 6.0]
        );
    }
}
