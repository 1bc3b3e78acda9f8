//! `octomap_msgs`: an OctoMap octree as a message, and the service that returns one.

use crate::message::{ros_message, ros_service};
use crate::types::std_msgs::Header;

ros_message! {
    /// An octree: `data` is the body of an OctoMap `.bt` (`binary`) or `.ot` file, without
    /// its text header (octomap_msgs' `conversions.h`).
    pub struct Octomap = "octomap_msgs/msg/Octomap" {
        /// Stamp and frame of the map.
        pub header: Header,
        /// True for a binary (free/occupied) tree, false for a full one.
        pub binary: bool,
        /// Octree class (`OcTree`, `ColorOcTree`).
        pub id: String,
        /// Leaf size, metres.
        pub resolution: f64,
        /// Serialised tree.
        pub data: Vec<i8>,
    }

    /// Request of [`GetOctomap`] (no fields; ROS sends one placeholder byte).
    pub struct GetOctomapRequest = "octomap_msgs/srv/GetOctomap_Request" {
        /// Always 0 (rosidl's placeholder member of an empty structure).
        pub structure_needs_at_least_one_member: u8,
    }

    /// Response of [`GetOctomap`].
    pub struct GetOctomapResponse = "octomap_msgs/srv/GetOctomap_Response" {
        /// The map.
        pub map: Octomap,
    }
}

ros_service! {
    /// `octomap_msgs/srv/GetOctomap`: the node's map.
    pub struct GetOctomap = "octomap_msgs/srv/GetOctomap" (GetOctomapRequest, GetOctomapResponse);
}
