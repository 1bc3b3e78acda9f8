//! [`FrameSource`]: the opened input of a frame-reading command.

use std::ops::Range;
use std::path::PathBuf;

use semcell_core::RgbdFrame;
use semcell_io::{Dataset, IntrinsicsSource};
use semcell_map::cloud::CloudConfig;

use crate::exit::{bad_input, ResultExt};

/// Opened frame input: a dataset or a bag with a selection of frames, or one frame from
/// files.
#[derive(Debug)]
pub struct FrameSource {
    pub(super) kind: Kind,
    pub(super) max_depth_m: f64,
    /// True when the user selected several frames explicitly (`--frames`).
    pub(super) ranged: bool,
}

#[derive(Debug)]
pub(super) enum Kind {
    Dataset {
        dataset: Dataset,
        indices: Range<usize>,
    },
    Files {
        color: PathBuf,
        depth: PathBuf,
        pose: Option<PathBuf>,
        intrinsics: IntrinsicsSource,
        depth_scale: f64,
    },
    Bag(Box<super::bag::BagSelection>),
}

impl FrameSource {
    /// Number of selected frames.
    pub fn len(&self) -> usize {
        match &self.kind {
            Kind::Dataset { indices, .. } => indices.len(),
            Kind::Bag(b) => b.indices.len(),
            Kind::Files { .. } => 1,
        }
    }

    /// True when no frame is selected (never, for an opened source).
    #[allow(dead_code)] // the pair of `len`, for clippy's len_without_is_empty
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Loads the `i`-th selected frame (0-based within the selection). Bad input on
    /// unreadable files, sizes that disagree and the like.
    pub fn frame(&self, i: usize) -> anyhow::Result<RgbdFrame> {
        match &self.kind {
            Kind::Dataset { dataset, indices } => {
                let Some(index) = indices.clone().nth(i) else {
                    return Err(bad_input(anyhow::anyhow!(
                        "frame {i} of {} selected requested",
                        indices.len()
                    )));
                };
                dataset.frame(index).bad_input()
            }
            Kind::Bag(b) => {
                let Some(index) = b.indices.clone().nth(i) else {
                    return Err(bad_input(anyhow::anyhow!(
                        "frame {i} of {} selected requested",
                        b.indices.len()
                    )));
                };
                b.frame(index)
            }
            Kind::Files {
                color,
                depth,
                pose,
                intrinsics,
                depth_scale,
            } => {
                if i != 0 {
                    return Err(bad_input(anyhow::anyhow!(
                        "frame {i} requested from a single --color/--depth pair"
                    )));
                }
                let mut frame = semcell_io::read_rgbd_frame(color, depth, intrinsics, *depth_scale)
                    .bad_input()?;
                if let Some(p) = pose {
                    frame.world_from_camera = Some(semcell_io::read_pose_txt(p).bad_input()?);
                }
                Ok(frame)
            }
        }
    }

    /// The one frame of a single-frame command: the selected frame, or frame 0 when no
    /// selection was given. Bad input when `--frames` selected several.
    pub fn single(&self) -> anyhow::Result<RgbdFrame> {
        if self.ranged && self.len() > 1 {
            return Err(bad_input(anyhow::anyhow!(
                "this command takes one frame; --frames selected {} (use --frame N)",
                self.len()
            )));
        }
        self.frame(0)
    }

    /// The dataset, when the input is one.
    pub fn dataset(&self) -> Option<&Dataset> {
        match &self.kind {
            Kind::Dataset { dataset, .. } => Some(dataset),
            Kind::Bag(_) | Kind::Files { .. } => None,
        }
    }

    /// Depth truncation in metres (`--max-depth`, else Open3D's 3.0).
    pub fn max_depth_m(&self) -> f64 {
        self.max_depth_m
    }

    /// The default [`CloudConfig`] with this input's truncation.
    pub fn cloud_config(&self) -> CloudConfig {
        CloudConfig {
            max_depth_m: self.max_depth_m,
            ..CloudConfig::default()
        }
    }

    /// A one-line description of the input for logs and provenance records.
    pub fn describe(&self) -> String {
        match &self.kind {
            Kind::Dataset { dataset, indices } => format!(
                "{} ({} layout, frames {}..{}, depth scale {}, intrinsics {})",
                dataset.root().display(),
                dataset.layout(),
                indices.start,
                indices.end,
                dataset.depth_scale(),
                dataset.intrinsics_source().describe()
            ),
            Kind::Bag(b) => format!(
                "{} (rosbag2 MCAP, frames {}..{} of {}, intrinsics {},{},{},{})",
                b.bag.path().display(),
                b.indices.start,
                b.indices.end,
                b.bag.len(),
                b.bag.intrinsics().fx,
                b.bag.intrinsics().fy,
                b.bag.intrinsics().cx,
                b.bag.intrinsics().cy
            ),
            Kind::Files {
                color,
                depth,
                intrinsics,
                depth_scale,
                ..
            } => format!(
                "{} + {} (depth scale {depth_scale}, intrinsics {})",
                color.display(),
                depth.display(),
                intrinsics.describe()
            ),
        }
    }

    /// Index into the dataset of the `i`-th selected frame (`i` for explicit files).
    pub fn dataset_index(&self, i: usize) -> usize {
        match &self.kind {
            Kind::Dataset { indices, .. } => indices.start + i,
            Kind::Bag(b) => b.indices.start + i,
            Kind::Files { .. } => i,
        }
    }
}
