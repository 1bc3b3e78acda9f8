//! `visualization_msgs`: RViz markers.

use crate::message::ros_message;
use crate::types::builtin_interfaces::Duration;
use crate::types::geometry_msgs::{Point, Pose, Vector3};
use crate::types::sensor_msgs::CompressedImage;
use crate::types::std_msgs::{ColorRGBA, Header};

ros_message! {
    /// Texture coordinates of one marker vertex.
    pub struct UVCoordinate = "visualization_msgs/msg/UVCoordinate" {
        /// u.
        pub u: f32,
        /// v.
        pub v: f32,
    }

    /// An embedded mesh file.
    pub struct MeshFile = "visualization_msgs/msg/MeshFile" {
        /// File name (its extension names the format).
        pub filename: String,
        /// File bytes.
        pub data: Vec<u8>,
    }

    /// One RViz marker (`type_` is one of the `Marker` shape constants, e.g. [`Marker::CUBE`]).
    pub struct Marker = "visualization_msgs/msg/Marker" {
        /// Stamp and frame of the pose.
        pub header: Header,
        /// Namespace; with `id` it names the marker.
        pub ns: String,
        /// Id within `ns`.
        pub id: i32,
        /// Shape (ROS field `type`).
        #[serde(rename = "type")]
        pub type_: i32,
        /// [`Marker::ADD`], [`Marker::DELETE`] or [`Marker::DELETEALL`].
        pub action: i32,
        /// `frame_from_marker`.
        pub pose: Pose,
        /// Size, metres.
        pub scale: Vector3,
        /// Colour.
        pub color: ColorRGBA,
        /// How long the marker lasts (0 = forever).
        pub lifetime: Duration,
        /// Re-transform the marker into its frame every update.
        pub frame_locked: bool,
        /// Points of list and strip shapes.
        pub points: Vec<Point>,
        /// Per-point colours.
        pub colors: Vec<ColorRGBA>,
        /// Texture URI.
        pub texture_resource: String,
        /// Embedded texture.
        pub texture: CompressedImage,
        /// Texture coordinates.
        pub uv_coordinates: Vec<UVCoordinate>,
        /// Text of `TEXT_VIEW_FACING`.
        pub text: String,
        /// Mesh URI of `MESH_RESOURCE`.
        pub mesh_resource: String,
        /// Embedded mesh.
        pub mesh_file: MeshFile,
        /// Use the mesh's own materials.
        pub mesh_use_embedded_materials: bool,
    }

    /// A batch of markers.
    pub struct MarkerArray = "visualization_msgs/msg/MarkerArray" {
        /// The markers.
        pub markers: Vec<Marker>,
    }
}

impl Marker {
    /// Arrow shape.
    pub const ARROW: i32 = 0;
    /// Box shape.
    pub const CUBE: i32 = 1;
    /// Sphere shape.
    pub const SPHERE: i32 = 2;
    /// Cylinder shape.
    pub const CYLINDER: i32 = 3;
    /// Line strip.
    pub const LINE_STRIP: i32 = 4;
    /// Line list.
    pub const LINE_LIST: i32 = 5;
    /// Boxes at `points`.
    pub const CUBE_LIST: i32 = 6;
    /// Spheres at `points`.
    pub const SPHERE_LIST: i32 = 7;
    /// Points.
    pub const POINTS: i32 = 8;
    /// Text facing the viewer.
    pub const TEXT_VIEW_FACING: i32 = 9;
    /// Mesh.
    pub const MESH_RESOURCE: i32 = 10;
    /// Triangles.
    pub const TRIANGLE_LIST: i32 = 11;
    /// Arrow strip.
    pub const ARROW_STRIP: i32 = 12;
    /// Add or modify the marker.
    pub const ADD: i32 = 0;
    /// Delete the marker.
    pub const DELETE: i32 = 2;
    /// Delete every marker of this display.
    pub const DELETEALL: i32 = 3;
}
