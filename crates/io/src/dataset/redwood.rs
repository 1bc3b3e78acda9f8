//! Redwood / Open3D: `color/` (JPEG or PNG) and `depth/` (16-bit PNG, mm), paired by
//! `rgbd.match` when present, else in sorted order; poses in `trajectory.log` (Redwood
//! log format: per frame a line of three ids, then the 4x4 `world_from_camera` rows).

use std::path::Path;

use semcell_core::Pose;

use super::{detect::color_dir, list_files, stem, FrameFiles, Scan};
use crate::text::{data_lines, exact_numbers, pose_from_rows, read_text};
use crate::{IntrinsicsSource, IoError, Result};

pub(crate) fn scan(dir: &Path) -> Result<Scan> {
    let pairs = pairs(dir)?;
    let log = dir.join("trajectory.log");
    let poses = if log.is_file() {
        Some(read_trajectory_log(&log)?)
    } else {
        None
    };
    let mut frames = Vec::with_capacity(pairs.len());
    for (k, (color, depth)) in pairs.into_iter().enumerate() {
        let name = stem(&color);
        let world_from_camera = match &poses {
            None => None,
            Some(p) => Some(*p.get(k).ok_or_else(|| IoError::MissingPose {
                path: log.clone(),
                frame: name.clone(),
                reason: format!("the log has {} poses for more frames", p.len()),
            })?),
        };
        frames.push(FrameFiles {
            name,
            color,
            depth,
            world_from_camera,
            timestamp: None,
        });
    }
    let intrinsics = ["intrinsic.json", "camera_intrinsic.json"]
        .into_iter()
        .map(|n| dir.join(n))
        .find(|p| p.is_file())
        .map(IntrinsicsSource::File)
        .unwrap_or_else(|| {
            tracing::info!(
                "redwood: no intrinsic.json; using Open3D's PrimeSense default 525 525 319.5 239.5"
            );
            IntrinsicsSource::Pinhole {
                fx: 525.0,
                fy: 525.0,
                cx: 319.5,
                cy: 239.5,
            }
        });
    Ok(Scan {
        frames,
        intrinsics: Some(intrinsics),
    })
}

/// `(colour, depth)` file pairs.
fn pairs(dir: &Path) -> Result<Vec<(std::path::PathBuf, std::path::PathBuf)>> {
    let matches = dir.join("rgbd.match");
    if matches.is_file() {
        // Lines `depth/00000.png color/00000.jpg`.
        let text = read_text(&matches)?;
        let mut out = Vec::new();
        for (line_no, line) in data_lines(&text) {
            let f: Vec<&str> = line.split_whitespace().collect();
            let [depth, color] = f[..] else {
                return Err(IoError::parse(
                    &matches,
                    line_no,
                    "expected `depth_file color_file`",
                ));
            };
            out.push((dir.join(color), dir.join(depth)));
        }
        return Ok(out);
    }
    let color_dir = color_dir(dir).unwrap_or_else(|| dir.join("color"));
    let colors = list_files(&color_dir, &["jpg", "jpeg", "png"])?;
    let depths = list_files(&dir.join("depth"), &["png"])?;
    if colors.len() != depths.len() {
        return Err(IoError::Dataset {
            path: dir.to_path_buf(),
            message: format!(
                "{} colour and {} depth images; without rgbd.match they are paired in order, so the counts must agree",
                colors.len(),
                depths.len()
            ),
        });
    }
    Ok(colors.into_iter().zip(depths).collect())
}

/// Reads a Redwood `.log` trajectory: blocks of one `id id id` line and four matrix rows.
pub fn read_trajectory_log(path: impl AsRef<Path>) -> Result<Vec<Pose>> {
    let path = path.as_ref();
    let text = read_text(path)?;
    let lines: Vec<(usize, &str)> = data_lines(&text).collect();
    if !lines.len().is_multiple_of(5) {
        let (line_no, _) = lines[lines.len() - lines.len() % 5];
        return Err(IoError::parse(
            path,
            line_no,
            "incomplete block: each pose is one id line and four matrix rows",
        ));
    }
    let mut poses = Vec::with_capacity(lines.len() / 5);
    for block in lines.chunks_exact(5) {
        let (id_line, ids) = block[0];
        exact_numbers(path, id_line, ids, 3, "the ids line of a pose block")?;
        let rows = block[1..]
            .iter()
            .map(|&(n, l)| exact_numbers(path, n, l, 4, "one row of a 4x4 pose"))
            .collect::<Result<Vec<_>>>()?;
        poses.push(pose_from_rows(path, block[1].0, &rows)?);
    }
    Ok(poses)
}
