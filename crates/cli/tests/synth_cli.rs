//! `semcell synth` through the binary: the folder it writes, reproducibility, and bad
//! input (exit code 2, one-line error, nothing written).

mod common;

use std::path::Path;
use std::process::Output;

use common::{assert_bad_args, assert_bad_input, read_json, semcell, stderr};

const SMALL: &[&str] = &["--frames", "2", "--width", "160", "--height", "120"];

fn synth(dir: &Path, out: &str, extra: &[&str]) -> Output {
    let mut args = vec!["synth", "--out", out];
    args.extend_from_slice(SMALL);
    args.extend_from_slice(extra);
    semcell(&args, dir)
}

#[test]
fn writes_a_cell_and_reproduces_it() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let o = synth(
        d,
        "a",
        &["--seed", "3", "--noise-m", "0.001", "--tools", "4"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.starts_with("wrote a: 2 frame(s) 160x120"),
        "{stdout}"
    );
    for f in [
        "cell.json",
        "ontology.json",
        "camera-intrinsics.txt",
        "intrinsics.json",
        "frame-000001.color.png",
        "frame-000001.depth.png",
        "frame-000001.pose.txt",
        "truth/frame-000001.class.png",
        "truth/frame-000001.instance.png",
        "truth/objects.json",
        "truth/frames.json",
        "truth/coco.json",
    ] {
        assert!(d.join("a").join(f).is_file(), "{f} missing");
    }
    let manifest = read_json(&d.join("a/cell.json"));
    let config = &manifest["config"];
    assert_eq!(config["seed"], 3);
    assert_eq!(config["tools"], 4);
    assert_eq!(config["depth_noise_m"], 0.001);
    assert_eq!(config["width"], 160);
    let objects = read_json(&d.join("a/truth/objects.json"));
    let tools = objects
        .as_array()
        .unwrap()
        .iter()
        .filter(|o| o["kind"] == "dynamic")
        .count();
    assert_eq!(tools, 4);

    // The written config reproduces the same bytes.
    std::fs::write(d.join("cfg.json"), config.to_string()).unwrap();
    let again = semcell(&["synth", "--out", "b", "--config", "cfg.json"], d);
    assert!(again.status.success(), "{}", stderr(&again));
    for f in ["frame-000001.depth.png", "truth/coco.json", "ontology.json"] {
        assert_eq!(
            std::fs::read(d.join("a").join(f)).unwrap(),
            std::fs::read(d.join("b").join(f)).unwrap(),
            "{f}"
        );
    }

    // The ontology it wrote is a valid one for `semcell ontology`.
    let list = semcell(&["ontology", "list", "--cell", "a"], d);
    assert!(list.status.success(), "{}", stderr(&list));
    assert_eq!(String::from_utf8_lossy(&list.stdout).lines().count(), 1 + 4);

    // Replacing needs --force; with it the cell changes and no temporary folder stays.
    let refused = synth(d, "a", &["--seed", "4"]);
    assert_bad_input(&refused, &["--force"]);
    let forced = synth(d, "a", &["--seed", "4", "--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    let m = read_json(&d.join("a/cell.json"));
    assert_eq!(m["config"]["seed"], 4);
    let hidden: Vec<_> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(hidden.is_empty(), "{hidden:?}");
}

#[test]
fn bad_input_exits_2_with_one_line_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::write(d.join("unknown.json"), r#"{"seed": 1, "tabels": 3}"#).unwrap();
    std::fs::write(d.join("broken.json"), r#"{"seed": "#).unwrap();
    std::fs::create_dir(d.join("occupied")).unwrap();
    std::fs::write(d.join("occupied/notes.txt"), "mine").unwrap();
    let cases: &[(&[&str], &str, &str)] = &[
        (&["--width", "4"], "x", "width/height = 4x480"),
        (&["--noise-m", "-0.1"], "x", "depth_noise_m = -0.1"),
        (
            &["--misplaced", "9", "--tools", "2"],
            "x",
            "misplaced_tools = 9",
        ),
        (&["--config", "unknown.json"], "x", "unknown field `tabels`"),
        (&["--config", "broken.json"], "x", "broken.json"),
        (&["--config", "missing.json"], "x", "missing.json"),
        (&[], "occupied", "is not empty and holds no synthetic cell"),
        (&["--tables", "40"], "x", "no room for table"),
    ];
    for (extra, out, expected) in cases {
        let mut args = vec!["synth", "--out", out, "--frames", "1"];
        args.extend_from_slice(extra);
        assert_bad_args(&args, d, &[expected]);
    }
    assert!(!d.join("x").exists(), "nothing written on bad input");
    assert_eq!(
        std::fs::read_to_string(d.join("occupied/notes.txt")).unwrap(),
        "mine"
    );
    assert_eq!(std::fs::read_dir(d.join("occupied")).unwrap().count(), 1);
}
