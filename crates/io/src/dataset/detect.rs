//! Which layout a directory has, and where below it the dataset is.

use std::path::{Path, PathBuf};

use super::Layout;
use crate::{IoError, Result};

/// How many directory levels below the given one are searched for a dataset.
const MAX_DEPTH: usize = 3;

/// The layout of `dir` itself, if it has one. Detection order: TUM (`rgb.txt` +
/// `depth.txt`), 3DMatch (`frame-*.depth.png`), slambook (`color/` + `depth/` +
/// `pose.txt`), Redwood (`color/` + `depth/`).
pub(crate) fn detect(dir: &Path) -> Option<Layout> {
    Layout::ALL.into_iter().find(|&l| matches(dir, l))
}

fn matches(dir: &Path, layout: Layout) -> bool {
    match layout {
        Layout::Tum => dir.join("rgb.txt").is_file() && dir.join("depth.txt").is_file(),
        Layout::ThreeDMatch => std::fs::read_dir(dir).is_ok_and(|rd| {
            rd.flatten().any(|e| {
                let name = e.file_name();
                let name = name.to_string_lossy();
                name.starts_with("frame-") && name.ends_with(".depth.png")
            })
        }),
        Layout::Slambook => {
            color_dir(dir).is_some() && dir.join("depth").is_dir() && dir.join("pose.txt").is_file()
        }
        Layout::Redwood => color_dir(dir).is_some() && dir.join("depth").is_dir(),
    }
}

/// The colour folder of a `color/` + `depth/` layout (`color`, `rgb` or `image`).
pub(crate) fn color_dir(dir: &Path) -> Option<PathBuf> {
    ["color", "rgb", "image"]
        .into_iter()
        .map(|n| dir.join(n))
        .find(|p| p.is_dir())
}

/// The dataset directory at or below `given` and its layout (`wanted`, or detected).
pub(crate) fn find(given: &Path, wanted: Option<Layout>) -> Result<(PathBuf, Layout)> {
    let fits = |dir: &Path| match wanted {
        Some(l) => matches(dir, l).then_some(l),
        None => detect(dir),
    };
    if let Some(l) = fits(given) {
        return Ok((given.to_path_buf(), l));
    }
    let mut found = Vec::new();
    let mut level = vec![given.to_path_buf()];
    for _ in 0..MAX_DEPTH {
        let mut next = Vec::new();
        for dir in &level {
            let Ok(rd) = std::fs::read_dir(dir) else {
                continue;
            };
            let mut subs: Vec<PathBuf> = rd
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.is_dir())
                .collect();
            subs.sort();
            for sub in subs {
                match fits(&sub) {
                    Some(l) => found.push((sub, l)),
                    None => next.push(sub),
                }
            }
        }
        level = next;
    }
    match found.len() {
        1 => {
            let (dir, l) = found.remove(0);
            tracing::info!(given = %given.display(), found = %dir.display(), layout = %l, "dataset found below the given directory");
            Ok((dir, l))
        }
        0 => Err(IoError::Dataset {
            path: given.to_path_buf(),
            message: match wanted {
                Some(l) => format!("no {l} dataset here or up to {MAX_DEPTH} levels below ({})", describe(l)),
                None => format!(
                    "no RGB-D dataset here or up to {MAX_DEPTH} levels below; looked for {}, {}, {} and {}",
                    describe(Layout::Tum),
                    describe(Layout::ThreeDMatch),
                    describe(Layout::Slambook),
                    describe(Layout::Redwood)
                ),
            },
        }),
        _ => Err(IoError::Dataset {
            path: given.to_path_buf(),
            message: format!(
                "holds several datasets, pass one of them: {}",
                found
                    .iter()
                    .map(|(d, l)| format!("{} ({l})", d.display()))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }),
    }
}

fn describe(l: Layout) -> &'static str {
    match l {
        Layout::Tum => "tum: rgb.txt + depth.txt",
        Layout::ThreeDMatch => "3dmatch: frame-NNNNNN.depth.png",
        Layout::Slambook => "slambook: color/ + depth/ + pose.txt",
        Layout::Redwood => "redwood: color/ + depth/",
    }
}
