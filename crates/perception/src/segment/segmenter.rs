//! [`Segmenter`]: a semantic segmentation model loaded from its spec, with its output
//! checked against the spec's layout and label count.

use semcell_core::RgbImage;

use super::{ScoreMap, SegmentError};
use crate::backend::{load_split, BackendOptions, Outputs, RunWidth, SplitModel, Tensor};
use crate::preprocess::prepare;
use crate::spec::{Layout, ResizeMode, SegmenterSpec, Task};
use crate::{Model, ResolvedModel};

/// A semantic segmentation model: an image in, per-cell class scores out.
pub struct Segmenter {
    model: Model,
    output: SegmenterSpec,
    /// The model cut in two at the spec's `split`, loaded for two lanes.
    split: Option<SplitModel>,
}

/// The class scores of one segmenter run: a `height x width` grid of `classes` scores.
#[derive(Debug, Clone)]
pub struct SegmenterOutput {
    tensor: Tensor,
    width: usize,
    height: usize,
    classes: usize,
    layout: Layout,
}

impl SegmenterOutput {
    /// The scores as a grid view.
    pub fn scores(&self) -> ScoreMap<'_> {
        let (d, w, h, c) = (self.tensor.data(), self.width, self.height, self.classes);
        let view = match self.layout {
            Layout::Nhwc => ScoreMap::nhwc(d, w, h, c),
            Layout::Nchw => ScoreMap::nchw(d, w, h, c),
        };
        // The shape was checked against the data when the output was built.
        view.expect("segmenter output shape checked in Segmenter::run_tensor")
    }
}

impl Segmenter {
    /// Loads a segmentation model (a spec with `task = "segment"` and a stretch resize).
    ///
    /// The budget of `options.threads` is shared by as many lanes
    /// ([`crate::backend::load_lanes`]): the crops of a frame are independent and run
    /// side by side ([`super::segment_detections`]), which uses the cores better than
    /// threads inside one small run.
    pub fn load(model: &ResolvedModel, options: &BackendOptions) -> Result<Self, SegmentError> {
        let bad = |message: String| SegmentError::Segmenter {
            path: model.spec_path.clone(),
            message,
        };
        if model.spec.task != Task::Segment {
            return Err(bad("this model is a detector, not a segmenter".into()));
        }
        if model.spec.input.resize != ResizeMode::Stretch {
            return Err(bad(
                "a segmenter must use `resize = \"stretch\"` (crops are stretched, Eq. 4.1-4.2)"
                    .into(),
            ));
        }
        let lanes = options.effective_threads();
        let mut seg = Self::from_model(Model::load_lanes(model, options, lanes)?)?;
        let cut = &seg.output.split;
        if lanes == 2 && !cut.is_empty() {
            let lane = BackendOptions {
                threads: 1,
                ..*options
            };
            let input = &model.spec.input;
            let split = load_split(&seg.model.path, cut, &input.name, &input.shape(), &lane)?;
            seg.split = Some(split);
        }
        Ok(seg)
    }

    /// The model in two parts, for an odd crop on two lanes (the spec's `split`, loaded
    /// when the budget is two threads).
    pub fn split(&self) -> Option<&SplitModel> {
        self.split.as_ref()
    }

    /// How many crops can be segmented at once (the lanes it was loaded with).
    pub fn lanes(&self) -> usize {
        self.model.backend.lanes()
    }

    /// Wraps a loaded model, checking that its declared output fits the spec's layout
    /// and label count.
    pub fn from_model(model: Model) -> Result<Self, SegmentError> {
        let output = model.spec.segmenter_or_default();
        let seg = Self {
            model,
            output,
            split: None,
        };
        let info = seg
            .model
            .backend
            .outputs()
            .iter()
            .find(|o| seg.output.output.is_empty() || o.name == seg.output.output)
            .cloned();
        if let Some(info) = info {
            let class_dim = match seg.output.layout {
                Layout::Nhwc => info.shape.get(3),
                Layout::Nchw => info.shape.get(1),
            };
            if info.shape.len() != 4 {
                return Err(seg.bad(format!(
                    "output {:?} has rank {}, expected 4 ({:?} layout)",
                    info.name,
                    info.shape.len(),
                    seg.output.layout
                )));
            }
            if let Some(Some(c)) = class_dim {
                if *c != seg.model.labels.len() {
                    return Err(seg.bad(format!(
                        "output {:?} has {c} classes but the label file has {}",
                        info.name,
                        seg.model.labels.len()
                    )));
                }
            }
        }
        Ok(seg)
    }

    /// Class names, index = output channel (0 is the background).
    pub fn labels(&self) -> &[String] {
        &self.model.labels
    }

    /// The loaded model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The fixed input size `(W_resized, H_resized)`.
    pub fn input_size(&self) -> (u32, u32) {
        (self.model.spec.input.width, self.model.spec.input.height)
    }

    /// True when the output holds logits (softmax not applied in the graph).
    pub fn outputs_logits(&self) -> bool {
        self.output.logits
    }

    /// Stretches `image` to the input size and normalises it (the spec's preprocessing).
    pub fn prepare(&self, image: &RgbImage) -> Tensor {
        prepare(image, &self.model.spec.input).0
    }

    /// Runs the model on a prepared tensor with the whole thread budget.
    pub fn run_tensor(&self, input: Tensor) -> Result<SegmenterOutput, SegmentError> {
        self.run_tensor_with(input, RunWidth::Budget)
    }

    /// Runs the model on a prepared tensor with `width`'s threads (a lane's share when
    /// crops run side by side, [`Segmenter::lanes`]).
    pub fn run_tensor_with(
        &self,
        input: Tensor,
        width: RunWidth,
    ) -> Result<SegmenterOutput, SegmentError> {
        self.output_of(self.model.backend.run_with(input, width)?)
    }

    /// The class scores in a run's outputs (the whole model's, or its split tail's).
    pub fn output_of(&self, mut outputs: Outputs) -> Result<SegmenterOutput, SegmentError> {
        let t = outputs
            .take_or_first(&self.output.output)
            .ok_or_else(|| self.bad(format!("no output {:?}", self.output.output)))?;
        let shape = t.shape().to_vec();
        let (h, w, c) = match (self.output.layout, shape.as_slice()) {
            (Layout::Nhwc, &[1, h, w, c]) => (h, w, c),
            (Layout::Nchw, &[1, c, h, w]) => (h, w, c),
            _ => {
                return Err(self.bad(format!(
                    "output has shape {shape:?}, expected {:?} [1, ...] of rank 4",
                    self.output.layout
                )))
            }
        };
        if c != self.labels().len() || w == 0 || h == 0 {
            return Err(self.bad(format!(
                "output has shape {shape:?}: {c} classes for {} labels",
                self.labels().len()
            )));
        }
        Ok(SegmenterOutput {
            tensor: t,
            width: w,
            height: h,
            classes: c,
            layout: self.output.layout,
        })
    }

    /// [`Segmenter::prepare`] then [`Segmenter::run_tensor`].
    pub fn run(&self, image: &RgbImage) -> Result<SegmenterOutput, SegmentError> {
        self.run_tensor(self.prepare(image))
    }

    fn bad(&self, message: String) -> SegmentError {
        SegmentError::Segmenter {
            path: self.model.path.clone(),
            message,
        }
    }
}
