//! Darknet `[yolo]` heads (Yolo-Fastest, YOLOv3/v4-tiny) exported to ONNX without the
//! decoding: each head is `[1, A * (5 + classes), grid_h, grid_w]` of raw logits, per
//! anchor `tx, ty, tw, th, objectness, classes...`.
//!
//! As Darknet's `get_yolo_box`: `x = (sigmoid(tx) * sxy - (sxy - 1) / 2 + gx) / grid_w`
//! (fraction of the input), `w = exp(tw) * anchor_w / input_w`, likewise `y`, `h`;
//! score = sigmoid(objectness) x sigmoid(best class logit). With `new_coords` (scaled
//! YOLOv4, `yolo_layer.c`) the tensor is already logistic: `x = (tx * sxy - (sxy - 1) / 2
//! + gx) / grid_w`, `w = 4 tw^2 * anchor_w / input_w`, score = objectness x class.

use semcell_core::BBox;

use super::{output, shape_error, sigmoid, Candidate, DarknetHead, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(classes, grid_h, grid_w)` of one head with `anchors` anchors.
fn dims(name: &str, t: &Tensor, anchors: usize) -> Result<(usize, usize, usize), PerceptionError> {
    match t.shape() {
        [1, c, gh, gw] if anchors > 0 && c % anchors == 0 && c / anchors > 5 => {
            Ok((c / anchors - 5, *gh, *gw))
        }
        s => Err(shape_error(
            name,
            s,
            format!("expected [1, {anchors} * (5 + classes), grid_h, grid_w]"),
        )),
    }
}

/// Decodes every head's candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    heads: &[DarknetHead],
    anchors: &[[f32; 2]],
    scale_x_y: f32,
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let (iw, ih) = (ctx.input_width as f32, ctx.input_height as f32);
    let mut out = Vec::new();
    for head in heads {
        let t = output(outputs, &head.output)?;
        let (nc, gh, gw) = dims(&head.output, t, head.mask.len())?;
        let plane = gh * gw;
        let d = t.data();
        let sxy = head.scale_x_y.unwrap_or(scale_x_y);
        let act: fn(f32) -> f32 = if head.new_coords { |v| v } else { sigmoid };
        let size = |v: f32| {
            if head.new_coords {
                4.0 * v * v
            } else {
                v.exp()
            }
        };
        for (a, &m) in head.mask.iter().enumerate() {
            let [aw, ah] = *anchors.get(m).ok_or_else(|| {
                shape_error(&head.output, t.shape(), format!("mask {m} has no anchor"))
            })?;
            let base = a * (5 + nc) * plane;
            let ch = |k: usize, cell: usize| d[base + k * plane + cell];
            for gy in 0..gh {
                for gx in 0..gw {
                    let cell = gy * gw + gx;
                    let obj = act(ch(4, cell));
                    if obj <= ctx.score_threshold {
                        continue; // score = obj * class <= obj
                    }
                    let (class_index, logit) = super::argmax((0..nc).map(|k| ch(5 + k, cell)));
                    let score = obj * act(logit);
                    if score <= ctx.score_threshold {
                        continue;
                    }
                    let off = (sxy - 1.0) / 2.0;
                    let x = (act(ch(0, cell)) * sxy - off + gx as f32) / gw as f32;
                    let y = (act(ch(1, cell)) * sxy - off + gy as f32) / gh as f32;
                    let w = size(ch(2, cell)) * aw / iw;
                    let h = size(ch(3, cell)) * ah / ih;
                    out.push(Candidate {
                        bbox: BBox::from_center(x * iw, y * ih, w * iw, h * ih),
                        class_index,
                        score,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// Classes per anchor (the same for every head).
pub(super) fn class_count(
    heads: &[DarknetHead],
    outputs: &Outputs,
) -> Result<usize, PerceptionError> {
    let head = heads
        .first()
        .ok_or_else(|| shape_error("", &[], "a Darknet decoder needs at least one head"))?;
    Ok(dims(
        &head.output,
        output(outputs, &head.output)?,
        head.mask.len(),
    )?
    .0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_anchor_box() {
        // One head, 1 anchor (mask [1]), 1 class, 2x2 grid on a 64x64 input.
        let mut data = vec![-10.0f32; 6 * 4];
        let cell = 3; // (gx, gy) = (1, 1)
        for (k, v) in [0.0, 0.0, 0.0, 2.0f32.ln(), 5.0, 5.0]
            .into_iter()
            .enumerate()
        {
            data[k * 4 + cell] = v;
        }
        let outs = Outputs::new(vec![(
            "yolo0".into(),
            Tensor::new(vec![1, 6, 2, 2], data).unwrap(),
        )]);
        let heads = [DarknetHead {
            output: "yolo0".into(),
            mask: vec![1],
            scale_x_y: None,
            new_coords: false,
        }];
        let ctx = DecodeContext {
            input_width: 64,
            input_height: 64,
            score_threshold: 0.5,
        };
        let c = decode(&heads, &[[1.0, 1.0], [10.0, 20.0]], 1.0, &outs, &ctx).unwrap();
        assert_eq!(c.len(), 1);
        // x = (0.5 + 1) / 2 = 0.75 -> 48 px; w = anchor 10 px; h = 2 * 20 = 40 px.
        // Tolerance 1e-4 px: f32 sigmoid/exp of exactly representable inputs.
        let b = c[0].bbox;
        assert!(
            (b.x0 - 43.0).abs() < 1e-4 && (b.x1 - 53.0).abs() < 1e-4,
            "{b:?}"
        );
        assert!(
            (b.y0 - 28.0).abs() < 1e-4 && (b.y1 - 68.0).abs() < 1e-4,
            "{b:?}"
        );
        // score = sigmoid(5)^2.
        assert!((c[0].score - sigmoid(5.0).powi(2)).abs() < 1e-7);
        assert_eq!(class_count(&heads, &outs).unwrap(), 1);
    }

    #[test]
    fn decodes_new_coords_box() {
        // new_coords, scale_x_y 2: tx = 0.75 -> x = (1.5 - 0.5 + 1) / 2 = 1.0 of the
        // input (64 px); tw = 0.5 -> w = 4 * 0.25 * 10 = 10 px; th = 1 -> h = 80 px;
        // score = 0.9 * 0.8 with no sigmoid.
        let mut data = vec![0.0f32; 6 * 4];
        for (k, v) in [0.75, 0.25, 0.5, 1.0, 0.9, 0.8f32].into_iter().enumerate() {
            data[k * 4 + 3] = v;
        }
        let outs = Outputs::new(vec![(
            "yolo0".into(),
            Tensor::new(vec![1, 6, 2, 2], data).unwrap(),
        )]);
        let heads = [DarknetHead {
            output: "yolo0".into(),
            mask: vec![1],
            scale_x_y: Some(2.0),
            new_coords: true,
        }];
        let ctx = DecodeContext {
            input_width: 64,
            input_height: 64,
            score_threshold: 0.5,
        };
        let c = decode(&heads, &[[1.0, 1.0], [10.0, 20.0]], 1.0, &outs, &ctx).unwrap();
        assert_eq!(c.len(), 1, "{c:?}");
        // Tolerance 1e-4 px: f32 arithmetic on exactly representable inputs.
        let b = c[0].bbox;
        // y = (0.5 - 0.5 + 1) / 2 = 0.5 -> 32 px.
        assert!(
            (b.x0 - 59.0).abs() < 1e-4 && (b.x1 - 69.0).abs() < 1e-4,
            "{b:?}"
        );
        assert!(
            (b.y0 + 8.0).abs() < 1e-4 && (b.y1 - 72.0).abs() < 1e-4,
            "{b:?}"
        );
        assert!((c[0].score - 0.72).abs() < 1e-6);
    }
}
