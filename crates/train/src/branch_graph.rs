//! The branch convolutions of a YOLOX head, found in its ONNX export.
//!
//! Per stride, YOLOX's decoupled head (Ge et al. 2021, Sec. 2.1; `yolo_head.py`) runs a
//! 1x1 `stem`, then two branches of the same shape: `cls_convs` and `reg_convs`, each
//! two blocks of a depthwise 3x3 convolution and a 1x1 convolution (YOLOX-nano's
//! `DWConv`; BatchNorm folded into the convolutions' bias by the export), each followed
//! by SiLU, exported as `Mul(x, Sigmoid(x))`. [`find_branches`] walks that back from
//! the two features the 1x1 predictions read and requires both branches to start from
//! one tensor, the stem's output: the feature cached when the branches are trained.
//! [`find_stem`] goes one step further back, to the stem (`BaseConv` 1x1 with its
//! folded BatchNorm and SiLU) and its input, the feature pyramid's output of the
//! stride: the feature cached when the stems are trained too.

use semcell_onnx::edit::initializer_f32;
use semcell_onnx::proto::{GraphProto, NodeProto};

use crate::head_graph::Conv1x1;

/// Blocks per branch in YOLOX (`num_convs` is 2 for every size).
pub const BLOCKS: usize = 2;

/// A depthwise 3x3 convolution: weight `[channels][9]` (ONNX's `[C, 1, 3, 3]`), bias.
#[derive(Debug, Clone, PartialEq)]
pub struct Depthwise3 {
    /// Channels (in = out = groups).
    pub channels: usize,
    /// `channels * 9` weights, tap `3 ky + kx` of channel `c` at `9 c + 3 ky + kx`.
    pub weight: Vec<f32>,
    /// `channels` biases.
    pub bias: Vec<f32>,
}

/// One block: `SiLU(pw(SiLU(dw(x))))`.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// The depthwise 3x3 convolution.
    pub dw: Depthwise3,
    /// The 1x1 convolution after it.
    pub pw: Conv1x1,
}

/// The two branches of one stride.
#[derive(Debug, Clone, PartialEq)]
pub struct Branches {
    /// The stem's output, which both branches read.
    pub stem: String,
    /// `cls_convs`, input to output.
    pub cls: Vec<Block>,
    /// `reg_convs`, input to output.
    pub reg: Vec<Block>,
}

/// The 1x1 stem of one stride: `SiLU(Conv1x1(input))`.
#[derive(Debug, Clone, PartialEq)]
pub struct Stem {
    /// The stem's input (the feature pyramid's output).
    pub input: String,
    /// Its 1x1 convolution.
    pub conv: Conv1x1,
}

fn producer<'a>(g: &'a GraphProto, tensor: &str) -> Result<&'a NodeProto, String> {
    g.node
        .iter()
        .find(|n| n.output.iter().any(|o| o == tensor))
        .ok_or_else(|| format!("no node computes {tensor:?}"))
}

fn attr_i(n: &NodeProto, name: &str) -> Option<i64> {
    n.attribute
        .iter()
        .find(|a| a.name.as_deref() == Some(name))
        .and_then(|a| a.i)
}

fn attr_ints(n: &NodeProto, name: &str) -> Option<Vec<i64>> {
    n.attribute
        .iter()
        .find(|a| a.name.as_deref() == Some(name))
        .map(|a| a.ints.clone())
}

/// `t = Mul(c, Sigmoid(c))` with `c` a Conv: that Conv.
fn silu_conv<'a>(g: &'a GraphProto, t: &str) -> Result<&'a NodeProto, String> {
    let mul = producer(g, t)?;
    let not_silu = || format!("{t:?} is not SiLU(Conv(x)) (Mul(x, Sigmoid(x)))");
    if mul.op_type.as_deref() != Some("Mul") || mul.input.len() != 2 {
        return Err(not_silu());
    }
    for (a, b) in [(0, 1), (1, 0)] {
        let sig = producer(g, &mul.input[b])?;
        if sig.op_type.as_deref() == Some("Sigmoid") && sig.input.first() == Some(&mul.input[a]) {
            let conv = producer(g, &mul.input[a])?;
            if conv.op_type.as_deref() == Some("Conv") && conv.input.len() == 3 {
                return Ok(conv);
            }
        }
    }
    Err(not_silu())
}

/// A convolution's weight shape, weights and bias.
type ConvWeights = (Vec<i64>, Vec<f32>, Vec<f32>);

fn weights(g: &GraphProto, conv: &NodeProto) -> Result<ConvWeights, String> {
    let (w, b) = (&conv.input[1], &conv.input[2]);
    let (dims, weight) =
        initializer_f32(g, w).ok_or_else(|| format!("{w:?} is no float weight"))?;
    let (_, bias) = initializer_f32(g, b).ok_or_else(|| format!("{b:?} is no float bias"))?;
    Ok((dims, weight, bias))
}

/// A 1x1 convolution with bias, group 1, stride 1 and no padding: its weights.
fn conv1x1(g: &GraphProto, conv: &NodeProto, what: &str) -> Result<Conv1x1, String> {
    let (dims, weight, bias) = weights(g, conv)?;
    let [out, inp, 1, 1] = dims[..] else {
        return Err(format!("the Conv before {what:?} is not 1x1 ({dims:?})"));
    };
    let plain = attr_ints(conv, "strides").is_none_or(|s| s.iter().all(|&v| v == 1))
        && attr_ints(conv, "pads").is_none_or(|s| s.iter().all(|&v| v == 0));
    if attr_i(conv, "group").unwrap_or(1) != 1 || !plain {
        return Err(format!(
            "the 1x1 Conv before {what:?} is grouped, strided or padded"
        ));
    }
    let (out, inp) = (out as usize, inp as usize);
    if weight.len() != out * inp || bias.len() != out {
        return Err(format!(
            "the Conv before {what:?} has weights of the wrong size"
        ));
    }
    Ok(Conv1x1 {
        out,
        inp,
        weight,
        bias,
    })
}

/// The stem computing `stem` (the tensor both branches read), or why it is not
/// `SiLU(Conv1x1(x))`.
pub fn find_stem(g: &GraphProto, stem: &str) -> Result<Stem, String> {
    let conv = silu_conv(g, stem)?;
    Ok(Stem {
        conv: conv1x1(g, conv, stem)?,
        input: conv.input[0].clone(),
    })
}

/// One block ending in `t`: the block and its input tensor.
fn block(g: &GraphProto, t: &str) -> Result<(Block, String), String> {
    let pw = silu_conv(g, t)?;
    let pw_conv = conv1x1(g, pw, t)?;
    let dw = silu_conv(g, &pw.input[0])?;
    let (ddims, dweight, dbias) = weights(g, dw)?;
    let c = pw_conv.inp as i64;
    let plain = attr_ints(dw, "strides").is_none_or(|s| s.iter().all(|&v| v == 1))
        && attr_ints(dw, "dilations").is_none_or(|s| s.iter().all(|&v| v == 1))
        && attr_ints(dw, "pads").as_deref() == Some(&[1, 1, 1, 1]);
    if ddims[..] != [c, 1, 3, 3] || attr_i(dw, "group") != Some(c) || !plain {
        return Err(format!(
            "the Conv before {:?} is not a depthwise 3x3 convolution with stride 1 and padding 1",
            pw.input[0]
        ));
    }
    if dweight.len() != pw_conv.inp * 9 || dbias.len() != pw_conv.inp {
        return Err(format!(
            "the block before {t:?} has weights of the wrong size"
        ));
    }
    Ok((
        Block {
            dw: Depthwise3 {
                channels: pw_conv.inp,
                weight: dweight,
                bias: dbias,
            },
            pw: pw_conv,
        },
        dw.input[0].clone(),
    ))
}

fn branch(g: &GraphProto, feature: &str) -> Result<(Vec<Block>, String), String> {
    let mut blocks = Vec::with_capacity(BLOCKS);
    let mut t = feature.to_string();
    for _ in 0..BLOCKS {
        let (b, input) = block(g, &t)?;
        blocks.push(b);
        t = input;
    }
    blocks.reverse();
    Ok((blocks, t))
}

/// The branches ending in `cls_feature` and `reg_feature`, or why they are not
/// YOLOX's.
pub fn find_branches(
    g: &GraphProto,
    cls_feature: &str,
    reg_feature: &str,
) -> Result<Branches, String> {
    let (cls, a) = branch(g, cls_feature)?;
    let (reg, b) = branch(g, reg_feature)?;
    if a != b {
        return Err(format!(
            "the cls and reg branches start from different tensors ({a:?}, {b:?})"
        ));
    }
    let c = cls[0].dw.channels;
    if [&cls, &reg]
        .iter()
        .flat_map(|br| br.iter())
        .any(|bl| bl.dw.channels != c || bl.pw.inp != c || bl.pw.out != c)
    {
        return Err("the branch convolutions change the number of channels".into());
    }
    Ok(Branches { stem: a, cls, reg })
}
