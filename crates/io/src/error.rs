use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong reading or writing semcell's files.
///
/// Every variant names the file it is about, so a message such as
/// `".../depth/1.png: depth must be 16-bit single-channel, got 8-bit grey"` is enough to
/// fix the input without a debugger.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum IoError {
    /// The operating system refused to read, write or rename the file.
    #[error("{path}: {source}")]
    Os {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The file is not a decodable image.
    #[error("{path}: cannot decode image: {message}")]
    Decode {
        /// The file.
        path: PathBuf,
        /// The decoder's message.
        message: String,
    },
    /// A depth image that is not 16-bit single-channel (8-bit depth is the usual case).
    #[error("{path}: depth must be 16-bit single-channel (PNG or PGM), got {got}")]
    DepthFormat {
        /// The file.
        path: PathBuf,
        /// The format found, e.g. "8-bit grey".
        got: String,
    },
    /// A colour or label image in a format we do not accept (16-bit colour, float).
    #[error("{path}: {what} must be {expected}, got {got}")]
    PixelFormat {
        /// The file.
        path: PathBuf,
        /// "colour" or "label image".
        what: &'static str,
        /// What is accepted.
        expected: &'static str,
        /// The format found.
        got: String,
    },
    /// Two things that must have the same size do not.
    #[error("{path}: {what} is {width}x{height}, but {other} is {other_width}x{other_height}")]
    SizeMismatch {
        /// The file whose size is wrong.
        path: PathBuf,
        /// What that file holds ("depth", "label image", "intrinsics").
        what: &'static str,
        /// Its width.
        width: u32,
        /// Its height.
        height: u32,
        /// What it was compared with, naming the other file.
        other: String,
        /// The other width.
        other_width: u32,
        /// The other height.
        other_height: u32,
    },
    /// A line of a text file that does not parse (line numbers start at 1).
    #[error("{path}:{line}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong with the line.
        message: String,
    },
    /// A file whose content is wrong as a whole (bad JSON, bad header, missing key).
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A frame of a dataset with a pose file has no pose.
    #[error("{path}: no pose for frame {frame:?} ({reason})")]
    MissingPose {
        /// The pose file (or where it was expected).
        path: PathBuf,
        /// The frame's name.
        frame: String,
        /// Why, e.g. "no groundtruth row within 0.02 s of 1305031453.3597".
        reason: String,
    },
    /// A directory that is not an RGB-D dataset of a known layout.
    #[error("{path}: {message}")]
    Dataset {
        /// The directory.
        path: PathBuf,
        /// What was looked for and not found, or what is ambiguous.
        message: String,
    },
    /// A frame index past the end of a dataset.
    #[error("{path}: frame {index} requested, but the dataset has {len} frames")]
    FrameIndex {
        /// The dataset directory.
        path: PathBuf,
        /// The index asked for.
        index: usize,
        /// Number of frames.
        len: usize,
    },
}

impl IoError {
    /// Wraps an operating-system error with the file it concerns.
    pub fn os(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Os {
            path: path.into(),
            source,
        }
    }

    /// An [`IoError::Invalid`] for `path`.
    pub fn invalid(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Self::Invalid {
            path: path.into(),
            message: message.into(),
        }
    }

    /// An [`IoError::Parse`] for line `line` (1-based) of `path`.
    pub fn parse(path: impl Into<PathBuf>, line: usize, message: impl Into<String>) -> Self {
        Self::Parse {
            path: path.into(),
            line,
            message: message.into(),
        }
    }
}

/// Result with [`IoError`].
pub type Result<T, E = IoError> = std::result::Result<T, E>;
