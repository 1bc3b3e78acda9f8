//! semcell-map: the semantic 3D map.
//!
//! - [`cloud`]: RGB-D frame (plus optional label image) to a coloured, labelled point
//!   cloud, point for point as Open3D's `PointCloud.create_from_rgbd_image`;
//! - [`voxel`]: voxel-grid downsampling as Open3D's `voxel_down_sample`;
//! - [`octree`]: the occupancy octree, generic over its node payload, with OctoMap's
//!   exact semantics (keys, log-odds, clamping, pruning, ray traversal);
//! - [`semantic`]: the semantic payload (log-odds, averaged colour, label histogram)
//!   and label queries;
//! - [`integrate`]: point clouds and posed frames into an octree (ray casting like
//!   OctoMap's `insertPointCloud`, or hits only);
//! - [`octomap`]: OctoMap's `.bt` and `.ot` files, read by OctoMap's own tools.

pub mod cloud;
pub mod fusion;
pub mod integrate;
pub mod octomap;
pub mod octree;
pub mod semantic;
pub mod voxel;
