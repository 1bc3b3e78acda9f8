//! The exact input of a fusion bench, written for `bench/fusion_peer.py`, so that OctoMap
//! and Open3D integrate the same frames, poses and points.
//!
//! Files in the folder (all little-endian, row-major):
//! - `frame_NNN.points.f64`: the points the `fusion` case inserts for frame NNN
//!   ([`semcell_map::fusion::labelled_cloud`], posed by `world_from_camera` in double
//!   precision), `x y z` doubles in the world frame (pyoctomap rounds them to float as
//!   we do);
//! - `frame_NNN.depth.u16`: the depth image those points come from (people's pixels
//!   zeroed, as fused), raw sensor units;
//! - `frame_NNN.color.u8`: the colour image, `r g b` bytes;
//! - `meta.json`: size, intrinsics, depth scale, truncation, stride, max range, the
//!   leaf sizes, thread counts and pass counts, and per frame its name, pose
//!   (`world_from_camera`, 4x4 row-major), sensor origin and point count.

use std::path::Path;

use semcell_core::ClassTable;
use semcell_map::fusion::{labelled_cloud, FusionConfig};
use serde_json::json;

use super::{frame_error, BenchFrame, FusionBench, FusionBenchError};

/// Writes the input of `frames` under `bench` to `dir` (created when missing); each
/// file atomically, `meta.json` last.
pub fn export(
    dir: &Path,
    frames: &[BenchFrame],
    classes: &ClassTable,
    bench: &FusionBench,
    input: &str,
) -> Result<(), FusionBenchError> {
    if frames.is_empty() {
        return Err(FusionBenchError::Config("no frames to export".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| semcell_io::IoError::os(dir, e))?;
    let fusion = FusionConfig {
        excluded_classes: bench
            .person_classes
            .iter()
            .filter_map(|c| classes.id(c))
            .collect(),
        ..bench.fusion.clone()
    };
    let mut metas = Vec::new();
    for (i, f) in frames.iter().enumerate() {
        let lc = labelled_cloud(&f.frame, &f.labels, Some(&f.scores), &fusion)
            .map_err(|e| frame_error(f, e))?;
        let pose = f.frame.world_from_camera.unwrap_or_default();
        let mut points = Vec::with_capacity(lc.cloud.len() * 24);
        for &p in &lc.cloud.positions {
            for v in (pose * p).to_array() {
                points.extend_from_slice(&v.to_le_bytes());
            }
        }
        write(dir, &format!("frame_{i:03}.points.f64"), &points)?;
        // The depth as fused: dropped pixels (people, their margin, veils) have no
        // point, so they have no depth either.
        let kept = kept_depth(f, &fusion);
        let depth: Vec<u8> = kept.iter().flat_map(|d| d.to_le_bytes()).collect();
        write(dir, &format!("frame_{i:03}.depth.u16"), &depth)?;
        let color: Vec<u8> = f.frame.color.pixels().iter().flatten().copied().collect();
        write(dir, &format!("frame_{i:03}.color.u8"), &color)?;
        let m = pose.to_rows();
        metas.push(json!({
            "name": f.frame.name,
            "world_from_camera": m,
            "origin": pose.translation.to_array(),
            "points": lc.cloud.len(),
        }));
    }
    let f0 = &frames[0].frame;
    let k = &f0.intrinsics;
    let meta = json!({
        "input": input,
        "width": k.width,
        "height": k.height,
        "fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy,
        "depth_scale": f0.depth_scale,
        "max_depth_m": bench.fusion.cloud.max_depth_m,
        "stride": bench.fusion.cloud.stride,
        "max_range_m": bench.fusion.insert.max_range_m,
        "resolutions": bench.resolutions_m,
        "threads": bench.threads,
        "warmup": bench.warmup,
        "repeats": bench.repeats,
        "frames": metas,
    });
    let text =
        serde_json::to_string_pretty(&meta).map_err(|e| FusionBenchError::Config(e.to_string()))?;
    write(dir, "meta.json", text.as_bytes())
}

/// The frame's depth with the pixels the fusion drops (people and their margin, veil
/// pixels: [`semcell_map::fusion::dropped_pixels`]) set to 0.
fn kept_depth(f: &BenchFrame, fusion: &FusionConfig) -> Vec<u16> {
    let dropped = semcell_map::fusion::dropped_pixels(&f.frame, &f.labels, fusion);
    f.frame
        .depth
        .pixels()
        .iter()
        .zip(dropped.pixels())
        .map(|(&d, &x)| if x { 0 } else { d })
        .collect()
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> Result<(), FusionBenchError> {
    Ok(semcell_io::atomic_write(dir.join(name), |w| {
        std::io::Write::write_all(w, bytes)
    })?)
}
