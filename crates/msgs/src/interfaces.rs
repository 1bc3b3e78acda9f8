//! The interface definitions shipped in `interfaces/` (see its `SOURCES.md`), as build.rs
//! read them: each type's name, RIHS01 hash and rosbag2 schema text.

/// One interface type: a message, a service's request, response or event, or a service.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TypeInfo {
    /// Full ROS 2 name, `pkg/msg/Name`, `pkg/srv/Name_Request` or `pkg/srv/Name`.
    pub name: &'static str,
    /// REP-2011 type hash, `RIHS01_<64 hex>`, computed at build time (build.rs cites the
    /// rules it follows).
    pub rihs01: &'static str,
    /// The rosbag2 `ros2msg` schema: the type's `.msg` text then each nested type's, as
    /// rosbag2 writes it in MCAP schema records (empty for services and events).
    pub schema: &'static str,
    /// True for a service (`pkg/srv/Name`, whose hash covers request, response and event).
    pub is_service: bool,
}

include!(concat!(env!("OUT_DIR"), "/interfaces.rs"));

/// Every interface type, sorted by name.
pub fn all_types() -> &'static [TypeInfo] {
    TYPES
}

/// The type called `name` (`"std_msgs/msg/String"`), if this crate defines it.
pub fn type_info(name: &str) -> Option<&'static TypeInfo> {
    TYPES
        .binary_search_by(|t| t.name.cmp(name))
        .ok()
        .map(|i| &TYPES[i])
}

const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The RIHS01 hash of `name`, at compile time; a type without a definition in
/// `interfaces/` fails the build.
pub(crate) const fn rihs01_of(name: &str) -> &'static str {
    let mut i = 0;
    while i < TYPES.len() {
        if str_eq(TYPES[i].name, name) {
            return TYPES[i].rihs01;
        }
        i += 1;
    }
    panic!("a message type has no definition under crates/msgs/interfaces/")
}
