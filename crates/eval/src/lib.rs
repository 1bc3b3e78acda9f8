//! Evaluation for semcell, with numbers that equal the standard tools'.
//!
//! - [`coco`]: COCO detection evaluation (boxes and masks) equal to pycocotools'
//!   `COCOeval`, plus the design's tables: mAP per IoU threshold 0.05..0.95 and
//!   precision/recall per confidence threshold ([`coco::report::DetectionReport`]).
//!
//! Every error is an [`EvalError`] naming the file and the problem.

pub mod coco;
mod error;

pub use error::EvalError;
