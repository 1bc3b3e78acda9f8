//! The point records PLY and PCD have in common: per point its position (`f32` or
//! `f64`), then its colour and its label when the cloud has them, as one text line or
//! as little-endian bytes. The formats differ only in how a colour is stored
//! ([`ColorEncoding`]); each writes its own header.
//!
//! # Units
//! Positions in metres, as in the [`PointCloud`].

use std::io::Write;

use semcell_core::PointCloud;

use crate::CloudWriteOptions;

/// How a format stores a point's colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ColorEncoding {
    /// PLY: `red green blue` as three `uchar`s (text: three integers).
    Bytes,
    /// PCD: PCL's packed `rgb`, `r << 16 | g << 8 | b`, stored as the bits of an `f32`
    /// (text: that float in `{:e}` notation).
    PackedFloat,
}

/// PCL's packed colour: `r << 16 | g << 8 | b` with the bits stored in a float field.
pub(crate) fn pack_rgb([r, g, b]: [u8; 3]) -> u32 {
    (r as u32) << 16 | (g as u32) << 8 | b as u32
}

/// Writes the records of every point of `cloud`, in text when `options.ascii`, with
/// 64-bit positions when `options.double`; colours as `color` says and labels as four
/// bytes (PLY's `int` and PCD's `U 4` give a `u16` label the same little-endian bytes).
pub(crate) fn write_points(
    w: &mut impl Write,
    cloud: &PointCloud,
    options: &CloudWriteOptions,
    color: ColorEncoding,
) -> std::io::Result<()> {
    let fields = Fields {
        double: options.double,
        colors: cloud.has_colors(),
        labels: cloud.has_labels(),
        color,
    };
    if options.ascii {
        write_ascii(w, cloud, fields)
    } else {
        write_binary(w, cloud, fields)
    }
}

/// What each record holds.
#[derive(Clone, Copy)]
struct Fields {
    double: bool,
    colors: bool,
    labels: bool,
    color: ColorEncoding,
}

fn write_ascii(w: &mut impl Write, cloud: &PointCloud, f: Fields) -> std::io::Result<()> {
    for i in 0..cloud.len() {
        let p = cloud.positions[i];
        // `{}` prints the shortest text that parses back to the same float (also for
        // the tiny subnormal floats a packed colour with red = 0 becomes).
        if f.double {
            write!(w, "{} {} {}", p.x, p.y, p.z)?;
        } else {
            write!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
        }
        if f.colors {
            match f.color {
                ColorEncoding::Bytes => {
                    let [r, g, b] = cloud.colors[i];
                    write!(w, " {r} {g} {b}")?;
                }
                ColorEncoding::PackedFloat => {
                    write!(w, " {:e}", f32::from_bits(pack_rgb(cloud.colors[i])))?;
                }
            }
        }
        if f.labels {
            write!(w, " {}", cloud.labels[i])?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

fn write_binary(w: &mut impl Write, cloud: &PointCloud, f: Fields) -> std::io::Result<()> {
    const CHUNK: usize = 4096;
    // The longest record: three f64, a packed colour, a label.
    let mut buf = Vec::with_capacity(CHUNK * 32);
    for start in (0..cloud.len()).step_by(CHUNK) {
        buf.clear();
        for i in start..(start + CHUNK).min(cloud.len()) {
            let p = cloud.positions[i];
            if f.double {
                for v in [p.x, p.y, p.z] {
                    buf.extend_from_slice(&v.to_le_bytes());
                }
            } else {
                for v in [p.x as f32, p.y as f32, p.z as f32] {
                    buf.extend_from_slice(&v.to_le_bytes());
                }
            }
            if f.colors {
                match f.color {
                    ColorEncoding::Bytes => buf.extend_from_slice(&cloud.colors[i]),
                    ColorEncoding::PackedFloat => {
                        buf.extend_from_slice(&pack_rgb(cloud.colors[i]).to_le_bytes())
                    }
                }
            }
            if f.labels {
                buf.extend_from_slice(&u32::from(cloud.labels[i]).to_le_bytes());
            }
        }
        w.write_all(&buf)?;
    }
    Ok(())
}
