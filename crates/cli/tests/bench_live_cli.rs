//! `semcell bench live --check` on one synthetic sequence with oracle perception: the
//! figures come out as JSON and the exit code follows the issue's bounds. Seed 1 holds
//! every one of them since the instance centroid fills each column by what its points
//! cover (Eq. L.4; before, the screwdriver's thin blade pulled the centroid 1.2 leaves
//! along the tool and this check failed with that one line): a rule that breaks adds a
//! failure line and fails this test.

mod common;

use common::{assert_bad_input, semcell, stdout};

#[test]
fn bench_live_checks_the_issue_bounds() {
    let tmp = tempfile::tempdir().unwrap();
    let out = semcell(
        &[
            "bench", "live", "--real", "none", "--seeds", "1", "--oracle", "--check", "--json",
        ],
        tmp.path(),
    );
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let failures: Vec<&str> = report["failures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(failures.is_empty(), "{failures:?}: {report}");
    assert_eq!(out.status.code(), Some(0));
    let fig = &report["synthetic"][0][1];
    assert_eq!(fig["steady_one_instance"], 5, "{fig}");
    assert_eq!(fig["person_leaves"], 0, "{fig}");
    assert!(fig["removed_absent_after"].as_u64().unwrap() <= 5, "{fig}");
}

#[test]
fn bench_live_refuses_bad_settings() {
    let tmp = tempfile::tempdir().unwrap();
    let out = semcell(
        &[
            "bench",
            "live",
            "--real",
            "none",
            "--seeds",
            "1",
            "--hold-every",
            "1",
        ],
        tmp.path(),
    );
    assert_bad_input(&out, &["--hold-every"]);
}

#[test]
fn bench_live_runs_the_live_config_it_is_given_and_refuses_a_bad_one() {
    let tmp = tempfile::tempdir().unwrap();
    // An instance confirmed only after 1000 observations: no tool of the 160-frame
    // sequence becomes a live instance.
    std::fs::write(tmp.path().join("late.json"), r#"{"confirm_frames": 1000}"#).unwrap();
    let args = [
        "bench",
        "live",
        "--real",
        "none",
        "--seeds",
        "1",
        "--oracle",
        "--json",
        "--live-config",
    ];
    let out = semcell(&[&args[..], &["late.json"]].concat(), tmp.path());
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let fig = &report["synthetic"][0][1];
    assert_eq!(fig["steady_one_instance"], 0, "{fig}");
    // A key LiveConfig does not have, and a value it refuses: one line naming the file.
    std::fs::write(tmp.path().join("typo.json"), r#"{"confirm_frame": 3}"#).unwrap();
    let out = semcell(&[&args[..], &["typo.json"]].concat(), tmp.path());
    assert_bad_input(&out, &["typo.json", "confirm_frame"]);
    std::fs::write(tmp.path().join("zero.json"), r#"{"resolution_m": 0}"#).unwrap();
    let out = semcell(&[&args[..], &["zero.json"]].concat(), tmp.path());
    assert_bad_input(&out, &["zero.json", "resolution_m"]);
}

/// `--segment-config` (the models' segmentation settings, on every command with
/// perception flags): a value SegmentConfig refuses is one line naming the file and
/// its line, exit code 2.
#[test]
fn bench_live_refuses_a_bad_segment_config() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::write(tmp.path().join("seg.toml"), "[depth]\nmax_gap_px = -1\n").unwrap();
    let out = semcell(
        &[
            "bench",
            "live",
            "--real",
            "none",
            "--seeds",
            "1",
            "--segment-config",
            "seg.toml",
        ],
        tmp.path(),
    );
    assert_bad_input(&out, &["seg.toml", "line 2", "-1"]);
}
