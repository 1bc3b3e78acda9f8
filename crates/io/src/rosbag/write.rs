//! A rosbag2 MCAP writer (conventions in the module docs of [`super`]).

use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use mcap::records::{MessageHeader, Metadata};
use semcell_core::RgbdFrame;
use semcell_msgs::types::builtin_interfaces::Time;
use semcell_msgs::types::geometry_msgs::{PoseStamped, TransformStamped};
use semcell_msgs::types::std_msgs::Header;
use semcell_msgs::types::tf2_msgs::TFMessage;
use semcell_msgs::Message;

use super::convert::{
    camera_info_from, image_from_color, image_from_depth, pose_msg_from, transform_from_pose,
};
use super::{BagTopics, PoseSource};
use crate::atomic::PendingFile;
use crate::{IoError, Result};

/// rosbag2's default QoS for a recorded topic (reliable, volatile, keep last 10), as
/// rosbag2 version 9 metadata spells it; `/tf_static` gets transient local.
fn qos_yaml(transient_local: bool) -> String {
    let durability = if transient_local {
        "transient_local"
    } else {
        "volatile"
    };
    let never = "\n    sec: 2147483647\n    nsec: 4294967295";
    format!(
        "- history: keep_last\n  depth: {}\n  reliability: reliable\n  durability: {durability}\n  deadline:{never}\n  lifespan:{never}\n  liveliness: automatic\n  liveliness_lease_duration:{never}\n  avoid_ros_namespace_conventions: false",
        if transient_local { 1 } else { 10 }
    )
}

/// One topic being written.
struct Topic {
    channel: u16,
    type_name: &'static str,
    type_hash: &'static str,
    qos: String,
    count: u64,
}

/// Writes a rosbag2 MCAP file: to a temporary file beside the target, renamed into place
/// by [`BagWriter::finish`] (dropped unfinished, it leaves nothing).
pub struct BagWriter {
    target: PathBuf,
    pending: PendingFile,
    writer: mcap::Writer<BufWriter<File>>,
    schemas: BTreeMap<&'static str, u16>,
    topics: BTreeMap<String, Topic>,
    latched: BTreeSet<String>,
    time_range: Option<(u64, u64)>,
    sequence: u32,
}

fn mcap_err(path: &Path) -> impl Fn(mcap::McapError) -> IoError + '_ {
    move |e| IoError::invalid(path, format!("writing MCAP: {e}"))
}

impl BagWriter {
    /// Starts a bag that will be written to `path` (a `.mcap` file).
    pub fn create(path: impl AsRef<Path>) -> Result<Self> {
        let target = path.as_ref().to_path_buf();
        let pending = PendingFile::new(&target);
        let file = File::create(pending.path()).map_err(|e| IoError::os(pending.path(), e))?;
        let options = mcap::WriteOptions::new()
            .profile("ros2")
            .library(format!("semcell-{}", env!("CARGO_PKG_VERSION")))
            .compression(None);
        let writer = options
            .create(BufWriter::with_capacity(1 << 20, file))
            .map_err(mcap_err(&target))?;
        Ok(Self {
            target,
            pending,
            writer,
            schemas: BTreeMap::new(),
            topics: BTreeMap::new(),
            latched: BTreeSet::new(),
            time_range: None,
            sequence: 0,
        })
    }

    /// Records `topic` as latched (transient local, depth 1, as `/tf_static` always is);
    /// call before its first message.
    pub fn latch(&mut self, topic: &str) {
        self.latched.insert(topic.to_string());
    }

    /// Writes `msg` on `topic` at `log_time_ns` (nanoseconds since the epoch). A topic
    /// keeps the type of its first message; another type on it is an error.
    pub fn write<M: Message>(&mut self, topic: &str, log_time_ns: u64, msg: &M) -> Result<()> {
        let channel = self.channel::<M>(topic)?;
        let data = msg.to_cdr();
        let header = MessageHeader {
            channel_id: channel,
            sequence: self.sequence,
            log_time: log_time_ns,
            publish_time: log_time_ns,
        };
        self.sequence = self.sequence.wrapping_add(1);
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(mcap_err(&self.target))?;
        self.time_range = Some(match self.time_range {
            None => (log_time_ns, log_time_ns),
            Some((a, b)) => (a.min(log_time_ns), b.max(log_time_ns)),
        });
        if let Some(t) = self.topics.get_mut(topic) {
            t.count += 1;
        }
        Ok(())
    }

    fn channel<M: Message>(&mut self, topic: &str) -> Result<u16> {
        if let Some(t) = self.topics.get(topic) {
            if t.type_name != M::TYPE_NAME {
                return Err(IoError::invalid(
                    &self.target,
                    format!(
                        "topic {topic} has type {}, not {}",
                        t.type_name,
                        M::TYPE_NAME
                    ),
                ));
            }
            return Ok(t.channel);
        }
        let schema = match self.schemas.get(M::TYPE_NAME) {
            Some(&id) => id,
            None => {
                let id = self
                    .writer
                    .add_schema(M::TYPE_NAME, "ros2msg", M::schema().as_bytes())
                    .map_err(mcap_err(&self.target))?;
                self.schemas.insert(M::TYPE_NAME, id);
                id
            }
        };
        let qos = qos_yaml(topic.ends_with("tf_static") || self.latched.contains(topic));
        let metadata = BTreeMap::from([
            ("offered_qos_profiles".to_string(), qos.clone()),
            ("topic_type_hash".to_string(), M::TYPE_HASH.to_string()),
        ]);
        let channel = self
            .writer
            .add_channel(schema, topic, "cdr", &metadata)
            .map_err(mcap_err(&self.target))?;
        self.topics.insert(
            topic.to_string(),
            Topic {
                channel,
                type_name: M::TYPE_NAME,
                type_hash: M::TYPE_HASH,
                qos,
                count: 0,
            },
        );
        Ok(channel)
    }

    /// Writes one frame as the topics `topics` name: colour `Image` rgb8, depth `Image`
    /// 16UC1 (the frame's raw units), `CameraInfo`, and its pose (a `TFMessage` with
    /// `world_frame -> camera_frame`, or a `PoseStamped`), stamped with the frame's
    /// timestamp (0 when it has none). The camera frame is `camera_frame` or
    /// `camera_color_optical_frame`.
    pub fn write_frame(&mut self, frame: &RgbdFrame, topics: &BagTopics) -> Result<()> {
        let t_s = frame.timestamp.unwrap_or(0.0);
        let stamp = Time::from_secs_f64(t_s);
        let ns = stamp.as_nanos().max(0) as u64;
        let (world, camera) = match &topics.pose {
            PoseSource::Tf {
                world_frame,
                camera_frame,
                ..
            } => (world_frame.clone(), camera_frame.clone()),
            _ => ("map".to_string(), None),
        };
        let camera = camera.unwrap_or_else(|| "camera_color_optical_frame".into());
        let header = Header {
            stamp: stamp.clone(),
            frame_id: camera.clone(),
        };
        self.write(
            &topics.color,
            ns,
            &image_from_color(&frame.color, header.clone()),
        )?;
        self.write(
            &topics.depth,
            ns,
            &image_from_depth(&frame.depth, header.clone()),
        )?;
        self.write(
            &topics.camera_info,
            ns,
            &camera_info_from(&frame.intrinsics, header),
        )?;
        let Some(pose) = frame.world_from_camera else {
            return Ok(());
        };
        let world_header = Header {
            stamp,
            frame_id: world,
        };
        match &topics.pose {
            PoseSource::None => Ok(()),
            PoseSource::Tf { tf_topic, .. } => {
                let tf = TransformStamped {
                    header: world_header,
                    child_frame_id: camera,
                    transform: transform_from_pose(&pose),
                };
                self.write(
                    tf_topic,
                    ns,
                    &TFMessage {
                        transforms: vec![tf],
                    },
                )
            }
            PoseSource::PoseStamped { topic } => {
                let pose = pose_msg_from(&pose);
                self.write(
                    topic,
                    ns,
                    &PoseStamped {
                        header: world_header,
                        pose,
                    },
                )
            }
        }
    }

    /// The bag's `metadata.yaml` (rosbag2 version 9), stored in the `rosbag2` metadata record.
    fn metadata_yaml(&self) -> String {
        let (start, end) = self.time_range.unwrap_or((0, 0));
        let total: u64 = self.topics.values().map(|t| t.count).sum();
        let file = self
            .target
            .file_name()
            .map(|f| f.to_string_lossy().to_string())
            .unwrap_or_default();
        let mut y = format!(
            "version: 9\nstorage_identifier: mcap\nduration:\n  nanoseconds: {}\nstarting_time:\n  nanoseconds_since_epoch: {start}\nmessage_count: {total}\ntopics_with_message_count:\n",
            end - start
        );
        for (name, t) in &self.topics {
            let qos = t.qos.replace('\n', "\n      ");
            y += &format!(
                "- topic_metadata:\n    name: {name}\n    type: {}\n    serialization_format: cdr\n    offered_qos_profiles:\n      {qos}\n    type_description_hash: {}\n  message_count: {}\n",
                t.type_name, t.type_hash, t.count
            );
        }
        y += &format!(
            "compression_format: ''\ncompression_mode: ''\nrelative_file_paths:\n- {file}\nfiles:\n- path: {file}\n  starting_time:\n    nanoseconds_since_epoch: {start}\n  duration:\n    nanoseconds: {}\n  message_count: {total}\ncustom_data: {{}}\nros_distro: kilted",
            end - start
        );
        y
    }

    /// Writes the metadata record, the summary and the footer, and renames the file into
    /// place.
    pub fn finish(mut self) -> Result<()> {
        let metadata = Metadata {
            name: "rosbag2".into(),
            metadata: BTreeMap::from([("serialized_metadata".to_string(), self.metadata_yaml())]),
        };
        self.writer
            .write_metadata(&metadata)
            .map_err(mcap_err(&self.target))?;
        self.writer.finish().map_err(mcap_err(&self.target))?;
        let mut inner = self.writer.into_inner();
        std::io::Write::flush(&mut inner).map_err(|e| IoError::os(&self.target, e))?;
        drop(inner);
        self.pending.commit(&self.target)?;
        tracing::info!(bag = %self.target.display(), topics = self.topics.len(), "wrote rosbag2 MCAP");
        Ok(())
    }
}
