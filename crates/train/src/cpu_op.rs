//! What the training's candle custom ops (`dwconv`, `bias_silu`) share: reading a
//! contiguous `f32` storage, and, for their tests, the check that an op equals a
//! reference built from candle's own ops in value and gradient.

use candle_core::{CpuStorage, Layout};

/// The `f32` values of a contiguous storage; `op` names the op in the error.
pub(crate) fn contiguous<'a>(
    s: &'a CpuStorage,
    l: &Layout,
    op: &str,
) -> candle_core::Result<&'a [f32]> {
    let data = s.as_slice::<f32>()?;
    match l.contiguous_offsets() {
        Some((a, b)) => Ok(&data[a..b]),
        None => candle_core::bail!("{op} needs contiguous tensors"),
    }
}

#[cfg(test)]
pub(crate) mod check {
    use candle_core::{Device, Tensor, Var};
    use semcell_core::rng::SplitMix64;

    /// Seeded values uniform in `[-r, r]`.
    pub fn random(shape: &[usize], seed: u64, r: f64) -> Tensor {
        let mut rng = SplitMix64::stream(seed, 7);
        let n = shape.iter().product();
        let v: Vec<f32> = (0..n).map(|_| rng.uniform(-r, r) as f32).collect();
        Tensor::from_vec(v, shape, &Device::Cpu).unwrap()
    }

    /// The largest absolute difference.
    pub fn max_diff(a: &Tensor, b: &Tensor) -> f32 {
        let d = (a - b).unwrap().abs().unwrap().flatten_all().unwrap();
        d.max(0).unwrap().to_scalar().unwrap()
    }

    /// `ours` equals `theirs` within `value_tol`, and the gradients of
    /// `sum(out * probe)` with respect to each of `vars` within `grad_tol`.
    pub fn same_op(
        ours: Tensor,
        theirs: Tensor,
        vars: &[&Var],
        probe: &Tensor,
        (value_tol, grad_tol): (f32, f32),
    ) {
        assert!(max_diff(&ours, &theirs) < value_tol);
        let grads = |t: Tensor| (t * probe).unwrap().sum_all().unwrap().backward().unwrap();
        let (g1, g2) = (grads(ours), grads(theirs));
        for v in vars {
            let (a, b) = (
                g1.get(v.as_tensor()).unwrap(),
                g2.get(v.as_tensor()).unwrap(),
            );
            assert!(max_diff(a, b) < grad_tol, "{}", max_diff(a, b));
        }
    }
}
