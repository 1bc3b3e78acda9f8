//! The live map with the default detector and segmentation (real networks): on a real
//! posed sequence (apc_shelf, 50 frames), the stability figures, measured and
//! printed (the number of live instances after the first 20 % of frames, the share of
//! labelled leaves whose label changes per frame, the RMS centroid jitter of instances
//! seen in 20 frames or more); on a synthetic sequence at 640x480, the figures of the
//! oracle test, printed (the detector knows only the COCO classes of the tools).

mod sequence_figures;

use std::collections::HashMap;

use semcell_io::Dataset;
use semcell_live::{LiveConfig, LiveMap};
use semcell_recon::{ModelPerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};
use semcell_testkit::require;

#[test]
fn apc_shelf_with_the_default_detector() {
    let test = "apc_shelf_with_the_default_detector";
    let Some(data) = require("data/rgbd/apc_shelf", test) else {
        return;
    };
    let dirs = semcell_perception::ModelDirs::discover(&[]);
    let perceiver = ModelPerceiver::load_default(&dirs, &Default::default()).unwrap();
    let labels = perceiver.labels();
    let ds = Dataset::open(&data).unwrap();
    let mut map = LiveMap::new(LiveConfig::default()).unwrap();
    let mut live_counts = Vec::new();
    let mut change_shares = Vec::new();
    let mut previous: HashMap<(u64, u8), u16> = HashMap::new();
    let mut centroids: HashMap<u32, Vec<semcell_core::glam::DVec3>> = HashMap::new();
    for i in 0..ds.len() {
        let frame = ds.frame(i).unwrap();
        let objects = perceiver.perceive(&frame, &labels, None).unwrap().objects;
        map.process(&frame, &objects).unwrap();
        live_counts.push(map.instances().iter().filter(|t| t.state.is_live()).count());
        let params = *map.tree().params();
        let now: HashMap<(u64, u8), u16> = map
            .tree()
            .leaves()
            .filter(|l| params.is_occupied(l.payload.log_odds))
            .filter_map(|l| Some(((l.key.morton(), l.depth), l.payload.label()?)))
            .collect();
        let both = now.keys().filter(|k| previous.contains_key(k)).count();
        let changed = now
            .iter()
            .filter(|(k, l)| previous.get(k).is_some_and(|p| p != *l))
            .count();
        if both > 0 {
            change_shares.push(changed as f64 / both as f64);
        }
        previous = now;
        for t in map.instances().iter().filter(|t| t.state.is_live()) {
            if t.last_seen_frame == i {
                centroids.entry(t.id).or_default().push(t.centroid_world);
            }
        }
    }
    let start = ds.len() / 5;
    let after = &live_counts[start..];
    let (lo, hi) = (*after.iter().min().unwrap(), *after.iter().max().unwrap());
    let mean_change = change_shares.iter().sum::<f64>() / change_shares.len().max(1) as f64;
    let max_change = change_shares.iter().copied().fold(0.0, f64::max);
    let mut jitters = Vec::new();
    for (id, cs) in &centroids {
        if cs.len() < 20 {
            continue;
        }
        let mean = cs.iter().copied().sum::<semcell_core::glam::DVec3>() / cs.len() as f64;
        let rms =
            (cs.iter().map(|c| (*c - mean).length_squared()).sum::<f64>() / cs.len() as f64).sqrt();
        jitters.push((*id, rms));
    }
    jitters.sort_by_key(|j| j.0);
    eprintln!(
        "apc_shelf, {} by {}: live instances after frame {start}: {lo}..{hi} (per frame {live_counts:?}); \
         labelled leaves changing label per frame: mean {:.4}, max {:.4}; centroid RMS jitter \
         (seen 20+ frames) {jitters:?}",
        ds.len(),
        perceiver.describe(),
        mean_change,
        max_change,
    );
    // The map holds labelled objects, and its labels settle: on average fewer than 1 %
    // of the labelled leaves seen in two frames in a row change label.
    assert!(hi > 0, "no live instance");
    assert!(mean_change < 0.01, "mean label change share {mean_change}");
}

#[test]
fn synthetic_sequence_with_the_default_detector() {
    let dirs = semcell_perception::ModelDirs::discover(&[]);
    let perceiver = ModelPerceiver::load_default(&dirs, &Default::default()).unwrap();
    let mut config = SequenceConfig::with_seed(1);
    config.cell.width = 640;
    config.cell.height = 480;
    let seq = Sequence::generate(&config).unwrap();
    let fig = sequence_figures::run_sequence(&seq, &perceiver);
    eprintln!(
        "synthetic seed 1, 640x480, {}: {fig:?}",
        perceiver.describe()
    );
    // People are never mapped, whatever the detector finds.
    assert_eq!(fig.person_instances, 0, "{fig:?}");
    assert_eq!(fig.person_leaves, 0, "{fig:?}");
}
