//! A typed publisher: CDR payload, attachment (sequence number from 1, source timestamp,
//! GID), handed to the transport's [`Put`]; and, when recording, the message into the bag.

use std::sync::atomic::{AtomicI64, Ordering};
use std::sync::Arc;
use std::time::Instant;

use semcell_msgs::Message;

use super::transport::Put;
use crate::attachment::{now_ns, Attachment, GID_LEN};
use crate::record::Recorder;
use crate::RosError;

/// A typed publisher with its sequence counter and GID.
pub struct Publisher<M> {
    pub(crate) put: Box<dyn Put>,
    pub(crate) key: String,
    pub(crate) topic: String,
    pub(crate) latched: bool,
    pub(crate) recorder: Option<Arc<Recorder>>,
    pub(crate) gid: [u8; GID_LEN],
    pub(crate) sequence: AtomicI64,
    pub(crate) _type: std::marker::PhantomData<fn(M)>,
}

impl<M: Message> Publisher<M> {
    /// The data key expression (Zenoh) or DDS topic name.
    pub fn key(&self) -> &str {
        &self.key
    }

    /// The publisher's GID.
    pub fn gid(&self) -> [u8; GID_LEN] {
        self.gid
    }

    /// Also writes every message published to `recorder` (on the fully qualified topic,
    /// latched when the publisher is).
    pub fn recorded(mut self, recorder: Option<&Arc<Recorder>>) -> Self {
        if let Some(r) = recorder {
            if self.latched {
                r.latch(&self.topic);
            }
            self.recorder = Some(r.clone());
        }
        self
    }

    /// Publishes `msg` (CDR) with the attachment, and records it when recording;
    /// returns its sequence number.
    pub fn publish(&self, msg: &M) -> Result<i64, RosError> {
        self.publish_timed(msg).map(|(seq, _)| seq)
    }

    /// [`Publisher::publish`], also returning when the transport's put returned (before the
    /// message is recorded).
    pub fn publish_timed(&self, msg: &M) -> Result<(i64, Instant), RosError> {
        let seq = self.sequence.fetch_add(1, Ordering::Relaxed);
        let stamp_ns = now_ns();
        let attachment = Attachment {
            sequence_number: seq,
            source_timestamp_ns: stamp_ns,
            gid: self.gid,
        };
        self.put.put(msg.to_cdr(), &attachment)?;
        let put_at = Instant::now();
        if let Some(r) = &self.recorder {
            r.write(&self.topic, stamp_ns, msg);
        }
        Ok((seq, put_at))
    }
}
