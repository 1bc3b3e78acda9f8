//! Output decoders: from a detector's raw output tensors to scored, classed boxes in
//! input-tensor pixels (before NMS). One module per family; [`DecoderSpec`] is the
//! `[decoder]` table of a model spec and selects one.
//!
//! Every decoder keeps, per anchor or grid cell, the best class only (ultralytics'
//! `multi_label=False`), with the family's score formula, and emits candidates in the
//! order of the output tensor (NMS breaks score ties by that order).

mod darknet;
mod fastestdet;
mod gfl;
mod ultralytics;
mod yolo_fastestv2;
mod yolox;

use std::path::Path;

use semcell_core::BBox;
use serde::{Deserialize, Serialize};

use crate::backend::{Outputs, TensorInfo};
use crate::PerceptionError;

/// A decoded box before NMS.
///
/// # Coordinate system
/// Input-tensor pixels (continuous, `[x0, x1)`), before undoing the letterbox.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Box in input pixels.
    pub bbox: BBox,
    /// Class index into the model's labels.
    pub class_index: usize,
    /// Score in `[0, 1]`.
    pub score: f32,
}

/// One Darknet `[yolo]` head: its output and which anchors it uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DarknetHead {
    /// Output tensor name, `[1, A * (5 + classes), grid_h, grid_w]`.
    pub output: String,
    /// Indices into the decoder's `anchors` (the cfg's `mask`).
    pub mask: Vec<usize>,
    /// This head's `scale_x_y` when it differs from the decoder's (YOLOv4: 1.2, 1.1, 1.05).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale_x_y: Option<f32>,
    /// Darknet's `new_coords=1` (scaled YOLOv4): the head's input is already logistic;
    /// `x = (tx * sxy - (sxy - 1) / 2 + gx) / grid_w`, `w = 4 tw^2 * anchor_w`, score =
    /// objectness x class without a sigmoid.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub new_coords: bool,
}

fn strides_8_16_32() -> Vec<u32> {
    vec![8, 16, 32]
}

fn one() -> f32 {
    1.0
}

fn half() -> f32 {
    0.5
}

fn seven() -> usize {
    7
}

/// The `[decoder]` table of a detector spec: which family and its parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DecoderSpec {
    /// ultralytics YOLOv8/v11/v12 exports: `[1, 4 + classes, N]`, rows `cx, cy, w, h`
    /// in input pixels, then class scores (already sigmoid); score = best class score.
    Ultralytics {
        /// Output name; empty = the first output.
        #[serde(default)]
        output: String,
    },
    /// YOLOX: `[1, N, 5 + classes]`, rows over the grids of `strides` (row-major),
    /// `cx = (o0 + gx) * s`, `w = exp(o2) * s`; score = objectness x class score.
    Yolox {
        /// Output name; empty = the first output.
        #[serde(default)]
        output: String,
        /// Strides of the grids, in output row order.
        #[serde(default = "strides_8_16_32")]
        strides: Vec<u32>,
    },
    /// Darknet `[yolo]` heads (Yolo-Fastest, YOLOv3/v4-tiny): raw logits,
    /// `x = (sigmoid(tx) * sxy - (sxy - 1) / 2 + gx) / grid_w`, `w = exp(tw) * anchor_w`;
    /// score = sigmoid(objectness) x sigmoid(class).
    Darknet {
        /// The heads.
        heads: Vec<DarknetHead>,
        /// All anchors `[w, h]` in input pixels (the cfg's `anchors`).
        anchors: Vec<[f32; 2]>,
        /// The cfg's `scale_x_y`.
        #[serde(default = "one")]
        scale_x_y: f32,
    },
    /// FastestDet: `[1, 5 + classes, grid_h, grid_w]`, one level; objectness (sigmoid),
    /// offsets (tanh), size as image fractions (sigmoid), classes (softmax);
    /// score = obj^0.6 x class^0.4.
    FastestDet {
        /// Output name; empty = the first output.
        #[serde(default)]
        output: String,
    },
    /// Yolo-FastestV2: `[N, 4A + A + classes]` over the grids of `strides`; boxes and
    /// objectness already sigmoid, classes softmax shared by the anchors;
    /// `xy = (2 s - 0.5 + g) * stride`, `wh = (2 s)^2 * anchor`; score = obj x class.
    YoloFastestV2 {
        /// Output name; empty = the first output.
        #[serde(default)]
        output: String,
        /// Strides of the grids, in output row order.
        strides: Vec<u32>,
        /// Anchors `[w, h]` (input pixels) per stride.
        anchors: Vec<Vec<[f32; 2]>>,
    },
    /// Generalized Focal Loss heads (NanoDet, PicoDet): per stride, class scores
    /// `[cells, classes]` (sigmoid) and side distances `[cells, 4 (reg_max + 1)]`
    /// (softmax over bins, expectation, times the stride) from the cell centre
    /// `(g + center_offset) * stride`. Outputs are paired by shape, not by name.
    Gfl {
        /// Strides, one per level; grids are `ceil(size / stride)`.
        #[serde(default = "strides_8_16_32")]
        strides: Vec<u32>,
        /// Largest bin index (bins per side = reg_max + 1).
        #[serde(default = "seven")]
        reg_max: usize,
        /// Cell-centre offset in cells.
        #[serde(default = "half")]
        center_offset: f32,
    },
}

/// Input size and score threshold, the context every decoder needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DecodeContext {
    /// Input tensor width in pixels.
    pub input_width: u32,
    /// Input tensor height in pixels.
    pub input_height: u32,
    /// Keep candidates with score strictly above this.
    pub score_threshold: f32,
}

impl DecoderSpec {
    /// Decodes one run's outputs into candidates above the score threshold.
    pub fn decode(
        &self,
        outputs: &Outputs,
        ctx: &DecodeContext,
    ) -> Result<Vec<Candidate>, PerceptionError> {
        match self {
            Self::Ultralytics { output } => ultralytics::decode(output, outputs, ctx),
            Self::Yolox { output, strides } => yolox::decode(output, strides, outputs, ctx),
            Self::Darknet {
                heads,
                anchors,
                scale_x_y,
            } => darknet::decode(heads, anchors, *scale_x_y, outputs, ctx),
            Self::FastestDet { output } => fastestdet::decode(output, outputs, ctx),
            Self::YoloFastestV2 {
                output,
                strides,
                anchors,
            } => yolo_fastestv2::decode(output, strides, anchors, outputs, ctx),
            Self::Gfl {
                strides,
                reg_max,
                center_offset,
            } => gfl::decode(strides, *reg_max, *center_offset, outputs, ctx),
        }
    }

    /// The output names this decoder reads (empty names mean "the first output").
    pub fn output_names(&self) -> Vec<&str> {
        match self {
            Self::Ultralytics { output }
            | Self::Yolox { output, .. }
            | Self::FastestDet { output }
            | Self::YoloFastestV2 { output, .. } => vec![output.as_str()],
            Self::Darknet { heads, .. } => heads.iter().map(|h| h.output.as_str()).collect(),
            Self::Gfl { .. } => Vec::new(),
        }
    }

    /// Checks the model's outputs against this decoder (named outputs exist, shapes
    /// fit) and returns the number of classes the model predicts.
    pub fn check_outputs(
        &self,
        model: &Path,
        outputs: &[TensorInfo],
        input_width: u32,
        input_height: u32,
    ) -> Result<usize, PerceptionError> {
        let available = || outputs.iter().map(|o| o.name.clone()).collect::<Vec<_>>();
        for name in self.output_names() {
            if !name.is_empty() && !outputs.iter().any(|o| o.name == name) {
                return Err(PerceptionError::MissingOutput {
                    path: model.to_path_buf(),
                    name: name.to_string(),
                    available: available(),
                });
            }
        }
        let shapes: Vec<(String, Vec<usize>)> = outputs
            .iter()
            .map(|o| {
                (
                    o.name.clone(),
                    o.shape.iter().map(|d| d.unwrap_or(0)).collect(),
                )
            })
            .collect();
        let ctx = DecodeContext {
            input_width,
            input_height,
            score_threshold: 1.0,
        };
        // Decode an all-zero output of the declared shapes: this runs every shape check
        // of the decoder without a real inference and yields the class count.
        let zeros = Outputs::new(
            shapes
                .iter()
                .map(|(n, s)| {
                    let len = s.iter().product();
                    (
                        n.clone(),
                        crate::backend::Tensor::from_parts(s.clone(), vec![0.0; len]),
                    )
                })
                .collect(),
        );
        self.decode(&zeros, &ctx).map_err(|e| match e {
            PerceptionError::OutputShape {
                output,
                shape,
                expected,
                ..
            } => PerceptionError::OutputShape {
                path: model.to_path_buf(),
                output,
                shape,
                expected,
            },
            other => other,
        })?;
        self.class_count(&zeros)
    }

    /// The class count implied by the outputs' shapes.
    fn class_count(&self, outputs: &Outputs) -> Result<usize, PerceptionError> {
        match self {
            Self::Ultralytics { output } => ultralytics::class_count(output, outputs),
            Self::Yolox { output, .. } => yolox::class_count(output, outputs),
            Self::Darknet { heads, .. } => darknet::class_count(heads, outputs),
            Self::FastestDet { output } => fastestdet::class_count(output, outputs),
            Self::YoloFastestV2 {
                output, anchors, ..
            } => yolo_fastestv2::class_count(output, anchors, outputs),
            Self::Gfl {
                strides, reg_max, ..
            } => gfl::class_count(strides, *reg_max, outputs),
        }
    }
}

/// The output `name` (or the first), or a shape error naming what is missing.
pub(crate) fn output<'a>(
    outputs: &'a Outputs,
    name: &str,
) -> Result<&'a crate::backend::Tensor, PerceptionError> {
    outputs
        .get_or_first(name)
        .ok_or_else(|| PerceptionError::MissingOutput {
            path: Default::default(),
            name: name.to_string(),
            available: outputs.iter().map(|(n, _)| n.to_string()).collect(),
        })
}

/// A shape error for output `name` (the model path is filled in by the caller).
pub(crate) fn shape_error(
    name: &str,
    shape: &[usize],
    expected: impl Into<String>,
) -> PerceptionError {
    PerceptionError::OutputShape {
        path: Default::default(),
        output: name.to_string(),
        shape: shape.to_vec(),
        expected: expected.into(),
    }
}

/// Index and value of the largest element (the first on ties, as `numpy.argmax`).
#[inline]
pub(crate) fn argmax(values: impl IntoIterator<Item = f32>) -> (usize, f32) {
    let mut best = (0, f32::NEG_INFINITY);
    for (i, v) in values.into_iter().enumerate() {
        if v > best.1 {
            best = (i, v);
        }
    }
    best
}

/// The logistic function.
#[inline]
pub(crate) fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + (-x).exp())
}

/// Grid size along one axis for a stride: `ceil(size / stride)`.
#[inline]
pub(crate) fn grid(size: u32, stride: u32) -> usize {
    size.div_ceil(stride) as usize
}
