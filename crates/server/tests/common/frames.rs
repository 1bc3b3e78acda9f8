//! How the test service reads frames: the current synthetic frame, uploads, files and
//! mini datasets (`color/NNNNNN.png`, `depth/NNNNNN.png`).

use std::path::Path;

use semcell_core::Intrinsics;
use semcell_server::{FrameSource, ServiceError};

use super::scene::{self, Frame};

/// Reads `frame`.
pub fn load(frame: &FrameSource) -> Result<Frame, ServiceError> {
    match frame {
        FrameSource::Current => Ok(scene::render("current", &[])),
        FrameSource::Upload {
            color_png,
            depth_png,
            intrinsics,
            name,
            ..
        } => decode(name, color_png, depth_png, None, *intrinsics),
        FrameSource::Files {
            color,
            depth,
            intrinsics,
            ..
        } => {
            let k = intrinsics
                .as_ref()
                .map(|p| read_intrinsics(p))
                .transpose()?;
            decode(&stem(color), &read(color)?, &read(depth)?, Some(color), k)
        }
        FrameSource::Dataset { dir, index } => {
            let c = dir.join(format!("color/{index:06}.png"));
            let d = dir.join(format!("depth/{index:06}.png"));
            if !c.exists() {
                return Err(ServiceError::NotFound {
                    what: format!("frame {index} of dataset {}", dir.display()),
                });
            }
            decode(
                &format!("{}#{index}", stem(dir)),
                &read(&c)?,
                &read(&d)?,
                Some(&c),
                None,
            )
        }
        other => Err(ServiceError::BadInput {
            path: None,
            message: format!("unsupported frame source {other:?}"),
        }),
    }
}

fn decode(
    name: &str,
    color: &[u8],
    depth: &[u8],
    path: Option<&Path>,
    k: Option<Intrinsics>,
) -> Result<Frame, ServiceError> {
    let bad = |what: &str, e: image::ImageError| ServiceError::BadInput {
        path: path.map(Path::to_path_buf),
        message: format!("{what}: {e}"),
    };
    let color = image::load_from_memory(color)
        .map_err(|e| bad("colour image", e))?
        .to_rgb8();
    let depth = image::load_from_memory(depth)
        .map_err(|e| bad("depth image", e))?
        .to_luma16();
    if color.dimensions() != depth.dimensions() {
        return Err(ServiceError::BadInput {
            path: path.map(Path::to_path_buf),
            message: "colour and depth sizes differ".into(),
        });
    }
    let cam = scene::camera();
    let k = k.unwrap_or_else(|| {
        cam.scaled(
            color.width() as f64 / cam.width as f64,
            color.height() as f64 / cam.height as f64,
        )
    });
    Ok(Frame {
        name: name.to_string(),
        color,
        depth,
        k,
    })
}

fn read(p: &Path) -> Result<Vec<u8>, ServiceError> {
    std::fs::read(p).map_err(|e| ServiceError::BadInput {
        path: Some(p.to_path_buf()),
        message: e.to_string(),
    })
}

fn read_intrinsics(p: &Path) -> Result<Intrinsics, ServiceError> {
    serde_json::from_slice(&read(p)?).map_err(|e| ServiceError::BadInput {
        path: Some(p.to_path_buf()),
        message: e.to_string(),
    })
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map_or_else(|| "frame".into(), |s| s.to_string_lossy().into_owned())
}
