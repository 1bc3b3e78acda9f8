//! Colour, depth and label images: PNG and JPEG through the `image` crate, 16-bit PGM
//! depth through [`crate::pgm`] (the `image` crate rescales PGM samples whose maxval is
//! below 65535, which would corrupt raw depth).

use std::io::BufReader;
use std::path::Path;

use image::{DynamicImage, ImageEncoder, ImageReader};
use semcell_core::{DepthImage, Image, LabelImage, RgbImage};

use crate::{atomic_write, pgm, IoError, Result};

/// Reads an 8-bit colour image (PNG, JPEG, PPM, ...; format from the content).
///
/// RGBA drops alpha and grey is replicated to RGB (both logged at debug level);
/// 16-bit or float colour is an error rather than a silent conversion.
pub fn read_color(path: impl AsRef<Path>) -> Result<RgbImage> {
    let path = path.as_ref();
    color_from(path, decode(path)?)
}

/// Decodes an 8-bit colour image held in memory (a PNG or JPEG file's bytes, e.g. a ROS
/// `CompressedImage`), with [`read_color`]'s conversions; `source` names it in errors.
pub fn decode_color_bytes(bytes: &[u8], source: &Path) -> Result<RgbImage> {
    color_from(source, decode_bytes(bytes, source)?)
}

/// Decodes raw 16-bit depth held in memory (a 16-bit single-channel PNG file's bytes);
/// `source` names it in errors.
pub fn decode_depth_bytes(bytes: &[u8], source: &Path) -> Result<DepthImage> {
    depth_from(source, decode_bytes(bytes, source)?)
}

fn color_from(path: &Path, img: DynamicImage) -> Result<RgbImage> {
    match img {
        DynamicImage::ImageRgb8(img) => {
            let (w, h) = img.dimensions();
            let data = img
                .into_raw()
                .chunks_exact(3)
                .map(|c| [c[0], c[1], c[2]])
                .collect();
            from_vec(path, w, h, data)
        }
        DynamicImage::ImageRgba8(img) => {
            tracing::debug!(path = %path.display(), "colour image is RGBA; alpha dropped");
            let (w, h) = img.dimensions();
            let data = img
                .into_raw()
                .chunks_exact(4)
                .map(|c| [c[0], c[1], c[2]])
                .collect();
            from_vec(path, w, h, data)
        }
        DynamicImage::ImageLuma8(img) => {
            tracing::debug!(path = %path.display(), "colour image is grey; replicated to RGB");
            let (w, h) = img.dimensions();
            let data = img.into_raw().into_iter().map(|g| [g, g, g]).collect();
            from_vec(path, w, h, data)
        }
        DynamicImage::ImageLumaA8(img) => {
            tracing::debug!(path = %path.display(), "colour image is grey+alpha; alpha dropped");
            let (w, h) = img.dimensions();
            let data = img
                .into_raw()
                .chunks_exact(2)
                .map(|c| [c[0], c[0], c[0]])
                .collect();
            from_vec(path, w, h, data)
        }
        other => Err(IoError::PixelFormat {
            path: path.to_path_buf(),
            what: "colour",
            expected: "8-bit RGB, RGBA or grey",
            got: describe(&other),
        }),
    }
}

/// Reads raw 16-bit depth from a single-channel 16-bit PNG or a 16-bit PGM (P5,
/// maxval > 255, big-endian samples). Values are kept as stored (no rescaling).
///
/// 8-bit depth (a common mistake: a visualisation saved instead of the data) is an
/// error, as is any multi-channel image.
pub fn read_depth(path: impl AsRef<Path>) -> Result<DepthImage> {
    let path = path.as_ref();
    if pgm::is_pnm(path)? {
        return pgm::read_depth_pgm(path);
    }
    depth_from(path, decode(path)?)
}

fn depth_from(path: &Path, img: DynamicImage) -> Result<DepthImage> {
    match img {
        DynamicImage::ImageLuma16(img) => {
            let (w, h) = img.dimensions();
            from_vec(path, w, h, img.into_raw())
        }
        other => Err(IoError::DepthFormat {
            path: path.to_path_buf(),
            got: describe(&other),
        }),
    }
}

/// Reads a label image: class ids ([`semcell_core::ClassTable`]) as 16-bit or 8-bit
/// single-channel PNG; 0 is unlabelled.
pub fn read_labels(path: impl AsRef<Path>) -> Result<LabelImage> {
    let path = path.as_ref();
    match decode(path)? {
        DynamicImage::ImageLuma16(img) => {
            let (w, h) = img.dimensions();
            from_vec(path, w, h, img.into_raw())
        }
        DynamicImage::ImageLuma8(img) => {
            let (w, h) = img.dimensions();
            let data = img.into_raw().into_iter().map(u16::from).collect();
            from_vec(path, w, h, data)
        }
        other => Err(IoError::PixelFormat {
            path: path.to_path_buf(),
            what: "label image",
            expected: "single-channel 8- or 16-bit class ids",
            got: describe(&other),
        }),
    }
}

/// The `(width, height)` of an image file, reading only its header.
pub fn image_size(path: impl AsRef<Path>) -> Result<(u32, u32)> {
    let path = path.as_ref();
    if pgm::is_pnm(path)? {
        return pgm::pnm_size(path);
    }
    reader(path)?
        .into_dimensions()
        .map_err(|e| decode_error(path, e))
}

/// Writes an 8-bit RGB PNG (atomically).
pub fn write_color_png(path: impl AsRef<Path>, img: &RgbImage) -> Result<()> {
    let bytes: Vec<u8> = img.pixels().iter().flatten().copied().collect();
    write_png(
        path.as_ref(),
        &bytes,
        img.size(),
        image::ExtendedColorType::Rgb8,
    )
}

/// Writes raw depth as a 16-bit grey PNG (atomically).
pub fn write_depth_png(path: impl AsRef<Path>, img: &DepthImage) -> Result<()> {
    write_u16_png(path.as_ref(), img)
}

/// Writes a label image as a 16-bit grey PNG (atomically).
pub fn write_labels_png(path: impl AsRef<Path>, img: &LabelImage) -> Result<()> {
    write_u16_png(path.as_ref(), img)
}

fn write_u16_png(path: &Path, img: &Image<u16>) -> Result<()> {
    // PngEncoder takes 16-bit samples in native byte order and writes big-endian.
    let bytes: Vec<u8> = img.pixels().iter().flat_map(|v| v.to_ne_bytes()).collect();
    write_png(path, &bytes, img.size(), image::ExtendedColorType::L16)
}

fn write_png(
    path: &Path,
    bytes: &[u8],
    (w, h): (u32, u32),
    color: image::ExtendedColorType,
) -> Result<()> {
    atomic_write(path, |out| {
        image::codecs::png::PngEncoder::new(out)
            .write_image(bytes, w, h, color)
            .map_err(std::io::Error::other)
    })
}

fn reader(path: &Path) -> Result<ImageReader<BufReader<std::fs::File>>> {
    ImageReader::open(path)
        .map_err(|e| IoError::os(path, e))?
        .with_guessed_format()
        .map_err(|e| IoError::os(path, e))
}

fn decode(path: &Path) -> Result<DynamicImage> {
    reader(path)?.decode().map_err(|e| decode_error(path, e))
}

fn decode_bytes(bytes: &[u8], source: &Path) -> Result<DynamicImage> {
    ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| IoError::os(source, e))?
        .decode()
        .map_err(|e| decode_error(source, e))
}

fn decode_error(path: &Path, e: image::ImageError) -> IoError {
    match e {
        image::ImageError::IoError(source) => IoError::os(path, source),
        other => IoError::Decode {
            path: path.to_path_buf(),
            message: other.to_string(),
        },
    }
}

fn from_vec<T: Copy>(path: &Path, w: u32, h: u32, data: Vec<T>) -> Result<Image<T>> {
    Image::from_vec(w, h, data).map_err(|e| IoError::invalid(path, e.to_string()))
}

/// A short description of an image's pixel format for error messages.
fn describe(img: &DynamicImage) -> String {
    use image::ColorType::*;
    match img.color() {
        L8 => "8-bit grey".into(),
        La8 => "8-bit grey+alpha".into(),
        Rgb8 => "8-bit RGB".into(),
        Rgba8 => "8-bit RGBA".into(),
        L16 => "16-bit grey".into(),
        La16 => "16-bit grey+alpha".into(),
        Rgb16 => "16-bit RGB".into(),
        Rgba16 => "16-bit RGBA".into(),
        Rgb32F => "32-bit float RGB".into(),
        Rgba32F => "32-bit float RGBA".into(),
        other => format!("{other:?}"),
    }
}
