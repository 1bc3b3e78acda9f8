//! Unit tests of Eq. H.1, H.2 and H.4, worked by hand.

use super::*;

#[test]
fn agreement_worked_by_hand() {
    let n = LABEL_NONE;
    // Cells: both 1 (agree), own 1 / predicted 2 (wrong), own 1 / none (missing),
    // none / predicted 3 (spurious), none / none (not counted), and one cell
    // outside the compared set.
    let own = [1, 1, 1, n, n, 1];
    let predicted = [1, 2, n, 3, n, 1];
    let (a, r) = agreement(&own, &predicted, &[0, 1, 2, 3, 4]);
    assert_eq!(a, 1.0 / 4.0);
    assert_eq!(r, 1.0 / 3.0);
}

#[test]
fn a_frame_warped_into_itself_is_itself() {
    use semcell_core::{Intrinsics, Pose};
    let k = Intrinsics::new(20.0, 20.0, 7.5, 5.5, 16, 12);
    let mut depth = Image::filled(16, 12, 1000u16);
    depth.set(3, 3, 0); // no depth: nothing lands in its cell
    let frame = RgbdFrame::new(Image::filled(16, 12, [0u8; 3]), depth, 1000.0, k, "f")
        .unwrap()
        .with_pose(Pose::IDENTITY);
    let labels: Vec<u16> = (0..16 * 12).map(|i| (i % 7) as u16).collect();
    let warped = warp(&frame, &labels, &frame, 1);
    for (c, (&w, &l)) in warped.iter().zip(&labels).enumerate() {
        let expected = if c == 3 * 16 + 3 { LABEL_NONE } else { l };
        assert_eq!(w, expected, "cell {c}");
    }
}

#[test]
fn the_map_at_the_measured_surface_worked_by_hand() {
    use semcell_core::{Intrinsics, Pose};
    use semcell_map::fusion::{FusedHit, FusedOctree};
    use semcell_map::octree::Hit;
    // Leaves of 10 cm; every pixel measures 1.05 m (mid-leaf along z).
    let k = Intrinsics::new(20.0, 20.0, 7.5, 5.5, 16, 12);
    let frame = RgbdFrame::new(
        Image::filled(16, 12, [0u8; 3]),
        Image::filled(16, 12, 1050u16),
        1000.0,
        k,
        "f",
    )
    .unwrap()
    .with_pose(Pose::IDENTITY);
    let mut tree = FusedOctree::new(0.1).unwrap();
    let point = |x: u32, y: u32, z: f64| k.unproject(f64::from(x), f64::from(y), z).to_array();
    let labelled = |p: [f64; 3], class: u16| {
        let mut hit = FusedHit::default();
        hit.add_weighted_point(None, Some(class), 1.0);
        (tree.coder().key_checked(p).unwrap(), hit)
    };
    // Pixel (8, 6): its point's own leaf holds class 4. Pixel (1, 1): its own leaf is
    // unknown, the leaf behind it (z + 10 cm) holds class 5. Pixel (15, 11): nothing
    // within one leaf.
    let hits = [
        labelled(point(8, 6, 1.05), 4),
        labelled(point(1, 1, 1.15), 5),
    ];
    tree.apply_scan(&[], &hits);
    let cells = [6 * 16 + 8, 16 + 1, 11 * 16 + 15];
    let out = at_surface(&tree, &frame, &Pose::IDENTITY, &cells, 16, 1);
    assert_eq!(out.len(), 16 * 12);
    assert_eq!(
        [out[cells[0]], out[cells[1]], out[cells[2]]],
        [4, 5, LABEL_NONE]
    );
    // Cells not asked about stay unlabelled.
    assert_eq!(out.iter().filter(|&&l| l != LABEL_NONE).count(), 2);
}
