//! 3D statistics of a mask: its pixels with valid depth, back-projected (Eq. 3.1:
//! `x = (u - cx) z / fx`, `y = (v - cy) z / fy`), give the centroid and a trimmed
//! axis-aligned box, in the camera frame and, for posed frames, in the world frame.
//!
//! # Coordinate system
//! `*_m` in the camera frame (x right, y down, z forward); `*_world_m` in the world
//! frame through `world_from_camera`.
//!
//! # Units
//! Metres.

use semcell_core::glam::DVec3;
use semcell_core::{Aabb, Mask, Pose, RgbdFrame};
use serde::{Deserialize, Serialize};

use crate::config::GeometryConfig;

/// Where a mask lies in 3D. The records of the store embed it (`#[serde(flatten)]`
/// with [`optional_fields`]): its fields are theirs, `centroid_m`, `aabb_m`,
/// `centroid_world_m`, `aabb_world_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MaskGeometry {
    /// Mean of the back-projected points, camera frame.
    pub centroid_m: DVec3,
    /// Their box, each axis trimmed by `aabb_trim_frac` at both ends, camera frame.
    pub aabb_m: Aabb,
    /// The centroid in the world frame, for posed frames.
    pub centroid_world_m: Option<DVec3>,
    /// The trimmed box of the points transformed to the world frame, for posed frames.
    pub aabb_world_m: Option<Aabb>,
}

/// The camera-frame points of the mask's pixels with valid depth, in pixel order.
pub fn mask_points(frame: &RgbdFrame, mask: &Mask, max_depth_m: f64) -> Vec<DVec3> {
    let k = &frame.intrinsics;
    let mut points = Vec::new();
    for y in 0..mask.height() {
        for (x, &m) in mask.row(y).iter().enumerate() {
            if !m {
                continue;
            }
            if let Some(z) = frame.depth_m(x as u32, y) {
                if (z as f64) < max_depth_m {
                    points.push(k.unproject(x as f64, y as f64, z as f64));
                }
            }
        }
    }
    points
}

/// The camera-frame points of every `stride`-th pixel of each row and column (1 = all)
/// with valid depth under `max_depth_m`, in pixel order: [`mask_points`] of that grid.
pub fn strided_points(frame: &RgbdFrame, stride: u32, max_depth_m: f64) -> Vec<DVec3> {
    let (w, h) = frame.depth.size();
    let stride = stride.max(1);
    let sample = Mask::from_fn(w, h, |x, y| x % stride == 0 && y % stride == 0);
    mask_points(frame, &sample, max_depth_m)
}

/// The mask's 3D statistics; `None` when no pixel of it has valid depth.
pub fn mask_geometry(
    frame: &RgbdFrame,
    mask: &Mask,
    config: &GeometryConfig,
) -> Option<MaskGeometry> {
    let points = mask_points(frame, mask, config.max_depth_m);
    geometry_of_points(
        &points,
        frame.world_from_camera.as_ref(),
        config.aabb_trim_frac,
    )
}

/// Statistics of camera-frame points (see [`MaskGeometry`]).
pub fn geometry_of_points(
    points: &[DVec3],
    world_from_camera: Option<&Pose>,
    trim_frac: f64,
) -> Option<MaskGeometry> {
    if points.is_empty() {
        return None;
    }
    let centroid_m = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let aabb_m = trimmed_aabb(points.iter().copied(), trim_frac);
    let (centroid_world_m, aabb_world_m) = match world_from_camera {
        Some(pose) => (
            Some(*pose * centroid_m),
            Some(trimmed_aabb(points.iter().map(|&p| *pose * p), trim_frac)),
        ),
        None => (None, None),
    };
    Some(MaskGeometry {
        centroid_m,
        aabb_m,
        centroid_world_m,
        aabb_world_m,
    })
}

/// Serde for an `Option<MaskGeometry>` flattened into a record
/// (`#[serde(flatten, with = "optional_fields")]`): the four fields are always written,
/// all `null` for `None` (so a mask without depth reads `"centroid_m": null, ...`).
/// Reading, `centroid_m` and `aabb_m` must both be set (then the world fields may be)
/// or all four `null`.
pub mod optional_fields {
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::{Aabb, DVec3, MaskGeometry};

    /// The fields as stored.
    #[derive(Serialize, Deserialize)]
    struct Fields {
        centroid_m: Option<DVec3>,
        aabb_m: Option<Aabb>,
        centroid_world_m: Option<DVec3>,
        aabb_world_m: Option<Aabb>,
    }

    /// Writes the four fields.
    pub fn serialize<S: Serializer>(g: &Option<MaskGeometry>, s: S) -> Result<S::Ok, S::Error> {
        Fields {
            centroid_m: g.map(|g| g.centroid_m),
            aabb_m: g.map(|g| g.aabb_m),
            centroid_world_m: g.and_then(|g| g.centroid_world_m),
            aabb_world_m: g.and_then(|g| g.aabb_world_m),
        }
        .serialize(s)
    }

    /// Reads the four fields.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<MaskGeometry>, D::Error> {
        let f = Fields::deserialize(d)?;
        match (f.centroid_m, f.aabb_m) {
            (Some(centroid_m), Some(aabb_m)) => Ok(Some(MaskGeometry {
                centroid_m,
                aabb_m,
                centroid_world_m: f.centroid_world_m,
                aabb_world_m: f.aabb_world_m,
            })),
            (None, None) if f.centroid_world_m.is_none() && f.aabb_world_m.is_none() => Ok(None),
            _ => Err(D::Error::custom(
                "centroid_m and aabb_m must both be set or all 3D fields null",
            )),
        }
    }
}

/// The box of `points` after cutting `trim_frac` of the values from each end of every
/// axis (0 gives the exact box).
pub fn trimmed_aabb(points: impl Iterator<Item = DVec3>, trim_frac: f64) -> Aabb {
    let mut axes: [Vec<f64>; 3] = Default::default();
    for p in points {
        for (a, v) in axes.iter_mut().zip(p.to_array()) {
            a.push(v);
        }
    }
    let n = axes[0].len();
    if n == 0 {
        return Aabb::EMPTY;
    }
    let cut = ((n as f64 * trim_frac).floor() as usize).min((n - 1) / 2);
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    for (i, a) in axes.iter_mut().enumerate() {
        if cut == 0 {
            lo[i] = a.iter().copied().fold(f64::INFINITY, f64::min);
            hi[i] = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        } else {
            lo[i] = *a.select_nth_unstable_by(cut, f64::total_cmp).1;
            hi[i] = *a.select_nth_unstable_by(n - 1 - cut, f64::total_cmp).1;
        }
    }
    Aabb::new(DVec3::from_array(lo), DVec3::from_array(hi))
}

/// The `q`-quantile (0..1) of the values `f(p)` over `points`; `None` when empty.
pub fn quantile(points: &[DVec3], f: impl Fn(DVec3) -> f64, q: f64) -> Option<f64> {
    let mut v: Vec<f64> = points.iter().map(|&p| f(p)).collect();
    if v.is_empty() {
        return None;
    }
    let i = ((v.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize;
    Some(*v.select_nth_unstable_by(i, f64::total_cmp).1)
}

/// The eight corners of a box.
pub fn corners(b: &Aabb) -> [DVec3; 8] {
    let (l, h) = (b.min, b.max);
    [
        DVec3::new(l.x, l.y, l.z),
        DVec3::new(h.x, l.y, l.z),
        DVec3::new(l.x, h.y, l.z),
        DVec3::new(h.x, h.y, l.z),
        DVec3::new(l.x, l.y, h.z),
        DVec3::new(h.x, l.y, h.z),
        DVec3::new(l.x, h.y, h.z),
        DVec3::new(h.x, h.y, h.z),
    ]
}

/// The box grown by `margin` on every side.
pub fn expanded(b: &Aabb, margin: f64) -> Aabb {
    Aabb::new(b.min - DVec3::splat(margin), b.max + DVec3::splat(margin))
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::{Image, Intrinsics};

    #[test]
    fn mask_on_a_flat_wall_gives_exact_centroid() {
        // A wall at z = 2 m (2000 mm): pixel (u, v) back-projects to ((u-cx) 2/f, ...).
        let k = Intrinsics::new(100.0, 100.0, 4.5, 3.5, 10, 8);
        let f = RgbdFrame::new(
            Image::filled(10, 8, [0u8; 3]),
            Image::filled(10, 8, 2000u16),
            1000.0,
            k,
            "wall",
        )
        .unwrap();
        let mask = Mask::from_fn(10, 8, |x, y| (2..=3).contains(&x) && y == 1);
        let g = mask_geometry(&f, &mask, &GeometryConfig::default()).unwrap();
        assert_eq!(
            mask_points(&f, &mask, GeometryConfig::default().max_depth_m).len(),
            2
        );
        // Exact: x = (2.5 - 4.5) * 2 / 100 = -0.04, y = (1 - 3.5) * 0.02 = -0.05;
        // 1e-12 allows for the rounding of the sum.
        assert!((g.centroid_m - DVec3::new(-0.04, -0.05, 2.0)).length() < 1e-12);
        assert!(g.centroid_world_m.is_none());
        let b = trimmed_aabb((0..100).map(|i| DVec3::splat(i as f64)), 0.02);
        assert_eq!((b.min.x, b.max.x), (2.0, 97.0));
        assert_eq!(quantile(&[DVec3::X, DVec3::ZERO], |p| p.x, 1.0), Some(1.0));
    }

    /// A record with the geometry flattened in, as the store's records have it.
    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Record {
        id: u32,
        #[serde(flatten, with = "optional_fields")]
        geometry: Option<MaskGeometry>,
        after: bool,
    }

    #[test]
    fn flattened_geometry_is_the_four_fields_in_place() {
        let none = Record {
            id: 1,
            geometry: None,
            after: true,
        };
        let text = serde_json::to_string(&none).unwrap();
        assert_eq!(
            text,
            r#"{"id":1,"centroid_m":null,"aabb_m":null,"centroid_world_m":null,"aabb_world_m":null,"after":true}"#
        );
        assert_eq!(serde_json::from_str::<Record>(&text).unwrap(), none);
        let some = Record {
            id: 2,
            geometry: Some(MaskGeometry {
                centroid_m: DVec3::new(0.5, -0.25, 2.0),
                aabb_m: Aabb::new(DVec3::ZERO, DVec3::ONE),
                centroid_world_m: Some(DVec3::new(1.0, 2.0, 3.0)),
                aabb_world_m: None,
            }),
            after: false,
        };
        let text = serde_json::to_string(&some).unwrap();
        assert!(
            text.starts_with(r#"{"id":2,"centroid_m":[0.5,-0.25,2.0],"aabb_m":{"#),
            "{text}"
        );
        assert!(text
            .ends_with(r#""centroid_world_m":[1.0,2.0,3.0],"aabb_world_m":null,"after":false}"#));
        assert_eq!(serde_json::from_str::<Record>(&text).unwrap(), some);
        let half = r#"{"id":3,"centroid_m":[0,0,1],"aabb_m":null,"centroid_world_m":null,"aabb_world_m":null,"after":true}"#;
        assert!(serde_json::from_str::<Record>(half).is_err());
    }
}
