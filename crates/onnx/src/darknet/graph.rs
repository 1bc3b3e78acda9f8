//! A parsed [`Network`] and its weights as an ONNX graph, layer by layer, with the
//! shapes Darknet computes (`parser.c`, `*_layer.c`).

use std::path::Path;

use super::layers::{Activation, Conv, Layer, Network};
use super::weights::WeightsReader;
use super::{DarknetError, Head, ImportConfig};
use crate::{Attr, GraphBuilder};

/// The output of one layer: its tensor (none for a `[yolo]` head) and `(c, h, w)`.
#[derive(Clone)]
struct Out {
    tensor: Option<String>,
    chw: (usize, usize, usize),
}

pub(super) struct Built {
    pub graph: GraphBuilder,
    pub heads: Vec<Head>,
}

pub(super) fn build(
    net: &Network,
    weights: &mut WeightsReader,
    cfg_path: &Path,
    config: &ImportConfig,
) -> Result<Built, DarknetError> {
    let mut g = GraphBuilder::new("darknet");
    let input = config.input_name.as_str();
    let (c0, h0, w0) = (net.channels, net.height, net.width);
    g.input(input, &[1, c0 as i64, h0 as i64, w0 as i64]);
    let mut outs: Vec<Out> = Vec::with_capacity(net.layers.len());
    let mut heads = Vec::new();
    for (index, (layer, line)) in net.layers.iter().enumerate() {
        let err = |message: String| DarknetError::Cfg {
            path: cfg_path.to_path_buf(),
            line: *line,
            message: format!("layer {index}: {message}"),
        };
        let tensor_of = |i: usize| -> Result<(String, (usize, usize, usize)), DarknetError> {
            let o: &Out = &outs[i];
            match &o.tensor {
                Some(t) => Ok((t.clone(), o.chw)),
                None => Err(err(format!(
                    "layer {i} is a [yolo] head and cannot be an input"
                ))),
            }
        };
        // The previous layer's output, for the layers that read it (a route after a
        // [yolo] head does not).
        let previous = || {
            if index == 0 {
                Ok((input.to_string(), (c0, h0, w0)))
            } else {
                tensor_of(index - 1)
            }
        };
        let name = format!("l{index}");
        let out = match layer {
            Layer::Conv(conv) => {
                let prev = previous()?;
                let chw = conv_layer(
                    &mut g,
                    conv,
                    &prev,
                    &name,
                    index,
                    weights,
                    config.bn_epsilon,
                )
                .map_err(|e| match e {
                    ConvError::Shape(m) => err(m),
                    ConvError::Weights(e) => e,
                })?;
                Out {
                    tensor: Some(activation(
                        &mut g,
                        conv.activation,
                        &format!("{name}.conv"),
                        &name,
                    )),
                    chw,
                }
            }
            Layer::MaxPool {
                size,
                stride,
                padding,
            } => {
                let prev = previous()?;
                let (c, h, w) = prev.1;
                if h + padding < *size || w + padding < *size {
                    return Err(err(format!(
                        "maxpool {size} is larger than its {h}x{w} input"
                    )));
                }
                let (begin, end) = ((padding / 2) as i64, (padding - padding / 2) as i64);
                g.node(
                    "MaxPool",
                    &[&prev.0],
                    &[&name],
                    vec![
                        Attr::ints("kernel_shape", &[*size as i64; 2]),
                        Attr::ints("strides", &[*stride as i64; 2]),
                        Attr::ints("pads", &[begin, begin, end, end]),
                    ],
                );
                let o = |x: usize| (x + padding - size) / stride + 1;
                Out {
                    tensor: Some(name),
                    chw: (c, o(h), o(w)),
                }
            }
            Layer::Route {
                layers,
                groups,
                group_id,
            } => {
                let mut parts = Vec::new();
                let (mut c_total, mut hw) = (0, None);
                for &l in layers {
                    let (t, (c, h, w)) = tensor_of(l)?;
                    if *hw.get_or_insert((h, w)) != (h, w) {
                        return Err(err(format!(
                            "route inputs differ in size: layer {l} is {h}x{w}, expected {:?}",
                            hw
                        )));
                    }
                    if c % groups != 0 {
                        return Err(err(format!(
                            "layer {l} has {c} channels, not divisible into {groups} groups"
                        )));
                    }
                    let part = c / groups;
                    c_total += part;
                    if *groups == 1 {
                        parts.push(t);
                        continue;
                    }
                    let sliced = format!("{name}.part{}", parts.len());
                    let starts = g.initializer_i64(
                        &format!("{sliced}.starts"),
                        &[1],
                        &[(group_id * part) as i64],
                    );
                    let ends = g.initializer_i64(
                        &format!("{sliced}.ends"),
                        &[1],
                        &[((group_id + 1) * part) as i64],
                    );
                    let axes = g.initializer_i64(&format!("{sliced}.axes"), &[1], &[1]);
                    g.node("Slice", &[&t, &starts, &ends, &axes], &[&sliced], vec![]);
                    parts.push(sliced);
                }
                let (h, w) = hw.expect("route has at least one layer");
                let tensor = if parts.len() == 1 {
                    parts.pop().expect("one part")
                } else {
                    let refs: Vec<&str> = parts.iter().map(String::as_str).collect();
                    g.node("Concat", &refs, &[&name], vec![Attr::int("axis", 1)]);
                    name
                };
                Out {
                    tensor: Some(tensor),
                    chw: (c_total, h, w),
                }
            }
            Layer::Shortcut {
                from,
                activation: act,
            } => {
                let prev = previous()?;
                let (t, chw) = tensor_of(*from)?;
                if chw != prev.1 {
                    return Err(err(format!(
                        "shortcut adds layer {from} of shape {chw:?} to {:?}",
                        prev.1
                    )));
                }
                let sum = format!("{name}.sum");
                g.node("Add", &[&prev.0, &t], &[&sum], vec![]);
                Out {
                    tensor: Some(activation(&mut g, *act, &sum, &name)),
                    chw,
                }
            }
            Layer::Upsample { stride, scale } => {
                let prev = previous()?;
                let up = |x: usize| {
                    x.checked_mul(*stride)
                        .filter(|&v| v <= 1 << 24)
                        .ok_or_else(|| err(format!("upsample by {stride} of {x} is too large")))
                };
                let (c, h, w) = prev.1;
                let s = *stride as f32;
                let scales = g.initializer_f32(&format!("{name}.scales"), &[4], &[1.0, 1.0, s, s]);
                let resized = if *scale == 1.0 {
                    name.clone()
                } else {
                    format!("{name}.resize")
                };
                g.node(
                    "Resize",
                    &[&prev.0, "", &scales],
                    &[&resized],
                    vec![
                        Attr::string("mode", "nearest"),
                        Attr::string("coordinate_transformation_mode", "asymmetric"),
                        Attr::string("nearest_mode", "floor"),
                    ],
                );
                if *scale != 1.0 {
                    let k = g.initializer_f32(&format!("{name}.scale"), &[], &[*scale]);
                    g.node("Mul", &[&resized, &k], &[&name], vec![]);
                }
                Out {
                    tensor: Some(name),
                    chw: (c, up(h)?, up(w)?),
                }
            }
            Layer::Dropout => {
                let prev = previous()?;
                Out {
                    tensor: Some(prev.0),
                    chw: prev.1,
                }
            }
            Layer::Yolo(y) => {
                let prev = previous()?;
                let (c, h, w) = prev.1;
                let expected = y.mask.len() * (5 + y.classes);
                if c != expected {
                    return Err(err(format!(
                        "[yolo] expects {} anchors x (5 + {} classes) = {expected} channels, its input has {c}",
                        y.mask.len(),
                        y.classes
                    )));
                }
                let output = format!("yolo{}", heads.len());
                g.node("Identity", &[&prev.0], &[&output], vec![]);
                g.output(&output, &[1, c as i64, h as i64, w as i64]);
                heads.push(Head {
                    output,
                    layer: index,
                    yolo: y.clone(),
                    grid: (h, w),
                });
                Out {
                    tensor: None,
                    chw: prev.1,
                }
            }
        };
        outs.push(out);
    }
    if heads.is_empty() {
        return Err(DarknetError::Cfg {
            path: cfg_path.to_path_buf(),
            line: 1,
            message: "the network has no [yolo] layer".into(),
        });
    }
    Ok(Built { graph: g, heads })
}

enum ConvError {
    Shape(String),
    Weights(DarknetError),
}

/// Conv with batch normalisation folded in; writes tensor `{name}.conv`, returns `(c, h, w)`.
///
/// Eq. D.1 (Darknet `forward_convolutional_layer` + `normalize_cpu` + `scale_bias`):
/// `y = scale * (conv(x, W) - mean) / sqrt(var + eps) + bias`, so with
/// `k = scale / sqrt(var + eps)`: `W' = k W` (per output channel), `b' = bias - k mean`.
fn conv_layer(
    g: &mut GraphBuilder,
    conv: &Conv,
    prev: &(String, (usize, usize, usize)),
    name: &str,
    index: usize,
    weights: &mut WeightsReader,
    eps: f32,
) -> Result<(usize, usize, usize), ConvError> {
    let (c, h, w) = prev.1;
    let Conv {
        filters: f,
        size,
        stride,
        padding: p,
        groups,
        ..
    } = *conv;
    if c % groups != 0 || f % groups != 0 {
        return Err(ConvError::Shape(format!(
            "groups={groups} divides neither {c} input channels nor {f} filters"
        )));
    }
    if h + 2 * p < size || w + 2 * p < size {
        return Err(ConvError::Shape(format!(
            "kernel {size} is larger than its padded {h}x{w} input"
        )));
    }
    let per_filter = (c / groups)
        .checked_mul(size * size)
        .filter(|n| n.checked_mul(f).is_some())
        .ok_or_else(|| {
            ConvError::Shape(format!(
                "{f} filters of {c}x{size}x{size} is too many weights"
            ))
        })?;
    let what = |part: &str| format!("layer {index} [convolutional] {part}");
    let mut bias = weights
        .take(f, &what("biases"))
        .map_err(ConvError::Weights)?;
    let bn = if conv.batch_normalize {
        let scales = weights
            .take(f, &what("scales"))
            .map_err(ConvError::Weights)?;
        let mean = weights
            .take(f, &what("rolling means"))
            .map_err(ConvError::Weights)?;
        let var = weights
            .take(f, &what("rolling variances"))
            .map_err(ConvError::Weights)?;
        Some((scales, mean, var))
    } else {
        None
    };
    let mut kernel = weights
        .take(f * per_filter, &what("weights"))
        .map_err(ConvError::Weights)?;
    if let Some((scales, mean, var)) = bn {
        for o in 0..f {
            // Eq. D.1, in f64 so that the fold adds no rounding beyond the final f32.
            let k = scales[o] as f64 / (var[o] as f64 + eps as f64).sqrt();
            for v in &mut kernel[o * per_filter..(o + 1) * per_filter] {
                *v = (*v as f64 * k) as f32;
            }
            bias[o] = (bias[o] as f64 - k * mean[o] as f64) as f32;
        }
    }
    let (fi, si) = (f as i64, size as i64);
    let wname = g.initializer_f32(
        &format!("{name}.weight"),
        &[fi, (c / groups) as i64, si, si],
        &kernel,
    );
    let bname = g.initializer_f32(&format!("{name}.bias"), &[fi], &bias);
    let pi = p as i64;
    g.node(
        "Conv",
        &[&prev.0, &wname, &bname],
        &[&format!("{name}.conv")],
        vec![
            Attr::ints("kernel_shape", &[si, si]),
            Attr::ints("strides", &[stride as i64; 2]),
            Attr::ints("pads", &[pi, pi, pi, pi]),
            Attr::int("group", groups as i64),
        ],
    );
    let o = |x: usize| (x + 2 * p - size) / stride + 1;
    Ok((f, o(h), o(w)))
}

/// Applies `act` to tensor `x`, naming the result `out` (`x` itself when linear).
fn activation(g: &mut GraphBuilder, act: Activation, x: &str, out: &str) -> String {
    match act {
        Activation::Linear => return x.to_string(),
        Activation::Leaky => g.node("LeakyRelu", &[x], &[out], vec![Attr::float("alpha", 0.1)]),
        Activation::Relu => g.node("Relu", &[x], &[out], vec![]),
        Activation::Logistic => g.node("Sigmoid", &[x], &[out], vec![]),
        Activation::Swish => {
            let s = format!("{out}.sigmoid");
            g.node("Sigmoid", &[x], &[&s], vec![]);
            g.node("Mul", &[x, &s], &[out], vec![]);
        }
        Activation::Mish => {
            let (sp, th) = (format!("{out}.softplus"), format!("{out}.tanh"));
            g.node("Softplus", &[x], &[&sp], vec![]);
            g.node("Tanh", &[&sp], &[&th], vec![]);
            g.node("Mul", &[x, &th], &[out], vec![]);
        }
    }
    out.to_string()
}
