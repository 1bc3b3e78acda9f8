//! ROS 2 messages for semcell, as pure data: no transport, no network.
//!
//! - [`types`]: a Rust struct for every message and service semcell sends or receives
//!   (`sensor_msgs::Image`, `tf2_msgs::TFMessage`, `vision_msgs::Detection3DArray`,
//!   `octomap_msgs::Octomap`, our `semcell::FindTool`...), one module per ROS package;
//! - [`cdr`]: ROS 2 plain CDR (XCDR1) encoding, bounded on malformed input;
//! - [`Message`] / [`Service`]: each type's ROS name and REP-2011 RIHS01 type hash, computed
//!   at build time from the `.msg`/`.srv` text under `interfaces/` (where the definitions
//!   come from: `interfaces/SOURCES.md`; the hashing rules: `build.rs`);
//! - [`type_info`]: name, hash and rosbag2 schema text of every interface type.
//!
//! ```
//! use semcell_msgs::{Message, types::std_msgs::StringMsg};
//! assert_eq!(
//!     StringMsg::TYPE_HASH,
//!     "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
//! );
//! let msg = StringMsg { data: "hi".into() };
//! let bytes = msg.to_cdr();
//! assert_eq!(bytes, [0, 1, 0, 0, 3, 0, 0, 0, b'h', b'i', 0]);
//! assert_eq!(StringMsg::from_cdr(&bytes).unwrap(), msg);
//! ```

pub mod cdr;
mod interfaces;
mod message;
pub mod types;

pub use cdr::{from_cdr, to_cdr, Cdr, CdrError};
pub use interfaces::{all_types, type_info, TypeInfo};
pub use message::{Message, Service};
