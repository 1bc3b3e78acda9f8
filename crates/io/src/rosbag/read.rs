//! Posed RGB-D frames from a rosbag2 MCAP file.
//!
//! [`BagFrames::open`] streams the bag once: it keeps the stamps of the colour and depth
//! messages, the first `CameraInfo` and every transform (or `PoseStamped`), pairs colour
//! and depth by stamp with [`crate::associate`] (TUM's `associate.py` rule: nearest first,
//! strictly closer than the tolerance), and looks up each pair's pose at the colour stamp.
//! [`BagFrames::for_each_frame`] streams it again and decodes the images of each pair, so
//! memory holds one chunk and the pairs not yet complete, never the whole bag.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use semcell_core::{DepthImage, Intrinsics, Pose, RgbImage, RgbdFrame};
use semcell_msgs::cdr::{Cdr, CdrReader};
use semcell_msgs::types::geometry_msgs::PoseStamped;
use semcell_msgs::types::sensor_msgs::{CameraInfo, CompressedImage, Image};
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::tf2_msgs::TFMessage;
use semcell_msgs::Message;

use super::convert::{self, parts_from_pose, parts_from_transform};
use super::stream::{for_each_message, ChannelInfo};
use super::tf::{Series, TfBuffer};
use super::{BagOptions, PoseSource};
use crate::{associate, IoError, Result};

/// One colour/depth pair: the ordinal of each message on its topic and the pose.
#[derive(Debug, Clone)]
struct Pair {
    color: usize,
    depth: usize,
    stamp: Header,
    world_from_camera: Option<Pose>,
}

/// The frames of a rosbag2 MCAP file, listed at open and decoded on demand.
#[derive(Debug, Clone)]
pub struct BagFrames {
    path: PathBuf,
    options: BagOptions,
    intrinsics: Intrinsics,
    pairs: Vec<Pair>,
    without_pose: usize,
}

/// What the first pass collects.
#[derive(Default)]
struct Index {
    color: Vec<(f64, Header)>,
    depth: Vec<f64>,
    camera_info: Option<CameraInfo>,
    tf: TfBuffer,
    poses: (String, Series),
}

fn stamp_s(h: &Header) -> f64 {
    h.stamp.as_secs_f64()
}

/// The leading `Header` of an `Image` or `CompressedImage` payload, without its data.
fn header_of(payload: &[u8]) -> std::result::Result<Header, String> {
    let mut r = CdrReader::new(payload).map_err(|e| e.to_string())?;
    Header::decode(&mut r).map_err(|e| e.to_string())
}

fn decode<M: Message>(payload: &[u8]) -> std::result::Result<M, String> {
    M::from_cdr(payload).map_err(|e| format!("{}: {e}", M::TYPE_NAME))
}

impl BagFrames {
    /// Lists the frames of the bag at `path` on the topics `options` names.
    pub fn open(path: impl AsRef<Path>, options: &BagOptions) -> Result<Self> {
        let path = path.as_ref().to_path_buf();
        let t = &options.topics;
        let mut index = Index::default();
        let mut counts: BTreeMap<String, usize> = BTreeMap::new();
        for_each_message(&path, |ch, _log_time, payload| {
            let n = counts.entry(ch.topic.clone()).or_default();
            *n += 1;
            let ctx =
                |e: String| IoError::invalid(&path, format!("{} message {}: {e}", ch.topic, *n));
            if ch.topic == t.color {
                let h = header_of(payload).map_err(ctx)?;
                index.color.push((stamp_s(&h), h));
            } else if ch.topic == t.depth {
                index.depth.push(stamp_s(&header_of(payload).map_err(ctx)?));
            } else if ch.topic == t.camera_info && index.camera_info.is_none() {
                index.camera_info = Some(decode::<CameraInfo>(payload).map_err(ctx)?);
            }
            match &t.pose {
                PoseSource::Tf {
                    tf_topic,
                    tf_static_topic,
                    ..
                } if ch.topic == *tf_topic || ch.topic == *tf_static_topic => {
                    let is_static = ch.topic == *tf_static_topic;
                    for tr in decode::<TFMessage>(payload).map_err(ctx)?.transforms {
                        let Some((v, q)) = parts_from_transform(&tr.transform) else {
                            continue;
                        };
                        index.tf.insert(
                            &tr.header.frame_id,
                            &tr.child_frame_id,
                            stamp_s(&tr.header),
                            v,
                            q,
                            is_static,
                        );
                    }
                }
                PoseSource::PoseStamped { topic } if ch.topic == *topic => {
                    let p = decode::<PoseStamped>(payload).map_err(ctx)?;
                    if let Some((v, q)) = parts_from_pose(&p.pose) {
                        index.poses.0.clone_from(&p.header.frame_id);
                        index.poses.1.push(stamp_s(&p.header), v, q);
                    }
                }
                _ => {}
            }
            Ok(())
        })?;
        index.tf.finish();
        let mut poses = std::mem::take(&mut index.poses.1);
        poses.finish();
        Self::from_index(path, options, index, &poses)
    }

    fn from_index(
        path: PathBuf,
        options: &BagOptions,
        index: Index,
        poses: &Series,
    ) -> Result<Self> {
        let t = &options.topics;
        let missing = |what: &str, topic: &str| {
            IoError::invalid(&path, format!("no {what} messages on {topic}"))
        };
        if index.color.is_empty() {
            return Err(missing("colour", &t.color));
        }
        if index.depth.is_empty() {
            return Err(missing("depth", &t.depth));
        }
        let intrinsics = match (&options.intrinsics, &index.camera_info) {
            (Some(k), _) => *k,
            (None, Some(info)) => convert::intrinsics_from_camera_info(info)
                .map_err(|e| IoError::invalid(&path, format!("{}: {e}", t.camera_info)))?,
            (None, None) => return Err(missing("CameraInfo", &t.camera_info)),
        };
        let color_t: Vec<f64> = index.color.iter().map(|c| c.0).collect();
        let mut pairs = Vec::new();
        let mut without_pose = 0;
        for (c, d) in associate(&color_t, &index.depth, options.max_dt_s) {
            let (ts, header) = &index.color[c];
            let world_from_camera = match &t.pose {
                PoseSource::None => None,
                PoseSource::PoseStamped { .. } => poses.at(*ts, options.max_dt_s),
                PoseSource::Tf {
                    world_frame,
                    camera_frame,
                    ..
                } => {
                    let camera = camera_frame.as_deref().unwrap_or(&header.frame_id);
                    index.tf.lookup(world_frame, camera, *ts, options.max_dt_s)
                }
            };
            if world_from_camera.is_none() && !matches!(t.pose, PoseSource::None) {
                without_pose += 1;
                continue;
            }
            pairs.push(Pair {
                color: c,
                depth: d,
                stamp: header.clone(),
                world_from_camera,
            });
        }
        if without_pose > 0 {
            tracing::warn!(bag = %path.display(), without_pose, links = ?index.tf.links(), "colour/depth pairs without a pose at their stamp were skipped");
        }
        if pairs.is_empty() {
            return Err(IoError::invalid(
                &path,
                format!(
                    "no frames: {} colour and {} depth messages, {without_pose} pairs closer than {} s had no pose",
                    index.color.len(),
                    index.depth.len(),
                    options.max_dt_s
                ),
            ));
        }
        tracing::info!(bag = %path.display(), frames = pairs.len(), without_pose, "opened rosbag2 MCAP");
        Ok(Self {
            path,
            options: options.clone(),
            intrinsics,
            pairs,
            without_pose,
        })
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// The bag's file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// True when there are no frames (never, for an opened bag).
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Intrinsics in use (the first `CameraInfo`, or the override).
    pub fn intrinsics(&self) -> &Intrinsics {
        &self.intrinsics
    }

    /// Colour/depth pairs skipped because no pose was known at their stamp.
    pub fn skipped_without_pose(&self) -> usize {
        self.without_pose
    }

    /// Colour stamps of the frames, seconds.
    pub fn stamps_s(&self) -> Vec<f64> {
        self.pairs.iter().map(|p| stamp_s(&p.stamp)).collect()
    }

    /// Decodes every frame, in stamp order, calling `visit` with each; stops at the first
    /// error (a bad image is an error naming the topic and message).
    pub fn for_each_frame(&self, visit: impl FnMut(RgbdFrame) -> Result<()>) -> Result<()> {
        self.for_each_frame_in(0..self.len(), visit)
    }

    /// [`BagFrames::for_each_frame`] for the frames `range` only (indices in stamp order,
    /// clamped to [`BagFrames::len`]): one pass over the file that decodes no image
    /// outside the range.
    pub fn for_each_frame_in(
        &self,
        range: Range<usize>,
        mut visit: impl FnMut(RgbdFrame) -> Result<()>,
    ) -> Result<()> {
        let range = range.start.min(self.len())..range.end.min(self.len());
        let t = &self.options.topics;
        let wanted = || {
            self.pairs
                .iter()
                .enumerate()
                .skip(range.start)
                .take(range.len())
        };
        let by_color: BTreeMap<usize, usize> = wanted().map(|(i, p)| (p.color, i)).collect();
        let by_depth: BTreeMap<usize, usize> = wanted().map(|(i, p)| (p.depth, i)).collect();
        let (mut n_color, mut n_depth) = (0, 0);
        let mut pending: BTreeMap<usize, (Option<RgbImage>, Option<DepthImage>)> = BTreeMap::new();
        let mut next = range.start;
        let path = &self.path;
        for_each_message(path, |ch, _, payload| {
            let is_color = ch.topic == t.color;
            if !is_color && ch.topic != t.depth {
                return Ok(());
            }
            let (ordinal, map) = if is_color {
                (&mut n_color, &by_color)
            } else {
                (&mut n_depth, &by_depth)
            };
            let k = *ordinal;
            *ordinal += 1;
            let Some(&i) = map.get(&k) else { return Ok(()) };
            let ctx =
                |e: String| IoError::invalid(path, format!("{} message {}: {e}", ch.topic, k + 1));
            let slot = pending.entry(i).or_default();
            if is_color {
                slot.0 = Some(self.decode_color(ch, payload).map_err(ctx)?);
            } else {
                slot.1 = Some(self.decode_depth(ch, payload).map_err(ctx)?);
            }
            // Hand over the frames that are complete, in stamp order.
            while let Some((Some(_), Some(_))) = pending.get(&next) {
                let Some((Some(color), Some(depth))) = pending.remove(&next) else {
                    unreachable!()
                };
                visit(self.frame(next, color, depth)?)?;
                next += 1;
            }
            Ok(())
        })?;
        if next < range.end {
            return Err(IoError::invalid(
                path,
                format!(
                    "the bag changed while reading: {} of {} frames read",
                    next - range.start,
                    range.len()
                ),
            ));
        }
        Ok(())
    }

    /// Every frame, in stamp order (all images in memory: for short bags).
    pub fn frames(&self) -> Result<Vec<RgbdFrame>> {
        let mut out = Vec::with_capacity(self.len());
        self.for_each_frame(|f| {
            out.push(f);
            Ok(())
        })?;
        Ok(out)
    }

    fn decode_color(
        &self,
        ch: &ChannelInfo,
        payload: &[u8],
    ) -> std::result::Result<RgbImage, String> {
        if ch.type_name == CompressedImage::TYPE_NAME {
            convert::color_from_compressed(&decode(payload)?, &self.path)
        } else {
            convert::color_from_image(&decode::<Image>(payload)?)
        }
    }

    fn decode_depth(
        &self,
        ch: &ChannelInfo,
        payload: &[u8],
    ) -> std::result::Result<DepthImage, String> {
        if ch.type_name == CompressedImage::TYPE_NAME {
            convert::depth_from_compressed(&decode(payload)?, &self.path)
        } else {
            convert::depth_from_image(&decode::<Image>(payload)?, self.options.depth_scale())
        }
    }

    fn frame(&self, i: usize, color: RgbImage, depth: DepthImage) -> Result<RgbdFrame> {
        let pair = &self.pairs[i];
        let s = &pair.stamp.stamp;
        let name = format!("{}.{:09}", s.sec, s.nanosec);
        let mut frame = RgbdFrame::new(
            color,
            depth,
            self.options.depth_scale(),
            self.intrinsics,
            name.clone(),
        )
        .map_err(|e| IoError::invalid(&self.path, format!("frame at {name}: {e}")))?;
        frame.world_from_camera = pair.world_from_camera;
        frame.timestamp = Some(stamp_s(&pair.stamp));
        Ok(frame)
    }
}
