//! Generalized Focal Loss heads (NanoDet, PicoDet) exported without post-processing.
//!
//! Per stride `s` (grid `ceil(W / s) x ceil(H / s)`, row-major), two outputs: class
//! scores `[cells, classes]` (already sigmoid) and side distances
//! `[cells, 4 (reg_max + 1)]`. Each side (left, top, right, bottom) is a distribution
//! over `reg_max + 1` bins: softmax, expectation `sum_i i p_i`, times `s` (Eq. G.1),
//! measured from the cell centre `((gx + offset) s, (gy + offset) s)`. Score = the best
//! class score. Some exports name their outputs inconsistently (NanoDet 320), so
//! outputs are paired by shape: the tensor with `cells` rows and `4 (reg_max + 1)`
//! columns is the box branch, the other one with `cells` rows the class branch.

use semcell_core::BBox;

use super::{grid, shape_error, Candidate, DecodeContext};
use crate::backend::{Outputs, Tensor};
use crate::PerceptionError;

/// `(rows, columns)` of a `[N, C]` or `[1, N, C]` tensor.
fn rows_cols(t: &Tensor) -> Option<(usize, usize)> {
    match t.shape() {
        [n, c] | [1, n, c] => Some((*n, *c)),
        _ => None,
    }
}

/// The (class, box) tensors of a level with `cells` cells.
fn level(
    outputs: &Outputs,
    cells: usize,
    box_cols: usize,
) -> Result<(&Tensor, &Tensor), PerceptionError> {
    let mut cls = None;
    let mut reg = None;
    for (_, t) in outputs.iter() {
        match rows_cols(t) {
            Some((n, c)) if n == cells && c == box_cols => reg = reg.or(Some(t)),
            Some((n, _)) if n == cells => cls = cls.or(Some(t)),
            _ => {}
        }
    }
    match (cls, reg) {
        (Some(c), Some(r)) => Ok((c, r)),
        _ => {
            let shapes: Vec<Vec<usize>> = outputs.iter().map(|(_, t)| t.shape().to_vec()).collect();
            Err(shape_error(
                "",
                &[],
                format!(
                    "expected [{cells}, classes] and [{cells}, {box_cols}] among outputs {shapes:?}"
                ),
            ))
        }
    }
}

/// Eq. G.1: the expected bin of a distribution of logits.
#[inline]
fn expected_bin(logits: &[f32]) -> f32 {
    let max = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let (mut sum, mut weighted) = (0.0f32, 0.0f32);
    for (i, &v) in logits.iter().enumerate() {
        let e = (v - max).exp();
        sum += e;
        weighted += e * i as f32;
    }
    weighted / sum
}

/// Decodes candidates with score above `ctx.score_threshold`.
pub(super) fn decode(
    strides: &[u32],
    reg_max: usize,
    center_offset: f32,
    outputs: &Outputs,
    ctx: &DecodeContext,
) -> Result<Vec<Candidate>, PerceptionError> {
    let bins = reg_max + 1;
    let mut out = Vec::new();
    for &s in strides {
        let (gw, gh) = (grid(ctx.input_width, s), grid(ctx.input_height, s));
        let (cls, reg) = level(outputs, gw * gh, 4 * bins)?;
        let nc = rows_cols(cls).map_or(0, |(_, c)| c);
        let (cd, rd) = (cls.data(), reg.data());
        let sf = s as f32;
        for cell in 0..gw * gh {
            let (class_index, score) =
                super::argmax(cd[cell * nc..(cell + 1) * nc].iter().copied());
            if score <= ctx.score_threshold {
                continue;
            }
            let r = &rd[cell * 4 * bins..(cell + 1) * 4 * bins];
            let d: [f32; 4] =
                std::array::from_fn(|k| expected_bin(&r[k * bins..(k + 1) * bins]) * sf);
            let cx = ((cell % gw) as f32 + center_offset) * sf;
            let cy = ((cell / gw) as f32 + center_offset) * sf;
            out.push(Candidate {
                bbox: BBox::new(cx - d[0], cy - d[1], cx + d[2], cy + d[3]),
                class_index,
                score,
            });
        }
    }
    Ok(out)
}

/// Classes: the class branch's columns (first stride).
pub(super) fn class_count(
    strides: &[u32],
    reg_max: usize,
    outputs: &Outputs,
) -> Result<usize, PerceptionError> {
    let bins = reg_max + 1;
    // The shapes alone do not give the input size here; find the first level whose
    // cells match a box tensor.
    for (_, t) in outputs.iter() {
        if let Some((n, c)) = rows_cols(t) {
            if c == 4 * bins {
                let (cls, _) = level(outputs, n, c)?;
                return Ok(rows_cols(cls).map_or(0, |(_, c)| c));
            }
        }
    }
    Err(shape_error(
        "",
        &[],
        format!(
            "no [cells, {}] box output for strides {strides:?}",
            4 * bins
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expected_bin_of_peaked_and_flat_distributions() {
        // Tolerance 1e-5: exp of -1e4 underflows to 0, sums are exact to ~1 ulp.
        assert!((expected_bin(&[-1e4, -1e4, 0.0, -1e4]) - 2.0).abs() < 1e-5);
        assert!((expected_bin(&[0.0; 8]) - 3.5).abs() < 1e-5);
    }

    #[test]
    fn pairs_outputs_by_shape_and_decodes() {
        // 16x16 input, stride 8: 2x2 grid; reg_max 1 (2 bins per side); 3 classes.
        let cls = vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.7];
        // Cell 3 (gx 1, gy 1): every side peaked at bin 1 -> distance 8 px.
        let mut reg = vec![0.0f32; 4 * 8];
        for k in 0..4 {
            reg[3 * 8 + k * 2] = -1e4;
        }
        // Box output first, with a misleading name: pairing must use shapes.
        let outs = Outputs::new(vec![
            ("cls_score0".into(), Tensor::new(vec![4, 8], reg).unwrap()),
            ("bbox_pred0".into(), Tensor::new(vec![4, 3], cls).unwrap()),
        ]);
        let ctx = DecodeContext {
            input_width: 16,
            input_height: 16,
            score_threshold: 0.5,
        };
        let c = decode(&[8], 1, 0.5, &outs, &ctx).unwrap();
        assert_eq!(c.len(), 1);
        assert_eq!((c[0].class_index, c[0].score), (2, 0.7));
        // Centre (1.5 * 8, 1.5 * 8) = (12, 12), 8 px each side; 1e-3 px for the softmax.
        let b = c[0].bbox;
        assert!(
            (b.x0 - 4.0).abs() < 1e-3 && (b.y1 - 20.0).abs() < 1e-3,
            "{b:?}"
        );
        assert_eq!(class_count(&[8], 1, &outs).unwrap(), 3);
    }
}
