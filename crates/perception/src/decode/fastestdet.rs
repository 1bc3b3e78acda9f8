//! FastestDet (dog-qiuqiu): one stride-16 level, output `[1, 5 + classes, grid_h,
//! grid_w]`. Channel 0 objectness (sigmoid applied), 1-2 centre offsets (apply tanh),
//! 3-4 width and height as fractions of the input (apply sigmoid), then class
//! probabilities (softmax applied). `cx = (gx + tanh(t1)) / grid_w`;
//! score = obj^0.6 x class^0.4, as the authors' demo.

use semcell_core::BBox;

use super::{output, shape_error, sigmoid, Candidate, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(channels, grid_h, grid_w)`.
fn dims(name: &str, t: &Tensor) -> Result<(usize, usize, usize), PerceptionError> {
    match t.shape() {
        [1, c, gh, gw] if *c > 5 => Ok((*c, *gh, *gw)),
        s => Err(shape_error(
            name,
            s,
            "expected [1, 5 + classes, grid_h, grid_w]",
        )),
    }
}

/// Decodes candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    name: &str,
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let t = output(outputs, name)?;
    let (c, gh, gw) = dims(name, t)?;
    let plane = gh * gw;
    let d = t.data();
    let (iw, ih) = (ctx.input_width as f32, ctx.input_height as f32);
    let mut out = Vec::new();
    for gy in 0..gh {
        for gx in 0..gw {
            let cell = gy * gw + gx;
            let ch = |k: usize| d[k * plane + cell];
            let (class_index, cls) = super::argmax((5..c).map(ch));
            let score = ch(0).powf(0.6) * cls.powf(0.4);
            if score > ctx.score_threshold {
                let cx = (gx as f32 + ch(1).tanh()) / gw as f32;
                let cy = (gy as f32 + ch(2).tanh()) / gh as f32;
                let (w, h) = (sigmoid(ch(3)), sigmoid(ch(4)));
                out.push(Candidate {
                    bbox: BBox::from_center(cx * iw, cy * ih, w * iw, h * ih),
                    class_index,
                    score,
                });
            }
        }
    }
    Ok(out)
}

/// Classes: channels minus 5.
pub(super) fn class_count(name: &str, outputs: &Outputs) -> Result<usize, PerceptionError> {
    Ok(dims(name, output(outputs, name)?)?.0 - 5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_cell() {
        // 2 classes, 1x2 grid on a 100x50 input; cell (1, 0).
        let mut data = vec![0.0f32; 7 * 2];
        for (k, v) in [0.81, 0.0, 0.0, 0.0, 0.0, 0.2, 0.8].into_iter().enumerate() {
            data[k * 2 + 1] = v;
        }
        let outs = Outputs::new(vec![(
            "758".into(),
            Tensor::new(vec![1, 7, 1, 2], data).unwrap(),
        )]);
        let ctx = DecodeContext {
            input_width: 100,
            input_height: 50,
            score_threshold: 0.5,
        };
        let c = decode("", &outs, &ctx).unwrap();
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].class_index, 1);
        // Tolerance 1e-6: f32 powf of values near 1.
        assert!((c[0].score - 0.81f32.powf(0.6) * 0.8f32.powf(0.4)).abs() < 1e-6);
        // cx = (1 + 0) / 2 = 0.5 -> 50 px, w = sigmoid(0) = 0.5 -> 50 px; cy = 0 -> 0 px.
        assert_eq!(c[0].bbox, BBox::new(25.0, -12.5, 75.0, 12.5));
    }
}
