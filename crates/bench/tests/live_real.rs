//! The live map with real networks: the committed YOLOX-nano and DeepLabV3 (named, not
//! the default detector, which is yolov12n once `semcell models fetch` ran, so the
//! figures do not depend on what was fetched).
//!
//! On a real posed sequence (apc_shelf, 50 frames) the figures
//! (`semcell_bench::live::real_figures`): the live instance count after the first
//! 20 % of frames, the share of labelled leaves changing label per frame, the RMS
//! centroid jitter of instances seen in 20 frames or more, and the held-back frames
//! (the map's labels against the previous frame's warped in). On a synthetic sequence
//! at 640x480 the figures of the oracle test (the detector knows only the COCO classes
//! of the tools).

use semcell_bench::live::{perceive_all, real_figures, sequence, RealFiguresConfig};
use semcell_io::Dataset;
use semcell_live::LiveError;
use semcell_recon::{ModelPerceiver, Perceiver};
use semcell_synth::{Sequence, SequenceConfig};
use semcell_testkit::require;

/// The committed YOLOX-nano with DeepLabV3 (`SEMCELL_LIVE_DETECTOR=NAME` names another
/// detector, e.g. yolov12n once fetched).
fn perceiver() -> ModelPerceiver {
    let dirs = semcell_perception::ModelDirs::discover(&[]);
    let detector = std::env::var("SEMCELL_LIVE_DETECTOR").unwrap_or_else(|_| "yolox-nano".into());
    ModelPerceiver::load(
        &dirs,
        &detector,
        Some("deeplabv3"),
        &Default::default(),
        Default::default(),
    )
    .unwrap()
}

#[test]
fn apc_shelf_with_the_default_detector() {
    let test = "apc_shelf_with_the_default_detector";
    let Some(data) = require("data/rgbd/apc_shelf", test) else {
        return;
    };
    let perceiver = perceiver();
    // The gate grows smaller regions to half the network input's side (416 for
    // YOLOX-nano): no crop is enlarged more than 2x.
    if std::env::var_os("SEMCELL_LIVE_DETECTOR").is_none() {
        assert_eq!(perceiver.min_window_side(), 208);
    }
    let ds = Dataset::open(&data).unwrap();
    let frames = perceive_all(
        (0..ds.len()).map(|i| {
            ds.frame(i).map_err(|e| LiveError::Frame {
                frame: format!("#{i}"),
                message: e.to_string(),
            })
        }),
        &perceiver,
    )
    .unwrap();
    let mut config = RealFiguresConfig::default();
    // The map's frame turned to the sequence's up, as `semcell bench live` and
    // `semcell live` estimate it (12 frames spread over the sequence): apc_shelf's
    // poses are in its first camera's frame, about 120 degrees from z-up.
    let sample: Vec<_> = (0..12)
        .map(|k| frames[k * frames.len() / 12].0.clone())
        .collect();
    let up = semcell_recon::gravity::estimate_up(&sample, &Default::default())
        .expect("an up estimate")
        .up;
    assert!(up.z < 0.0, "apc_shelf's up is not near z: {up}");
    config.live.poses_up = up.to_array();
    // SEMCELL_SEE_THROUGH_EVERY=N overrides Eq. F.5's ray subsampling (0 = off), for ablations.
    if let Some(v) = std::env::var_os("SEMCELL_SEE_THROUGH_EVERY") {
        config.live.fusion.see_through_every = v.to_str().unwrap().parse().unwrap();
    }
    // With SEMCELL_PRINT_CLASSES set: per frame, the fused labels' pixels per class and
    // the detections (what the held-back split is read against).
    if std::env::var_os("SEMCELL_PRINT_CLASSES").is_some() {
        let mut classes = semcell_core::ClassTable::default();
        for (i, (f, objects)) in frames.iter().enumerate() {
            let (l, s) = semcell_live::fused_labels(f, objects, &mut classes, &config.live);
            let mut counts = std::collections::BTreeMap::new();
            for (&l, &s) in l.pixels().iter().zip(s.pixels()) {
                if l != 0 && s >= config.live.fusion.min_score {
                    *counts
                        .entry(classes.name(l).unwrap_or("?").to_string())
                        .or_insert(0usize) += 1;
                }
            }
            let dets: Vec<String> = objects
                .iter()
                .map(|o| format!("{}:{:.2}", o.detection.label, o.detection.score))
                .collect();
            eprintln!("frame {i}: {counts:?} {dets:?}");
        }
    }
    let fig = real_figures(&frames, &config).unwrap();
    let s = &fig.stability;
    let h = &fig.held_back;
    eprintln!(
        "apc_shelf, {} by {}: live instances from frame {}: {}..{} (per frame {:?}); labelled \
         leaves changing label per frame: mean {:.4}, max {:.4}; leaves labelled in either frame \
         changing label (unlabelled included): mean {:.4}, max {:.4}; centroid RMS jitter {:?}; \
         held back every {}: map agreement {:.3} (recall {:.3}), ray cast {:.3} (recall {:.3}), \
         at the measured surface {:.3} (recall {:.3}), previous frame warped {:.3} (recall {:.3}), \
         per frame {}",
        s.frames,
        perceiver.describe(),
        s.stable_from,
        s.count_range.0,
        s.count_range.1,
        s.live_counts,
        s.label_change_mean,
        s.label_change_max,
        s.either_change_mean,
        s.either_change_max,
        s.jitter,
        h.every,
        h.map_agreement,
        h.map_recall,
        h.cast_agreement,
        h.cast_recall,
        h.surface_agreement,
        h.surface_recall,
        h.warp_agreement,
        h.warp_recall,
        serde_json::to_string(&h.frames).unwrap(),
    );
    for f in &h.frames {
        eprintln!(
            "held-back frame {} split: {}",
            f.frame,
            serde_json::to_string(&f.split).unwrap()
        );
    }
    // With SEMCELL_HELD_BACK_PNG=DIR, each held-back frame's own | map | warp label grids
    // side by side, 2x, as DIR/held_back_<frame>.png, to look at.
    if let Some(dir) = std::env::var_os("SEMCELL_HELD_BACK_PNG") {
        for f in &h.frames {
            write_grids(std::path::Path::new(&dir), f);
        }
    }
    // The map holds labelled objects, and its labels settle: on average fewer than 1 %
    // of the labelled leaves seen in two frames in a row change label.
    assert!(s.count_range.1 > 0, "no live instance");
    assert!(s.label_change_mean < 0.01, "{s:?}");
    // The issue: the centroid of an instance seen in 20+ frames moves by at most one
    // leaf RMS (the bottle: 0.68 leaf with the masks cut to their depth band, Eq. L.2;
    // 5.4 leaves without).
    let worst = s
        .worst_jitter_voxels
        .expect("an instance seen in 20+ frames");
    assert!(worst <= 1.0, "{:?}", s.jitter);
    assert_eq!(h.frames.len(), (ds.len() - 1) / config.hold_every);
    // The issue: the map's labels, at the held-back frames' measured surfaces (Eq.
    // H.4), agree with their own perception at least as well as the previous frame
    // warped in (YOLOX-nano: 0.645 against 0.642 at stop 24; 0.707 against 0.639 since
    // depth-based masks bridge missing pixels, Eq. B.2).
    if std::env::var_os("SEMCELL_LIVE_DETECTOR").is_none() {
        assert!(
            h.surface_agreement >= h.warp_agreement,
            "map at the measured surface {:.3} < warped {:.3}",
            h.surface_agreement,
            h.warp_agreement
        );
    }
}

/// The own, map and warp grids of `f` side by side, each cell 2x2 pixels, a white
/// column between them.
fn write_grids(dir: &std::path::Path, f: &semcell_bench::live::held_back::HeldBackFrame) {
    use semcell_core::{ClassTable, Image};
    let g = &f.grids;
    let (gw, gh) = (g.width, g.own.len() as u32 / g.width);
    let img = Image::from_fn(3 * (2 * gw + 2), 2 * gh, |x, y| {
        let (panel, px) = (x / (2 * gw + 2), x % (2 * gw + 2));
        if px >= 2 * gw {
            return [255u8; 3];
        }
        let c = ((y / 2) * gw + px / 2) as usize;
        ClassTable::color([&g.own, &g.map, &g.warp][panel as usize][c])
    });
    let path = dir.join(format!("held_back_{:02}.png", f.frame));
    semcell_io::write_color_png(&path, &img).unwrap();
    let mut csv = String::from("cell,own,map,warp,cast_offset_m\n");
    for c in 0..g.own.len() {
        csv += &format!(
            "{c},{},{},{},{}\n",
            g.own[c], g.map[c], g.warp[c], g.cast_offset_m[c]
        );
    }
    std::fs::write(dir.join(format!("held_back_{:02}.csv", f.frame)), csv).unwrap();
}

#[test]
fn synthetic_sequence_with_the_default_detector() {
    let perceiver = perceiver();
    let mut config = SequenceConfig::with_seed(1);
    config.cell.width = 640;
    config.cell.height = 480;
    // Shorter than the default (3 laps of 8 views per table, not 4 of 20): the person
    // walks past in the last lap's first visit all the same, and the real networks on
    // 48 views instead of 160 keep this test near a minute.
    config.laps = 3;
    config.visit_frames = 8;
    config.occlusion_frames = 16;
    let seq = Sequence::generate(&config).unwrap();
    let fig = sequence::run_sequence(&seq, &perceiver, &Default::default()).unwrap();
    eprintln!(
        "synthetic seed 1, 640x480, {}: {fig:?}",
        perceiver.describe()
    );
    // People are never mapped, whatever the detector finds.
    assert_eq!(fig.person_instances, 0, "{fig:?}");
    assert_eq!(fig.person_leaves, 0, "{fig:?}");
}
