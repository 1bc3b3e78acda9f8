//! RGB-D frame to point cloud, point for point as Open3D's
//! `PointCloud.create_from_rgbd_image(RGBDImage.create_from_color_and_depth(color, depth,
//! depth_scale, depth_trunc, convert_rgb_to_intensity=False), intrinsic)`.
//!
//! What Open3D does, and so what [`cloud_from_rgbd`] does (Open3D 0.20,
//! `Image::ConvertDepthToFloatImage` and `CreatePointCloudFromRGBDImageT`):
//!
//! 1. depth in metres is `float(raw) / float(depth_scale)`, in single precision;
//! 2. a pixel is kept when that value is `> 0` and `< depth_trunc` (the float compared
//!    with the double truncation, so `d >= depth_trunc` drops it);
//! 3. pixels are visited row by row, left to right, so the point order is the pixel
//!    order of the kept pixels;
//! 4. `z = d` (widened to double), `x = (u - cx) * z / fx`, `y = (v - cy) * z / fy`
//!    (pinhole back-projection, in that operation order).
//!
//! Differences, all documented: the raw value 65535 is "no measurement" here (as in
//! 7-Scenes) while Open3D keeps it when it is below the truncation; an optional pixel
//! stride (Open3D offers one only for depth-only clouds, where it keeps pixels whose row
//! and column are multiples of the stride; so do we); an optional label image carried
//! as per-point labels; an optional transform to the world frame with the frame's pose.
//! Colours are the decoded image's: PNG decodes identically everywhere, but JPEG
//! decoders round their inverse DCT differently (up to 3 levels on 0.6% of the channels
//! of a Redwood frame against Open3D's libjpeg-turbo).
//!
//! ```
//! use semcell_core::{Image, Intrinsics, RgbdFrame};
//! use semcell_map::cloud::{cloud_from_rgbd, CloudConfig};
//! let k = Intrinsics::new(500.0, 500.0, 1.0, 1.0, 3, 3);
//! let depth = Image::from_fn(3, 3, |x, _| if x == 0 { 0 } else { 2000u16 });
//! let frame = RgbdFrame::new(Image::filled(3, 3, [9, 8, 7]), depth, 1000.0, k, "f").unwrap();
//! let cloud = cloud_from_rgbd(&frame, None, &CloudConfig::default()).unwrap();
//! assert_eq!(cloud.len(), 6); // column 0 has no depth
//! assert_eq!(cloud.positions[0].to_array(), [0.0, -0.004, 2.0]); // pixel (1, 0) at 2 m
//! assert_eq!(cloud.colors[0], [9, 8, 7]);
//! ```
//!
//! # Coordinate system
//! Camera frame (x right, y down, z forward) unless [`CloudConfig::to_world`], then the
//! dataset's world frame via `world_from_camera`.
//!
//! # Units
//! Metres; depth scale in raw units per metre.

use semcell_core::{glam::DVec3, LabelImage, PointCloud, RgbdFrame};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Open3D's default `depth_trunc` (metres), our default truncation.
pub const DEFAULT_MAX_DEPTH_M: f64 = 3.0;

/// How a frame becomes a point cloud.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CloudConfig {
    /// Pixels at this depth or farther are dropped (Open3D's `depth_trunc`), metres.
    pub max_depth_m: f64,
    /// Keep only pixels whose row and column are multiples of this (1 = every pixel).
    pub stride: u32,
    /// Transform points to the world frame with the frame's `world_from_camera`
    /// (an error when the frame has no pose).
    pub to_world: bool,
}

impl Default for CloudConfig {
    fn default() -> Self {
        Self {
            max_depth_m: DEFAULT_MAX_DEPTH_M,
            stride: 1,
            to_world: false,
        }
    }
}

/// Errors from building or downsampling point clouds.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum CloudError {
    /// The label image does not match the frame's size.
    #[error(
        "frame {frame:?}: label image is {label_width}x{label_height}, frame is {width}x{height}"
    )]
    LabelSize {
        /// Frame name.
        frame: String,
        /// Label image width.
        label_width: u32,
        /// Label image height.
        label_height: u32,
        /// Frame width.
        width: u32,
        /// Frame height.
        height: u32,
    },
    /// `to_world` was asked for a frame without a pose.
    #[error(
        "frame {frame:?} has no pose (world_from_camera), so it cannot be put in the world frame"
    )]
    MissingPose {
        /// Frame name.
        frame: String,
    },
    /// A configuration value out of range.
    #[error("invalid {what}: {value}")]
    InvalidConfig {
        /// The parameter.
        what: &'static str,
        /// Its value, formatted.
        value: String,
    },
    /// The voxel grid over the cloud's extent would need more cells than we can index.
    #[error("voxel size {voxel_size_m} m is too small for a cloud {extent_m:?} m across")]
    TooManyVoxels {
        /// The voxel size asked for.
        voxel_size_m: f64,
        /// The cloud's extent per axis.
        extent_m: [f64; 3],
    },
}

impl CloudConfig {
    /// Checks the values (positive truncation, stride at least 1).
    pub fn validate(&self) -> Result<(), CloudError> {
        if self.max_depth_m.is_nan() || self.max_depth_m <= 0.0 {
            return Err(CloudError::InvalidConfig {
                what: "max depth (m)",
                value: self.max_depth_m.to_string(),
            });
        }
        if self.stride == 0 {
            return Err(CloudError::InvalidConfig {
                what: "pixel stride",
                value: "0".into(),
            });
        }
        Ok(())
    }
}

/// Calls `visit(pixel index, point)` for every depth pixel of `frame` that
/// [`cloud_from_rgbd`] keeps (truncation and stride of `config`), in its order, with
/// the point in the camera frame (`config.to_world` is not applied); the pixel index
/// is `v * width + u`. Steps 1-4 of the module docs.
pub fn for_each_point(
    frame: &RgbdFrame,
    config: &CloudConfig,
    mut visit: impl FnMut(usize, DVec3),
) {
    let (width, height) = frame.depth.size();
    let k = &frame.intrinsics;
    let stride = config.stride.max(1) as usize;
    let scale = frame.depth_scale as f32;
    // (u - cx) per kept column, computed once: the same double Open3D computes per pixel.
    let du: Vec<(usize, f64)> = (0..width as usize)
        .step_by(stride)
        .map(|u| (u, u as f64 - k.cx))
        .collect();
    for v in (0..height).step_by(stride) {
        let depth_row = frame.depth.row(v);
        let row_start = v as usize * width as usize;
        let dv = v as f64 - k.cy;
        for &(u, du) in &du {
            let raw = depth_row[u];
            if raw == 0 || raw == u16::MAX {
                continue;
            }
            let d = raw as f32 / scale;
            // Open3D: `if (*p >= depth_trunc) *p = 0.0f;` then keeps `*p > 0`.
            if d <= 0.0 || d as f64 >= config.max_depth_m {
                continue;
            }
            let z = d as f64;
            visit(row_start + u, DVec3::new(du * z / k.fx, dv * z / k.fy, z));
        }
    }
}

/// Back-projects every valid depth pixel of `frame` to a coloured point, with the
/// pixel's label from `labels` when given (same size as the frame). The points come
/// in pixel order (row by row), exactly as Open3D produces them; see the module docs.
pub fn cloud_from_rgbd(
    frame: &RgbdFrame,
    labels: Option<&LabelImage>,
    config: &CloudConfig,
) -> Result<PointCloud, CloudError> {
    config.validate()?;
    let (width, height) = frame.depth.size();
    if let Some(l) = labels {
        if l.size() != (width, height) {
            return Err(CloudError::LabelSize {
                frame: frame.name.clone(),
                label_width: l.width(),
                label_height: l.height(),
                width,
                height,
            });
        }
    }
    let world_from_camera = match (config.to_world, frame.world_from_camera) {
        (false, _) => None,
        (true, Some(p)) => Some(p),
        (true, None) => {
            return Err(CloudError::MissingPose {
                frame: frame.name.clone(),
            })
        }
    };
    let (w, h) = (width as usize, height as usize);
    let n_max = w.div_ceil(config.stride as usize) * h.div_ceil(config.stride as usize);
    let mut cloud = PointCloud::with_capacity(n_max, true, labels.is_some());
    let colors = frame.color.pixels();
    for_each_point(frame, config, |i, p| {
        cloud.positions.push(p);
        cloud.colors.push(colors[i]);
        if let Some(l) = labels {
            cloud.labels.push(l.pixels()[i]);
        }
    });
    if let Some(pose) = world_from_camera {
        cloud.transform(&pose);
    }
    tracing::trace!(frame = %frame.name, points = cloud.len(), "cloud from RGB-D");
    Ok(cloud)
}
