//! `semcell_bench::fusion` on a few frames of a synthetic sequence with oracle labels:
//! every case inserts the points the export writes for the peers, and the export's
//! files hold exactly those points, images and poses.

use semcell_bench::fusion::{self, Case, FusionBench};
use semcell_core::ClassTable;
use semcell_map::fusion::{labelled_cloud, FusionConfig};
use semcell_recon::OraclePerceiver;
use semcell_synth::{Sequence, SequenceConfig};

#[test]
fn cases_insert_the_exported_points() {
    let seq = Sequence::generate(&SequenceConfig::with_seed(3)).unwrap();
    let raw: Vec<_> = seq
        .cell
        .frames
        .iter()
        .take(3)
        .map(|f| f.frame.clone())
        .collect();
    let perceiver = OraclePerceiver::from_cell(&seq.cell);
    let mut classes = ClassTable::default();
    let frames = fusion::perceive_frames(raw, &perceiver, &mut classes).unwrap();
    assert!(
        frames.iter().all(|f| f.labelled_fraction() > 0.5),
        "oracle labels most pixels"
    );
    let bench = FusionBench {
        resolutions_m: vec![0.05],
        threads: vec![1, 2],
        warmup: 0,
        repeats: 1,
        ..FusionBench::default()
    };
    let results = fusion::run(&frames, &classes, &bench, &Case::ALL, |_, _, _| {}).unwrap();
    assert_eq!(results.len(), 6, "3 cases x 2 thread counts");

    let dir = tempfile::tempdir().unwrap();
    fusion::export::export(dir.path(), &frames, &classes, &bench, "test").unwrap();
    let meta: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("meta.json")).unwrap()).unwrap();
    let fusion_config = FusionConfig {
        excluded_classes: classes.id("person").into_iter().collect(),
        ..bench.fusion.clone()
    };
    let mut total = 0usize;
    for (i, f) in frames.iter().enumerate() {
        let lc = labelled_cloud(&f.frame, &f.labels, Some(&f.scores), &fusion_config).unwrap();
        let bytes = std::fs::read(dir.path().join(format!("frame_{i:03}.points.f64"))).unwrap();
        assert_eq!(bytes.len(), 24 * lc.cloud.len());
        assert_eq!(meta["frames"][i]["points"], lc.cloud.len());
        // The first point, posed: the same doubles.
        let pose = f.frame.world_from_camera.unwrap();
        let p = (pose * lc.cloud.positions[0]).to_array();
        let x = f64::from_le_bytes(bytes[..8].try_into().unwrap());
        assert_eq!(x, p[0]);
        let (w, h) = f.frame.depth.size();
        let depth = std::fs::metadata(dir.path().join(format!("frame_{i:03}.depth.u16"))).unwrap();
        assert_eq!(depth.len(), 2 * (w * h) as u64);
        total += lc.cloud.len();
    }
    let mean = total as f64 / frames.len() as f64;
    for r in &results {
        // Tolerance: a mean of integers over 3 frames, exact in f64.
        assert_eq!(
            r.points_per_frame, mean,
            "{:?} inserts the exported points",
            r.case
        );
        assert!(r.ms_per_frame.median_ms > 0.0 && r.occupied_leaves > 0);
    }
    let labelled = results
        .iter()
        .find(|r| r.case == Case::Fusion)
        .unwrap()
        .labelled_leaves;
    assert!(labelled > 0, "the fusion case labels leaves");
    assert_eq!(
        results
            .iter()
            .find(|r| r.case == Case::Occupancy)
            .unwrap()
            .labelled_leaves,
        0
    );
}
