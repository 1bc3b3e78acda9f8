//! The trained head as a normal semcell model: the base graph cut before its head
//! ([`HeadGraph`]), then new nodes written with semcell-onnx's builder, per level (the
//! trained stem on its input and the trained branch convolutions on the stem feature,
//! when they were trained, then)
//! `Conv(reg)`, `Sigmoid(Conv(obj))`, `Sigmoid(Conv(cls))`, `Concat` on channels,
//! `Reshape [1, 5 + C, -1]`, then `Concat` on anchors and `Transpose [0, 2, 1]`: the
//! `[1, N, 5 + C]` layout of the base export, which the `yolox` decoder reads. Written
//! as `DIR/NAME.onnx`, `DIR/NAME.txt` (labels) and `DIR/NAME.toml` (spec), each under a
//! temporary name then renamed (`semcell_io::atomic_write`), the spec last (as
//! `semcell models import-darknet` does), so a failed export leaves no loadable model.

use std::path::{Path, PathBuf};

use semcell_onnx::proto::ModelProto;
use semcell_onnx::{Attr, GraphBuilder};
use semcell_perception::decode::DecoderSpec;
use semcell_perception::{ModelSpec, Thresholds};

use crate::branch_graph::Block;
use crate::head::Head;
use crate::head_graph::{Conv1x1, HeadGraph};
use crate::{Depth, Result, TrainError};

/// What [`export`] wrote.
#[derive(Debug, Clone)]
pub struct Exported {
    /// The ONNX file.
    pub onnx: PathBuf,
    /// The spec.
    pub spec: PathBuf,
    /// The label file.
    pub labels: PathBuf,
    /// The spec as written.
    pub model_spec: ModelSpec,
}

/// The exported graph: the base network up to the features, then the trained head,
/// ending in `output` (the base decoder's output name).
pub fn head_model(graph: &HeadGraph, head: &Head, output: &str) -> Result<ModelProto> {
    let features = graph.features_model(head.depth())?;
    let mut g = features.graph.expect("features_model has a graph");
    g.output.clear();
    let mut b = GraphBuilder::from_graph(g);
    let width = 5 + head.classes;
    let mut flats = Vec::new();
    for (i, level) in graph.levels.iter().enumerate() {
        let [reg, obj, cls] = head.level_convs(i)?;
        let p = format!("semcell.l{i}");
        let conv = |b: &mut GraphBuilder, x: &str, c: &Conv1x1, name: &str| {
            let w = b.initializer_f32(
                &format!("{name}.weight"),
                &[c.out as i64, c.inp as i64, 1, 1],
                &c.weight,
            );
            let bias = b.initializer_f32(&format!("{name}.bias"), &[c.out as i64], &c.bias);
            b.node(
                "Conv",
                &[x, &w, &bias],
                &[name],
                vec![
                    Attr::ints("kernel_shape", &[1, 1]),
                    Attr::ints("strides", &[1, 1]),
                    Attr::ints("pads", &[0, 0, 0, 0]),
                    Attr::ints("dilations", &[1, 1]),
                    Attr::int("group", 1),
                ],
            );
        };
        let (reg_out, obj_logit, cls_logit) = (
            format!("{p}.reg"),
            format!("{p}.obj_logit"),
            format!("{p}.cls_logit"),
        );
        let (cls_feature, reg_feature) = match (head.level_branches(i)?, &level.branches) {
            (Some((cls, reg)), Ok(found)) => {
                let stem = match (head.level_stem(i)?, &level.stem) {
                    (Some(conv), Ok(s)) => {
                        silu_conv_node(&mut b, &s.input, &conv, 1, 1, &format!("{p}.stem"))
                    }
                    _ => found.stem.clone(),
                };
                (
                    branch_nodes(&mut b, &stem, &cls, &format!("{p}.cls")),
                    branch_nodes(&mut b, &stem, &reg, &format!("{p}.reg")),
                )
            }
            _ => (level.cls_feature.clone(), level.reg_feature.clone()),
        };
        conv(&mut b, &reg_feature, &reg, &reg_out);
        conv(&mut b, &reg_feature, &obj, &obj_logit);
        conv(&mut b, &cls_feature, &cls, &cls_logit);
        let (obj_out, cls_out) = (format!("{p}.obj"), format!("{p}.cls"));
        b.node("Sigmoid", &[&obj_logit], &[&obj_out], vec![]);
        b.node("Sigmoid", &[&cls_logit], &[&cls_out], vec![]);
        let cat = format!("{p}.rows");
        b.node(
            "Concat",
            &[&reg_out, &obj_out, &cls_out],
            &[&cat],
            vec![Attr::int("axis", 1)],
        );
        let shape = b.initializer_i64(&format!("{p}.shape"), &[3], &[1, width as i64, -1]);
        let flat = format!("{p}.flat");
        b.node("Reshape", &[&cat, &shape], &[&flat], vec![]);
        flats.push(flat);
    }
    let refs: Vec<&str> = flats.iter().map(String::as_str).collect();
    b.node(
        "Concat",
        &refs,
        &["semcell.anchors"],
        vec![Attr::int("axis", 2)],
    );
    b.node(
        "Transpose",
        &["semcell.anchors"],
        &[output],
        vec![Attr::ints("perm", &[0, 2, 1])],
    );
    b.output(output, &[1, graph.anchors() as i64, width as i64]);
    Ok(graph.with_graph(b.into_graph()))
}

/// A trained branch from `input`: per block `Conv` (depthwise 3x3, `group = C`, pads 1)
/// and `Conv` (1x1), each followed by SiLU as the base export writes it, `Mul(x,
/// Sigmoid(x))`. Returns the branch's output tensor.
fn branch_nodes(b: &mut GraphBuilder, input: &str, blocks: &[Block], name: &str) -> String {
    let mut x = input.to_string();
    for (k, block) in blocks.iter().enumerate() {
        let c = block.dw.channels;
        let dw = Conv1x1 {
            out: c,
            inp: 1,
            weight: block.dw.weight.clone(),
            bias: block.dw.bias.clone(),
        };
        x = silu_conv_node(b, &x, &dw, 3, c, &format!("{name}{k}.dw"));
        x = silu_conv_node(b, &x, &block.pw, 1, 1, &format!("{name}{k}.pw"));
    }
    x
}

/// `Mul(c, Sigmoid(c))` for `c = Conv(x)` of a `kernel` x `kernel` convolution
/// (stride 1, padding `kernel / 2`) in `group` groups, whose weight is `conv.weight`
/// as `[conv.out, conv.inp, kernel, kernel]` (`conv.inp` the channels per group);
/// the tensor is named `name`, as the base export writes a `BaseConv`.
fn silu_conv_node(
    b: &mut GraphBuilder,
    x: &str,
    conv: &Conv1x1,
    kernel: i64,
    group: usize,
    name: &str,
) -> String {
    let shape = [conv.out as i64, conv.inp as i64, kernel, kernel];
    let w = b.initializer_f32(&format!("{name}.weight"), &shape, &conv.weight);
    let bias = b.initializer_f32(&format!("{name}.bias"), &[shape[0]], &conv.bias);
    let (c, sig) = (format!("{name}.conv"), format!("{name}.sigmoid"));
    let pad = kernel / 2;
    b.node(
        "Conv",
        &[x, &w, &bias],
        &[&c],
        vec![
            Attr::ints("kernel_shape", &[kernel, kernel]),
            Attr::ints("strides", &[1, 1]),
            Attr::ints("pads", &[pad, pad, pad, pad]),
            Attr::ints("dilations", &[1, 1]),
            Attr::int("group", group as i64),
        ],
    );
    b.node("Sigmoid", &[&c], &[&sig], vec![]);
    b.node("Mul", &[&c, &sig], &[name], vec![]);
    name.to_string()
}

/// The exported model's spec: the base's input and decoder, new file names; its
/// description says what was trained (the head, and the branch convolutions, and
/// the stems).
pub fn spec_for(
    base: &ModelSpec,
    name: &str,
    classes: usize,
    depth: Depth,
    thresholds: Thresholds,
) -> ModelSpec {
    let trained = match depth {
        Depth::Head => "its head",
        Depth::Branches => "its head and branch convolutions (cls_convs, reg_convs)",
        Depth::Stems => "its head, branch convolutions (cls_convs, reg_convs) and stems",
    };
    ModelSpec {
        description: format!(
            "{name}: {} with {trained} trained by `semcell train detector` ({classes} classes)",
            base.description
        ),
        license: format!("as the base model ({})", base.license),
        file: PathBuf::from(format!("{name}.onnx")),
        labels: PathBuf::from(format!("{name}.txt")),
        thresholds,
        fetch: None,
        ..base.clone()
    }
}

/// Writes the model, labels and spec into `dir` (created if needed).
pub fn export(
    graph: &HeadGraph,
    head: &Head,
    base: &ModelSpec,
    labels: &[String],
    name: &str,
    dir: &Path,
) -> Result<Exported> {
    let output = match &base.decoder {
        Some(DecoderSpec::Yolox { output, .. }) => output.clone(),
        _ => {
            return Err(TrainError::NoHead {
                path: graph.path.clone(),
                reason: "the base spec's decoder is not yolox".into(),
            })
        }
    };
    let output = if output.is_empty() {
        "output".to_string()
    } else {
        output
    };
    let model = head_model(graph, head, &output)?;
    let spec = spec_for(base, name, head.classes, head.depth(), base.thresholds);
    let text = toml::to_string(&spec).map_err(|e| TrainError::Data {
        path: dir.join(format!("{name}.toml")),
        reason: format!("cannot write the spec: {e}"),
    })?;
    std::fs::create_dir_all(dir).map_err(|e| TrainError::io(dir, e))?;
    let onnx = dir.join(&spec.file);
    let labels_path = dir.join(&spec.labels);
    let spec_path = dir.join(format!("{name}.toml"));
    let bytes = semcell_onnx::Model(model).to_bytes();
    write(&onnx, &bytes)?;
    write(&labels_path, (labels.join("\n") + "\n").as_bytes())?;
    write(&spec_path, (spec_header(&graph.path) + &text).as_bytes())?;
    Ok(Exported {
        onnx,
        spec: spec_path,
        labels: labels_path,
        model_spec: spec,
    })
}

fn spec_header(base: &Path) -> String {
    format!(
        "# Trained by `semcell train detector` on the base model {}.\n",
        base.display()
    )
}

/// Rewrites the exported spec with its score threshold set to `score` (chosen on the
/// validation set, [`crate::validate::best_f1_score`]); `base` is the base model's
/// file, as in the spec's header.
pub fn set_score(exported: &mut Exported, score: f32, base: &Path) -> Result<()> {
    exported.model_spec.thresholds.score = score;
    let text = toml::to_string(&exported.model_spec).map_err(|e| TrainError::Data {
        path: exported.spec.clone(),
        reason: format!("cannot write the spec: {e}"),
    })?;
    write(&exported.spec, (spec_header(base) + &text).as_bytes())
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    Ok(semcell_io::atomic_write(path, |w| {
        std::io::Write::write_all(w, bytes)
    })?)
}
