//! `semcell bench live --check` on one synthetic sequence with oracle perception: the
//! figures come out as JSON and the exit code follows the issue's bounds. Seed 1 breaks
//! exactly one of them today, the 1-leaf centroid bound (its screwdriver's thin blade
//! pulls the column-filled centroid along the tool, 1.2 leaves; see ARCHITECTURE's
//! live-map section), so the check must fail with that one line and no other: a rule
//! that breaks adds a line and fails this test, a fix of the centroid makes it pass
//! and fails this test too (then expect success here).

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
    assert_eq!(failures, ["seed 1: centroid within the bound"], "{report}");
    assert_eq!(out.status.code(), Some(1));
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
