//! Input and output for semcell: image files, intrinsics JSON, RGB-D dataset readers
//! (TUM, 3DMatch/7-Scenes, Redwood), PLY and PCD, atomic writes, and where to find the
//! shared real data and models used by tests and benchmarks.

pub mod coco;
pub mod shared;
