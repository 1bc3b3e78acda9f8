//! `semcell dataset` through the binary: convert, stats on the rokey tools set, check
//! on a corrupted copy (every planted error named, exit code 2), split grouped by
//! source photo, merge, map, and bad input (one line naming the file, exit code 2).

mod common;

use std::path::Path;

use common::{assert_bad_input, semcell, stderr, stdout};
use semcell_testkit::require;

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let target = to.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_tree(&p, &target);
        } else {
            std::fs::copy(&p, &target).unwrap();
        }
    }
}

#[test]
fn check_names_each_planted_error_and_exits_2() {
    let Some(sample) = require("data/labelling/yolo_mark", "dataset_check") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("yolo");
    copy_tree(&sample, &dir);
    let ok = semcell(
        &["dataset", "check", "--format", "yolo", "yolo"],
        tmp.path(),
    );
    assert!(ok.status.success(), "{}", stderr(&ok));
    assert!(
        stdout(&ok).starts_with("ok: 10 images, "),
        "{}",
        stdout(&ok)
    );
    // Planted: a class id out of range, a box out of the image, a duplicate line, a
    // bad number, a label without its image, a short line.
    let append = |name: &str, text: &str| {
        let p = dir.join("img").join(name);
        let mut t = std::fs::read_to_string(&p).unwrap();
        if !t.ends_with('\n') {
            t.push('\n');
        }
        std::fs::write(&p, t + text).unwrap();
    };
    append("air1.txt", "7 0.5 0.5 0.1 0.1\n");
    std::fs::write(dir.join("img/air2.txt"), "0 0.98 0.5 0.1 0.1\n").unwrap();
    let first = std::fs::read_to_string(dir.join("img/air3.txt"))
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    std::fs::write(dir.join("img/air3.txt"), format!("{first}\n{first}\n")).unwrap();
    std::fs::write(dir.join("img/bird1.txt"), "1 0.4x 0.5 0.1 0.1\n").unwrap();
    std::fs::remove_file(dir.join("img/bird2.jpg")).unwrap();
    std::fs::write(dir.join("img/air5.txt"), "0 0.5 0.5 0.1\n").unwrap();
    let o = semcell(
        &["dataset", "check", "--format", "yolo", "yolo"],
        tmp.path(),
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    for want in [
        "yolo/img/air1.txt:2: class id 7 out of range (0..2)",
        "yolo/img/air2.txt:1: box 0.98 0.5 0.1 0.1 is outside the image",
        "yolo/img/air3.txt:2: duplicate of line 1",
        "yolo/img/bird1.txt:1: \"0.4x\" is not a number",
        "yolo/img/bird2.txt: label file without an image",
        "yolo/img/air5.txt:1: expected `class cx cy w h`, got 3 numbers",
    ] {
        assert!(
            lines.iter().any(|l| l.starts_with(want)),
            "{want:?} not in:\n{out}"
        );
    }
    assert_eq!(lines.len(), 6, "only the planted errors:\n{out}");
    assert!(stderr(&o).contains("6 problems"), "{}", stderr(&o));
    // convert refuses the same input with the first problem on one line.
    let c = semcell(
        &[
            "dataset", "convert", "--from", "yolo", "--to", "coco", "yolo", "out",
        ],
        tmp.path(),
    );
    assert_bad_input(&c, &["yolo/img/", "and 5 more"]);
    assert!(!tmp.path().join("out").exists(), "no output on bad input");
}

#[test]
fn convert_labelme_to_voc_and_coco_then_stats_split_merge_map() {
    let Some(dir) = require(
        "data/labelling/labelme/instance_segmentation",
        "dataset_convert",
    ) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let input = dir.join("data_annotated");
    let classes = dir.join("labels.txt");
    let (input, classes) = (input.to_str().unwrap(), classes.to_str().unwrap());
    for to in ["voc", "coco", "yolo", "ultralytics", "labelme"] {
        let o = semcell(
            &[
                "dataset",
                "convert",
                "--from",
                "labelme",
                "--to",
                to,
                "--classes",
                classes,
                input,
                to,
            ],
            tmp.path(),
        );
        assert!(o.status.success(), "{to}: {}", stderr(&o));
        assert!(
            stdout(&o).starts_with("3 images, 20 classes"),
            "{}",
            stdout(&o)
        );
    }
    for f in [
        "voc/SegmentationObject/2011_000003.png",
        "coco/annotations.json",
        "yolo/obj.names",
        "ultralytics/data.yaml",
        "labelme/2011_000003.json",
    ] {
        assert!(tmp.path().join(f).is_file(), "{f}");
    }
    let s = semcell(
        &["dataset", "stats", "--format", "coco", "coco", "--json"],
        tmp.path(),
    );
    assert!(s.status.success(), "{}", stderr(&s));
    let stats: serde_json::Value = serde_json::from_str(&stdout(&s)).unwrap();
    // labelme's export has 12 instances: 6 person, 2 bus, one each of bottle, car, chair, sofa.
    assert_eq!(
        (stats["images"].as_u64(), stats["objects"].as_u64()),
        (Some(3), Some(12)),
        "{stats}"
    );
    let person = stats["classes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "person")
        .unwrap();
    assert_eq!(person["instances"], 6);
    // split, merge and map.
    let sp = semcell(
        &[
            "dataset", "split", "--format", "labelme", "labelme", "parts", "--parts", "a=2,b=1",
            "--seed", "3",
        ],
        tmp.path(),
    );
    assert!(sp.status.success(), "{}", stderr(&sp));
    let count = |d: &str| {
        std::fs::read_dir(tmp.path().join(d))
            .unwrap()
            .filter(|e| {
                e.as_ref()
                    .unwrap()
                    .path()
                    .extension()
                    .is_some_and(|x| x == "json")
            })
            .count()
    };
    assert_eq!(count("parts/a") + count("parts/b"), 3);
    assert!(count("parts/a") >= 1 && count("parts/b") >= 1);
    let m = semcell(
        &[
            "dataset", "merge", "--format", "labelme", "--to", "coco", "--out", "merged",
            "parts/a", "parts/b",
        ],
        tmp.path(),
    );
    assert!(m.status.success(), "{}", stderr(&m));
    let merged: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("merged/annotations.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(merged["annotations"].as_array().unwrap().len(), 12);
    let mp = semcell(
        &[
            "dataset",
            "map",
            "--format",
            "coco",
            "merged",
            "mapped",
            "--rename",
            "person=human",
            "--drop",
            "bus",
        ],
        tmp.path(),
    );
    assert!(mp.status.success(), "{}", stderr(&mp));
    let mapped: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("mapped/annotations.json")).unwrap(),
    )
    .unwrap();
    let names: Vec<&str> = mapped["categories"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert!(
        names.contains(&"human") && !names.contains(&"bus") && !names.contains(&"person"),
        "{names:?}"
    );
    assert_eq!(mapped["annotations"].as_array().unwrap().len(), 10);
}

#[test]
fn rokey_stats() {
    let Some(dir) = require("data/tools/rokey", "dataset_rokey_stats") else {
        return;
    };
    let o = semcell(
        &[
            "dataset",
            "stats",
            "--format",
            "ultralytics",
            dir.to_str().unwrap(),
        ],
        Path::new("."),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.starts_with("images 904 "), "{out}");
    assert!(
        out.contains("train 651") && out.contains("valid 253"),
        "{out}"
    );
    assert!(out.contains("Screwdriver"), "{out}");
}

#[test]
fn bad_input_is_one_line_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::create_dir_all(d.join("lm")).unwrap();
    std::fs::write(d.join("lm/a.json"), "{\"shapes\": [").unwrap();
    let o = semcell(
        &[
            "dataset", "convert", "--from", "labelme", "--to", "coco", "lm", "out",
        ],
        d,
    );
    assert_bad_input(&o, &["lm/a.json:1:", "not JSON"]);
    std::fs::create_dir_all(d.join("u/train/images")).unwrap();
    std::fs::write(
        d.join("u/data.yaml"),
        "train: train/images\nnc: 2\nnames: [a]\n",
    )
    .unwrap();
    let o = semcell(&["dataset", "stats", "--format", "ultralytics", "u"], d);
    assert_bad_input(&o, &["u/data.yaml", "nc is 2 but names has 1"]);
    let o = semcell(&["dataset", "check", "--format", "nope", "u"], d);
    assert_eq!(o.status.code(), Some(2));
    let o = semcell(&["dataset", "stats", "--format", "yolo", "missing"], d);
    assert_bad_input(&o, &["missing", "no such file or folder"]);
}

#[test]
fn crops_cut_each_labelled_mask_at_the_segmenter_size() {
    let Some(dir) = require(
        "data/labelling/labelme/instance_segmentation",
        "dataset_crops",
    ) else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let input = dir.join("data_annotated");
    let classes = dir.join("labels.txt");
    let o = semcell(
        &[
            "dataset",
            "crops",
            "--format",
            "labelme",
            "--classes",
            classes.to_str().unwrap(),
            input.to_str().unwrap(),
            "crops",
            "--size",
            "65",
            "--margin",
            "0.2",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    // 12 instances (the 2 ignore regions are not crops).
    assert!(
        stdout(&o).starts_with("12 crops of 65x65"),
        "{}",
        stdout(&o)
    );
    let index: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("crops/crops.json")).unwrap(),
    )
    .unwrap();
    let crops = index["crops"].as_array().unwrap();
    assert_eq!(crops.len(), 12);
    let bottle = crops.iter().find(|c| c["class"] == "bottle").unwrap();
    let file = bottle["file"].as_str().unwrap();
    let mask = semcell_io::labels::palette::read_label_png(
        &tmp.path().join("crops/SegmentationClass").join(file),
    )
    .unwrap();
    assert_eq!(mask.size(), (65, 65));
    // The bottle (class 5 in labels.txt after __ignore__ and _background_) fills a
    // good part of its crop and nothing else is labelled.
    let bottle_px = mask.pixels().iter().filter(|&&v| v == 5).count();
    let other = mask
        .pixels()
        .iter()
        .filter(|&&v| v != 5 && v != 0 && v != 255)
        .count();
    assert!(
        bottle_px > 65 * 65 / 5 && other == 0,
        "{bottle_px} bottle px, {other} other"
    );
    let o = semcell(
        &[
            "dataset",
            "crops",
            "--format",
            "labelme",
            input.to_str().unwrap(),
            "c2",
            "--size",
            "0",
        ],
        tmp.path(),
    );
    assert_bad_input(&o, &["--size"]);
}

#[test]
fn crops_of_a_split_dataset_go_to_each_split_folder() {
    let Some(rokey) = require("data/tools/rokey", "dataset_crops_split") else {
        return;
    };
    // Two photos of rokey, one per split, in ultralytics' layout.
    let tmp = tempfile::tempdir().unwrap();
    let ds = tmp.path().join("ds");
    for split in ["train", "valid"] {
        let images = rokey.join(split).join("images");
        let first = std::fs::read_dir(&images)
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .min()
            .unwrap();
        let stem = first.file_stem().unwrap().to_str().unwrap().to_string();
        for (sub, name) in [
            (
                "images",
                first.file_name().unwrap().to_str().unwrap().to_string(),
            ),
            ("labels", format!("{stem}.txt")),
        ] {
            std::fs::create_dir_all(ds.join(split).join(sub)).unwrap();
            let from = rokey.join(split).join(sub).join(&name);
            std::fs::copy(&from, ds.join(split).join(sub).join(&name)).unwrap();
        }
    }
    std::fs::copy(rokey.join("data.yaml"), ds.join("data.yaml")).unwrap();
    let o = semcell(
        &[
            "dataset",
            "crops",
            "--format",
            "ultralytics",
            "ds",
            "crops",
            "--size",
            "33",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let index: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("crops/crops.json")).unwrap(),
    )
    .unwrap();
    let crops = index["crops"].as_array().unwrap();
    for split in ["train", "valid"] {
        let of_split: Vec<_> = crops.iter().filter(|c| c["split"] == split).collect();
        assert!(!of_split.is_empty(), "no {split} crop in {crops:?}");
        for c in of_split {
            let file = c["file"].as_str().unwrap();
            for sub in ["JPEGImages", "SegmentationClass"] {
                let path = tmp.path().join("crops").join(split).join(sub).join(file);
                assert!(path.is_file(), "{} missing", path.display());
            }
        }
    }
}
