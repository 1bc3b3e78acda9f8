//! RGB-D to point cloud (being written).
