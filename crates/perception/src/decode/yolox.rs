//! YOLOX (Megvii) exports with the decoding left out of the graph.
//!
//! Output `[1, N, 5 + classes]`, rows over the grids of the strides (8, 16, 32: for a
//! 416 input 52x52, 26x26, 13x13), each grid row-major. Columns `o0..o3` box, `o4`
//! objectness, then class scores; objectness and classes are already sigmoid.
//! `cx = (o0 + gx) * s`, `cy = (o1 + gy) * s`, `w = exp(o2) * s`, `h = exp(o3) * s`
//! in input pixels; score = objectness x class score.

use semcell_core::BBox;

use super::{grid, output, shape_error, Candidate, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(rows, columns)` of a `[1, N, 5 + classes]` output.
fn dims(name: &str, t: &Tensor) -> Result<(usize, usize), PerceptionError> {
    match t.shape() {
        [1, n, c] if *c > 5 => Ok((*n, *c)),
        s => Err(shape_error(name, s, "expected [1, N, 5 + classes]")),
    }
}

/// Decodes candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    name: &str,
    strides: &[u32],
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let t = output(outputs, name)?;
    let (n, c) = dims(name, t)?;
    let cells: usize = strides
        .iter()
        .map(|&s| grid(ctx.input_width, s) * grid(ctx.input_height, s))
        .sum();
    if cells != n {
        return Err(shape_error(
            name,
            t.shape(),
            format!("strides {strides:?} on the input give {cells} rows"),
        ));
    }
    let d = t.data();
    let mut out = Vec::new();
    let mut row = 0;
    for &s in strides {
        let (gw, gh) = (grid(ctx.input_width, s), grid(ctx.input_height, s));
        let s = s as f32;
        for gy in 0..gh {
            for gx in 0..gw {
                let r = &d[row * c..(row + 1) * c];
                row += 1;
                let obj = r[4];
                let (class_index, cls) = super::argmax(r[5..].iter().copied());
                let score = obj * cls;
                if score > ctx.score_threshold {
                    let cx = (r[0] + gx as f32) * s;
                    let cy = (r[1] + gy as f32) * s;
                    let (w, h) = (r[2].exp() * s, r[3].exp() * s);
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

/// Classes in the output: columns minus 5.
pub(super) fn class_count(name: &str, outputs: &Outputs) -> Result<usize, PerceptionError> {
    Ok(dims(name, output(outputs, name)?)?.1 - 5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_level_cell_decodes_with_its_stride() {
        // 32x32 input, strides 16 (2x2 grid) and 32 (1 cell): 5 rows, 1 class.
        let mut data = vec![0.0f32; 5 * 6];
        // Row 3 is stride 16, cell (1, 1); row 4 is stride 32, cell (0, 0).
        data[3 * 6..4 * 6].copy_from_slice(&[0.5, 0.25, 0.0, 1.0f32.ln(), 0.8, 0.5]);
        data[4 * 6..5 * 6].copy_from_slice(&[0.5, 0.5, 2.0f32.ln(), 0.0, 1.0, 0.9]);
        let outs = Outputs::new(vec![(
            "o".into(),
            Tensor::new(vec![1, 5, 6], data).unwrap(),
        )]);
        let ctx = DecodeContext {
            input_width: 32,
            input_height: 32,
            score_threshold: 0.3,
        };
        let c = decode("", &[16, 32], &outs, &ctx).unwrap();
        assert_eq!(c.len(), 2);
        // Tolerances: f32 exp(ln x) round trips and products, a few ulp of 64 px.
        // cx = (0.5 + 1) * 16 = 24, cy = (0.25 + 1) * 16 = 20, w = h = 16.
        assert!((c[0].bbox.x0 - 16.0).abs() < 1e-5 && (c[0].bbox.y0 - 12.0).abs() < 1e-5);
        assert!((c[0].score - 0.4).abs() < 1e-6);
        // cx = 0.5 * 32 = 16, w = 2 * 32 = 64.
        assert!((c[1].bbox.x0 + 16.0).abs() < 1e-4 && (c[1].bbox.x1 - 48.0).abs() < 1e-4);
        assert!(decode("", &[8], &outs, &ctx).is_err());
    }
}
