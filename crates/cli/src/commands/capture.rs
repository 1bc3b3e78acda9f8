//! `semcell capture`: save every N-th frame of any frame source (a dataset folder, a
//! rosbag2 MCAP, a pair of files) into a 3DMatch-layout folder that semcell reads back
//! as a dataset and that labelling tools (labelme, YOLO_mark) open as a folder of
//! colour PNGs: the design's "capture frames, then label them".

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use semcell_core::{Image, RgbdFrame};
use semcell_io::IoError;
use serde_json::json;

use crate::exit::bad_input;
use crate::frame_args::FrameArgs;

const EXAMPLES: &str = "\
Examples:
  # Every 10th frame of a RealSense recording, poses from tf frame `map`
  semcell capture --bag run.mcap --every 10 --out captures/bench-1

  # Frames 0..300 of a TUM sequence, every 30th; then label the colour PNGs in labelme
  semcell capture --dataset ../shared/data/rgbd/tum_fr1_desk --frames 0..300 --every 30 --out cap
  labelme cap --output cap/labelme

The folder: frame-NNNNNN.color.png, .depth.png (16-bit millimetres), .pose.txt (4x4
world_from_camera, when the source has poses), camera-intrinsics.txt and intrinsics.json,
and capture.json (source, the source index and stamp of every frame). `semcell cloud
--dataset DIR` and every other frame-reading command read it back.";

/// Depth units per metre of the 3DMatch layout (millimetres).
const MM_PER_M: f64 = 1000.0;

/// Arguments of `semcell capture`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = EXAMPLES)]
pub struct Args {
    /// Output folder (3DMatch layout); written whole or not at all.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Keep every N-th frame of the selection, starting with the first.
    #[arg(long, value_name = "N", default_value_t = 1)]
    every: usize,
    /// Replace `--out` when it exists (only a folder an earlier capture wrote).
    #[arg(long)]
    replace: bool,
    #[command(flatten)]
    frames: FrameArgs,
}

/// Runs `semcell capture`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.every == 0 {
        return Err(bad_input(anyhow::anyhow!("--every must be at least 1")));
    }
    check_output(&args.out, args.replace)?;
    let source = args.frames.open()?;
    let picked: Vec<usize> = (0..source.len()).step_by(args.every).collect();
    let mut intrinsics = None;
    let records = semcell_io::atomic_dir(&args.out, |tmp| -> anyhow::Result<Vec<_>> {
        let mut records = Vec::with_capacity(picked.len());
        for (n, &i) in picked.iter().enumerate() {
            let frame = source.frame(i)?;
            if *intrinsics.get_or_insert(frame.intrinsics) != frame.intrinsics {
                return Err(bad_input(anyhow::anyhow!(
                    "frame {} has other intrinsics than the first: one capture folder is one camera",
                    frame.name
                )));
            }
            write_frame(tmp, n, &frame)?;
            records.push(json!({
                "name": format!("frame-{n:06}"),
                "source_index": source.dataset_index(i),
                "source_name": frame.name,
                "timestamp_s": frame.timestamp,
                "posed": frame.world_from_camera.is_some(),
            }));
        }
        let Some(k) = intrinsics else {
            return Err(bad_input(anyhow::anyhow!("no frames selected")));
        };
        semcell_io::write_intrinsics_txt(tmp.join("camera-intrinsics.txt"), &k)?;
        semcell_io::write_intrinsics_json(tmp.join("intrinsics.json"), &k)?;
        let manifest = json!({
            "format": "semcell-capture",
            "version": 1,
            "layout": "3dmatch",
            "depth_scale": MM_PER_M,
            "source": source.describe(),
            "every": args.every,
            "frames": records,
        });
        std::fs::write(
            tmp.join("capture.json"),
            serde_json::to_string_pretty(&manifest)?,
        )
        .map_err(|e| IoError::os(tmp, e))?;
        Ok(records)
    })?;
    println!(
        "captured {} of {} frames into {} (3DMatch layout; label the *.color.png files)",
        records.len(),
        source.len(),
        args.out.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// Refuses an existing `out` unless `replace` and it holds an earlier capture.
fn check_output(out: &Path, replace: bool) -> anyhow::Result<()> {
    let non_empty = std::fs::read_dir(out).is_ok_and(|mut d| d.next().is_some());
    if !non_empty {
        return Ok(());
    }
    let earlier = out.join("capture.json").is_file();
    match (replace, earlier) {
        (true, true) => Ok(()),
        (true, false) => Err(bad_input(anyhow::anyhow!(
            "{} is not a folder semcell capture wrote (no capture.json): not replacing it",
            out.display()
        ))),
        (false, _) => Err(bad_input(anyhow::anyhow!(
            "{} exists and is not empty (--replace to overwrite an earlier capture)",
            out.display()
        ))),
    }
}

/// Writes frame `n` as `frame-NNNNNN.{color.png, depth.png, pose.txt}`, depth converted
/// to millimetres (rounded; 0 stays invalid, beyond 65.535 m is clipped to invalid).
fn write_frame(dir: &Path, n: usize, frame: &RgbdFrame) -> anyhow::Result<()> {
    let base = dir.join(format!("frame-{n:06}"));
    let with = |suffix: &str| PathBuf::from(format!("{}{suffix}", base.display()));
    semcell_io::write_color_png(with(".color.png"), &frame.color)?;
    let to_mm = MM_PER_M / frame.depth_scale;
    let depth = if to_mm == 1.0 {
        frame.depth.clone()
    } else {
        let (w, h) = frame.depth.size();
        Image::from_fn(w, h, |x, y| {
            let mm = (f64::from(frame.depth.get(x, y)) * to_mm).round();
            if mm <= f64::from(u16::MAX) {
                mm as u16
            } else {
                0
            }
        })
    };
    semcell_io::write_depth_png(with(".depth.png"), &depth)?;
    if let Some(pose) = &frame.world_from_camera {
        semcell_io::write_pose_txt(with(".pose.txt"), pose)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_existing_folder_is_kept_unless_it_is_an_earlier_capture() {
        let dir = tempfile::tempdir().unwrap();
        assert!(check_output(&dir.path().join("new"), false).is_ok());
        std::fs::write(dir.path().join("precious.txt"), "x").unwrap();
        assert!(check_output(dir.path(), false).is_err());
        assert!(check_output(dir.path(), true).is_err());
        std::fs::write(dir.path().join("capture.json"), "{}").unwrap();
        assert!(check_output(dir.path(), true).is_ok());
    }
}
