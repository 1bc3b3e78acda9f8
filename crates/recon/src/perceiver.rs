//! The [`Perceiver`] trait: a frame, the classes wanted and optional regions of interest
//! in, segmented objects in full-image pixels out, with the pixels it examined.
//!
//! Implementations see only crops: [`perceive_windows`] cuts the frame into the
//! regions' pixel windows ([`SearchWindows`]; windows that overlap enough are merged
//! into one, its pixels outside the regions blanked), hands each crop (colour, depth,
//! shifted intrinsics) to the implementation, pastes the masks back at the crop's
//! anchor (Eq. 4.3-4.4: `x_orig = x_crop + x_anchor`), cuts them to the regions and
//! merges objects found in two overlapping windows. So no pixel outside the regions
//! can be searched, and [`Perception::examined`] records exactly which were.
//!
//! # Coordinate system
//! Boxes and masks in full-image pixels, `[x0, x1) x [y0, y1)`.

use semcell_core::{BBox, Detection, Intrinsics, Mask, RgbdFrame, SegmentedObject};

use crate::offline::mask_bbox;
use crate::Result;

/// What a perceiver found in one frame.
#[derive(Debug, Clone)]
pub struct Perception {
    /// Objects by decreasing score, masks and boxes in full-image pixels.
    pub objects: Vec<SegmentedObject>,
    /// The pixels handed to the perceiver (the union of the search windows).
    pub examined: Mask,
}

impl Perception {
    /// Number of pixels examined.
    pub fn examined_px(&self) -> usize {
        self.examined.count()
    }
}

/// Finds objects of given classes in a frame, optionally only inside regions.
///
/// Implementations: [`crate::ModelPerceiver`] (an ONNX detector, then per-box
/// segmentation) and [`crate::OraclePerceiver`] (the synthetic cell's truth labels).
pub trait Perceiver: Send + Sync {
    /// A short description for logs and provenance records (`"yolov12n + deeplabv3"`).
    fn describe(&self) -> String;

    /// The class names it can find.
    fn labels(&self) -> Vec<String>;

    /// Objects of `classes` in `frame`; with `regions`, only inside those boxes
    /// (full-image pixels; clipped to the image).
    fn perceive(
        &self,
        frame: &RgbdFrame,
        classes: &[String],
        regions: Option<&[BBox]>,
    ) -> Result<Perception>;
}

/// A whole-pixel window `[x0, x0 + width) x [y0, y0 + height)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Window {
    /// Left column.
    pub x0: u32,
    /// Top row.
    pub y0: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Window {
    /// The window as a box.
    pub fn bbox(&self) -> BBox {
        BBox::new(
            self.x0 as f32,
            self.y0 as f32,
            (self.x0 + self.width) as f32,
            (self.y0 + self.height) as f32,
        )
    }
}

/// The pixel windows of a set of regions, clipped to the image, empty regions dropped.
///
/// Every window costs a whole detector run (a crop is resized to the network input
/// whatever its size), so overlapping windows are merged: two windows whose bounding
/// window is no larger than the two together (`area(A ∪ B box) <= area(A) + area(B)`,
/// which includes one inside the other) become that bounding window, until no pair
/// qualifies. On TUM fr1/desk the desk's region and a second desk's overlap that much,
/// and two detector runs became one. The pixels a merged window adds outside the
/// regions are blanked in its crop ([`crop_frame`]: grey, no depth) and anything found
/// there is cut away ([`perceive_windows`]), so `examined` stays the union of the
/// regions.
#[derive(Debug, Clone)]
pub struct SearchWindows {
    /// The windows after merging.
    pub windows: Vec<Window>,
    /// The union of the regions' windows: the pixels searched.
    pub examined: Mask,
}

impl SearchWindows {
    /// Windows of `regions` in a `width x height` image; `None` means the whole image.
    pub fn new(regions: Option<&[BBox]>, width: u32, height: u32) -> Self {
        let windows: Vec<Window> = match regions {
            None => vec![Window {
                x0: 0,
                y0: 0,
                width,
                height,
            }],
            Some(rs) => rs
                .iter()
                .filter_map(|r| r.pixel_window(width, height))
                .map(|(x0, y0, w, h)| Window {
                    x0,
                    y0,
                    width: w,
                    height: h,
                })
                .collect(),
        };
        let mut examined = Mask::filled(width, height, false);
        for w in &windows {
            for y in w.y0..w.y0 + w.height {
                examined.row_mut(y)[w.x0 as usize..(w.x0 + w.width) as usize].fill(true);
            }
        }
        Self {
            windows: merge_windows(windows),
            examined,
        }
    }
}

/// `windows` with every pair whose bounding window is no larger than the two together
/// replaced by that window, until none is left; the first of a pair takes the place of
/// both.
fn merge_windows(mut windows: Vec<Window>) -> Vec<Window> {
    let area = |w: &Window| w.width as u64 * w.height as u64;
    'again: loop {
        for i in 0..windows.len() {
            for j in i + 1..windows.len() {
                let (a, b) = (windows[i], windows[j]);
                let (x0, y0) = (a.x0.min(b.x0), a.y0.min(b.y0));
                let x1 = (a.x0 + a.width).max(b.x0 + b.width);
                let y1 = (a.y0 + a.height).max(b.y0 + b.height);
                let union = Window {
                    x0,
                    y0,
                    width: x1 - x0,
                    height: y1 - y0,
                };
                if area(&union) <= area(&a) + area(&b) {
                    windows[i] = union;
                    windows.remove(j);
                    continue 'again;
                }
            }
        }
        return windows;
    }
}

/// The crop of `frame` under `window`: colour, depth, the same pose, and intrinsics
/// with the principal point shifted by the anchor (`cx' = cx - x0`, `cy' = cy - y0`),
/// so crop pixels back-project to the same camera-frame points.
pub fn crop_frame(frame: &RgbdFrame, window: &Window) -> Result<RgbdFrame> {
    let Window {
        x0,
        y0,
        width,
        height,
    } = *window;
    let bad = |e: semcell_core::CoreError| crate::ReconError::Frame {
        frame: frame.name.clone(),
        message: e.to_string(),
    };
    let color = frame.color.crop(x0, y0, width, height).map_err(bad)?;
    let depth = frame.depth.crop(x0, y0, width, height).map_err(bad)?;
    let k = frame.intrinsics;
    let intrinsics = Intrinsics::new(
        k.fx,
        k.fy,
        k.cx - x0 as f64,
        k.cy - y0 as f64,
        width,
        height,
    );
    let mut crop =
        RgbdFrame::new(color, depth, frame.depth_scale, intrinsics, &frame.name).map_err(bad)?;
    crop.world_from_camera = frame.world_from_camera;
    crop.timestamp = frame.timestamp;
    Ok(crop)
}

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
/// full image and merges duplicates (see the module docs).
pub fn perceive_windows(
    frame: &RgbdFrame,
    regions: Option<&[BBox]>,
    mut find: impl FnMut(&RgbdFrame, &Window) -> Result<Vec<CropObject>>,
) -> Result<Perception> {
    let (w, h) = frame.color.size();
    let search = SearchWindows::new(regions, w, h);
    let mut found: Vec<Found> = Vec::new();
    for (i, window) in search.windows.iter().enumerate() {
        let mut crop = crop_frame(frame, window)?;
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

/// The grey that blanked pixels get (the letterbox colour of YOLO-style detectors).
const BLANK_RGB: [u8; 3] = [114, 114, 114];

/// Blanks the pixels of `crop` (the crop of `window`) outside `examined`: grey colour,
/// no depth. Returns how many were blanked.
fn blank_outside(crop: &mut RgbdFrame, window: &Window, examined: &Mask) -> usize {
    let mut blanked = 0;
    for y in 0..window.height {
        for x in 0..window.width {
            if !examined.get(window.x0 + x, window.y0 + y) {
                crop.color.set(x, y, BLANK_RGB);
                crop.depth.set(x, y, 0);
                blanked += 1;
            }
        }
    }
    blanked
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
        let (b, m) = (detection.bbox, mask_bbox(&cut));
        detection.bbox = BBox::new(
            b.x0.max(m.x0),
            b.y0.max(m.y0),
            b.x1.min(m.x1),
            b.y1.min(m.y1),
        );
    }
    Some(SegmentedObject::new(detection, cut))
}

/// Eq. 4.3-4.4: a crop object in full-image pixels (box and mask shifted by the anchor).
fn paste(o: &CropObject, window: &Window, width: u32, height: u32) -> SegmentedObject {
    let (ax, ay) = (window.x0 as f32, window.y0 as f32);
    let b = o.detection.bbox;
    let detection = Detection {
        bbox: BBox::new(b.x0 + ax, b.y0 + ay, b.x1 + ax, b.y1 + ay),
        ..o.detection.clone()
    };
    let mut mask = Mask::filled(width, height, false);
    let (mw, mh) = o.mask.size();
    for y in 0..mh.min(window.height) {
        let src = &o.mask.row(y)[..mw.min(window.width) as usize];
        let x0 = window.x0 as usize;
        mask.row_mut(window.y0 + y)[x0..x0 + src.len()].copy_from_slice(src);
    }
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
        bbox: BBox::new(
            a.x0.min(b.x0),
            a.y0.min(b.y0),
            a.x1.max(b.x1),
            a.y1.max(b.y1),
        ),
        score: f.detection.score.max(o.detection.score),
        ..f.detection.clone()
    };
    *f = SegmentedObject::new(detection, mask);
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::Image;

    fn frame(w: u32, h: u32) -> RgbdFrame {
        let k = Intrinsics::new(100.0, 100.0, 5.0, 4.0, w, h);
        RgbdFrame::new(
            Image::from_fn(w, h, |x, y| [x as u8, y as u8, 0]),
            Image::filled(w, h, 1000u16),
            1000.0,
            k,
            "t",
        )
        .unwrap()
    }

    #[test]
    fn crops_shift_intrinsics_and_paste_back() {
        let f = frame(12, 10);
        let win = Window {
            x0: 3,
            y0: 2,
            width: 5,
            height: 4,
        };
        let c = crop_frame(&f, &win).unwrap();
        assert_eq!(c.color.get(0, 0), [3, 2, 0]);
        // Crop pixel (0, 0) is full pixel (3, 2): both back-project to the same point.
        let p_crop = c.intrinsics.unproject(0.0, 0.0, 1.0);
        let p_full = f.intrinsics.unproject(3.0, 2.0, 1.0);
        assert!((p_crop - p_full).length() < 1e-12);
        // Two windows (too different to merge) see the same keyed object: one
        // object, masks united.
        let regions = [
            BBox::new(0.0, 0.0, 6.0, 10.0),
            BBox::new(4.0, 0.0, 12.0, 4.0),
        ];
        let p = perceive_windows(&f, Some(&regions), |crop, _| {
            let det = Detection {
                class_index: 0,
                label: "cup".into(),
                score: 1.0,
                bbox: BBox::new(0.0, 0.0, 2.0, 1.0),
            };
            let mask = Mask::from_fn(crop.color.width(), crop.color.height(), |x, y| {
                x < 2 && y == 0
            });
            Ok(vec![CropObject {
                detection: det,
                mask,
                key: Some(7),
            }])
        })
        .unwrap();
        assert_eq!(p.objects.len(), 1);
        let o = &p.objects[0];
        assert_eq!(o.mask.count(), 4);
        assert!(o.mask.get(0, 0) && o.mask.get(1, 0) && o.mask.get(4, 0) && o.mask.get(5, 0));
        assert_eq!(o.detection.bbox, BBox::new(0.0, 0.0, 6.0, 1.0));
        assert_eq!(p.examined_px(), 60 + 32 - 8);
        let one = SearchWindows::new(Some(&[BBox::new(2.5, 1.0, 4.0, 3.0)]), 12, 10);
        assert_eq!(one.examined.count(), 2 * 2);
    }

    #[test]
    fn windows_inside_another_or_overlapping_enough_are_merged() {
        let w = |x0, y0, width, height| Window {
            x0,
            y0,
            width,
            height,
        };
        let regions = [
            BBox::new(2.0, 2.0, 5.0, 5.0),   // inside the next one
            BBox::new(0.0, 0.0, 8.0, 6.0),   // kept
            BBox::new(6.0, 4.0, 12.0, 10.0), // bounding window 120 > 48 + 36: kept apart
            BBox::new(0.0, 0.0, 8.0, 6.0),   // equal to the second
        ];
        let s = SearchWindows::new(Some(&regions), 12, 10);
        assert_eq!(s.windows, vec![w(0, 0, 8, 6), w(6, 4, 6, 6)]);
        // The union of the kept windows is the union of all regions' windows.
        let union = Mask::from_fn(12, 10, |x, y| {
            regions.iter().any(|r| r.contains_pixel(x, y))
        });
        assert_eq!(s.examined, union);
        assert_eq!(s.examined.count(), 8 * 6 + 6 * 6 - 2 * 2);
    }

    #[test]
    fn a_merged_window_blanks_and_cuts_what_lies_outside_the_regions() {
        // Two 8x8 regions overlapping in 6x6: their 10x10 bounding window (100 px) is
        // smaller than the two (128), so one crop; 100 - (64 + 64 - 36) = 8 pixels of
        // it (two 2x2 corners) are outside both.
        let regions = [
            BBox::new(0.0, 0.0, 8.0, 8.0),
            BBox::new(2.0, 2.0, 10.0, 10.0),
        ];
        let f = frame(12, 10);
        let s = SearchWindows::new(Some(&regions), 12, 10);
        assert_eq!(s.windows.len(), 1);
        assert_eq!(s.examined.count(), 92);
        let mut crops = 0;
        let p = perceive_windows(&f, Some(&regions), |crop, window| {
            crops += 1;
            assert_eq!((window.width, window.height), (10, 10));
            // The corner (9, 0) is outside both regions: blanked; (5, 5) is not.
            assert_eq!(crop.color.get(9, 0), BLANK_RGB);
            assert_eq!(crop.depth.get(9, 0), 0);
            assert_eq!(crop.color.get(5, 5), [5, 5, 0]);
            assert_eq!(crop.depth.get(5, 5), 1000);
            let det = |label: &str, bbox| Detection {
                class_index: 0,
                label: label.into(),
                score: 1.0,
                bbox,
            };
            Ok(vec![
                // Covers the whole crop: cut to the 92 region pixels.
                CropObject {
                    detection: det("cup", BBox::new(0.0, 0.0, 10.0, 10.0)),
                    mask: Mask::filled(10, 10, true),
                    key: None,
                },
                // Only in the blanked corner top right: dropped.
                CropObject {
                    detection: det("mug", BBox::new(8.0, 0.0, 10.0, 2.0)),
                    mask: Mask::from_fn(10, 10, |x, y| x >= 8 && y < 2),
                    key: None,
                },
                // Half in the corner: cut, and its box with it.
                CropObject {
                    detection: det("pen", BBox::new(6.0, 0.0, 10.0, 2.0)),
                    mask: Mask::from_fn(10, 10, |x, y| x >= 6 && y < 2),
                    key: None,
                },
            ])
        })
        .unwrap();
        assert_eq!(crops, 1);
        assert_eq!(p.examined, s.examined);
        let labels: Vec<&str> = p
            .objects
            .iter()
            .map(|o| o.detection.label.as_str())
            .collect();
        assert_eq!(labels.len(), 2, "{labels:?}");
        let cup = p
            .objects
            .iter()
            .find(|o| o.detection.label == "cup")
            .unwrap();
        assert_eq!(cup.mask, s.examined);
        let pen = p
            .objects
            .iter()
            .find(|o| o.detection.label == "pen")
            .unwrap();
        assert_eq!(pen.mask.count(), 4);
        assert_eq!(pen.detection.bbox, BBox::new(6.0, 0.0, 8.0, 2.0));
        assert!(pen.centroid_px.is_some_and(|c| (c[0] - 6.5).abs() < 1e-12));
    }
}
