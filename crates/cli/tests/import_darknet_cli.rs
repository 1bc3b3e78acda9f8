//! `semcell models import-darknet`: a real Darknet network becomes a model that
//! `semcell detect` runs; bad input is a one-line error naming the file, exit code 2,
//! and nothing written.

mod common;

use common::{assert_bad_input, semcell, stderr, stdout};
use semcell_testkit::require;

#[test]
fn imports_yolo_fastest_and_detects_with_it() {
    let test = "imports_yolo_fastest_and_detects_with_it";
    let (Some(dir), Some(images)) = (
        require("models/yolo-fastest", test),
        require("data/images", test),
    ) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, weights) = (
        dir.join("yolo-fastest-1.1.cfg"),
        dir.join("yolo-fastest-1.1.weights"),
    );
    // COCO's names (Darknet's coco.names spells some the old way), so that the
    // results carry COCO category ids.
    let names = semcell_testkit::workspace_root().join("models/coco80.txt");
    let o = semcell(
        &[
            "models",
            "import-darknet",
            cfg.to_str().unwrap(),
            weights.to_str().unwrap(),
            "--names",
            names.to_str().unwrap(),
            "--out",
            "m",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("imported yolo-fastest-1.1"),
        "{}",
        stdout(&o)
    );
    for f in [
        "yolo-fastest-1.1.onnx",
        "yolo-fastest-1.1.toml",
        "yolo-fastest-1.1.txt",
    ] {
        assert!(tmp.path().join("m").join(f).is_file(), "{f}");
    }
    let dog = images.join("dog.jpg");
    let o = semcell(
        &[
            "detect",
            dog.to_str().unwrap(),
            "--models",
            "m",
            "--model",
            "yolo-fastest-1.1",
            "--backend",
            "tract",
            "--out",
            "det",
            "--no-overlay",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let json = std::fs::read_to_string(tmp.path().join("det/detections.json")).unwrap();
    // dog.jpg: a dog (COCO category 18) among the detections.
    assert!(json.contains("\"category_id\": 18"), "{json}");
}

#[test]
fn truncated_weights_are_bad_input_and_write_nothing() {
    let test = "truncated_weights_are_bad_input_and_write_nothing";
    let Some(dir) = require("models/yolo-fastest", test) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let full = std::fs::read(dir.join("yolo-fastest-1.1.weights")).unwrap();
    let cut = tmp.path().join("cut.weights");
    std::fs::write(&cut, &full[..full.len() / 2]).unwrap();
    let cfg = dir.join("yolo-fastest-1.1.cfg");
    let o = semcell(
        &[
            "models",
            "import-darknet",
            cfg.to_str().unwrap(),
            "cut.weights",
            "--out",
            "m",
        ],
        tmp.path(),
    );
    assert_bad_input(&o, &["cut.weights: truncated: layer"]);
    assert!(!tmp.path().join("m").exists(), "nothing may be written");
}
