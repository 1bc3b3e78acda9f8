use thiserror::Error;

/// Errors from constructing core types with inconsistent data.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum CoreError {
    /// Pixel buffer length does not equal `width * height`.
    #[error("image of {width}x{height} needs {expected} pixels, got {got}")]
    PixelCount {
        /// Image width in pixels.
        width: u32,
        /// Image height in pixels.
        height: u32,
        /// `width * height`.
        expected: usize,
        /// Length of the buffer given.
        got: usize,
    },
    /// Two images (or an image and the intrinsics) that must agree in size do not.
    #[error("{what}: sizes disagree, {a_width}x{a_height} vs {b_width}x{b_height}")]
    SizeMismatch {
        /// What was being compared, e.g. "colour vs depth".
        what: String,
        /// First width.
        a_width: u32,
        /// First height.
        a_height: u32,
        /// Second width.
        b_width: u32,
        /// Second height.
        b_height: u32,
    },
    /// A value outside its valid range.
    #[error("invalid {what}: {value}")]
    InvalidValue {
        /// Name of the parameter.
        what: String,
        /// The offending value, formatted.
        value: String,
    },
}
