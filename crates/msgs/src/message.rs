//! The [`Message`] trait and the `ros_message!` macro that defines each message type.

use crate::cdr::{from_cdr, to_cdr, Cdr, CdrError};

/// A ROS 2 message type: its name, RIHS01 hash and CDR encoding.
pub trait Message: Cdr + Clone + PartialEq + std::fmt::Debug + Default + serde::Serialize {
    /// Full ROS 2 type name, `pkg/msg/Name` (`pkg/srv/Name_Request` for a service's).
    const TYPE_NAME: &'static str;
    /// REP-2011 type hash, computed from `interfaces/` at build time.
    const TYPE_HASH: &'static str;

    /// The CDR payload (encapsulation header included).
    fn to_cdr(&self) -> Vec<u8> {
        to_cdr(self)
    }

    /// Decodes a CDR payload (header included); malformed input is an error.
    fn from_cdr(payload: &[u8]) -> Result<Self, CdrError> {
        from_cdr(payload)
    }

    /// The rosbag2 `ros2msg` schema text of this type.
    fn schema() -> &'static str {
        crate::type_info(Self::TYPE_NAME).map_or("", |t| t.schema)
    }
}

/// A ROS 2 service type: its name, hash and request/response messages.
pub trait Service {
    /// Full ROS 2 type name, `pkg/srv/Name`.
    const TYPE_NAME: &'static str;
    /// REP-2011 type hash of the service (request, response and event together).
    const TYPE_HASH: &'static str;
    /// The request message.
    type Request: Message;
    /// The response message.
    type Response: Message;
}

/// Defines a message struct (fields in `.msg` order), its [`Cdr`] encoding and
/// [`Message`] impl. The type name must have a definition in `interfaces/` (checked at
/// compile time through its hash).
macro_rules! ros_message {
    ($(
        $(#[$meta:meta])*
        pub struct $name:ident = $type_name:literal {
            $( $(#[$fmeta:meta])* pub $field:ident : $fty:ty, )*
        }
    )*) => {$(
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
        pub struct $name {
            $( $(#[$fmeta])* pub $field: $fty, )*
        }

        impl $crate::cdr::Cdr for $name {
            const MIN_SIZE: usize = 0 $( + <$fty as $crate::cdr::Cdr>::MIN_SIZE )*;
            fn encode(&self, _w: &mut $crate::cdr::CdrWriter) {
                $( $crate::cdr::Cdr::encode(&self.$field, _w); )*
            }
            fn decode(_r: &mut $crate::cdr::CdrReader<'_>) -> Result<Self, $crate::cdr::CdrError> {
                Ok(Self { $( $field: <$fty as $crate::cdr::Cdr>::decode(_r)?, )* })
            }
        }

        impl $crate::message::Message for $name {
            const TYPE_NAME: &'static str = $type_name;
            const TYPE_HASH: &'static str = $crate::interfaces::rihs01_of($type_name);
        }
    )*};
}
pub(crate) use ros_message;

/// Defines a [`Service`] marker type over its request and response messages.
macro_rules! ros_service {
    ($(
        $(#[$meta:meta])*
        pub struct $name:ident = $type_name:literal ($req:ty, $resp:ty);
    )*) => {$(
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
        pub struct $name;

        impl $crate::message::Service for $name {
            const TYPE_NAME: &'static str = $type_name;
            const TYPE_HASH: &'static str = $crate::interfaces::rihs01_of($type_name);
            type Request = $req;
            type Response = $resp;
        }
    )*};
}
pub(crate) use ros_service;

/// Invokes `$cb! { T, ... }` with the path of every Rust message type (each message and
/// each service's request and response), so code can dispatch on a ROS type name:
///
/// ```
/// macro_rules! names { ($($t:ty),*) => { [$(<$t as semcell_msgs::Message>::TYPE_NAME),*] } }
/// let names = semcell_msgs::with_all_messages!(names);
/// assert!(names.contains(&"sensor_msgs/msg/Image"));
/// ```
#[macro_export]
macro_rules! with_all_messages {
    ($cb:ident) => {
        $cb! {
            $crate::types::builtin_interfaces::Time,
            $crate::types::builtin_interfaces::Duration,
            $crate::types::std_msgs::Header,
            $crate::types::std_msgs::StringMsg,
            $crate::types::std_msgs::ColorRGBA,
            $crate::types::geometry_msgs::Point,
            $crate::types::geometry_msgs::Quaternion,
            $crate::types::geometry_msgs::Vector3,
            $crate::types::geometry_msgs::Pose,
            $crate::types::geometry_msgs::PoseStamped,
            $crate::types::geometry_msgs::PoseWithCovariance,
            $crate::types::geometry_msgs::Transform,
            $crate::types::geometry_msgs::TransformStamped,
            $crate::types::sensor_msgs::Image,
            $crate::types::sensor_msgs::CompressedImage,
            $crate::types::sensor_msgs::RegionOfInterest,
            $crate::types::sensor_msgs::CameraInfo,
            $crate::types::sensor_msgs::PointField,
            $crate::types::sensor_msgs::PointCloud2,
            $crate::types::tf2_msgs::TFMessage,
            $crate::types::visualization_msgs::UVCoordinate,
            $crate::types::visualization_msgs::MeshFile,
            $crate::types::visualization_msgs::Marker,
            $crate::types::visualization_msgs::MarkerArray,
            $crate::types::vision_msgs::Point2D,
            $crate::types::vision_msgs::Pose2D,
            $crate::types::vision_msgs::BoundingBox2D,
            $crate::types::vision_msgs::BoundingBox3D,
            $crate::types::vision_msgs::ObjectHypothesis,
            $crate::types::vision_msgs::ObjectHypothesisWithPose,
            $crate::types::vision_msgs::Detection2D,
            $crate::types::vision_msgs::Detection2DArray,
            $crate::types::vision_msgs::Detection3D,
            $crate::types::vision_msgs::Detection3DArray,
            $crate::types::vision_msgs::VisionClass,
            $crate::types::vision_msgs::LabelInfo,
            $crate::types::octomap_msgs::Octomap,
            $crate::types::octomap_msgs::GetOctomapRequest,
            $crate::types::octomap_msgs::GetOctomapResponse,
            $crate::types::semcell::FindToolRequest,
            $crate::types::semcell::FindToolResponse,
            $crate::types::semcell::SurveyRequest,
            $crate::types::semcell::SurveyResponse,
            $crate::types::semcell::ReconstructRequest,
            $crate::types::semcell::ReconstructResponse,
            $crate::types::semcell::SaveMapRequest,
            $crate::types::semcell::SaveMapResponse,
            $crate::types::semcell::LoadMapRequest,
            $crate::types::semcell::LoadMapResponse
        }
    };
}
