//! Colour, depth, `CameraInfo` and pose messages from the topics, paired into posed
//! RGB-D frames by stamp, in bounded queues.
//!
//! The rules are the bag reader's (`semcell_io::rosbag`), applied as messages arrive:
//! colour and depth pair when their stamps are strictly closer than `max_dt_s`; the pose
//! at the colour stamp is the `PoseStamped` sample at that stamp, or interpolated between
//! the two around it when both are closer than `max_dt_s` (`semcell_io::rosbag::Series`),
//! or, with [`PairingConfig::tf`], `map_from_camera` composed through the transforms of
//! `/tf` and `/tf_static` by the same rule per link ([`tf::TfStore`]);
//! intrinsics come from the latest `CameraInfo`. Images go through the bag reader's
//! converters (colour `rgb8`/`bgr8`/`rgba8`/`bgra8`/`mono8` or JPEG/PNG; depth `16UC1`
//! raw units or `32FC1` metres). A sample that cannot make a frame (bad encoding, size
//! unlike the `CameraInfo`'s, no depth or pose within the tolerance) is dropped with one
//! rate-limited log line per reason. Each queue holds at most [`PairingConfig::queue`]
//! messages (poses 8 times as many), so a flood costs no memory.

use std::collections::VecDeque;
use std::path::Path;
use std::time::{Duration, Instant};

use semcell_core::glam::{DQuat, DVec3};
use semcell_core::{DepthImage, Intrinsics, RgbImage, RgbdFrame};
use semcell_io::rosbag::{
    color_from_compressed, color_from_image, depth_from_image, intrinsics_from_camera_info,
    parts_from_pose, Series,
};
use semcell_msgs::types::builtin_interfaces::Time;
use semcell_msgs::types::geometry_msgs::PoseStamped;
use semcell_msgs::types::sensor_msgs::{CameraInfo, CompressedImage, Image};

use crate::ratelimit::DropLog;

mod config;
pub mod tf;
pub use config::PairingConfig;
pub use tf::TfFrames;
use tf::TfStore;

/// Seconds of a ROS time.
pub fn stamp_s(t: &Time) -> f64 {
    t.sec as f64 + t.nanosec as f64 * 1e-9
}

struct Colour {
    t: f64,
    frame_id: String,
    image: RgbImage,
}

/// The pairing state: queues, the latest intrinsics and the latest frame made.
pub struct Assembler {
    config: PairingConfig,
    intrinsics: Option<Intrinsics>,
    colours: VecDeque<Colour>,
    depths: VecDeque<(f64, DepthImage)>,
    poses: VecDeque<(f64, DVec3, DQuat)>,
    transforms: TfStore,
    latest: Option<(RgbdFrame, Instant)>,
    made: u64,
    drops: DropLog,
}

impl Assembler {
    /// An empty assembler; problems are logged at most once per `log_every` per reason.
    pub fn new(config: PairingConfig, log_every: Duration) -> Self {
        Self {
            transforms: TfStore::new(config.queue * 8),
            config,
            intrinsics: None,
            colours: VecDeque::new(),
            depths: VecDeque::new(),
            poses: VecDeque::new(),
            latest: None,
            made: 0,
            drops: DropLog::new(log_every),
        }
    }

    /// The latest frame made, if any, and when it was made (its last message arrived).
    pub fn latest(&self) -> Option<(&RgbdFrame, Instant)> {
        self.latest.as_ref().map(|(f, t)| (f, *t))
    }

    /// Frames made so far.
    pub fn frames_made(&self) -> u64 {
        self.made
    }

    /// Samples dropped so far, by reason.
    pub fn dropped(&self) -> Vec<(&'static str, u64)> {
        self.drops.totals()
    }

    /// Messages waiting in the queues (colour, depth, pose).
    pub fn queued(&self) -> (usize, usize, usize) {
        (self.colours.len(), self.depths.len(), self.poses.len())
    }

    /// Counts and logs a sample that was dropped before reaching the assembler (e.g.
    /// malformed CDR).
    pub fn reject(&self, reason: &'static str, detail: impl FnOnce() -> String) {
        self.drops.drop(reason, detail);
    }

    /// A colour `Image`.
    pub fn on_color(&mut self, msg: &Image) {
        match color_from_image(msg) {
            Ok(image) => self.push_color(&msg.header.stamp, &msg.header.frame_id, image),
            Err(e) => self.reject("colour image", || e),
        }
    }

    /// A colour `CompressedImage` (JPEG or PNG).
    pub fn on_compressed_color(&mut self, msg: &CompressedImage) {
        match color_from_compressed(msg, Path::new("CompressedImage")) {
            Ok(image) => self.push_color(&msg.header.stamp, &msg.header.frame_id, image),
            Err(e) => self.reject("compressed colour image", || e),
        }
    }

    /// A depth `Image`.
    pub fn on_depth(&mut self, msg: &Image) {
        match depth_from_image(msg, self.config.depth_scale) {
            Ok(image) => {
                let t = stamp_s(&msg.header.stamp);
                if !self.size_ok("depth", t, image.size()) {
                    return;
                }
                let cap = self.config.queue;
                push_bounded(&mut self.depths, (stamp_s(&msg.header.stamp), image), cap);
                self.assemble();
            }
            Err(e) => self.reject("depth image", || e),
        }
    }

    /// A `CameraInfo`.
    pub fn on_camera_info(&mut self, msg: &CameraInfo) {
        match intrinsics_from_camera_info(msg) {
            Ok(k) => {
                self.intrinsics = Some(k);
                self.assemble();
            }
            Err(e) => self.reject("camera info", || e),
        }
    }

    /// A `PoseStamped` holding `world_from_camera`.
    pub fn on_pose(&mut self, msg: &PoseStamped) {
        let Some((v, q)) = parts_from_pose(&msg.pose) else {
            self.reject("pose", || "zero or non-finite pose".into());
            return;
        };
        let cap = self.config.queue * 8;
        push_bounded(&mut self.poses, (stamp_s(&msg.header.stamp), v, q), cap);
        self.assemble();
    }

    /// False (and the sample dropped) when an image's size is not the `CameraInfo`'s.
    fn size_ok(&self, what: &str, t: f64, size: (u32, u32)) -> bool {
        let Some(k) = &self.intrinsics else {
            return true;
        };
        if (k.width, k.height) == size {
            return true;
        }
        self.reject("size", || {
            format!(
                "{what} at {t:.6} s is {}x{}, the CameraInfo {}x{}",
                size.0, size.1, k.width, k.height
            )
        });
        false
    }

    fn push_color(&mut self, stamp: &Time, frame_id: &str, image: RgbImage) {
        if !self.size_ok("colour", stamp_s(stamp), image.size()) {
            return;
        }
        let c = Colour {
            t: stamp_s(stamp),
            frame_id: frame_id.to_string(),
            image,
        };
        if self.colours.len() >= self.config.queue {
            if let Some(old) = self.colours.pop_front() {
                self.reject("no partner", || {
                    format!(
                        "colour at {:.6} s had no depth and pose within {} s",
                        old.t, self.config.max_dt_s
                    )
                });
            }
        }
        self.colours.push_back(c);
        self.assemble();
    }

    /// Makes a frame of every colour image that has its partners now, oldest first.
    fn assemble(&mut self) {
        let Some(k) = self.intrinsics else {
            return;
        };
        let mut i = 0;
        while i < self.colours.len() {
            let (t, camera) = (self.colours[i].t, &self.colours[i].frame_id);
            let Some(d) = self.nearest_depth(t) else {
                i += 1;
                continue;
            };
            let pose = self.pose_at(t, camera);
            if pose.is_none() && self.config.require_pose {
                i += 1;
                continue;
            }
            let Some(c) = self.colours.remove(i) else {
                break;
            };
            let (_, depth) = self
                .depths
                .remove(d)
                .unwrap_or((t, DepthImage::filled(1, 1, 0)));
            self.make(c, depth, &k, pose);
            // Older colour images can no longer pair: their depth would be older still.
            for old in self.colours.drain(..i).collect::<Vec<_>>() {
                self.drops.drop("no partner", || {
                    format!(
                        "colour at {:.6} s had no depth and pose within {} s",
                        old.t, self.config.max_dt_s
                    )
                });
            }
            i = 0;
        }
    }

    fn make(
        &mut self,
        c: Colour,
        depth: DepthImage,
        k: &Intrinsics,
        pose: Option<semcell_core::Pose>,
    ) {
        let name = format!("{}@{:.6}", c.frame_id, c.t);
        match RgbdFrame::new(c.image, depth, self.config.depth_scale, *k, name) {
            Ok(mut f) => {
                f.world_from_camera = pose;
                f.timestamp = Some(c.t);
                self.made += 1;
                tracing::debug!(frame = %f.name, posed = pose.is_some(), "frame assembled");
                self.latest = Some((f, Instant::now()));
            }
            Err(e) => self.reject("size", || {
                format!(
                    "colour at {:.6} s: {e} (CameraInfo is {}x{})",
                    c.t, k.width, k.height
                )
            }),
        }
    }

    fn nearest_depth(&self, t: f64) -> Option<usize> {
        let (i, dt) = self
            .depths
            .iter()
            .enumerate()
            .map(|(i, (td, _))| (i, (td - t).abs()))
            .min_by(|a, b| a.1.total_cmp(&b.1))?;
        (dt < self.config.max_dt_s).then_some(i)
    }

    /// `world_from_camera` at `t` for a colour image in frame `camera`.
    fn pose_at(&self, t: f64, camera: &str) -> Option<semcell_core::Pose> {
        if let Some(f) = &self.config.tf {
            let camera = f.camera_frame.as_deref().unwrap_or(camera);
            return self
                .transforms
                .lookup(&f.map_frame, camera, t, self.config.max_dt_s);
        }
        let mut series = Series::default();
        for &(tp, v, q) in &self.poses {
            series.push(tp, v, q);
        }
        series.finish();
        series.at(t, self.config.max_dt_s)
    }
}

fn push_bounded<T>(q: &mut VecDeque<T>, item: T, cap: usize) {
    while q.len() >= cap.max(1) {
        q.pop_front();
    }
    q.push_back(item);
}

#[cfg(test)]
mod tests;
