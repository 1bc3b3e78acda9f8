//! [`perceive_windows`]: a perceiver's run on every search window's crop, its objects
//! pasted back at the anchor (Eq. 4.3-4.4), cut to the regions and merged across
//! windows.

use semcell_core::{BBox, Detection, Mask, PixelWindow, RgbdFrame, SegmentedObject};

use super::{blank_outside, SearchWindows};
use crate::perceiver::Perception;
use crate::{ReconError, Result};

/// An object found in a crop, in crop pixels, with an optional identity: objects of
/// two windows with the same key are one object (the oracle's instance id); objects
/// without a key are merged when their boxes overlap enough.
#[derive(Debug, Clone)]
pub struct CropObject {
    /// Detection and mask in crop pixels.
    pub detection: Detection,
    /// Crop-sized mask.
    pub mask: Mask,
    /// Identity across windows, when known.
    pub key: Option<u64>,
}

/// Boxes of the same class overlapping at least this much (IoU) in two windows are
/// the same object seen twice.
pub const MERGE_IOU: f32 = 0.5;

/// Runs `find` on the crop of every window of `regions`, maps the results back to the
/// full image and merges duplicates (see the module docs of [`crate::windows`]).
pub fn perceive_windows(
    frame: &RgbdFrame,
    regions: Option<&[BBox]>,
    mut find: impl FnMut(&RgbdFrame, &PixelWindow) -> Result<Vec<CropObject>>,
) -> Result<Perception> {
    let (w, h) = frame.color.size();
    let search = SearchWindows::new(regions, w, h);
    let mut found: Vec<Found> = Vec::new();
    for (i, window) in search.windows.iter().enumerate() {
        let mut crop = frame.crop(window).map_err(|e| ReconError::Frame {
            frame: frame.name.clone(),
            message: e.to_string(),
        })?;
        let whole = blank_outside(&mut crop, window, &search.examined) == 0;
        for o in find(&crop, window)? {
            let mut full = paste(&o, window, w, h);
            if !whole {
                match clip_to(full, &search.examined) {
                    Some(clipped) => full = clipped,
                    None => continue,
                }
            }
            merge_into(&mut found, full, o.key, i);
        }
    }
    let mut objects: Vec<SegmentedObject> = found.into_iter().map(|f| f.object).collect();
    objects.sort_by(|a, b| b.detection.score.total_cmp(&a.detection.score));
    Ok(Perception {
        objects,
        examined: search.examined,
    })
}

/// `o` with its mask cut to `examined`, and its box to the cut mask's bounds when
/// pixels were cut; `None` when nothing is left.
fn clip_to(o: SegmentedObject, examined: &Mask) -> Option<SegmentedObject> {
    let SegmentedObject {
        mut detection,
        mask,
        ..
    } = o;
    let (w, h) = mask.size();
    let cut = Mask::from_fn(w, h, |x, y| mask.get(x, y) && examined.get(x, y));
    let kept = cut.count();
    if kept == 0 {
        return None;
    }
    if kept < mask.count() {
        detection.bbox = detection.bbox.intersection(&cut.bbox());
    }
    Some(SegmentedObject::new(detection, cut))
}

/// Eq. 4.3-4.4: a crop object in full-image pixels (box and mask shifted by the anchor).
fn paste(o: &CropObject, window: &PixelWindow, width: u32, height: u32) -> SegmentedObject {
    let detection = Detection {
        bbox: window.orig_box_from_crop(&o.detection.bbox),
        ..o.detection.clone()
    };
    let mask = o.mask.uncropped(window, width, height, false);
    SegmentedObject::new(detection, mask)
}

/// An object found so far: which windows saw it, and its identity.
struct Found {
    object: SegmentedObject,
    key: Option<u64>,
    windows: Vec<usize>,
}

/// Adds an object found in window `window`: merged with the same keyed object, or with
/// an unkeyed one of the same class from another window whose box overlaps enough
/// (two detections in one window are the detector's business, not duplicates).
fn merge_into(found: &mut Vec<Found>, o: SegmentedObject, key: Option<u64>, window: usize) {
    let same = found.iter().position(|f| match (key, f.key) {
        (Some(a), Some(b)) => a == b,
        (None, None) => {
            !f.windows.contains(&window)
                && f.object.detection.label == o.detection.label
                && f.object.detection.bbox.iou(&o.detection.bbox) >= MERGE_IOU
        }
        _ => false,
    });
    let Some(i) = same else {
        found.push(Found {
            object: o,
            key,
            windows: vec![window],
        });
        return;
    };
    found[i].windows.push(window);
    let f = &mut found[i].object;
    // One object seen in two windows: the union of its masks and boxes, the best score.
    let mut mask = f.mask.clone();
    for (m, &n) in mask.pixels_mut().iter_mut().zip(o.mask.pixels()) {
        *m |= n;
    }
    let (a, b) = (f.detection.bbox, o.detection.bbox);
    let detection = Detection {
        bbox: a.union(&b),
        score: f.detection.score.max(o.detection.score),
        ..f.detection.clone()
    };
    *f = SegmentedObject::new(detection, mask);
}
