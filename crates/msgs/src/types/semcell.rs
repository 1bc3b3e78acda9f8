//! `semcell_msgs` (the ROS package): the node's own services (`interfaces/semcell_msgs/srv/`).

use crate::message::{ros_message, ros_service};
use crate::types::vision_msgs::{BoundingBox3D, Detection2DArray, Detection3DArray};

ros_message! {
    /// Request of [`FindTool`].
    pub struct FindToolRequest = "semcell_msgs/srv/FindTool_Request" {
        /// Tool name as the ontology spells it.
        pub tool_name: String,
        /// Task the tool is wanted for; empty means any.
        pub task: String,
        /// Run a reconstruction pass first.
        pub reconstruct_first: bool,
    }

    /// Response of [`FindTool`].
    pub struct FindToolResponse = "semcell_msgs/srv/FindTool_Response" {
        /// True when the tool was found.
        pub success: bool,
        /// Why not, or a summary.
        pub message: String,
        /// Detections in the colour frame(s).
        pub detections_2d: Detection2DArray,
        /// Detections in the map frame.
        pub detections_3d: Detection3DArray,
        /// Static object the tool is on (empty: none).
        pub static_object: String,
        /// That object's box in the map frame.
        pub static_object_bbox: BoundingBox3D,
        /// The tool's task.
        pub tool_task: String,
    }

    /// Request of [`Survey`].
    pub struct SurveyRequest = "semcell_msgs/srv/Survey_Request" {
        /// Dataset folder or `.mcap`; empty: the frames received on the topics.
        pub source: String,
        /// Store folder; empty: the node's.
        pub store: String,
    }

    /// Response of [`Survey`].
    pub struct SurveyResponse = "semcell_msgs/srv/Survey_Response" {
        /// True on success.
        pub success: bool,
        /// Why not, or a summary.
        pub message: String,
        /// Frames integrated.
        pub frames: u32,
        /// Static objects found.
        pub objects: u32,
    }

    /// Request of [`Reconstruct`].
    pub struct ReconstructRequest = "semcell_msgs/srv/Reconstruct_Request" {
        /// As in [`SurveyRequest::source`].
        pub source: String,
    }

    /// Response of [`Reconstruct`].
    pub struct ReconstructResponse = "semcell_msgs/srv/Reconstruct_Response" {
        /// True on success.
        pub success: bool,
        /// Why not, or a summary.
        pub message: String,
        /// Frames integrated.
        pub frames: u32,
        /// Tools detected.
        pub tools: u32,
    }

    /// Request of [`SaveMap`].
    pub struct SaveMapRequest = "semcell_msgs/srv/SaveMap_Request" {
        /// Store folder.
        pub path: String,
    }

    /// Response of [`SaveMap`].
    pub struct SaveMapResponse = "semcell_msgs/srv/SaveMap_Response" {
        /// True on success.
        pub success: bool,
        /// Why not, or a summary.
        pub message: String,
    }

    /// Request of [`LoadMap`].
    pub struct LoadMapRequest = "semcell_msgs/srv/LoadMap_Request" {
        /// Store folder.
        pub path: String,
    }

    /// Response of [`LoadMap`].
    pub struct LoadMapResponse = "semcell_msgs/srv/LoadMap_Response" {
        /// True on success.
        pub success: bool,
        /// Why not, or a summary.
        pub message: String,
    }
}

ros_service! {
    /// `semcell_msgs/srv/FindTool`: where a tool is, what it lies on, its task.
    pub struct FindTool = "semcell_msgs/srv/FindTool" (FindToolRequest, FindToolResponse);
    /// `semcell_msgs/srv/Survey`: the offline stage.
    pub struct Survey = "semcell_msgs/srv/Survey" (SurveyRequest, SurveyResponse);
    /// `semcell_msgs/srv/Reconstruct`: the online stage.
    pub struct Reconstruct = "semcell_msgs/srv/Reconstruct" (ReconstructRequest, ReconstructResponse);
    /// `semcell_msgs/srv/SaveMap`.
    pub struct SaveMap = "semcell_msgs/srv/SaveMap" (SaveMapRequest, SaveMapResponse);
    /// `semcell_msgs/srv/LoadMap`.
    pub struct LoadMap = "semcell_msgs/srv/LoadMap" (LoadMapRequest, LoadMapResponse);
}
