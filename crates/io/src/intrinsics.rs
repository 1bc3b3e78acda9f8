//! Camera intrinsics files: Open3D's `PinholeCameraIntrinsic` JSON, a plain
//! `{fx, fy, cx, cy, width, height}` JSON, and a 3x3 camera-matrix text file
//! (3DMatch `camera-intrinsics.txt`, tsdf-fusion `intrinsics.K.txt`).

use std::path::{Path, PathBuf};

use semcell_core::Intrinsics;
use serde::Deserialize;

use crate::text::{read_matrix, read_text};
use crate::{atomic_write, IoError, Result};

/// Where a camera's intrinsics come from.
#[derive(Debug, Clone, PartialEq)]
pub enum IntrinsicsSource {
    /// Known values.
    Known(Intrinsics),
    /// A file, in any format [`read_intrinsics`] reads.
    File(PathBuf),
    /// Focal lengths and principal point in pixels; the size comes from the images.
    Pinhole {
        /// Focal length along x.
        fx: f64,
        /// Focal length along y (may be negative).
        fy: f64,
        /// Principal point x.
        cx: f64,
        /// Principal point y.
        cy: f64,
    },
}

impl IntrinsicsSource {
    /// Parses a command-line value: `fx,fy,cx,cy` (four numbers) or a file path.
    ///
    /// ```
    /// use semcell_io::IntrinsicsSource;
    /// let s = IntrinsicsSource::parse_arg("481.2,-480,319.5,239.5");
    /// assert_eq!(s, IntrinsicsSource::Pinhole { fx: 481.2, fy: -480.0, cx: 319.5, cy: 239.5 });
    /// let k = s.resolve((640, 480)).unwrap();
    /// assert_eq!((k.fy, k.width), (-480.0, 640));
    /// ```
    pub fn parse_arg(s: &str) -> Self {
        let parts: Vec<_> = s.split(',').map(|t| t.trim().parse::<f64>()).collect();
        if let [Ok(fx), Ok(fy), Ok(cx), Ok(cy)] = parts[..] {
            return Self::Pinhole { fx, fy, cx, cy };
        }
        Self::File(PathBuf::from(s))
    }

    /// The intrinsics for images of `image_size` (used when the source gives no size).
    pub fn resolve(&self, image_size: (u32, u32)) -> Result<Intrinsics> {
        let k = match self {
            Self::Known(k) => *k,
            Self::File(path) => read_intrinsics(path, Some(image_size))?,
            &Self::Pinhole { fx, fy, cx, cy } => {
                Intrinsics::new(fx, fy, cx, cy, image_size.0, image_size.1)
            }
        };
        k.validate().map_err(|e| {
            let what = match self {
                Self::File(p) => p.clone(),
                _ => PathBuf::from(format!("intrinsics {}", self.describe())),
            };
            IoError::invalid(what, e.to_string())
        })?;
        Ok(k)
    }

    /// A short description for messages: the file path, or `fx,fy,cx,cy`.
    pub fn describe(&self) -> String {
        match self {
            Self::Known(k) => format!("{},{},{},{}", k.fx, k.fy, k.cx, k.cy),
            Self::File(p) => p.display().to_string(),
            Self::Pinhole { fx, fy, cx, cy } => format!("{fx},{fy},{cx},{cy}"),
        }
    }
}

/// Reads intrinsics from Open3D JSON (`width`, `height`, column-major
/// `intrinsic_matrix`), plain JSON (`fx`, `fy`, `cx`, `cy`, `width`, `height`) or a
/// text file holding the 3x3 matrix `K` row by row. The format is told from the
/// content. A text matrix carries no image size: `image_size` supplies it (and is the
/// fallback for JSON without one).
pub fn read_intrinsics(
    path: impl AsRef<Path>,
    image_size: Option<(u32, u32)>,
) -> Result<Intrinsics> {
    let path = path.as_ref();
    let text = read_text(path)?;
    let k = if text.trim_start().starts_with('{') {
        from_json(path, &text, image_size)?
    } else {
        from_matrix(path, image_size)?
    };
    k.validate()
        .map_err(|e| IoError::invalid(path, e.to_string()))?;
    Ok(k)
}

/// Writes intrinsics as Open3D `PinholeCameraIntrinsic` JSON (atomically), readable by
/// `o3d.io.read_pinhole_camera_intrinsic`.
pub fn write_intrinsics_json(path: impl AsRef<Path>, k: &Intrinsics) -> Result<()> {
    let json = serde_json::json!({
        "width": k.width,
        "height": k.height,
        // Column-major 3x3, as Open3D writes it.
        "intrinsic_matrix": [k.fx, 0.0, 0.0, 0.0, k.fy, 0.0, k.cx, k.cy, 1.0],
    });
    atomic_write(path, |w| {
        serde_json::to_writer_pretty(&mut *w, &json)?;
        std::io::Write::write_all(w, b"\n")
    })
}

/// Writes intrinsics as the 3x3 matrix text of 3DMatch's `camera-intrinsics.txt`
/// (atomically), which [`read_intrinsics`] reads back (the size comes from the images).
pub fn write_intrinsics_txt(path: impl AsRef<Path>, k: &Intrinsics) -> Result<()> {
    let text = format!("{} 0 {}\n0 {} {}\n0 0 1\n", k.fx, k.cx, k.fy, k.cy);
    atomic_write(path, |w| std::io::Write::write_all(w, text.as_bytes()))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Open3dJson {
    width: u32,
    height: u32,
    intrinsic_matrix: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlainJson {
    fx: f64,
    fy: f64,
    cx: f64,
    cy: f64,
    #[serde(default, alias = "w")]
    width: Option<u32>,
    #[serde(default, alias = "h")]
    height: Option<u32>,
}

fn from_json(path: &Path, text: &str, image_size: Option<(u32, u32)>) -> Result<Intrinsics> {
    let bad = |e: serde_json::Error| IoError::invalid(path, format!("intrinsics JSON: {e}"));
    if text.contains("\"intrinsic_matrix\"") {
        let j: Open3dJson = serde_json::from_str(text).map_err(bad)?;
        let m = &j.intrinsic_matrix;
        if m.len() != 9 {
            return Err(IoError::invalid(
                path,
                format!("intrinsic_matrix has {} numbers, expected 9", m.len()),
            ));
        }
        // Column-major: m[col * 3 + row].
        check_pinhole(path, [m[1], m[2], m[3], m[5], m[8]])?;
        return Ok(Intrinsics::new(m[0], m[4], m[6], m[7], j.width, j.height));
    }
    let j: PlainJson = serde_json::from_str(text).map_err(bad)?;
    let (width, height) = match (j.width, j.height, image_size) {
        (Some(w), Some(h), _) => (w, h),
        (None, None, Some(size)) => size,
        _ => {
            return Err(IoError::invalid(
                path,
                "intrinsics JSON needs both width and height",
            ))
        }
    };
    Ok(Intrinsics::new(j.fx, j.fy, j.cx, j.cy, width, height))
}

fn from_matrix(path: &Path, image_size: Option<(u32, u32)>) -> Result<Intrinsics> {
    let k = read_matrix(path, 3, 3)?;
    check_pinhole(path, [k[1][0], k[2][0], k[0][1], k[2][1], k[2][2]])?;
    let Some((width, height)) = image_size else {
        return Err(IoError::invalid(
            path,
            "a 3x3 intrinsics matrix carries no image size; it is taken from the images",
        ));
    };
    Ok(Intrinsics::new(
        k[0][0], k[1][1], k[0][2], k[1][2], width, height,
    ))
}

/// `[K10, K20, K01, K21, K22]` must be `[0, 0, 0, 0, 1]`: no skew, a pinhole matrix.
fn check_pinhole(path: &Path, v: [f64; 5]) -> Result<()> {
    if v != [0.0, 0.0, 0.0, 0.0, 1.0] {
        return Err(IoError::invalid(
            path,
            format!(
                "not a pinhole camera matrix [fx 0 cx; 0 fy cy; 0 0 1]: skew {}, bottom row {} {} {}",
                v[2], v[1], v[3], v[4]
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn open3d_json_roundtrip() {
        let dir = tempfile::tempdir().unwrap();
        let k = Intrinsics::new(517.3, 516.5, 318.6, 255.3, 640, 480);
        let p = dir.path().join("k.json");
        write_intrinsics_json(&p, &k).unwrap();
        // Exact: serde_json prints f64 in shortest round-trip form.
        assert_eq!(read_intrinsics(&p, None).unwrap(), k);
    }

    #[test]
    fn plain_json_and_matrix_text() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "a.json",
            r#"{"fx": 481.2, "fy": -480.0, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480}"#,
        );
        let k = read_intrinsics(&p, None).unwrap();
        assert_eq!(k, Intrinsics::new(481.2, -480.0, 319.5, 239.5, 640, 480));

        let p = write(
            dir.path(),
            "b.json",
            r#"{"fx": 1, "fy": 1, "cx": 0, "cy": 0, "focal": 3}"#,
        );
        let err = read_intrinsics(&p, Some((4, 4))).unwrap_err().to_string();
        assert!(err.contains("unknown field `focal`"), "{err}");

        let p = write(
            dir.path(),
            "K.txt",
            " 5.70342205e+02\t 0.0\t 3.2e+02\n0 570.342205 240\n0 0 1\n",
        );
        let k = read_intrinsics(&p, Some((640, 480))).unwrap();
        assert_eq!(
            k,
            Intrinsics::new(570.342205, 570.342205, 320.0, 240.0, 640, 480)
        );
        let err = read_intrinsics(&p, None).unwrap_err().to_string();
        assert!(err.contains("carries no image size"), "{err}");

        let p = write(dir.path(), "skew.txt", "500 1 320\n0 500 240\n0 0 1\n");
        let err = read_intrinsics(&p, Some((640, 480)))
            .unwrap_err()
            .to_string();
        assert!(err.contains("skew 1"), "{err}");
    }

    #[test]
    fn parse_arg_falls_back_to_a_path() {
        assert_eq!(
            IntrinsicsSource::parse_arg("cam.json"),
            IntrinsicsSource::File("cam.json".into())
        );
        let err = IntrinsicsSource::parse_arg("0,1,2,3")
            .resolve((4, 4))
            .unwrap_err();
        assert!(err.to_string().contains("invalid fx: 0"), "{err}");
    }
}
