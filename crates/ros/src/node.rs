//! A ROS 2 node on a Zenoh session, speaking rmw_zenoh's wire format: one liveliness
//! token per entity ([`crate::names`]), the attachment on every sample, query and reply
//! ([`crate::attachment`]), CDR payloads with their encapsulation header
//! (`semcell_msgs::cdr`).
//!
//! - A publisher is a Zenoh publisher on the topic's key (`PublisherData::make` in
//!   `rmw_publisher_data.cpp`: congestion control drop, reliability from the QoS); a
//!   transient-local one is zenoh-ext's advanced publisher with a cache of `depth` samples,
//!   publisher detection and sporadic 500 ms heartbeats for sample-miss detection, as
//!   rmw_zenoh declares it, so late joiners' advanced subscribers fetch the cached
//!   samples.
//! - A subscription is a Zenoh subscriber whose callback hands the decoded message on;
//!   the callback runs on Zenoh's receiving thread and must stay short and bounded. A
//!   transient-local one (e.g. `/tf_static`) is zenoh-ext's advanced subscriber with
//!   history (late publishers detected, `depth` samples fetched from their caches, no
//!   query timeout), subscriber detection and, when reliable, heartbeat-based recovery of
//!   missed samples: `SubscriptionData::init` in `rmw_subscription_data.cpp`.
//! - A service is a *complete* queryable on the service's key; the request is the query's
//!   payload, the response goes back with `Query::reply` on the same key, carrying the
//!   request's sequence number and client GID (`docs/design.md`, "Service Servers").

use std::sync::atomic::{AtomicI64, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use semcell_msgs::{CdrError, Message, Service};
use zenoh::Wait;
use zenoh_ext::{
    AdvancedPublisherBuilderExt, AdvancedSubscriberBuilderExt, CacheConfig, HistoryConfig,
    MissDetectionConfig, RecoveryConfig,
};

use crate::attachment::{gid_of, Attachment, GID_LEN};
use crate::names::{self, EntityKind, NodeName, Qos, TopicPart};
use crate::RosError;

mod publisher;
mod service;
use publisher::Inner;
pub use publisher::Publisher;
pub use service::{Request, ServiceServer};

/// The node: its session, its name and the tokens of its entities.
pub struct Node {
    session: zenoh::Session,
    name: NodeName,
    zid: String,
    next_entity: AtomicU32,
    tokens: Mutex<Vec<(String, zenoh::liveliness::LivelinessToken)>>,
}

/// rmw_zenoh's node id within its context; semcell has one node per session.
const NODE_ID: u32 = 0;

/// Heartbeat period of sample-miss detection on reliable transient-local publishers
/// (`SAMPLE_MISS_DETECTION_HEARTBEAT_PERIOD` in `rmw_publisher_data.cpp`).
const HEARTBEAT: Duration = Duration::from_millis(500);

impl Node {
    /// Opens the session and declares the node's token.
    pub fn open(config: zenoh::Config, name: NodeName) -> Result<Arc<Self>, RosError> {
        let session = zenoh::open(config)
            .wait()
            .map_err(|e| RosError::zenoh("opening the session", e))?;
        let zid = session.zid().to_string();
        let node = Arc::new(Self {
            session,
            name,
            zid,
            next_entity: AtomicU32::new(NODE_ID + 1),
            tokens: Mutex::new(Vec::new()),
        });
        node.declare_token(NODE_ID, EntityKind::Node, None)?;
        Ok(node)
    }

    /// The Zenoh session (for raw Zenoh operations beside the node's own).
    pub fn session(&self) -> &zenoh::Session {
        &self.session
    }

    /// The node's name, namespace and domain.
    pub fn name(&self) -> &NodeName {
        &self.name
    }

    /// The liveliness keys the node holds, in declaration order.
    pub fn token_keys(&self) -> Vec<String> {
        let tokens = self.tokens.lock().unwrap_or_else(|e| e.into_inner());
        tokens.iter().map(|(k, _)| k.clone()).collect()
    }

    /// The fully qualified name of `topic` in the node's namespace.
    pub fn qualify(&self, topic: &str) -> String {
        names::qualify(&self.name.namespace, topic)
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

    /// Declares an entity on `topic` of ROS type `ros_type` and hash `hash`: its data
    /// key, token and GID.
    fn entity(
        &self,
        topic: &str,
        ros_type: &str,
        hash: &str,
        kind: EntityKind,
        qos: Qos,
    ) -> Result<(String, [u8; GID_LEN]), RosError> {
        let qualified = self.qualify(topic);
        let dds = names::dds_type_name(ros_type).ok_or_else(|| RosError::Config {
            what: format!("type {ros_type:?}"),
            message: "not pkg/msg/Name or pkg/srv/Name".into(),
        })?;
        let key = names::data_key(self.name.domain_id, &qualified, &dds, hash);
        zenoh::key_expr::KeyExpr::try_from(key.as_str()).map_err(|e| RosError::Config {
            what: format!("topic {topic:?}"),
            message: e.to_string(),
        })?;
        let id = self.next_entity.fetch_add(1, Ordering::Relaxed);
        let part = TopicPart {
            name: &qualified,
            dds_type: &dds,
            type_hash: hash,
            qos,
        };
        let token = self.declare_token(id, kind, Some(&part))?;
        Ok((key, gid_of(&token)))
    }

    /// A publisher of `M` on `topic`.
    pub fn publisher<M: Message>(&self, topic: &str, qos: Qos) -> Result<Publisher<M>, RosError> {
        let (key, gid) = self.entity(
            topic,
            M::TYPE_NAME,
            M::TYPE_HASH,
            EntityKind::Publisher,
            qos,
        )?;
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
        let inner = if qos.transient_local {
            let cache = CacheConfig::default().max_samples(qos.depth.max(1) as usize);
            let mut adv = builder.cache(cache).publisher_detection();
            if qos.reliable {
                adv = adv.sample_miss_detection(
                    MissDetectionConfig::default().sporadic_heartbeat(HEARTBEAT),
                );
            }
            Inner::Cached(adv.wait().map_err(|e| RosError::zenoh(what(), e))?)
        } else {
            Inner::Plain(builder.wait().map_err(|e| RosError::zenoh(what(), e))?)
        };
        Ok(Publisher {
            inner,
            key,
            topic: self.qualify(topic),
            latched: qos.transient_local,
            recorder: None,
            gid,
            sequence: AtomicI64::new(1),
            _type: std::marker::PhantomData,
        })
    }

    /// Subscribes to `topic`; `on_message` gets each sample decoded (or the CDR error)
    /// with its attachment when it has a valid one.
    pub fn subscribe<M, F>(
        &self,
        topic: &str,
        qos: Qos,
        on_message: F,
    ) -> Result<Subscription, RosError>
    where
        M: Message + Send + 'static,
        F: Fn(Result<M, CdrError>, Option<Attachment>) + Send + Sync + 'static,
    {
        let (key, _) = self.entity(
            topic,
            M::TYPE_NAME,
            M::TYPE_HASH,
            EntityKind::Subscription,
            qos,
        )?;
        let what = || format!("subscriber on {key}");
        let builder = self.session.declare_subscriber(key.clone()).callback(
            move |sample: zenoh::sample::Sample| {
                let attachment = sample
                    .attachment()
                    .and_then(|a| Attachment::decode(&a.to_bytes()).ok());
                on_message(M::from_cdr(&sample.payload().to_bytes()), attachment);
            },
        );
        let inner = if qos.transient_local {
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
            SubInner::Advanced(adv.wait().map_err(|e| RosError::zenoh(what(), e))?)
        } else {
            SubInner::Plain(builder.wait().map_err(|e| RosError::zenoh(what(), e))?)
        };
        Ok(Subscription {
            _subscriber: inner,
            key,
        })
    }

    /// Serves `S` on `name`: returns the queryable's receiver of requests, bounded by
    /// Zenoh's FIFO channel (256 queries; more wait in Zenoh's own queue).
    pub fn service<S: Service>(&self, name: &str) -> Result<ServiceServer<S>, RosError> {
        let (key, _) = self.entity(
            name,
            S::TYPE_NAME,
            S::TYPE_HASH,
            EntityKind::Service,
            Qos::reliable(Qos::DEFAULT_DEPTH),
        )?;
        let queryable = self
            .session
            .declare_queryable(key.clone())
            .complete(true)
            .wait()
            .map_err(|e| RosError::zenoh(format!("queryable on {key}"), e))?;
        Ok(ServiceServer::new(queryable, key))
    }
}

/// The Zenoh subscriber behind a [`Subscription`], held so that it stays declared.
#[allow(dead_code)]
enum SubInner {
    Plain(zenoh::pubsub::Subscriber<()>),
    Advanced(zenoh_ext::AdvancedSubscriber<()>),
}

/// A subscription; dropping it undeclares the subscriber (its token stays with the node).
pub struct Subscription {
    _subscriber: SubInner,
    key: String,
}

impl Subscription {
    /// The data key expression.
    pub fn key(&self) -> &str {
        &self.key
    }
}
