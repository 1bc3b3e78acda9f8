//! semcell as a ROS 2 node over Zenoh, with rmw_zenoh's wire format, so ROS 2 nodes on
//! `rmw_zenoh_cpp` (and anything speaking its format) see semcell's topics and services
//! as they see each other's.
//!
//! - [`names`]: key expressions, DDS type names, liveliness tokens, the QoS string;
//! - [`attachment`]: the 33-byte attachment (sequence number, timestamp, GID) and GIDs;
//! - [`config`]: the session configuration (router `tcp/localhost:7447`,
//!   `ZENOH_SESSION_CONFIG_URI`, `ZENOH_CONFIG_OVERRIDE`, `ROS_DOMAIN_ID`, no multicast);
//! - [`node`]: [`node::Node`] with typed publishers, subscriptions and services;
//! - [`frames`]: colour, depth, `CameraInfo` and pose messages paired into frames, bounded;
//! - [`outputs`]: the semantic `PointCloud2`, `MarkerArray`, detections, label names and
//!   the octomap of an online result;
//! - [`record`]: every published message into a rosbag2 MCAP file (`--record`);
//! - [`app`]: the `semcell ros` node over the engine.
//!
//! ```
//! use semcell_ros::names::{data_key, dds_type_name, qualify};
//! use semcell_msgs::{Message, types::std_msgs::StringMsg};
//! let dds = dds_type_name(StringMsg::TYPE_NAME).unwrap();
//! assert_eq!(
//!     data_key(0, &qualify("/", "chatter"), &dds, StringMsg::TYPE_HASH),
//!     "0/chatter/std_msgs::msg::dds_::String_/RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
//! );
//! ```

pub mod app;
pub mod attachment;
pub mod config;
mod error;
pub mod frames;
pub mod names;
pub mod node;
pub mod outputs;
mod ratelimit;
pub mod record;

pub use error::RosError;
