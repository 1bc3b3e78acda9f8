//! Shared by the integration tests: the list of every Rust message type.

#![allow(dead_code)]

/// Every Rust message type, for the tests' dispatch (the crate's macro).
#[macro_export]
macro_rules! all_rust_types {
    ($cb:ident) => {
        semcell_msgs::with_all_messages! { $cb }
    };
}

/// Interface types that have no Rust message type, and why.
pub const NO_RUST_TYPE: &[&str] = &[
    // Only hashed (part of every service's event type); semcell never sends service events.
    "service_msgs/msg/ServiceEventInfo",
];

/// True for the types the Rust list must cover: messages and service halves.
pub fn needs_rust_type(t: &semcell_msgs::TypeInfo) -> bool {
    !t.is_service && !t.name.ends_with("_Event") && !NO_RUST_TYPE.contains(&t.name)
}

/// Runs the reference script `reference/rosbags_cdr.py` with `args`.
pub fn reference_script(args: &[&str]) {
    let script = semcell_testkit::workspace_root().join("reference/rosbags_cdr.py");
    semcell_testkit::run_ok(std::process::Command::new("python3").arg(script).args(args));
}
