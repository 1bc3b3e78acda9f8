//! Label images on disk: VOC-style palette PNGs (the palette index is the class id),
//! 8- and 16-bit single-channel PNGs, and folders of them paired by file name.

use std::path::{Path, PathBuf};

use semcell_core::LabelImage;
use semcell_io::labels::palette;

use crate::EvalError;

/// Reads a label PNG: a palette image's indices (not its colours), or the values of an
/// 8- or 16-bit greyscale image ([`semcell_io::labels::palette::read_label_png`]).
pub fn read_label_png(path: &Path) -> Result<LabelImage, EvalError> {
    Ok(palette::read_label_png(path)?)
}

/// The PASCAL VOC colour map ([`semcell_io::labels::palette::voc_palette`]).
pub fn voc_palette() -> [[u8; 3]; 256] {
    palette::voc_palette()
}

/// Writes `labels` as a VOC-style palette PNG, atomically
/// ([`semcell_io::labels::palette::write_voc_png`]).
pub fn write_voc_png(path: &Path, labels: &LabelImage) -> Result<(), EvalError> {
    Ok(palette::write_voc_png(path, labels)?)
}

/// Pairs `gt_dir/NAME` with `pred_dir/NAME` for every file in `gt_dir` whose name ends
/// in `suffix` (case-insensitive, e.g. `.png`), sorted by name. A ground-truth image
/// without a prediction is an error; predictions without ground truth are ignored
/// (logged).
pub fn pair_label_folders(
    gt_dir: &Path,
    pred_dir: &Path,
    suffix: &str,
) -> Result<Vec<(PathBuf, PathBuf)>, EvalError> {
    let gt = label_files(gt_dir, suffix)?;
    if gt.is_empty() {
        return Err(EvalError::Labels {
            path: gt_dir.to_path_buf(),
            reason: format!("no label images (*{suffix}) in this folder"),
        });
    }
    let pred = label_files(pred_dir, suffix)?;
    let mut pairs = Vec::with_capacity(gt.len());
    for g in &gt {
        let name = g.file_name().expect("listed files have names");
        let p = pred_dir.join(name);
        if !pred.contains(&p) {
            return Err(EvalError::Labels {
                path: p,
                reason: format!("missing: the ground truth has {g:?}"),
            });
        }
        pairs.push((g.clone(), p));
    }
    let extra = pred.len() - pairs.len();
    if extra > 0 {
        tracing::warn!("{extra} predictions in {pred_dir:?} have no ground truth; ignored");
    }
    Ok(pairs)
}

fn label_files(dir: &Path, suffix: &str) -> Result<Vec<PathBuf>, EvalError> {
    let suffix = suffix.to_ascii_lowercase();
    let entries = std::fs::read_dir(dir).map_err(|e| EvalError::Labels {
        path: dir.to_path_buf(),
        reason: format!("cannot list folder: {e}"),
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let name = p
                .file_name()
                .map(|n| n.to_string_lossy().to_ascii_lowercase());
            p.is_file() && name.is_some_and(|n| n.ends_with(&suffix))
        })
        .collect();
    files.sort();
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_png(
        path: &Path,
        w: u32,
        h: u32,
        color: png::ColorType,
        depth: png::BitDepth,
        data: &[u8],
    ) {
        let file = std::fs::File::create(path).unwrap();
        let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w, h);
        enc.set_color(color);
        enc.set_depth(depth);
        if color == png::ColorType::Indexed {
            enc.set_palette(vec![0u8; 3 * (1 << depth as u32)]);
        }
        enc.write_header().unwrap().write_image_data(data).unwrap();
    }

    #[test]
    fn voc_png_roundtrip_with_voc_colours() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("voc.png");
        let labels = LabelImage::from_vec(3, 2, vec![0, 1, 15, 255, 20, 1]).unwrap();
        write_voc_png(&path, &labels).unwrap();
        assert_eq!(read_label_png(&path).unwrap(), labels);
        // Any PNG reader that expands the palette sees VOC's colours (person = 15).
        let rgb = semcell_io::read_color(&path).unwrap();
        assert_eq!(rgb.pixels()[..3], [[0, 0, 0], [128, 0, 0], [192, 128, 128]]);
        assert_eq!(rgb.pixels()[3], [224, 224, 192]);
        let too_big = LabelImage::filled(2, 2, 300);
        assert!(write_voc_png(&path, &too_big)
            .unwrap_err()
            .to_string()
            .contains("300"));
    }

    #[test]
    fn reads_packed_palette_and_16_bit_values() {
        let dir = tempfile::tempdir().unwrap();
        // 2-bit palette, 5 pixels per row (2 bytes per row, padded): indices 0 1 2 3 1.
        let p = dir.path().join("p.png");
        let row = [0b0001_1011u8, 0b0100_0000];
        write_png(
            &p,
            5,
            2,
            png::ColorType::Indexed,
            png::BitDepth::Two,
            &[row, row].concat(),
        );
        let img = read_label_png(&p).unwrap();
        assert_eq!(img.row(1), &[0, 1, 2, 3, 1]);
        // 16-bit greyscale is big-endian in PNG.
        let g = dir.path().join("g.png");
        write_png(
            &g,
            2,
            1,
            png::ColorType::Grayscale,
            png::BitDepth::Sixteen,
            &[0x01, 0x2c, 0, 7],
        );
        assert_eq!(read_label_png(&g).unwrap().pixels(), &[300, 7]);
    }
}
