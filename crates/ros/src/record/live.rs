//! `semcell live --record`: what the live map publishes, frame by frame, as a rosbag2
//! MCAP file ([`super::Recorder`]: written whole at the end, temporary name then rename).
//!
//! Per frame, at the frame's stamp (its timestamp; a dataset without stamps gets the
//! frame's index in the map at 30 frames per second), in the map frame:
//! `/tf` (the camera's pose, `map_frame -> camera_frame`), the live instances
//! (`Detection3DArray`) and their markers, and `LabelInfo` (latched) whenever the map's
//! class table has grown. Every `every` frames and after the last one: the map cloud
//! (`PointCloud2`) and the map's `Octomap` (latched). Messages are those of
//! [`crate::outputs::live`].

use std::path::Path;

use semcell_core::RgbdFrame;
use semcell_io::rosbag::transform_from_pose;
use semcell_live::{FrameDone, LiveMap};
use semcell_msgs::types::builtin_interfaces::Time;
use semcell_msgs::types::geometry_msgs::TransformStamped;
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::tf2_msgs::TFMessage;

use super::Recorder;
use crate::outputs::live as out;
use crate::RosError;

/// Frames per second assumed for a sequence without timestamps.
const UNSTAMPED_FPS: f64 = 30.0;

/// Where the live map's messages are recorded (fully qualified names) and the frames
/// they are in.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LiveTopics {
    /// `PointCloud2` of the occupied leaves.
    pub map_cloud: String,
    /// `Detection3DArray` of the live instances.
    pub instances: String,
    /// `MarkerArray` of the live instances.
    pub markers: String,
    /// `LabelInfo`, latched.
    pub label_info: String,
    /// `Octomap`, latched.
    pub octomap: String,
    /// `TFMessage` of the camera poses.
    pub tf: String,
    /// The world frame's id.
    pub map_frame: String,
    /// The camera frame's id (the child frame of `/tf`).
    pub camera_frame: String,
}

impl Default for LiveTopics {
    /// The node's names ([`crate::app::Topics`]) under `/semcell`, the live map's own
    /// under `/semcell/live`.
    fn default() -> Self {
        Self {
            map_cloud: "/semcell/live/map_cloud".into(),
            instances: "/semcell/live/instances".into(),
            markers: "/semcell/live/markers".into(),
            label_info: "/semcell/label_info".into(),
            octomap: "/semcell/octomap_binary".into(),
            tf: "/tf".into(),
            map_frame: "map".into(),
            camera_frame: "camera".into(),
        }
    }
}

/// Records a live run.
pub struct LiveRecorder {
    bag: Recorder,
    topics: LiveTopics,
    every: usize,
    classes: usize,
    last_ns: i64,
    map_written_at: Option<usize>,
}

fn stamp(ns: i64) -> Time {
    Time {
        sec: ns.div_euclid(1_000_000_000) as i32,
        nanosec: ns.rem_euclid(1_000_000_000) as u32,
    }
}

impl LiveRecorder {
    /// Starts a bag at `path`; the map cloud and octomap every `every` frames (0: only
    /// at the end).
    pub fn create(path: &Path, topics: LiveTopics, every: usize) -> Result<Self, RosError> {
        let bag = Recorder::create(path)?;
        bag.latch(&topics.label_info);
        bag.latch(&topics.octomap);
        Ok(Self {
            bag,
            topics,
            every,
            classes: 0,
            last_ns: 0,
            map_written_at: None,
        })
    }

    fn header(&self) -> Header {
        Header {
            stamp: stamp(self.last_ns),
            frame_id: self.topics.map_frame.clone(),
        }
    }

    /// The frame's log time: its stamp, never before the previous frame's.
    fn time_ns(&self, frame: &RgbdFrame, index: usize) -> i64 {
        let s = frame
            .timestamp
            .unwrap_or(index as f64 / UNSTAMPED_FPS)
            .max(0.0);
        ((s * 1e9).round() as i64).max(self.last_ns)
    }

    /// Records one fused frame.
    pub fn frame(&mut self, done: &FrameDone<'_>) {
        let index = done.cost.frame;
        self.last_ns = self.time_ns(done.frame, index);
        let (t, h) = (self.last_ns, self.header());
        if let Some(pose) = &done.frame.world_from_camera {
            // The camera in the map's world frame, where the instances and the map are.
            let pose = done.map.world_from_poses() * *pose;
            let tf = TFMessage {
                transforms: vec![TransformStamped {
                    header: h.clone(),
                    child_frame_id: self.topics.camera_frame.clone(),
                    transform: transform_from_pose(&pose),
                }],
            };
            self.bag.write(&self.topics.tf, t, &tf);
        }
        let map = done.map;
        if map.classes().len() > self.classes {
            self.classes = map.classes().len();
            self.bag
                .write(&self.topics.label_info, t, &out::label_info(map, h.clone()));
        }
        self.bag.write(
            &self.topics.instances,
            t,
            &out::instances_3d(map, h.clone()),
        );
        self.bag
            .write(&self.topics.markers, t, &out::markers(map, h));
        if self.every > 0 && done.done.is_multiple_of(self.every) {
            self.write_map(map, done.done);
        }
    }

    fn write_map(&mut self, map: &LiveMap, done: usize) {
        let (t, h) = (self.last_ns, self.header());
        self.bag
            .write(&self.topics.map_cloud, t, &out::map_cloud(map, h.clone()));
        match out::octomap(map, h) {
            Ok(m) => self.bag.write(&self.topics.octomap, t, &m),
            Err(e) => tracing::error!("the live map's octomap is not recorded: {e}"),
        }
        self.map_written_at = Some(done);
    }

    /// Writes the map after the last of `frames` frames (unless just written) and
    /// finishes the bag; the messages written.
    pub fn finish(mut self, map: &LiveMap, frames: usize) -> Result<u64, RosError> {
        if self.map_written_at != Some(frames) {
            self.write_map(map, frames);
        }
        self.bag.finish()?;
        Ok(self.bag.written())
    }
}
