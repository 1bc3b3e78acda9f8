//! `vision_msgs` (ros-perception/vision_msgs, `ros2` branch): detections and label names.

use crate::message::ros_message;
use crate::types::geometry_msgs::{Pose, PoseWithCovariance, Vector3};
use crate::types::std_msgs::Header;

ros_message! {
    /// A 2D point, pixels.
    pub struct Point2D = "vision_msgs/msg/Point2D" {
        /// Column.
        pub x: f64,
        /// Row.
        pub y: f64,
    }

    /// A 2D position and rotation, pixels and radians.
    pub struct Pose2D = "vision_msgs/msg/Pose2D" {
        /// Position.
        pub position: Point2D,
        /// Rotation.
        pub theta: f64,
    }

    /// A 2D box: centre and size, pixels.
    pub struct BoundingBox2D = "vision_msgs/msg/BoundingBox2D" {
        /// Centre.
        pub center: Pose2D,
        /// Width.
        pub size_x: f64,
        /// Height.
        pub size_y: f64,
    }

    /// A 3D box: centre pose and size, metres.
    pub struct BoundingBox3D = "vision_msgs/msg/BoundingBox3D" {
        /// `frame_from_box`.
        pub center: Pose,
        /// Size along the box's axes.
        pub size: Vector3,
    }

    /// A class and its score.
    pub struct ObjectHypothesis = "vision_msgs/msg/ObjectHypothesis" {
        /// Class name or id.
        pub class_id: String,
        /// Confidence in [0, 1].
        pub score: f64,
    }

    /// A class hypothesis with the object's pose.
    pub struct ObjectHypothesisWithPose = "vision_msgs/msg/ObjectHypothesisWithPose" {
        /// Class and score.
        pub hypothesis: ObjectHypothesis,
        /// Pose of the object.
        pub pose: PoseWithCovariance,
    }

    /// A detection in an image.
    pub struct Detection2D = "vision_msgs/msg/Detection2D" {
        /// Stamp and frame of the image.
        pub header: Header,
        /// Class hypotheses.
        pub results: Vec<ObjectHypothesisWithPose>,
        /// Box in the image.
        pub bbox: BoundingBox2D,
        /// Track or instance id.
        pub id: String,
    }

    /// The detections in one image.
    pub struct Detection2DArray = "vision_msgs/msg/Detection2DArray" {
        /// Stamp and frame of the image.
        pub header: Header,
        /// Detections.
        pub detections: Vec<Detection2D>,
    }

    /// A detection in 3D.
    pub struct Detection3D = "vision_msgs/msg/Detection3D" {
        /// Stamp and frame of the box.
        pub header: Header,
        /// Class hypotheses.
        pub results: Vec<ObjectHypothesisWithPose>,
        /// Box.
        pub bbox: BoundingBox3D,
        /// Track or instance id.
        pub id: String,
    }

    /// A set of 3D detections.
    pub struct Detection3DArray = "vision_msgs/msg/Detection3DArray" {
        /// Stamp and frame of the boxes.
        pub header: Header,
        /// Detections.
        pub detections: Vec<Detection3D>,
    }

    /// One class id and its name.
    pub struct VisionClass = "vision_msgs/msg/VisionClass" {
        /// Id (as in label images).
        pub class_id: u16,
        /// Name.
        pub class_name: String,
    }

    /// The label names of a pipeline (published latched).
    pub struct LabelInfo = "vision_msgs/msg/LabelInfo" {
        /// Stamp and frame.
        pub header: Header,
        /// Ids to names.
        pub class_map: Vec<VisionClass>,
        /// Score threshold the pipeline applied.
        pub threshold: f32,
    }
}
