//! `SiLU(x + b)` on channel-last features as one candle op with its own backward pass:
//! every branch convolution of a YOLOX head is followed by its (BatchNorm-folded) bias
//! and SiLU, and candle's `broadcast_add`, `silu` and the bias gradient's row sum
//! (a reduction over the strided axis) cost more than the convolutions themselves.
//!
//! **Eq. D.3**: `z = x + b` (per channel), `y = z sigmoid(z)`;
//! `dL/dz = g sigmoid(z) (1 + z (1 - sigmoid(z)))`, `dL/dx = dL/dz`,
//! `dL/db[c] = sum over rows of dL/dz[., c]`.

use candle_core::{CpuStorage, CustomOp2, Layout, Shape, Tensor};

use crate::cpu_op::contiguous;

/// The op: `x` `[..., C]` and `b` `[C]`, both `f32`.
pub struct BiasSilu;

/// Eq. D.3's forward.
pub fn bias_silu(x: &Tensor, b: &Tensor) -> candle_core::Result<Tensor> {
    x.apply_op2(b, BiasSilu)
}

fn sigmoid(z: f32) -> f32 {
    1.0 / (1.0 + (-z).exp())
}

impl CustomOp2 for BiasSilu {
    fn name(&self) -> &'static str {
        "bias-silu"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let c = *l1.shape().dims().last().unwrap_or(&0);
        if l2.shape().dims() != [c] {
            candle_core::bail!("bias_silu: bias {:?}, want [{c}]", l2.shape());
        }
        let (x, b) = (
            contiguous(s1, l1, "bias_silu")?,
            contiguous(s2, l2, "bias_silu")?,
        );
        let out = x
            .chunks_exact(c.max(1))
            .flat_map(|row| {
                row.iter().zip(b).map(|(&v, &bb)| {
                    let z = v + bb;
                    z * sigmoid(z)
                })
            })
            .collect();
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        b: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>)> {
        let c = b.dim(0)?;
        let xs: Vec<f32> = x.flatten_all()?.to_vec1()?;
        let bs: Vec<f32> = b.to_vec1()?;
        let gs: Vec<f32> = grad.contiguous()?.flatten_all()?.to_vec1()?;
        let mut dx = vec![0.0f32; xs.len()];
        let mut db = vec![0.0f32; c];
        for ((row, g), d) in xs
            .chunks_exact(c)
            .zip(gs.chunks_exact(c))
            .zip(dx.chunks_exact_mut(c))
        {
            for k in 0..c {
                let z = row[k] + bs[k];
                let s = sigmoid(z);
                let dz = g[k] * s * (1.0 + z * (1.0 - s));
                d[k] = dz;
                db[k] += dz;
            }
        }
        Ok((
            Some(Tensor::from_vec(dx, x.shape(), x.device())?),
            Some(Tensor::from_vec(db, c, x.device())?),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu_op::check::{random, same_op};
    use candle_core::Var;

    #[test]
    fn forward_and_gradients_equal_candles_own_ops() {
        let x = Var::from_tensor(&random(&[2, 5, 7], 1, 3.0)).unwrap();
        let b = Var::from_tensor(&random(&[7], 2, 3.0)).unwrap();
        let probe = random(&[2, 5, 7], 3, 3.0);
        let ours = bias_silu(x.as_tensor(), b.as_tensor()).unwrap();
        let theirs = x.broadcast_add(b.as_tensor()).unwrap().silu().unwrap();
        same_op(ours, theirs, &[&x, &b], &probe, (1e-5, 1e-4));
    }
}
