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
