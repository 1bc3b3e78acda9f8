//! Label assignment: YOLOX's centre sampling and SimOTA (Ge et al. 2021, "YOLOX:
//! Exceeding YOLO Series in 2021", Sec. 2.1 "SimOTA"; `yolox/models/yolo_head.py`
//! `get_geometry_constraint` / `get_assignments` / `simota_matching`), computed on the
//! current predictions without gradients.
//!
//! For anchor `a` of stride `s` at grid cell `(gx, gy)`, centre
//! `c_a = ((gx + 0.5) s, (gy + 0.5) s)`, and ground-truth box `g` with centre `c_g`:
//! - Eq. A.1 (candidates): `in_box(g, a)`: `c_a` strictly inside `g`;
//!   `in_centre(g, a)`: `|c_a - c_g| < r s` on both axes (`r = 2.5`); anchor `a` is a
//!   candidate when some `g` has `in_box or in_centre`.
//! - Eq. A.2 (cost): `C(g, a) = L_cls(g, a) + 3 (-ln(IoU(g, a) + 1e-8)) +
//!   1e5 [not (in_box and in_centre)]`, with `L_cls = sum_k BCE(sqrt(sigmoid(cls_k)
//!   sigmoid(obj)), onehot_k(g))` and `IoU` between `g` and the decoded prediction.
//! - Eq. A.3 (dynamic k): `k_g = max(1, floor(sum of the q = min(10, candidates)
//!   largest IoU(g, .)))`; `g` takes its `k_g` cheapest candidates; an anchor taken by
//!   several boxes keeps the cheapest.
//!
//! Prediction decoding is the `yolox` decoder's: `cx = (o0 + gx) s`, `cy = (o1 + gy) s`,
//! `w = exp(o2) s`, `h = exp(o3) s` (input pixels).

use crate::augment::ClassBox;

/// Centre-sampling radius `r` in strides (YOLOX's `center_radius`).
pub const CENTRE_RADIUS: f64 = 2.5;

/// One anchor: grid cell and stride.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// Column.
    pub gx: f32,
    /// Row.
    pub gy: f32,
    /// Stride in input pixels.
    pub stride: f32,
}

/// The anchors of grids `(gw, gh)` with their strides, in the output's row order.
pub fn anchors(levels: &[((usize, usize), u32)]) -> Vec<Anchor> {
    let mut out = Vec::new();
    for &((gw, gh), s) in levels {
        for gy in 0..gh {
            for gx in 0..gw {
                out.push(Anchor {
                    gx: gx as f32,
                    gy: gy as f32,
                    stride: s as f32,
                });
            }
        }
    }
    out
}

/// A positive anchor: its row, the box it predicts, and the IoU its prediction has
/// with that box (the classification target's value, as YOLOX's IoU-aware target).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Positive {
    /// Anchor (row) index within the image.
    pub anchor: usize,
    /// Index of the ground-truth box.
    pub gt: usize,
    /// IoU of the prediction with the box.
    pub iou: f32,
}

/// The `yolox` decoding of one prediction row to `[x0, y0, x1, y1]`.
pub fn decode_box(row: &[f32], a: &Anchor) -> [f64; 4] {
    let s = a.stride as f64;
    let cx = (row[0] as f64 + a.gx as f64) * s;
    let cy = (row[1] as f64 + a.gy as f64) * s;
    let w = (row[2] as f64).clamp(-20.0, 20.0).exp() * s;
    let h = (row[3] as f64).clamp(-20.0, 20.0).exp() * s;
    [cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0]
}

/// IoU of two `[x0, y0, x1, y1]` boxes (0 when both are empty).
pub fn iou(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let iw = (a[2].min(b[2]) - a[0].max(b[0])).max(0.0);
    let ih = (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let inter = iw * ih;
    let union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter;
    if union > 0.0 {
        inter / union
    } else {
        0.0
    }
}

fn sigmoid(x: f32) -> f64 {
    1.0 / (1.0 + (-(x as f64)).exp())
}

/// SimOTA on one image: `preds` is `anchors.len()` rows of `5 + classes` raw values
/// (box, objectness logit, class logits), `gts` the image's boxes in input pixels.
pub fn simota(
    preds: &[f32],
    classes: usize,
    anchors: &[Anchor],
    gts: &[ClassBox],
) -> Vec<Positive> {
    let width = 5 + classes;
    if gts.is_empty() {
        return Vec::new();
    }
    // Eq. A.1: geometry.
    let centre = |a: &Anchor| {
        (
            (a.gx as f64 + 0.5) * a.stride as f64,
            (a.gy as f64 + 0.5) * a.stride as f64,
        )
    };
    let flags = |g: &[f64; 4], a: &Anchor| {
        let (x, y) = centre(a);
        let in_box = x > g[0] && x < g[2] && y > g[1] && y < g[3];
        let (gcx, gcy) = ((g[0] + g[2]) / 2.0, (g[1] + g[3]) / 2.0);
        let r = CENTRE_RADIUS * a.stride as f64;
        let in_centre = (x - gcx).abs() < r && (y - gcy).abs() < r;
        (in_box, in_centre)
    };
    let candidates: Vec<usize> = (0..anchors.len())
        .filter(|&i| {
            gts.iter().any(|(g, _)| {
                let (b, c) = flags(g, &anchors[i]);
                b || c
            })
        })
        .collect();
    if candidates.is_empty() {
        return Vec::new();
    }
    // Eq. A.2: cost and IoU of every (box, candidate) pair.
    let n = candidates.len();
    let mut cost = vec![0.0f64; gts.len() * n];
    let mut ious = vec![0.0f64; gts.len() * n];
    let decoded: Vec<[f64; 4]> = candidates
        .iter()
        .map(|&i| decode_box(&preds[i * width..i * width + 4], &anchors[i]))
        .collect();
    for (gi, (g, class)) in gts.iter().enumerate() {
        for (j, &i) in candidates.iter().enumerate() {
            let row = &preds[i * width..(i + 1) * width];
            let obj = sigmoid(row[4]);
            let mut cls_cost = 0.0;
            for k in 0..classes {
                let p = (sigmoid(row[5 + k]) * obj).sqrt().clamp(1e-7, 1.0 - 1e-7);
                cls_cost -= if k == *class { p.ln() } else { (1.0 - p).ln() };
            }
            let v = iou(g, &decoded[j]);
            let (b, c) = flags(g, &anchors[i]);
            ious[gi * n + j] = v;
            cost[gi * n + j] = cls_cost + 3.0 * -(v + 1e-8).ln() + if b && c { 0.0 } else { 1e5 };
        }
    }
    // Eq. A.3: dynamic k, cheapest first; conflicts to the cheapest box.
    let mut owner: Vec<Option<(usize, f64)>> = vec![None; n];
    for gi in 0..gts.len() {
        let row_iou = &ious[gi * n..(gi + 1) * n];
        let mut sorted: Vec<f64> = row_iou.to_vec();
        sorted.sort_by(|a, b| b.total_cmp(a));
        let k = (sorted.iter().take(10).sum::<f64>().floor() as usize).clamp(1, n);
        let row_cost = &cost[gi * n..(gi + 1) * n];
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| row_cost[a].total_cmp(&row_cost[b]).then(a.cmp(&b)));
        for &j in order.iter().take(k) {
            let c = row_cost[j];
            if owner[j].is_none_or(|(_, best)| c < best) {
                owner[j] = Some((gi, c));
            }
        }
    }
    owner
        .iter()
        .enumerate()
        .filter_map(|(j, o)| {
            o.map(|(gi, _)| Positive {
                anchor: candidates[j],
                gt: gi,
                iou: ious[gi * n + j] as f32,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_perfect_prediction_is_positive_and_far_anchors_are_not() {
        // One 8x8 grid of stride 8 (64 px); a box 16..32 x 16..32 (centre 24, 24).
        let anchors = anchors(&[((8, 8), 8)]);
        let classes = 2;
        let mut preds = vec![0.0f32; anchors.len() * (5 + classes)];
        // Every anchor predicts a 1-stride box at its own cell; anchor (2, 2) predicts
        // the box exactly: cx = (o0 + 2) 8 = 24 -> o0 = 1, w = exp(o2) 8 = 16.
        let exact = 2 * 8 + 2;
        let row = &mut preds[exact * 7..exact * 7 + 7];
        row.copy_from_slice(&[1.0, 1.0, 2f32.ln(), 2f32.ln(), 3.0, -3.0, 3.0]);
        let gts = [([16.0, 16.0, 32.0, 32.0], 1)];
        let pos = simota(&preds, classes, &anchors, &gts);
        // Sum of the top IoUs: 1 (exact) + small ones < 1 more -> k = 1: only the exact one.
        assert_eq!(pos.len(), 1, "{pos:?}");
        assert_eq!(pos[0].anchor, exact);
        assert!((pos[0].iou - 1.0).abs() < 1e-6);
        // The anchor at (7, 7) is outside both the box and the 2.5-stride centre region.
        assert!(simota(&preds, classes, &anchors[..], &gts)
            .iter()
            .all(|p| p.anchor != 63));
        assert!(simota(&preds, classes, &anchors, &[]).is_empty());
    }
}
