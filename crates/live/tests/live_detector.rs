//! A real detector's faults, played on the oracle's objects of a synthetic sequence:
//! it flips an object's class from frame to frame, and it misses an object for several
//! frames in a row while the support's depth-based mask (its whole box, tools and all)
//! covers it. The live map must keep one instance per object, with one id.

use semcell_core::glam::DVec3;
use semcell_core::SegmentedObject;
use semcell_live::{LiveConfig, LiveMap};
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};

/// Live instances within `reach` of `p`: of class `class`, or of any instance class.
fn live_near(map: &LiveMap, p: DVec3, reach: f64, class: Option<&str>) -> Vec<(u32, String)> {
    let statics = &map.config().static_classes;
    map.instances()
        .iter()
        .filter(|i| i.state.is_live() && !statics.contains(&i.class) && i.class != "person")
        .filter(|i| class.is_none_or(|c| i.class == c))
        .filter(|i| (i.centroid_world - p).length() <= reach)
        .map(|i| (i.id, i.class.clone()))
        .collect()
}

fn sequence() -> Sequence {
    let mut config = SequenceConfig::with_seed(5);
    config.visit_frames = 6;
    config.laps = 3;
    config.occlusion_frames = 12;
    Sequence::generate(&config).unwrap()
}

/// A steady tool whose class no other object has, and its class.
fn lone_tool(seq: &Sequence) -> (u16, String) {
    let classes: Vec<String> = seq.truth[0]
        .present
        .iter()
        .map(|o| o.class.clone())
        .collect();
    // A steady tool whose class no other object has; the flip goes to a tool class
    // absent from the scene.
    let tool = seq
        .steady_tools()
        .into_iter()
        .find(|&id| {
            let c = &seq.truth[0].get(id).unwrap().class;
            classes.iter().filter(|k| *k == c).count() == 1
        })
        .expect("a steady tool of its own class");
    (tool, seq.truth[0].get(tool).unwrap().class.clone())
}

/// Runs the live map over `seq` on the oracle's objects of each frame, handed to `edit`
/// first (frame index, objects: the fault played). Returns the ids of the live
/// instance nearest `tool`'s truth, each change once, and the live instances near it
/// at the end: of `class`, or of any instance class with `None`.
fn run_edited(
    seq: &Sequence,
    tool: u16,
    class: Option<&str>,
    mut edit: impl FnMut(usize, &mut Vec<SegmentedObject>),
) -> (Vec<u32>, Vec<(u32, String)>) {
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let mut ids: Vec<u32> = Vec::new();
    for (f, sf) in seq.cell.frames.iter().enumerate() {
        let mut objects = oracle.perceive(&sf.frame, &labels, None).unwrap().objects;
        edit(f, &mut objects);
        map.process(&sf.frame, &objects).unwrap();
        let at = seq.truth[f].get(tool).unwrap().centroid_world;
        if let Some(&(id, _)) = live_near(&map, at, 0.15, class).first() {
            if ids.last() != Some(&id) {
                ids.push(id);
            }
        }
    }
    let last = &seq.truth[seq.truth.len() - 1];
    let at = last.get(tool).unwrap().centroid_world;
    (ids, live_near(&map, at, 0.15, class))
}

/// One live instance at the tool at the end, and its id never changed.
fn assert_one_id(ids: &[u32], near: &[(u32, String)]) {
    assert_eq!(near.len(), 1, "one live instance at the tool: {near:?}");
    assert_eq!(ids.len(), 1, "no id switch: {ids:?}");
}

/// The oracle's objects of one steady tool are given another instance class in every
/// other frame; the tool must end as one live instance (no second one of the other
/// class at its place) whose id never changed.
#[test]
fn a_flipped_class_keeps_one_instance() {
    let seq = sequence();
    let classes: Vec<String> = seq.truth[0]
        .present
        .iter()
        .map(|o| o.class.clone())
        .collect();
    let (tool, class) = lone_tool(&seq);
    let flipped = [
        "scissors",
        "wrench",
        "hammer",
        "screwdriver",
        "mouse",
        "cup",
    ]
    .into_iter()
    .find(|c| !classes.iter().any(|k| k == c))
    .unwrap();
    let mut flips = 0;
    let (ids, near) = run_edited(&seq, tool, None, |f, objects| {
        if f % 2 == 1 {
            for o in objects.iter_mut().filter(|o| o.detection.label == class) {
                o.detection.label = flipped.to_string();
                flips += 1;
            }
        }
    });
    eprintln!("{class} flipped to {flipped} {flips} times: live near it {near:?}, ids {ids:?}");
    assert!(flips > 5, "the tool was flipped ({flips})");
    assert_one_id(&ids, &near);
}

/// The tool's detection is missed for 4 frames in a row after it was confirmed, its
/// pixels given to the support's mask (a depth-based support mask covers the tools on
/// it): its instance may go absent, but when it is seen again at its place it is the
/// same instance (same id), live at the end.
#[test]
fn a_missed_tool_seen_again_keeps_its_id() {
    let seq = sequence();
    let (tool, class) = lone_tool(&seq);
    let statics = LiveConfig::default().static_classes;
    let (mut detected, mut missed) = (0, 0);
    let (ids, near) = run_edited(&seq, tool, Some(&class), |_, objects| {
        if let Some(k) = objects.iter().position(|o| o.detection.label == class) {
            detected += 1;
            if (4..8).contains(&detected) {
                let o = objects.remove(k);
                let c = o.detection.bbox.center();
                if let Some(s) = objects.iter_mut().find(|s| {
                    statics.contains(&s.detection.label)
                        && s.detection.bbox.contains_pixel(c[0] as u32, c[1] as u32)
                }) {
                    for (m, &t) in s.mask.pixels_mut().iter_mut().zip(o.mask.pixels()) {
                        *m |= t;
                    }
                    missed += 1;
                }
            }
        }
    });
    eprintln!("{class} missed in {missed} frames under its support's mask: live near it {near:?}, ids {ids:?}");
    assert!(missed >= 4, "the tool was missed ({missed})");
    assert_one_id(&ids, &near);
}

/// The tool's detection is missed for 6 frames in a row after it was confirmed, its
/// pixels perceived as background (Eq. F.1: the frames that miss it take its leaves'
/// class away): the instance stays the same (same id), live at the end.
#[test]
fn a_tool_missed_on_background_keeps_its_id() {
    let seq = sequence();
    let (tool, class) = lone_tool(&seq);
    let (mut detected, mut missed) = (0, 0);
    let (ids, near) = run_edited(&seq, tool, Some(&class), |_, objects| {
        if let Some(k) = objects.iter().position(|o| o.detection.label == class) {
            detected += 1;
            if (4..10).contains(&detected) {
                objects.remove(k);
                missed += 1;
            }
        }
    });
    eprintln!(
        "{class} missed in {missed} frames on background: live near it {near:?}, ids {ids:?}"
    );
    assert!(missed >= 5, "the tool was missed ({missed})");
    assert_one_id(&ids, &near);
}
