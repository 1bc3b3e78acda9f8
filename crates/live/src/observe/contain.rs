//! Containers: an object of an instance class whose box holds two or more other
//! objects' boxes is a container or a group the detector boxed as one (apc_shelf, yolov12n:
//! the whole shelf bin, its contents included, as a "book" over 55-75 % of the view
//! in 7 of 50 frames), not one object. Left as it is, it joins the instance of any
//! object of its class inside it (mask overlap is measured on the smaller mask), that
//! instance takes the bin's leaves and its centroid jumps by 15 cm (jitter 3.4 leaves
//! RMS), and painted by score it covers its higher-or-lower-scored contents.
//!
//! The test is on the boxes, not the masks: a depth-based mask of a box around a bin is
//! one connected surface of its contents (Eq. B.2), which need not hold the masks of
//! the objects in it (their own boxes' surfaces, a DeepLabV3 mask), while the
//! detector's boxes of the bin and of the objects in it nest whatever the masks.
//! Tested on masks, apc_shelf with yolov12n changed label on up to 18.2 % of its
//! labelled leaves in a frame, on boxes 3.8 %.
//!
//! # Units
//! Box areas in square pixels; fractions in `[0, 1]`.

use semcell_core::glam::DVec3;
use semcell_core::{Mask, RgbdFrame, SegmentedObject};

/// The span of the points under `mask` (world frame, measured depth below
/// `max_depth_m`, [`mask_points_world`]): [`spread_of`] them; `None` without points or
/// pose.
pub fn spread_m(frame: &RgbdFrame, mask: &Mask, max_depth_m: f64) -> Option<f64> {
    frame.world_from_camera?;
    spread_of(&mask_points_world(frame, mask, max_depth_m))
}

/// The points under `mask` with a measured depth below `max_depth_m`, back-projected
/// and posed by the frame's `world_from_camera` (the identity without one), in pixel
/// order.
pub fn mask_points_world(frame: &RgbdFrame, mask: &Mask, max_depth_m: f64) -> Vec<DVec3> {
    let pose = frame.world_from_camera.unwrap_or_default();
    let k = &frame.intrinsics;
    let (w, h) = frame.depth.size();
    let mut points = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if !mask.get(x, y) {
                continue;
            }
            let Some(z) = frame
                .depth_m(x, y)
                .map(f64::from)
                .filter(|&z| z < max_depth_m)
            else {
                continue;
            };
            points.push(pose * k.unproject(f64::from(x), f64::from(y), z));
        }
    }
    points
}

/// The span of `points`: the diagonal of their 5-95 % range along each world axis (a
/// few stray pixels across a depth edge do not count), metres; `None` without points.
pub fn spread_of(points: &[DVec3]) -> Option<f64> {
    if points.is_empty() {
        return None;
    }
    let mut sum = 0.0;
    for axis in 0..3 {
        let mut a: Vec<f64> = points.iter().map(|p| p[axis]).collect();
        a.sort_unstable_by(f64::total_cmp);
        let at = |q: f64| a[((a.len() - 1) as f64 * q).round() as usize];
        sum += (at(0.95) - at(0.05)).powi(2);
    }
    Some(sum.sqrt())
}

/// Share of an object's box that must lie inside another's for it to be inside.
pub const INSIDE_FRACTION: f64 = 0.8;
/// Objects a box must hold to be a container.
pub const CONTAINER_MIN_OBJECTS: usize = 2;

/// Per object, true when it is a container: its class is an instance class
/// (`is_instance_class`) and its box holds at least [`CONTAINER_MIN_OBJECTS`] other
/// objects of instance classes, each box at most half the size of its own with at
/// least [`INSIDE_FRACTION`] of its area inside it. Objects whose masks are not of
/// `size` are never containers nor contents.
pub fn containers(
    objects: &[SegmentedObject],
    size: (u32, u32),
    is_instance_class: impl Fn(&str) -> bool,
) -> Vec<bool> {
    let usable: Vec<bool> = objects
        .iter()
        .map(|o| o.mask.size() == size && is_instance_class(&o.detection.label))
        .collect();
    let areas: Vec<f32> = objects.iter().map(|o| o.detection.bbox.area()).collect();
    let inside = |a: usize, b: usize| {
        let shared = objects[a]
            .detection
            .bbox
            .intersection(&objects[b].detection.bbox);
        shared.area() as f64 >= INSIDE_FRACTION * areas[b] as f64
    };
    (0..objects.len())
        .map(|a| {
            usable[a]
                && (0..objects.len())
                    .filter(|&b| b != a && usable[b] && areas[b] > 0.0)
                    // b is the smaller, and its box lies inside a's.
                    .filter(|&b| 2.0 * areas[b] <= areas[a] && inside(a, b))
                    .count()
                    >= CONTAINER_MIN_OBJECTS
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use semcell_core::Mask;

    /// A square detection scored 0.5 (`observe`'s test helper).
    fn object(label: &str, x0: u32, x1: u32) -> SegmentedObject {
        crate::observe::tests::square_object(label, 0.5, x0, x1)
    }

    /// By hand: a 20x20 camera (f = 100 px, centre 10) at the origin; two pixels,
    /// (0, 10) at 1 m and (19, 10) at 2 m: x = -0.1 and 0.18, y = 0, z = 1 and 2. With
    /// two points the 5 and 95 % ranks are the two ends: sqrt(0.28^2 + 1^2) = 1.0385 m.
    #[test]
    fn the_spread_worked_by_hand() {
        use semcell_core::{Image, Intrinsics, Pose};
        let k = Intrinsics::new(100.0, 100.0, 10.0, 10.0, 20, 20);
        let mut depth = Image::filled(20, 20, 1000u16);
        depth.set(19, 10, 2000);
        let frame = RgbdFrame::new(Image::filled(20, 20, [0u8; 3]), depth, 1000.0, k, "f")
            .unwrap()
            .with_pose(Pose::IDENTITY);
        let mut mask = Mask::filled(20, 20, false);
        mask.set(0, 10, true);
        mask.set(19, 10, true);
        // Tolerance: f64 sums of a few products.
        let s = spread_m(&frame, &mask, 4.0).unwrap();
        assert!((s - (0.28f64.powi(2) + 1.0).sqrt()).abs() < 1e-9, "{s}");
        // Beyond the range: one point left, no spread.
        assert_eq!(spread_m(&frame, &mask, 1.5), Some(0.0));
        assert_eq!(spread_m(&frame, &Mask::filled(20, 20, false), 4.0), None);
    }

    /// By hand: a 16x16 "book" (256 px) holding a 4x4 bottle (16 px, all inside) and a
    /// 6x6 book at (12..18): 36 px, 16 of them (12..16)^2 inside = 0.44 < 0.8, so one
    /// object only; a second 4x4 inside makes it a container. People never count.
    #[test]
    fn a_box_holding_two_objects_is_a_container() {
        let instance = |c: &str| c != "person";
        let bin = object("book", 0, 16);
        let one = [bin.clone(), object("bottle", 2, 6), object("book", 12, 18)];
        assert_eq!(containers(&one, (20, 20), instance), [false; 3]);
        let two = [bin.clone(), object("bottle", 2, 6), object("cup", 8, 12)];
        assert_eq!(containers(&two, (20, 20), instance), [true, false, false]);
        let people = [
            object("person", 0, 16),
            object("bottle", 2, 6),
            object("cup", 8, 12),
        ];
        assert_eq!(containers(&people, (20, 20), instance), [false; 3]);
        // The bin's mask a strip along its bottom (a depth-based surface), its contents'
        // masks above it: their boxes still nest, so it is a container.
        let mut strip = bin.clone();
        strip.mask = Mask::from_fn(20, 20, |x, y| x < 16 && (14..16).contains(&y));
        let two = [strip, object("bottle", 2, 6), object("cup", 8, 12)];
        assert_eq!(containers(&two, (20, 20), instance), [true, false, false]);
    }
}
