use super::*;
use semcell_core::{Intrinsics, RgbImage};

/// A frame of `w` x `h` from raw depths (mm), focal length 100 px.
fn frame(w: u32, h: u32, depth: impl Fn(u32, u32) -> u16) -> RgbdFrame {
    RgbdFrame::new(
        RgbImage::filled(w, h, [0; 3]),
        Image::from_fn(w, h, depth),
        1000.0,
        Intrinsics::new(100.0, 100.0, 0.5 * f64::from(w), 0.5 * f64::from(h), w, h),
        "veil",
    )
    .unwrap()
}

/// The angle whose cotangent is 10: with f = 100 the bound is `d z / 10`.
fn angle() -> f32 {
    0.1f64.atan().to_degrees() as f32
}

fn row(mask: &Image<bool>, y: u32) -> Vec<bool> {
    mask.row(y).to_vec()
}

#[test]
fn both_sides_of_a_jump_are_dropped_within_the_radius() {
    // 1.0 m left of x = 4, 1.5 m from it: a 500 mm jump, over the bound at d = 1
    // (100 mm at 1 m, 150 at 1.5) and d = 2 (200, 300), not reached at d = 3.
    let f = frame(9, 5, |x, _| if x < 4 { 1000 } else { 1500 });
    let m = veil_mask(&f, angle(), 2).unwrap();
    let expect = [false, false, true, true, true, true, false, false, false];
    for y in 0..5 {
        assert_eq!(row(&m, y), expect, "row {y}");
    }
    // At the image's border the windows are clipped: a jump between columns 0 and 1
    // and between rows 3 and 4.
    let g = frame(9, 5, |x, _| if x < 1 { 1000 } else { 1500 });
    let m = veil_mask(&g, angle(), 2).unwrap();
    let expect = [true, true, true, false, false, false, false, false, false];
    assert_eq!(row(&m, 0), expect);
    let g = frame(3, 5, |_, y| if y < 4 { 1000 } else { 1500 });
    let m = veil_mask(&g, angle(), 2).unwrap();
    let column: Vec<bool> = (0..5).map(|y| m.get(1, y)).collect();
    assert_eq!(column, [false, false, true, true, true]);
    // Radius 1: only the pixels next to the jump.
    let m = veil_mask(&f, angle(), 1).unwrap();
    let expect = [false, false, false, true, true, false, false, false, false];
    assert_eq!(row(&m, 2), expect);
}

#[test]
fn a_surface_inclined_more_than_the_angle_is_kept_one_seen_edge_on_is_not() {
    // 75 mm per pixel at about 1 m: 75 < 100 at d = 1 and 150 < 200 at d = 2.
    let gentle = frame(9, 3, |x, _| 1000 + 75 * x as u16);
    let m = veil_mask(&gentle, angle(), 2).unwrap();
    assert!(m.pixels().iter().all(|&v| !v), "{:?}", row(&m, 1));
    // 150 mm per pixel: over the bound at d = 1 wherever z < 1.5 m.
    let steep = frame(9, 3, |x, _| 1000 + 150 * x as u16);
    let m = veil_mask(&steep, angle(), 2).unwrap();
    assert_eq!(
        row(&m, 1),
        [true, true, true, true, false, false, false, false, false]
    );
}

#[test]
fn holes_are_neither_veils_nor_make_them_and_zero_turns_it_off() {
    let f = frame(7, 3, |x, _| match x {
        3 => 0,
        4 => u16::MAX,
        _ => 1000,
    });
    let m = veil_mask(&f, angle(), 2).unwrap();
    assert!(m.pixels().iter().all(|&v| !v));
    assert!(veil_mask(&f, 0.0, 2).is_none());
    assert!(veil_mask(&f, angle(), 0).is_none());
}
