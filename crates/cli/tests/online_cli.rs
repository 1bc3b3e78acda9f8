//! `semcell offline` + `semcell online` end to end on a synthetic cell with oracle
//! perception, and their errors (exit code 2, one line naming the problem).

use std::path::Path;
use std::process::{Command, Output};

fn semcell(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_semcell"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("run semcell")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn offline_then_online_on_a_synthetic_cell() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = semcell(
        &[
            "synth", "--out", "synth", "--seed", "2", "--frames", "1", "--width", "320",
            "--height", "240",
        ],
        d,
    );
    assert!(o.status.success(), "{}", text(&o));
    let o = semcell(
        &[
            "offline",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle",
        ],
        d,
    );
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("dining table #1"), "{}", text(&o));
    assert!(d.join("cell/survey/static.json").is_file());
    std::fs::copy(d.join("synth/ontology.json"), d.join("cell/ontology.json")).unwrap();
    let o = semcell(
        &[
            "online",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle",
            "--json",
        ],
        d,
    );
    assert!(o.status.success(), "{}", text(&o));
    let scene: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let answers = scene["answers"].as_array().unwrap();
    assert!(answers.iter().any(|a| a["found"] == true), "{scene}");
    assert!(scene["examined_px"].as_u64().unwrap() <= scene["frame_px"].as_u64().unwrap());
    assert!(d.join("cell/online/0001-all/cloud.ply").is_file());
}

#[test]
fn bad_requests_exit_2_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = semcell(
        &[
            "synth", "--out", "synth", "--seed", "3", "--frames", "1", "--width", "160",
            "--height", "120",
        ],
        d,
    );
    assert!(o.status.success(), "{}", text(&o));
    // No survey yet.
    let o = semcell(
        &[
            "online",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle",
            "--find",
            "cup",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("no offline survey"), "{}", text(&o));
    // An object the ontology does not know.
    assert!(semcell(
        &[
            "offline",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle"
        ],
        d
    )
    .status
    .success());
    let o = semcell(
        &[
            "online",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle",
            "--find",
            "spanner",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("no relation for \"spanner\""),
        "{}",
        text(&o)
    );
    // A corrupt survey names its file.
    std::fs::write(d.join("cell/survey/static.json"), "{").unwrap();
    let o = semcell(
        &["online", "--cell", "cell", "--dataset", "synth", "--oracle"],
        d,
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("static.json"), "{}", text(&o));
    // No frames at all.
    let o = semcell(&["offline", "--cell", "cell"], d);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    // A missing config file.
    let o = semcell(
        &[
            "offline",
            "--cell",
            "cell",
            "--dataset",
            "synth",
            "--oracle",
            "--config",
            "nope.json",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("nope.json"), "{}", text(&o));
}

#[test]
fn demo_runs_on_the_synthetic_cell_and_says_where_to_look() {
    let dir = tempfile::tempdir().unwrap();
    let o = semcell(&["demo", "--synthetic", "--out", "demo"], dir.path());
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("synthetic work cell") && t.contains("oracle"),
        "{t}"
    );
    assert!(t.contains("Look at:") && t.contains("overlay.png"), "{t}");
    assert!(dir
        .path()
        .join("demo/cell/online/0001-all/scene.json")
        .is_file());
}
