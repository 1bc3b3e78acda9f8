//! `semcell ros --record`: every message the node publishes, written as a rosbag2 MCAP
//! file as it is published ([`semcell_io::rosbag::BagWriter`]: schemas as `ros2msg`
//! text, channels with `offered_qos_profiles` and `topic_type_hash`, the `rosbag2`
//! metadata record), so `ros2 bag play` can replay the node's outputs.
//!
//! Each message is logged at the publication's own source timestamp (the one its
//! attachment carries), on the topic's fully qualified name; latched topics are recorded
//! with transient-local durability so a replay latches them again. The file appears
//! only when [`Recorder::finish`] runs (temporary name, then rename); a failed write is
//! logged once and ends the recording, never the node.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use semcell_io::rosbag::BagWriter;
use semcell_msgs::Message;

use crate::RosError;

pub mod live;

/// The bag being recorded, shared by the publishers.
pub struct Recorder {
    path: PathBuf,
    writer: Mutex<Option<BagWriter>>,
    written: Mutex<u64>,
}

impl Recorder {
    /// Starts a bag at `path` (written there by [`Recorder::finish`]).
    pub fn create(path: &Path) -> Result<Self, RosError> {
        let writer = BagWriter::create(path).map_err(|e| RosError::Record {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            writer: Mutex::new(Some(writer)),
            written: Mutex::new(0),
        })
    }

    /// Marks `topic` (fully qualified) as latched, before its first message.
    pub fn latch(&self, topic: &str) {
        if let Some(w) = self.lock().as_mut() {
            w.latch(topic);
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<BagWriter>> {
        self.writer.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Writes `msg` on `topic` at `time_ns` (nanoseconds since the epoch); after a failed
    /// write (logged) or [`Recorder::finish`], nothing.
    pub fn write<M: Message>(&self, topic: &str, time_ns: i64, msg: &M) {
        let mut w = self.lock();
        let Some(writer) = w.as_mut() else {
            return;
        };
        match writer.write(topic, time_ns.max(0) as u64, msg) {
            Ok(()) => *self.written.lock().unwrap_or_else(|e| e.into_inner()) += 1,
            Err(e) => {
                tracing::error!(
                    "recording stopped, {} is not written: {e}",
                    self.path.display()
                );
                *w = None;
            }
        }
    }

    /// Messages written so far.
    pub fn written(&self) -> u64 {
        *self.written.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Finishes the bag (summary, metadata, rename into place); `Ok(false)` when the
    /// recording had stopped on an error (already logged) or was finished before.
    pub fn finish(&self) -> Result<bool, RosError> {
        let Some(writer) = self.lock().take() else {
            return Ok(false);
        };
        writer.finish().map_err(|e| RosError::Record {
            path: self.path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(true)
    }
}
