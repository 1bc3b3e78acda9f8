//! `geometry_msgs`: points, rotations, poses and transforms.
//!
//! # Coordinate system
//!
//! A `Transform` in a `TransformStamped` with `header.frame_id = "map"` and
//! `child_frame_id = "camera"` is `map_from_camera` (tf2's convention: it maps points in
//! the child frame to the parent frame). A `Pose` in a message whose header frame is `map`
//! is likewise `map_from_<object>`.

use crate::cdr::{Cdr, CdrError, CdrReader, CdrWriter};
use crate::message::{ros_message, Message};
use crate::types::std_msgs::Header;

ros_message! {
    /// A position, metres.
    pub struct Point = "geometry_msgs/msg/Point" {
        /// x.
        pub x: f64,
        /// y.
        pub y: f64,
        /// z.
        pub z: f64,
    }

    /// A rotation as a unit quaternion (x, y, z, w).
    pub struct Quaternion = "geometry_msgs/msg/Quaternion" {
        /// x.
        pub x: f64,
        /// y.
        pub y: f64,
        /// z.
        pub z: f64,
        /// w (the real part).
        pub w: f64,
    }

    /// A free vector (translation, size, scale).
    pub struct Vector3 = "geometry_msgs/msg/Vector3" {
        /// x.
        pub x: f64,
        /// y.
        pub y: f64,
        /// z.
        pub z: f64,
    }

    /// A position and orientation.
    pub struct Pose = "geometry_msgs/msg/Pose" {
        /// Position, metres.
        pub position: Point,
        /// Orientation.
        pub orientation: Quaternion,
    }

    /// A pose with a frame and stamp.
    pub struct PoseStamped = "geometry_msgs/msg/PoseStamped" {
        /// Stamp and the frame the pose is expressed in.
        pub header: Header,
        /// The pose.
        pub pose: Pose,
    }

    /// A rigid transform: translation then rotation.
    pub struct Transform = "geometry_msgs/msg/Transform" {
        /// Translation, metres.
        pub translation: Vector3,
        /// Rotation.
        pub rotation: Quaternion,
    }

    /// A transform from `child_frame_id` to `header.frame_id` at `header.stamp`.
    pub struct TransformStamped = "geometry_msgs/msg/TransformStamped" {
        /// Stamp and parent frame.
        pub header: Header,
        /// Child frame.
        pub child_frame_id: String,
        /// `parent_from_child`.
        pub transform: Transform,
    }
}

/// A pose with its 6x6 covariance (row-major, x y z then rotation about X Y Z).
#[derive(Debug, Clone, PartialEq)]
pub struct PoseWithCovariance {
    /// The pose.
    pub pose: Pose,
    /// Row-major 6x6 covariance.
    pub covariance: [f64; 36],
}

// Written out because `Default` is not derived for arrays longer than 32.
impl Default for PoseWithCovariance {
    fn default() -> Self {
        Self {
            pose: Pose::default(),
            covariance: [0.0; 36],
        }
    }
}

impl Cdr for PoseWithCovariance {
    const MIN_SIZE: usize = Pose::MIN_SIZE + 36 * 8;
    fn encode(&self, w: &mut CdrWriter) {
        self.pose.encode(w);
        self.covariance.encode(w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        Ok(Self {
            pose: Pose::decode(r)?,
            covariance: <[f64; 36]>::decode(r)?,
        })
    }
}

// Written out because serde derives only arrays up to 32 long.
impl serde::Serialize for PoseWithCovariance {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("PoseWithCovariance", 2)?;
        st.serialize_field("pose", &self.pose)?;
        st.serialize_field("covariance", &self.covariance[..])?;
        st.end()
    }
}

impl Message for PoseWithCovariance {
    const TYPE_NAME: &'static str = "geometry_msgs/msg/PoseWithCovariance";
    const TYPE_HASH: &'static str = crate::interfaces::rihs01_of(Self::TYPE_NAME);
}

impl Quaternion {
    /// The identity rotation.
    pub const IDENTITY: Self = Self {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    };
}
