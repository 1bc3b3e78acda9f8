//! `semcell map` end to end: the 50 posed apc_shelf frames into .bt and .ot, then
//! OctoMap itself (pyoctomap via `reference/octomap_query.py`) reads both files and
//! answers at 1000 seeded points (occupied leaves, free leaves, unknown space, random
//! points in the bounding box): its answers must equal ours at every point, and the
//! .ot log-odds must be bit-identical. Bad input exits with code 2.

#[path = "../../map/tests/octree_common/mod.rs"]
mod octree_common;

use std::process::Command;

use octree_common::{have_pyoctomap, octomap_answers, sample_points};
use semcell_io::shared::require;
use semcell_map::octomap::{read_bt, read_semantic_ot};

fn semcell() -> Command {
    Command::new(env!("CARGO_BIN_EXE_semcell"))
}

#[test]
fn map_apc_shelf_sequence_is_read_by_octomap_with_the_same_answers() {
    let test = "map_apc_shelf_sequence_is_read_by_octomap_with_the_same_answers";
    let Some(data) = require("data/rgbd/apc_shelf", test) else {
        return;
    };
    if !have_pyoctomap(test) {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (bt, ot) = (tmp.path().join("shelf.bt"), tmp.path().join("shelf.ot"));
    let out = semcell()
        .args(["map", "--dataset"])
        .arg(&data)
        .args(["--resolution", "0.01", "--json", "-o"])
        .arg(&bt)
        .arg("-o")
        .arg(&ot)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["frames"], 50);
    assert!(summary["points"].as_u64().unwrap() > 1_000_000);
    assert!(tmp.path().join("shelf.bt.map.json").exists());

    // Our tree, exactly as written (the .ot keeps every node and f32 log-odds; the
    // round trip itself is tested in crates/map/tests/octree_files.rs).
    let (ours, _) = read_semantic_ot(&ot).unwrap();
    assert_eq!(ours.size() as u64, summary["nodes"].as_u64().unwrap());
    let ml = read_bt(&bt).unwrap();
    let points = sample_points(&ours, 50, 1000);
    let p = *ours.params();
    let from_ot = octomap_answers(&ot, &points);
    let from_bt = octomap_answers(&bt, &points);
    assert_eq!(
        from_ot.size,
        ours.size(),
        "OctoMap read every node of the .ot"
    );
    assert_eq!(
        from_bt.size,
        ml.size(),
        "OctoMap read every node of the .bt"
    );
    let mut counts = [0usize; 3];
    for (i, q) in points.iter().enumerate() {
        let state = ours.state_at(*q);
        let ours_l = ours.log_odds_at(*q).map(|l| l as f64);
        assert_eq!(
            from_ot.log_odds[i],
            ours_l,
            ".ot log-odds at {q} ({})",
            state.name()
        );
        let bt_state = from_bt.log_odds[i].map(|l| l >= p.occupied as f64);
        assert_eq!(
            bt_state,
            ours_l.map(|l| l >= p.occupied as f64),
            ".bt state at {q}"
        );
        counts[match state.name() {
            "occupied" => 0,
            "free" => 1,
            _ => 2,
        }] += 1;
    }
    // The sample mixes every answer (250 points are drawn inside each kind of leaf).
    assert!(
        counts.iter().all(|&c| c >= 200),
        "occupied/free/unknown: {counts:?}"
    );
}

#[test]
fn map_bad_input_exits_2_with_one_line() {
    let tmp = tempfile::tempdir().unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "--dataset".into(),
                tmp.path().join("nowhere").display().to_string(),
                "-o".into(),
                "x.bt".into(),
            ],
            "nowhere",
        ),
        (
            vec![
                "--dataset".into(),
                tmp.path().display().to_string(),
                "-o".into(),
                "x.pcx".into(),
            ],
            "unknown extension",
        ),
        (
            vec![
                "--dataset".into(),
                tmp.path().display().to_string(),
                "--resolution".into(),
                "0".into(),
                "-o".into(),
                "x.bt".into(),
            ],
            "resolution",
        ),
    ];
    for (args, needle) in cases {
        let out = semcell().arg("map").args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    }
}
