//! Darknet `.weights` files (AlexeyAB/darknet `src/parser.c`, `load_weights_upto`):
//! a header of `major`, `minor`, `revision` (int32 each), then `seen` as uint64 when
//! `major * 10 + minor >= 2` (and both are below 1000), else uint32; then float32 blobs
//! in layer order. Per `[convolutional]` layer (`load_convolutional_weights`): `filters`
//! biases, then with batch normalisation `filters` scales, rolling means and rolling
//! variances, then `filters * channels / groups * size * size` kernel weights (OIHW).

use std::path::{Path, PathBuf};

use super::DarknetError;

/// The header of a weights file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// Format major version.
    pub major: i32,
    /// Format minor version.
    pub minor: i32,
    /// Revision.
    pub revision: i32,
    /// Images seen in training.
    pub seen: u64,
}

/// Reads the float blobs of a weights file in order.
#[derive(Debug)]
pub struct WeightsReader<'a> {
    path: PathBuf,
    bytes: &'a [u8],
    offset: usize,
    /// The file's header.
    pub header: Header,
}

impl<'a> WeightsReader<'a> {
    /// Reads the header; `path` only names the file in errors.
    pub fn new(bytes: &'a [u8], path: &Path) -> Result<Self, DarknetError> {
        let err = |message: String| DarknetError::Weights {
            path: path.to_path_buf(),
            message,
        };
        let i32_at = |o: usize| -> Result<i32, DarknetError> {
            let b = bytes
                .get(o..o + 4)
                .ok_or_else(|| err(format!("truncated header: {} bytes", bytes.len())))?;
            Ok(i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        };
        let (major, minor, revision) = (i32_at(0)?, i32_at(4)?, i32_at(8)?);
        if !(0..1000).contains(&major) || !(0..1000).contains(&minor) {
            return Err(err(format!(
                "unsupported header version {major}.{minor} (transposed or not a weights file)"
            )));
        }
        let (seen, offset) = if major * 10 + minor >= 2 {
            let b = bytes
                .get(12..20)
                .ok_or_else(|| err(format!("truncated header: {} bytes", bytes.len())))?;
            (u64::from_le_bytes(b.try_into().expect("8 bytes")), 20)
        } else {
            (i32_at(12)? as u32 as u64, 16)
        };
        Ok(Self {
            path: path.to_path_buf(),
            bytes,
            offset,
            header: Header {
                major,
                minor,
                revision,
                seen,
            },
        })
    }

    /// The next `n` floats, for `what` (named in the error when the file is too short).
    pub fn take(&mut self, n: usize, what: &str) -> Result<Vec<f32>, DarknetError> {
        let end = n.checked_mul(4).and_then(|b| self.offset.checked_add(b));
        let b = end
            .and_then(|end| self.bytes.get(self.offset..end))
            .ok_or_else(|| DarknetError::Weights {
                path: self.path.clone(),
                message: format!(
                    "truncated: {what} needs {n} floats at byte {}, the file has {} bytes",
                    self.offset,
                    self.bytes.len()
                ),
            })?;
        self.offset += 4 * n;
        Ok(b.chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect())
    }

    /// Fails unless every byte was read (a weights file for another network).
    pub fn finish(self) -> Result<Header, DarknetError> {
        let left = self.bytes.len() - self.offset;
        if left != 0 {
            return Err(DarknetError::Weights {
                path: self.path,
                message: format!(
                    "wrong weight count: {left} bytes ({} floats) left after the last layer",
                    left / 4
                ),
            });
        }
        Ok(self.header)
    }
}
