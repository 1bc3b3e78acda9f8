//! `SiLU(x + b)` on channel-last features as one candle op with its own backward pass:
//! every branch convolution of a YOLOX head is followed by its (BatchNorm-folded) bias
//! and SiLU, and candle's `broadcast_add`, `silu` and the bias gradient's row sum
//! (a reduction over the strided axis) cost more than the convolutions themselves.
//!
//! **Eq. D.3**: `z = x + b` (per channel), `y = z sigmoid(z)`;
//! `dL/dz = g sigmoid(z) (1 + z (1 - sigmoid(z)))`, `dL/dx = dL/dz`,
//! `dL/db[c] = sum over rows of dL/dz[., c]`.

use candle_core::{CpuStorage, CustomOp2, Layout, Shape, Tensor};

/// The op: `x` `[..., C]` and `b` `[C]`, both `f32`.
pub struct BiasSilu;

/// Eq. D.3's forward.
pub fn bias_silu(x: &Tensor, b: &Tensor) -> candle_core::Result<Tensor> {
    x.apply_op2(b, BiasSilu)
}

fn slice<'a>(s: &'a CpuStorage, l: &Layout) -> candle_core::Result<&'a [f32]> {
    let data = s.as_slice::<f32>()?;
    match l.contiguous_offsets() {
        Some((a, b)) => Ok(&data[a..b]),
        None => candle_core::bail!("bias_silu needs contiguous tensors"),
    }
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
        let (x, b) = (slice(s1, l1)?, slice(s2, l2)?);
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
    use candle_core::{Device, Var};
    use semcell_core::rng::SplitMix64;

    #[test]
    fn forward_and_gradients_equal_candles_own_ops() {
        let mut rng = SplitMix64::stream(3, 1);
        let mut t = |shape: &[usize]| {
            let n = shape.iter().product();
            let v: Vec<f32> = (0..n).map(|_| rng.uniform(-3.0, 3.0) as f32).collect();
            Tensor::from_vec(v, shape, &Device::Cpu).unwrap()
        };
        let (x, b, probe) = (t(&[2, 5, 7]), t(&[7]), t(&[2, 5, 7]));
        let (x, b) = (Var::from_tensor(&x).unwrap(), Var::from_tensor(&b).unwrap());
        let ours = bias_silu(x.as_tensor(), b.as_tensor()).unwrap();
        let theirs = x.broadcast_add(b.as_tensor()).unwrap().silu().unwrap();
        let diff = |a: &Tensor, c: &Tensor| -> f32 {
            let d = (a - c).unwrap().abs().unwrap().flatten_all().unwrap();
            d.max(0).unwrap().to_scalar().unwrap()
        };
        assert!(diff(&ours, &theirs) < 1e-5);
        let g1 = (ours * &probe)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        let g2 = (theirs * &probe)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        for v in [&x, &b] {
            let (a, c) = (
                g1.get(v.as_tensor()).unwrap(),
                g2.get(v.as_tensor()).unwrap(),
            );
            assert!(diff(a, c) < 1e-4, "{}", diff(a, c));
        }
    }
}
