//! AdamW (Loshchilov & Hutter 2019, "Decoupled Weight Decay Regularization",
//! Algorithm 2) with its moments kept, so a checkpoint resumes exactly, and the
//! learning-rate schedule.
//!
//! Eq. O.1, per parameter `theta` with gradient `g`, step `t` (from 1):
//! `m = b1 m + (1 - b1) g`, `v = b2 v + (1 - b2) g^2`,
//! `theta -= lr (m / (1 - b1^t) / (sqrt(v / (1 - b2^t)) + eps) + wd theta)`,
//! weight decay `wd` on weights only (not biases). `b1 = 0.9`, `b2 = 0.999`,
//! `eps = 1e-8` (PyTorch's defaults).
//!
//! Eq. O.2, the rate at step `t` of `T`: linear warm-up over the first `W` steps
//! (`lr t / W`), then cosine `lr_min + (lr - lr_min) (1 + cos(pi (t - W) / (T - W))) / 2`
//! with `lr_min = lr / 20` (YOLOX's `yoloxwarmcos` schedule, `min_lr_ratio` 0.05).

use std::collections::HashMap;

use candle_core::{backprop::GradStore, Tensor, Var};

use crate::Result;

const B1: f64 = 0.9;
const B2: f64 = 0.999;
const EPS: f64 = 1e-8;

/// AdamW's state: first and second moments per parameter name, and the step.
pub struct AdamW {
    /// `(m, v)` by parameter name.
    pub moments: HashMap<String, (Tensor, Tensor)>,
    /// Steps taken.
    pub step: u64,
    /// Weight decay.
    pub weight_decay: f64,
    /// Learning-rate factors by parameter name (1 when absent): the pretrained branch
    /// convolutions learn slower than the new head.
    pub lr_scale: HashMap<String, f64>,
}

impl AdamW {
    /// Zero moments for `vars`.
    pub fn new(vars: &[(String, &Var)], weight_decay: f64) -> Result<Self> {
        let mut moments = HashMap::new();
        for (name, v) in vars {
            let z = v.as_tensor().zeros_like()?;
            moments.insert(name.clone(), (z.clone(), z));
        }
        Ok(Self {
            moments,
            step: 0,
            weight_decay,
            lr_scale: HashMap::new(),
        })
    }

    /// One step of Eq. O.1 at rate `lr`.
    pub fn step(&mut self, vars: &[(String, &Var)], grads: &GradStore, lr: f64) -> Result<()> {
        self.step += 1;
        let t = self.step as i32;
        let (c1, c2) = (1.0 - B1.powi(t), 1.0 - B2.powi(t));
        for (name, var) in vars {
            let Some(g) = grads.get(var.as_tensor()) else {
                continue;
            };
            // Detached: a gradient computed through other parameters (the branches'
            // products) carries its op history, which the moments would otherwise keep
            // alive step after step (20 GB after an epoch of branch training).
            let g = g.detach();
            let (m, v) = self.moments.get_mut(name).expect("moments for every var");
            *m = (m.affine(B1, 0.0)? + g.affine(1.0 - B1, 0.0)?)?;
            *v = (v.affine(B2, 0.0)? + g.sqr()?.affine(1.0 - B2, 0.0)?)?;
            let update =
                (m.affine(1.0 / c1, 0.0)? / v.affine(1.0 / c2, 0.0)?.sqrt()?.affine(1.0, EPS)?)?;
            let decay = if name.ends_with("_w") {
                self.weight_decay
            } else {
                0.0
            };
            let lr = lr * self.lr_scale.get(name).copied().unwrap_or(1.0);
            let theta = var.as_tensor();
            let next = (theta.affine(1.0 - lr * decay, 0.0)? - update.affine(lr, 0.0)?)?;
            var.set(&next)?;
        }
        Ok(())
    }
}

/// Eq. O.2: the rate at step `t` (0-based) of `total`, `warmup` steps of warm-up.
pub fn rate(lr: f64, t: u64, total: u64, warmup: u64) -> f64 {
    if t < warmup {
        return lr * (t + 1) as f64 / warmup as f64;
    }
    let min = lr * 0.05;
    let span = total.saturating_sub(warmup).max(1) as f64;
    let x = ((t - warmup) as f64 / span).min(1.0);
    min + (lr - min) * (1.0 + (std::f64::consts::PI * x).cos()) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_warms_up_then_decays_to_a_twentieth() {
        assert_eq!(rate(1.0, 0, 100, 10), 0.1);
        assert_eq!(rate(1.0, 9, 100, 10), 1.0);
        assert_eq!(rate(1.0, 10, 100, 10), 1.0);
        assert!((rate(1.0, 55, 100, 10) - 0.525).abs() < 1e-12);
        assert!((rate(1.0, 100, 100, 10) - 0.05).abs() < 1e-12);
    }

    #[test]
    fn adamw_first_step_moves_by_lr_against_the_gradient() {
        // The first step's update is m / sqrt(v) = g / |g| = sign(g): exactly -lr for
        // a positive gradient (plus decay lr wd theta on a weight).
        let w = Var::new(&[2.0f32], &candle_core::Device::Cpu).unwrap();
        let vars = vec![("a_w".to_string(), &w)];
        let mut opt = AdamW::new(&vars, 0.5).unwrap();
        let loss = (w.as_tensor() * 3.0).unwrap().sum_all().unwrap();
        let grads = loss.backward().unwrap();
        opt.step(&vars, &grads, 0.1).unwrap();
        let got: Vec<f32> = w.as_tensor().to_vec1().unwrap();
        // 2 (1 - 0.1 * 0.5) - 0.1 * 3 / (3 + 1e-8) = 1.9 - 0.1.
        assert!((got[0] - 1.8).abs() < 1e-6, "{got:?}");
    }
}
