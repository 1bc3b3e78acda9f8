//! PCL's PCD v0.7 point clouds: writer here, reader in [`read`].

use std::io::Write;
use std::path::Path;

use semcell_core::PointCloud;

use crate::cloud_file::{check_cloud, comment_lines};
use crate::{atomic_write, CloudWriteOptions, Result};

mod lzf;
mod read;

pub use read::read_pcd;

/// PCL's packed colour: `r << 16 | g << 8 | b` with the bits stored in a float field.
pub(crate) fn pack_rgb([r, g, b]: [u8; 3]) -> u32 {
    (r as u32) << 16 | (g as u32) << 8 | b as u32
}

/// Writes `cloud` as PCD v0.7 (atomically): `x y z` F 4 (F 8 with `double`), PCL's
/// packed `rgb` F 4 and `label` U 4 when the cloud has them; `DATA binary` or `ascii`.
pub fn write_pcd(
    path: impl AsRef<Path>,
    cloud: &PointCloud,
    options: &CloudWriteOptions,
) -> Result<()> {
    let path = path.as_ref();
    check_cloud(path, cloud)?;
    let (colors, labels) = (cloud.has_colors(), cloud.has_labels());
    let pos_size = if options.double { 8 } else { 4 };
    let (mut fields, mut sizes, mut types) = (vec!["x", "y", "z"], vec![pos_size; 3], vec!["F"; 3]);
    if colors {
        fields.push("rgb");
        sizes.push(4);
        types.push("F");
    }
    if labels {
        fields.push("label");
        sizes.push(4);
        types.push("U");
    }
    let join = |v: Vec<String>| v.join(" ");
    let mut header = String::from("# .PCD v0.7 - Point Cloud Data file format\n");
    for c in comment_lines(options) {
        header += &format!("# {c}\n");
    }
    header += "VERSION 0.7\n";
    header += &format!("FIELDS {}\n", fields.join(" "));
    header += &format!(
        "SIZE {}\n",
        join(sizes.iter().map(|s| s.to_string()).collect())
    );
    header += &format!("TYPE {}\n", types.join(" "));
    header += &format!(
        "COUNT {}\n",
        join(fields.iter().map(|_| "1".to_string()).collect())
    );
    header += &format!(
        "WIDTH {}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {}\n",
        cloud.len(),
        cloud.len()
    );
    header += if options.ascii {
        "DATA ascii\n"
    } else {
        "DATA binary\n"
    };
    atomic_write(path, |w| {
        w.write_all(header.as_bytes())?;
        if options.ascii {
            write_ascii(w, cloud, options.double, colors, labels)
        } else {
            write_binary(w, cloud, options.double, colors, labels)
        }
    })
}

fn write_ascii(
    w: &mut impl Write,
    cloud: &PointCloud,
    double: bool,
    colors: bool,
    labels: bool,
) -> std::io::Result<()> {
    for i in 0..cloud.len() {
        let p = cloud.positions[i];
        // `{}` prints the shortest text that parses back to the same float (also for
        // the tiny subnormal floats a packed colour with red = 0 becomes).
        if double {
            write!(w, "{} {} {}", p.x, p.y, p.z)?;
        } else {
            write!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
        }
        if colors {
            write!(w, " {:e}", f32::from_bits(pack_rgb(cloud.colors[i])))?;
        }
        if labels {
            write!(w, " {}", cloud.labels[i])?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

fn write_binary(
    w: &mut impl Write,
    cloud: &PointCloud,
    double: bool,
    colors: bool,
    labels: bool,
) -> std::io::Result<()> {
    const CHUNK: usize = 4096;
    let mut buf = Vec::with_capacity(CHUNK * 32);
    for start in (0..cloud.len()).step_by(CHUNK) {
        buf.clear();
        for i in start..(start + CHUNK).min(cloud.len()) {
            let p = cloud.positions[i];
            if double {
                for v in [p.x, p.y, p.z] {
                    buf.extend_from_slice(&v.to_le_bytes());
                }
            } else {
                for v in [p.x as f32, p.y as f32, p.z as f32] {
                    buf.extend_from_slice(&v.to_le_bytes());
                }
            }
            if colors {
                buf.extend_from_slice(&pack_rgb(cloud.colors[i]).to_le_bytes());
            }
            if labels {
                buf.extend_from_slice(&u32::from(cloud.labels[i]).to_le_bytes());
            }
        }
        w.write_all(&buf)?;
    }
    Ok(())
}
