//! Palette label PNGs as Pascal VOC writes them: the palette index of a pixel is its
//! class (or object) id, the colours are VOC's colour map, 255 is "ignore".

use std::io::BufReader;
use std::path::Path;

use semcell_core::LabelImage;

use crate::{IoError, Result};

/// Reads a label PNG: a palette image's indices (not its colours), or the values of an
/// 8- or 16-bit greyscale image. Colour and alpha images are errors.
pub fn read_label_png(path: &Path) -> Result<LabelImage> {
    let fail = |reason: String| IoError::invalid(path, reason);
    let file = std::fs::File::open(path).map_err(|e| IoError::os(path, e))?;
    let mut decoder = png::Decoder::new(BufReader::new(file));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder
        .read_info()
        .map_err(|e| fail(format!("not a readable PNG: {e}")))?;
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| fail("image too large".into()))?;
    let mut buf = vec![0u8; size];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| fail(format!("cannot decode: {e}")))?;
    let (w, h) = (info.width as usize, info.height as usize);
    use png::{BitDepth, ColorType};
    let data: Vec<u16> = match (info.color_type, info.bit_depth) {
        (ColorType::Indexed | ColorType::Grayscale, BitDepth::Sixteen) => (0..h)
            .flat_map(|y| {
                let row = &buf[y * info.line_size..];
                (0..w).map(move |x| u16::from_be_bytes([row[2 * x], row[2 * x + 1]]))
            })
            .collect(),
        (ColorType::Indexed | ColorType::Grayscale, depth) => {
            let bits = depth as usize;
            let per_byte = 8 / bits;
            let mask = ((1u16 << bits) - 1) as u8;
            (0..h)
                .flat_map(|y| {
                    let row = &buf[y * info.line_size..];
                    (0..w).map(move |x| {
                        let byte = row[x / per_byte];
                        let shift = 8 - bits * (x % per_byte + 1);
                        ((byte >> shift) & mask) as u16
                    })
                })
                .collect()
        }
        (other, depth) => {
            return Err(fail(format!(
                "{other:?} {depth:?}-bit PNG; label images must be palette-indexed or single-channel 8/16-bit"
            )))
        }
    };
    LabelImage::from_vec(info.width, info.height, data).map_err(|e| fail(e.to_string()))
}

/// The PASCAL VOC colour map: label `i`'s colour from the bits of `i` (VOC's
/// `labelcolormap`), so label 1 is (128, 0, 0) and the ignore label 255 (224, 224, 192).
pub fn voc_palette() -> [[u8; 3]; 256] {
    let mut pal = [[0u8; 3]; 256];
    for (i, c) in pal.iter_mut().enumerate() {
        let mut id = i;
        for j in 0..8 {
            for (ch, value) in c.iter_mut().enumerate() {
                *value |= (((id >> ch) & 1) as u8) << (7 - j);
            }
            id >>= 3;
        }
    }
    pal
}

/// Writes `labels` as a VOC-style palette PNG (the index is the label, colours from
/// [`voc_palette`]), atomically. Labels above 255 do not fit and are an error.
pub fn write_voc_png(path: &Path, labels: &LabelImage) -> Result<()> {
    if let Some(&big) = labels.pixels().iter().find(|&&l| l > 255) {
        return Err(IoError::invalid(
            path,
            format!("label {big} does not fit a palette PNG (0..=255); write 16-bit instead"),
        ));
    }
    let indices: Vec<u8> = labels.pixels().iter().map(|&l| l as u8).collect();
    let palette: Vec<u8> = voc_palette().iter().flatten().copied().collect();
    let (w, h) = labels.size();
    crate::atomic_write(path, |f| {
        let mut enc = png::Encoder::new(f, w, h);
        enc.set_color(png::ColorType::Indexed);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_palette(palette);
        let mut writer = enc.write_header().map_err(std::io::Error::other)?;
        writer
            .write_image_data(&indices)
            .map_err(std::io::Error::other)?;
        writer.finish().map_err(std::io::Error::other)
    })
}
