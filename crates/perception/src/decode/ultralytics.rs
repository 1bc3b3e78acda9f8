//! ultralytics YOLOv8 / YOLO11 / YOLOv12 detection exports.
//!
//! Output `[1, 4 + classes, N]` (one column per anchor point of strides 8, 16, 32):
//! rows 0-3 are `cx, cy, w, h` in input pixels, rows 4.. the class scores, already
//! sigmoid. Score = the best class score (ultralytics' `non_max_suppression` with
//! `multi_label=False`).

use semcell_core::BBox;

use super::{output, shape_error, Candidate, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(channels, anchors)` of a `[1, 4 + classes, N]` output.
fn dims(name: &str, t: &Tensor) -> Result<(usize, usize), PerceptionError> {
    match t.shape() {
        [1, c, n] if *c > 4 => Ok((*c, *n)),
        s => Err(shape_error(name, s, "expected [1, 4 + classes, N]")),
    }
}

/// Decodes candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    name: &str,
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let t = output(outputs, name)?;
    let (c, n) = dims(name, t)?;
    let d = t.data();
    let mut out = Vec::new();
    for i in 0..n {
        let (mut class_index, mut score) = (0, f32::NEG_INFINITY);
        for k in 4..c {
            let v = d[k * n + i];
            if v > score {
                (class_index, score) = (k - 4, v);
            }
        }
        if score > ctx.score_threshold {
            let (cx, cy, w, h) = (d[i], d[n + i], d[2 * n + i], d[3 * n + i]);
            out.push(Candidate {
                bbox: BBox::from_center(cx, cy, w, h),
                class_index,
                score,
            });
        }
    }
    Ok(out)
}

/// Classes in the output: rows minus 4.
pub(super) fn class_count(name: &str, outputs: &Outputs) -> Result<usize, PerceptionError> {
    let t = output(outputs, name)?;
    Ok(dims(name, t)?.0 - 4)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_columns() {
        // Two anchors, two classes: rows cx, cy, w, h, class0, class1.
        let data = vec![
            10.0, 50.0, // cx
            20.0, 60.0, // cy
            4.0, 8.0, // w
            6.0, 2.0, // h
            0.1, 0.9, // class 0
            0.7, 0.2, // class 1
        ];
        let t = Tensor::new(vec![1, 6, 2], data).unwrap();
        let outs = Outputs::new(vec![("output0".into(), t)]);
        let ctx = DecodeContext {
            input_width: 64,
            input_height: 64,
            score_threshold: 0.5,
        };
        let c = decode("", &outs, &ctx).unwrap();
        assert_eq!(c.len(), 2);
        assert_eq!((c[0].class_index, c[0].score), (1, 0.7));
        assert_eq!(c[0].bbox, BBox::new(8.0, 17.0, 12.0, 23.0));
        assert_eq!((c[1].class_index, c[1].score), (0, 0.9));
        assert_eq!(class_count("output0", &outs).unwrap(), 2);
    }
}
