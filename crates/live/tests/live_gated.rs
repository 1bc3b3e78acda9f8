//! Change tests with gated perception ([`LiveMap::step`]), oracle perception on short
//! synthetic sequences: a removed flat tool (within the surface tolerance of its
//! table, so the depth alone cannot tell it from the table) is found absent once its
//! place is in view again, although the gate sees no changed region there.

use semcell_live::{InstanceState, LiveConfig, LiveMap};
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{EventKind, Sequence, SequenceConfig};

/// Runs `seq` gated; the frames after its place came into view (in the second lap or
/// later) at which the instance at the removed tool went absent, `None` if never.
fn removed_absent_after(seq: &Sequence) -> Option<usize> {
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let removed = seq.event(EventKind::Removed).unwrap().clone();
    let place = removed.from_world.unwrap();
    let n = seq.cell.frames.len();
    let view = (removed.frame..n).find(|&f| seq.place_in_view(&place, f))?;
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let mut id = None;
    for (f, sf) in seq.cell.frames.iter().enumerate() {
        map.step(&sf.frame, &oracle, &labels, &[]).unwrap();
        if f + 1 == removed.frame {
            let at = seq.truth[f].get(removed.id).unwrap().centroid_world;
            id = map
                .instances()
                .iter()
                .filter(|i| i.state.is_live() && i.class == removed.class)
                .find(|i| (i.centroid_world - at).length() <= 0.15)
                .map(|i| i.id);
        }
        let absent = id
            .and_then(|id| map.instance(id))
            .is_some_and(|i| i.state == InstanceState::Absent);
        if f >= view && absent {
            return Some(f - view);
        }
    }
    None
}

/// Regression, synthetic seeds 3 and 9 gated: their removed tools (an 8 mm pair of
/// scissors, a 10 mm wrench) were never absent. A keyframe's labels found the place
/// empty, and the next frames, not perceived there (no changed region: the table is
/// where the tool's cells were), counted it present again. The gate now perceives a
/// live instance coming into view and one whose test is under way.
#[test]
fn a_removed_flat_tool_is_absent_with_the_gate_on() {
    let mut config = SequenceConfig::with_seed(9);
    config.visit_frames = 6;
    config.laps = 3;
    config.occlusion_frames = 12;
    let seq = Sequence::generate(&config).unwrap();
    let removed = seq.event(EventKind::Removed).unwrap();
    let b = removed.from_world.unwrap();
    eprintln!(
        "removed {} at frame {}: {:?}",
        removed.class, removed.frame, b
    );
    let after = removed_absent_after(&seq);
    // Its place comes into view at frame 18, between keyframes (10, 20, 30). Perceived
    // from that frame on, it is absent after `absent_frames` tests in a row (2 frames
    // after; measured 2). The issue allows 5; waiting for the next keyframe to start
    // the test took 4 here (measured with the coming-into-view rule taken out), and
    // without perceiving it under test it was never absent.
    let bound = LiveConfig::default().absent_frames as usize - 1;
    assert!(
        after.is_some_and(|a| a <= bound),
        "absent after {after:?} frames, expected at most {bound}"
    );
}
