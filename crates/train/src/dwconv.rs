//! A depthwise 3x3 convolution (stride 1, zero padding 1) on channel-last features, as
//! a candle custom op with its own backward pass: YOLOX's branch convolutions
//! (`DWConv`, `group = channels`) are trained on anchor-major features, where candle's
//! grouped `conv2d` would run one small convolution per channel.
//!
//! **Eq. D.1** (forward), input `x[b, y, x, c]` (`[B, H, W, C]`), weight `w[k, c]` with
//! tap `k = 3 ky + kx` (`[9, C]`, ONNX's `[C, 1, 3, 3]` transposed), `x` zero outside
//! the grid:
//! `out[b, y, x, c] = sum_{ky, kx} x[b, y + ky - 1, x + kx - 1, c] w[3 ky + kx, c]`.
//! **Eq. D.2** (backward), with `g = dL/d out`:
//! `dL/dx[b, y, x, c] = sum_{ky, kx} g[b, y - ky + 1, x - kx + 1, c] w[3 ky + kx, c]` and
//! `dL/dw[k, c] = sum_{b, y, x} x[b, y + ky - 1, x + kx - 1, c] g[b, y, x, c]`.
//! The bias is added outside the op (candle's `broadcast_add`, which has its own
//! gradient). Work is split over the batch on scoped threads.

use candle_core::{CpuStorage, CustomOp2, Layout, Shape, Tensor};

use crate::cpu_op::contiguous;

/// The op; the input is `[B, H, W, C]`, the weight `[9, C]`, both `f32`.
pub struct DepthwiseConv3;

/// Eq. D.1: `x` `[B, H, W, C]`, `w` `[9, C]` -> `[B, H, W, C]`.
pub fn depthwise3(x: &Tensor, w: &Tensor) -> candle_core::Result<Tensor> {
    x.apply_op2(w, DepthwiseConv3)
}

fn dims(l: &Layout) -> candle_core::Result<(usize, usize, usize, usize)> {
    l.shape().dims4()
}

/// Threads for `batch` images: the machine's, at most one per image.
fn workers(batch: usize) -> usize {
    std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(batch)
        .max(1)
}

/// Runs `f(b, out_b)` for every image `b`, `out` split into `batch` equal parts.
fn per_image(out: &mut [f32], batch: usize, f: impl Fn(usize, &mut [f32]) + Sync) {
    let len = out.len() / batch.max(1);
    let per = batch.div_ceil(workers(batch));
    std::thread::scope(|s| {
        for (t, part) in out.chunks_mut(per * len.max(1)).enumerate() {
            let f = &f;
            s.spawn(move || {
                for (i, img) in part.chunks_mut(len.max(1)).enumerate() {
                    f(t * per + i, img);
                }
            });
        }
    });
}

/// Calls `f(dst, src)` for every pixel of an `h x wd` grid whose neighbour at
/// `(dy, dx)` is inside the grid (zero padding: the others add nothing), both as the
/// offsets of their `c` channels.
fn shifted(
    (h, wd, c): (usize, usize, usize),
    (dy, dx): (isize, isize),
    mut f: impl FnMut(usize, usize),
) {
    let x0 = (-dx).max(0) as usize;
    let x1 = (wd as isize - dx.max(0)) as usize;
    for y in 0..h {
        let sy = y as isize + dy;
        if sy < 0 || sy >= h as isize {
            continue;
        }
        for xx in x0..x1 {
            f(
                (y * wd + xx) * c,
                (sy as usize * wd + (xx as isize + dx) as usize) * c,
            );
        }
    }
}

/// Eq. D.1 (`flip = false`) or the input gradient of Eq. D.2 (`flip = true`, the
/// same sum with the taps mirrored) of one image.
fn correlate(x: &[f32], w: &[f32], grid: (usize, usize, usize), flip: bool, out: &mut [f32]) {
    let c = grid.2;
    out.fill(0.0);
    for ky in 0..3 {
        for kx in 0..3 {
            let shift = if flip {
                (1 - ky as isize, 1 - kx as isize)
            } else {
                (ky as isize - 1, kx as isize - 1)
            };
            let tap = &w[(3 * ky + kx) * c..(3 * ky + kx + 1) * c];
            shifted(grid, shift, |dst, src| {
                for ((o, &i), &t) in out[dst..dst + c].iter_mut().zip(&x[src..src + c]).zip(tap) {
                    *o += i * t;
                }
            });
        }
    }
}

/// The weight gradient of Eq. D.2 of one image, added into `dw` (`[9, C]`).
fn weight_grad(x: &[f32], g: &[f32], grid: (usize, usize, usize), dw: &mut [f32]) {
    let c = grid.2;
    for ky in 0..3 {
        for kx in 0..3 {
            let acc = &mut dw[(3 * ky + kx) * c..(3 * ky + kx + 1) * c];
            shifted(grid, (ky as isize - 1, kx as isize - 1), |at, src| {
                for ((a, &i), &gg) in acc.iter_mut().zip(&x[src..src + c]).zip(&g[at..at + c]) {
                    *a += i * gg;
                }
            });
        }
    }
}

impl CustomOp2 for DepthwiseConv3 {
    fn name(&self) -> &'static str {
        "depthwise-conv3"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let (b, h, w, c) = dims(l1)?;
        if l2.shape().dims() != [9, c] {
            candle_core::bail!("depthwise3: weight {:?}, want [9, {c}]", l2.shape());
        }
        let (x, wt) = (
            contiguous(s1, l1, "depthwise3")?,
            contiguous(s2, l2, "depthwise3")?,
        );
        let mut out = vec![0.0f32; b * h * w * c];
        let len = h * w * c;
        per_image(&mut out, b, |i, o| {
            correlate(&x[i * len..(i + 1) * len], wt, (h, w, c), false, o)
        });
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        x: &Tensor,
        w: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>)> {
        let (b, h, wd, c) = x.dims4()?;
        let xs: Vec<f32> = x.flatten_all()?.to_vec1()?;
        let ws: Vec<f32> = w.flatten_all()?.to_vec1()?;
        let gs: Vec<f32> = grad.contiguous()?.flatten_all()?.to_vec1()?;
        let len = h * wd * c;
        let mut dx = vec![0.0f32; b * len];
        per_image(&mut dx, b, |i, o| {
            correlate(&gs[i * len..(i + 1) * len], &ws, (h, wd, c), true, o)
        });
        // Per-thread partial sums of dL/dw, then their sum.
        let threads = workers(b);
        let per = b.div_ceil(threads);
        let mut parts = vec![0.0f32; threads * 9 * c];
        std::thread::scope(|s| {
            for (t, part) in parts.chunks_mut(9 * c).enumerate() {
                let (xs, gs) = (&xs, &gs);
                s.spawn(move || {
                    for i in t * per..((t + 1) * per).min(b) {
                        let r = i * len..(i + 1) * len;
                        weight_grad(&xs[r.clone()], &gs[r], (h, wd, c), part);
                    }
                });
            }
        });
        let mut dw = vec![0.0f32; 9 * c];
        for part in parts.chunks(9 * c) {
            for (a, p) in dw.iter_mut().zip(part) {
                *a += p;
            }
        }
        Ok((
            Some(Tensor::from_vec(dx, x.shape(), x.device())?),
            Some(Tensor::from_vec(dw, (9, c), x.device())?),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cpu_op::check::{random, same_op};
    use candle_core::Var;

    /// candle's own grouped conv2d (NCHW, `[C, 1, 3, 3]`, groups = C) on the same data.
    fn reference(x: &Tensor, w: &Tensor) -> Tensor {
        let c = w.dim(1).unwrap();
        let x = x.permute((0, 3, 1, 2)).unwrap();
        let k = w.t().unwrap().reshape((c, 1, 3, 3)).unwrap();
        x.conv2d(&k, 1, 1, 1, c)
            .unwrap()
            .permute((0, 2, 3, 1))
            .unwrap()
    }

    #[test]
    fn forward_and_gradients_equal_candles_grouped_conv2d() {
        // Odd sizes and 3 images on (probably) 2 threads: the edges and the split.
        let x = Var::from_tensor(&random(&[3, 5, 7, 6], 1, 1.0)).unwrap();
        let w = Var::from_tensor(&random(&[9, 6], 2, 1.0)).unwrap();
        let probe = random(&[3, 5, 7, 6], 3, 1.0);
        let ours = depthwise3(x.as_tensor(), w.as_tensor()).unwrap();
        let theirs = reference(x.as_tensor(), w.as_tensor());
        same_op(ours, theirs, &[&x, &w], &probe, (1e-5, 1e-4));
    }
}
