//! Checks uploaded images before they reach the service: PNG signature and header
//! (size, bit depth, colour type), so a wrong file is refused with a clear message
//! without decoding it.

use crate::error::ApiError;

const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];

/// The fields of a PNG's IHDR chunk that uploads are checked against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PngHeader {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Bits per sample (1, 2, 4, 8, 16).
    pub bit_depth: u8,
    /// 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA.
    pub color_type: u8,
}

impl PngHeader {
    /// Reads the header of a PNG file's bytes; `field` names the upload in errors.
    pub fn parse(bytes: &[u8], field: &str) -> Result<Self, ApiError> {
        let bad = |message: String| ApiError::InvalidField {
            field: field.to_string(),
            message,
        };
        if bytes.len() < 33 || bytes[..8] != SIGNATURE {
            return Err(bad(format!(
                "not a PNG file ({} bytes, no PNG signature)",
                bytes.len()
            )));
        }
        if &bytes[12..16] != b"IHDR" {
            return Err(bad("PNG without an IHDR header chunk".into()));
        }
        let be =
            |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        let header = Self {
            width: be(16),
            height: be(20),
            bit_depth: bytes[24],
            color_type: bytes[25],
        };
        if header.width == 0 || header.height == 0 {
            return Err(bad(format!(
                "PNG of {}x{} pixels",
                header.width, header.height
            )));
        }
        Ok(header)
    }

    /// A readable name of the pixel format, e.g. `"8-bit RGB"`.
    pub fn format_name(&self) -> String {
        let kind = match self.color_type {
            0 => "grey",
            2 => "RGB",
            3 => "palette",
            4 => "grey+alpha",
            6 => "RGBA",
            _ => "unknown colour type",
        };
        format!("{}-bit {kind}", self.bit_depth)
    }
}

/// Checks an uploaded colour/depth pair: colour 8-bit grey, RGB or RGBA; depth 16-bit
/// grey; same size. Returns `(width, height)`.
pub fn check_rgbd_pair(color: &[u8], depth: &[u8]) -> Result<(u32, u32), ApiError> {
    let c = PngHeader::parse(color, "color")?;
    let d = PngHeader::parse(depth, "depth")?;
    if c.bit_depth != 8 || ![0, 2, 6].contains(&c.color_type) {
        return Err(ApiError::InvalidField {
            field: "color".into(),
            message: format!("expected an 8-bit RGB PNG, got {}", c.format_name()),
        });
    }
    if d.bit_depth != 16 || d.color_type != 0 {
        return Err(ApiError::InvalidField {
            field: "depth".into(),
            message: format!("expected a 16-bit greyscale PNG, got {}", d.format_name()),
        });
    }
    if (c.width, c.height) != (d.width, d.height) {
        return Err(ApiError::InvalidField {
            field: "depth".into(),
            message: format!(
                "depth is {}x{} but colour is {}x{}",
                d.width, d.height, c.width, c.height
            ),
        });
    }
    Ok((c.width, c.height))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(w: u32, h: u32, bit_depth: u8, color_type: u8) -> Vec<u8> {
        let mut v = SIGNATURE.to_vec();
        v.extend_from_slice(&13u32.to_be_bytes());
        v.extend_from_slice(b"IHDR");
        v.extend_from_slice(&w.to_be_bytes());
        v.extend_from_slice(&h.to_be_bytes());
        v.extend_from_slice(&[bit_depth, color_type, 0, 0, 0, 0, 0, 0, 0]);
        v
    }

    #[test]
    fn accepts_rgb_and_depth16_of_equal_size() {
        assert_eq!(
            check_rgbd_pair(&png(4, 3, 8, 2), &png(4, 3, 16, 0)).unwrap(),
            (4, 3)
        );
    }

    #[test]
    fn refuses_wrong_formats_with_field_names() {
        let e = check_rgbd_pair(&png(4, 3, 8, 2), &png(4, 3, 8, 0)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid depth: expected a 16-bit greyscale PNG, got 8-bit grey"
        );
        let e = check_rgbd_pair(&png(4, 3, 8, 2), &png(5, 3, 16, 0)).unwrap_err();
        assert!(
            e.to_string().contains("depth is 5x3 but colour is 4x3"),
            "{e}"
        );
        let e = check_rgbd_pair(b"GIF89a..............................", &png(4, 3, 16, 0))
            .unwrap_err();
        assert!(e.to_string().starts_with("invalid color: not a PNG"), "{e}");
    }
}
