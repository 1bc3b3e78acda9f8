//! The bounds on one run's [`Figures`].

use super::{Figures, RES};

/// The bounds that `fig` breaks, one line each (empty: all hold), with the
/// centroid bound `centroid_voxels` leaves of [`RES`]: most steady tools seen (4 of
/// 5), one instance each, no id switch, the centroid bound, the removed tool absent
/// within 5 frames and 95 % of its leaves gone (and free) within 10, the moved tool
/// reported moved within 1.25 leaves of its new place and no other instance reported
/// moved, the added one confirmed within
/// 8 frames, the occluded one kept over 60 frames or more, no person instance or leaf.
pub fn failures(fig: &Figures, centroid_voxels: f64) -> Vec<String> {
    let mut out = Vec::new();
    let mut check = |ok: bool, what: &str| {
        if !ok {
            out.push(what.to_string());
        }
    };
    check(fig.steady_tools >= 4, "most steady tools are seen");
    check(
        fig.steady_one_instance == fig.steady_tools,
        "one instance per steady tool",
    );
    check(fig.id_switches == 0, "no id switch");
    check(
        fig.worst_centroid_error_m <= centroid_voxels * RES,
        "centroid within the bound",
    );
    check(
        fig.removed_absent_after.is_some_and(|n| n <= 5),
        "removed tool absent within 5 frames",
    );
    check(
        fig.removed_gone_fraction >= 0.95,
        "95 % of the removed tool's leaves gone",
    );
    check(
        fig.removed_free_fraction.is_none_or(|x| x >= 0.95),
        "95 % of the removed tool's leaves free",
    );
    check(
        fig.moved_reported && fig.moved_error_m <= 1.25 * RES,
        "moved tool reported at its new place",
    );
    check(fig.false_moves.is_empty(), "no false move");
    check(
        fig.added_confirmed_after.is_some_and(|n| n <= 8),
        "added tool confirmed within 8 frames",
    );
    check(
        fig.occluded_frames >= 60 && fig.occluded_kept,
        "occluded tool kept",
    );
    check(fig.person_instances == 0, "no person instance");
    check(fig.person_leaves == 0, "no person leaf");
    out
}

/// Asserts [`failures`] is empty (`what` names the run in the message). For tests.
pub fn assert_figures(fig: &Figures, what: &str, centroid_voxels: f64) {
    let f = failures(fig, centroid_voxels);
    assert!(f.is_empty(), "{what}: {f:?}: {fig:?}");
}
