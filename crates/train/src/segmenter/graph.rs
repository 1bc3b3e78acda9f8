//! Finding a segmenter's classifier, the last 1x1 convolution before its output, and
//! writing the model back with a new one.
//!
//! DeepLabV3 (Chen et al. 2017, "Rethinking Atrous Convolution", Sec. 3.3) ends in a
//! 1x1 convolution from the ASPP projection's features to one logit per class
//! (`logits/semantic` in the TF Hub export), then a bilinear `Resize` to the input size
//! and, in the NHWC export, a `Transpose`. [`Classifier::find`] walks that back from the
//! spec's output through `Resize`/`Upsample`/`Transpose`/`Softmax` to the convolution.

use std::path::{Path, PathBuf};

use semcell_onnx::edit::{float_tensor, initializer_f32, prune_to, read_model};
use semcell_onnx::proto::{ModelProto, DATA_TYPE_FLOAT};

use crate::{Result, TrainError};

/// The base model's classifier and the model itself.
#[derive(Debug, Clone)]
pub struct Classifier {
    /// The base model file.
    pub path: PathBuf,
    /// The base model as read.
    pub model: ModelProto,
    /// The tensor the classifier reads (`[1, channels, h, w]`).
    pub feature: String,
    /// Its weight initializer (`[classes, channels, 1, 1]`).
    pub weight: String,
    /// Its bias initializer (`[classes]`).
    pub bias: String,
    /// Feature channels.
    pub channels: usize,
    /// The pretrained weights, `[classes][channels]` row-major, and biases.
    pub pretrained: (Vec<f32>, Vec<f32>),
    /// The graph's output.
    pub output: String,
}

impl Classifier {
    /// Reads `path` and finds the 1x1 convolution that `output` (empty: the graph's
    /// first output) comes from.
    pub fn find(path: &Path, output: &str) -> Result<Self> {
        let no_head = |reason: String| TrainError::NoHead {
            path: path.to_path_buf(),
            reason,
        };
        let bytes = std::fs::read(path).map_err(|e| TrainError::io(path, e))?;
        let model = read_model(&bytes).map_err(|e| no_head(e.to_string()))?;
        let graph = model
            .graph
            .as_ref()
            .ok_or_else(|| no_head("no graph".into()))?;
        let output = match output {
            "" => graph
                .output
                .first()
                .and_then(|o| o.name.clone())
                .ok_or_else(|| no_head("the graph has no output".into()))?,
            o => o.to_string(),
        };
        let producer = |t: &str| graph.node.iter().find(|n| n.output.iter().any(|o| o == t));
        let mut tensor = output.clone();
        let conv = loop {
            let node =
                producer(&tensor).ok_or_else(|| no_head(format!("no node computes {tensor:?}")))?;
            match node.op_type.as_deref() {
                Some("Conv") => break node,
                Some("Resize" | "Upsample" | "Transpose" | "Softmax" | "Identity") => {
                    tensor = node.input[0].clone();
                }
                other => {
                    return Err(no_head(format!(
                        "{tensor:?} comes from {other:?}, not from a convolution through resizes and transposes"
                    )))
                }
            }
        };
        let [feature, weight, bias] = match conv.input.as_slice() {
            [f, w, b] => [f.clone(), w.clone(), b.clone()],
            _ => return Err(no_head("the last convolution has no bias".into())),
        };
        let (dims, w) = initializer_f32(graph, &weight)
            .ok_or_else(|| no_head(format!("weight {weight:?} is not a float initializer")))?;
        let (_, b) = initializer_f32(graph, &bias)
            .ok_or_else(|| no_head(format!("bias {bias:?} is not a float initializer")))?;
        let [classes, channels, 1, 1] = dims[..] else {
            return Err(no_head(format!(
                "the last convolution's weight has shape {dims:?}, not [classes, channels, 1, 1]"
            )));
        };
        if b.len() != classes as usize {
            return Err(no_head(format!(
                "bias of {} for {classes} classes",
                b.len()
            )));
        }
        Ok(Self {
            path: path.to_path_buf(),
            feature,
            weight,
            bias,
            channels: channels as usize,
            pretrained: (w, b),
            output,
            model,
        })
    }

    /// The network pruned to the classifier's input feature (its only output).
    pub fn features_model(&self) -> Result<ModelProto> {
        let mut model = self.model.clone();
        let graph = model.graph.as_mut().expect("read_model checked the graph");
        prune_to(graph, &[&self.feature]).map_err(|e| TrainError::NoHead {
            path: self.path.clone(),
            reason: e.to_string(),
        })?;
        graph.output = vec![float_tensor(&self.feature)];
        Ok(model)
    }

    /// The base model with the classifier's weights replaced by `weight`
    /// (`[classes][channels]`) and `bias`, and the output's class dimension (the last
    /// one in NHWC, else the second) declared as `classes`.
    pub fn with_classifier(&self, weight: &[f32], bias: &[f32], nhwc: bool) -> ModelProto {
        let classes = bias.len();
        let mut model = self.model.clone();
        let graph = model.graph.as_mut().expect("read_model checked the graph");
        for t in &mut graph.initializer {
            let (data, dims) = match t.name.as_deref() {
                Some(n) if n == self.weight => {
                    (weight, vec![classes as i64, self.channels as i64, 1, 1])
                }
                Some(n) if n == self.bias => (bias, vec![classes as i64]),
                _ => continue,
            };
            t.dims = dims;
            t.data_type = Some(DATA_TYPE_FLOAT);
            t.float_data.clear();
            t.raw_data = Some(data.iter().flat_map(|v| v.to_le_bytes()).collect());
        }
        for o in graph
            .output
            .iter_mut()
            .filter(|o| o.name.as_deref() == Some(self.output.as_str()))
        {
            let dims = o
                .r#type
                .as_mut()
                .and_then(|t| t.tensor_type.as_mut())
                .and_then(|t| t.shape.as_mut())
                .map(|s| &mut s.dim);
            if let Some(dims) = dims.filter(|d| d.len() == 4) {
                let k = if nhwc { 3 } else { 1 };
                dims[k].dim_value = Some(classes as i64);
                dims[k].dim_param = None;
            }
        }
        // Shape hints of inner tensors would still say the old class count.
        graph.value_info.clear();
        model
    }
}
