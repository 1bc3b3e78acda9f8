//! Shared by the integration tests: the list of every Rust message type.

#![allow(dead_code)]

/// Invokes `$cb!(T, ...)` with every Rust message type (paths under
/// `semcell_msgs::types`), so a test can dispatch on a ROS type name.
#[macro_export]
macro_rules! all_rust_types {
    ($cb:ident) => {
        $cb! {
            builtin_interfaces::Time, builtin_interfaces::Duration,
            std_msgs::Header, std_msgs::StringMsg, std_msgs::ColorRGBA,
            geometry_msgs::Point, geometry_msgs::Quaternion, geometry_msgs::Vector3,
            geometry_msgs::Pose, geometry_msgs::PoseStamped, geometry_msgs::PoseWithCovariance,
            geometry_msgs::Transform, geometry_msgs::TransformStamped,
            sensor_msgs::Image, sensor_msgs::CompressedImage, sensor_msgs::RegionOfInterest,
            sensor_msgs::CameraInfo, sensor_msgs::PointField, sensor_msgs::PointCloud2,
            tf2_msgs::TFMessage,
            visualization_msgs::UVCoordinate, visualization_msgs::MeshFile,
            visualization_msgs::Marker, visualization_msgs::MarkerArray,
            vision_msgs::Point2D, vision_msgs::Pose2D, vision_msgs::BoundingBox2D,
            vision_msgs::BoundingBox3D, vision_msgs::ObjectHypothesis,
            vision_msgs::ObjectHypothesisWithPose, vision_msgs::Detection2D,
            vision_msgs::Detection2DArray, vision_msgs::Detection3D, vision_msgs::Detection3DArray,
            vision_msgs::VisionClass, vision_msgs::LabelInfo,
            octomap_msgs::Octomap, octomap_msgs::GetOctomapRequest, octomap_msgs::GetOctomapResponse,
            semcell::FindToolRequest, semcell::FindToolResponse,
            semcell::SurveyRequest, semcell::SurveyResponse,
            semcell::ReconstructRequest, semcell::ReconstructResponse,
            semcell::SaveMapRequest, semcell::SaveMapResponse,
            semcell::LoadMapRequest, semcell::LoadMapResponse
        }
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
