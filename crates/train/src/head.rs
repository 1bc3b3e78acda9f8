//! The trained head in candle: per level three 1x1 convolutions written as matrix
//! products on anchor-major features (`[rows, channels] x [channels, out]`): `reg`
//! (4) and `obj` (1) on the regression feature, `cls` (C) on the classification
//! feature. `reg` and `obj` start from the base model's weights; `cls` is new: weights
//! uniform in `+-1/sqrt(channels)` (PyTorch's default for a 1x1 conv, seeded
//! SplitMix64), bias `-ln((1 - p) / p)` with prior `p = 0.01` (Lin et al. 2017, Focal
//! Loss, Sec. 4.1; YOLOX's `initialize_biases`).
//!
//! With the branches trained too (`TrainConfig::branches`), each level also holds the
//! pretrained `cls_convs` and `reg_convs` (`branch_graph`): per block the depthwise 3x3
//! convolution (Eq. D.1, `dwconv`) and the 1x1 convolution as a product, each with its
//! bias and SiLU, `x sigmoid(x)`, on the stem feature `[B, gh, gw, C]`. With the stems
//! trained as well (`TrainConfig::stems`), each level starts from its pretrained 1x1
//! stem, `SiLU(x W + b)` on the cached stem input (the feature pyramid's output).

use candle_core::{DType, Device, Tensor, Var};
use semcell_core::rng::SplitMix64;

use crate::bias_silu::bias_silu;
use crate::branch_graph::Block;
pub use crate::branch_vars::BlockVars;
use crate::head_graph::{Conv1x1, HeadGraph};
use crate::{Depth, Result};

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
    /// The trained branches, `(cls, reg)` blocks, and the grid `(gw, gh)`.
    pub branches: Option<LevelBranches>,
    /// The trained stem, `[C_in, C]` and `[C]`.
    pub stem: Option<(Var, Var)>,
}

/// A product's `[in, out]` matrix and bias back as a 1x1 convolution.
pub(crate) fn conv_of(w: &Var, b: &Var) -> Result<Conv1x1> {
    let (inp, out) = w.as_tensor().dims2()?;
    let wt: Vec<f32> = w.as_tensor().t()?.contiguous()?.flatten_all()?.to_vec1()?;
    Ok(Conv1x1 {
        out,
        inp,
        weight: wt,
        bias: b.as_tensor().to_vec1()?,
    })
}

/// A level's trained branches: the `cls` blocks, the `reg` blocks, the grid `(gw, gh)`.
pub type LevelBranches = (Vec<BlockVars>, Vec<BlockVars>, (usize, usize));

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
pub(crate) fn matrix(c: &Conv1x1, device: &Device) -> Result<(Var, Var)> {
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
    /// A new head for `classes` classes on `graph`'s features, seeded by `seed`, with
    /// the branch convolutions (and the stems) among its parameters as `depth` says
    /// (they must have been found: [`HeadGraph::features`] says why not).
    pub fn new(graph: &HeadGraph, classes: usize, seed: u64, depth: Depth) -> Result<Self> {
        graph.features(depth)?;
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
            let branches = match (&l.branches, depth.branches()) {
                (Ok(b), true) => {
                    let vars = |bs: &[Block]| -> Result<Vec<BlockVars>> {
                        bs.iter().map(|b| BlockVars::new(b, &device)).collect()
                    };
                    Some((vars(&b.cls)?, vars(&b.reg)?, l.grid))
                }
                _ => None,
            };
            let stem = match (&l.stem, depth.stems()) {
                (Ok(s), true) => Some(matrix(&s.conv, &device)?),
                _ => None,
            };
            levels.push(LevelVars {
                branches,
                stem,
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
            if let Some((w, b)) = &l.stem {
                out.push((format!("l{i}.branch.stem_w"), w));
                out.push((format!("l{i}.branch.stem_b"), b));
            }
            if let Some((cls, reg, _)) = &l.branches {
                for (side, blocks) in [("cls", cls), ("reg", reg)] {
                    for (k, b) in blocks.iter().enumerate() {
                        for (n, v) in [
                            ("dw_w", &b.dw_w),
                            ("pw_w", &b.pw_w),
                            ("dw_b", &b.dw_b),
                            ("pw_b", &b.pw_b),
                        ] {
                            out.push((format!("l{i}.branch.{side}{k}.{n}"), v));
                        }
                    }
                }
            }
        }
        out
    }

    /// Whether a name of [`Head::named_vars`] is a branch convolution's or a stem's
    /// (trained at `TrainConfig::branch_lr`).
    pub fn is_branch(name: &str) -> bool {
        name.contains(".branch.")
    }

    /// Whether the branch convolutions are parameters.
    pub fn trains_branches(&self) -> bool {
        self.levels.iter().any(|l| l.branches.is_some())
    }

    /// How far back the head's parameters reach.
    pub fn depth(&self) -> Depth {
        if self.levels.iter().any(|l| l.stem.is_some()) {
            Depth::Stems
        } else if self.trains_branches() {
            Depth::Branches
        } else {
            Depth::Head
        }
    }

    /// The features of a level that the 1x1 predictions read, `(cls, reg)` `[B * A, C]`:
    /// the cached ones, or the branches run on the cached stem (or on the stem run on
    /// its cached input).
    fn branch_features(
        &self,
        l: &LevelVars,
        features: &[Tensor],
        batch: usize,
    ) -> Result<(Tensor, Tensor)> {
        let Some((cls, reg, (gw, gh))) = &l.branches else {
            return Ok((features[0].clone(), features[1].clone()));
        };
        let stem = match &l.stem {
            Some((w, b)) => bias_silu(&features[0].matmul(w.as_tensor())?, b.as_tensor())?,
            None => features[0].clone(),
        };
        let c = stem.dim(1)?;
        let stem = stem.reshape((batch, *gh, *gw, c))?;
        let run = |blocks: &[BlockVars]| -> Result<Tensor> {
            let mut x = stem.clone();
            for b in blocks {
                x = b.forward(&x)?;
            }
            Ok(x.reshape((batch * gh * gw, c))?)
        };
        Ok((run(cls)?, run(reg)?))
    }

    /// Raw predictions `[B, N, 5 + C]` (box, objectness logit, class logits) from
    /// per-level features `[B * A_l, channels]` (`[cls, reg]`, `[stem]` when the
    /// branches are trained, `[stem input]` when the stems are too).
    pub fn forward(&self, features: &[Vec<Tensor>], batch: usize) -> Result<Tensor> {
        let mut parts = Vec::with_capacity(self.levels.len());
        for (l, f) in self.levels.iter().zip(features) {
            let (cls_f, reg_f) = self.branch_features(l, f, batch)?;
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
        Ok([
            conv_of(&l.reg_w, &l.reg_b)?,
            conv_of(&l.obj_w, &l.obj_b)?,
            conv_of(&l.cls_w, &l.cls_b)?,
        ])
    }

    /// A level's trained stem as a 1x1 convolution, if it is trained.
    pub fn level_stem(&self, level: usize) -> Result<Option<Conv1x1>> {
        self.levels[level]
            .stem
            .as_ref()
            .map(|(w, b)| conv_of(w, b))
            .transpose()
    }

    /// A level's trained branches `(cls, reg)` in ONNX layouts, if they are trained.
    pub fn level_branches(&self, level: usize) -> Result<Option<(Vec<Block>, Vec<Block>)>> {
        let Some((cls, reg, _)) = &self.levels[level].branches else {
            return Ok(None);
        };
        let blocks = |bs: &[BlockVars]| bs.iter().map(BlockVars::block).collect::<Result<Vec<_>>>();
        Ok(Some((blocks(cls)?, blocks(reg)?)))
    }
}

/// Features of a batch as candle tensors: per level its features (`[cls, reg]`,
/// `[stem]` or `[stem input]`), `[B * A_l, C_l]` each (`channels[l]` = `C_l`).
pub fn batch_features(
    samples: &[&crate::features::Sample],
    channels: &[usize],
    device: &Device,
) -> Result<Vec<Vec<Tensor>>> {
    let mut out = Vec::with_capacity(channels.len());
    for (l, &c) in channels.iter().enumerate() {
        let mut level = Vec::new();
        for k in 0..samples[0].features[l].len() {
            let len = samples[0].features[l][k].len();
            let mut data = Vec::with_capacity(len * samples.len());
            for s in samples {
                data.extend(s.features[l][k].iter().map(|v| v.to_f32()));
            }
            let rows = data.len() / c;
            level.push(Tensor::from_vec(data, (rows, c), device)?);
        }
        out.push(level);
    }
    Ok(out)
}

/// The tensor's values as `f32`.
pub fn values(t: &Tensor) -> Result<Vec<f32>> {
    Ok(t.to_dtype(DType::F32)?.flatten_all()?.to_vec1()?)
}
