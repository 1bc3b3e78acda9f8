//! 3DMatch / 7-Scenes / tsdf-fusion: `frame-NNNNNN.color.png` (or `.color.jpg`),
//! `frame-NNNNNN.depth.png` (16-bit, mm) and `frame-NNNNNN.pose.txt` (4x4 row-major
//! `world_from_camera`) side by side; the camera matrix in `camera-intrinsics.txt` or
//! `intrinsics.K.txt`, next to the frames or one directory up.

use std::path::{Path, PathBuf};

use super::{list_files, FrameFiles, Scan};
use crate::{read_pose_txt, IntrinsicsSource, IoError, Result};

/// Intrinsics file names looked for, in order, beside the frames and then one level up.
const INTRINSICS_FILES: [&str; 3] = [
    "camera-intrinsics.txt",
    "intrinsics.K.txt",
    "intrinsics.txt",
];

pub(crate) fn scan(dir: &Path) -> Result<Scan> {
    let depths: Vec<PathBuf> = list_files(dir, &["png"])?
        .into_iter()
        .filter(|p| file_name(p).starts_with("frame-") && file_name(p).ends_with(".depth.png"))
        .collect();
    let mut frames = Vec::with_capacity(depths.len());
    let mut any_pose = false;
    let mut missing_pose = None;
    for depth in depths {
        let name = file_name(&depth).trim_end_matches(".depth.png").to_string();
        let color = ["png", "jpg"]
            .iter()
            .map(|ext| dir.join(format!("{name}.color.{ext}")))
            .find(|p| p.is_file())
            .ok_or_else(|| {
                IoError::invalid(
                    &depth,
                    format!("no {name}.color.png or {name}.color.jpg beside it"),
                )
            })?;
        let pose_path = dir.join(format!("{name}.pose.txt"));
        let world_from_camera = if pose_path.is_file() {
            any_pose = true;
            Some(read_pose_txt(&pose_path)?)
        } else {
            missing_pose.get_or_insert((pose_path, name.clone()));
            None
        };
        frames.push(FrameFiles {
            name,
            color,
            depth,
            world_from_camera,
            timestamp: None,
        });
    }
    if let (true, Some((path, frame))) = (any_pose, missing_pose) {
        return Err(IoError::MissingPose {
            path,
            frame,
            reason: "other frames have .pose.txt files, this one has none".into(),
        });
    }
    Ok(Scan {
        frames,
        intrinsics: Some(intrinsics(dir)),
    })
}

fn intrinsics(dir: &Path) -> IntrinsicsSource {
    let dirs = std::iter::once(dir).chain(dir.parent());
    for d in dirs {
        for name in INTRINSICS_FILES {
            let p = d.join(name);
            if p.is_file() {
                return IntrinsicsSource::File(p);
            }
        }
    }
    tracing::warn!(
        dir = %dir.display(),
        "no camera-intrinsics.txt beside the frames or one level up; using 7-Scenes' 585 585 320 240"
    );
    IntrinsicsSource::Pinhole {
        fx: 585.0,
        fy: 585.0,
        cx: 320.0,
        cy: 240.0,
    }
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}
