//! A real detector flips an object's class from frame to frame: the live map must keep
//! one instance per object whatever the class of each frame's detection. The oracle's
//! objects of one steady tool are given another instance class in every other frame;
//! the tool must end as one live instance (no second one of the other class at its
//! place) whose id never changed after it was first confirmed.

use semcell_core::glam::DVec3;
use semcell_live::{LiveConfig, LiveMap};
use semcell_recon::{OraclePerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};

/// Live instances of instance classes within `reach` of `p`.
fn live_near(map: &LiveMap, p: DVec3, reach: f64) -> Vec<(u32, String)> {
    let statics = &map.config().static_classes;
    map.instances()
        .iter()
        .filter(|i| i.state.is_live() && !statics.contains(&i.class) && i.class != "person")
        .filter(|i| (i.centroid_world - p).length() <= reach)
        .map(|i| (i.id, i.class.clone()))
        .collect()
}

#[test]
fn a_flipped_class_keeps_one_instance() {
    let mut config = SequenceConfig::with_seed(5);
    config.visit_frames = 6;
    config.laps = 3;
    config.occlusion_frames = 12;
    let seq = Sequence::generate(&config).unwrap();
    let oracle = OraclePerceiver::from_cell(&seq.cell);
    let labels = oracle.labels();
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
    let class = seq.truth[0].get(tool).unwrap().class.clone();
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
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let mut ids: Vec<u32> = Vec::new();
    let mut flips = 0;
    for (f, sf) in seq.cell.frames.iter().enumerate() {
        let mut objects = oracle.perceive(&sf.frame, &labels, None).unwrap().objects;
        if f % 2 == 1 {
            for o in objects.iter_mut().filter(|o| o.detection.label == class) {
                o.detection.label = flipped.to_string();
                flips += 1;
            }
        }
        map.process(&sf.frame, &objects).unwrap();
        let at = seq.truth[f].get(tool).unwrap().centroid_world;
        if let Some(&(id, _)) = live_near(&map, at, 0.15).first() {
            if ids.last() != Some(&id) {
                ids.push(id);
            }
        }
    }
    let at = seq.truth[seq.truth.len() - 1]
        .get(tool)
        .unwrap()
        .centroid_world;
    let near = live_near(&map, at, 0.15);
    eprintln!("{class} flipped to {flipped} {flips} times: live near it {near:?}, ids {ids:?}");
    assert!(flips > 5, "the tool was flipped ({flips})");
    assert_eq!(near.len(), 1, "one live instance at the tool: {near:?}");
    assert_eq!(ids.len(), 1, "no id switch: {ids:?}");
}
