//! semcell-map: The semantic 3D map: RGB-D to point cloud, voxel grid, semantic occupancy octree, OctoMap .bt/.ot files.
