//! Where a command's RGB-D frames come from: `--dataset DIR` or `--bag FILE.mcap` (with
//! `--frame N` or `--frames A..B`) or explicit `--color F --depth F --intrinsics F`, plus
//! overrides.
//!
//! Commands flatten [`FrameArgs`] into their own arguments and call
//! [`FrameArgs::open`]; the returned [`FrameSource`] has [`FrameSource::len`] and
//! [`FrameSource::frame`]. Every error it returns is marked as bad input (exit code 2).
//!
//! ```ignore
//! #[derive(clap::Args)]
//! struct Args {
//!     #[command(flatten)]
//!     frames: FrameArgs,
//! }
//! let source = args.frames.open()?;
//! for i in 0..source.len() {
//!     let frame = source.frame(i)?;
//!     let cloud = cloud_from_rgbd(&frame, None, &source.cloud_config())?;
//! }
//! ```

use std::ops::Range;
use std::path::PathBuf;

use anyhow::bail;
use semcell_io::rosbag::{BagFrames, BagOptions};
use semcell_io::{Dataset, DatasetOptions, IntrinsicsSource, Layout};
use semcell_map::cloud::CloudConfig;

use crate::exit::{bad_input, ResultExt};

mod bag;
mod range;
mod source;

pub use bag::BagTopicArgs;
pub use range::FrameRange;
pub use source::FrameSource;
use source::Kind;

/// Depth units per metre for explicit `--color/--depth` files (millimetres).
const FILES_DEFAULT_DEPTH_SCALE: f64 = 1000.0;

/// RGB-D input arguments, shared by every command that reads frames.
#[derive(Debug, Clone, Default, clap::Args)]
#[command(next_help_heading = "Input frames")]
pub struct FrameArgs {
    /// RGB-D dataset folder: TUM, 3DMatch/7-Scenes, Redwood or slambook (detected; a
    /// single dataset below the folder is found too).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["color", "depth", "bag"])]
    pub dataset: Option<PathBuf>,
    /// rosbag2 MCAP file (`ros2 bag record -s mcap ...`): colour, depth and CameraInfo
    /// from the `--*-topic` topics (default: the RealSense ROS 2 wrapper's), the pose
    /// from `--pose-from`; colour and depth paired by stamp as dataset frames are.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["color", "depth"])]
    pub bag: Option<PathBuf>,
    #[command(flatten)]
    pub bag_topics: BagTopicArgs,
    /// Dataset layout, when detection is not wanted.
    #[arg(long, value_enum, requires = "dataset")]
    pub layout: Option<LayoutArg>,
    /// One frame of the dataset or bag, by index from 0 [default: 0 for single-frame
    /// commands].
    #[arg(long, value_name = "N", conflicts_with = "frames")]
    pub frame: Option<usize>,
    /// Frames of the dataset or bag: `A..B` (B excluded), `A..=B`, `A..` [default: all].
    #[arg(long, value_name = "A..B")]
    pub frames: Option<FrameRange>,
    /// Colour image (PNG/JPEG, 8-bit), with --depth and --intrinsics.
    #[arg(long, value_name = "FILE", requires = "depth")]
    pub color: Option<PathBuf>,
    /// Depth image (16-bit PNG or PGM), with --color and --intrinsics.
    #[arg(long, value_name = "FILE", requires = "color")]
    pub depth: Option<PathBuf>,
    /// 4x4 `world_from_camera` pose file for --color/--depth (row-major text).
    #[arg(long, value_name = "FILE", requires = "color")]
    pub pose: Option<PathBuf>,
    /// Intrinsics: Open3D or plain JSON, a 3x3 matrix text file, or `fx,fy,cx,cy`;
    /// overrides the dataset's (or the bag's CameraInfo).
    #[arg(long, value_name = "FILE|fx,fy,cx,cy")]
    pub intrinsics: Option<String>,
    /// Depth units per metre (1000 = mm, 5000 = TUM); overrides the dataset's
    /// [default: the layout's; 1000 for --depth files].
    #[arg(long, value_name = "UNITS")]
    pub depth_scale: Option<f64>,
    /// Depth truncation in metres: pixels at or beyond it are dropped [default: 3.0,
    /// Open3D's].
    #[arg(long, value_name = "M")]
    pub max_depth: Option<f64>,
}

/// `--layout` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LayoutArg {
    /// TUM RGB-D (rgb.txt, depth.txt, groundtruth.txt).
    Tum,
    /// 3DMatch / 7-Scenes / tsdf-fusion (frame-NNNNNN.*).
    #[value(name = "3dmatch")]
    ThreeDMatch,
    /// Redwood / Open3D (color/, depth/, trajectory.log).
    Redwood,
    /// slambook (color/, depth/, pose.txt).
    Slambook,
}

impl From<LayoutArg> for Layout {
    fn from(l: LayoutArg) -> Self {
        match l {
            LayoutArg::Tum => Layout::Tum,
            LayoutArg::ThreeDMatch => Layout::ThreeDMatch,
            LayoutArg::Redwood => Layout::Redwood,
            LayoutArg::Slambook => Layout::Slambook,
        }
    }
}

impl FrameArgs {
    /// Checks the arguments and opens the input (a dataset's index and poses are read
    /// now, images by [`FrameSource::frame`]). Errors are bad input.
    pub fn open(&self) -> anyhow::Result<FrameSource> {
        let max_depth_m = self.max_depth.unwrap_or(CloudConfig::default().max_depth_m);
        if max_depth_m.is_nan() || max_depth_m <= 0.0 {
            return Err(bad_input(anyhow::anyhow!(
                "--max-depth must be positive, got {max_depth_m}"
            )));
        }
        if let Some(s) = self.depth_scale {
            if !(s.is_finite() && s > 0.0) {
                return Err(bad_input(anyhow::anyhow!(
                    "--depth-scale must be a positive number, got {s}"
                )));
            }
        }
        let intrinsics = self.intrinsics.as_deref().map(IntrinsicsSource::parse_arg);
        let selected = self.frame.is_some() || self.frames.is_some();
        if selected && self.dataset.is_none() && self.bag.is_none() {
            return Err(bad_input(anyhow::anyhow!(
                "--frame/--frames select frames of a --dataset or a --bag"
            )));
        }
        if let Some(path) = &self.bag {
            if self.layout.is_some() || self.pose.is_some() {
                return Err(bad_input(anyhow::anyhow!(
                    "--layout and --pose are for datasets and files; a bag's pose is --pose-from"
                )));
            }
            // A bag's images are decoded later: the override must carry its image size.
            let intrinsics = match intrinsics {
                Some(IntrinsicsSource::File(file)) => {
                    Some(semcell_io::read_intrinsics(&file, None).bad_input()?)
                }
                Some(_) => {
                    return Err(bad_input(anyhow::anyhow!(
                        "--intrinsics for a --bag must be a JSON file with width and height \
                         (the bag's images are not decoded yet)"
                    )))
                }
                None => None,
            };
            let options = BagOptions {
                topics: self.bag_topics.topics().map_err(bad_input)?,
                depth_scale: self.depth_scale,
                intrinsics,
                ..BagOptions::default()
            };
            let bag = BagFrames::open(path, &options).bad_input()?;
            let indices = self.selection(bag.len()).bad_input()?;
            return Ok(FrameSource {
                kind: Kind::Bag(Box::new(bag::BagSelection::new(bag, indices))),
                max_depth_m,
                ranged: self.frames.is_some(),
            });
        }
        let kind = match (&self.dataset, &self.color, &self.depth) {
            (Some(dir), None, None) => {
                let options = DatasetOptions {
                    layout: self.layout.map(Layout::from),
                    depth_scale: self.depth_scale,
                    intrinsics,
                };
                let dataset = Dataset::open_with(dir, &options).bad_input()?;
                let indices = self.selection(dataset.len()).bad_input()?;
                Kind::Dataset { dataset, indices }
            }
            (None, Some(color), Some(depth)) => {
                let Some(intrinsics) = intrinsics else {
                    return Err(bad_input(anyhow::anyhow!(
                        "--color/--depth need --intrinsics (a JSON or 3x3 text file, or fx,fy,cx,cy)"
                    )));
                };
                Kind::Files {
                    color: color.clone(),
                    depth: depth.clone(),
                    pose: self.pose.clone(),
                    intrinsics,
                    depth_scale: self.depth_scale.unwrap_or(FILES_DEFAULT_DEPTH_SCALE),
                }
            }
            _ => {
                return Err(bad_input(anyhow::anyhow!(
                    "no input frames: give --dataset DIR, --bag FILE.mcap, or --color FILE --depth FILE --intrinsics FILE"
                )))
            }
        };
        Ok(FrameSource {
            kind,
            max_depth_m,
            ranged: self.frames.is_some(),
        })
    }

    fn selection(&self, len: usize) -> anyhow::Result<Range<usize>> {
        let range = match (self.frame, self.frames) {
            (Some(n), _) => n..n + 1,
            (None, Some(r)) => r.start..r.end.unwrap_or(len),
            (None, None) => 0..len,
        };
        if range.end > len {
            bail!(
                "frame{} {} requested, but the input has {len} frames (0..{len})",
                if range.len() > 1 { "s" } else { "" },
                if range.len() > 1 {
                    format!("{}..{}", range.start, range.end)
                } else {
                    range.start.to_string()
                }
            );
        }
        Ok(range)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_input_is_bad_input() {
        let err = FrameArgs::default().open().unwrap_err();
        assert!(err.to_string().contains("no input frames"));
        assert!(err.chain().any(|e| e.is::<crate::exit::BadInput>()));
        let args = FrameArgs {
            color: Some("c.png".into()),
            depth: Some("d.png".into()),
            ..Default::default()
        };
        assert!(args
            .open()
            .unwrap_err()
            .to_string()
            .contains("need --intrinsics"));
        let args = FrameArgs {
            max_depth: Some(-1.0),
            ..Default::default()
        };
        assert!(args.open().unwrap_err().to_string().contains("--max-depth"));
    }

    /// A bag's frames are decoded a batch at a time (`BAG_BATCH`): asked in any order,
    /// across batches and back, each is the frame that was written.
    #[test]
    fn bag_frames_come_in_batches_in_any_order() {
        use semcell_core::glam::DVec3;
        use semcell_core::{Image, Intrinsics, Pose, RgbdFrame};
        use semcell_io::rosbag::{BagTopics, BagWriter};
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("seq.mcap");
        let k = Intrinsics::new(50.0, 50.0, 3.5, 2.5, 8, 6);
        let mut bag = BagWriter::create(&path).unwrap();
        for i in 0..40u8 {
            let color = Image::filled(8, 6, [i, 255 - i, 7]);
            let depth = Image::filled(8, 6, 1000 + u16::from(i));
            let mut f = RgbdFrame::new(color, depth, 1000.0, k, i.to_string()).unwrap();
            f.world_from_camera = Some(Pose::from_translation(DVec3::new(
                0.1 * f64::from(i),
                0.0,
                0.0,
            )));
            f.timestamp = Some(100.0 + 0.1 * f64::from(i));
            bag.write_frame(&f, &BagTopics::default()).unwrap();
        }
        bag.finish().unwrap();
        let args = FrameArgs {
            bag: Some(path),
            frames: Some("5..40".parse().unwrap()),
            ..Default::default()
        };
        let source = args.open().unwrap();
        assert_eq!(source.len(), 35);
        for i in [0usize, 1, 15, 16, 34, 3, 20, 16] {
            let f = source.frame(i).unwrap();
            let n = (i + 5) as u8;
            assert_eq!(f.color.get(0, 0), [n, 255 - n, 7], "frame {i}");
            assert_eq!(f.depth.get(7, 5), 1000 + u16::from(n), "frame {i}");
            let x = f.world_from_camera.unwrap().translation.x;
            assert!((x - 0.1 * f64::from(n)).abs() < 1e-9, "frame {i}: x {x}");
        }
        assert!(source.frame(35).is_err());
        assert!(source
            .describe()
            .contains("rosbag2 MCAP, frames 5..40 of 40"));
    }
}
