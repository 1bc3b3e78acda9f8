//! ROS 2 image, calibration and transform messages to and from semcell's core types.
//!
//! Conventions (REP-118 for depth, `sensor_msgs/image_encodings.hpp` for names):
//! - colour `Image`: `rgb8`, `bgr8`, `rgba8`, `bgra8` or `mono8`, rows `step` bytes apart;
//!   `CompressedImage`: a JPEG or PNG file's bytes;
//! - depth `Image`: `16UC1` (or `mono16`) raw sensor units, `32FC1` metres (converted to
//!   units with the reader's depth scale, rounded; NaN, infinite, non-positive or out of
//!   range values become 0, "no measurement"); `CompressedImage`: a 16-bit PNG;
//! - `CameraInfo.k` = `fx 0 cx; 0 fy cy; 0 0 1`, row-major;
//! - a `Transform` from `child` to `parent` is `parent_from_child`.

use std::path::Path;

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::{DepthImage, Image, Intrinsics, Pose, RgbImage};
use semcell_msgs::types::geometry_msgs::{Point, Pose as PoseMsg, Quaternion, Transform, Vector3};
use semcell_msgs::types::sensor_msgs::{CameraInfo, CompressedImage, Image as ImageMsg};
use semcell_msgs::types::std_msgs::Header;

use crate::{decode_color_bytes, decode_depth_bytes};

/// Rows of `bpp`-byte pixels of `msg`, checking `step` and the data length.
fn rows(msg: &ImageMsg, bpp: usize) -> Result<impl Iterator<Item = &[u8]>, String> {
    let (w, h, step) = (msg.width as usize, msg.height as usize, msg.step as usize);
    if w == 0 || h == 0 {
        return Err(format!("{}x{} image is empty", msg.width, msg.height));
    }
    if step < w * bpp {
        return Err(format!("step {step} is less than width {w} x {bpp} bytes"));
    }
    if msg.data.len() < step * h {
        return Err(format!(
            "{} data bytes, expected step {step} x height {h}",
            msg.data.len()
        ));
    }
    Ok(msg.data.chunks(step).take(h).map(move |r| &r[..w * bpp]))
}

/// Reads one pixel's RGB from its bytes.
type PixelFn = fn(&[u8]) -> [u8; 3];

/// The colour image of an `Image` message.
pub fn color_from_image(msg: &ImageMsg) -> Result<RgbImage, String> {
    let (bpp, pixel): (usize, PixelFn) = match msg.encoding.as_str() {
        "rgb8" => (3, |p| [p[0], p[1], p[2]]),
        "rgba8" => (4, |p| [p[0], p[1], p[2]]),
        "bgr8" => (3, |p| [p[2], p[1], p[0]]),
        "bgra8" => (4, |p| [p[2], p[1], p[0]]),
        "mono8" => (1, |p| [p[0], p[0], p[0]]),
        other => {
            return Err(format!(
                "colour encoding {other:?} is not rgb8, bgr8, rgba8, bgra8 or mono8"
            ))
        }
    };
    let data = rows(msg, bpp)?
        .flat_map(|r| r.chunks_exact(bpp).map(pixel))
        .collect();
    Image::from_vec(msg.width, msg.height, data).map_err(|e| e.to_string())
}

/// The colour image of a `CompressedImage` (JPEG or PNG).
pub fn color_from_compressed(msg: &CompressedImage, source: &Path) -> Result<RgbImage, String> {
    decode_color_bytes(&msg.data, source).map_err(|e| format!("{} image: {e}", msg.format))
}

/// Raw depth in units of `1 / depth_scale` metres from an `Image` message.
pub fn depth_from_image(msg: &ImageMsg, depth_scale: f64) -> Result<DepthImage, String> {
    let big = msg.is_bigendian != 0;
    let data: Vec<u16> = match msg.encoding.as_str() {
        "16UC1" | "mono16" => rows(msg, 2)?
            .flat_map(|r| {
                r.chunks_exact(2).map(|b| {
                    if big {
                        u16::from_be_bytes([b[0], b[1]])
                    } else {
                        u16::from_le_bytes([b[0], b[1]])
                    }
                })
            })
            .collect(),
        "32FC1" => rows(msg, 4)?
            .flat_map(|r| {
                r.chunks_exact(4).map(|b| {
                    let b = [b[0], b[1], b[2], b[3]];
                    let m = if big {
                        f32::from_be_bytes(b)
                    } else {
                        f32::from_le_bytes(b)
                    } as f64;
                    let units = (m * depth_scale).round();
                    if units.is_finite() && units > 0.0 && units < 65535.0 {
                        units as u16
                    } else {
                        0
                    }
                })
            })
            .collect(),
        other => {
            return Err(format!(
                "depth encoding {other:?} is not 16UC1, mono16 or 32FC1"
            ))
        }
    };
    Image::from_vec(msg.width, msg.height, data).map_err(|e| e.to_string())
}

/// Raw depth from a `CompressedImage` holding a 16-bit PNG.
pub fn depth_from_compressed(msg: &CompressedImage, source: &Path) -> Result<DepthImage, String> {
    if msg.format.contains("compressedDepth") {
        return Err(format!("depth format {:?} (compressed_depth_image_transport) is not supported; record raw 16UC1", msg.format));
    }
    decode_depth_bytes(&msg.data, source).map_err(|e| format!("{} depth: {e}", msg.format))
}

/// The pinhole intrinsics of a `CameraInfo` (distortion is ignored: semcell expects
/// rectified, registered images).
pub fn intrinsics_from_camera_info(info: &CameraInfo) -> Result<Intrinsics, String> {
    let k = Intrinsics::new(
        info.k[0],
        info.k[4],
        info.k[2],
        info.k[5],
        info.width,
        info.height,
    );
    k.validate().map_err(|e| format!("CameraInfo: {e}"))?;
    Ok(k)
}

/// A `rgb8` `Image` of `img`.
pub fn image_from_color(img: &RgbImage, header: Header) -> ImageMsg {
    ImageMsg {
        header,
        height: img.height(),
        width: img.width(),
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: img.width() * 3,
        data: img.pixels().iter().flatten().copied().collect(),
    }
}

/// A `16UC1` little-endian `Image` of raw depth `img`.
pub fn image_from_depth(img: &DepthImage, header: Header) -> ImageMsg {
    ImageMsg {
        header,
        height: img.height(),
        width: img.width(),
        encoding: "16UC1".into(),
        is_bigendian: 0,
        step: img.width() * 2,
        data: img.pixels().iter().flat_map(|d| d.to_le_bytes()).collect(),
    }
}

/// A `CameraInfo` for undistorted images with intrinsics `k`.
pub fn camera_info_from(k: &Intrinsics, header: Header) -> CameraInfo {
    CameraInfo {
        header,
        height: k.height,
        width: k.width,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [
            k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0,
        ],
        ..Default::default()
    }
}

/// `parent_from_child` as a message.
pub fn transform_from_pose(pose: &Pose) -> Transform {
    let q = DQuat::from_mat3(&pose.rotation).normalize();
    let t = pose.translation;
    Transform {
        translation: Vector3 {
            x: t.x,
            y: t.y,
            z: t.z,
        },
        rotation: Quaternion {
            x: q.x,
            y: q.y,
            z: q.z,
            w: q.w,
        },
    }
}

/// `frame_from_camera` as a `geometry_msgs/Pose` (position and unit quaternion).
pub fn pose_msg_from(pose: &Pose) -> PoseMsg {
    let t = transform_from_pose(pose);
    let (v, rotation) = (t.translation, t.rotation);
    PoseMsg {
        position: Point {
            x: v.x,
            y: v.y,
            z: v.z,
        },
        orientation: rotation,
    }
}

/// The translation and (normalised) rotation of a transform; `None` for a zero or
/// non-finite quaternion or translation.
pub fn parts_from_transform(t: &Transform) -> Option<(DVec3, DQuat)> {
    let v = &t.translation;
    parts(DVec3::new(v.x, v.y, v.z), &t.rotation)
}

/// The position and (normalised) orientation of a pose, as [`parts_from_transform`].
pub fn parts_from_pose(p: &PoseMsg) -> Option<(DVec3, DQuat)> {
    let v = &p.position;
    parts(DVec3::new(v.x, v.y, v.z), &p.orientation)
}

fn parts(v: DVec3, r: &Quaternion) -> Option<(DVec3, DQuat)> {
    let q = DQuat::from_xyzw(r.x, r.y, r.z, r.w);
    let n = q.length();
    (n.is_finite() && n > 1e-6 && v.is_finite()).then(|| (v, q / n))
}
