//! The DDS transport (feature `dds`): RTPS on RustDDS, with the names and types the
//! DDS-based RMWs (rmw_fastrtps, rmw_cyclonedds) give ROS 2 entities, so `rclpy`/`rclcpp`
//! nodes on the default middleware exchange messages with semcell.
//!
//! Naming (ros2/rmw_dds_common and rmw_fastrtps_shared_cpp `namespace_prefix.cpp`,
//! `ROS_TOPIC_PREFIX "rt"`, `ROS_SERVICE_REQUESTER_PREFIX "rq"`,
//! `ROS_SERVICE_RESPONSE_PREFIX "rr"`): a topic `/a/b` is the DDS topic `rt/a/b`; a
//! service `/s` is the request topic `rq/sRequest` and the reply topic `rr/sReply`. The
//! DDS type is rosidl_typesupport_fastrtps' `pkg::msg::dds_::Name_` (a service's request
//! `pkg::srv::dds_::Name_Request_`, its response `pkg::srv::dds_::Name_Response_`),
//! [`crate::names::dds_type_name`]. Payloads are plain CDR: RustDDS adds the
//! encapsulation header from the adapter's `output_encoding` (CDR_LE), so the header
//! `semcell_msgs` writes is stripped on the way out and rebuilt from the sample's
//! representation identifier on the way in (OMG DDS-RTPS 2.5 §10.2, "SerializedPayload").
//!
//! QoS: reliability, durability (volatile, or transient local for latched topics) and
//! keep-last depth from [`Qos`].
//!
//! Services (DDS-RPC "basic" mapping as rmw_fastrtps implements it,
//! `rmw_fastrtps_shared_cpp/src/rmw_request.cpp` and `rmw_response.cpp`): a request's
//! identity is its sample identity (writer GUID, sequence number), with the writer GUID
//! replaced by the `related_sample_identity`'s when the client sent one (the GUID of its
//! reply reader); the response is written with `related_sample_identity` set to that
//! identity, which is how the client pairs it with its request.
//!
//! Network: the participant is built with `with_only_networks(interfaces)` and
//! `same_host_loopback(true)`. RustDDS 0.15 then opens multicast sender sockets, joins
//! multicast groups and advertises unicast locators only on interfaces whose address is
//! in that list and, for multicast, that carry the MULTICAST flag
//! (`network/util.rs`: `get_local_multicast_ip_addrs_inner`,
//! `get_local_unicast_locators_inner`); a multicast destination is sent only through
//! those multicast sockets (`network/udp_sender.rs`: `send_to_locator`,
//! `try_send_to_locator`), and SPDP also goes to the well-known unicast ports of
//! `127.0.0.1` (`localhost_spdp_peer_locators`). With the default `[127.0.0.1]` and a
//! loopback interface without the MULTICAST flag (Linux's default), nothing is sent to a
//! multicast group and nothing goes outside 127.0.0.0/8 unless a peer advertises such a
//! locator: RustDDS sends to every unicast locator a peer announces (`with_only_networks`
//! is not a send filter, its docs say). rmw_fastrtps_cpp 9.3 with
//! `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` does announce the host's LAN address, so
//! semcell then sends to that (local) address too; `crates/cli/tests/ros_dds_cli.rs`
//! caught it.

use std::net::IpAddr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use futures::StreamExt;
use rustdds::bytes::Bytes;
use rustdds::no_key::{self, DataReader, DataWriter};
use rustdds::policy::{Durability, History, Reliability};
use rustdds::{
    DomainParticipant, DomainParticipantBuilder, QosPolicies, QosPolicyBuilder, RTPSEntity,
    RepresentationIdentifier, SampleIdentity, Timestamp, TopicKind, WriteOptionsBuilder, GUID,
};

use super::transport::{Declared, Entity, OnSample, Put, RawRequest, Requests, Transport};
use crate::attachment::Attachment;
use crate::names::{self, Qos};
use crate::RosError;

/// Where the participant may talk.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DdsOptions {
    /// `ROS_DOMAIN_ID`.
    pub domain_id: u32,
    /// Interface addresses used for discovery, multicast and advertised locators
    /// (`--dds-interface`); default `127.0.0.1` only.
    pub interfaces: Vec<IpAddr>,
}

impl Default for DdsOptions {
    fn default() -> Self {
        Self {
            domain_id: 0,
            interfaces: vec![IpAddr::from([127, 0, 0, 1])],
        }
    }
}

/// A CDR payload with its 4-byte encapsulation header, as `semcell_msgs` reads it.
#[derive(Debug, Clone)]
pub struct RawCdr(pub Vec<u8>);

/// RustDDS adapter passing [`RawCdr`] through unchanged but for the header.
pub struct RawAdapter;

/// The decoder of [`RawAdapter`].
#[derive(Clone, Copy)]
pub struct RawDecoder;

/// Why a payload was refused (only an encapsulation other than plain CDR).
#[derive(Debug, thiserror::Error)]
#[error("DDS payload: {0}")]
pub struct RawError(String);

impl no_key::DeserializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    type Decoded = RawCdr;
    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &[
            RepresentationIdentifier::CDR_LE,
            RepresentationIdentifier::CDR_BE,
        ]
    }
    fn transform_decoded(decoded: RawCdr) -> RawCdr {
        decoded
    }
}

impl no_key::DefaultDecoder<RawCdr> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl<'de> no_key::Decode<'de, RawCdr> for RawDecoder {
    type Error = RawError;
    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<RawCdr, RawError> {
        let mut v = Vec::with_capacity(input.len() + 4);
        v.extend_from_slice(&encoding.to_bytes());
        v.extend_from_slice(&[0, 0]);
        v.extend_from_slice(input);
        Ok(RawCdr(v))
    }
}

impl no_key::SerializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawCdr) -> Result<Bytes, RawError> {
        match value.0.get(..4) {
            Some(h) if h[..2] == [0x00, 0x01] => Ok(Bytes::copy_from_slice(&value.0[4..])),
            _ => Err(RawError("not a CDR_LE payload".into())),
        }
    }
}

type Writer = DataWriter<RawCdr, RawAdapter>;
type Reader = DataReader<RawCdr, RawAdapter>;

/// A RustDDS participant with one publisher and one subscriber.
pub struct DdsTransport {
    participant: DomainParticipant,
    publisher: rustdds::Publisher,
    subscriber: rustdds::Subscriber,
    declared: Mutex<Vec<String>>,
}

fn dds_error(what: impl std::fmt::Display, e: impl std::fmt::Debug) -> RosError {
    RosError::Dds {
        what: what.to_string(),
        message: format!("{e:?}"),
    }
}

fn qos_of(q: Qos) -> QosPolicies {
    QosPolicyBuilder::new()
        .reliability(if q.reliable {
            Reliability::Reliable {
                max_blocking_time: rustdds::Duration::from_millis(100),
            }
        } else {
            Reliability::BestEffort
        })
        .durability(if q.transient_local {
            Durability::TransientLocal
        } else {
            Durability::Volatile
        })
        .history(History::KeepLast {
            depth: q.depth.max(1) as i32,
        })
        .build()
}

fn dds_type(ros_type: &str) -> Result<String, RosError> {
    names::dds_type_name(ros_type).ok_or_else(|| RosError::Config {
        what: format!("type {ros_type:?}"),
        message: "not pkg/msg/Name or pkg/srv/Name".into(),
    })
}

fn now() -> Timestamp {
    Timestamp::now()
}

/// RTPS `Time_t` (seconds, fraction in 2^-32 s; DDS-RTPS 2.5 §9.3.2) from ns since the
/// epoch.
fn timestamp_of(ns: i64) -> Timestamp {
    let ns = ns.max(0) as u64;
    let frac = ((ns % 1_000_000_000) << 32) / 1_000_000_000;
    Timestamp::from_ticks(((ns / 1_000_000_000) << 32) | frac)
}

/// ns since the epoch of an RTPS `Time_t`.
fn nanos_of(t: Timestamp) -> i64 {
    let ticks = t.to_ticks();
    let frac = ((ticks & 0xFFFF_FFFF) * 1_000_000_000) >> 32;
    ((ticks >> 32) * 1_000_000_000 + frac) as i64
}

impl DdsTransport {
    /// Builds the participant, confined to `options.interfaces` (see the module docs).
    pub fn open(options: &DdsOptions) -> Result<Self, RosError> {
        let domain = u16::try_from(options.domain_id)
            .ok()
            .filter(|d| *d <= 232)
            .ok_or_else(|| RosError::Config {
                what: format!("ROS_DOMAIN_ID {}", options.domain_id),
                message: "a DDS domain is 0..=232".into(),
            })?;
        let participant = DomainParticipantBuilder::new(domain)
            .with_only_networks(options.interfaces.iter().copied())
            .same_host_loopback(true)
            .build()
            .map_err(|e| dds_error("creating the participant", e))?;
        let qos = QosPolicyBuilder::new().build();
        let publisher = participant
            .create_publisher(&qos)
            .map_err(|e| dds_error("creating the publisher", e))?;
        let subscriber = participant
            .create_subscriber(&qos)
            .map_err(|e| dds_error("creating the subscriber", e))?;
        Ok(Self {
            participant,
            publisher,
            subscriber,
            declared: Mutex::new(Vec::new()),
        })
    }

    fn topic(
        &self,
        name: &str,
        ros_type: &str,
        qos: &QosPolicies,
    ) -> Result<rustdds::Topic, RosError> {
        let dds = dds_type(ros_type)?;
        let topic = self
            .participant
            .create_topic(name.to_string(), dds.clone(), qos, TopicKind::NoKey)
            .map_err(|e| dds_error(format!("topic {name}"), e))?;
        self.declared
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(format!("{name} [{dds}]"));
        Ok(topic)
    }

    fn writer(&self, name: &str, ros_type: &str, q: Qos) -> Result<Writer, RosError> {
        let qos = qos_of(q);
        let topic = self.topic(name, ros_type, &qos)?;
        self.publisher
            .create_datawriter_no_key::<RawCdr, RawAdapter>(&topic, Some(qos))
            .map_err(|e| dds_error(format!("writer on {name}"), e))
    }

    fn reader(&self, name: &str, ros_type: &str, q: Qos) -> Result<Reader, RosError> {
        let qos = qos_of(q);
        let topic = self.topic(name, ros_type, &qos)?;
        self.subscriber
            .create_datareader_no_key::<RawCdr, RawAdapter>(&topic, Some(qos))
            .map_err(|e| dds_error(format!("reader on {name}"), e))
    }
}

/// The DDS topic of a ROS topic (`rt` + the fully qualified name).
pub fn topic_name(qualified: &str) -> String {
    format!("rt{qualified}")
}

/// The request and reply topics of a ROS service.
pub fn service_topics(qualified: &str) -> (String, String) {
    (
        format!("rq{qualified}Request"),
        format!("rr{qualified}Reply"),
    )
}

fn gid(guid: GUID) -> [u8; 16] {
    guid.to_bytes()
}

/// A writer; RustDDS's writers are `Send` but not `Sync`, hence the lock.
struct DPut {
    writer: Mutex<Writer>,
    topic: String,
}

impl Put for DPut {
    fn put(&self, payload: Vec<u8>, attachment: &Attachment) -> Result<(), RosError> {
        let stamp = timestamp_of(attachment.source_timestamp_ns);
        self.writer
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .write(RawCdr(payload), Some(stamp))
            .map_err(|e| dds_error(format!("publishing on {}", self.topic), e))
    }
}

/// Stops a reader thread when dropped.
struct ReaderThread {
    _stop: futures::channel::oneshot::Sender<()>,
}

struct DRequests {
    reader: Mutex<Reader>,
    writer: Arc<Mutex<Writer>>,
    reply_topic: String,
}

/// How often a service's request reader is polled within `next`'s timeout.
const REQUEST_POLL: Duration = Duration::from_millis(2);

impl Requests for DRequests {
    fn next(&self, timeout: Duration) -> Option<RawRequest> {
        let deadline = Instant::now() + timeout;
        loop {
            let sample = {
                let mut r = self.reader.lock().unwrap_or_else(|e| e.into_inner());
                r.take_next_sample()
            };
            match sample {
                Ok(Some(s)) => {
                    let info = s.sample_info();
                    let mut identity: SampleIdentity = info.sample_identity();
                    if let Some(rel) = info.related_sample_identity() {
                        if rel.writer_guid != GUID::GUID_UNKNOWN {
                            identity.writer_guid = rel.writer_guid;
                        }
                    }
                    let attachment = Attachment {
                        sequence_number: i64::from(identity.sequence_number),
                        source_timestamp_ns: 0,
                        gid: gid(identity.writer_guid),
                    };
                    let payload = Ok(s.into_value().0);
                    let writer = self.writer.clone();
                    let topic = self.reply_topic.clone();
                    let reply = Box::new(move |response: Vec<u8>, _: &Attachment| {
                        let options = WriteOptionsBuilder::new()
                            .related_sample_identity(identity)
                            .source_timestamp(now())
                            .build();
                        writer
                            .lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .write_with_options(RawCdr(response), options)
                            .map(|_| ())
                            .map_err(|e| dds_error(format!("replying on {topic}"), e))
                    });
                    return Some(RawRequest {
                        payload,
                        attachment: Some(attachment),
                        reply,
                    });
                }
                Ok(None) => {}
                Err(e) => {
                    tracing::warn!("DDS request reader: {e:?}");
                }
            }
            if Instant::now() >= deadline {
                return None;
            }
            std::thread::sleep(REQUEST_POLL);
        }
    }
}

impl Transport for DdsTransport {
    fn publisher(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Put>), RosError> {
        let topic = topic_name(e.name);
        let writer = self.writer(&topic, e.ros_type, e.qos)?;
        let declared = Declared {
            key: topic.clone(),
            gid: gid(writer.guid()),
        };
        let writer = Mutex::new(writer);
        Ok((declared, Box::new(DPut { writer, topic })))
    }

    fn subscribe(
        &self,
        e: &Entity<'_>,
        on_sample: OnSample,
    ) -> Result<(Declared, Box<dyn Send + Sync>), RosError> {
        let topic = topic_name(e.name);
        let reader = self.reader(&topic, e.ros_type, e.qos)?;
        let declared = Declared {
            key: topic.clone(),
            gid: gid(reader.guid()),
        };
        let (stop, stopped) = futures::channel::oneshot::channel::<()>();
        let name = topic.clone();
        std::thread::Builder::new()
            .name(format!("dds {topic}"))
            .spawn(move || {
                let samples = reader.async_sample_stream();
                futures::executor::block_on(async move {
                    let mut samples = samples;
                    let mut stopped = stopped;
                    loop {
                        match futures::future::select(samples.next(), &mut stopped).await {
                            futures::future::Either::Left((Some(Ok(s)), _)) => {
                                let stamp = s.sample_info().source_timestamp();
                                let attachment = Attachment {
                                    sequence_number: 0,
                                    source_timestamp_ns: stamp.map_or(0, nanos_of),
                                    gid: gid(s.sample_info().writer_guid()),
                                };
                                on_sample(&s.value().0, Some(attachment));
                            }
                            futures::future::Either::Left((Some(Err(err)), _)) => {
                                tracing::warn!("DDS reader on {name}: {err:?}");
                            }
                            _ => break,
                        }
                    }
                });
            })
            .map_err(|err| dds_error(format!("reader thread for {topic}"), err))?;
        Ok((declared, Box::new(ReaderThread { _stop: stop })))
    }

    fn service(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Requests>), RosError> {
        let (rq, rr) = service_topics(e.name);
        let missing = || RosError::Config {
            what: format!("service {}", e.name),
            message: "no request/response types".into(),
        };
        let reader = self.reader(&rq, e.request_type.ok_or_else(missing)?, e.qos)?;
        let writer = self.writer(&rr, e.response_type.ok_or_else(missing)?, e.qos)?;
        let declared = Declared {
            key: rq,
            gid: gid(writer.guid()),
        };
        Ok((
            declared,
            Box::new(DRequests {
                reader: Mutex::new(reader),
                writer: Arc::new(Mutex::new(writer)),
                reply_topic: rr,
            }),
        ))
    }

    fn graph_keys(&self) -> Vec<String> {
        self.declared
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }
}
