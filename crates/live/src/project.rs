//! Instances seen from a new view: their core cells projected into the image (for
//! association by mask overlap) and tested against the measured depth (change
//! detection).
//!
//! # Coordinate system
//! Cells in the world frame, projected with the frame's `camera_from_world` and
//! intrinsics (pixel centres at integers).

use semcell_core::glam::DVec3;
use semcell_core::{LabelImage, Mask, RgbdFrame, LABEL_NONE};
use semcell_map::octree::{KeyCoder, OcTreeKey};

/// How one instance's cells meet one frame's depth.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DepthVotes {
    /// Cells whose pixel measures something nearer (occluded: ignored).
    pub in_front: usize,
    /// Cells whose pixel measures farther (seen through: the place is empty).
    pub seen_through: usize,
    /// Cells at the measured surface whose pixel another class was perceived at.
    pub other_class: usize,
    /// Cells at the measured surface whose pixel shows its class or nothing.
    pub at_surface: usize,
}

impl DepthVotes {
    /// Cells that met a measurement.
    pub fn total(&self) -> usize {
        self.in_front + self.seen_through + self.other_class + self.at_surface
    }

    /// The frame's verdict: `None` when too few cells met a measurement or most are
    /// occluded; `Some(true)` when most of the rest say the place is empty (seen
    /// through, or another class perceived at the surface), `Some(false)` otherwise.
    pub fn verdict(&self, min_cells: usize) -> Option<bool> {
        let n = self.total();
        if n < min_cells || 2 * self.in_front > n {
            return None;
        }
        let empty = self.seen_through + self.other_class;
        Some(2 * empty > n - self.in_front)
    }
}

/// A cell centre in the camera frame and its pixel, `None` behind the camera or out
/// of the image (with a margin of `margin` pixels).
fn pixel_of(frame: &RgbdFrame, p_world: DVec3, margin: f64) -> Option<(DVec3, u32, u32)> {
    let camera_from_world = frame.world_from_camera.unwrap_or_default().inverse();
    let p = camera_from_world * p_world;
    if p.z <= 0.05 {
        return None;
    }
    let k = &frame.intrinsics;
    let (u, v) = k.project(p)?;
    let (w, h) = (k.width as f64, k.height as f64);
    if u < margin || v < margin || u > w - 1.0 - margin || v > h - 1.0 - margin {
        return None;
    }
    Some((p, u.round() as u32, v.round() as u32))
}

/// The pixels `cells` cover in `frame`: each centre projected and splatted over the
/// cell's apparent size; only cells at the measured surface (within `tol_m`), so an
/// occluded instance projects nothing.
pub fn projected_mask(
    frame: &RgbdFrame,
    coder: &KeyCoder,
    cells: &[OcTreeKey],
    tol_m: f64,
) -> Mask {
    let (w, h) = frame.depth.size();
    let mut mask = Mask::filled(w, h, false);
    let f = frame.intrinsics.fx;
    for &key in cells {
        let Some((p, u, v)) = pixel_of(frame, DVec3::from_array(coder.center(key)), 0.0) else {
            continue;
        };
        let Some(d) = frame.depth_m(u, v) else {
            continue;
        };
        if (d as f64 - p.z).abs() > tol_m {
            continue;
        }
        let r = (0.5 * f * coder.resolution() / p.z).ceil() as i64;
        for dy in -r..=r {
            for dx in -r..=r {
                let (x, y) = (u as i64 + dx, v as i64 + dy);
                if x >= 0 && y >= 0 && x < w as i64 && y < h as i64 {
                    mask.set(x as u32, y as u32, true);
                }
            }
        }
    }
    mask
}

/// The box of the pixels `cells`' centres project to in `frame` (any depth, in view),
/// grown by `margin_px` and clipped to the image; `None` when none is in view.
pub fn cells_box(
    frame: &RgbdFrame,
    coder: &KeyCoder,
    cells: &[OcTreeKey],
    margin_px: u32,
) -> Option<semcell_core::BBox> {
    let (w, h) = frame.depth.size();
    let mut b: Option<(u32, u32, u32, u32)> = None;
    for &key in cells {
        let Some((_, u, v)) = pixel_of(frame, DVec3::from_array(coder.center(key)), 0.0) else {
            continue;
        };
        b = Some(match b {
            None => (u, v, u, v),
            Some((x0, y0, x1, y1)) => (x0.min(u), y0.min(v), x1.max(u), y1.max(v)),
        });
    }
    let (x0, y0, x1, y1) = b?;
    let m = margin_px as f32;
    Some(semcell_core::BBox::new(
        (x0 as f32 - m).max(0.0),
        (y0 as f32 - m).max(0.0),
        ((x1 + 1) as f32 + m).min(w as f32),
        ((y1 + 1) as f32 + m).min(h as f32),
    ))
}

/// Pixels set in both masks, in `a`, in `b`.
fn counts(a: &Mask, b: &Mask) -> (usize, usize, usize) {
    let (mut both, mut na, mut nb) = (0usize, 0usize, 0usize);
    for (&x, &y) in a.pixels().iter().zip(b.pixels()) {
        na += usize::from(x);
        nb += usize::from(y);
        both += usize::from(x && y);
    }
    (both, na, nb)
}

/// Overlap of two masks as a fraction of the smaller (0 when either is empty).
pub fn overlap(a: &Mask, b: &Mask) -> f64 {
    let (both, na, nb) = counts(a, b);
    let smaller = na.min(nb);
    if smaller == 0 {
        0.0
    } else {
        both as f64 / smaller as f64
    }
}

/// Overlap of two masks as a fraction of the larger (0 when either is empty): high only
/// when both cover about the same pixels.
pub fn overlap_of_larger(a: &Mask, b: &Mask) -> f64 {
    let (both, na, nb) = counts(a, b);
    if na == 0 || nb == 0 {
        0.0
    } else {
        both as f64 / na.max(nb) as f64
    }
}

/// The change test of `cells` (an instance observed as the class ids `class_ids`:
/// a label of any of them at its surface is its own) against the frame's depth and
/// perceived labels.
pub fn depth_votes(
    frame: &RgbdFrame,
    labels: &LabelImage,
    coder: &KeyCoder,
    cells: &[OcTreeKey],
    class_ids: &[u16],
    excluded: &[u16],
    tol_m: f64,
) -> DepthVotes {
    let mut votes = DepthVotes::default();
    for &key in cells {
        let Some((p, u, v)) = pixel_of(frame, DVec3::from_array(coder.center(key)), 2.0) else {
            continue;
        };
        let Some(d) = frame.depth_m(u, v) else {
            continue;
        };
        let d = d as f64;
        let label = labels.get(u, v);
        if d < p.z - tol_m || excluded.contains(&label) {
            votes.in_front += 1;
        } else if d > p.z + tol_m {
            votes.seen_through += 1;
        } else if label != LABEL_NONE && !class_ids.contains(&label) {
            votes.other_class += 1;
        } else {
            votes.at_surface += 1;
        }
    }
    votes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_worked_by_hand() {
        let v = |in_front, seen_through, other_class, at_surface| DepthVotes {
            in_front,
            seen_through,
            other_class,
            at_surface,
        };
        // Too few cells met a measurement.
        assert_eq!(v(0, 3, 0, 0).verdict(4), None);
        // 3 of 5 in front: occluded, no verdict.
        assert_eq!(v(3, 2, 0, 0).verdict(4), None);
        // 2 in front of 6; of the other 4, 3 say empty: 2 * 3 > 4.
        assert_eq!(v(2, 2, 1, 1).verdict(4), Some(true));
        // Half empty is not enough: 2 * 2 > 4 is false.
        assert_eq!(v(0, 1, 1, 2).verdict(4), Some(false));
        assert_eq!(v(0, 0, 0, 9).verdict(4), Some(false));
    }

    #[test]
    fn a_cell_in_front_behind_and_at_the_surface() {
        use semcell_core::{Image, Intrinsics, Pose};
        // A 21x21 camera at the origin looking along world z; one cell 1 m ahead.
        let k = Intrinsics::new(10.0, 10.0, 10.0, 10.0, 21, 21);
        let coder = KeyCoder::new(0.02);
        let key = coder.key_checked([0.0, 0.0, 1.0]).unwrap();
        let z = coder.center(key)[2];
        let vote = |depth_m: f64, label: u16| {
            let raw = (depth_m * 1000.0).round() as u16;
            let frame = RgbdFrame::new(
                Image::filled(21, 21, [0u8; 3]),
                Image::filled(21, 21, raw),
                1000.0,
                k,
                "f",
            )
            .unwrap()
            .with_pose(Pose::IDENTITY);
            let labels = Image::filled(21, 21, label);
            depth_votes(&frame, &labels, &coder, &[key], &[7], &[9], 0.02)
        };
        assert_eq!(vote(z - 0.1, 0).in_front, 1);
        assert_eq!(vote(z + 0.1, 0).seen_through, 1);
        assert_eq!(vote(z, 7).at_surface, 1);
        assert_eq!(vote(z, 0).at_surface, 1, "nothing perceived: present");
        assert_eq!(vote(z, 3).other_class, 1);
        assert_eq!(
            vote(z + 0.1, 9).in_front,
            1,
            "a person's pixel is an occluder"
        );
    }
}
