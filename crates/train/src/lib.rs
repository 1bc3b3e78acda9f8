//! Fine-tuning a detector's head on a CPU, in candle, and exporting it as a normal
//! semcell model (issue 11, items 4-5).
//!
//! The recipe (`semcell train detector`): the base YOLOX network is frozen and cut
//! before its last 1x1 predictions ([`head_graph`]); its features are computed once per
//! training image and augmented copy ([`augment`], [`features`]) through
//! semcell-perception's backend; a new head ([`head`]: reg and obj from the base,
//! a fresh cls for the new classes) is trained with SimOTA assignment ([`assign`]),
//! YOLOX's loss ([`loss`]) and AdamW ([`optim`]), validated each epoch with
//! semcell-metrics' COCO evaluator ([`validate`]), checkpointed ([`checkpoint`]),
//! plotted ([`curves`]), and exported to ONNX + spec + labels ([`export`]).
//!
//! ```
//! use semcell_train::optim::rate;
//! // Warm-up reaches the peak rate, the cosine ends at a twentieth of it.
//! assert_eq!(rate(2e-3, 9, 100, 10), 2e-3);
//! assert!((rate(2e-3, 100, 100, 10) - 1e-4).abs() < 1e-12);
//! ```

pub mod assign;
pub mod augment;
pub mod bias_silu;
pub mod branch_graph;
pub mod branch_vars;
pub mod checkpoint;
pub mod config;
mod cpu_op;
pub mod curves;
pub mod data;
pub mod dwconv;
mod error;
pub mod export;
pub mod features;
pub mod head;
pub mod head_graph;
pub mod loss;
pub mod optim;
mod request;
pub mod segmenter;
pub mod trainer;
pub mod validate;

pub use config::{Depth, TrainConfig};
pub use error::{Result, TrainError};
pub use segmenter::{train_segmenter, SegmenterOutcome, SegmenterRequest};
pub use trainer::{train_detector, KillAt, Progress, Quiet, TrainOutcome, TrainRequest};
