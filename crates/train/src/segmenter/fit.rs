//! The new classifier in candle and its training: a 1x1 convolution written as a
//! matrix product on cell-major features (`[cells, channels] x [channels, classes]`),
//! per-cell softmax cross-entropy (Eq. S.1), AdamW ([`crate::optim`]) with the
//! warm-up + cosine rate, and the grid-level confusion matrix for validation.
//!
//! Eq. S.1 `L = -(sum_{i in V} w_{t_i} log softmax(z_i)_{t_i}) / sum_{i in V} w_{t_i}`,
//! `z_i = W^T f_i + b`, over the cells `V` whose target is not void, with median
//! frequency balancing (Eigen & Fergus 2015, "Predicting Depth, Surface Normals and
//! Semantic Labels", Sec. 4.2.2): `w_c = median_k(freq_k) / freq_c`, `freq_c` the share
//! of class `c` among the training cells (classes without cells get weight 0), so
//! that the background, most of every crop, does not drown the tools.
//!
//! The start: the background row is the base model's background classifier (VOC's
//! class 0), every other row zero, so the first epoch starts from "all background" and
//! no class is favoured.

use candle_core::{DType, Device, Tensor, Var};
use half::f16;
use semcell_core::rng::SplitMix64;
use semcell_metrics::masks::ConfusionMatrix;

use super::data::{CropSample, IGNORE};
use crate::optim::{rate, AdamW};
use crate::Result;

/// The classifier's parameters.
pub struct SegHead {
    /// `[channels, classes]`.
    pub w: Var,
    /// `[classes]`.
    pub b: Var,
    /// Feature channels.
    pub channels: usize,
    /// Classes, background included.
    pub classes: usize,
}

impl SegHead {
    /// The start (module docs) from the base's background row `bg_w` (`channels`) and
    /// bias `bg_b`.
    pub fn new(channels: usize, classes: usize, bg_w: &[f32], bg_b: f32) -> Result<Self> {
        let mut w = vec![0.0f32; channels * classes];
        for (c, &v) in bg_w.iter().enumerate() {
            w[c * classes] = v;
        }
        let mut b = vec![0.0f32; classes];
        b[0] = bg_b;
        let dev = Device::Cpu;
        Ok(Self {
            w: Var::from_tensor(&Tensor::from_vec(w, (channels, classes), &dev)?)?,
            b: Var::from_tensor(&Tensor::from_vec(b, classes, &dev)?)?,
            channels,
            classes,
        })
    }

    /// The named parameters (AdamW decays the `_w` ones).
    pub fn vars(&self) -> Vec<(String, &Var)> {
        vec![("cls_w".into(), &self.w), ("cls_b".into(), &self.b)]
    }

    /// Logits `[rows, classes]` of features `[rows, channels]`.
    pub fn logits(&self, x: &Tensor) -> Result<Tensor> {
        Ok(x.matmul(self.w.as_tensor())?
            .broadcast_add(self.b.as_tensor())?)
    }

    /// The weights as the ONNX convolution holds them: `[classes][channels]` and bias.
    pub fn to_conv(&self) -> Result<(Vec<f32>, Vec<f32>)> {
        let w: Vec<f32> = self.w.as_tensor().t()?.flatten_all()?.to_vec1()?;
        Ok((w, self.b.as_tensor().to_vec1()?))
    }
}

/// The features of `batch` stacked as `[rows, channels]` `f32`, and their targets.
fn stack(batch: &[&CropSample], channels: usize) -> Result<(Tensor, Vec<u16>)> {
    let feats: Vec<f16> = batch
        .iter()
        .flat_map(|s| s.features.iter().copied())
        .collect();
    let rows = feats.len() / channels;
    let x = Tensor::from_vec(feats, (rows, channels), &Device::Cpu)?.to_dtype(DType::F32)?;
    let t = batch
        .iter()
        .flat_map(|s| s.targets.iter().copied())
        .collect();
    Ok((x, t))
}

/// Eq. S.1's class weights from the training targets.
pub fn class_weights(samples: &[CropSample], classes: usize) -> Vec<f32> {
    let mut counts = vec![0u64; classes];
    for t in samples.iter().flat_map(|s| &s.targets) {
        if *t != IGNORE {
            counts[*t as usize] += 1;
        }
    }
    let total = counts.iter().sum::<u64>().max(1) as f64;
    let mut seen: Vec<f64> = counts
        .iter()
        .filter(|&&n| n > 0)
        .map(|&n| n as f64 / total)
        .collect();
    seen.sort_by(f64::total_cmp);
    let median = seen.get(seen.len() / 2).copied().unwrap_or(1.0);
    counts
        .iter()
        .map(|&n| match n {
            0 => 0.0,
            n => (median / (n as f64 / total)) as f32,
        })
        .collect()
}

/// Eq. S.1 on logits `[rows, classes]` and targets, with class weights `weights`.
pub fn cross_entropy(logits: &Tensor, targets: &[u16], weights: &[f32]) -> Result<Tensor> {
    let classes = weights.len();
    let mut onehot = vec![0.0f32; targets.len() * classes];
    let mut total = 0.0f64;
    for (i, &t) in targets.iter().enumerate() {
        if t != IGNORE {
            onehot[i * classes + t as usize] = weights[t as usize];
            total += weights[t as usize] as f64;
        }
    }
    let onehot = Tensor::from_vec(onehot, (targets.len(), classes), &Device::Cpu)?;
    let logp = candle_nn::ops::log_softmax(logits, 1)?;
    let scale = if total > 0.0 { -1.0 / total } else { 0.0 };
    Ok((logp * onehot)?.sum_all()?.affine(scale, 0.0)?)
}

/// One epoch over `samples` (class weights `weights`, Eq. S.1) in a seeded order, in batches of `batch` crops; steps
/// `first_step..` of `total_steps` of the rate schedule. Returns the mean loss.
#[allow(clippy::too_many_arguments)]
pub fn epoch(
    head: &SegHead,
    opt: &mut AdamW,
    samples: &[CropSample],
    weights: &[f32],
    batch: usize,
    (lr, first_step, total_steps, warmup): (f64, u64, u64, u64),
    seed: u64,
    mut step: impl FnMut(f64),
) -> Result<f64> {
    let mut order: Vec<usize> = (0..samples.len()).collect();
    SplitMix64::new(seed).shuffle(&mut order);
    let (mut sum, mut n) = (0.0, 0usize);
    for (k, chunk) in order.chunks(batch.max(1)).enumerate() {
        let group: Vec<&CropSample> = chunk.iter().map(|&i| &samples[i]).collect();
        let (x, t) = stack(&group, head.channels)?;
        let loss = cross_entropy(&head.logits(&x)?, &t, weights)?;
        let grads = loss.backward()?;
        let at = rate(lr, first_step + k as u64, total_steps, warmup);
        opt.step(&head.vars(), &grads, at)?;
        let l = loss.to_scalar::<f32>()? as f64;
        sum += l;
        n += 1;
        step(l);
    }
    Ok(sum / n.max(1) as f64)
}

/// The grid-level confusion matrix of `head` on `samples` (argmax per cell against the
/// cell targets; void cells ignored).
pub fn confusion(head: &SegHead, samples: &[CropSample]) -> Result<ConfusionMatrix> {
    let mut m = ConfusionMatrix::new(&[IGNORE]);
    for chunk in samples.chunks(32) {
        let group: Vec<&CropSample> = chunk.iter().collect();
        let (x, t) = stack(&group, head.channels)?;
        let pred: Vec<u32> = head.logits(&x)?.argmax(1)?.to_vec1()?;
        let n = t.len() as u32;
        let gt = semcell_core::Image::from_vec(n, 1, t).expect("one target per row");
        let pr = semcell_core::Image::from_vec(n, 1, pred.iter().map(|&p| p as u16).collect())
            .expect("one prediction per row");
        m.add(&gt, &pr, "valid cells").expect("same sizes");
    }
    Ok(m)
}
