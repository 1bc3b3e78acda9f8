//! Rust types of the ROS 2 messages and services semcell sends or receives, one module per
//! ROS package; field names and order as in the `.msg` files (`type` is `type_`).

pub mod builtin_interfaces;
pub mod geometry_msgs;
pub mod octomap_msgs;
/// The ROS package `semcell_msgs` (named `semcell` here so it does not shadow this crate).
pub mod semcell;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod vision_msgs;
pub mod visualization_msgs;
