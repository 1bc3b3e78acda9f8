//! Work surfaces that a COCO detector does not name (a desk or a workbench seen from
//! close by), found geometrically: the dominant roughly horizontal planes of the depth
//! image.
//!
//! 1. Every `stride`-th valid depth pixel is back-projected (camera frame).
//! 2. Up to `max_planes` planes are extracted by sequential RANSAC
//!    ([`semcell_perception::plane::extract_planes`]), each holding at least
//!    `min_fraction` of the points.
//! 3. A plane is a work surface when its normal, turned to point up, is within
//!    `max_tilt_deg` of up, and the camera is above it. Up comes from gravity: the
//!    frame's pose maps the world's up axis into the camera frame. Without a pose the
//!    camera's -y axis (image up) stands in, with the looser `max_tilt_unposed_deg`,
//!    which holds for a camera held without roll and pitched down less than that. With
//!    a pose, a plane more than `max_below_camera_m` below the camera is the floor.
//! 4. Its full-resolution inlier pixels (within `distance_m`), reduced to the largest
//!    8-connected piece, are the surface's mask; the plane is refitted to them by least
//!    squares. A surface smaller than `min_area_m2` on its plane ([`area_m2`]) is the
//!    top of something lying on the desk, not a work surface, and is dropped.
//!
//! # Coordinate system
//! Camera frame (x right, y down, z forward); planes oriented with the normal up.
//!
//! # Units
//! Metres, degrees in the config.

use std::collections::VecDeque;

use semcell_core::glam::DVec3;
use semcell_core::{Mask, RgbdFrame};
use semcell_perception::plane::{extract_planes, Plane, RansacConfig};

use crate::config::{SurfaceConfig, WorldUp};
use crate::geometry::{mask_points, strided_points};

/// A work surface found in a frame.
#[derive(Debug, Clone)]
pub struct Surface {
    /// Its pixels.
    pub mask: Mask,
    /// Its plane, camera frame, normal pointing up.
    pub plane: Plane,
    /// Angle between the normal and up, degrees.
    pub tilt_deg: f64,
}

/// The up direction in the camera frame: gravity through the pose, else image up.
pub fn camera_up(frame: &RgbdFrame, world_up: &WorldUp) -> (DVec3, bool) {
    match (frame.world_from_camera, world_up.vector()) {
        (Some(pose), Some(up)) => (pose.rotation.transpose() * up, true),
        _ => (DVec3::NEG_Y, false),
    }
}

/// The work surfaces of `frame`, largest first.
pub fn find_surfaces(
    frame: &RgbdFrame,
    config: &SurfaceConfig,
    world_up: &WorldUp,
    max_depth_m: f64,
) -> Vec<Surface> {
    let stride = config.stride.max(1);
    let points = strided_points(frame, stride, max_depth_m);
    if points.len() < 3 {
        return Vec::new();
    }
    let (up, posed) = camera_up(frame, world_up);
    let max_tilt = if posed {
        config.max_tilt_deg
    } else {
        config.max_tilt_unposed_deg
    };
    let ransac = RansacConfig {
        distance_m: config.distance_m,
        max_iterations: config.max_iterations,
        ..RansacConfig::default()
    };
    let min_inliers = ((points.len() as f64 * config.min_fraction).ceil() as usize).max(3);
    let mut out = Vec::new();
    for fit in extract_planes(&points, &ransac, config.max_planes, min_inliers) {
        let mut plane = fit.plane;
        if plane.normal.dot(up) < 0.0 {
            plane = Plane {
                normal: -plane.normal,
                offset: -plane.offset,
            };
        }
        let tilt_deg = plane.normal.dot(up).clamp(-1.0, 1.0).acos().to_degrees();
        // The camera centre is the origin: its height above the plane is the offset.
        let camera_height = plane.offset;
        let floor = posed && camera_height > config.max_below_camera_m;
        tracing::debug!(
            tilt_deg,
            camera_height,
            inliers = fit.inliers.len(),
            floor,
            "plane"
        );
        if tilt_deg > max_tilt || camera_height <= 0.0 || floor {
            continue;
        }
        let Some(surface) = surface_pixels(frame, &plane, config, max_depth_m) else {
            continue;
        };
        // The connected piece must still be a dominant plane, not a sliver of one.
        if surface.count() < min_inliers * (stride * stride) as usize / 2 {
            continue;
        }
        let refit = Plane::fit_least_squares(&mask_points(frame, &surface, max_depth_m))
            .map(|p| {
                if p.normal.dot(up) < 0.0 {
                    Plane {
                        normal: -p.normal,
                        offset: -p.offset,
                    }
                } else {
                    p
                }
            })
            .unwrap_or(plane);
        let area = area_m2(frame, &surface, &refit, max_depth_m);
        if area < config.min_area_m2 {
            tracing::debug!(area, "plane too small for a work surface");
            continue;
        }
        let tilt_deg = refit.normal.dot(up).clamp(-1.0, 1.0).acos().to_degrees();
        out.push(Surface {
            mask: surface,
            plane: refit,
            tilt_deg,
        });
    }
    out.sort_by_key(|s| std::cmp::Reverse(s.mask.count()));
    out
}

/// The area of `mask` on `plane`, square metres: the sum of its pixels' footprints.
/// A pixel at depth `z` whose ray is `r = ((u - cx) / fx, (v - cy) / fy, 1)` covers
/// `z^2 / (fx |fy| |n . r|)` of a plane with unit normal `n` (its solid angle times the
/// squared distance, over the cosine of the ray's incidence). Pixels without depth
/// (or beyond `max_depth_m`) count nothing.
pub fn area_m2(frame: &RgbdFrame, mask: &Mask, plane: &Plane, max_depth_m: f64) -> f64 {
    let k = &frame.intrinsics;
    let (w, h) = mask.size();
    let mut area = 0.0;
    for y in 0..h {
        for x in 0..w {
            if !mask.get(x, y) {
                continue;
            }
            let Some(z) = frame.depth_m(x, y).map(f64::from) else {
                continue;
            };
            if z >= max_depth_m {
                continue;
            }
            let r = k.unproject(x as f64, y as f64, 1.0);
            let cos = plane.normal.dot(r).abs().max(1e-6);
            area += z * z / (k.fx * k.fy.abs() * cos);
        }
    }
    area
}

/// The full-resolution pixels within `distance_m` of `plane`, reduced to the largest
/// 8-connected piece when configured; `None` when empty.
fn surface_pixels(
    frame: &RgbdFrame,
    plane: &Plane,
    config: &SurfaceConfig,
    max_depth_m: f64,
) -> Option<Mask> {
    let k = &frame.intrinsics;
    let (w, h) = frame.depth.size();
    let inliers = Mask::from_fn(w, h, |x, y| {
        frame.depth_m(x, y).is_some_and(|z| {
            (z as f64) < max_depth_m
                && plane
                    .signed_distance(k.unproject(x as f64, y as f64, z as f64))
                    .abs()
                    <= config.distance_m
        })
    });
    if inliers.count() == 0 {
        return None;
    }
    if !config.largest_component {
        return Some(inliers);
    }
    Some(largest_component(&inliers))
}

/// The largest 8-connected component of `mask`.
pub fn largest_component(mask: &Mask) -> Mask {
    let (w, h) = mask.size();
    let mut component = vec![0u32; (w * h) as usize];
    let mut best = (0u32, 0usize);
    let mut next = 0u32;
    let mut queue = VecDeque::new();
    for start in 0..(w * h) as usize {
        if !mask.pixels()[start] || component[start] != 0 {
            continue;
        }
        next += 1;
        component[start] = next;
        queue.push_back(start);
        let mut size = 0usize;
        while let Some(i) = queue.pop_front() {
            size += 1;
            let (x, y) = ((i as u32 % w) as i64, (i as u32 / w) as i64);
            for (dx, dy) in [
                (-1, -1),
                (0, -1),
                (1, -1),
                (-1, 0),
                (1, 0),
                (-1, 1),
                (0, 1),
                (1, 1),
            ] {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let j = (ny * w as i64 + nx) as usize;
                if mask.pixels()[j] && component[j] == 0 {
                    component[j] = next;
                    queue.push_back(j);
                }
            }
        }
        if size > best.1 {
            best = (next, size);
        }
    }
    let id = best.0;
    Mask::from_fn(w, h, |x, y| {
        id != 0 && component[(y * w + x) as usize] == id
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::{Image, Intrinsics};

    #[test]
    fn area_of_a_facing_and_of_a_grazing_plane() {
        // Facing the camera at z = 1 m, f = 100 px: each pixel covers 1 cm x 1 cm.
        let k = Intrinsics::new(100.0, 100.0, 49.5, 39.5, 100, 80);
        let flat = RgbdFrame::new(
            Image::filled(100, 80, [0u8; 3]),
            Image::filled(100, 80, 1000u16),
            1000.0,
            k,
            "wall",
        )
        .unwrap();
        let wall = Plane {
            normal: DVec3::new(0.0, 0.0, -1.0),
            offset: 1.0,
        };
        let block = Mask::from_fn(100, 80, |x, y| {
            (10..60).contains(&x) && (5..45).contains(&y)
        });
        let area = area_m2(&flat, &block, &wall, 3.0);
        // 2000 pixels of 1e-4 m^2, up to rounding.
        assert!((area - 0.2).abs() < 1e-9, "{area}");
        // A floor 0.8 m below a level camera, seen at a grazing angle: the pixels that
        // land in x in [-0.2, 0.2], z in [2, 3] m cover that 0.4 m^2 rectangle, up to the
        // pixels cut by its edges (about 3 % of its border rows and columns here).
        let k = Intrinsics::new(200.0, 200.0, 159.5, 119.5, 320, 240);
        let z_at = |v: u32| 0.8 * 200.0 / (v as f64 - 119.5);
        let depth = Image::from_fn(320, 240, |_, v| {
            if v < 125 {
                0
            } else {
                (z_at(v) * 1000.0).round() as u16
            }
        });
        let floor_frame =
            RgbdFrame::new(Image::filled(320, 240, [0u8; 3]), depth, 1000.0, k, "floor").unwrap();
        let floor = Plane {
            normal: DVec3::new(0.0, -1.0, 0.0),
            offset: 0.8,
        };
        let rect = Mask::from_fn(320, 240, |u, v| {
            v >= 125 && {
                let p = k.unproject(u as f64, v as f64, z_at(v));
                p.x.abs() <= 0.2 && (2.0..=3.0).contains(&p.z)
            }
        });
        let area = area_m2(&floor_frame, &rect, &floor, 5.0);
        assert!((area - 0.4).abs() < 0.03 * 0.4, "{area}");
    }

    #[test]
    fn finds_a_table_top_below_a_level_camera() {
        // A camera 0.8 m above a horizontal plane (y = 0.8 in the camera frame, which
        // looks along the plane), unposed: image up is -y, so the plane is horizontal.
        let k = Intrinsics::new(200.0, 200.0, 79.5, 59.5, 160, 120);
        let depth = Image::from_fn(160, 120, |_, v| {
            let dv = v as f64 - 59.5;
            if dv <= 5.0 {
                0
            } else {
                // Ray (.., dv / f, 1) meets y = 0.8 at z = 0.8 f / dv.
                (0.8 * 200.0 / dv * 1000.0).round().min(65000.0) as u16
            }
        });
        let f = RgbdFrame::new(Image::filled(160, 120, [0u8; 3]), depth, 1000.0, k, "t").unwrap();
        let s = find_surfaces(&f, &SurfaceConfig::default(), &WorldUp::default(), 40.0);
        assert_eq!(s.len(), 1);
        // Tolerance: depth is rounded to 1 mm, a few mm at the plane's far end.
        assert!(s[0].tilt_deg < 1.0, "tilt {}", s[0].tilt_deg);
        assert!(
            (s[0].plane.offset - 0.8).abs() < 0.005,
            "height {}",
            s[0].plane.offset
        );
        let m = Mask::from_fn(5, 1, |x, _| x != 2);
        assert_eq!(largest_component(&m).count(), 2);
    }
}
