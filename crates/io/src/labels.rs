//! Labelled image datasets (boxes and instance masks for training detectors and
//! segmenters), in one representation, [`LabelSet`], read from and written to the
//! common labelling formats ([`Format`]): YOLO (Darknet / YOLO_mark and ultralytics),
//! labelme JSON, Pascal VOC and COCO instances. (RGB-D sequences are
//! [`crate::dataset`], a different thing.)
//!
//! - A [`LabelSet`] is a class list and [`LabelledImage`]s (file, size, source-photo
//!   key, split), each with [`LabelObject`]s: a class (or none, for an ignore region
//!   such as labelme's `__ignore__`), a box, an optional [`Region`] (shapes as drawn, or
//!   a pixel mask as an [`Rle`]), a crowd/difficult flag, and where it was read from.
//! - [`read`] and [`write`] pick the format's module; recoverable problems (a bad line,
//!   a coordinate out of range, an unknown class, a missing image) are collected as
//!   [`Problem`]s naming the file and line, so `semcell dataset check` can list them
//!   all and `convert` can refuse with the first.
//! - [`ops`]: statistics, seeded splits grouped by source photo, merging, class maps.
//! - Masks of drawn shapes follow Pillow's rules, as labelme's exports do ([`raster`]).
//!
//! ```
//! use semcell_io::labels::{LabelObject, LabelSet, LabelledImage};
//! let mut set = LabelSet::new(vec!["cup".into()]);
//! let mut image = LabelledImage::new("a.jpg", 640, 480);
//! image.objects.push(LabelObject::with_box(0, [10.0, 20.0, 110.0, 70.0]));
//! set.images.push(image);
//! let yolo = semcell_io::labels::yolo::object_line(&set.images[0], &set.images[0].objects[0]);
//! assert_eq!(yolo, "0 0.09375 0.09375 0.15625 0.10416666666666667");
//! ```
//!
//! # Coordinate system
//! Pixel coordinates as in the formats: `x` right, `y` down, from the image's top-left
//! corner; boxes are `[x0, y0, x1, y1]` in pixels (`f64`, so normalised YOLO numbers
//! survive a round trip to 1e-12).

use std::fmt;
use std::path::{Path, PathBuf};

use crate::coco::Rle;
use crate::{IoError, Result};

pub(crate) use files::{copy_image, image_files, is_image, make_dir, write_text};
pub use files::{extent, parse_class_names, read_class_names, source_key};

pub mod coco_json;
pub mod ellipse;
mod files;
pub mod labelme;
pub mod ops;
pub mod palette;
pub mod raster;
mod shape;
pub mod ultralytics;
pub mod voc;
pub mod yaml;
pub mod yolo;

/// A labelled image dataset: class names and images with their objects.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LabelSet {
    /// Class names; a [`LabelObject::class`] indexes this list.
    pub classes: Vec<String>,
    /// The images, in the order read.
    pub images: Vec<LabelledImage>,
}

/// One image and its objects.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledImage {
    /// The image file (as found: absolute, or relative to the working directory).
    pub file: PathBuf,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The photo this image was made from: augmented copies share it, so splits keep
    /// them together ([`source_key`]).
    pub source: String,
    /// The split it came from (`train`, `valid`...), when the format says.
    pub split: Option<String>,
    /// The label file it was read from.
    pub label_file: Option<PathBuf>,
    /// Its objects, in the order of the label file (the order masks are painted in).
    pub objects: Vec<LabelObject>,
}

/// One labelled object.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelObject {
    /// Index into [`LabelSet::classes`]; `None` for an ignore region (labelme's
    /// `__ignore__`, painted 255 in VOC class masks).
    pub class: Option<usize>,
    /// Its box `[x0, y0, x1, y1]` in pixels.
    pub bbox: [f64; 4],
    /// Its mask, when labelled.
    pub region: Option<Region>,
    /// COCO's `iscrowd` / VOC's `difficult`: evaluations ignore it.
    pub crowd: bool,
    /// The 1-based line (or entry) of the label file it was read from.
    pub line: Option<usize>,
}

/// An instance mask.
#[derive(Debug, Clone, PartialEq)]
pub enum Region {
    /// Shapes as drawn; several are the parts of one instance (labelme's `group_id`,
    /// COCO's polygon list).
    Shapes(Vec<Shape>),
    /// A pixel mask (COCO RLE, a VOC object PNG).
    Mask(Rle),
}

/// A drawn shape, in pixels.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A closed polygon.
    Polygon(Vec<[f64; 2]>),
    /// An axis-aligned rectangle from two opposite corners.
    Rectangle([f64; 2], [f64; 2]),
    /// A circle from its centre and a point on it (labelme's form).
    Circle {
        /// The centre.
        center: [f64; 2],
        /// A point on the circle.
        edge: [f64; 2],
    },
}

/// The label formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Darknet / YOLO_mark: `obj.names`, `obj.data`, `IMAGE.txt` with `class cx cy w h`.
    Yolo,
    /// ultralytics: `data.yaml`, `images/` and `labels/`, boxes or polygons.
    Ultralytics,
    /// labelme: one JSON per image.
    Labelme,
    /// Pascal VOC: `Annotations/*.xml`, `SegmentationClass/`, `SegmentationObject/`.
    Voc,
    /// COCO instances JSON (`annotations.json`).
    Coco,
}

impl Format {
    /// All formats, with their names.
    pub const ALL: [(&'static str, Format); 5] = [
        ("yolo", Format::Yolo),
        ("ultralytics", Format::Ultralytics),
        ("labelme", Format::Labelme),
        ("voc", Format::Voc),
        ("coco", Format::Coco),
    ];

    /// The format called `name` (`yolo`, `ultralytics`, `labelme`, `voc`, `coco`).
    pub fn from_name(name: &str) -> Option<Format> {
        Self::ALL
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
            .map(|&(_, f)| f)
    }

    /// Its name.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, f)| *f == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
}

/// A problem of the input found while reading: its file, line (1-based, when the
/// format has lines) and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The file.
    pub file: PathBuf,
    /// The line or entry, 1-based.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.file.display(), self.message),
            None => write!(f, "{}: {}", self.file.display(), self.message),
        }
    }
}

/// Where reading collects problems.
#[derive(Debug, Default)]
pub struct Problems(pub Vec<Problem>);

impl Problems {
    /// Records a problem.
    pub fn push(&mut self, file: &Path, line: Option<usize>, message: impl Into<String>) {
        self.0.push(Problem {
            file: file.to_path_buf(),
            line,
            message: message.into(),
        });
    }
}

/// How to read a dataset.
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// The class list to use (labelme's `labels.txt` form: one name a line;
    /// `__ignore__` and `_background_` lines are skipped). Without it, the format's
    /// own list, or the names in order of first appearance.
    pub classes: Option<Vec<String>>,
}

/// Reads the dataset at `input` (a folder, or a file where the format has one) in
/// `format`, with the problems found. Errors are for input that cannot be read at all
/// (no such folder, no class list); everything else is a [`Problem`].
pub fn read(
    format: Format,
    input: &Path,
    options: &ReadOptions,
) -> Result<(LabelSet, Vec<Problem>)> {
    let mut problems = Problems::default();
    if !input.exists() {
        return Err(IoError::invalid(input, "no such file or folder"));
    }
    let set = match format {
        Format::Yolo => yolo::read_darknet(input, options, &mut problems)?,
        Format::Ultralytics => ultralytics::read(input, options, &mut problems)?,
        Format::Labelme => labelme::read(input, options, &mut problems)?,
        Format::Voc => voc::read(input, options, &mut problems)?,
        Format::Coco => coco_json::read(input, options, &mut problems)?,
    };
    ops::check_set(&set, &mut problems);
    Ok((set, problems.0))
}

/// Writes `set` into the folder `out` in `format`, atomically (the folder appears
/// whole or not at all), copying the images into it.
pub fn write(format: Format, set: &LabelSet, out: &Path) -> Result<()> {
    crate::atomic_dir(out, |dir| match format {
        Format::Yolo => yolo::write_darknet(set, dir),
        Format::Ultralytics => ultralytics::write(set, dir),
        Format::Labelme => labelme::write(set, dir),
        Format::Voc => voc::write(set, dir),
        Format::Coco => coco_json::write(set, dir),
    })
}

impl LabelSet {
    /// An empty set with these classes.
    pub fn new(classes: Vec<String>) -> Self {
        LabelSet {
            classes,
            images: Vec::new(),
        }
    }

    /// The index of class `name`, added at the end when new.
    pub fn class_index(&mut self, name: &str) -> usize {
        match self.classes.iter().position(|c| c == name) {
            Some(i) => i,
            None => {
                self.classes.push(name.to_string());
                self.classes.len() - 1
            }
        }
    }
}

impl LabelledImage {
    /// An image without objects; its source key is [`source_key`] of its name.
    pub fn new(file: impl Into<PathBuf>, width: u32, height: u32) -> Self {
        let file = file.into();
        let source = source_key(&file);
        LabelledImage {
            file,
            width,
            height,
            source,
            split: None,
            label_file: None,
            objects: Vec::new(),
        }
    }

    /// The image's file name (`a.jpg`).
    pub fn file_name(&self) -> String {
        self.file
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }

    /// The file name without its extension (`a`), the stem every format's per-image
    /// files are named by.
    pub fn stem(&self) -> String {
        self.file
            .file_stem()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }
}

impl LabelObject {
    /// An object of class `class` with only a box.
    pub fn with_box(class: usize, bbox: [f64; 4]) -> Self {
        LabelObject {
            class: Some(class),
            bbox,
            region: None,
            crowd: false,
            line: None,
        }
    }

    /// The box as semcell's [`semcell_core::BBox`] (`f32`).
    pub fn to_bbox(&self) -> semcell_core::BBox {
        let [x0, y0, x1, y1] = self.bbox;
        semcell_core::BBox::new(x0 as f32, y0 as f32, x1 as f32, y1 as f32)
    }
}
