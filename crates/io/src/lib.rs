//! Input and output for semcell: image files, intrinsics files, RGB-D dataset readers
//! (TUM, 3DMatch/7-Scenes, Redwood, slambook), PLY and PCD point clouds, atomic writes,
//! and where to find the shared real data and models used by tests and benchmarks.
//!
//! - Images: [`read_color`] (8-bit RGB from PNG/JPEG), [`read_depth`] (raw 16-bit from
//!   PNG or PGM; 8-bit depth is an error), [`read_labels`], and PNG writers.
//! - Intrinsics: [`read_intrinsics`] (Open3D JSON, plain JSON, 3x3 text) and
//!   [`IntrinsicsSource`] for "a file, four numbers or known values".
//! - Datasets: [`Dataset`] detects the [`Layout`], lists frames with their poses
//!   (`world_from_camera`) and loads each [`semcell_core::RgbdFrame`] lazily with
//!   [`Dataset::frame`]; [`read_rgbd_frame`] loads one frame from explicit files.
//! - Point clouds: [`write_cloud`] / [`read_cloud`] pick PLY or PCD by extension
//!   ([`write_ply`], [`write_pcd`], binary or ASCII, with colour and `label`);
//!   [`write_cloud_to`] writes the same bytes to any `std::io::Write`.
//! - rosbag2 MCAP: [`rosbag::BagFrames`] reads posed RGB-D frames from a bag (topics,
//!   pairing by stamp, pose from tf or `PoseStamped`), [`rosbag::BagWriter`] records one.
//! - Writes go through [`atomic_write`]: a temporary file in the same directory,
//!   renamed into place, so no reader ever sees half a file; [`atomic_dir`] does the
//!   same for a whole folder.
//!
//! Every error is an [`IoError`] naming the file and the problem.
//!
//! ```
//! use semcell_io::{Dataset, IntrinsicsSource};
//! # let dir = tempfile::tempdir().unwrap();
//! # std::fs::create_dir_all(dir.path().join("rgb")).unwrap();
//! # std::fs::create_dir_all(dir.path().join("depth")).unwrap();
//! # let c = semcell_core::Image::filled(4, 3, [10u8, 20, 30]);
//! # let d = semcell_core::Image::filled(4, 3, 5000u16);
//! # semcell_io::write_color_png(dir.path().join("rgb/1.0.png"), &c).unwrap();
//! # semcell_io::write_depth_png(dir.path().join("depth/1.01.png"), &d).unwrap();
//! # std::fs::write(dir.path().join("rgb.txt"), "1.0 rgb/1.0.png\n").unwrap();
//! # std::fs::write(dir.path().join("depth.txt"), "1.01 depth/1.01.png\n").unwrap();
//! // A TUM-layout folder: rgb.txt + depth.txt (no groundtruth, so no poses).
//! let options = semcell_io::DatasetOptions {
//!     intrinsics: Some(IntrinsicsSource::parse_arg("500,500,1.5,1")),
//!     ..Default::default()
//! };
//! let ds = Dataset::open_with(dir.path(), &options).unwrap();
//! assert_eq!((ds.layout().name(), ds.len()), ("tum", 1));
//! let frame = ds.frame(0).unwrap();
//! assert_eq!(frame.depth_m(0, 0), Some(1.0)); // 5000 units per metre in TUM
//! assert_eq!(frame.color.get(3, 2), [10, 20, 30]);
//! ```

mod atomic;
mod cloud_file;
pub mod coco;
pub mod dataset;
mod error;
mod images;
mod intrinsics;
pub mod labels;
mod pcd;
mod pgm;
mod ply;
pub mod rosbag;
mod scalar;
pub mod shared;
mod text;

pub use atomic::{atomic_dir, atomic_dir_current, atomic_write};
pub use cloud_file::{read_cloud, write_cloud, write_cloud_to, CloudFormat, CloudWriteOptions};
pub use dataset::{associate, read_rgbd_frame, Dataset, DatasetOptions, FrameFiles, Layout};
pub use error::{IoError, Result};
pub use images::{
    decode_color_bytes, decode_depth_bytes, image_size, read_color, read_depth, read_labels,
    write_color_png, write_depth_png, write_labels_png,
};
pub use intrinsics::{
    read_intrinsics, write_intrinsics_json, write_intrinsics_txt, IntrinsicsSource,
};
pub use pcd::{decode_pcd, read_pcd, write_pcd, write_pcd_to};
pub use ply::{decode_ply, read_ply, write_ply, write_ply_to};
pub use text::{read_pose_txt, write_pose_txt};
