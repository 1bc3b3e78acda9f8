//! The training and validation sets: read with semcell-io's dataset readers, refused
//! with the first problem (file and line) before anything is written, and turned into
//! per-image boxes for the feature cache.

use std::path::{Path, PathBuf};

use semcell_io::labels::{self, Format, LabelSet, ReadOptions};

use crate::augment::ClassBox;
use crate::{Result, TrainError};

/// A dataset to read: where, in which format, and which split of it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DataSource {
    /// Folder (or file, for formats with one).
    pub path: PathBuf,
    /// Its label format, by [`Format::from_name`] name (`ultralytics`, `yolo`, ...).
    pub format: String,
    /// Keep only the images of this split (`train`, `valid`), when the format says.
    pub split: Option<String>,
}

/// Reads `source`: every problem the reader finds is an error (the first one, with
/// the count), as is a set without any label file or labelled object.
pub fn read(source: &DataSource) -> Result<LabelSet> {
    let bad = |path: &Path, reason: String| TrainError::Data {
        path: path.to_path_buf(),
        reason,
    };
    let format = Format::from_name(&source.format).ok_or_else(|| {
        bad(
            &source.path,
            format!("unknown label format {:?}", source.format),
        )
    })?;
    let (mut set, problems) = labels::read(format, &source.path, &ReadOptions::default())?;
    if let Some(first) = problems.first() {
        let more = match problems.len() {
            1 => String::new(),
            n => format!(
                " ({} more problems; `semcell dataset check` lists them)",
                n - 1
            ),
        };
        let place = match first.line {
            Some(l) => format!("{}:{l}", first.file.display()),
            None => first.file.display().to_string(),
        };
        return Err(bad(Path::new(&place), format!("{}{more}", first.message)));
    }
    if let Some(split) = &source.split {
        if set.images.iter().any(|i| i.split.is_some()) {
            set.images
                .retain(|i| i.split.as_deref() == Some(split.as_str()));
        }
    }
    let what = source
        .split
        .as_deref()
        .map(|s| format!("split {s:?} "))
        .unwrap_or_default();
    if set.images.is_empty() {
        return Err(bad(&source.path, format!("{what}has no images")));
    }
    if set.images.iter().all(|i| i.label_file.is_none()) {
        let dir = set.images[0]
            .file
            .parent()
            .map(labels_dir)
            .unwrap_or_default();
        return Err(bad(
            &dir,
            format!(
                "no label files for the {} images of {what}(a training folder needs labels)",
                set.images.len()
            ),
        ));
    }
    if set
        .images
        .iter()
        .all(|i| i.objects.iter().all(|o| o.class.is_none()))
    {
        return Err(bad(&source.path, format!("{what}has no labelled objects")));
    }
    Ok(set)
}

/// Where ultralytics/YOLO labels of an images folder are looked for.
fn labels_dir(images: &Path) -> PathBuf {
    match images.file_name().and_then(|n| n.to_str()) {
        Some("images") => images.with_file_name("labels"),
        _ => images.to_path_buf(),
    }
}

/// The boxes of image `i` (ignore regions and crowd objects left out).
pub fn boxes(set: &LabelSet, i: usize) -> Vec<ClassBox> {
    set.images[i]
        .objects
        .iter()
        .filter(|o| !o.crowd)
        .filter_map(|o| o.class.map(|c| (o.bbox, c)))
        .filter(|(b, _)| b[2] > b[0] && b[3] > b[1])
        .collect()
}
