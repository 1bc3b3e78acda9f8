//! Pascal VOC: `JPEGImages/`, `Annotations/STEM.xml` (boxes: `object` / `name`,
//! `difficult`, `bndbox` `xmin ymin xmax ymax`), and for masks palette PNGs
//! `SegmentationClass/STEM.png` (class `i + 1` of the class list, 0 background, 255
//! ignore) and `SegmentationObject/STEM.png` (instance `k` is the image's `k`-th
//! object, 0 background), with the class list in `class_names.txt` (labelme's
//! `labelme2voc` layout; `_background_` first).
//!
//! Masks are painted object by object in order, as labelme's `shapes_to_label`; ignore
//! regions are 255 in the class image and clear the object image (labelme's
//! `ins[cls == -1] = 0`), and still use up their instance number, as in labelme.

use std::path::Path;

use semcell_core::LabelImage;

use super::palette::{read_label_png, write_voc_png};
use super::{LabelObject, LabelSet, LabelledImage, Problems, ReadOptions, Region};
use crate::coco::Rle;
use crate::{IoError, Result};

/// The ignore label of VOC class masks.
pub const IGNORE_LABEL: u16 = 255;

/// PASCAL VOC's 20 classes, the class list when a folder has no `class_names.txt`
/// and the boxes name none.
pub const VOC_CLASSES: [&str; 20] = [
    "aeroplane",
    "bicycle",
    "bird",
    "boat",
    "bottle",
    "bus",
    "car",
    "cat",
    "chair",
    "cow",
    "diningtable",
    "dog",
    "horse",
    "motorbike",
    "person",
    "pottedplant",
    "sheep",
    "sofa",
    "train",
    "tvmonitor",
];

/// Reads a VOC folder: boxes from `Annotations/`, and instance masks from
/// `SegmentationObject/` + `SegmentationClass/` where present.
pub fn read(input: &Path, options: &ReadOptions, problems: &mut Problems) -> Result<LabelSet> {
    let names_file = input.join("class_names.txt");
    let classes = match &options.classes {
        Some(c) => Some(c.clone()),
        None if names_file.is_file() => Some(super::read_class_names(&names_file)?),
        None => None,
    };
    let fixed = classes.is_some();
    let mut set = LabelSet::new(classes.unwrap_or_default());
    let images_dir = input.join("JPEGImages");
    let images = super::image_files(&images_dir)?;
    if images.is_empty() {
        return Err(IoError::invalid(&images_dir, "no images"));
    }
    let seg_class = input.join("SegmentationClass");
    let seg_object = input.join("SegmentationObject");
    for file in images {
        let Ok((w, h)) = crate::image_size(&file) else {
            problems.push(&file, None, "not a readable image");
            continue;
        };
        let mut image = LabelledImage::new(file, w, h);
        let stem = image.stem();
        let xml = input.join("Annotations").join(format!("{stem}.xml"));
        if xml.is_file() {
            read_xml(&xml, &mut image, &mut set, fixed, problems);
            image.label_file = Some(xml);
        }
        let (cls, obj) = (
            seg_class.join(format!("{stem}.png")),
            seg_object.join(format!("{stem}.png")),
        );
        if obj.is_file() && cls.is_file() {
            if !fixed && set.classes.is_empty() {
                set.classes = VOC_CLASSES.iter().map(|s| s.to_string()).collect();
            }
            read_masks(&cls, &obj, &mut image, set.classes.len(), problems);
        }
        set.images.push(image);
    }
    Ok(set)
}

fn read_xml(
    xml: &Path,
    image: &mut LabelledImage,
    set: &mut LabelSet,
    fixed: bool,
    problems: &mut Problems,
) {
    let text = match std::fs::read_to_string(xml) {
        Ok(t) => t,
        Err(e) => return problems.push(xml, None, format!("cannot read: {e}")),
    };
    let doc = match roxmltree::Document::parse(&text) {
        Ok(d) => d,
        Err(e) => return problems.push(xml, Some(e.pos().row as usize), format!("not XML: {e}")),
    };
    let line = |n: roxmltree::Node| Some(doc.text_pos_at(n.range().start).row as usize);
    let child = |n: roxmltree::Node, tag: &str| {
        n.children()
            .find(|c| c.has_tag_name(tag))
            .and_then(|c| c.text())
            .map(str::trim)
            .map(str::to_string)
    };
    for object in doc.descendants().filter(|n| n.has_tag_name("object")) {
        let Some(name) = child(object, "name") else {
            problems.push(xml, line(object), "object without a name");
            continue;
        };
        let class = if fixed {
            match set.classes.iter().position(|c| *c == name) {
                Some(c) => c,
                None => {
                    problems.push(xml, line(object), format!("unknown class {name:?}"));
                    continue;
                }
            }
        } else {
            set.class_index(&name)
        };
        let Some(bndbox) = object.children().find(|c| c.has_tag_name("bndbox")) else {
            problems.push(xml, line(object), format!("{name}: no bndbox"));
            continue;
        };
        let mut b = [0.0f64; 4];
        let mut ok = true;
        for (v, tag) in b.iter_mut().zip(["xmin", "ymin", "xmax", "ymax"]) {
            match child(bndbox, tag).and_then(|t| t.parse::<f64>().ok()) {
                Some(x) if x.is_finite() => *v = x,
                _ => {
                    problems.push(
                        xml,
                        line(bndbox),
                        format!("{name}: {tag} missing or not a number"),
                    );
                    ok = false;
                }
            }
        }
        if !ok {
            continue;
        }
        let mut o = LabelObject::with_box(class, b);
        o.crowd = child(object, "difficult").is_some_and(|d| d == "1");
        o.line = line(object);
        image.objects.push(o);
    }
}

/// Instance masks from an object PNG and a class PNG: one object per instance id, its
/// class the majority class under it; 255 in the class image is an ignore region.
fn read_masks(
    cls: &Path,
    obj: &Path,
    image: &mut LabelledImage,
    n_classes: usize,
    problems: &mut Problems,
) {
    let (c, o) = match (read_label_png(cls), read_label_png(obj)) {
        (Ok(c), Ok(o)) => (c, o),
        (Err(e), _) | (_, Err(e)) => return problems.push(obj, None, e.to_string()),
    };
    if c.size() != (image.width, image.height) || o.size() != c.size() {
        return problems.push(
            obj,
            None,
            format!(
                "masks are {:?} and {:?}, the image {}x{}",
                c.size(),
                o.size(),
                image.width,
                image.height
            ),
        );
    }
    let max_id = o
        .pixels()
        .iter()
        .copied()
        .filter(|&v| v != IGNORE_LABEL)
        .max()
        .unwrap_or(0);
    let boxes = std::mem::take(&mut image.objects);
    for id in 1..=max_id {
        let mut votes = vec![0usize; n_classes + 1];
        for (&ov, &cv) in o.pixels().iter().zip(c.pixels()) {
            if ov == id && (cv as usize) <= n_classes && cv > 0 {
                votes[cv as usize] += 1;
            }
        }
        let Some((class, _)) = votes
            .iter()
            .enumerate()
            .skip(1)
            .filter(|(_, &n)| n > 0)
            .max_by_key(|(_, &n)| n)
        else {
            continue;
        };
        let mask = semcell_core::Mask::from_fn(image.width, image.height, |x, y| o.get(x, y) == id);
        let rle = Rle::from_mask(&mask);
        let [x, y, w, h] = rle.to_bbox();
        image.objects.push(LabelObject {
            class: Some(class - 1),
            bbox: [x, y, x + w, y + h],
            region: Some(Region::Mask(rle)),
            crowd: false,
            line: None,
        });
    }
    let ignore = semcell_core::Mask::from_fn(image.width, image.height, |x, y| {
        c.get(x, y) == IGNORE_LABEL
    });
    if ignore.count() > 0 {
        let rle = Rle::from_mask(&ignore);
        let [x, y, w, h] = rle.to_bbox();
        image.objects.push(LabelObject {
            class: None,
            bbox: [x, y, x + w, y + h],
            region: Some(Region::Mask(rle)),
            crowd: false,
            line: None,
        });
    }
    // The XML's objects are the instances in order (as this writer and labelme's
    // number them): keep their boxes, classes and flags, with the masks attached.
    let instances = image.objects.iter().filter(|o| o.class.is_some()).count();
    if boxes.len() == instances
        && boxes
            .iter()
            .zip(&image.objects)
            .all(|(b, m)| b.class == m.class)
    {
        let masks = std::mem::take(&mut image.objects);
        let (with_class, ignore): (Vec<_>, Vec<_>) =
            masks.into_iter().partition(|m| m.class.is_some());
        image.objects = boxes
            .into_iter()
            .zip(with_class)
            .map(|(mut b, m)| {
                b.region = m.region;
                b
            })
            .chain(ignore)
            .collect();
    } else if image.objects.is_empty() {
        image.objects = boxes;
    }
}

/// Writes `set` as a VOC folder into `dir`.
pub fn write(set: &LabelSet, dir: &Path) -> Result<()> {
    for sub in ["JPEGImages", "Annotations", "ImageSets/Main"] {
        super::make_dir(&dir.join(sub))?;
    }
    let with_masks = set
        .images
        .iter()
        .any(|i| i.objects.iter().any(|o| o.region.is_some()));
    if with_masks {
        super::make_dir(&dir.join("SegmentationClass"))?;
        super::make_dir(&dir.join("SegmentationObject"))?;
    }
    // labelme's layout: one name a line, no newline after the last.
    let names = std::iter::once("_background_")
        .chain(set.classes.iter().map(String::as_str))
        .collect::<Vec<_>>()
        .join("\n");
    super::write_text(&dir.join("class_names.txt"), &names)?;
    let mut list = String::new();
    for image in &set.images {
        let stem = image.stem();
        list.push_str(&stem);
        list.push('\n');
        super::copy_image(image, dir, &format!("JPEGImages/{}", image.file_name()))?;
        super::write_text(
            &dir.join("Annotations").join(format!("{stem}.xml")),
            &xml(set, image, with_masks),
        )?;
        if with_masks {
            let (cls, obj) = paint(image)?;
            write_voc_png(
                &dir.join("SegmentationClass").join(format!("{stem}.png")),
                &cls,
            )?;
            write_voc_png(
                &dir.join("SegmentationObject").join(format!("{stem}.png")),
                &obj,
            )?;
        }
    }
    super::write_text(&dir.join("ImageSets/Main/trainval.txt"), &list)
}

/// The class and object label images of `image` (labelme's `shapes_to_label`, then
/// `ins[cls == -1] = 0`).
pub fn paint(image: &LabelledImage) -> Result<(LabelImage, LabelImage)> {
    let (w, h) = (image.width, image.height);
    let mut cls = LabelImage::filled(w, h, 0);
    let mut obj = LabelImage::filled(w, h, 0);
    for (k, object) in image.objects.iter().enumerate() {
        let Some(region) = &object.region else {
            continue;
        };
        let id = u16::try_from(k + 1).unwrap_or(u16::MAX);
        let value = object.class.map_or(IGNORE_LABEL, |c| c as u16 + 1);
        let mask = region.to_mask(w, h);
        for ((m, c), o) in mask
            .pixels()
            .iter()
            .zip(cls.pixels_mut())
            .zip(obj.pixels_mut())
        {
            if *m {
                *c = value;
                *o = id;
            }
        }
    }
    for (c, o) in cls.pixels().iter().zip(obj.pixels_mut()) {
        if *c == IGNORE_LABEL {
            *o = 0;
        }
    }
    Ok((cls, obj))
}

fn xml(set: &LabelSet, image: &LabelledImage, segmented: bool) -> String {
    let mut s = format!(
        "<annotation>\n  <folder>JPEGImages</folder>\n  <filename>{}</filename>\n  <size>\n    <width>{}</width>\n    <height>{}</height>\n    <depth>3</depth>\n  </size>\n  <segmented>{}</segmented>\n",
        escape(&image.file_name()), image.width, image.height, segmented as u8
    );
    for o in &image.objects {
        let Some(class) = o.class else { continue };
        let [x0, y0, x1, y1] = o.bbox;
        s.push_str(&format!(
            "  <object>\n    <name>{}</name>\n    <pose>Unspecified</pose>\n    <truncated>0</truncated>\n    <difficult>{}</difficult>\n    <bndbox>\n      <xmin>{x0}</xmin>\n      <ymin>{y0}</ymin>\n      <xmax>{x1}</xmax>\n      <ymax>{y1}</ymax>\n    </bndbox>\n  </object>\n",
            escape(&set.classes[class]), o.crowd as u8
        ));
    }
    s.push_str("</annotation>\n");
    s
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
