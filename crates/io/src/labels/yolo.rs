//! YOLO labels: one `STEM.txt` per image, a line per object, numbers normalised by the
//! image's width and height.
//!
//! - Darknet / YOLO_mark ([`read_darknet`], [`write_darknet`]): `class cx cy w h`,
//!   class names in `obj.names` (one a line), `obj.data` (`classes`, `train`, `valid`,
//!   `names`, `backup`), `train.txt` listing the images; images and labels side by side
//!   (`img/`).
//! - ultralytics ([`super::ultralytics`]) shares the lines, with polygons
//!   `class x1 y1 x2 y2 ...` besides boxes.
//!
//! # Units
//! `cx = (x0 + x1) / 2 / W`, `w = (x1 - x0) / W` (and the same in `y` with `H`); polygon
//! points `x / W`, `y / H`.

use std::path::{Path, PathBuf};

use super::{LabelObject, LabelSet, LabelledImage, Problems, ReadOptions, Region, Shape};
use crate::{IoError, Result};

/// How far a normalised coordinate may stray outside `[0, 1]` before it is a problem
/// (labelling tools write 6 decimals, so a box on the border can round past it).
pub const RANGE_TOLERANCE: f64 = 1e-6;

/// Reads a Darknet / YOLO_mark folder.
pub fn read_darknet(
    input: &Path,
    options: &ReadOptions,
    problems: &mut Problems,
) -> Result<LabelSet> {
    let classes = match &options.classes {
        Some(c) => c.clone(),
        None => {
            let names = ["obj.names", "classes.txt", "classes.names"]
                .iter()
                .map(|n| input.join(n))
                .find(|p| p.is_file())
                .ok_or_else(|| {
                    IoError::invalid(
                        input,
                        "no obj.names (or classes.txt): the class list is needed",
                    )
                })?;
            super::read_class_names(&names)?
        }
    };
    let mut set = LabelSet::new(classes);
    let mut images = Vec::new();
    collect_images(input, &mut images)?;
    for file in images {
        let label = file.with_extension("txt");
        if let Some(image) = read_image(&file, &label, set.classes.len(), false, problems) {
            set.images.push(image);
        }
    }
    orphan_labels(input, problems)?;
    Ok(set)
}

/// Images under `dir`, recursively, sorted.
pub(super) fn collect_images(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    let entries = std::fs::read_dir(dir).map_err(|e| IoError::os(dir, e))?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            collect_images(&p, out)?;
        } else if super::is_image(&p) {
            out.push(p);
        }
    }
    Ok(())
}

/// Label files under `dir` with no image of the same stem beside them.
fn orphan_labels(dir: &Path, problems: &mut Problems) -> Result<()> {
    let entries = std::fs::read_dir(dir).map_err(|e| IoError::os(dir, e))?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            orphan_labels(&p, problems)?;
        } else if p.extension().is_some_and(|e| e == "txt") && !is_list(&p) {
            let has_image = ["jpg", "jpeg", "png", "bmp", "JPG", "JPEG", "PNG"]
                .iter()
                .any(|e| p.with_extension(e).is_file());
            if !has_image {
                problems.push(&p, None, "label file without an image");
            }
        }
    }
    Ok(())
}

/// Darknet's list and name files, which are not label files.
fn is_list(p: &Path) -> bool {
    let name = p
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    matches!(
        name.as_str(),
        "train.txt" | "valid.txt" | "val.txt" | "test.txt" | "classes.txt"
    )
}

/// One image and its label file (absent: an image without objects).
pub(super) fn read_image(
    file: &Path,
    label: &Path,
    nc: usize,
    polygons: bool,
    problems: &mut Problems,
) -> Option<LabelledImage> {
    let (w, h) = match crate::image_size(file) {
        Ok(size) => size,
        Err(e) => {
            problems.push(file, None, format!("not a readable image: {e}"));
            return None;
        }
    };
    let mut image = LabelledImage::new(file, w, h);
    if !label.is_file() {
        return Some(image);
    }
    image.label_file = Some(label.to_path_buf());
    let text = match std::fs::read_to_string(label) {
        Ok(t) => t,
        Err(e) => {
            problems.push(label, None, format!("cannot read: {e}"));
            return Some(image);
        }
    };
    let mut seen: Vec<(String, usize)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let canonical = t.split_whitespace().collect::<Vec<_>>().join(" ");
        if let Some((_, first)) = seen.iter().find(|(s, _)| *s == canonical) {
            problems.push(label, Some(n), format!("duplicate of line {first}"));
            continue;
        }
        seen.push((canonical, n));
        match parse_line(t, nc, polygons, w, h) {
            Ok(mut object) => {
                object.line = Some(n);
                image.objects.push(object);
            }
            Err(why) => problems.push(label, Some(n), why),
        }
    }
    Some(image)
}

/// One label line as an object in pixels, or what is wrong with it.
pub fn parse_line(
    line: &str,
    nc: usize,
    polygons: bool,
    w: u32,
    h: u32,
) -> std::result::Result<LabelObject, String> {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let class: usize = match tokens[0].parse::<i64>() {
        Ok(c) if c >= 0 && (c as usize) < nc => c as usize,
        Ok(c) => return Err(format!("class id {c} out of range (0..{nc})")),
        Err(_) => return Err(format!("class id {:?} is not an integer", tokens[0])),
    };
    let values: Vec<f64> = tokens[1..]
        .iter()
        .map(|t| {
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("{t:?} is not a number"))
        })
        .collect::<std::result::Result<_, _>>()?;
    let out = |v: f64| !(-RANGE_TOLERANCE..=1.0 + RANGE_TOLERANCE).contains(&v);
    let (wf, hf) = (w as f64, h as f64);
    if values.len() == 4 {
        let [cx, cy, bw, bh] = [values[0], values[1], values[2], values[3]];
        if bw <= 0.0 || bh <= 0.0 {
            return Err(format!("box size {bw} x {bh} is not positive"));
        }
        let edges = [cx - bw / 2.0, cy - bh / 2.0, cx + bw / 2.0, cy + bh / 2.0];
        if [cx, cy, bw, bh].into_iter().chain(edges).any(out) {
            return Err(format!(
                "box {cx} {cy} {bw} {bh} is outside the image (0..1)"
            ));
        }
        let bbox = [
            (cx - bw / 2.0) * wf,
            (cy - bh / 2.0) * hf,
            (cx + bw / 2.0) * wf,
            (cy + bh / 2.0) * hf,
        ];
        return Ok(LabelObject::with_box(class, bbox));
    }
    if !polygons {
        return Err(format!(
            "expected `class cx cy w h`, got {} numbers",
            values.len()
        ));
    }
    if values.len() < 6 || !values.len().is_multiple_of(2) {
        return Err(format!(
            "expected a box (4 numbers) or a polygon (3 or more x y pairs), got {} numbers",
            values.len()
        ));
    }
    if let Some(v) = values.iter().find(|v| out(**v)) {
        return Err(format!(
            "polygon coordinate {v} is outside the image (0..1)"
        ));
    }
    let points: Vec<[f64; 2]> = values
        .chunks_exact(2)
        .map(|p| [p[0] * wf, p[1] * hf])
        .collect();
    let mut object = LabelObject::with_box(class, super::extent(&points));
    object.region = Some(Region::Shapes(vec![Shape::Polygon(points)]));
    Ok(object)
}

/// The YOLO line of `object` in `image`: a polygon when it has drawn shapes (the
/// largest part, as a line holds one polygon; a rectangle's corners, a circle's
/// polygon) and `polygons` is set, else its box.
pub fn line_of(image: &LabelledImage, object: &LabelObject, polygons: bool) -> Option<String> {
    let class = object.class?;
    if polygons {
        let (w, h) = (image.width as f64, image.height as f64);
        if let Some(Region::Shapes(parts)) = &object.region {
            let largest = parts
                .iter()
                .map(Shape::to_polygon)
                .max_by(|a, b| polygon_area(a).total_cmp(&polygon_area(b)))?;
            let mut s = class.to_string();
            for [x, y] in largest {
                s.push_str(&format!(" {} {}", x / w, y / h));
            }
            return Some(s);
        }
    }
    Some(object_line(image, object))
}

/// The Darknet box line `class cx cy w h` of `object` (class 0 for an ignore region).
pub fn object_line(image: &LabelledImage, object: &LabelObject) -> String {
    let (w, h) = (image.width as f64, image.height as f64);
    let [x0, y0, x1, y1] = object.bbox;
    format!(
        "{} {} {} {} {}",
        object.class.unwrap_or(0),
        (x0 + x1) / 2.0 / w,
        (y0 + y1) / 2.0 / h,
        (x1 - x0) / w,
        (y1 - y0) / h
    )
}

fn polygon_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum::<f64>()
        .abs()
        / 2.0
}

pub(super) fn label_text(image: &LabelledImage, polygons: bool) -> String {
    let mut text = String::new();
    for o in &image.objects {
        if let Some(line) = line_of(image, o, polygons) {
            text.push_str(&line);
            text.push('\n');
        }
    }
    text
}

/// Writes `set` as a Darknet folder: `obj.names`, `obj.data`, `img/` with images and
/// box labels, `train.txt` (and `valid.txt` for images of a validation split).
pub fn write_darknet(set: &LabelSet, dir: &Path) -> Result<()> {
    super::make_dir(&dir.join("img"))?;
    super::write_text(&dir.join("obj.names"), &(set.classes.join("\n") + "\n"))?;
    let (mut train, mut valid) = (String::new(), String::new());
    for image in &set.images {
        let name = format!("img/{}", image.file_name());
        super::copy_image(image, dir, &name)?;
        super::write_text(
            &dir.join(format!("img/{}.txt", image.stem())),
            &label_text(image, false),
        )?;
        let list = if matches!(image.split.as_deref(), Some("valid" | "val" | "test")) {
            &mut valid
        } else {
            &mut train
        };
        list.push_str(&name);
        list.push('\n');
    }
    super::write_text(&dir.join("train.txt"), &train)?;
    let valid_list = if valid.is_empty() {
        "train.txt"
    } else {
        "valid.txt"
    };
    if !valid.is_empty() {
        super::write_text(&dir.join("valid.txt"), &valid)?;
    }
    let data = format!("classes = {}\ntrain = train.txt\nvalid = {valid_list}\nnames = obj.names\nbackup = backup/\n", set.classes.len());
    super::write_text(&dir.join("obj.data"), &data)
}
