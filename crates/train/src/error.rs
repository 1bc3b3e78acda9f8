//! The crate's one error type.

use std::path::PathBuf;

/// Why training or export failed. Every variant names the file it is about.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrainError {
    /// The base model has no head of the kind trained (a YOLOX detector's, a
    /// segmenter's last 1x1 convolution) where one is expected.
    #[error("{path}: no head to train found: {reason}")]
    NoHead {
        /// The base model file.
        path: PathBuf,
        /// What was missing.
        reason: String,
    },
    /// The training or validation data cannot be used.
    #[error("{path}: {reason}")]
    Data {
        /// The file or folder at fault.
        path: PathBuf,
        /// The problem.
        reason: String,
    },
    /// A checkpoint cannot be read or does not fit this run.
    #[error("{path}: {reason}")]
    Checkpoint {
        /// The checkpoint file.
        path: PathBuf,
        /// The problem.
        reason: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A perception error (loading or running the base network, an image).
    #[error(transparent)]
    Perception(#[from] semcell_perception::PerceptionError),
    /// An evaluation error.
    #[error(transparent)]
    Eval(#[from] semcell_metrics::EvalError),
    /// A semcell-io error (dataset, image, atomic write).
    #[error(transparent)]
    SemcellIo(#[from] semcell_io::IoError),
    /// A COCO file could not be written.
    #[error(transparent)]
    Coco(#[from] semcell_io::coco::CocoError),
    /// candle failed (a shape bug: the inputs are checked before they reach it).
    #[error("candle: {0}")]
    Candle(#[from] candle_core::Error),
}

impl TrainError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    /// True when the error is the user's input (a bad file, a model without a head),
    /// not a failure of the program: the CLI's exit code 2.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Self::NoHead { .. } | Self::Data { .. } | Self::Checkpoint { .. } => true,
            Self::Perception(e) => e.is_bad_input(),
            Self::SemcellIo(_) | Self::Eval(_) | Self::Coco(_) => true,
            Self::Io { .. } | Self::Candle(_) => false,
        }
    }
}

/// The crate's result type.
pub type Result<T, E = TrainError> = std::result::Result<T, E>;
