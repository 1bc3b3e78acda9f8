//! Stanford PLY point clouds (vertices only): writer here, reader in [`read`].

use std::io::Write;
use std::path::Path;

use semcell_core::PointCloud;

use crate::cloud_file::{check_cloud, comment_lines};
use crate::{atomic_write, CloudWriteOptions, Result};

mod read;

pub use read::read_ply;

/// Writes `cloud` as PLY (atomically): `x y z` as `float` (or `double`), `red green
/// blue` as `uchar`, `label` as `int`, the last two only when the cloud has them.
pub fn write_ply(
    path: impl AsRef<Path>,
    cloud: &PointCloud,
    options: &CloudWriteOptions,
) -> Result<()> {
    let path = path.as_ref();
    check_cloud(path, cloud)?;
    let (colors, labels) = (cloud.has_colors(), cloud.has_labels());
    let float = if options.double { "double" } else { "float" };
    let mut header = String::from("ply\n");
    header += if options.ascii {
        "format ascii 1.0\n"
    } else {
        "format binary_little_endian 1.0\n"
    };
    for c in comment_lines(options) {
        header += &format!("comment {c}\n");
    }
    header += &format!("element vertex {}\n", cloud.len());
    for axis in ["x", "y", "z"] {
        header += &format!("property {float} {axis}\n");
    }
    if colors {
        header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    }
    if labels {
        // `int`, not `uint`: Open3D's tensor PLY reader skips uint32 properties.
        header += "property int label\n";
    }
    header += "end_header\n";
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
        // `{}` prints the shortest text that parses back to the same float.
        if double {
            write!(w, "{} {} {}", p.x, p.y, p.z)?;
        } else {
            write!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
        }
        if colors {
            let [r, g, b] = cloud.colors[i];
            write!(w, " {r} {g} {b}")?;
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
    let mut buf = Vec::with_capacity(CHUNK * 31);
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
                buf.extend_from_slice(&cloud.colors[i]);
            }
            if labels {
                buf.extend_from_slice(&i32::from(cloud.labels[i]).to_le_bytes());
            }
        }
        w.write_all(&buf)?;
    }
    Ok(())
}
