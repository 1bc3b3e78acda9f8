//! The error type of the perception crate.

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong loading a model, running it or decoding its outputs.
/// Variants that concern a file carry its path, so the message names it.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum PerceptionError {
    /// A Darknet `.cfg` or `.weights` file is malformed or does not fit (`import-darknet`).
    #[error(transparent)]
    Darknet(#[from] semcell_onnx::darknet::DarknetError),
    /// A file could not be read or written.
    #[error("{path:?}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A model spec (TOML) is malformed or has an unknown key.
    #[error("model spec {path:?}: {message}")]
    Spec {
        /// The spec file.
        path: PathBuf,
        /// What is wrong, as reported by the TOML parser or the validation.
        message: String,
    },
    /// No spec of that name in any models directory.
    #[error("no model spec {name:?} in {searched:?} (see `semcell models list`)")]
    UnknownModel {
        /// The name asked for.
        name: String,
        /// The directories searched, in order.
        searched: Vec<PathBuf>,
    },
    /// The model file named by a spec does not exist.
    #[error("model file {path:?} (spec {spec:?}) not found{hint}")]
    MissingModelFile {
        /// Where the model file was looked for (first candidate).
        path: PathBuf,
        /// The spec naming it.
        spec: PathBuf,
        /// How to obtain it, e.g. " (run `semcell models fetch yolov12n`)".
        hint: String,
    },
    /// The file is not an ONNX model, or the runtime could not parse it.
    #[error("{path:?} is not a usable ONNX model: {reason}")]
    NotOnnx {
        /// The model file.
        path: PathBuf,
        /// Why, e.g. the parser's message.
        reason: String,
    },
    /// The model's input does not have the rank the spec's layout needs.
    #[error(
        "model {path:?}: input {input:?} has rank {got} ({shape}), the spec needs rank {expected}"
    )]
    InputRank {
        /// The model file.
        path: PathBuf,
        /// The input's name.
        input: String,
        /// The rank the spec's layout implies (4 for NCHW/NHWC).
        expected: usize,
        /// The model's input rank.
        got: usize,
        /// The model's input shape, formatted.
        shape: String,
    },
    /// The model's input shape disagrees with the spec (size, channels, or name).
    #[error("model {path:?}: input {input:?} is {got}, the spec says {expected}")]
    InputMismatch {
        /// The model file.
        path: PathBuf,
        /// The input's name.
        input: String,
        /// What the spec implies.
        expected: String,
        /// What the model declares.
        got: String,
    },
    /// The spec names an output that the model does not have.
    #[error("model {path:?} has no output {name:?}; it has {available:?}")]
    MissingOutput {
        /// The model file.
        path: PathBuf,
        /// The output the spec names.
        name: String,
        /// The model's outputs.
        available: Vec<String>,
    },
    /// The model's outputs do not have the shapes the decoder expects.
    #[error("model {path:?}: output {output:?} has shape {shape:?}; {expected}")]
    OutputShape {
        /// The model file.
        path: PathBuf,
        /// The output's name.
        output: String,
        /// Its shape.
        shape: Vec<usize>,
        /// What the decoder expected.
        expected: String,
    },
    /// The label file's length does not match the model's class dimension.
    #[error("label file {labels:?} has {got} labels but model {model:?} has {expected} classes")]
    LabelCount {
        /// The label file.
        labels: PathBuf,
        /// The model file.
        model: PathBuf,
        /// Classes in the model's output.
        expected: usize,
        /// Lines in the label file.
        got: usize,
    },
    /// The requested backend is not compiled in or its runtime library is missing.
    #[error("backend {backend} unavailable: {reason}")]
    BackendUnavailable {
        /// `tract` or `ort`.
        backend: String,
        /// Why, including where the library was looked for.
        reason: String,
    },
    /// The runtime failed while running the model.
    #[error("running {path:?} with {backend}: {message}")]
    Inference {
        /// The model file.
        path: PathBuf,
        /// `tract` or `ort`.
        backend: String,
        /// The runtime's message.
        message: String,
    },
    /// An input image or tensor that cannot be processed (e.g. empty).
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// Fetching a model failed (registry, checksum, archive).
    #[error("fetching {what}: {message}")]
    Fetch {
        /// What was being fetched (crate, file).
        what: String,
        /// What went wrong.
        message: String,
    },
    /// A downloaded or unpacked file does not have the recorded checksum.
    #[error("{path:?}: sha256 {got} does not match the recorded {expected}")]
    Checksum {
        /// The file checked.
        path: PathBuf,
        /// The recorded sha256 (hex).
        expected: String,
        /// The file's sha256 (hex).
        got: String,
    },
}

impl PerceptionError {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    /// True when the error is caused by the user's input (a bad file, spec or name),
    /// not by a runtime failure; the CLI maps these to exit code 2.
    pub fn is_bad_input(&self) -> bool {
        !matches!(
            self,
            Self::Inference { .. } | Self::BackendUnavailable { .. } | Self::Fetch { .. }
        )
    }
}
