//! Unit tests of Eq. H.1-H.2, worked by hand.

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
