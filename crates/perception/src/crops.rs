//! The segmenter's training set from labelled photos (the design's step between the
//! detector and the segmenter): every labelled object with a mask is cut out of its
//! photo with a margin (`PixelWindow::from_box`), resized to the segmenter's input and
//! written as an image + VOC palette mask pair.
//!
//! # Coordinate system
//! Crop pixel `(i, j)` of an `N x N` output reads crop-window position
//! `((i + 0.5) W / N - 0.5, (j + 0.5) H / N - 0.5)`: the image bilinearly
//! ([`crate::resize_bilinear`], OpenCV's `INTER_LINEAR`), the mask at the window pixel
//! containing that centre, `floor((i + 0.5) W / N)` (nearest; labels are not blended).

use std::path::Path;

use semcell_core::{LabelImage, PixelWindow};
use semcell_io::labels::palette::write_voc_png;
use semcell_io::labels::LabelSet;
use semcell_io::IoError;

/// How crops are made.
#[derive(Debug, Clone, serde::Serialize)]
pub struct CropConfig {
    /// Output side in pixels (DeepLabV3's input is 257).
    pub size: u32,
    /// Margin added on each side, as a fraction of the box's width and height.
    pub margin_frac: f32,
}

impl Default for CropConfig {
    fn default() -> Self {
        CropConfig {
            size: 257,
            margin_frac: 0.1,
        }
    }
}

/// What [`write_crops`] wrote.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct CropCount {
    /// Image + mask pairs written.
    pub crops: usize,
    /// Objects skipped because they have no mask.
    pub without_mask: usize,
    /// Objects skipped because their box lies outside the image.
    pub outside: usize,
}

/// One crop's entry in `crops.json`.
#[derive(Debug, serde::Serialize)]
struct Entry {
    /// The file name in `[SPLIT/]JPEGImages/` and `[SPLIT/]SegmentationClass/`.
    file: String,
    /// The photo's split, when it has one.
    split: Option<String>,
    source_image: String,
    object: usize,
    class: String,
    window: [u32; 4],
}

/// Writes the crops of every object of `set` with a mask into the folder `out`
/// (atomically): `[SPLIT/]JPEGImages/STEM_K.png`, `[SPLIT/]SegmentationClass/STEM_K.png`
/// (under the image's split when it has one; the object's
/// class `i + 1`, 0 elsewhere, 255 where an ignore region covers it),
/// `class_names.txt` (`_background_` first) and `crops.json` (config, counts, and per
/// crop its file name, split, photo, object index, class and window
/// `[x0, y0, width, height]`).
pub fn write_crops(set: &LabelSet, config: &CropConfig, out: &Path) -> Result<CropCount, IoError> {
    semcell_io::atomic_dir(out, |dir| {
        let mut count = CropCount::default();
        let mut entries = Vec::new();
        for image in &set.images {
            let objects: Vec<_> = image
                .objects
                .iter()
                .enumerate()
                .filter(|(_, o)| o.class.is_some())
                .collect();
            if objects.is_empty() {
                continue;
            }
            // Images of a split (train, valid) go to that split's sub-folder.
            let base = match &image.split {
                Some(split) => dir.join(split),
                None => dir.to_path_buf(),
            };
            for sub in ["JPEGImages", "SegmentationClass"] {
                std::fs::create_dir_all(base.join(sub))
                    .map_err(|e| IoError::os(base.join(sub), e))?;
            }
            let photo = semcell_io::read_color(&image.file)?;
            let (w, h) = photo.size();
            let ignore: Vec<_> = image
                .objects
                .iter()
                .filter(|o| o.class.is_none())
                .filter_map(|o| o.region.as_ref().map(|r| r.to_mask(w, h)))
                .collect();
            for (k, object) in objects {
                let (Some(class), Some(region)) = (object.class, &object.region) else {
                    count.without_mask += 1;
                    continue;
                };
                let Some(window) =
                    PixelWindow::from_box(&object.to_bbox(), config.margin_frac, w, h)
                else {
                    count.outside += 1;
                    continue;
                };
                let mask = region.to_mask(w, h);
                let value = class as u16 + 1;
                let labels = LabelImage::from_fn(window.width, window.height, |x, y| {
                    let (fx, fy) = (x + window.x0, y + window.y0);
                    if ignore.iter().any(|m| m.get(fx, fy)) {
                        semcell_io::labels::voc::IGNORE_LABEL
                    } else if mask.get(fx, fy) {
                        value
                    } else {
                        0
                    }
                });
                let crop = photo
                    .crop(&window)
                    .map_err(|e| IoError::invalid(&image.file, e.to_string()))?;
                let name = format!("{}_{k}.png", image.stem());
                let n = config.size;
                semcell_io::write_color_png(
                    base.join("JPEGImages").join(&name),
                    &crate::resize_bilinear(&crop, n, n),
                )?;
                write_voc_png(
                    &base.join("SegmentationClass").join(&name),
                    &resize_nearest(&labels, n, n),
                )?;
                entries.push(Entry {
                    file: name,
                    split: image.split.clone(),
                    source_image: image.file.display().to_string(),
                    object: k,
                    class: set.classes[class].clone(),
                    window: [window.x0, window.y0, window.width, window.height],
                });
                count.crops += 1;
            }
        }
        let names = std::iter::once("_background_")
            .chain(set.classes.iter().map(String::as_str))
            .collect::<Vec<_>>()
            .join("\n");
        std::fs::write(dir.join("class_names.txt"), names).map_err(|e| IoError::os(dir, e))?;
        let index = serde_json::json!({"config": config, "count": count, "crops": entries});
        std::fs::write(
            dir.join("crops.json"),
            serde_json::to_string_pretty(&index).unwrap_or_default(),
        )
        .map_err(|e| IoError::os(dir, e))?;
        Ok(count)
    })
}

/// Nearest-neighbour resize of a label image: output pixel `i` reads input
/// `floor((i + 0.5) * src / dst)` (the pixel containing the mapped centre).
pub fn resize_nearest(labels: &LabelImage, width: u32, height: u32) -> LabelImage {
    let (sw, sh) = labels.size();
    let pick = |d: u32, src: u32, dst: u32| {
        (((d as f64 + 0.5) * src as f64 / dst as f64) as u32).min(src - 1)
    };
    LabelImage::from_fn(width, height, |x, y| {
        labels.get(pick(x, sw, width), pick(y, sh, height))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_io::labels::{LabelObject, LabelledImage, Region, Shape};

    #[test]
    fn nearest_resize_reads_the_pixel_under_each_centre() {
        let l = LabelImage::from_vec(3, 1, vec![1, 2, 3]).unwrap();
        // 3 -> 6: centres 0.25, 0.75, 1.25, ... map to pixels 0 0 1 1 2 2.
        assert_eq!(resize_nearest(&l, 6, 1).pixels(), &[1, 1, 2, 2, 3, 3]);
        // 3 -> 2: centres 0.75 and 2.25.
        assert_eq!(resize_nearest(&l, 2, 1).pixels(), &[1, 3]);
    }

    #[test]
    fn crops_hold_the_object_and_its_class() {
        let dir = tempfile::tempdir().unwrap();
        let photo = dir.path().join("p.png");
        semcell_io::write_color_png(
            &photo,
            &semcell_core::Image::filled(40, 30, [200u8, 10, 10]),
        )
        .unwrap();
        let mut set = LabelSet::new(vec!["a".into(), "b".into()]);
        let mut image = LabelledImage::new(&photo, 40, 30);
        let mut o = LabelObject::with_box(1, [10.0, 10.0, 20.0, 20.0]);
        o.region = Some(Region::Shapes(vec![Shape::Rectangle(
            [10.0, 10.0],
            [19.0, 19.0],
        )]));
        image.objects.push(o);
        image
            .objects
            .push(LabelObject::with_box(0, [0.0, 0.0, 5.0, 5.0]));
        set.images.push(image);
        let out = dir.path().join("crops");
        let config = CropConfig {
            size: 24,
            margin_frac: 0.5,
        };
        let count = write_crops(&set, &config, &out).unwrap();
        assert_eq!(
            count,
            CropCount {
                crops: 1,
                without_mask: 1,
                outside: 0
            }
        );
        // Window 5..25 (20 px) around the 10-px box; resized to 24: the object's
        // columns 10..=19 (window columns 5..=14) become output columns 6..=17.
        let mask =
            semcell_io::labels::palette::read_label_png(&out.join("SegmentationClass/p_0.png"))
                .unwrap();
        assert_eq!(mask.size(), (24, 24));
        let row: Vec<u16> = mask.row(12).to_vec();
        assert_eq!(row.iter().filter(|&&v| v == 2).count(), 12, "{row:?}");
        assert_eq!((row[5], row[6], row[17], row[18]), (0, 2, 2, 0));
        let img = semcell_io::read_color(out.join("JPEGImages/p_0.png")).unwrap();
        assert_eq!(img.get(0, 0), [200, 10, 10]);
        let names = std::fs::read_to_string(out.join("class_names.txt")).unwrap();
        assert_eq!(names, "_background_\na\nb");
    }
}
