//! Finding the prediction head of a YOLOX ONNX export and cutting the network before it.
//!
//! YOLOX's head (Ge et al. 2021, "YOLOX: Exceeding YOLO Series in 2021", Sec. 2.1, the
//! decoupled head) ends, per stride, in three 1x1 convolutions: `reg_preds` (4 box
//! values) and `obj_preds` (1) on the regression branch's feature, `cls_preds` (C) on
//! the classification branch's. The export then computes
//! `Concat(reg, Sigmoid(obj), Sigmoid(cls))` on channels, `Reshape [1, 5 + C, -1]`,
//! `Concat` on the anchors, `Transpose [0, 2, 1]` into the `[1, N, 5 + C]` output the
//! `yolox` decoder reads. [`find_head`] walks that pattern back from the output; the
//! features graph ([`HeadGraph::features_model`]) is the network pruned to the two branch
//! features of every stride, to the stem feature both branches read when the branch
//! convolutions are trained too (`branch_graph`), or to the stem's input when the stems
//! are trained as well ([`Depth`]).

use std::path::{Path, PathBuf};

use semcell_onnx::edit::{initializer_f32, prune_to, read_model};
use semcell_onnx::proto::{GraphProto, ModelProto, NodeProto};
use semcell_onnx::GraphBuilder;

use crate::branch_graph::{find_branches, find_stem, Branches, Stem};
use crate::{Depth, Result, TrainError};

/// A 1x1 convolution's parameters: weight `[out][in]` row-major, bias `[out]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Conv1x1 {
    /// Output channels.
    pub out: usize,
    /// Input channels.
    pub inp: usize,
    /// `out * inp` weights, row `o` the input weights of output channel `o`.
    pub weight: Vec<f32>,
    /// `out` biases.
    pub bias: Vec<f32>,
}

/// One stride of the head.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadLevel {
    /// The stride in input pixels (8, 16, 32).
    pub stride: u32,
    /// Grid width and height (`input / stride`).
    pub grid: (usize, usize),
    /// Tensor feeding `cls_preds`.
    pub cls_feature: String,
    /// Tensor feeding `reg_preds` and `obj_preds`.
    pub reg_feature: String,
    /// Channels of both features.
    pub channels: usize,
    /// The pretrained `reg_preds`.
    pub reg: Conv1x1,
    /// The pretrained `obj_preds`.
    pub obj: Conv1x1,
    /// The pretrained `cls_preds` (the base model's classes).
    pub cls: Conv1x1,
    /// The branch convolutions before the features, or why they were not found (only
    /// needed when they are trained).
    pub branches: Result<Branches, String>,
    /// The 1x1 stem before the branches, or why it was not found (only needed when the
    /// stems are trained).
    pub stem: Result<Stem, String>,
}

/// The head of a base model and the model itself.
#[derive(Debug, Clone)]
pub struct HeadGraph {
    /// The base model file.
    pub path: PathBuf,
    /// The base model as read.
    pub model: ModelProto,
    /// Its levels, in the decoder's stride order (the output's row order).
    pub levels: Vec<HeadLevel>,
    /// Name of the image input.
    pub input: String,
    /// Input width and height.
    pub input_size: (u32, u32),
}

impl HeadGraph {
    /// Anchors (grid cells) over all levels: the output's `N`.
    pub fn anchors(&self) -> usize {
        self.levels.iter().map(|l| l.grid.0 * l.grid.1).sum()
    }

    /// The feature tensors in the order the features model outputs them, per level,
    /// with their channels: `[cls, reg]` when only the predictions are trained,
    /// `[stem]` when the branches are too, `[stem input]` when the stems are as well.
    pub fn features(&self, depth: Depth) -> Result<Vec<(Vec<&str>, usize)>> {
        self.levels
            .iter()
            .map(|l| {
                let refused = |what: &str, why: &str| {
                    self.no_head(format!(
                        "cannot train the {what} of stride {}: {why}",
                        l.stride
                    ))
                };
                let branches = || {
                    l.branches
                        .as_ref()
                        .map_err(|why| refused("branch convolutions", why))
                };
                match depth {
                    Depth::Head => Ok((
                        vec![l.cls_feature.as_str(), l.reg_feature.as_str()],
                        l.channels,
                    )),
                    Depth::Branches => Ok((vec![branches()?.stem.as_str()], l.channels)),
                    Depth::Stems => {
                        branches()?;
                        let stem = l.stem.as_ref().map_err(|why| refused("stem", why))?;
                        Ok((vec![stem.input.as_str()], stem.conv.inp))
                    }
                }
            })
            .collect()
    }

    /// The feature tensors per level ([`HeadGraph::features`] without the channels).
    pub fn feature_names(&self, depth: Depth) -> Result<Vec<Vec<&str>>> {
        Ok(self.features(depth)?.into_iter().map(|(n, _)| n).collect())
    }

    /// The channels of each level's cached features ([`HeadGraph::features`]).
    pub fn feature_channels(&self, depth: Depth) -> Result<Vec<usize>> {
        Ok(self.features(depth)?.into_iter().map(|(_, c)| c).collect())
    }

    /// The base network pruned to the features ([`HeadGraph::features`]), which are its
    /// outputs (`[1, channels, gh, gw]` each, in that order).
    pub fn features_model(&self, depth: Depth) -> Result<ModelProto> {
        let features = self.features(depth)?;
        let flat: Vec<&str> = features.iter().flat_map(|(n, _)| n).copied().collect();
        let mut graph = self.graph().clone();
        prune_to(&mut graph, &flat).map_err(|e| self.no_head(e.to_string()))?;
        let mut b = GraphBuilder::from_graph(graph);
        for (l, (names, channels)) in self.levels.iter().zip(&features) {
            let shape = [1, *channels as i64, l.grid.1 as i64, l.grid.0 as i64];
            for n in names {
                b.output(n, &shape);
            }
        }
        Ok(self.with_graph(b.into_graph()))
    }

    /// The base model with `graph` in place of its own (opset and IR kept).
    pub fn with_graph(&self, graph: GraphProto) -> ModelProto {
        ModelProto {
            graph: Some(graph),
            producer_name: Some("semcell-train".into()),
            producer_version: Some(env!("CARGO_PKG_VERSION").into()),
            ..self.model.clone()
        }
    }

    /// The base graph.
    pub fn graph(&self) -> &GraphProto {
        self.model.graph.as_ref().expect("read_model checked it")
    }

    fn no_head(&self, reason: impl Into<String>) -> TrainError {
        TrainError::NoHead {
            path: self.path.clone(),
            reason: reason.into(),
        }
    }
}

/// Reads `path` and finds its YOLOX head ending in the output `output`, with levels of
/// `strides` on an input of `input_size`.
pub fn find_head(
    path: &Path,
    output: &str,
    strides: &[u32],
    input_size: (u32, u32),
) -> Result<HeadGraph> {
    let bytes = std::fs::read(path).map_err(|e| TrainError::io(path, e))?;
    let no_head = |reason: String| TrainError::NoHead {
        path: path.to_path_buf(),
        reason,
    };
    let model = read_model(&bytes).map_err(|e| no_head(e.to_string()))?;
    let graph = model.graph.as_ref().expect("read_model checked it");
    let input = graph
        .input
        .iter()
        .filter_map(|i| i.name.clone())
        .find(|n| !graph.initializer.iter().any(|t| t.name.as_ref() == Some(n)))
        .ok_or_else(|| no_head("the graph has no input".into()))?;
    let walk = Walk { graph };
    let levels = walk.levels(output, strides, input_size).map_err(no_head)?;
    Ok(HeadGraph {
        path: path.to_path_buf(),
        model,
        levels,
        input,
        input_size,
    })
}

struct Walk<'a> {
    graph: &'a GraphProto,
}

impl Walk<'_> {
    fn producer(&self, tensor: &str, op: &str) -> Result<&NodeProto, String> {
        let node = self
            .graph
            .node
            .iter()
            .find(|n| n.output.iter().any(|o| o == tensor))
            .ok_or_else(|| format!("no node computes {tensor:?}"))?;
        match node.op_type.as_deref() {
            Some(t) if t == op => Ok(node),
            t => Err(format!(
                "{tensor:?} comes from {} where the YOLOX export has {op}",
                t.unwrap_or("?")
            )),
        }
    }

    fn conv(&self, tensor: &str) -> Result<(String, Conv1x1), String> {
        let node = self.producer(tensor, "Conv")?;
        let [x, w, b] = node.input.as_slice() else {
            return Err(format!("the Conv computing {tensor:?} has no bias"));
        };
        let (dims, weight) =
            initializer_f32(self.graph, w).ok_or_else(|| format!("{w:?} is no float weight"))?;
        let (_, bias) =
            initializer_f32(self.graph, b).ok_or_else(|| format!("{b:?} is no float bias"))?;
        let [out, inp, 1, 1] = dims[..] else {
            return Err(format!("{w:?} has shape {dims:?}, not a 1x1 convolution"));
        };
        if node
            .attribute
            .iter()
            .any(|a| a.name.as_deref() == Some("group") && a.i != Some(1))
        {
            return Err(format!("the Conv computing {tensor:?} is grouped"));
        }
        let (out, inp) = (out as usize, inp as usize);
        if weight.len() != out * inp || bias.len() != out {
            return Err(format!("{w:?} or {b:?} has the wrong number of values"));
        }
        Ok((
            x.clone(),
            Conv1x1 {
                out,
                inp,
                weight,
                bias,
            },
        ))
    }

    fn levels(
        &self,
        output: &str,
        strides: &[u32],
        (w, h): (u32, u32),
    ) -> Result<Vec<HeadLevel>, String> {
        let output = match output {
            "" => self
                .graph
                .output
                .first()
                .and_then(|o| o.name.clone())
                .unwrap_or_default(),
            o => o.to_string(),
        };
        let transpose = self.producer(&output, "Transpose")?;
        let concat = self.producer(&transpose.input[0], "Concat")?;
        if concat.input.len() != strides.len() {
            return Err(format!(
                "{} levels concatenated, the spec has {} strides",
                concat.input.len(),
                strides.len()
            ));
        }
        let mut levels = Vec::new();
        for (flat, &stride) in concat.input.iter().zip(strides) {
            let reshape = self.producer(flat, "Reshape")?;
            let cat = self.producer(&reshape.input[0], "Concat")?;
            let [reg, obj, cls] = cat.input.as_slice() else {
                return Err(format!(
                    "{:?} does not join reg, obj and cls",
                    cat.output[0]
                ));
            };
            let (reg_feature, reg) = self.conv(reg)?;
            let (obj_in, obj) = self.conv(&self.producer(obj, "Sigmoid")?.input[0])?;
            let (cls_feature, cls) = self.conv(&self.producer(cls, "Sigmoid")?.input[0])?;
            if obj_in != reg_feature || reg.out != 4 || obj.out != 1 {
                return Err("reg_preds (4) and obj_preds (1) do not share a feature".into());
            }
            if reg.inp != cls.inp {
                return Err("the cls and reg features differ in channels".into());
            }
            let branches = find_branches(self.graph, &cls_feature, &reg_feature);
            let stem = match &branches {
                Ok(b) => find_stem(self.graph, &b.stem).and_then(|s| {
                    if s.conv.out == reg.inp {
                        Ok(s)
                    } else {
                        Err(format!(
                            "the stem gives {} channels, the branches read {}",
                            s.conv.out, reg.inp
                        ))
                    }
                }),
                Err(why) => Err(why.clone()),
            };
            levels.push(HeadLevel {
                branches,
                stem,
                stride,
                grid: (w.div_ceil(stride) as usize, h.div_ceil(stride) as usize),
                cls_feature,
                reg_feature,
                channels: reg.inp,
                reg,
                obj,
                cls,
            });
        }
        Ok(levels)
    }
}
