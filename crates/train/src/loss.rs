//! YOLOX's training loss on one batch (Ge et al. 2021, Sec. 2.1;
//! `yolox/models/yolo_head.py` `get_losses`, `yolox/models/losses.py` `IOUloss`):
//!
//! Eq. L.1 `L = (5 L_iou + L_obj + L_cls) / max(1, N_pos)`, with
//! - `L_iou = sum_pos (1 - IoU(b_pred, b_gt)^2)` (YOLOX's `IOUloss`, `loss_type="iou"`),
//! - `L_obj = sum_all BCE(obj, [anchor is positive])` over every anchor,
//! - `L_cls = sum_pos sum_k BCE(cls_k, onehot_k(gt) IoU)` (the IoU-aware target),
//!
//! `BCE(x, t) = max(x, 0) - x t + ln(1 + exp(-|x|))` on logits (the stable form of
//! `-t ln sigmoid(x) - (1 - t) ln(1 - sigmoid(x))`). Positives come from
//! [`crate::assign::simota`] on the detached predictions.

use candle_core::{Device, Tensor};

use crate::assign::{simota, Anchor};
use crate::features::Sample;
use crate::head::values;
use crate::Result;

/// Weight of the box term (YOLOX's `reg_weight`).
pub const IOU_WEIGHT: f64 = 5.0;

/// The batch loss and its parts, for the progress line and the history.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LossParts {
    /// Eq. L.1.
    pub total: f64,
    /// `L_iou / N_pos`.
    pub iou: f64,
    /// `L_obj / N_pos`.
    pub obj: f64,
    /// `L_cls / N_pos`.
    pub cls: f64,
    /// Positive anchors.
    pub positives: usize,
}

fn bce_sum(logits: &Tensor, targets: &Tensor) -> Result<Tensor> {
    let soft = logits.abs()?.neg()?.exp()?.affine(1.0, 1.0)?.log()?;
    Ok((logits.relu()? - (logits * targets)?)?
        .add(&soft)?
        .sum_all()?)
}

/// Eq. L.1 for predictions `[B, N, 5 + C]` of `samples` over `anchors`.
pub fn yolox_loss(
    preds: &Tensor,
    samples: &[&Sample],
    anchors: &[Anchor],
    device: &Device,
) -> Result<(Tensor, LossParts)> {
    let (batch, n, width) = preds.dims3()?;
    let classes = width - 5;
    let flat = preds.reshape((batch * n, width))?;
    let detached = values(&flat.detach())?;
    let mut rows = Vec::new();
    let mut obj_target = vec![0.0f32; batch * n];
    let mut cls_target = Vec::new();
    let mut gt_boxes = Vec::new();
    let mut grid = Vec::new();
    for (b, s) in samples.iter().enumerate() {
        let preds_b = &detached[b * n * width..(b + 1) * n * width];
        for p in simota(preds_b, classes, anchors, &s.boxes) {
            let row = b * n + p.anchor;
            rows.push(row as u32);
            obj_target[row] = 1.0;
            let mut t = vec![0.0f32; classes];
            t[s.boxes[p.gt].1] = p.iou;
            cls_target.extend(t);
            gt_boxes.extend(s.boxes[p.gt].0.map(|v| v as f32));
            let a = anchors[p.anchor];
            grid.extend([a.gx, a.gy, a.stride]);
        }
    }
    let positives = rows.len();
    let norm = positives.max(1) as f64;
    let obj_logits = flat.narrow(1, 4, 1)?.squeeze(1)?;
    let obj_t = Tensor::from_vec(obj_target, batch * n, device)?;
    let l_obj = bce_sum(&obj_logits, &obj_t)?;
    let (l_iou, l_cls) = if positives == 0 {
        let zero = Tensor::zeros((), candle_core::DType::F32, device)?;
        (zero.clone(), zero)
    } else {
        let idx = Tensor::from_vec(rows, positives, device)?;
        let pos = flat.index_select(&idx, 0)?;
        let grid = Tensor::from_vec(grid, (positives, 3), device)?;
        let (gx, gy, s) = (
            grid.narrow(1, 0, 1)?,
            grid.narrow(1, 1, 1)?,
            grid.narrow(1, 2, 1)?,
        );
        // The yolox decoder: cx = (o0 + gx) s, w = exp(o2) s.
        let cx = ((pos.narrow(1, 0, 1)? + gx)? * &s)?;
        let cy = ((pos.narrow(1, 1, 1)? + gy)? * &s)?;
        let w = (pos.narrow(1, 2, 1)?.clamp(-20.0, 20.0)?.exp()? * &s)?;
        let h = (pos.narrow(1, 3, 1)?.clamp(-20.0, 20.0)?.exp()? * &s)?;
        let g = Tensor::from_vec(gt_boxes, (positives, 4), device)?;
        let (gx0, gy0, gx1, gy1) = (
            g.narrow(1, 0, 1)?,
            g.narrow(1, 1, 1)?,
            g.narrow(1, 2, 1)?,
            g.narrow(1, 3, 1)?,
        );
        let half_w = w.affine(0.5, 0.0)?;
        let half_h = h.affine(0.5, 0.0)?;
        let px0 = (&cx - &half_w)?;
        let px1 = (&cx + &half_w)?;
        let py0 = (&cy - &half_h)?;
        let py1 = (&cy + &half_h)?;
        let iw = (px1.minimum(&gx1)? - px0.maximum(&gx0)?)?.relu()?;
        let ih = (py1.minimum(&gy1)? - py0.maximum(&gy0)?)?.relu()?;
        let inter = (iw * ih)?;
        let area_g = ((&gx1 - &gx0)? * (&gy1 - &gy0)?)?;
        let union = (((w * h)? + area_g)? - &inter)?.affine(1.0, 1e-16)?;
        let iou = (inter / union)?;
        let l_iou = iou.sqr()?.neg()?.affine(1.0, 1.0)?.sum_all()?;
        let cls_logits = pos.narrow(1, 5, classes)?;
        let cls_t = Tensor::from_vec(cls_target, (positives, classes), device)?;
        (l_iou, bce_sum(&cls_logits, &cls_t)?)
    };
    let total = ((l_iou.affine(IOU_WEIGHT, 0.0)? + &l_obj)? + &l_cls)?.affine(1.0 / norm, 0.0)?;
    let scalar = |t: &Tensor| -> Result<f64> { Ok(t.to_scalar::<f32>()? as f64 / norm) };
    let parts = LossParts {
        total: total.to_scalar::<f32>()? as f64,
        iou: scalar(&l_iou)?,
        obj: scalar(&l_obj)?,
        cls: scalar(&l_cls)?,
        positives,
    };
    Ok((total, parts))
}
