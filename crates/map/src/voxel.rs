//! Voxel-grid downsampling (being written).
