//! rosbag2 MCAP files: posed RGB-D frames in ([`BagFrames`]), messages out ([`BagWriter`]).
//!
//! A rosbag2 MCAP file (rosbag2's `mcap` storage plugin, as `ros2 bag record -s mcap`
//! and PyPI `rosbags` write it) has profile `ros2`; one schema per message type, named
//! `pkg/msg/Name` with encoding `ros2msg` and the `.msg` text of the type and its nested
//! types as data; one channel per topic with message encoding `cdr` and metadata
//! `offered_qos_profiles` (YAML); CDR payloads (`semcell_msgs::cdr`); and a metadata
//! record `rosbag2` whose `serialized_metadata` is the bag's `metadata.yaml` content
//! (version 9). Sources: rosbags' `rosbag2/storage_mcap.py` and `rosbag2/writer.py`, and
//! the MCAP specification's ROS 2 profile.
//!
//! Frames are read from the topics [`BagTopics`] names: colour (`Image` rgb8/bgr8/...,
//! or `CompressedImage` JPEG/PNG), depth (`Image` 16UC1 raw units or 32FC1 metres, or a
//! 16-bit PNG `CompressedImage`), `CameraInfo`, and the pose from `/tf` + `/tf_static`
//! (world frame to the colour image's frame) or from a `PoseStamped` topic. This lives in
//! io rather than in semcell-msgs so that msgs stays pure data (no image codecs, no core
//! types) and frame sources stay together (`Dataset` and `BagFrames`).
//!
//! ```
//! use semcell_core::{Image, Intrinsics, Pose, RgbdFrame};
//! use semcell_io::rosbag::{BagFrames, BagOptions, BagWriter};
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("out.mcap");
//! let k = Intrinsics::new(500.0, 500.0, 1.5, 1.0, 4, 3);
//! let mut frame = RgbdFrame::new(Image::filled(4, 3, [9u8, 8, 7]), Image::filled(4, 3, 1500u16), 1000.0, k, "f").unwrap();
//! frame.world_from_camera = Some(Pose::default());
//! frame.timestamp = Some(12.5);
//! let options = BagOptions::default();
//! let mut bag = BagWriter::create(&path).unwrap();
//! bag.write_frame(&frame, &options.topics).unwrap();
//! bag.finish().unwrap();
//! let frames = BagFrames::open(&path, &options).unwrap().frames().unwrap();
//! assert_eq!(frames.len(), 1);
//! assert_eq!((frames[0].color.get(3, 2), frames[0].depth_m(0, 0)), ([9, 8, 7], Some(1.5)));
//! ```

mod convert;
mod read;
mod stream;
mod tf;
mod write;

pub use convert::{
    camera_info_from, color_from_compressed, color_from_image, depth_from_compressed,
    depth_from_image, image_from_color, image_from_depth, intrinsics_from_camera_info,
    parts_from_pose, parts_from_transform, pose_msg_from, transform_from_pose,
};
pub use read::BagFrames;
pub use stream::{for_each_message, ChannelInfo};
pub use tf::{Series, TfBuffer};
pub use write::BagWriter;

use semcell_core::Intrinsics;

/// Where the camera pose comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum PoseSource {
    /// No pose: frames have `world_from_camera = None`.
    None,
    /// `world_frame_from_camera_frame` through the tf tree of `tf_topic` + `tf_static_topic`.
    Tf {
        /// The map or world frame (`map`, `world`, `odom`).
        world_frame: String,
        /// The camera's optical frame; `None`: the colour image's `header.frame_id`.
        camera_frame: Option<String>,
        /// Dynamic transforms, normally `/tf`.
        tf_topic: String,
        /// Static transforms, normally `/tf_static`.
        tf_static_topic: String,
    },
    /// A `PoseStamped` topic holding `world_from_camera` (header frame = world).
    PoseStamped {
        /// The topic.
        topic: String,
    },
}

/// The topics of one camera in a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagTopics {
    /// Colour `Image` or `CompressedImage`.
    pub color: String,
    /// Depth `Image` or `CompressedImage`, registered to colour.
    pub depth: String,
    /// `CameraInfo` of the colour camera.
    pub camera_info: String,
    /// Pose source.
    pub pose: PoseSource,
}

impl Default for BagTopics {
    /// The topics of the RealSense ROS 2 wrapper (`realsense2_camera`, `align_depth`
    /// on) and the pose from tf in frame `map`.
    fn default() -> Self {
        Self {
            color: "/camera/camera/color/image_raw".into(),
            depth: "/camera/camera/aligned_depth_to_color/image_raw".into(),
            camera_info: "/camera/camera/color/camera_info".into(),
            pose: PoseSource::Tf {
                world_frame: "map".into(),
                camera_frame: None,
                tf_topic: "/tf".into(),
                tf_static_topic: "/tf_static".into(),
            },
        }
    }
}

/// How to read frames from a bag.
#[derive(Debug, Clone, PartialEq)]
pub struct BagOptions {
    /// Topics.
    pub topics: BagTopics,
    /// Pairing and pose tolerance, seconds: colour and depth stamps strictly closer than
    /// this pair up; a pose sample must be closer than this on each side.
    pub max_dt_s: f64,
    /// Depth units per metre of 16-bit depth; `None`: 1000 (REP-118 millimetres). 32FC1
    /// depth is converted to these units.
    pub depth_scale: Option<f64>,
    /// Intrinsics instead of the first `CameraInfo`.
    pub intrinsics: Option<Intrinsics>,
}

impl Default for BagOptions {
    fn default() -> Self {
        Self {
            topics: BagTopics::default(),
            max_dt_s: crate::dataset::MAX_DT_S,
            depth_scale: None,
            intrinsics: None,
        }
    }
}

impl BagOptions {
    /// Depth units per metre in use.
    pub fn depth_scale(&self) -> f64 {
        self.depth_scale.unwrap_or(1000.0)
    }
}
