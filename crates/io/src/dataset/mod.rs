//! RGB-D datasets on disk: layout detection, frame listing with poses, lazy loading.
//!
//! | [`Layout`] | files | depth scale | intrinsics | poses (`world_from_camera`) |
//! |---|---|---|---|---|
//! | `tum` | `rgb.txt`, `depth.txt`, `groundtruth.txt` | 5000 | 525 525 319.5 239.5 (TUM's advice for registered depth) | interpolated from `groundtruth.txt` |
//! | `3dmatch` | `frame-NNNNNN.{color.png\|color.jpg, depth.png, pose.txt}` (3DMatch, 7-Scenes, tsdf-fusion) | 1000 | `camera-intrinsics.txt` or `intrinsics.K.txt` here or one level up, else 7-Scenes' 585 585 320 240 | `.pose.txt` 4x4 |
//! | `redwood` | `color/`, `depth/`, `trajectory.log` (Redwood, Open3D) | 1000 | `intrinsic.json` here, else Open3D's PrimeSense default 525 525 319.5 239.5 | `trajectory.log` |
//! | `slambook` | `color/`, `depth/` (PNG or 16-bit PGM), `pose.txt` | 1000 | none: must be given | `pose.txt` `tx ty tz qx qy qz qw` |
//!
//! Depth scale and intrinsics can always be overridden with [`DatasetOptions`]. When a
//! layout has a pose file, every frame must get a pose from it; a frame without one is
//! an [`IoError::MissingPose`] at [`Dataset::open_with`], not a silent gap.
//!
//! ```no_run
//! let ds = semcell_io::Dataset::open("../shared/data/rgbd/tum_fr1_desk")?;
//! let frame = ds.frame(0)?; // images are read here, not at open
//! assert_eq!(frame.depth_scale, 5000.0);
//! assert!(frame.world_from_camera.is_some());
//! # Ok::<(), semcell_io::IoError>(())
//! ```

use std::path::{Path, PathBuf};

use semcell_core::{Intrinsics, Pose, RgbdFrame};

use crate::{image_size, read_color, read_depth, IntrinsicsSource, IoError, Result};

mod detect;
mod redwood;
mod slambook;
mod threedmatch;
mod tum;

pub use tum::associate;
pub(crate) use tum::MAX_DT_S;

/// The on-disk layout of an RGB-D dataset.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Layout {
    /// TUM RGB-D: `rgb.txt`, `depth.txt`, `groundtruth.txt`.
    Tum,
    /// 3DMatch / 7-Scenes / tsdf-fusion: `frame-NNNNNN.color.png`, `.depth.png`, `.pose.txt`.
    ThreeDMatch,
    /// Redwood / Open3D: `color/`, `depth/`, `trajectory.log`.
    Redwood,
    /// slambook: `color/`, `depth/`, `pose.txt` with `tx ty tz qx qy qz qw` per line.
    Slambook,
}

impl Layout {
    /// All layouts, in detection order.
    pub const ALL: [Layout; 4] = [
        Layout::Tum,
        Layout::ThreeDMatch,
        Layout::Slambook,
        Layout::Redwood,
    ];

    /// The layout's name as used on the command line (`tum`, `3dmatch`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Layout::Tum => "tum",
            Layout::ThreeDMatch => "3dmatch",
            Layout::Redwood => "redwood",
            Layout::Slambook => "slambook",
        }
    }

    /// Depth units per metre the layout implies.
    pub fn default_depth_scale(self) -> f64 {
        match self {
            Layout::Tum => 5000.0,
            Layout::ThreeDMatch | Layout::Redwood | Layout::Slambook => 1000.0,
        }
    }
}

impl std::fmt::Display for Layout {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Layout {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Layout::ALL
            .into_iter()
            .find(|l| l.name() == s.to_ascii_lowercase())
            .ok_or_else(|| format!("unknown layout {s:?} (tum, 3dmatch, redwood, slambook)"))
    }
}

/// Overrides for [`Dataset::open_with`]; `None` keeps what the layout implies.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DatasetOptions {
    /// Force a layout instead of detecting it.
    pub layout: Option<Layout>,
    /// Depth units per metre.
    pub depth_scale: Option<f64>,
    /// Camera intrinsics.
    pub intrinsics: Option<IntrinsicsSource>,
}

/// The files of one frame and what the dataset's index says about it.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameFiles {
    /// Frame name: the colour file's stem (TUM: its timestamp).
    pub name: String,
    /// Colour image.
    pub color: PathBuf,
    /// Depth image.
    pub depth: PathBuf,
    /// `world_from_camera`, when the dataset has poses.
    pub world_from_camera: Option<Pose>,
    /// Capture time in seconds, when the dataset gives one.
    pub timestamp: Option<f64>,
}

/// What a layout reader found in a directory.
pub(crate) struct Scan {
    pub frames: Vec<FrameFiles>,
    /// Intrinsics implied by the layout (a file found next to the frames, or a default).
    pub intrinsics: Option<IntrinsicsSource>,
}

/// An RGB-D sequence on disk. Opening lists the frames and reads the (small) pose and
/// index files; images are read by [`Dataset::frame`].
#[derive(Debug, Clone)]
pub struct Dataset {
    root: PathBuf,
    layout: Layout,
    frames: Vec<FrameFiles>,
    depth_scale: f64,
    intrinsics: Intrinsics,
    intrinsics_source: IntrinsicsSource,
}

impl Dataset {
    /// Opens `dir` with the layout detected and its defaults.
    pub fn open(dir: impl AsRef<Path>) -> Result<Self> {
        Self::open_with(dir, &DatasetOptions::default())
    }

    /// Opens `dir` (or the one dataset found in its subdirectories, up to three levels
    /// down) with `options` overriding layout, depth scale and intrinsics.
    pub fn open_with(dir: impl AsRef<Path>, options: &DatasetOptions) -> Result<Self> {
        let given = dir.as_ref();
        if !given.is_dir() {
            return Err(IoError::Dataset {
                path: given.to_path_buf(),
                message: "not a directory".into(),
            });
        }
        let (root, layout) = detect::find(given, options.layout)?;
        let scan = match layout {
            Layout::Tum => tum::scan(&root)?,
            Layout::ThreeDMatch => threedmatch::scan(&root)?,
            Layout::Redwood => redwood::scan(&root)?,
            Layout::Slambook => slambook::scan(&root)?,
        };
        if scan.frames.is_empty() {
            return Err(IoError::Dataset {
                path: root,
                message: format!("{layout} layout, but no frames"),
            });
        }
        let depth_scale = options.depth_scale.unwrap_or(layout.default_depth_scale());
        if !(depth_scale.is_finite() && depth_scale > 0.0) {
            return Err(IoError::Dataset {
                path: root,
                message: format!("depth scale must be a positive number, got {depth_scale}"),
            });
        }
        let Some(intrinsics_source) = options.intrinsics.clone().or(scan.intrinsics) else {
            return Err(IoError::Dataset {
                path: root,
                message: format!(
                    "the {layout} layout has no intrinsics file; give them (e.g. --intrinsics fx,fy,cx,cy or a JSON file)"
                ),
            });
        };
        let size = image_size(&scan.frames[0].depth)?;
        let intrinsics = intrinsics_source.resolve(size)?;
        tracing::info!(
            root = %root.display(), %layout, frames = scan.frames.len(), depth_scale,
            intrinsics = %intrinsics_source.describe(), "opened dataset"
        );
        Ok(Self {
            root,
            layout,
            frames: scan.frames,
            depth_scale,
            intrinsics,
            intrinsics_source,
        })
    }

    /// The directory holding the sequence (may be below the one given to `open`).
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The layout in use.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    /// True when there are no frames (never, for an opened dataset).
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Depth units per metre in use.
    pub fn depth_scale(&self) -> f64 {
        self.depth_scale
    }

    /// Intrinsics in use.
    pub fn intrinsics(&self) -> &Intrinsics {
        &self.intrinsics
    }

    /// Where the intrinsics came from (for messages and provenance).
    pub fn intrinsics_source(&self) -> &IntrinsicsSource {
        &self.intrinsics_source
    }

    /// True when every frame has a pose.
    pub fn has_poses(&self) -> bool {
        self.frames.iter().all(|f| f.world_from_camera.is_some())
    }

    /// The files of frame `i`, without reading them.
    pub fn files(&self, i: usize) -> Result<&FrameFiles> {
        self.frames.get(i).ok_or(IoError::FrameIndex {
            path: self.root.clone(),
            index: i,
            len: self.frames.len(),
        })
    }

    /// Reads frame `i`: colour, depth, intrinsics, depth scale, pose and timestamp.
    pub fn frame(&self, i: usize) -> Result<RgbdFrame> {
        let files = self.files(i)?;
        load_frame(
            files,
            self.depth_scale,
            &self.intrinsics,
            &self.intrinsics_source,
        )
    }
}

/// Reads one frame from explicit files (no dataset): the intrinsics size comes from the
/// depth image when the source gives none.
pub fn read_rgbd_frame(
    color: impl AsRef<Path>,
    depth: impl AsRef<Path>,
    intrinsics: &IntrinsicsSource,
    depth_scale: f64,
) -> Result<RgbdFrame> {
    let (color, depth) = (color.as_ref(), depth.as_ref());
    if !(depth_scale.is_finite() && depth_scale > 0.0) {
        return Err(IoError::invalid(
            depth,
            format!("depth scale must be a positive number, got {depth_scale}"),
        ));
    }
    let k = intrinsics.resolve(image_size(depth)?)?;
    let files = FrameFiles {
        name: stem(color),
        color: color.to_path_buf(),
        depth: depth.to_path_buf(),
        world_from_camera: None,
        timestamp: None,
    };
    load_frame(&files, depth_scale, &k, intrinsics)
}

fn load_frame(
    files: &FrameFiles,
    depth_scale: f64,
    k: &Intrinsics,
    source: &IntrinsicsSource,
) -> Result<RgbdFrame> {
    // Decode colour and depth concurrently: PNG decoding dominates frame loading.
    let (color, depth) = std::thread::scope(|s| {
        let color = s.spawn(|| read_color(&files.color));
        let depth = read_depth(&files.depth);
        (
            color
                .join()
                .unwrap_or_else(|p| std::panic::resume_unwind(p)),
            depth,
        )
    });
    let (color, depth) = (color?, depth?);
    if color.size() != depth.size() {
        return Err(IoError::SizeMismatch {
            path: files.depth.clone(),
            what: "depth",
            width: depth.width(),
            height: depth.height(),
            other: format!("colour {}", files.color.display()),
            other_width: color.width(),
            other_height: color.height(),
        });
    }
    if (k.width, k.height) != depth.size() {
        return Err(IoError::SizeMismatch {
            path: files.depth.clone(),
            what: "depth",
            width: depth.width(),
            height: depth.height(),
            other: format!("the intrinsics ({})", source.describe()),
            other_width: k.width,
            other_height: k.height,
        });
    }
    let mut frame = RgbdFrame::new(color, depth, depth_scale, *k, files.name.clone())
        .map_err(|e| IoError::invalid(&files.depth, e.to_string()))?;
    frame.world_from_camera = files.world_from_camera;
    frame.timestamp = files.timestamp;
    Ok(frame)
}

/// A file's stem as a string.
pub(crate) fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The files in `dir` whose extension is one of `exts` (lower case), in natural order
/// (numeric stems by value: `2.png` before `10.png`).
pub(crate) fn list_files(dir: &Path, exts: &[&str]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| IoError::os(dir, e))? {
        let path = entry.map_err(|e| IoError::os(dir, e))?.path();
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        if path.is_file() && exts.contains(&ext.as_str()) {
            out.push(path);
        }
    }
    out.sort_by_cached_key(|p| natural_key(p));
    Ok(out)
}

fn natural_key(p: &Path) -> (u64, String) {
    let name = p
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let digits: String = stem(p).chars().filter(char::is_ascii_digit).collect();
    (digits.parse().unwrap_or(u64::MAX), name)
}
