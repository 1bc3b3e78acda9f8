//! Perception only where it is needed, on synthetic sequences with oracle perception:
//! with the gate on, the change-detection figures still hold (the same checks
//! as `live_sequence.rs`), and on the static stretch before the first event only a
//! small part of each non-key frame is perceived.

use semcell_bench::live::sequence::{assert_figures, run_sequence_gated};
use semcell_live::{LiveConfig, PerceptionPath};
use semcell_recon::OraclePerceiver;
use semcell_synth::{EventKind, Sequence, SequenceConfig};

fn check(seed: u64) {
    let seq = Sequence::generate(&SequenceConfig::with_seed(seed)).unwrap();
    let (fig, costs) = run_sequence_gated(
        &seq,
        &OraclePerceiver::from_cell(&seq.cell),
        &semcell_live::LiveConfig::default(),
    )
    .unwrap();
    eprintln!("seed {seed}, oracle, gated: {fig:?}");
    // The checks of live_sequence.rs, tolerances and reasons there, the centroid
    // within the 1 voxel too: measured 0.58 (seed 1) and 0.24 (seed 5) gated
    // with Eq. L.4; 1.35 for seed 1 before it, when every column touched counted full.
    assert_figures(&fig, &format!("seed {seed}, gated"), 1.0);

    // The static frames: from frame 10 (the map has seen most of the cell), none
    // within 10 frames of an event's start or, for the box and the person, of its
    // span; keyframes aside.
    let events: Vec<(usize, usize)> = [
        EventKind::Removed,
        EventKind::Moved,
        EventKind::Added,
        EventKind::Occluded,
        EventKind::Person,
    ]
    .into_iter()
    .map(|k| {
        let e = seq.event(k).unwrap();
        (e.frame, e.until.unwrap_or(e.frame) + 10)
    })
    .collect();
    let every = LiveConfig::default().gate.keyframe_every as usize;
    let stretch: Vec<_> = costs
        .iter()
        .filter(|c| c.frame >= 10 && !c.frame.is_multiple_of(every))
        .filter(|c| events.iter().all(|&(a, b)| !(a..b).contains(&c.frame)))
        .collect();
    assert!(
        stretch.len() >= 5,
        "a static stretch of {} frames",
        stretch.len()
    );
    let fraction = stretch
        .iter()
        .map(|c| c.perceived_px as f64 / c.frame_px as f64)
        .sum::<f64>()
        / stretch.len() as f64;
    let keyframes = costs
        .iter()
        .filter(|c| c.path == PerceptionPath::Whole)
        .count();
    let geometry = costs
        .iter()
        .filter(|c| c.path == PerceptionPath::GeometryOnly)
        .count();
    eprintln!(
        "seed {seed}: {} static frames perceive {:.1} % of the pixels on average; \
         {keyframes} keyframes, {geometry} geometry-only frames of {}",
        stretch.len(),
        100.0 * fraction,
        costs.len()
    );
    // A small fraction: the camera moves on a lap, so newly seen space is perceived.
    assert!(
        fraction <= 0.25,
        "seed {seed}: {:.3} of the pixels perceived",
        fraction
    );
}

#[test]
fn seed_1_gated() {
    check(1);
}

/// Seed 5's person enters at the image border, a strip too small for a region, and
/// the next frames' regions cut off its head and feet: with that depth integrated as
/// geometry it left 8 occupied leaves; what changed and was not perceived now waits
/// for perception (`semcell_live::gate::unexplained_mask`).
#[test]
fn seed_5_gated() {
    check(5);
}
