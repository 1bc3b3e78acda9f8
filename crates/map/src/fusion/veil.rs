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
/// (off) or `radius_px` is 0.
pub fn veil_mask(frame: &RgbdFrame, angle_deg: f32, radius_px: u32) -> Option<Image<bool>> {
    if angle_deg <= 0.0 || radius_px == 0 {
        return None;
    }
    let (w, h) = frame.depth.size();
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
        for (i, &z) in depth.iter().enumerate() {
            if !valid(z) || veil[i] {
                continue;
            }
            let (z, t) = (f32::from(z), bound * f32::from(z));
            veil[i] = z - f32::from(min[i]) > t || f32::from(max[i]) - z > t;
        }
    }
    Some(Image::from_vec(w, h, veil).expect("one flag per depth pixel"))
}

/// `op` over the `(2 r + 1)^2` window around each pixel (clipped at the borders) of a
/// row-major `w` x `h` image: rows, then columns.
fn window(v: &[u16], w: usize, h: usize, r: usize, op: fn(u16, u16) -> u16) -> Vec<u16> {
    let mut rows = vec![0u16; v.len()];
    for y in 0..h {
        let row = &v[y * w..(y + 1) * w];
        for x in 0..w {
            let (a, b) = (x.saturating_sub(r), (x + r).min(w - 1));
            rows[y * w + x] = row[a..=b].iter().copied().reduce(op).unwrap_or(row[x]);
        }
    }
    let mut out = rows.clone();
    for y in 0..h {
        let (a, b) = (y.saturating_sub(r), (y + r).min(h - 1));
        for x in 0..w {
            out[y * w + x] = (a..=b).map(|yy| rows[yy * w + x]).reduce(op).unwrap_or(0);
        }
    }
    out
}

#[cfg(test)]
mod tests;
