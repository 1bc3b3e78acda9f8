//! COCO instances JSON as a label format, over [`crate::coco`]: a folder with
//! `annotations.json` and the images under `JPEGImages/` (labelme's `labelme2coco`
//! layout), or any instances file whose `file_name`s are relative to its folder.
//!
//! Written as labelme's converter writes it: drawn shapes become polygon lists (a
//! rectangle its four corners, a circle labelme's polygon), pixel masks compressed
//! RLE, and `area` and `bbox` come from the instance's pixels (pycocotools' `area` and
//! `toBbox` of the Pillow-rasterised mask). Ignore regions are left out.

use std::collections::HashMap;
use std::path::Path;

use serde_json::Map;

use super::{LabelObject, LabelSet, LabelledImage, Problems, ReadOptions, Region, Shape};
use crate::coco::{self, Annotation, Category, ImageInfo, Rle, Segmentation};
use crate::{IoError, Result};

/// The instances file's name in a folder.
pub const ANNOTATIONS: &str = "annotations.json";

/// Reads a COCO instances file (or a folder holding `annotations.json`).
pub fn read(input: &Path, options: &ReadOptions, problems: &mut Problems) -> Result<LabelSet> {
    let file = if input.is_dir() {
        input.join(ANNOTATIONS)
    } else {
        input.to_path_buf()
    };
    let ds = coco::read_dataset(&file).map_err(|e| IoError::invalid(&file, e.to_string()))?;
    let dir = file.parent().unwrap_or(Path::new("."));
    let mut categories = ds.categories.clone();
    categories.sort_by_key(|c| c.id);
    let mut set = LabelSet::new(options.classes.clone().unwrap_or_default());
    let mut class_of: HashMap<i64, usize> = HashMap::new();
    for c in &categories {
        if c.name == "_background_" {
            continue;
        }
        if options.classes.is_some() && !set.classes.contains(&c.name) {
            problems.push(
                &file,
                None,
                format!("category {} {:?} is not in the class list", c.id, c.name),
            );
            continue;
        }
        class_of.insert(c.id, set.class_index(&c.name));
    }
    let mut index_of: HashMap<i64, usize> = HashMap::new();
    for info in &ds.images {
        let image_file = dir.join(&info.file_name);
        if !image_file.is_file() {
            problems.push(
                &file,
                None,
                format!("image {} {:?} not found", info.id, image_file),
            );
        }
        let size = match (info.width, info.height) {
            (Some(w), Some(h)) => Some((w, h)),
            _ => crate::image_size(&image_file).ok(),
        };
        let Some((w, h)) = size else {
            problems.push(
                &file,
                None,
                format!("image {}: no width/height and no readable image", info.id),
            );
            continue;
        };
        if index_of.insert(info.id, set.images.len()).is_some() {
            problems.push(&file, None, format!("image id {} appears twice", info.id));
        }
        let mut image = LabelledImage::new(image_file, w, h);
        image.label_file = Some(file.clone());
        set.images.push(image);
    }
    for (n, ann) in ds.annotations.iter().enumerate() {
        let place = format!("annotations[{n}] (id {})", ann.id);
        let Some(&at) = index_of.get(&ann.image_id) else {
            problems.push(
                &file,
                None,
                format!("{place}: unknown image_id {}", ann.image_id),
            );
            continue;
        };
        let Some(&class) = class_of.get(&ann.category_id) else {
            problems.push(
                &file,
                None,
                format!("{place}: unknown category_id {}", ann.category_id),
            );
            continue;
        };
        let image = &mut set.images[at];
        let region = match &ann.segmentation {
            Some(Segmentation::Polygons(parts)) => Some(Region::Shapes(
                parts
                    .iter()
                    .map(|p| Shape::Polygon(p.chunks_exact(2).map(|c| [c[0], c[1]]).collect()))
                    .collect(),
            )),
            Some(Segmentation::Rle(json)) => match json.to_rle() {
                Ok(rle) if (rle.width, rle.height) == (image.width, image.height) => {
                    Some(Region::Mask(rle))
                }
                Ok(rle) => {
                    problems.push(
                        &file,
                        None,
                        format!(
                            "{place}: RLE is {}x{}, the image {}x{}",
                            rle.width, rle.height, image.width, image.height
                        ),
                    );
                    None
                }
                Err(e) => {
                    problems.push(&file, None, format!("{place}: {e}"));
                    None
                }
            },
            None => None,
        };
        let bbox = match (ann.bbox, &region) {
            (Some([x, y, w, h]), _) => [x, y, x + w, y + h],
            (None, Some(Region::Mask(rle))) => xywh_to_corners(rle.to_bbox()),
            (None, Some(Region::Shapes(parts))) => parts.iter().map(Shape::extent).fold(
                [f64::MAX, f64::MAX, f64::MIN, f64::MIN],
                |a, b| {
                    [
                        a[0].min(b[0]),
                        a[1].min(b[1]),
                        a[2].max(b[2]),
                        a[3].max(b[3]),
                    ]
                },
            ),
            (None, None) => {
                problems.push(
                    &file,
                    None,
                    format!("{place}: neither bbox nor segmentation"),
                );
                continue;
            }
        };
        image.objects.push(LabelObject {
            class: Some(class),
            bbox,
            region,
            crowd: ann.iscrowd.unwrap_or(false),
            line: Some(n + 1),
        });
    }
    Ok(set)
}

fn xywh_to_corners([x, y, w, h]: [f64; 4]) -> [f64; 4] {
    [x, y, x + w, y + h]
}

/// The COCO instances dataset of `set`: image and annotation ids from 1, category `i`
/// of the class list has id `i + 1` (0 is left for the background, as labelme's
/// exports do), `file_name` as given by `file_name`.
pub fn to_coco(set: &LabelSet, file_name: impl Fn(&LabelledImage) -> String) -> coco::Dataset {
    let mut ds = coco::Dataset {
        categories: set
            .classes
            .iter()
            .enumerate()
            .map(|(i, name)| Category {
                id: i as i64 + 1,
                name: name.clone(),
                supercategory: None,
                extra: Map::new(),
            })
            .collect(),
        ..Default::default()
    };
    for (i, image) in set.images.iter().enumerate() {
        let image_id = i as i64 + 1;
        ds.images.push(ImageInfo {
            id: image_id,
            width: Some(image.width),
            height: Some(image.height),
            file_name: file_name(image),
            extra: Map::new(),
        });
        for object in &image.objects {
            let Some(class) = object.class else { continue };
            let (segmentation, area, bbox) = match &object.region {
                Some(region) => {
                    let rle = match region {
                        Region::Mask(rle) => rle.clone(),
                        Region::Shapes(_) => {
                            Rle::from_mask(&region.to_mask(image.width, image.height))
                        }
                    };
                    let segmentation = match region {
                        Region::Mask(rle) => Segmentation::from_rle(rle),
                        Region::Shapes(parts) => Segmentation::Polygons(
                            parts
                                .iter()
                                .map(|s| s.to_polygon().into_iter().flatten().collect())
                                .collect(),
                        ),
                    };
                    (Some(segmentation), rle.area() as f64, rle.to_bbox())
                }
                None => {
                    let [x0, y0, x1, y1] = object.bbox;
                    (None, (x1 - x0) * (y1 - y0), [x0, y0, x1 - x0, y1 - y0])
                }
            };
            ds.annotations.push(Annotation {
                id: ds.annotations.len() as i64 + 1,
                image_id,
                category_id: class as i64 + 1,
                segmentation,
                area: Some(area),
                bbox: Some(bbox),
                iscrowd: Some(object.crowd),
                extra: Map::new(),
            });
        }
    }
    ds
}

/// Writes `set` into `dir`: `annotations.json` and the images under `JPEGImages/`.
pub fn write(set: &LabelSet, dir: &Path) -> Result<()> {
    for image in &set.images {
        super::copy_image(image, dir, &format!("JPEGImages/{}", image.file_name()))?;
    }
    let ds = to_coco(set, |image| format!("JPEGImages/{}", image.file_name()));
    let path = dir.join(ANNOTATIONS);
    coco::write_dataset(&path, &ds).map_err(|e| IoError::invalid(&path, e.to_string()))
}
