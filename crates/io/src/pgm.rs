//! 16-bit binary PGM (P5) depth, as the slambook datasets store it.
//!
//! Netpbm: magic `P5`, whitespace-separated width, height and maxval (with `#` comments
//! allowed between them), one whitespace byte, then samples; with maxval > 255 each
//! sample is two bytes, most significant first. Samples are returned as stored.

use std::io::Read;
use std::path::Path;

use semcell_core::DepthImage;

use crate::{IoError, Result};

/// True when the file starts with a binary or ASCII netpbm magic number (`P1`-`P6`).
pub(crate) fn is_pnm(path: &Path) -> Result<bool> {
    let mut magic = [0u8; 2];
    let mut f = std::fs::File::open(path).map_err(|e| IoError::os(path, e))?;
    let n = f.read(&mut magic).map_err(|e| IoError::os(path, e))?;
    Ok(n == 2 && magic[0] == b'P' && (b'1'..=b'6').contains(&magic[1]))
}

/// Width and height from a netpbm header.
pub(crate) fn pnm_size(path: &Path) -> Result<(u32, u32)> {
    let bytes = std::fs::read(path).map_err(|e| IoError::os(path, e))?;
    let h = header(path, &bytes)?;
    Ok((h.width, h.height))
}

/// Reads a 16-bit P5 PGM as raw depth.
pub(crate) fn read_depth_pgm(path: &Path) -> Result<DepthImage> {
    let bytes = std::fs::read(path).map_err(|e| IoError::os(path, e))?;
    let h = header(path, &bytes)?;
    if &bytes[..2] != b"P5" {
        return Err(IoError::DepthFormat {
            path: path.to_path_buf(),
            got: format!(
                "netpbm {} (only binary P5 greymaps hold depth)",
                magic(&bytes)
            ),
        });
    }
    if h.maxval <= 255 {
        return Err(IoError::DepthFormat {
            path: path.to_path_buf(),
            got: format!("8-bit PGM (maxval {})", h.maxval),
        });
    }
    let n = h.width as usize * h.height as usize;
    let body = &bytes[h.data_offset..];
    if body.len() < 2 * n {
        return Err(IoError::invalid(
            path,
            format!(
                "PGM {}x{} needs {} bytes of samples, file has {}",
                h.width,
                h.height,
                2 * n,
                body.len()
            ),
        ));
    }
    let data = body[..2 * n]
        .chunks_exact(2)
        .map(|c| u16::from_be_bytes([c[0], c[1]]))
        .collect();
    DepthImage::from_vec(h.width, h.height, data).map_err(|e| IoError::invalid(path, e.to_string()))
}

struct Header {
    width: u32,
    height: u32,
    maxval: u32,
    data_offset: usize,
}

fn magic(bytes: &[u8]) -> String {
    String::from_utf8_lossy(&bytes[..2.min(bytes.len())]).into_owned()
}

fn header(path: &Path, bytes: &[u8]) -> Result<Header> {
    let mut pos = 2;
    let mut fields = [0u32; 3];
    let names = ["width", "height", "maxval"];
    for (field, name) in fields.iter_mut().zip(names) {
        // Skip whitespace and comments.
        loop {
            match bytes.get(pos) {
                Some(b) if b.is_ascii_whitespace() => pos += 1,
                Some(b'#') => {
                    while bytes.get(pos).is_some_and(|&b| b != b'\n') {
                        pos += 1;
                    }
                }
                _ => break,
            }
        }
        let start = pos;
        while bytes.get(pos).is_some_and(u8::is_ascii_digit) {
            pos += 1;
        }
        let text = std::str::from_utf8(&bytes[start..pos]).unwrap_or("");
        *field = text.parse().map_err(|_| {
            IoError::invalid(path, format!("netpbm header: cannot read the {name}"))
        })?;
    }
    // Exactly one whitespace byte separates the header from the samples.
    if !bytes.get(pos).is_some_and(u8::is_ascii_whitespace) {
        return Err(IoError::invalid(
            path,
            "netpbm header: no whitespace after maxval",
        ));
    }
    let [width, height, maxval] = fields;
    if width == 0 || height == 0 || maxval == 0 || maxval > 65535 {
        return Err(IoError::invalid(
            path,
            format!("netpbm header: invalid size {width}x{height} or maxval {maxval}"),
        ));
    }
    Ok(Header {
        width,
        height,
        maxval,
        data_offset: pos + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_big_endian_samples_with_comment() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("d.pgm");
        let mut bytes = b"P5\n# depth\n2 1\n4095\n".to_vec();
        bytes.extend_from_slice(&[0x01, 0x02, 0x0f, 0xff]);
        std::fs::write(&p, bytes).unwrap();
        let d = read_depth_pgm(&p).unwrap();
        // Raw values, not rescaled to 65535 as a generic decoder would.
        assert_eq!(d.pixels(), &[0x0102, 0x0fff]);
        assert_eq!(pnm_size(&p).unwrap(), (2, 1));
    }

    #[test]
    fn eight_bit_pgm_is_rejected() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("d.pgm");
        std::fs::write(&p, b"P5 2 1 255\n\x01\x02").unwrap();
        let err = read_depth_pgm(&p).unwrap_err().to_string();
        assert!(err.contains("8-bit PGM"), "{err}");
    }

    #[test]
    fn truncated_pgm_is_rejected() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("d.pgm");
        std::fs::write(&p, b"P5 2 2 65535\n\x01\x02").unwrap();
        let err = read_depth_pgm(&p).unwrap_err().to_string();
        assert!(err.contains("needs 8 bytes"), "{err}");
    }
}
