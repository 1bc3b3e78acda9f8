//! `tf2_msgs`: the `/tf` and `/tf_static` message.

use crate::message::ros_message;
use crate::types::geometry_msgs::TransformStamped;

ros_message! {
    /// A batch of transforms (`/tf`, `/tf_static`).
    pub struct TFMessage = "tf2_msgs/msg/TFMessage" {
        /// The transforms.
        pub transforms: Vec<TransformStamped>,
    }
}
