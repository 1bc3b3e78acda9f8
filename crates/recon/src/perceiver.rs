//! The [`Perceiver`] trait: a frame, the classes wanted and optional regions of interest
//! in, segmented objects in full-image pixels out, with the pixels it examined.
//!
//! Implementations see only crops: [`perceive_windows`] cuts the frame into the
//! regions' pixel windows ([`SearchWindows`]), hands each crop (colour, depth, shifted
//! intrinsics) to the implementation, pastes the masks back at the crop's anchor
//! (Eq. 4.3-4.4: `x_orig = x_crop + x_anchor`) and merges objects found in two
//! overlapping windows. So no pixel outside the regions can be searched, and
//! [`Perception::examined`] records exactly which were.
//!
//! # Coordinate system
//! Boxes and masks in full-image pixels, `[x0, x1) x [y0, y1)`.

use semcell_core::{BBox, Detection, Intrinsics, Mask, RgbdFrame, SegmentedObject};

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

/// The pixel windows of a set of regions, clipped to the image; empty regions dropped,
/// and a window inside another one dropped too: its pixels are searched anyway, and
/// every window costs a whole detector run (a crop is resized to the network input
/// whatever its size). On TUM fr1/desk a desk's region often covers the frame, and the
/// region of a second, smaller surface on it would double the cost for nothing.
#[derive(Debug, Clone)]
pub struct SearchWindows {
    /// The windows, in region order (of the regions whose window is kept).
    pub windows: Vec<Window>,
    /// Their union.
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
        let windows = drop_contained(windows);
        let mut examined = Mask::filled(width, height, false);
        for w in &windows {
            for y in w.y0..w.y0 + w.height {
                examined.row_mut(y)[w.x0 as usize..(w.x0 + w.width) as usize].fill(true);
            }
        }
        Self { windows, examined }
    }
}

/// `windows` without those inside another one (of two equal windows, the first stays).
fn drop_contained(windows: Vec<Window>) -> Vec<Window> {
    let inside = |a: &Window, b: &Window| {
        a.x0 >= b.x0
            && a.y0 >= b.y0
            && a.x0 + a.width <= b.x0 + b.width
            && a.y0 + a.height <= b.y0 + b.height
    };
    windows
        .iter()
        .enumerate()
        .filter(|&(i, a)| {
            !windows
                .iter()
                .enumerate()
                .any(|(j, b)| j != i && inside(a, b) && (a != b || j < i))
        })
        .map(|(_, a)| *a)
        .collect()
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
        let crop = crop_frame(frame, window)?;
        for o in find(&crop, window)? {
            let full = paste(&o, window, w, h);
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
        // Two windows see the same keyed object: one object, masks united.
        let regions = [
            BBox::new(0.0, 0.0, 6.0, 10.0),
            BBox::new(4.0, 0.0, 12.0, 10.0),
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
        assert_eq!(p.examined_px(), 120);
        let one = SearchWindows::new(Some(&[BBox::new(2.5, 1.0, 4.0, 3.0)]), 12, 10);
        assert_eq!(one.examined.count(), 2 * 2);
    }

    #[test]
    fn windows_inside_another_are_dropped_and_examined_is_unchanged() {
        let w = |x0, y0, width, height| Window {
            x0,
            y0,
            width,
            height,
        };
        let regions = [
            BBox::new(2.0, 2.0, 5.0, 5.0),   // inside the next one
            BBox::new(0.0, 0.0, 8.0, 6.0),   // kept
            BBox::new(6.0, 4.0, 12.0, 10.0), // overlaps it, not inside: kept
            BBox::new(0.0, 0.0, 8.0, 6.0),   // equal to the second: dropped
        ];
        let s = SearchWindows::new(Some(&regions), 12, 10);
        assert_eq!(s.windows, vec![w(0, 0, 8, 6), w(6, 4, 6, 6)]);
        // The union of the kept windows is the union of all regions' windows.
        let union = Mask::from_fn(12, 10, |x, y| {
            regions.iter().any(|r| r.contains_pixel(x, y))
        });
        assert_eq!(s.examined, union);
        assert_eq!(s.examined.count(), 8 * 6 + 6 * 6 - 2 * 2);
        // Each kept window is cropped once.
        let mut crops = 0;
        perceive_windows(&frame(12, 10), Some(&regions), |_, _| {
            crops += 1;
            Ok(Vec::new())
        })
        .unwrap();
        assert_eq!(crops, 2);
    }
}
