//! rmw_zenoh's names: topic and service key expressions, DDS type names, liveliness
//! tokens and the QoS string inside them.
//!
//! Every rule here is rmw_zenoh's (ros2/rmw_zenoh, `docs/design.md` sections "Topic and
//! Service name mapping to Zenoh key expressions" and "Graph Cache", and
//! `rmw_zenoh_cpp/src/detail/liveliness_utils.cpp`):
//!
//! - data key expression: `<domain_id>/<fully qualified name, slashes at both ends
//!   stripped>/<DDS type name>/<RIHS01 type hash>` (`TopicInfo::TopicInfo`,
//!   `strip_slashes`), e.g. `0/chatter/std_msgs::msg::dds_::String_/RIHS01_df66...`;
//! - DDS type name: `pkg::msg::dds_::Name_`; a service's is its response type's name
//!   with the `Response_` suffix removed, `pkg::srv::dds_::Name_`
//!   (`rmw_service_data.cpp`);
//! - liveliness token: `@ros2_lv/<domain>/<zid>/<nid>/<eid>/<kind>/<enclave>/<namespace>/
//!   <node>` and, for entities with a topic, `/<topic>/<type>/<hash>/<qos>`, each name
//!   *mangled* (every `/` replaced by `%`; an empty enclave or namespace `/` becomes `%`)
//!   (`Entity::Entity`, `mangle_name`); a node's token has `eid == nid`;
//! - kinds `NN` node, `MP` publisher, `MS` subscription, `SS` service server, `SC`
//!   service client;
//! - QoS string (`qos_to_keyexpr`): `R:D:H,depth:dl_s,dl_ns:ls_s,ls_ns:L,lease_s,lease_ns`,
//!   each value left empty when it equals rmw_zenoh's default (`qos.cpp`: reliable,
//!   volatile, keep-last 42, infinite deadline/lifespan/lease, automatic liveliness);
//!   the enum values are `rmw/types.h`'s (reliability reliable 1, best effort 2;
//!   durability transient local 1, volatile 2; history keep last 1, keep all 2).

/// The liveliness admin space (`ADMIN_SPACE` in `liveliness_utils.cpp`).
pub const ADMIN_SPACE: &str = "@ros2_lv";

/// The kind of a graph entity, as its token spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntityKind {
    /// `NN`: a node.
    Node,
    /// `MP`: a message publisher.
    Publisher,
    /// `MS`: a message subscription.
    Subscription,
    /// `SS`: a service server.
    Service,
    /// `SC`: a service client.
    Client,
}

impl EntityKind {
    /// The token's two letters.
    pub fn as_str(self) -> &'static str {
        match self {
            EntityKind::Node => "NN",
            EntityKind::Publisher => "MP",
            EntityKind::Subscription => "MS",
            EntityKind::Service => "SS",
            EntityKind::Client => "SC",
        }
    }
}

/// Replaces every `/` by `%` (`mangle_name`).
pub fn mangle(name: &str) -> String {
    name.replace('/', "%")
}

/// `pkg/msg/Name` -> `pkg::msg::dds_::Name_`; `pkg/srv/Name` -> `pkg::srv::dds_::Name_`.
/// `None` when the name is not `pkg/(msg|srv)/Name`.
pub fn dds_type_name(ros_type: &str) -> Option<String> {
    let mut parts = ros_type.split('/');
    let (pkg, kind, name) = (parts.next()?, parts.next()?, parts.next()?);
    let valid = |s: &str| !s.is_empty() && !s.contains(':');
    if parts.next().is_some() || !(kind == "msg" || kind == "srv") || !valid(pkg) || !valid(name) {
        return None;
    }
    Some(format!("{pkg}::{kind}::dds_::{name}_"))
}

/// The fully qualified name of `name` in `namespace` (`/ns/name`; an absolute name is
/// kept), without a trailing slash.
pub fn qualify(namespace: &str, name: &str) -> String {
    let full = if name.starts_with('/') {
        name.to_string()
    } else {
        format!("{}/{}", namespace.trim_end_matches('/'), name)
    };
    let trimmed = full.trim_end_matches('/');
    if trimmed.starts_with('/') {
        trimmed.to_string()
    } else {
        format!("/{trimmed}")
    }
}

/// The data key expression of a topic or service: `<domain>/<name without the slashes
/// at its ends>/<DDS type>/<hash>`.
pub fn data_key(domain_id: u32, qualified_name: &str, dds_type: &str, type_hash: &str) -> String {
    format!(
        "{domain_id}/{}/{dds_type}/{type_hash}",
        qualified_name.trim_matches('/')
    )
}

/// The QoS of an endpoint, as far as the token and the transport need it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Qos {
    /// Reliable (else best effort).
    pub reliable: bool,
    /// Transient local (else volatile): late joiners get the cached samples.
    pub transient_local: bool,
    /// Keep-last depth.
    pub depth: u32,
}

impl Qos {
    /// rmw_zenoh's default depth (`RMW_ZENOH_DEFAULT_HISTORY_DEPTH`).
    pub const DEFAULT_DEPTH: u32 = 42;

    /// Reliable, volatile, keep last `depth` (rclcpp's default profile is depth 10).
    pub fn reliable(depth: u32) -> Self {
        Self {
            reliable: true,
            transient_local: false,
            depth,
        }
    }

    /// Reliable, transient local, keep last `depth`: a latched topic.
    pub fn latched(depth: u32) -> Self {
        Self {
            transient_local: true,
            ..Self::reliable(depth)
        }
    }

    /// The token's QoS string (`qos_to_keyexpr`): non-default values only, keep-last
    /// history always (the default), infinite deadline, lifespan and lease.
    pub fn to_keyexpr(&self) -> String {
        let reliability = if self.reliable { "" } else { "2" };
        let durability = if self.transient_local { "1" } else { "" };
        let depth = if self.depth == Self::DEFAULT_DEPTH {
            String::new()
        } else {
            self.depth.to_string()
        };
        format!("{reliability}:{durability}:,{depth}:,:,:,,")
    }
}

/// What a token says about the node an entity belongs to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NodeName {
    /// `ROS_DOMAIN_ID`.
    pub domain_id: u32,
    /// Namespace, `/` for none.
    pub namespace: String,
    /// Node name.
    pub name: String,
    /// SROS enclave, `/` for none.
    pub enclave: String,
}

/// The topic part of a token.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicPart<'a> {
    /// Fully qualified topic or service name.
    pub name: &'a str,
    /// DDS type name.
    pub dds_type: &'a str,
    /// RIHS01 hash.
    pub type_hash: &'a str,
    /// QoS.
    pub qos: Qos,
}

/// The liveliness token key of an entity (`Entity::Entity`).
pub fn liveliness_key(
    node: &NodeName,
    zid: &str,
    node_id: u32,
    entity_id: u32,
    kind: EntityKind,
    topic: Option<&TopicPart<'_>>,
) -> String {
    let mut key = format!(
        "{ADMIN_SPACE}/{}/{zid}/{node_id}/{entity_id}/{}/{}/{}/{}",
        node.domain_id,
        kind.as_str(),
        mangle(&node.enclave),
        mangle(&node.namespace),
        mangle(&node.name)
    );
    if let Some(t) = topic {
        key.push_str(&format!(
            "/{}/{}/{}/{}",
            mangle(t.name),
            mangle(t.dds_type),
            mangle(t.type_hash),
            t.qos.to_keyexpr()
        ));
    }
    key
}

#[cfg(test)]
mod tests;
