//! semcell-map: the semantic 3D map.
//!
//! - [`cloud`]: RGB-D frame (plus optional label image) to a coloured, labelled point
//!   cloud, point for point as Open3D's `PointCloud.create_from_rgbd_image`;
//! - [`voxel`]: voxel-grid downsampling as Open3D's `voxel_down_sample`;
//! - the semantic occupancy octree with OctoMap semantics and its `.bt`/`.ot` files
//!   (modules added by the octree work).

pub mod cloud;
pub mod voxel;
