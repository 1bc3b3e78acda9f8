//! `semcell train detector` through the binary: bad input is one line naming the file,
//! exit code 2, and nothing in --out (the training itself is tested in
//! crates/train/tests/train.rs).

mod common;

use common::{assert_bad_input, s, semcell};
use semcell_testkit::require;

#[test]
fn a_training_folder_without_labels_exits_2_naming_it() {
    let Some(rokey) = require("data/tools/rokey", "train_cli") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    let images = data.join("train/images");
    std::fs::create_dir_all(&images).unwrap();
    let first = std::fs::read_dir(rokey.join("train/images"))
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    std::fs::copy(&first, images.join(first.file_name().unwrap())).unwrap();
    std::fs::write(
        data.join("data.yaml"),
        "train: train/images\nnc: 1\nnames: ['tool']\n",
    )
    .unwrap();
    let out = tmp.path().join("out");
    let o = semcell(
        &[
            "train",
            "detector",
            "--data",
            s(&data),
            "--valid",
            s(&data),
            "--out",
            s(&out),
        ],
        tmp.path(),
    );
    assert_bad_input(&o, &[s(&data.join("train/labels")), "no label files"]);
    assert!(!out.exists(), "--out was written");
}
