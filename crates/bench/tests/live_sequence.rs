//! The live map on synthetic sequences with oracle perception (exact labels), against
//! the sequences' exact truth: the "done when" figures, per seed.

use semcell_bench::live::sequence::{assert_figures, run_sequence, Figures};
use semcell_recon::OraclePerceiver;
use semcell_synth::{Sequence, SequenceConfig};

fn run_seed(seed: u64) -> Figures {
    let seq = Sequence::generate(&SequenceConfig::with_seed(seed)).unwrap();
    run_sequence(
        &seq,
        &OraclePerceiver::from_cell(&seq.cell),
        &semcell_live::LiveConfig::default(),
    )
    .unwrap()
}

/// The figures for one seed (tolerances and why in each message).
fn check(seed: u64) {
    let fig = run_seed(seed);
    eprintln!("seed {seed}, oracle: {fig:?}");
    // The 1 voxel. Measured worst with Eq. L.4 (the solid the points shadow
    // down to the support): 0.56 voxel (seed 1's screwdriver; 1.22 before it, when
    // every column touched counted full).
    assert_figures(&fig, &format!("seed {seed}"), 1.0);
}

#[test]
fn seed_1() {
    check(1);
}

#[test]
fn seed_2() {
    check(2);
}

#[test]
fn seed_3() {
    check(3);
}
