//! A ROS 2 node over a [`transport::Transport`]: typed publishers (CDR payloads from
//! `semcell_msgs::cdr`, the sequence number counted from 1, the source timestamp, the
//! recording), subscriptions that decode what they receive, and service servers whose
//! requests are decoded and answered with the client's sequence number and GID echoed.
//!
//! The transports: [`zenoh::ZenohTransport`] (rmw_zenoh's wire format, the default) and,
//! with the `dds` feature, [`dds::DdsTransport`] (RTPS on RustDDS, as the DDS-based RMWs
//! name and type their topics). The node logic above them is the same for both.

use std::sync::atomic::AtomicI64;
use std::sync::Arc;

use semcell_msgs::{CdrError, Message, Service};

use crate::attachment::Attachment;
use crate::names::{self, EntityKind, NodeName, Qos};
use crate::RosError;

#[cfg(feature = "dds")]
pub mod dds;
mod publisher;
mod service;
pub mod transport;
pub mod zenoh;

pub use publisher::Publisher;
pub use service::{Request, ServiceServer};
use transport::{Entity, Transport};

/// The node: its transport and its name.
pub struct Node {
    transport: Box<dyn Transport>,
    name: NodeName,
}

impl Node {
    /// Opens a Zenoh session (rmw_zenoh's wire format) and declares the node's token.
    pub fn open(config: ::zenoh::Config, name: NodeName) -> Result<Arc<Self>, RosError> {
        let transport = zenoh::ZenohTransport::open(config, name.clone())?;
        Ok(Self::on(Box::new(transport), name))
    }

    /// The node on an opened transport.
    pub fn on(transport: Box<dyn Transport>, name: NodeName) -> Arc<Self> {
        Arc::new(Self { transport, name })
    }

    /// The Zenoh session (for raw Zenoh operations beside the node's own); `None` on DDS.
    pub fn session(&self) -> Option<&::zenoh::Session> {
        self.transport.zenoh_session()
    }

    /// The node's name, namespace and domain.
    pub fn name(&self) -> &NodeName {
        &self.name
    }

    /// What the node shows the ROS graph, in declaration order: its liveliness keys on
    /// Zenoh, its topics with their types on DDS.
    pub fn token_keys(&self) -> Vec<String> {
        self.transport.graph_keys()
    }

    /// The fully qualified name of `topic` in the node's namespace.
    pub fn qualify(&self, topic: &str) -> String {
        names::qualify(&self.name.namespace, topic)
    }

    /// A publisher of `M` on `topic`.
    pub fn publisher<M: Message>(&self, topic: &str, qos: Qos) -> Result<Publisher<M>, RosError> {
        let name = self.qualify(topic);
        let (declared, put) = self.transport.publisher(&Entity {
            name: &name,
            ros_type: M::TYPE_NAME,
            request_type: None,
            response_type: None,
            type_hash: M::TYPE_HASH,
            kind: EntityKind::Publisher,
            qos,
        })?;
        Ok(Publisher {
            put,
            key: declared.key,
            topic: name,
            latched: qos.transient_local,
            recorder: None,
            gid: declared.gid,
            sequence: AtomicI64::new(1),
            _type: std::marker::PhantomData,
        })
    }

    /// Subscribes to `topic`; `on_message` gets each sample decoded (or the CDR error)
    /// with its attachment when it has a valid one. It runs on the transport's receiving
    /// thread and must stay short and bounded.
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
        let name = self.qualify(topic);
        let (declared, handle) = self.transport.subscribe(
            &Entity {
                name: &name,
                ros_type: M::TYPE_NAME,
                request_type: None,
                response_type: None,
                type_hash: M::TYPE_HASH,
                kind: EntityKind::Subscription,
                qos,
            },
            Box::new(move |payload, attachment| on_message(M::from_cdr(payload), attachment)),
        )?;
        Ok(Subscription {
            _handle: handle,
            key: declared.key,
        })
    }

    /// Serves `S` on `name`.
    pub fn service<S: Service>(&self, name: &str) -> Result<ServiceServer<S>, RosError> {
        let qualified = self.qualify(name);
        let (declared, requests) = self.transport.service(&Entity {
            name: &qualified,
            ros_type: S::TYPE_NAME,
            request_type: Some(<S::Request as Message>::TYPE_NAME),
            response_type: Some(<S::Response as Message>::TYPE_NAME),
            type_hash: S::TYPE_HASH,
            kind: EntityKind::Service,
            qos: Qos::reliable(Qos::DEFAULT_DEPTH),
        })?;
        Ok(ServiceServer::new(requests, declared.key))
    }
}

/// A subscription; dropping it undeclares the subscriber (a Zenoh token stays with the
/// node).
pub struct Subscription {
    _handle: Box<dyn Send + Sync>,
    key: String,
}

impl Subscription {
    /// The data key expression (Zenoh) or DDS topic name.
    pub fn key(&self) -> &str {
        &self.key
    }
}
