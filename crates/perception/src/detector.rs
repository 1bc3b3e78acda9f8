//! [`Detector`]: a model spec, a loaded backend and a decoder, from an RGB image to
//! detections in original image pixels, timing each stage.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use semcell_core::{Detection, RgbImage};

use crate::backend::{self, Backend, BackendOptions, Tensor, TensorInfo};
use crate::decode::{Candidate, DecodeContext, DecoderSpec};
use crate::labels::read_labels;
use crate::model_dirs::ResolvedModel;
use crate::nms::nms;
use crate::preprocess::{prepare, Letterbox};
use crate::spec::{InputSpec, ModelSpec, Task, Thresholds};
use crate::PerceptionError;

/// Wall time of each stage of one detection.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct StageTimings {
    /// Resize, normalise, layout.
    pub preprocess: Duration,
    /// The backend's run.
    pub inference: Duration,
    /// Decoding the outputs into candidates.
    pub decode: Duration,
    /// Non-maximum suppression and mapping boxes back to the image.
    pub nms: Duration,
}

impl StageTimings {
    /// Sum of the stages.
    pub fn total(&self) -> Duration {
        self.preprocess + self.inference + self.decode + self.nms
    }
}

/// Detections of one image with the time each stage took.
#[derive(Debug, Clone, Default)]
pub struct Detections {
    /// Detections by decreasing score, boxes in original pixels (clamped to the image).
    pub detections: Vec<Detection>,
    /// Per-stage wall time.
    pub timings: StageTimings,
}

/// A loaded model with its labels, checked against its spec.
pub struct Model {
    /// The spec.
    pub spec: ModelSpec,
    /// The model file.
    pub path: PathBuf,
    /// Class names, index = class index of the model's output.
    pub labels: Vec<String>,
    /// The loaded runtime.
    pub backend: Box<dyn Backend>,
}

impl Model {
    /// Loads `model` into the backend `options`: checks the file is ONNX, its input
    /// matches the spec, the spec's outputs exist and (detectors) the label count equals
    /// the model's class dimension.
    pub fn load(model: &ResolvedModel, options: &BackendOptions) -> Result<Self, PerceptionError> {
        Self::load_lanes(model, options, 1)
    }

    /// [`Model::load`] for `lanes` concurrent runs sharing `options.threads`
    /// ([`backend::load_lanes`]).
    pub fn load_lanes(
        model: &ResolvedModel,
        options: &BackendOptions,
        lanes: usize,
    ) -> Result<Self, PerceptionError> {
        let spec = &model.spec;
        if !model.model_present() {
            let hint = if spec.fetch.is_some() {
                format!(" (run `semcell models fetch {}`)", model.name)
            } else {
                String::new()
            };
            return Err(PerceptionError::MissingModelFile {
                path: model.model_path.clone(),
                spec: model.spec_path.clone(),
                hint,
            });
        }
        let labels_path = model
            .labels_path
            .clone()
            .ok_or_else(|| PerceptionError::Spec {
                path: model.spec_path.clone(),
                message: format!("label file {:?} not found on the models path", spec.labels),
            })?;
        let labels = read_labels(&labels_path)?;
        let path = model.model_path.clone();
        let backend =
            backend::load_lanes(&path, &spec.input.name, &spec.input.shape(), options, lanes)?;
        if let Some(decoder) = &spec.decoder {
            let outputs = output_shapes(&path, backend.as_ref())?;
            let classes =
                decoder.check_outputs(&path, &outputs, spec.input.width, spec.input.height)?;
            check_label_count(&labels_path, &path, labels.len(), classes)?;
        }
        if let Some(seg) = &spec.segmenter {
            if !seg.output.is_empty() && !backend.outputs().iter().any(|o| o.name == seg.output) {
                return Err(PerceptionError::MissingOutput {
                    path,
                    name: seg.output.clone(),
                    available: backend.outputs().iter().map(|o| o.name.clone()).collect(),
                });
            }
        }
        Ok(Self {
            spec: spec.clone(),
            path,
            labels,
            backend,
        })
    }
}

/// The outputs with every dimension known: the declared shapes, or, when the model
/// leaves some open (ONNX Runtime reports dynamic axes), those of one run on zeros.
fn output_shapes(path: &Path, backend: &dyn Backend) -> Result<Vec<TensorInfo>, PerceptionError> {
    let declared = backend.outputs();
    if declared.iter().all(|o| o.fixed_shape().is_some()) {
        return Ok(declared.to_vec());
    }
    let shape: Vec<usize> = backend
        .input()
        .shape
        .iter()
        .map(|d| d.unwrap_or(1))
        .collect();
    let len = shape.iter().product();
    let outputs = backend.run(Tensor::from_parts(shape, vec![0.0; len]))?;
    tracing::debug!(?path, "output shapes from a dry run");
    Ok(outputs
        .iter()
        .map(|(name, t)| TensorInfo {
            name: name.to_string(),
            shape: t.shape().iter().map(|&d| Some(d)).collect(),
        })
        .collect())
}

fn check_label_count(
    labels: &Path,
    model: &Path,
    got: usize,
    expected: usize,
) -> Result<(), PerceptionError> {
    if got != expected {
        return Err(PerceptionError::LabelCount {
            labels: labels.to_path_buf(),
            model: model.to_path_buf(),
            expected,
            got,
        });
    }
    Ok(())
}

/// Decoded candidates to detections, as [`Detector::detect`] finishes: NMS with
/// `thresholds`, boxes to original pixels (Eq. P.2), clamped; empty boxes dropped.
/// For code that computes a detector's outputs another way (a head being trained).
pub fn to_detections(
    candidates: &[Candidate],
    thresholds: &Thresholds,
    labels: &[String],
    letterbox: &Letterbox,
) -> Vec<Detection> {
    let t = thresholds;
    nms(candidates, t.nms_iou, t.class_agnostic, t.max_detections)
        .into_iter()
        .map(|c| Detection {
            class_index: c.class_index,
            label: labels.get(c.class_index).cloned().unwrap_or_default(),
            score: c.score,
            bbox: letterbox.box_to_original(&c.bbox),
        })
        .filter(|d| d.bbox.area() > 0.0)
        .collect()
}

/// An object detector: preprocessing, inference, decoding, NMS.
pub struct Detector {
    model: Model,
    decoder: DecoderSpec,
    /// Thresholds in use (the spec's unless changed).
    pub thresholds: Thresholds,
}

impl Detector {
    /// Loads a detector (see [`Model::load`] for the checks).
    pub fn load(model: &ResolvedModel, options: &BackendOptions) -> Result<Self, PerceptionError> {
        if model.spec.task != Task::Detect {
            return Err(PerceptionError::Spec {
                path: model.spec_path.clone(),
                message: "this model is a segmenter, not a detector".into(),
            });
        }
        let model = Model::load(model, options)?;
        let decoder = model
            .spec
            .decoder
            .clone()
            .ok_or_else(|| PerceptionError::Spec {
                path: model.path.clone(),
                message: "a detector needs a [decoder] table".into(),
            })?;
        let thresholds = model.spec.thresholds;
        Ok(Self {
            model,
            decoder,
            thresholds,
        })
    }

    /// The loaded model (spec, labels, backend).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Class names.
    pub fn labels(&self) -> &[String] {
        &self.model.labels
    }

    /// The input spec.
    pub fn input(&self) -> &InputSpec {
        &self.model.spec.input
    }

    /// Detects objects in `image`.
    pub fn detect(&self, image: &RgbImage) -> Result<Detections, PerceptionError> {
        if image.width() == 0 || image.height() == 0 {
            return Err(PerceptionError::InvalidInput("empty image".into()));
        }
        let t0 = Instant::now();
        let (tensor, letterbox) = prepare(image, self.input());
        let t1 = Instant::now();
        let outputs = self.model.backend.run(tensor)?;
        let t2 = Instant::now();
        let ctx = DecodeContext {
            input_width: self.input().width,
            input_height: self.input().height,
            score_threshold: self.thresholds.score,
        };
        let candidates = self
            .decoder
            .decode(&outputs, &ctx)
            .map_err(|e| self.with_path(e))?;
        let t3 = Instant::now();
        let detections = self.finish(&candidates, &letterbox);
        let t4 = Instant::now();
        tracing::debug!(
            n = detections.len(),
            candidates = candidates.len(),
            "detected"
        );
        Ok(Detections {
            detections,
            timings: StageTimings {
                preprocess: t1 - t0,
                inference: t2 - t1,
                decode: t3 - t2,
                nms: t4 - t3,
            },
        })
    }

    /// NMS, then boxes to original pixels (Eq. P.2), clamped; empty boxes dropped.
    fn finish(&self, candidates: &[Candidate], letterbox: &Letterbox) -> Vec<Detection> {
        to_detections(candidates, &self.thresholds, self.labels(), letterbox)
    }

    fn with_path(&self, e: PerceptionError) -> PerceptionError {
        match e {
            PerceptionError::OutputShape {
                output,
                shape,
                expected,
                ..
            } => PerceptionError::OutputShape {
                path: self.model.path.clone(),
                output,
                shape,
                expected,
            },
            PerceptionError::MissingOutput {
                name, available, ..
            } => PerceptionError::MissingOutput {
                path: self.model.path.clone(),
                name,
                available,
            },
            other => other,
        }
    }
}
