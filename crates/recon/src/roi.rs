//! Regions of interest: where the online stage searches for a tool.
//!
//! A static object's region is its stored box united with the image of its 3D box
//! extended up by `clearance_m` (so a bottle standing on a table, which rises above
//! the table's box in the image, is inside), grown by `margin_frac` of its size and
//! `margin_px`, clipped to the image.
//!
//! When the survey and the online frame are both posed and the camera has moved, the
//! stored box no longer applies: the region is the projection of the world-frame 3D
//! box into the online view. Otherwise the camera is taken to be the one of the survey
//! (a fixed work-cell camera), and the camera-frame box is used.
//!
//! # Coordinate system
//! Regions in image pixels of the online frame, `[x0, x1) x [y0, y1)`.

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, BBox, Pose, RgbdFrame};

use crate::config::{RoiConfig, WorldUp};
use crate::geometry::corners;
use crate::records::{StaticObject, Survey};

/// Two poses closer than this (metres, and the same in radians of rotation) are the
/// same camera.
const SAME_POSE_TOL: f64 = 1e-3;

/// How the online frame's camera relates to the survey's.
#[derive(Debug, Clone, Copy)]
pub enum View {
    /// The survey's camera: stored boxes apply; `up` in the camera frame.
    Same {
        /// Up, camera frame.
        up: DVec3,
    },
    /// A different posed camera: world-frame boxes are projected.
    Moved {
        /// `camera_from_world` of the online frame.
        camera_from_world: Pose,
        /// Up, world frame.
        up: DVec3,
    },
}

/// Decides the [`View`] of `frame` against the survey.
pub fn view_of(frame: &RgbdFrame, survey: &Survey, world_up: &WorldUp) -> View {
    let up_world = world_up.vector().unwrap_or(DVec3::Z);
    match (frame.world_from_camera, survey.frame.pose()) {
        (Some(now), Some(then)) if !same_pose(&now, &then) => View::Moved {
            camera_from_world: now.inverse(),
            up: up_world,
        },
        (Some(now), _) => View::Same {
            up: now.rotation.transpose() * up_world,
        },
        _ => View::Same { up: DVec3::NEG_Y },
    }
}

fn same_pose(a: &Pose, b: &Pose) -> bool {
    let d = a.inverse() * *b;
    let angle = ((d.rotation.x_axis.x + d.rotation.y_axis.y + d.rotation.z_axis.z - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos();
    d.translation.length() < SAME_POSE_TOL && angle < SAME_POSE_TOL
}

/// The region of `s` in `frame` (see the module docs); `None` when it is empty or
/// entirely outside the image.
pub fn region(
    s: &StaticObject,
    frame: &RgbdFrame,
    view: &View,
    config: &RoiConfig,
) -> Option<BBox> {
    let k = &frame.intrinsics;
    let (w, h) = (k.width, k.height);
    let projected = |aabb: &Aabb, up: DVec3, to_camera: &dyn Fn(DVec3) -> DVec3| {
        let mut b: Option<BBox> = None;
        for c in corners(aabb) {
            for lift in [0.0, config.clearance_m] {
                let p = to_camera(c + up * lift);
                let (u, v) = k.project(p).filter(|_| p.z > 0.05)?;
                let (u, v) = (u as f32, v as f32);
                b = Some(match b {
                    None => BBox::new(u, v, u + 1.0, v + 1.0),
                    Some(b) => BBox::new(
                        b.x0.min(u),
                        b.y0.min(v),
                        b.x1.max(u + 1.0),
                        b.y1.max(v + 1.0),
                    ),
                });
            }
        }
        b
    };
    let core = match view {
        View::Same { up } => {
            let lifted = s.geometry.and_then(|g| projected(&g.aabb_m, *up, &|p| p));
            match lifted {
                Some(l) => s.bbox.union(&l),
                None => s.bbox,
            }
        }
        View::Moved {
            camera_from_world,
            up,
        } => {
            let world = s.geometry?.aabb_world_m?;
            projected(&world, *up, &|p| *camera_from_world * p)?
        }
    };
    let grown = BBox::new(
        core.x0 - config.margin_frac * core.width() - config.margin_px,
        core.y0 - config.margin_frac * core.height() - config.margin_px,
        core.x1 + config.margin_frac * core.width() + config.margin_px,
        core.y1 + config.margin_frac * core.height() + config.margin_px,
    )
    .clamped(w, h);
    (grown.area() > 0.0).then_some(grown)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::MaskGeometry;
    use crate::records::{FrameRecord, Source};
    use semcell_core::{Image, Intrinsics};

    #[test]
    fn region_grows_the_box_by_the_lifted_3d_box_and_the_margin() {
        let k = Intrinsics::new(100.0, 100.0, 50.0, 50.0, 100, 100);
        let frame = RgbdFrame::new(
            Image::filled(100, 100, [0u8; 3]),
            Image::filled(100, 100, 0u16),
            1000.0,
            k,
            "f",
        )
        .unwrap();
        // A flat box 1 m ahead spanning x, z in [-0.1, 0.1] x [1, 1.2] at y = 0.2 (below
        // the optical axis); lifted 0.3 m up (-y) it reaches y = -0.1.
        let s = StaticObject {
            id: 1,
            label: "t".into(),
            score: 1.0,
            source: Source::Perceiver,
            bbox: BBox::new(40.0, 66.0, 60.0, 70.0),
            pixels: 80,
            centroid_px: None,
            geometry: Some(MaskGeometry {
                centroid_m: DVec3::new(0.0, 0.2, 1.1),
                aabb_m: Aabb::new(DVec3::new(-0.1, 0.2, 1.0), DVec3::new(0.1, 0.2, 1.2)),
                centroid_world_m: None,
                aabb_world_m: None,
            }),
            plane: None,
            plane_world: None,
        };
        let config = RoiConfig {
            margin_frac: 0.0,
            margin_px: 0.0,
            clearance_m: 0.3,
        };
        let survey = Survey {
            version: 1,
            frame: FrameRecord::of(&frame),
            perceiver: String::new(),
            classes: vec![],
            objects: vec![],
        };
        let view = view_of(&frame, &survey, &WorldUp::default());
        let r = region(&s, &frame, &view, &config).unwrap();
        // Highest lifted corner: y = -0.1 at z = 1 -> v = 50 - 10 = 40. Lowest: y = 0.2
        // at z = 1 -> v = 70 (+1 for the pixel). Exact up to f32 rounding.
        assert!(
            (r.y0 - 40.0).abs() < 1e-3 && (r.y1 - 71.0).abs() < 1e-3,
            "{r:?}"
        );
        assert!(
            (r.x0 - 40.0).abs() < 1e-3 && (r.x1 - 61.0).abs() < 1e-3,
            "{r:?}"
        );
    }
}
