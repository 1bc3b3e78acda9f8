//! `sensor_msgs`: images, camera calibration and point clouds.

use crate::message::ros_message;
use crate::types::std_msgs::Header;

ros_message! {
    /// An uncompressed image; `encoding` names the pixel layout (`rgb8`, `bgr8`, `16UC1`,
    /// `32FC1`, ...), rows are `step` bytes apart.
    pub struct Image = "sensor_msgs/msg/Image" {
        /// Stamp and optical frame.
        pub header: Header,
        /// Rows.
        pub height: u32,
        /// Columns.
        pub width: u32,
        /// Pixel encoding (`sensor_msgs/image_encodings.hpp` names).
        pub encoding: String,
        /// 1 when multi-byte pixels are big endian.
        pub is_bigendian: u8,
        /// Bytes per row.
        pub step: u32,
        /// `step * height` bytes.
        pub data: Vec<u8>,
    }

    /// A compressed image (`format` is `jpeg`, `png`, or `"<encoding>; <codec> compressed ..."`).
    pub struct CompressedImage = "sensor_msgs/msg/CompressedImage" {
        /// Stamp and optical frame.
        pub header: Header,
        /// Codec description.
        pub format: String,
        /// The compressed file bytes.
        pub data: Vec<u8>,
    }

    /// A sub-window of the image (all zero: the full image).
    pub struct RegionOfInterest = "sensor_msgs/msg/RegionOfInterest" {
        /// Left column.
        pub x_offset: u32,
        /// Top row.
        pub y_offset: u32,
        /// Rows.
        pub height: u32,
        /// Columns.
        pub width: u32,
        /// True when the window should be rectified.
        pub do_rectify: bool,
    }

    /// Calibration of a pinhole camera: `k` is the row-major 3x3 intrinsic matrix
    /// (`fx 0 cx; 0 fy cy; 0 0 1`), pixels.
    pub struct CameraInfo = "sensor_msgs/msg/CameraInfo" {
        /// Stamp and optical frame.
        pub header: Header,
        /// Rows of the calibrated image.
        pub height: u32,
        /// Columns of the calibrated image.
        pub width: u32,
        /// `plumb_bob`, `rational_polynomial`, `equidistant`...
        pub distortion_model: String,
        /// Distortion coefficients.
        pub d: Vec<f64>,
        /// Intrinsic matrix, row-major.
        pub k: [f64; 9],
        /// Rectification rotation, row-major.
        pub r: [f64; 9],
        /// Projection matrix (3x4), row-major.
        pub p: [f64; 12],
        /// Horizontal binning.
        pub binning_x: u32,
        /// Vertical binning.
        pub binning_y: u32,
        /// Region of interest.
        pub roi: RegionOfInterest,
    }

    /// One field of a [`PointCloud2`] point (`datatype` is one of the `PointField`
    /// constants, e.g. [`PointField::FLOAT32`]).
    pub struct PointField = "sensor_msgs/msg/PointField" {
        /// Name (`x`, `rgb`, `label`).
        pub name: String,
        /// Byte offset in the point.
        pub offset: u32,
        /// Element type.
        pub datatype: u8,
        /// Elements.
        pub count: u32,
    }

    /// A cloud of points, each `point_step` bytes laid out as `fields` says.
    pub struct PointCloud2 = "sensor_msgs/msg/PointCloud2" {
        /// Stamp and frame of the points.
        pub header: Header,
        /// Rows (1 for an unordered cloud).
        pub height: u32,
        /// Points per row.
        pub width: u32,
        /// Layout of one point.
        pub fields: Vec<PointField>,
        /// True when multi-byte values are big endian.
        pub is_bigendian: bool,
        /// Bytes per point.
        pub point_step: u32,
        /// Bytes per row.
        pub row_step: u32,
        /// `row_step * height` bytes.
        pub data: Vec<u8>,
        /// True when no point is invalid (NaN).
        pub is_dense: bool,
    }
}

impl PointField {
    /// `int8`.
    pub const INT8: u8 = 1;
    /// `uint8`.
    pub const UINT8: u8 = 2;
    /// `int16`.
    pub const INT16: u8 = 3;
    /// `uint16`.
    pub const UINT16: u8 = 4;
    /// `int32`.
    pub const INT32: u8 = 5;
    /// `uint32`.
    pub const UINT32: u8 = 6;
    /// `float32`.
    pub const FLOAT32: u8 = 7;
    /// `float64`.
    pub const FLOAT64: u8 = 8;
}
