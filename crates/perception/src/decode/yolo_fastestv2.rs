//! Yolo-FastestV2 (dog-qiuqiu), as exported by hpc203: output `[N, 4A + A + classes]`,
//! rows over the grids of the strides (22x22 at stride 16, then 11x11 at 32 for a 352
//! input), row-major. Columns: `4A` box values (A anchors, already sigmoid), `A`
//! objectness (sigmoid), then class probabilities (softmax) shared by the anchors.
//! `x = (2 sx - 0.5 + gx) * stride`, `w = (2 sw)^2 * anchor_w`; score = obj x class.

use semcell_core::BBox;

use super::{grid, output, shape_error, Candidate, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(rows, columns)` of a `[N, C]` (or `[1, N, C]`) output.
fn dims(name: &str, t: &Tensor, anchors: usize) -> Result<(usize, usize), PerceptionError> {
    match t.shape() {
        [n, c] | [1, n, c] if *c > 5 * anchors => Ok((*n, *c)),
        _ => Err(shape_error(
            name,
            t.shape(),
            format!("expected [N, {} + classes]", 5 * anchors),
        )),
    }
}

/// Decodes candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    name: &str,
    strides: &[u32],
    anchors: &[Vec<[f32; 2]>],
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let t = output(outputs, name)?;
    let na = anchors.first().map_or(0, Vec::len);
    let (n, c) = dims(name, t, na)?;
    let cells: usize = strides
        .iter()
        .map(|&s| grid(ctx.input_width, s) * grid(ctx.input_height, s))
        .sum();
    if cells != n || anchors.len() != strides.len() || anchors.iter().any(|a| a.len() != na) {
        return Err(shape_error(
            name,
            t.shape(),
            format!("strides {strides:?} give {cells} rows, with {na} anchors per stride"),
        ));
    }
    let d = t.data();
    let mut out = Vec::new();
    let mut row = 0;
    for (&s, level_anchors) in strides.iter().zip(anchors) {
        let (gw, gh) = (grid(ctx.input_width, s), grid(ctx.input_height, s));
        let sf = s as f32;
        for gy in 0..gh {
            for gx in 0..gw {
                let r = &d[row * c..(row + 1) * c];
                row += 1;
                let (class_index, cls) = super::argmax(r[5 * na..].iter().copied());
                for (a, &[aw, ah]) in level_anchors.iter().enumerate() {
                    let score = r[4 * na + a] * cls;
                    if score <= ctx.score_threshold {
                        continue;
                    }
                    let b = &r[4 * a..4 * a + 4];
                    let cx = (b[0] * 2.0 - 0.5 + gx as f32) * sf;
                    let cy = (b[1] * 2.0 - 0.5 + gy as f32) * sf;
                    let w = (b[2] * 2.0).powi(2) * aw;
                    let h = (b[3] * 2.0).powi(2) * ah;
                    out.push(Candidate {
                        bbox: BBox::from_center(cx, cy, w, h),
                        class_index,
                        score,
                    });
                }
            }
        }
    }
    Ok(out)
}

/// Classes: columns minus 5 per anchor.
pub(super) fn class_count(
    name: &str,
    anchors: &[Vec<[f32; 2]>],
    outputs: &Outputs,
) -> Result<usize, PerceptionError> {
    let na = anchors.first().map_or(0, Vec::len);
    Ok(dims(name, output(outputs, name)?, na)?.1 - 5 * na)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_second_anchor() {
        // One 1x1 level (stride 32 on a 32x32 input), 2 anchors, 1 class: 11 columns.
        let row = vec![0.0, 0.0, 0.0, 0.0, 0.5, 0.25, 0.5, 0.25, 0.1, 0.9, 1.0];
        let outs = Outputs::new(vec![("845".into(), Tensor::new(vec![1, 11], row).unwrap())]);
        let ctx = DecodeContext {
            input_width: 32,
            input_height: 32,
            score_threshold: 0.5,
        };
        let anchors = vec![vec![[4.0, 4.0], [10.0, 20.0]]];
        let c = decode("", &[32], &anchors, &outs, &ctx).unwrap();
        assert_eq!(c.len(), 1);
        // cx = (1 - 0.5 + 0) * 32 = 16, cy = (0.5 - 0.5) * 32 = 0; w = 1 * 10, h = 0.25 * 20.
        assert_eq!(c[0].bbox, BBox::from_center(16.0, 0.0, 10.0, 5.0));
        assert_eq!(c[0].score, 0.9);
        assert_eq!(class_count("", &anchors, &outs).unwrap(), 1);
    }
}
