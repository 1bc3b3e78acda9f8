//! Files shared by the label formats: class-name lists, the source-photo key, image
//! lists and the copies written into an output folder.

use std::path::{Path, PathBuf};

use super::LabelledImage;
use crate::{IoError, Result};

/// The box around `points` (`[x0, y0, x1, y1]`; zeros for no points).
pub fn extent(points: &[[f64; 2]]) -> [f64; 4] {
    if points.is_empty() {
        return [0.0; 4];
    }
    let mut b = [f64::MAX, f64::MAX, f64::MIN, f64::MIN];
    for p in points {
        b = [
            b[0].min(p[0]),
            b[1].min(p[1]),
            b[2].max(p[0]),
            b[3].max(p[1]),
        ];
    }
    b
}

/// The source-photo key of an image file: its stem, cut before roboflow's `.rf.HASH`
/// augmentation suffix (`Hammer-12-_jpg.rf.ab12.jpg` -> `Hammer-12-_jpg`), so every
/// augmented copy of a photo has the same key.
pub fn source_key(file: &Path) -> String {
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    match stem.find(".rf.") {
        Some(i) => stem[..i].to_string(),
        None => stem,
    }
}

/// Class names from a names file (labelme's `labels.txt`, Darknet's `obj.names`): one
/// a line, blank lines, `__ignore__` and `_background_` skipped.
pub fn read_class_names(path: &Path) -> Result<Vec<String>> {
    let text = std::fs::read_to_string(path).map_err(|e| IoError::os(path, e))?;
    Ok(parse_class_names(&text))
}

/// [`read_class_names`] on text.
pub fn parse_class_names(text: &str) -> Vec<String> {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && *l != "__ignore__" && *l != "_background_")
        .map(str::to_string)
        .collect()
}

/// Copies `image`'s file to `dir/name` (hard link when possible: same bytes, no copy).
pub(crate) fn copy_image(image: &LabelledImage, dir: &Path, name: &str) -> Result<()> {
    let to = dir.join(name);
    if let Some(parent) = to.parent() {
        std::fs::create_dir_all(parent).map_err(|e| IoError::os(parent, e))?;
    }
    if std::fs::hard_link(&image.file, &to).is_ok() {
        return Ok(());
    }
    std::fs::copy(&image.file, &to)
        .map(|_| ())
        .map_err(|e| IoError::os(&image.file, e))
}

/// Creates `dir` (and its parents).
pub(crate) fn make_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| IoError::os(dir, e))
}

/// Writes `text` to `path` (inside a folder that [`write`] renames into place).
pub(crate) fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| IoError::os(path, e))
}

/// Image files (jpg, jpeg, png, bmp) directly in `dir`, sorted.
pub(crate) fn image_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir).map_err(|e| IoError::os(dir, e))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && is_image(p))
        .collect();
    files.sort();
    Ok(files)
}

/// True for the image extensions the formats use.
pub(crate) fn is_image(p: &Path) -> bool {
    p.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .is_some_and(|e| matches!(e.as_str(), "jpg" | "jpeg" | "png" | "bmp"))
}
