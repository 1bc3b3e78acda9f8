//! The trained head in candle: per level three 1x1 convolutions written as matrix
//! products on anchor-major features (`[rows, channels] x [channels, out]`): `reg`
//! (4) and `obj` (1) on the regression feature, `cls` (C) on the classification
//! feature. `reg` and `obj` start from the base model's weights; `cls` is new: weights
//! uniform in `+-1/sqrt(channels)` (PyTorch's default for a 1x1 conv, seeded
//! SplitMix64), bias `-ln((1 - p) / p)` with prior `p = 0.01` (Lin et al. 2017, Focal
//! Loss, Sec. 4.1; YOLOX's `initialize_biases`).

use candle_core::{DType, Device, Tensor, Var};
use semcell_core::rng::SplitMix64;

use crate::head_graph::{Conv1x1, HeadGraph};
use crate::Result;

/// Prior probability of the fresh classification bias.
pub const PRIOR: f64 = 0.01;

/// The parameters of one level.
pub struct LevelVars {
    /// `[channels, 4]`.
    pub reg_w: Var,
    /// `[4]`.
    pub reg_b: Var,
    /// `[channels, 1]`.
    pub obj_w: Var,
    /// `[1]`.
    pub obj_b: Var,
    /// `[channels, C]`.
    pub cls_w: Var,
    /// `[C]`.
    pub cls_b: Var,
}

/// The head: its levels, classes, device.
pub struct Head {
    /// Levels in output order.
    pub levels: Vec<LevelVars>,
    /// Number of classes `C`.
    pub classes: usize,
    /// Where the tensors live (the CPU).
    pub device: Device,
}

/// A conv's weight `[out][in]` as the `[in, out]` matrix of the product.
fn matrix(c: &Conv1x1, device: &Device) -> Result<(Var, Var)> {
    let mut t = vec![0.0f32; c.out * c.inp];
    for o in 0..c.out {
        for i in 0..c.inp {
            t[i * c.out + o] = c.weight[o * c.inp + i];
        }
    }
    Ok((
        Var::from_tensor(&Tensor::from_vec(t, (c.inp, c.out), device)?)?,
        Var::from_tensor(&Tensor::from_vec(c.bias.clone(), c.out, device)?)?,
    ))
}

impl Head {
    /// A new head for `classes` classes on `graph`'s features, seeded by `seed`.
    pub fn new(graph: &HeadGraph, classes: usize, seed: u64) -> Result<Self> {
        let device = Device::Cpu;
        let mut rng = SplitMix64::stream(seed, 0xc1a5);
        let mut levels = Vec::new();
        for l in &graph.levels {
            let (reg_w, reg_b) = matrix(&l.reg, &device)?;
            let (obj_w, obj_b) = matrix(&l.obj, &device)?;
            let bound = 1.0 / (l.channels as f64).sqrt();
            let cls = Conv1x1 {
                out: classes,
                inp: l.channels,
                weight: (0..classes * l.channels)
                    .map(|_| rng.uniform(-bound, bound) as f32)
                    .collect(),
                bias: vec![-((1.0 - PRIOR) / PRIOR).ln() as f32; classes],
            };
            let (cls_w, cls_b) = matrix(&cls, &device)?;
            levels.push(LevelVars {
                reg_w,
                reg_b,
                obj_w,
                obj_b,
                cls_w,
                cls_b,
            });
        }
        Ok(Self {
            levels,
            classes,
            device,
        })
    }

    /// Every parameter with its checkpoint name (`l0.reg_w`, ...), weights first.
    pub fn named_vars(&self) -> Vec<(String, &Var)> {
        let mut out = Vec::new();
        for (i, l) in self.levels.iter().enumerate() {
            for (n, v) in [
                ("reg_w", &l.reg_w),
                ("obj_w", &l.obj_w),
                ("cls_w", &l.cls_w),
                ("reg_b", &l.reg_b),
                ("obj_b", &l.obj_b),
                ("cls_b", &l.cls_b),
            ] {
                out.push((format!("l{i}.{n}"), v));
            }
        }
        out
    }

    /// Raw predictions `[B, N, 5 + C]` (box, objectness logit, class logits) from
    /// per-level features `[B * A_l, channels]` (cls, reg).
    pub fn forward(&self, features: &[(Tensor, Tensor)], batch: usize) -> Result<Tensor> {
        let mut parts = Vec::with_capacity(self.levels.len());
        for (l, (cls_f, reg_f)) in self.levels.iter().zip(features) {
            let reg = reg_f
                .matmul(l.reg_w.as_tensor())?
                .broadcast_add(l.reg_b.as_tensor())?;
            let obj = reg_f
                .matmul(l.obj_w.as_tensor())?
                .broadcast_add(l.obj_b.as_tensor())?;
            let cls = cls_f
                .matmul(l.cls_w.as_tensor())?
                .broadcast_add(l.cls_b.as_tensor())?;
            let rows = reg.dim(0)? / batch;
            parts.push(Tensor::cat(&[reg, obj, cls], 1)?.reshape((
                batch,
                rows,
                5 + self.classes,
            ))?);
        }
        Ok(Tensor::cat(&parts, 1)?)
    }

    /// A level's trained convolutions as `[out][in]` weights (ONNX's OIHW with 1x1).
    pub fn level_convs(&self, level: usize) -> Result<[Conv1x1; 3]> {
        let l = &self.levels[level];
        let conv = |w: &Var, b: &Var| -> Result<Conv1x1> {
            let (inp, out) = w.as_tensor().dims2()?;
            let wt: Vec<f32> = w.as_tensor().t()?.contiguous()?.flatten_all()?.to_vec1()?;
            Ok(Conv1x1 {
                out,
                inp,
                weight: wt,
                bias: b.as_tensor().to_vec1()?,
            })
        };
        Ok([
            conv(&l.reg_w, &l.reg_b)?,
            conv(&l.obj_w, &l.obj_b)?,
            conv(&l.cls_w, &l.cls_b)?,
        ])
    }
}

/// Features of a batch as candle tensors: per level `(cls, reg)`, `[B * A_l, C_l]`
/// (`channels[l]` = `C_l`).
pub fn batch_features(
    samples: &[&crate::features::Sample],
    channels: &[usize],
    device: &Device,
) -> Result<Vec<(Tensor, Tensor)>> {
    let mut out = Vec::with_capacity(channels.len());
    for (l, &c) in channels.iter().enumerate() {
        let mut pair = Vec::with_capacity(2);
        for k in 0..2 {
            let len = samples[0].features[l][k].len();
            let mut data = Vec::with_capacity(len * samples.len());
            for s in samples {
                data.extend(s.features[l][k].iter().map(|v| v.to_f32()));
            }
            let rows = data.len() / c;
            pair.push(Tensor::from_vec(data, (rows, c), device)?);
        }
        let reg = pair.pop().expect("two");
        let cls = pair.pop().expect("two");
        out.push((cls, reg));
    }
    Ok(out)
}

/// The tensor's values as `f32`.
pub fn values(t: &Tensor) -> Result<Vec<f32>> {
    Ok(t.to_dtype(DType::F32)?.flatten_all()?.to_vec1()?)
}
