//! `--bag FILE.mcap`: the topic arguments and the opened bag's selection of frames.

use std::ops::Range;
use std::sync::Mutex;

use anyhow::bail;
use semcell_core::RgbdFrame;
use semcell_io::rosbag::{BagFrames, BagTopics, PoseSource};

use crate::exit::ResultExt;

/// The topics of `--bag` (`semcell_io::rosbag::BagTopics`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct BagTopicArgs {
    /// Colour topic of --bag (`sensor_msgs/Image` or `CompressedImage`)
    /// [default: /camera/camera/color/image_raw].
    #[arg(long, value_name = "TOPIC", requires = "bag")]
    pub color_topic: Option<String>,
    /// Depth topic of --bag (`Image` 16UC1 or 32FC1, registered to colour)
    /// [default: /camera/camera/aligned_depth_to_color/image_raw].
    #[arg(long, value_name = "TOPIC", requires = "bag")]
    pub depth_topic: Option<String>,
    /// `CameraInfo` topic of --bag [default: /camera/camera/color/camera_info].
    #[arg(long, value_name = "TOPIC", requires = "bag")]
    pub camera_info_topic: Option<String>,
    /// Pose of --bag's frames: `tf:WORLD_FRAME` (the colour image's frame in WORLD_FRAME
    /// from /tf + /tf_static), `pose:TOPIC` (`geometry_msgs/PoseStamped`), or `none`
    /// [default: tf:map].
    #[arg(long, value_name = "tf:FRAME|pose:TOPIC|none", requires = "bag")]
    pub pose_from: Option<String>,
}

impl BagTopicArgs {
    /// The topics, with the defaults of [`BagTopics::default`] where not given.
    pub(super) fn topics(&self) -> anyhow::Result<BagTopics> {
        let mut t = BagTopics::default();
        for (arg, field) in [
            (&self.color_topic, &mut t.color),
            (&self.depth_topic, &mut t.depth),
            (&self.camera_info_topic, &mut t.camera_info),
        ] {
            if let Some(topic) = arg {
                field.clone_from(topic);
            }
        }
        t.pose = match self.pose_from.as_deref() {
            None => t.pose,
            Some("none") => PoseSource::None,
            Some(p) => match p.split_once(':') {
                Some(("tf", world)) if !world.is_empty() => PoseSource::Tf {
                    world_frame: world.into(),
                    camera_frame: None,
                    tf_topic: "/tf".into(),
                    tf_static_topic: "/tf_static".into(),
                },
                Some(("pose", topic)) if !topic.is_empty() => PoseSource::PoseStamped {
                    topic: topic.into(),
                },
                _ => bail!("--pose-from must be tf:FRAME, pose:TOPIC or none, got {p:?}"),
            },
        };
        Ok(t)
    }
}

/// Frames decoded per pass over a bag: a pass reads the whole file (MCAP chunks are
/// compressed, and a bag has no random access to one image), so frames are decoded a
/// batch at a time and kept until another batch is asked for.
const BAG_BATCH: usize = 16;

/// A bag's selected frames, decoded a batch at a time ([`BAG_BATCH`]).
#[derive(Debug)]
pub(super) struct BagSelection {
    pub(super) bag: BagFrames,
    pub(super) indices: Range<usize>,
    /// The last batch: its first index in the bag and its frames.
    batch: Mutex<(usize, Vec<RgbdFrame>)>,
}

impl BagSelection {
    pub(super) fn new(bag: BagFrames, indices: Range<usize>) -> Self {
        Self {
            bag,
            indices,
            batch: Mutex::new((0, Vec::new())),
        }
    }

    /// Frame `index` of the bag, from the batch that holds it (decoded when needed).
    pub(super) fn frame(&self, index: usize) -> anyhow::Result<RgbdFrame> {
        let mut batch = self
            .batch
            .lock()
            .map_err(|_| anyhow::anyhow!("a previous bag read panicked"))?;
        let (first, frames) = &mut *batch;
        if !(*first..*first + frames.len()).contains(&index) {
            frames.clear();
            *first = index;
            let end = (index + BAG_BATCH).min(self.indices.end);
            self.bag
                .for_each_frame_in(index..end, |f| {
                    frames.push(f);
                    Ok(())
                })
                .bad_input()?;
        }
        Ok(frames[index - *first].clone())
    }
}
