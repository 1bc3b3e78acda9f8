//! Rendered views as a labelled detection dataset, to teach a detector the cell's own
//! objects (issue 11): every visible static object and tool of a view becomes a box of
//! its class, from the exact instance labels (`VisibleInstance::bbox`, the bounds of
//! its visible pixels). Floor and walls are not objects and are left out.

use std::path::Path;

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
