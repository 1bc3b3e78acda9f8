//! The Zenoh transport, in rmw_zenoh's wire format: one liveliness token per entity
//! ([`crate::names`]), the attachment on every sample, query and reply
//! ([`crate::attachment`]).
//!
//! - A publisher is a Zenoh publisher on the topic's key (`PublisherData::make` in
//!   `rmw_publisher_data.cpp`: congestion control drop, reliability from the QoS); a
//!   transient-local one is zenoh-ext's advanced publisher with a cache of `depth` samples,
//!   publisher detection and sporadic 500 ms heartbeats for sample-miss detection, as
//!   rmw_zenoh declares it, so late joiners' advanced subscribers fetch the cached
//!   samples.
//! - A subscription is a Zenoh subscriber whose callback hands the payload on; the
//!   callback runs on Zenoh's receiving thread. A transient-local one (e.g. `/tf_static`)
//!   is zenoh-ext's advanced subscriber with history (late publishers detected, `depth`
//!   samples fetched from their caches, no query timeout), subscriber detection and, when
//!   reliable, heartbeat-based recovery of missed samples: `SubscriptionData::init` in
//!   `rmw_subscription_data.cpp`.
//! - A service is a *complete* queryable on the service's key; the request is the query's
//!   payload, the response goes back with `Query::reply` on the same key, carrying the
//!   request's sequence number and client GID (`docs/design.md`, "Service Servers").
//!   Its receiver is Zenoh's FIFO channel (256 queries; more wait in Zenoh's own queue).

use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Mutex;
use std::time::Duration;

use zenoh::Wait;
use zenoh_ext::{
    AdvancedPublisherBuilderExt, AdvancedSubscriberBuilderExt, CacheConfig, HistoryConfig,
    MissDetectionConfig, RecoveryConfig,
};

use super::transport::{Declared, Entity, OnSample, Put, RawRequest, Requests, Transport};
use crate::attachment::{gid_of, Attachment};
use crate::names::{self, EntityKind, NodeName, TopicPart};
use crate::RosError;

/// rmw_zenoh's node id within its context; semcell has one node per session.
const NODE_ID: u32 = 0;

/// Heartbeat period of sample-miss detection on reliable transient-local publishers
/// (`SAMPLE_MISS_DETECTION_HEARTBEAT_PERIOD` in `rmw_publisher_data.cpp`).
const HEARTBEAT: Duration = Duration::from_millis(500);

/// A Zenoh session with the node's liveliness tokens.
pub struct ZenohTransport {
    session: zenoh::Session,
    name: NodeName,
    zid: String,
    next_entity: AtomicU32,
    tokens: Mutex<Vec<(String, zenoh::liveliness::LivelinessToken)>>,
}

impl ZenohTransport {
    /// Opens the session and declares the node's token.
    pub fn open(config: zenoh::Config, name: NodeName) -> Result<Self, RosError> {
        let session = zenoh::open(config)
            .wait()
            .map_err(|e| RosError::zenoh("opening the session", e))?;
        let zid = session.zid().to_string();
        let t = Self {
            session,
            name,
            zid,
            next_entity: AtomicU32::new(NODE_ID + 1),
            tokens: Mutex::new(Vec::new()),
        };
        t.declare_token(NODE_ID, EntityKind::Node, None)?;
        Ok(t)
    }

    fn declare_token(
        &self,
        id: u32,
        kind: EntityKind,
        topic: Option<&TopicPart<'_>>,
    ) -> Result<String, RosError> {
        let key = names::liveliness_key(&self.name, &self.zid, NODE_ID, id, kind, topic);
        let token = self
            .session
            .liveliness()
            .declare_token(key.clone())
            .wait()
            .map_err(|e| RosError::zenoh(format!("liveliness token {key}"), e))?;
        let mut tokens = self.tokens.lock().unwrap_or_else(|e| e.into_inner());
        tokens.push((key.clone(), token));
        Ok(key)
    }

    /// Declares an entity: its data key, token and GID.
    fn entity(&self, e: &Entity<'_>) -> Result<Declared, RosError> {
        let dds = names::dds_type_name(e.ros_type).ok_or_else(|| RosError::Config {
            what: format!("type {:?}", e.ros_type),
            message: "not pkg/msg/Name or pkg/srv/Name".into(),
        })?;
        let key = names::data_key(self.name.domain_id, e.name, &dds, e.type_hash);
        zenoh::key_expr::KeyExpr::try_from(key.as_str()).map_err(|err| RosError::Config {
            what: format!("topic {:?}", e.name),
            message: err.to_string(),
        })?;
        let id = self.next_entity.fetch_add(1, Ordering::Relaxed);
        let part = TopicPart {
            name: e.name,
            dds_type: &dds,
            type_hash: e.type_hash,
            qos: e.qos,
        };
        let token = self.declare_token(id, e.kind, Some(&part))?;
        Ok(Declared {
            key,
            gid: gid_of(&token),
        })
    }
}

/// The Zenoh publisher behind a [`Put`].
enum ZPublisher {
    /// Volatile.
    Plain(zenoh::pubsub::Publisher<'static>),
    /// Transient local: with a cache for late joiners.
    Cached(zenoh_ext::AdvancedPublisher<'static>),
}

struct ZPut {
    publisher: ZPublisher,
    key: String,
}

impl Put for ZPut {
    fn put(&self, payload: Vec<u8>, attachment: &Attachment) -> Result<(), RosError> {
        let a = attachment.encode();
        match &self.publisher {
            ZPublisher::Plain(p) => p.put(payload).attachment(a).wait(),
            ZPublisher::Cached(p) => p.put(payload).attachment(a).wait(),
        }
        .map_err(|e| RosError::zenoh(format!("publishing on {}", self.key), e))
    }
}

/// The Zenoh subscriber behind a subscription, held so that it stays declared.
#[allow(dead_code)]
enum ZSubscriber {
    Plain(zenoh::pubsub::Subscriber<()>),
    Advanced(zenoh_ext::AdvancedSubscriber<()>),
}

type Queries = zenoh::query::Queryable<zenoh::handlers::FifoChannelHandler<zenoh::query::Query>>;

struct ZRequests {
    queryable: Queries,
    key: String,
}

impl Requests for ZRequests {
    fn next(&self, timeout: Duration) -> Option<RawRequest> {
        let query = self.queryable.recv_timeout(timeout).ok().flatten()?;
        let attachment = query
            .attachment()
            .and_then(|a| Attachment::decode(&a.to_bytes()).ok());
        let payload = match query.payload() {
            None => Err("the query has no payload".to_string()),
            Some(p) => Ok(p.to_bytes().into_owned()),
        };
        let key = self.key.clone();
        let reply = Box::new(move |response: Vec<u8>, a: &Attachment| {
            query
                .reply(key.clone(), response)
                .attachment(a.encode())
                .wait()
                .map_err(|e| RosError::zenoh(format!("replying on {key}"), e))
        });
        Some(RawRequest {
            payload,
            attachment,
            reply,
        })
    }
}

impl Transport for ZenohTransport {
    fn publisher(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Put>), RosError> {
        let d = self.entity(e)?;
        let (key, qos) = (d.key.clone(), e.qos);
        let what = || format!("publisher on {key}");
        let builder = self
            .session
            .declare_publisher(key.clone())
            .congestion_control(zenoh::qos::CongestionControl::Drop)
            .reliability(if qos.reliable {
                zenoh::qos::Reliability::Reliable
            } else {
                zenoh::qos::Reliability::BestEffort
            });
        let publisher = if qos.transient_local {
            let cache = CacheConfig::default().max_samples(qos.depth.max(1) as usize);
            let mut adv = builder.cache(cache).publisher_detection();
            if qos.reliable {
                adv = adv.sample_miss_detection(
                    MissDetectionConfig::default().sporadic_heartbeat(HEARTBEAT),
                );
            }
            ZPublisher::Cached(adv.wait().map_err(|e| RosError::zenoh(what(), e))?)
        } else {
            ZPublisher::Plain(builder.wait().map_err(|e| RosError::zenoh(what(), e))?)
        };
        Ok((d, Box::new(ZPut { publisher, key })))
    }

    fn subscribe(
        &self,
        e: &Entity<'_>,
        on_sample: OnSample,
    ) -> Result<(Declared, Box<dyn Send + Sync>), RosError> {
        let d = self.entity(e)?;
        let (key, qos) = (d.key.clone(), e.qos);
        let what = || format!("subscriber on {key}");
        let builder = self.session.declare_subscriber(key.clone()).callback(
            move |sample: zenoh::sample::Sample| {
                let attachment = sample
                    .attachment()
                    .and_then(|a| Attachment::decode(&a.to_bytes()).ok());
                on_sample(&sample.payload().to_bytes(), attachment);
            },
        );
        let subscriber = if qos.transient_local {
            let history = HistoryConfig::default()
                .detect_late_publishers()
                .max_samples(qos.depth.max(1) as usize);
            let mut adv = builder
                .history(history)
                .subscriber_detection()
                .query_timeout(Duration::MAX);
            if qos.reliable {
                adv = adv.recovery(RecoveryConfig::default().heartbeat());
            }
            ZSubscriber::Advanced(adv.wait().map_err(|e| RosError::zenoh(what(), e))?)
        } else {
            ZSubscriber::Plain(builder.wait().map_err(|e| RosError::zenoh(what(), e))?)
        };
        Ok((d, Box::new(subscriber)))
    }

    fn service(&self, e: &Entity<'_>) -> Result<(Declared, Box<dyn Requests>), RosError> {
        let d = self.entity(e)?;
        let queryable = self
            .session
            .declare_queryable(d.key.clone())
            .complete(true)
            .wait()
            .map_err(|err| RosError::zenoh(format!("queryable on {}", d.key), err))?;
        let key = d.key.clone();
        Ok((d, Box::new(ZRequests { queryable, key })))
    }

    fn graph_keys(&self) -> Vec<String> {
        let tokens = self.tokens.lock().unwrap_or_else(|e| e.into_inner());
        tokens.iter().map(|(k, _)| k.clone()).collect()
    }

    fn zenoh_session(&self) -> Option<&zenoh::Session> {
        Some(&self.session)
    }
}
