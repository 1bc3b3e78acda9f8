//! The smallest interface the node needs from a middleware: declare a publisher, a
//! subscription and a service server for an [`Entity`], and move CDR payloads (with the
//! encapsulation header, as `semcell_msgs` writes and reads them) through them.
//!
//! Everything above it (typed publishers and their sequence numbers, decoding, the
//! request/reply pairing of a service call seen from the node, the recording) is written
//! once in [`super`]; everything middleware-specific (Zenoh key expressions, liveliness
//! tokens and attachments; DDS topics, QoS and sample identities) lives in one
//! implementation per middleware: [`super::zenoh`] and, with the `dds` feature,
//! [`super::dds`].

use std::time::Duration;

use crate::attachment::{Attachment, GID_LEN};
use crate::names::{EntityKind, Qos};
use crate::RosError;

/// What an entity is: the fully qualified topic or service name, its ROS type and hash.
#[derive(Debug, Clone, Copy)]
pub struct Entity<'a> {
    /// Fully qualified name (`/ns/topic`).
    pub name: &'a str,
    /// ROS type, `pkg/msg/Name` or `pkg/srv/Name`.
    pub ros_type: &'a str,
    /// The ROS type of a service's request (`pkg/srv/Name_Request`); `None` for topics.
    pub request_type: Option<&'a str>,
    /// The ROS type of a service's response; `None` for topics.
    pub response_type: Option<&'a str>,
    /// RIHS01 hash of `ros_type`.
    pub type_hash: &'a str,
    /// Publisher, subscription or service server.
    pub kind: EntityKind,
    /// QoS.
    pub qos: Qos,
}

/// A declared entity: the middleware's name for it (a Zenoh key expression, a DDS topic
/// name) and its GID.
#[derive(Debug, Clone)]
pub struct Declared {
    /// The data key expression (Zenoh) or the DDS topic name(s).
    pub key: String,
    /// The entity's GID (rmw_zenoh's hash of its token; a DDS writer's GUID).
    pub gid: [u8; GID_LEN],
}

/// Sends payloads for one publisher.
pub trait Put: Send + Sync {
    /// Sends one CDR payload (header included); `attachment` carries the sequence number,
    /// source timestamp and GID (Zenoh sends it as is; DDS uses the timestamp).
    fn put(&self, payload: Vec<u8>, attachment: &Attachment) -> Result<(), RosError>;
}

/// What a subscription hands on: the CDR payload (header included) and, when the
/// middleware carries one, a valid attachment. Runs on the middleware's receiving thread:
/// short and bounded.
pub type OnSample = Box<dyn Fn(&[u8], Option<Attachment>) + Send + Sync>;

/// Sends a service response (CDR, header included) with its attachment.
pub type Reply = Box<dyn FnOnce(Vec<u8>, &Attachment) -> Result<(), RosError> + Send>;

/// One request to a service, undecoded.
pub struct RawRequest {
    /// The CDR request (header included), or why there is none.
    pub payload: Result<Vec<u8>, String>,
    /// The client's attachment (sequence number and GID), when valid.
    pub attachment: Option<Attachment>,
    /// Answers it.
    pub reply: Reply,
}

/// Receives the requests of one service server.
pub trait Requests: Send + Sync {
    /// The next request, waiting at most `timeout`.
    fn next(&self, timeout: Duration) -> Option<RawRequest>;
}

/// A middleware under the node.
pub trait Transport: Send + Sync {
    /// Declares a publisher.
    fn publisher(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Put>), RosError>;
    /// Declares a subscription; the returned handle keeps it declared.
    fn subscribe(
        &self,
        e: &Entity<'_>,
        on_sample: OnSample,
    ) -> Result<(Declared, Box<dyn Send + Sync>), RosError>;
    /// Declares a service server.
    fn service(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Requests>), RosError>;
    /// The names the node shows the ROS graph, in declaration order (Zenoh: the
    /// liveliness keys; DDS: the topics with their types).
    fn graph_keys(&self) -> Vec<String>;
    /// The Zenoh session, when the transport is Zenoh (for raw Zenoh operations).
    fn zenoh_session(&self) -> Option<&zenoh::Session> {
        None
    }
}
