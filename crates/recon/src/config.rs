//! Configuration of the offline and online stages. Every struct has a `Default` that
//! works (a first run needs no file); JSON or TOML files may override any field, and
//! unknown keys are errors naming the key. The effective config is written next to
//! every result in the cell store.

use std::path::Path;

use semcell_core::glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::{ReconError, Result};

/// The class name of geometric work surfaces found by plane fitting.
pub const SURFACE: &str = "surface";

/// The default static classes: COCO's large furniture and appliances, the synthetic
/// cell's `shelf`, and [`SURFACE`].
pub const DEFAULT_STATIC_CLASSES: &[&str] = &[
    "dining table",
    "chair",
    "couch",
    "bed",
    "bench",
    "tv",
    "refrigerator",
    "oven",
    "sink",
    "toilet",
    "potted plant",
    "shelf",
    SURFACE,
];

/// Which way is up in the world frame of posed frames.
///
/// # Coordinate system
/// A unit vector in the dataset's world frame. The synthetic cell and most robot maps
/// are z up (the default); some datasets are y up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct WorldUp(pub [f64; 3]);

impl Default for WorldUp {
    fn default() -> Self {
        Self([0.0, 0.0, 1.0])
    }
}

impl WorldUp {
    /// The normalised vector; `None` for a zero or non-finite vector.
    pub fn vector(&self) -> Option<DVec3> {
        DVec3::from_array(self.0).try_normalize()
    }
}

/// How 3D statistics of a mask are computed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GeometryConfig {
    /// Depth at or beyond this is ignored, metres (Open3D's default truncation).
    pub max_depth_m: f64,
    /// Fraction of points cut from each end of every axis before the 3D box is taken,
    /// so a few background pixels in a real mask do not blow the box up (0 = exact).
    pub aabb_trim_frac: f64,
}

impl Default for GeometryConfig {
    fn default() -> Self {
        Self {
            max_depth_m: 3.0,
            aabb_trim_frac: 0.02,
        }
    }
}

/// Geometric work surfaces: dominant roughly horizontal planes in the depth image.
///
/// "Horizontal" is measured against gravity: the frame's pose maps [`WorldUp`] into the
/// camera frame. A frame without a pose uses the camera's -y axis (image up) instead,
/// which holds for a camera held without roll; tilt it less than `max_tilt_deg`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurfaceConfig {
    /// Look for surfaces at all (also needs [`SURFACE`] among the static classes).
    pub enabled: bool,
    /// Every `stride`-th pixel in each direction goes into plane fitting.
    pub stride: u32,
    /// RANSAC inlier distance, metres.
    pub distance_m: f64,
    /// RANSAC iteration cap.
    pub max_iterations: usize,
    /// Planes fitted before giving up (walls and the floor count too).
    pub max_planes: usize,
    /// A surface must hold at least this fraction of the sampled points.
    pub min_fraction: f64,
    /// Largest angle between a plane's normal and up, degrees (gravity known).
    pub max_tilt_deg: f64,
    /// Largest angle between the normal and the camera's -y axis, degrees (no pose).
    pub max_tilt_unposed_deg: f64,
    /// A plane more than this far below the camera is the floor, not a work surface,
    /// metres (only applied when the frame has a pose).
    pub max_below_camera_m: f64,
    /// A work surface is at least this large, square metres (its pixels' footprints
    /// on its plane summed): a desk or a shelf board, not the top of a keyboard or a
    /// book lying on the desk (about 0.07 m^2).
    pub min_area_m2: f64,
    /// The largest connected piece of the inliers is kept (image-space, 8-connected
    /// on the sampling grid), so two desks at the same height stay apart.
    pub largest_component: bool,
}

impl Default for SurfaceConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            stride: 4,
            distance_m: 0.015,
            max_iterations: 800,
            max_planes: 5,
            min_fraction: 0.05,
            max_tilt_deg: 15.0,
            max_tilt_unposed_deg: 55.0,
            max_below_camera_m: 1.3,
            min_area_m2: 0.1,
            largest_component: true,
        }
    }
}

/// The offline survey.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OfflineConfig {
    /// Classes surveyed ([`SURFACE`] switches plane fitting on).
    pub static_classes: Vec<String>,
    /// 3D statistics of each mask.
    pub geometry: GeometryConfig,
    /// Work surfaces.
    pub surfaces: SurfaceConfig,
    /// Which way is up in the world frame.
    pub world_up: WorldUp,
}

impl Default for OfflineConfig {
    fn default() -> Self {
        Self {
            static_classes: DEFAULT_STATIC_CLASSES
                .iter()
                .map(|s| s.to_string())
                .collect(),
            geometry: GeometryConfig::default(),
            surfaces: SurfaceConfig::default(),
            world_up: WorldUp::default(),
        }
    }
}

/// Regions of interest: where the online stage searches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoiConfig {
    /// Each region is the static object's box grown by this fraction of its width and
    /// height on every side.
    pub margin_frac: f32,
    /// And by this many pixels.
    pub margin_px: f32,
    /// Height above a static object's 3D box (or a surface's plane) that tools may
    /// occupy, metres: the box is extended up by this much and projected into the
    /// image, so tall tools standing on a table are inside its region.
    pub clearance_m: f64,
}

impl Default for RoiConfig {
    fn default() -> Self {
        Self {
            margin_frac: 0.05,
            margin_px: 8.0,
            clearance_m: 0.3,
        }
    }
}

/// How the answer decides what an object lies on or in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SupportConfig {
    /// The object's lowest point may be this far from a support plane or box top,
    /// metres (depth noise plus the part of the object hidden under its top).
    pub plane_tolerance_m: f64,
    /// The object's centroid may lie this far outside a support's horizontal extent or
    /// a container's box, metres.
    pub extent_margin_m: f64,
}

impl Default for SupportConfig {
    fn default() -> Self {
        Self {
            plane_tolerance_m: 0.05,
            extent_margin_m: 0.03,
        }
    }
}

/// The semantic map built online.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MapConfig {
    /// Octree resolution, metres.
    pub resolution_m: f64,
    /// Clear free space along each ray (OctoMap `insertPointCloud`); off inserts the
    /// hits only, the cheap insertion for a single view.
    pub ray_casting: bool,
    /// Every `stride`-th pixel in each direction goes into the cloud.
    pub stride: u32,
}

impl Default for MapConfig {
    fn default() -> Self {
        Self {
            resolution_m: 0.01,
            ray_casting: false,
            stride: 1,
        }
    }
}

/// The online stage.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OnlineConfig {
    /// Regions of interest.
    pub roi: RoiConfig,
    /// 3D statistics of each mask.
    pub geometry: GeometryConfig,
    /// What an object lies on.
    pub support: SupportConfig,
    /// The semantic cloud and octree.
    pub map: MapConfig,
    /// Which way is up in the world frame.
    pub world_up: WorldUp,
}

/// Both stages' configs, as one JSON file (`--config`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StageConfig {
    /// The offline survey.
    pub offline: OfflineConfig,
    /// The online stage.
    pub online: OnlineConfig,
}

impl StageConfig {
    /// Reads a JSON config; unknown keys are errors naming the key.
    pub fn from_file(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| ReconError::Config {
            path: Some(path.to_path_buf()),
            message: e.to_string(),
        })?;
        let parsed = serde_json::from_str(&text).map_err(|e| e.to_string());
        let config: Self = parsed.map_err(|message| ReconError::Config {
            path: Some(path.to_path_buf()),
            message,
        })?;
        config.validate().map_err(|e| match e {
            ReconError::Config { message, .. } => ReconError::Config {
                path: Some(path.to_path_buf()),
                message,
            },
            other => other,
        })?;
        Ok(config)
    }

    /// Checks the values that have a valid range.
    pub fn validate(&self) -> Result<()> {
        let positive = |what: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ReconError::config(format!(
                    "{what} must be positive, got {v}"
                )))
            }
        };
        positive(
            "offline.geometry.max_depth_m",
            self.offline.geometry.max_depth_m,
        )?;
        positive(
            "online.geometry.max_depth_m",
            self.online.geometry.max_depth_m,
        )?;
        positive(
            "offline.surfaces.distance_m",
            self.offline.surfaces.distance_m,
        )?;
        positive("online.map.resolution_m", self.online.map.resolution_m)?;
        for (what, t) in [
            (
                "offline.geometry.aabb_trim_frac",
                self.offline.geometry.aabb_trim_frac,
            ),
            (
                "online.geometry.aabb_trim_frac",
                self.online.geometry.aabb_trim_frac,
            ),
        ] {
            if !(0.0..0.5).contains(&t) {
                return Err(ReconError::config(format!(
                    "{what} must be in [0, 0.5), got {t}"
                )));
            }
        }
        if self.offline.surfaces.stride == 0 || self.online.map.stride == 0 {
            return Err(ReconError::config("strides must be at least 1"));
        }
        for up in [self.offline.world_up, self.online.world_up] {
            if up.vector().is_none() {
                return Err(ReconError::config(format!(
                    "world_up {:?} is not a direction",
                    up.0
                )));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_unknown_keys_fail() {
        StageConfig::default().validate().unwrap();
        let err = serde_json::from_str::<StageConfig>(r#"{"online": {"roi": {"margin": 3}}}"#)
            .unwrap_err()
            .to_string();
        assert!(err.contains("margin"), "{err}");
        let partial: StageConfig =
            serde_json::from_str(r#"{"offline": {"static_classes": ["surface"]}}"#).unwrap();
        assert_eq!(partial.offline.static_classes, vec![SURFACE]);
        assert_eq!(partial.online, OnlineConfig::default());
        let bad = StageConfig {
            online: OnlineConfig {
                world_up: WorldUp([0.0; 3]),
                ..OnlineConfig::default()
            },
            ..StageConfig::default()
        };
        assert!(bad.validate().is_err());
    }
}
