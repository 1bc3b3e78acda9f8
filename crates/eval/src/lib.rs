//! Evaluation for semcell, with numbers that equal the standard tools'.
//!
//! - [`coco`]: COCO detection evaluation (boxes and masks) equal to pycocotools'
//!   `COCOeval`, plus the design's tables: mAP per IoU threshold 0.05..0.95 and
//!   precision/recall per confidence threshold ([`coco::report::DetectionReport`]).
//! - [`masks`]: PA, mPA, mIoU and fwIoU (Long et al.) over label-image folders or COCO
//!   masks ([`masks::MaskReport`]).
//!
//! Every error is an [`EvalError`] naming the file and the problem.

pub mod coco;
mod error;
pub mod masks;

pub use error::EvalError;
