//! Veil pixels (Eq. F.0): depth pixels at a jump between two surfaces, which a
//! Kinect- or RealSense-like sensor measures between the two ("flying pixels") or on
//! a surface seen edge-on. Their points fill leaves in free space that a later view
//! looks through; the fusion drops them.
//!
//! A pixel `p` of depth `z` is a veil pixel when a pixel `n` with a valid depth `z_n`
//! within Chebyshev distance `d <= r` of it has `|z_n - z| > d (z / f) cot(theta)`:
//! the two points lie `d z / f` apart across the ray and `|z_n - z|` along it, so the
//! surface between them makes an angle under `theta` with the ray (`f` the mean focal
//! length in pixels, `theta` [`super::FusionConfig::veil_angle_deg`], `r`
//! [`super::FusionConfig::veil_radius_px`]). Both sides of a jump are dropped, within
//! `r` pixels of it.
//!
//! Computed per distance `d = 1..r` from the minimum and maximum valid depth of the
//! `(2d + 1)^2` window (separable passes, raw depth units): `z - min > d c z` or
//! `max - z > d c z` with `c = cot(theta) / f`. A neighbour at distance `k < d` also
//! lies in window `d`, but against the larger bound, so the test at `k` decides for it.

use semcell_core::{Image, RgbdFrame};

/// Eq. F.0: the veil pixels of `frame` (module docs); `None` when `angle_deg` is 0
/// (off), `radius_px` is 0 or the frame is empty.
pub fn veil_mask(frame: &RgbdFrame, angle_deg: f32, radius_px: u32) -> Option<Image<bool>> {
    let (w, h) = frame.depth.size();
    if angle_deg <= 0.0 || radius_px == 0 || w == 0 || h == 0 {
        return None;
    }
    let k = &frame.intrinsics;
    let f = 0.5 * (k.fx + k.fy);
    let c = (1.0 / f64::from(angle_deg).to_radians().tan() / f) as f32;
    let depth = frame.depth.pixels();
    let valid = |d: u16| d != 0 && d != u16::MAX;
    // Invalid pixels never win a minimum or a maximum.
    let low: Vec<u16> = depth
        .iter()
        .map(|&d| if valid(d) { d } else { u16::MAX })
        .collect();
    let high: Vec<u16> = depth
        .iter()
        .map(|&d| if valid(d) { d } else { 0 })
        .collect();
    let mut veil = vec![false; depth.len()];
    for d in 1..=radius_px as usize {
        let min = window(&low, w as usize, h as usize, d, u16::min);
        let max = window(&high, w as usize, h as usize, d, u16::max);
        let bound = d as f32 * c;
        // Branch-free, so that it vectorises: an invalid pixel is never a veil, and its
        // window's `u16::MAX` minimum and 0 maximum never make a valid one a veil.
        for (((v, &z), &lo), &hi) in veil.iter_mut().zip(depth).zip(&min).zip(&max) {
            let (zf, t) = (f32::from(z), bound * f32::from(z));
            *v |= valid(z) & ((zf - f32::from(lo) > t) | (f32::from(hi) - zf > t));
        }
    }
    Some(Image::from_vec(w, h, veil).expect("one flag per depth pixel"))
}

/// `op` over the `(2 r + 1)^2` window around each pixel (clipped at the borders) of a
/// row-major `w` x `h` image: rows, then columns (whole rows at a time).
fn window(
    v: &[u16],
    w: usize,
    h: usize,
    r: usize,
    op: impl Fn(u16, u16) -> u16 + Copy,
) -> Vec<u16> {
    // Along each row: the row shifted by 1..=r pixels either way, pixel by pixel.
    let mut rows = v.to_vec();
    for (src, dst) in v.chunks_exact(w).zip(rows.chunks_exact_mut(w)) {
        for k in 1..=r.min(w - 1) {
            for (d, &q) in dst[..w - k].iter_mut().zip(&src[k..]) {
                *d = op(*d, q);
            }
            for (d, &q) in dst[k..].iter_mut().zip(&src[..w - k]) {
                *d = op(*d, q);
            }
        }
    }
    let mut out = vec![0u16; v.len()];
    for (y, dst) in out.chunks_exact_mut(w).enumerate() {
        let (a, b) = (y.saturating_sub(r), (y + r).min(h - 1));
        dst.copy_from_slice(&rows[a * w..(a + 1) * w]);
        for src in rows[(a + 1) * w..(b + 1) * w].chunks_exact(w) {
            for (d, &q) in dst.iter_mut().zip(src) {
                *d = op(*d, q);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;
