//! labelme JSON (4.x/5.x): one file per image with `shapes` (`label`, `points`,
//! `shape_type` polygon / rectangle / circle, `group_id`), `imagePath`, `imageHeight`,
//! `imageWidth`.
//!
//! As labelme's own converters (`labelme2voc.py`, `labelme2coco.py`): shapes with the
//! same `(label, group_id)` are the parts of one instance (a `null` group is always a
//! new instance), instances are numbered in order of first appearance, and the label
//! `__ignore__` marks an ignore region (no class).

use std::path::Path;

use serde_json::{json, Value};

use super::{LabelObject, LabelSet, LabelledImage, Problems, ReadOptions, Region, Shape};
use crate::{IoError, Result};

/// labelme's label for ignore regions.
pub const IGNORE: &str = "__ignore__";

/// How far outside the image a point may lie before it is a problem: labelme lets a
/// click on the border land up to a pixel out (its examples have `375.38` in a
/// 375-row image), and rasterising clips it.
pub const POINT_TOLERANCE_PX: f64 = 1.0;

/// Reads a folder of labelme JSON files (or one file).
pub fn read(input: &Path, options: &ReadOptions, problems: &mut Problems) -> Result<LabelSet> {
    let files = if input.is_dir() {
        let entries = std::fs::read_dir(input).map_err(|e| IoError::os(input, e))?;
        let mut files: Vec<_> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.extension()
                    .is_some_and(|e| e.eq_ignore_ascii_case("json"))
            })
            .collect();
        files.sort();
        files
    } else {
        vec![input.to_path_buf()]
    };
    if files.is_empty() {
        return Err(IoError::invalid(
            input,
            "no labelme .json files in this folder",
        ));
    }
    let fixed = options.classes.is_some();
    let mut set = LabelSet::new(options.classes.clone().unwrap_or_default());
    for file in &files {
        if let Some(image) = read_file(file, &mut set, fixed, problems) {
            set.images.push(image);
        }
    }
    Ok(set)
}

/// One labelme file; `None` (with a problem) when it cannot be used at all.
fn read_file(
    file: &Path,
    set: &mut LabelSet,
    fixed_classes: bool,
    problems: &mut Problems,
) -> Option<LabelledImage> {
    let text = match std::fs::read_to_string(file) {
        Ok(t) => t,
        Err(e) => {
            problems.push(file, None, format!("cannot read: {e}"));
            return None;
        }
    };
    let doc: Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => {
            problems.push(file, Some(e.line()), format!("not JSON: {e}"));
            return None;
        }
    };
    let dir = file.parent().unwrap_or(Path::new("."));
    let Some(image_path) = doc.get("imagePath").and_then(Value::as_str) else {
        problems.push(file, None, "no imagePath");
        return None;
    };
    let image_file = dir.join(image_path.replace('\\', "/"));
    let size = match (dim(&doc, "imageWidth"), dim(&doc, "imageHeight")) {
        (Some(w), Some(h)) => Some((w, h)),
        _ => crate::image_size(&image_file).ok(),
    };
    if !image_file.is_file() {
        problems.push(file, None, format!("image {image_file:?} not found"));
    }
    let Some((width, height)) = size else {
        problems.push(
            file,
            None,
            "no imageWidth/imageHeight and no readable image",
        );
        return None;
    };
    let mut image = LabelledImage::new(image_file, width, height);
    image.label_file = Some(file.to_path_buf());
    let shapes = doc
        .get("shapes")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    // (label, group) of each object, to join the parts of one instance.
    let mut keys: Vec<Option<(String, i64)>> = Vec::new();
    for (i, s) in shapes.iter().enumerate() {
        let place = format!("shapes[{i}]");
        let Some(label) = s.get("label").and_then(Value::as_str) else {
            problems.push(file, None, format!("{place}: no label"));
            continue;
        };
        let shape = match parse_shape(s) {
            Ok(shape) => shape,
            Err(why) => {
                problems.push(file, None, format!("{place} ({label}): {why}"));
                continue;
            }
        };
        let [x0, y0, x1, y1] = shape.extent();
        let (wf, hf) = (
            width as f64 + POINT_TOLERANCE_PX,
            height as f64 + POINT_TOLERANCE_PX,
        );
        if x0 < -POINT_TOLERANCE_PX || y0 < -POINT_TOLERANCE_PX || x1 > wf || y1 > hf {
            problems.push(
                file,
                None,
                format!("{place} ({label}): points out of the {width}x{height} image ({x0}, {y0}, {x1}, {y1})"),
            );
        }
        let class = if label == IGNORE {
            None
        } else if fixed_classes {
            match set.classes.iter().position(|c| c == label) {
                Some(c) => Some(c),
                None => {
                    problems.push(file, None, format!("{place}: unknown class {label:?}"));
                    continue;
                }
            }
        } else {
            Some(set.class_index(label))
        };
        let key = s
            .get("group_id")
            .and_then(Value::as_i64)
            .map(|g| (label.to_string(), g));
        let joined = key
            .as_ref()
            .and_then(|k| keys.iter().position(|o| o.as_ref() == Some(k)));
        match joined {
            Some(at) => {
                let object = &mut image.objects[at];
                if let Some(Region::Shapes(parts)) = &mut object.region {
                    parts.push(shape);
                    object.bbox = union(object.bbox, [x0, y0, x1, y1]);
                }
            }
            None => {
                keys.push(key);
                image.objects.push(LabelObject {
                    class,
                    bbox: [x0, y0, x1, y1],
                    region: Some(Region::Shapes(vec![shape])),
                    crowd: false,
                    line: Some(i + 1),
                });
            }
        }
    }
    Some(image)
}

fn dim(doc: &Value, key: &str) -> Option<u32> {
    doc.get(key)
        .and_then(Value::as_u64)
        .and_then(|v| u32::try_from(v).ok())
}

fn union(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].max(b[3]),
    ]
}

/// A shape's geometry, or why it is unusable.
fn parse_shape(s: &Value) -> std::result::Result<Shape, String> {
    let points: Vec<[f64; 2]> = s
        .get("points")
        .and_then(Value::as_array)
        .ok_or("no points")?
        .iter()
        .map(|p| match p.as_array().map(|a| a.as_slice()) {
            Some([x, y]) => match (x.as_f64(), y.as_f64()) {
                (Some(x), Some(y)) if x.is_finite() && y.is_finite() => Ok([x, y]),
                _ => Err(format!("point {p} is not two numbers")),
            },
            _ => Err(format!("point {p} is not [x, y]")),
        })
        .collect::<std::result::Result<_, _>>()?;
    let kind = s
        .get("shape_type")
        .and_then(Value::as_str)
        .unwrap_or("polygon");
    match (kind, points.as_slice()) {
        ("polygon", p) if p.len() > 2 => Ok(Shape::Polygon(points)),
        ("polygon", p) => Err(format!(
            "a polygon needs more than 2 points, got {}",
            p.len()
        )),
        ("rectangle", [a, b]) => Ok(Shape::Rectangle(*a, *b)),
        ("circle", [c, e]) => Ok(Shape::Circle {
            center: *c,
            edge: *e,
        }),
        ("rectangle" | "circle", p) => Err(format!("a {kind} needs 2 points, got {}", p.len())),
        (other, _) => Err(format!(
            "shape_type {other:?} is not supported (polygon, rectangle, circle)"
        )),
    }
}

/// Writes `set` as labelme files into `dir`: `STEM.json` beside a copy of each image.
/// Objects with only a box (or a pixel mask, which labelme 4 cannot hold) become
/// rectangles.
pub fn write(set: &LabelSet, dir: &Path) -> Result<()> {
    let mut boxed = 0usize;
    for image in &set.images {
        let name = image.file_name();
        super::copy_image(image, dir, &name)?;
        let mut shapes = Vec::new();
        let mut group = 0i64;
        for object in &image.objects {
            let label = match object.class {
                Some(c) => set.classes[c].as_str(),
                None => IGNORE,
            };
            let parts: Vec<Shape> = match &object.region {
                Some(Region::Shapes(parts)) => parts.clone(),
                _ => {
                    boxed += 1;
                    let [x0, y0, x1, y1] = object.bbox;
                    vec![Shape::Rectangle([x0, y0], [x1, y1])]
                }
            };
            let group_id = (parts.len() > 1).then(|| {
                group += 1;
                group - 1
            });
            for part in parts {
                let (kind, points) = match part {
                    Shape::Polygon(p) => ("polygon", p),
                    Shape::Rectangle(a, b) => ("rectangle", vec![a, b]),
                    Shape::Circle { center, edge } => ("circle", vec![center, edge]),
                };
                shapes.push(json!({
                    "label": label,
                    "points": points,
                    "group_id": group_id,
                    "shape_type": kind,
                    "flags": {},
                }));
            }
        }
        let doc = json!({
            "version": "5.0.1",
            "flags": {},
            "shapes": shapes,
            "imagePath": name,
            "imageData": null,
            "imageHeight": image.height,
            "imageWidth": image.width,
        });
        let text =
            serde_json::to_string_pretty(&doc).map_err(|e| IoError::invalid(dir, e.to_string()))?;
        super::write_text(&dir.join(format!("{}.json", image.stem())), &text)?;
    }
    if boxed > 0 {
        tracing::info!(
            objects = boxed,
            "written as labelme rectangles (no drawn shape)"
        );
    }
    Ok(())
}
