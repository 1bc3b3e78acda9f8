//! Depth-based box segmentation: the object inside a detection box, separated from its
//! support and the background by depth alone. For classes the segmenter does not know
//! (cup, laptop, keyboard, mouse, scissors...) and for users with a detector only.
//!
//! Inside the box grown by [`DepthSegConfig::context_frac`]:
//! 1. back-project the valid depth pixels (subsampled) and fit planes one after another
//!    by RANSAC ([`crate::plane`]), each from the points the previous ones left;
//! 2. a plane is the object's own face (a monitor's screen, a table top) when it covers
//!    at least [`DepthSegConfig::own_face_frac`] of the valid pixels of the box's central
//!    third; it is kept. The others, up to [`DepthSegConfig::max_planes`], are support or
//!    background (desk, floor, wall): their inliers, and every point behind them, are
//!    removed;
//! 3. the remaining pixels of the box are split into connected regions, 4-connected
//!    where neighbouring depths differ by at most `max_step_frac * z` (so background
//!    beyond a depth gap is a separate region); the region covering most of the central
//!    third is the object (else the region nearest the box centre);
//! 4. holes of missing depth enclosed by the object are filled.
//!
//! # Coordinate system
//! Camera frame (x right, y down, z forward); pixel `(i, j)` back-projects from its
//! centre at `(i, j)`, as in [`semcell_core::Intrinsics::unproject`].
//!
//! # Units
//! Metres; raw depth divided by the depth scale in `f32`, as [`RgbdFrame::depth_m`].

use semcell_core::glam::DVec3;
use semcell_core::{BBox, DepthImage, Intrinsics, Mask, RgbdFrame};
use serde::{Deserialize, Serialize};

use super::CropWindow;
use crate::plane::{fit_plane, Plane, RansacConfig};

mod grid;

use grid::{fill_missing_depth_holes, pick_region, WindowDepth};

/// Parameters of depth-based box segmentation. The defaults suit Kinect-class depth of
/// tabletop objects at 0.5-3 m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DepthSegConfig {
    /// Plane fitting; `ransac.distance_m` is also the band around a plane that is
    /// removed (1 cm: above Kinect noise at 1-2 m, below most objects' height).
    pub ransac: RansacConfig,
    /// Planes are fitted in the box grown by this fraction of its size on every side,
    /// so the support around the object outweighs the object's own faces.
    pub context_frac: f32,
    /// At most this many points (a regular pixel subsample) go into RANSAC.
    pub max_plane_points: usize,
    /// At most this many planes are fitted (support and a background wall).
    pub max_planes: usize,
    /// A plane is considered only when it holds at least this fraction of the points.
    pub min_plane_frac: f32,
    /// A plane covering this fraction of the central third's valid pixels is the
    /// object's own face and is kept.
    pub own_face_frac: f32,
    /// Neighbouring pixels are connected when their depths differ by at most this
    /// fraction of the depth (0.02: 2 cm at 1 m).
    pub max_step_frac: f32,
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
            max_planes: 2,
            min_plane_frac: 0.15,
            own_face_frac: 0.5,
            max_step_frac: 0.02,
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
    let window = CropWindow::from_box(bbox, 0.0, w, h)?;
    let context = CropWindow::from_box(bbox, config.context_frac, w, h)?;
    let grid = WindowDepth::new(view, &window);
    let centre = central_third(&window);
    let tau = config.ransac.distance_m;
    let removed = support_planes(view, &context, &grid, &centre, config);
    let candidate: Vec<bool> = (0..grid.len())
        .map(|i| {
            grid.points[i].is_some_and(|p| removed.iter().all(|pl| pl.signed_distance(p) > tau))
        })
        .collect();
    let regions = grid.regions(&candidate, config.max_step_frac);
    let object = pick_region(&regions, &grid, &centre, bbox)?;
    let mut local: Vec<bool> = regions.iter().map(|&r| r == Some(object)).collect();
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

/// Up to `max_planes` support or background planes among a regular subsample of the
/// context's valid pixels, each holding at least `min_plane_frac` of them, oriented
/// towards the camera. Planes that are the object's own face (see the module docs) are
/// taken out of the pool but not returned; at most `max_planes + 2` planes are fitted.
fn support_planes(
    view: &DepthView,
    context: &CropWindow,
    grid: &WindowDepth,
    centre: &CropWindow,
    config: &DepthSegConfig,
) -> Vec<Plane> {
    let area = context.width as usize * context.height as usize;
    let stride = (area as f64 / config.max_plane_points.max(1) as f64)
        .sqrt()
        .ceil() as usize;
    let mut pool = Vec::new();
    for y in (context.y0..context.y0 + context.height).step_by(stride.max(1)) {
        for x in (context.x0..context.x0 + context.width).step_by(stride.max(1)) {
            if let Some(z) = view.z(x, y) {
                pool.push(view.point(x, y, z));
            }
        }
    }
    let min_inliers = ((pool.len() as f32 * config.min_plane_frac).ceil() as usize).max(3);
    let tau = config.ransac.distance_m;
    let mut ransac = config.ransac.clone();
    let mut removed = Vec::new();
    for _ in 0..config.max_planes + 2 {
        if removed.len() >= config.max_planes || pool.len() < min_inliers {
            break;
        }
        let Some(fit) = fit_plane(&pool, &ransac) else {
            break;
        };
        if fit.inliers.len() < min_inliers {
            break;
        }
        let plane = fit.plane.oriented_towards(DVec3::ZERO);
        if grid.fraction_on(&plane, centre, tau) < config.own_face_frac as f64 {
            removed.push(plane);
        }
        // Drop the inliers (ascending indices) from the pool.
        let mut inliers = fit.inliers.iter().peekable();
        let mut i = 0;
        pool.retain(|_| {
            let keep = inliers.peek() != Some(&&i);
            if !keep {
                inliers.next();
            }
            i += 1;
            keep
        });
        ransac.seed = ransac.seed.wrapping_add(1);
    }
    removed
}

/// The middle third of the window in each direction (at least one pixel).
fn central_third(window: &CropWindow) -> CropWindow {
    let (w3, h3) = ((window.width / 3).max(1), (window.height / 3).max(1));
    CropWindow {
        x0: window.x0 + (window.width - w3) / 2,
        y0: window.y0 + (window.height - h3) / 2,
        width: w3,
        height: h3,
    }
}
