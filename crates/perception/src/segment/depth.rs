//! Depth-based box segmentation: the object inside a detection box, separated from its
//! support and the background by depth alone. For classes the segmenter does not know
//! (cup, laptop, keyboard, mouse, scissors...) and for users with a detector only.
//!
//! Inside the box grown by [`DepthSegConfig::context_frac`] (the context):
//! 1. back-project the valid depth pixels (subsampled);
//! 2. find the support (desk, floor; with [`DepthSegConfig::max_planes`] > 1 also
//!    walls behind): by RANSAC, the largest plane of the context that reaches beyond
//!    the box into the ring around it ([`DepthSegConfig::min_plane_frac`] of the
//!    ring's points), that something in the box stands in front of
//!    ([`DepthSegConfig::min_front_frac`]) and that has (almost) nothing just behind
//!    it ([`DepthSegConfig::max_behind_frac`]); refitted on the context, it is
//!    removed with every point behind it. Planes through the object (its own faces,
//!    the tilted plane RANSAC draws through a keyboard and a strip of desk) and the
//!    tops of other things at its height fail one test or another and are kept;
//! 3. the remaining pixels of the box are split into connected regions, 4-connected
//!    where neighbouring depths differ by at most `max_step_frac * z` (so background
//!    beyond a depth gap is a separate region), and across up to `max_gap_px` pixels
//!    without depth on a row or column (Eq. B.2 in `grid.rs`); the object is the
//!    region with the greatest area weighted towards the box centre (Eq. B.1);
//! 4. the bridged gaps and the holes of missing depth enclosed by the object are
//!    filled.
//!
//! No step assumes the object covers the box centre: a box twice as wide as a
//! keyboard, its centre on the desk beside it, still gives the keyboard
//! (regression test `wide_box_centred_on_the_desk_still_gives_the_keyboard`).
//!
//! # Coordinate system
//! Camera frame (x right, y down, z forward); pixel `(i, j)` back-projects from its
//! centre at `(i, j)`, as in [`semcell_core::Intrinsics::unproject`].
//!
//! # Units
//! Metres; raw depth divided by the depth scale in `f32`, as [`RgbdFrame::depth_m`].

use semcell_core::glam::DVec3;
use semcell_core::{BBox, DepthImage, Intrinsics, Mask, PixelWindow, RgbdFrame};
use serde::{Deserialize, Serialize};

use crate::plane::{Plane, RansacConfig};

mod grid;
mod support;

use grid::{fill_depth_gaps, fill_missing_depth_holes, pick_region, WindowDepth};
use support::support_planes;

/// Parameters of depth-based box segmentation. The defaults suit Kinect-class depth of
/// tabletop objects at 0.5-3 m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DepthSegConfig {
    /// Plane fitting; `ransac.distance_m` is also the band around a plane that is
    /// removed (1 cm: above Kinect noise at 1-2 m, below most objects' height).
    pub ransac: RansacConfig,
    /// Planes are fitted in the box grown by this fraction of its size on every side
    /// (the context); the part outside the box is the ring, where the support shows
    /// around the object.
    pub context_frac: f32,
    /// At most this many points (a regular pixel subsample) go into RANSAC.
    pub max_plane_points: usize,
    /// At most this many planes are removed: the support, then background walls. One
    /// by default: background beyond a depth gap is cut off by the connectivity rule
    /// anyway, and on a cluttered desk a second plane tends to cut through the object.
    pub max_planes: usize,
    /// A support plane holds at least this fraction of the ring's sampled points.
    pub min_plane_frac: f32,
    /// When the ring holds less than this fraction of the context's valid pixels (a
    /// box filling the image), the reach test ([`Self::min_plane_frac`]) is skipped.
    pub min_ring_frac: f32,
    /// A support or background plane has something in front of it: at least this
    /// fraction of the box's sampled pixels still standing (not on or behind an earlier
    /// plane) lie more than `ransac.distance_m` in front of it.
    pub min_front_frac: f32,
    /// A support or background plane has (almost) nothing just under its surface: at
    /// most this fraction of the context's samples lie between `2 * ransac.distance_m`
    /// and `10 * ransac.distance_m` behind it (a plane cutting through the object
    /// leaves the support on the object's side there).
    pub max_behind_frac: f32,
    /// Neighbouring pixels are connected when their depths differ by at most this
    /// fraction of the depth (0.02: 2 cm at 1 m).
    pub max_step_frac: f32,
    /// Neighbours on a row or column may also be up to this many pixels without depth
    /// apart (the step bound grows with the distance, Eq. B.2); the gaps join the
    /// mask. Registered depth (RealSense, Kinect warped to colour) leaves single
    /// missing pixels all over its surfaces. 0: only direct neighbours.
    pub max_gap_px: usize,
    /// Fill holes of missing depth that the object encloses.
    pub fill_holes: bool,
}

impl Default for DepthSegConfig {
    fn default() -> Self {
        Self {
            // RANSAC's own defaults (1 cm band), so a config file that sets only some
            // of its fields gets the same values for the others.
            ransac: RansacConfig::default(),
            context_frac: 0.25,
            max_plane_points: 3000,
            max_planes: 1,
            min_plane_frac: 0.15,
            min_ring_frac: 0.1,
            min_front_frac: 0.1,
            max_behind_frac: 0.05,
            max_step_frac: 0.02,
            max_gap_px: 3,
            fill_holes: true,
        }
    }
}

/// A depth image with what is needed to back-project it.
#[derive(Debug, Clone, Copy)]
pub struct DepthView<'a> {
    /// Raw depth, registered to the colour image the boxes refer to.
    pub depth: &'a DepthImage,
    /// Raw units per metre.
    pub depth_scale: f64,
    /// Intrinsics of the depth image.
    pub intrinsics: &'a Intrinsics,
}

impl<'a> DepthView<'a> {
    /// The depth of an RGB-D frame.
    pub fn from_frame(frame: &'a RgbdFrame) -> Self {
        Self {
            depth: &frame.depth,
            depth_scale: frame.depth_scale,
            intrinsics: &frame.intrinsics,
        }
    }

    /// Depth in metres at `(x, y)`, `None` for no measurement.
    #[inline]
    fn z(&self, x: u32, y: u32) -> Option<f32> {
        // 0 and 65535 mean "no measurement" (as RgbdFrame::depth_m).
        match self.depth.get(x, y) {
            0 | u16::MAX => None,
            raw => Some(raw as f32 / self.depth_scale as f32),
        }
    }

    /// The camera-frame point of pixel `(x, y)` at depth `z`.
    #[inline]
    fn point(&self, x: u32, y: u32, z: f32) -> DVec3 {
        self.intrinsics.unproject(x as f64, y as f64, z as f64)
    }
}

/// The result of [`segment_box`].
#[derive(Debug, Clone)]
pub struct DepthSegment {
    /// Full-image mask of the object.
    pub mask: Mask,
    /// The planes removed as support or background (oriented towards the camera).
    pub removed_planes: Vec<Plane>,
}

/// Segments the object in `bbox` from depth alone (see the module docs). `None` when
/// the box holds no valid depth pixel outside the removed planes.
pub fn segment_box(view: &DepthView, bbox: &BBox, config: &DepthSegConfig) -> Option<DepthSegment> {
    let (w, h) = view.depth.size();
    let window = PixelWindow::from_box(bbox, 0.0, w, h)?;
    let context = PixelWindow::from_box(bbox, config.context_frac, w, h)?;
    let grid = WindowDepth::new(view, &window);
    let tau = config.ransac.distance_m;
    let removed = support_planes(view, &context, &window, config);
    let candidate: Vec<bool> = (0..grid.len())
        .map(|i| {
            grid.points[i].is_some_and(|p| removed.iter().all(|pl| pl.signed_distance(p) > tau))
        })
        .collect();
    let regions = grid.regions(&candidate, config.max_step_frac, config.max_gap_px);
    let object = pick_region(&regions, &grid, bbox)?;
    let mut local: Vec<bool> = regions.iter().map(|&r| r == Some(object)).collect();
    fill_depth_gaps(&mut local, &grid, config.max_gap_px);
    if config.fill_holes {
        fill_missing_depth_holes(&mut local, &grid);
    }
    let mut mask = Mask::filled(w, h, false);
    for (i, &m) in local.iter().enumerate() {
        if m {
            let (x, y) = grid.pixel(i);
            mask.set(x, y, true);
        }
    }
    Some(DepthSegment {
        mask,
        removed_planes: removed,
    })
}
