//! Rendered views as a labelled detection dataset, to teach a detector the cell's own
//! objects (issue 11): every visible static object and tool of a view becomes a box of
//! its class, from the exact instance labels (`VisibleInstance::bbox`, the bounds of
//! its visible pixels). Floor and walls are not objects and are left out. Crops of a
//! view (the search windows the online stage hands its detector) are labelled the same
//! way from the instance labels under the window ([`labelled_crop`]).

use std::path::Path;

use semcell_core::{PixelWindow, RgbImage};
use semcell_io::labels::{LabelObject, LabelledImage};

use crate::layout::class_names;
use crate::{frame_name, SynthCell, SynthError};

/// The classes a detector is taught: [`class_names`] without floor and wall, in that
/// order (statics, then tools).
pub fn detector_classes() -> Vec<String> {
    class_names()
        .into_iter()
        .filter(|c| *c != "floor" && *c != "wall")
        .map(String::from)
        .collect()
}

/// Writes the colour image of every view of `cell` into `images` as
/// `{prefix}-frame-NNNNNN.png` and returns them as labelled images of `split`: one box per
/// visible object of a [`detector_classes`] class with at least `min_pixels` pixels.
pub fn labelled_views(
    cell: &SynthCell,
    images: &Path,
    prefix: &str,
    split: &str,
    min_pixels: usize,
) -> Result<Vec<LabelledImage>, SynthError> {
    let classes = detector_classes();
    std::fs::create_dir_all(images).map_err(|source| SynthError::Write {
        path: images.to_path_buf(),
        source,
    })?;
    let mut out = Vec::with_capacity(cell.frames.len());
    for (i, f) in cell.frames.iter().enumerate() {
        let path = images.join(format!("{prefix}-{}.png", frame_name(i)));
        semcell_io::write_color_png(&path, &f.frame.color)?;
        let (w, h) = f.frame.color.size();
        let mut image = LabelledImage::new(path, w, h);
        image.split = Some(split.to_string());
        for v in f.visible.iter().filter(|v| v.pixels >= min_pixels) {
            let name = cell.classes.name(v.class_id).unwrap_or_default();
            let Some(class) = classes.iter().position(|c| c == name) else {
                continue;
            };
            let b = v.bbox;
            image.objects.push(LabelObject {
                class: Some(class),
                bbox: [b.x0 as f64, b.y0 as f64, b.x1 as f64, b.y1 as f64],
                region: None,
                crowd: false,
                line: None,
            });
        }
        out.push(image);
    }
    Ok(out)
}

/// Writes `color` (a crop of view `frame` of `cell` under `window`, as a detector is
/// handed it) to `path` and returns it as a labelled image of `split`: one box per
/// object of a [`detector_classes`] class with at least `min_pixels` pixels inside the
/// window, the bounds of those pixels from the exact instance labels, in crop pixels
/// (`x_crop = x - window.x0`, Eq. 4.3-4.4).
pub fn labelled_crop(
    cell: &SynthCell,
    frame: usize,
    window: &PixelWindow,
    color: &RgbImage,
    path: &Path,
    split: &str,
    min_pixels: usize,
) -> Result<LabelledImage, SynthError> {
    let classes = detector_classes();
    let f = &cell.frames[frame];
    semcell_io::write_color_png(path, color)?;
    let mut image = LabelledImage::new(path.to_path_buf(), window.width, window.height);
    image.split = Some(split.to_string());
    // id -> (pixels, x0, y0, x1, y1) in crop pixels.
    let mut seen: std::collections::BTreeMap<u16, (usize, u32, u32, u32, u32)> = Default::default();
    for y in 0..window.height {
        for x in 0..window.width {
            let id = f.instance_labels.get(x + window.x0, y + window.y0);
            if id == 0 {
                continue;
            }
            let e = seen.entry(id).or_insert((0, x, y, x + 1, y + 1));
            *e = (
                e.0 + 1,
                e.1.min(x),
                e.2.min(y),
                e.3.max(x + 1),
                e.4.max(y + 1),
            );
        }
    }
    for v in &f.visible {
        let Some(&(_, x0, y0, x1, y1)) = seen.get(&v.id).filter(|e| e.0 >= min_pixels) else {
            continue;
        };
        let name = cell.classes.name(v.class_id).unwrap_or_default();
        let Some(class) = classes.iter().position(|c| c == name) else {
            continue;
        };
        image.objects.push(LabelObject {
            class: Some(class),
            bbox: [x0 as f64, y0 as f64, x1 as f64, y1 as f64],
            region: None,
            crowd: false,
            line: None,
        });
    }
    Ok(image)
}
