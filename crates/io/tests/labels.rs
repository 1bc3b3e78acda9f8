//! Label formats against references nobody here wrote: Pillow 9.5's polygon rules
//! (golden file from reference/pillow_polygons.py), labelme's own VOC and COCO exports
//! of its examples (pycocotools decodes the masks: reference/labels_coco_compare.py),
//! and round trips of YOLO_mark's sample and the rokey tools set.

use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_core::Mask;
use semcell_io::labels::palette::read_label_png;
use semcell_io::labels::{self, raster, Format, ReadOptions, Shape};
use semcell_testkit::{require, require_python, run_ok, workspace_root};

#[test]
fn raster_equals_pillow_9_5_on_random_polygons_rectangles_and_circles() {
    let path = workspace_root().join("crates/io/tests/data/pillow_polygons.json");
    let golden: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases = golden["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 400);
    let mut differing = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let (w, h) = (
            case["width"].as_u64().unwrap() as u32,
            case["height"].as_u64().unwrap() as u32,
        );
        let points: Vec<[f64; 2]> = case["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
            .collect();
        let shape = match case["shape"].as_str().unwrap() {
            "rectangle" => Shape::Rectangle(points[0], points[1]),
            "circle" => Shape::Circle {
                center: points[0],
                edge: points[1],
            },
            _ => Shape::Polygon(points),
        };
        let mut mask = Mask::filled(w, h, false);
        raster::fill_shape(&mut mask, &shape);
        let want: Vec<bool> = case["mask"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|r| {
                r.as_str()
                    .unwrap()
                    .chars()
                    .map(|c| c == '1')
                    .collect::<Vec<_>>()
            })
            .collect();
        let wrong = mask
            .pixels()
            .iter()
            .zip(&want)
            .filter(|(a, b)| a != b)
            .count();
        if wrong > 0 {
            differing.push((i, wrong));
        }
    }
    // Exact: the masks are labelme's export rule, not an approximation of it.
    assert!(
        differing.is_empty(),
        "cases differing from Pillow 9.5 (case, pixels): {differing:?}"
    );
}

fn labelme_classes(dir: &Path) -> ReadOptions {
    ReadOptions {
        classes: Some(labels::read_class_names(&dir.join("labels.txt")).unwrap()),
    }
}

fn read_clean(format: Format, input: &Path, options: &ReadOptions) -> labels::LabelSet {
    let (set, problems) = labels::read(format, input, options).unwrap();
    assert!(problems.is_empty(), "{input:?}: {problems:?}");
    set
}

#[test]
fn labelme_to_voc_equals_labelmes_own_export_pixel_for_pixel() {
    let Some(root) = require("data/labelling/labelme", "labelme_to_voc") else {
        return;
    };
    for example in ["instance_segmentation", "semantic_segmentation"] {
        let dir = root.join(example);
        let set = read_clean(
            Format::Labelme,
            &dir.join("data_annotated"),
            &labelme_classes(&dir),
        );
        let out = tempfile::tempdir().unwrap();
        let voc = out.path().join("voc");
        labels::write(Format::Voc, &set, &voc).unwrap();
        let expected = dir.join("data_dataset_voc");
        let mut compared = 0;
        for kind in ["SegmentationClass", "SegmentationObject"] {
            let Ok(entries) = std::fs::read_dir(expected.join(kind)) else {
                continue;
            };
            for e in entries {
                let want_path = e.unwrap().path();
                let name = want_path.file_name().unwrap();
                let want = read_label_png(&want_path).unwrap();
                let got = read_label_png(&voc.join(kind).join(name)).unwrap();
                let wrong = want
                    .pixels()
                    .iter()
                    .zip(got.pixels())
                    .filter(|(a, b)| a != b)
                    .count();
                assert_eq!(
                    (want.size(), wrong),
                    (got.size(), 0),
                    "{example} {kind} {name:?}"
                );
                compared += 1;
            }
        }
        assert_eq!(
            compared,
            if example == "instance_segmentation" {
                6
            } else {
                3
            }
        );
        let names = std::fs::read_to_string(voc.join("class_names.txt")).unwrap();
        assert_eq!(
            names,
            std::fs::read_to_string(expected.join("class_names.txt")).unwrap()
        );
    }
}

#[test]
fn labelme_boxes_to_voc_xml_equal_labelmes_export() {
    let Some(dir) = require("data/labelling/labelme/bbox_detection", "labelme_boxes") else {
        return;
    };
    let set = read_clean(
        Format::Labelme,
        &dir.join("data_annotated"),
        &labelme_classes(&dir),
    );
    let out = tempfile::tempdir().unwrap();
    labels::write(Format::Voc, &set, &out.path().join("voc")).unwrap();
    // Read both back through the VOC reader: the same boxes and classes, to 1e-9 px
    // (both are the labelme points printed in full).
    let opts = ReadOptions {
        classes: Some(set.classes.clone()),
    };
    let ours = read_clean(Format::Voc, &out.path().join("voc"), &opts);
    let theirs = read_clean(Format::Voc, &dir.join("data_dataset_voc"), &opts);
    assert_eq!(ours.images.len(), 3);
    for (a, b) in ours.images.iter().zip(&theirs.images) {
        assert_eq!(a.objects.len(), b.objects.len(), "{:?}", a.file);
        for (p, q) in a.objects.iter().zip(&b.objects) {
            assert_eq!(p.class, q.class);
            for (x, y) in p.bbox.iter().zip(q.bbox) {
                assert!(
                    (x - y).abs() < 1e-9,
                    "{:?}: {:?} vs {:?}",
                    a.file,
                    p.bbox,
                    q.bbox
                );
            }
        }
    }
}

#[test]
fn labelme_to_coco_equals_labelmes_own_export_by_pycocotools() {
    let Some(dir) = require(
        "data/labelling/labelme/instance_segmentation",
        "labelme_to_coco",
    ) else {
        return;
    };
    let Some(()) = require_python("pycocotools, numpy", "labelme_to_coco") else {
        return;
    };
    let set = read_clean(
        Format::Labelme,
        &dir.join("data_annotated"),
        &labelme_classes(&dir),
    );
    let out = tempfile::tempdir().unwrap();
    let coco = out.path().join("coco");
    labels::write(Format::Coco, &set, &coco).unwrap();
    let script = workspace_root().join("reference/labels_coco_compare.py");
    let expected = dir.join("data_dataset_coco/annotations.json");
    let report = run_ok(
        Command::new("python3")
            .arg(script)
            .arg(&expected)
            .arg(coco.join("annotations.json")),
    );
    // pycocotools prints its progress first; the summary is the last line.
    let stdout = String::from_utf8(report.stdout).unwrap();
    let report: serde_json::Value = serde_json::from_str(stdout.lines().last().unwrap()).unwrap();
    assert_eq!(report["instances"], 12, "{report}");
    assert_eq!(report["unmatched"], 0, "{report}");
    // Masks as pycocotools decodes both files' polygons.
    assert!(report["min_iou"].as_f64().unwrap() >= 0.999, "{report}");
    // Boxes and areas are of labelme's Pillow mask. The export was made in January 2020
    // (Pillow 7), whose polygons have one pixel less on 2 of the 12 instances (both
    // multi-part) than Pillow 9.5's, which labelme's VOC export of the same files used
    // and which this crate matches pixel for pixel (test above): 1 px of area allowed.
    assert_eq!(report["bbox_differ"], 0, "{report}");
    assert!(
        report["max_area_difference"].as_f64().unwrap() <= 1.0,
        "{report}"
    );
}

/// The numbers of every line of every label file under `dir`, by file name.
fn yolo_numbers(dir: &Path) -> Vec<(String, Vec<Vec<f64>>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "txt")
                && !["train.txt", "valid.txt", "README.dataset.txt"]
                    .contains(&p.file_name().unwrap().to_str().unwrap())
            {
                let lines = std::fs::read_to_string(&p)
                    .unwrap()
                    .lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(|l| {
                        l.split_whitespace()
                            .map(|t| t.parse::<f64>().unwrap())
                            .collect()
                    })
                    .collect();
                out.push((p.file_name().unwrap().to_string_lossy().into_owned(), lines));
            }
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

fn assert_same_numbers(
    a: &[(String, Vec<Vec<f64>>)],
    b: &[(String, Vec<Vec<f64>>)],
    tolerance: f64,
) -> usize {
    assert_eq!(a.len(), b.len(), "label files");
    let mut values = 0;
    for ((na, la), (nb, lb)) in a.iter().zip(b) {
        assert_eq!((na, la.len()), (nb, lb.len()));
        for (x, y) in la.iter().zip(lb) {
            assert_eq!(x.len(), y.len(), "{na}");
            for (p, q) in x.iter().zip(y) {
                assert!((p - q).abs() <= tolerance, "{na}: {p} vs {q}");
                values += 1;
            }
        }
    }
    values
}

#[test]
fn yolo_mark_round_trips_losslessly() {
    let Some(dir) = require("data/labelling/yolo_mark", "yolo_mark_round_trip") else {
        return;
    };
    let set = read_clean(Format::Yolo, &dir, &ReadOptions::default());
    assert_eq!(
        (set.classes.as_slice(), set.images.len()),
        (["air".to_string(), "bird".to_string()].as_slice(), 10)
    );
    let out = tempfile::tempdir().unwrap();
    labels::write(Format::Yolo, &set, &out.path().join("yolo")).unwrap();
    let again = read_clean(
        Format::Yolo,
        &out.path().join("yolo"),
        &ReadOptions::default(),
    );
    assert_eq!(again.classes, set.classes);
    // 1e-6: the bound; the numbers go through pixels and back in f64.
    let n = assert_same_numbers(
        &yolo_numbers(&dir),
        &yolo_numbers(&out.path().join("yolo")),
        1e-6,
    );
    assert!(n >= 50, "{n} numbers compared");
    // Through COCO and labelme and back: the same boxes.
    for via in [Format::Coco, Format::Labelme, Format::Ultralytics] {
        let mid = out.path().join(via.name());
        labels::write(via, &set, &mid).unwrap();
        let back = read_clean(
            via,
            &mid,
            &ReadOptions {
                classes: Some(set.classes.clone()),
            },
        );
        let end = out.path().join(format!("{}-yolo", via.name()));
        labels::write(Format::Yolo, &back, &end).unwrap();
        assert_same_numbers(&yolo_numbers(&dir), &yolo_numbers(&end), 1e-6);
    }
}

fn rokey() -> Option<PathBuf> {
    require("data/tools/rokey", "rokey")
}

#[test]
fn rokey_ultralytics_polygons_load_and_round_trip() {
    let Some(dir) = rokey() else { return };
    let (set, problems) = labels::read(Format::Ultralytics, &dir, &ReadOptions::default()).unwrap();
    assert_eq!(set.classes.len(), 17);
    assert_eq!(set.classes[13], "Screwdriver");
    let stats = labels::ops::Stats::of(&set);
    assert_eq!(
        (stats.splits["train"], stats.splits["valid"]),
        (651, 253),
        "{stats}"
    );
    assert!(problems.len() < 10, "{problems:?}");
    let out = tempfile::tempdir().unwrap();
    labels::write(Format::Ultralytics, &set, &out.path().join("u")).unwrap();
    let (again, _) = labels::read(
        Format::Ultralytics,
        &out.path().join("u"),
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(
        (again.classes.clone(), again.images.len()),
        (set.classes.clone(), set.images.len())
    );
    let n = assert_same_numbers(
        &yolo_numbers(&dir.join("train")),
        &yolo_numbers(&out.path().join("u/train")),
        1e-6,
    );
    assert!(n > 10_000, "{n} numbers compared");
}

/// Copies the files of `from` into `to` (one level of folders, as the samples have).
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

/// Each planted error, as `(file name, line, words the message must contain)`.
pub const PLANTED: [(&str, Option<usize>, &str); 6] = [
    ("air1.txt", Some(2), "class id 7 out of range"),
    ("air2.txt", Some(1), "outside the image"),
    ("air3.txt", Some(2), "duplicate of line 1"),
    ("bird1.txt", Some(1), "\"0.4x\" is not a number"),
    ("bird2.txt", None, "label file without an image"),
    ("air5.txt", Some(1), "expected `class cx cy w h`"),
];

/// Plants [`PLANTED`] into a copy of YOLO_mark's sample.
pub fn plant_errors(dir: &Path) {
    let edit = |name: &str, f: &dyn Fn(&str) -> String| {
        let p = dir.join("img").join(name);
        let text = std::fs::read_to_string(&p).unwrap();
        std::fs::write(&p, f(&text)).unwrap();
    };
    edit("air1.txt", &|t| {
        format!("{}7 0.5 0.5 0.1 0.1\n", ensure_newline(t))
    });
    edit("air2.txt", &|_| "0 0.98 0.5 0.1 0.1\n".into());
    edit("air3.txt", &|t| {
        let first = t.lines().next().unwrap();
        format!("{first}\n{first}\n")
    });
    edit("bird1.txt", &|_| "1 0.4x 0.5 0.1 0.1\n".into());
    edit("air5.txt", &|_| "0 0.5 0.5 0.1\n".into());
    std::fs::remove_file(dir.join("img/bird2.jpg")).unwrap();
}

fn ensure_newline(t: &str) -> String {
    if t.ends_with('\n') || t.is_empty() {
        t.to_string()
    } else {
        format!("{t}\n")
    }
}

#[test]
fn check_names_every_planted_error_with_file_and_line() {
    let Some(dir) = require("data/labelling/yolo_mark", "check_planted") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let copy = tmp.path().join("yolo");
    copy_tree(&dir, &copy);
    let (_, clean) = labels::read(Format::Yolo, &copy, &ReadOptions::default()).unwrap();
    assert!(clean.is_empty(), "the sample itself is clean: {clean:?}");
    plant_errors(&copy);
    let (_, problems) = labels::read(Format::Yolo, &copy, &ReadOptions::default()).unwrap();
    for (name, line, words) in PLANTED {
        let found = problems.iter().any(|p| {
            p.file.file_name().unwrap() == name && p.line == line && p.message.contains(words)
        });
        assert!(
            found,
            "{name}:{line:?} {words:?} not reported; got {problems:#?}"
        );
    }
    assert_eq!(
        problems.len(),
        PLANTED.len(),
        "exactly the planted errors: {problems:#?}"
    );
}

#[test]
fn voc_and_coco_exports_read_back_and_rewrite_equal() {
    let Some(dir) = require(
        "data/labelling/labelme/instance_segmentation",
        "voc_coco_read",
    ) else {
        return;
    };
    let Some(()) = require_python("pycocotools, numpy", "voc_coco_read") else {
        return;
    };
    let opts = labelme_classes(&dir);
    // VOC: labelme's class and object PNGs read as instance masks, written again.
    let voc = read_clean(Format::Voc, &dir.join("data_dataset_voc"), &opts);
    let instances: usize = voc
        .images
        .iter()
        .map(|i| i.objects.iter().filter(|o| o.class.is_some()).count())
        .sum();
    assert_eq!(instances, 12);
    let out = tempfile::tempdir().unwrap();
    labels::write(Format::Voc, &voc, &out.path().join("voc")).unwrap();
    for e in std::fs::read_dir(dir.join("data_dataset_voc/SegmentationClass")).unwrap() {
        let want_path = e.unwrap().path();
        let got_path = out
            .path()
            .join("voc/SegmentationClass")
            .join(want_path.file_name().unwrap());
        let (want, got) = (
            read_label_png(&want_path).unwrap(),
            read_label_png(&got_path).unwrap(),
        );
        let wrong = want
            .pixels()
            .iter()
            .zip(got.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!((want.size(), wrong), (got.size(), 0), "{want_path:?}");
        // Object ids are renumbered 1..n (labelme's skip the ignore region's number);
        // each object's pixels are the same set.
        let want_obj = read_label_png(
            &dir.join("data_dataset_voc/SegmentationObject")
                .join(want_path.file_name().unwrap()),
        )
        .unwrap();
        let got_obj = read_label_png(
            &out.path()
                .join("voc/SegmentationObject")
                .join(want_path.file_name().unwrap()),
        )
        .unwrap();
        let ids = |img: &semcell_core::LabelImage| {
            let mut v: Vec<u16> = img.pixels().to_vec();
            v.sort_unstable();
            v.dedup();
            v
        };
        let (a, b) = (ids(&want_obj), ids(&got_obj));
        assert_eq!(a.len(), b.len(), "{want_path:?}");
        for (x, y) in a.iter().zip(&b) {
            let same = want_obj
                .pixels()
                .iter()
                .zip(got_obj.pixels())
                .all(|(p, q)| (p == x) == (q == y));
            assert!(same, "{want_path:?}: object {x} is not object {y}");
        }
    }
    // COCO: labelme's annotations.json read and written again, compared by pycocotools.
    let expected = dir.join("data_dataset_coco/annotations.json");
    let coco = read_clean(Format::Coco, &expected, &opts);
    labels::write(Format::Coco, &coco, &out.path().join("coco")).unwrap();
    let script = workspace_root().join("reference/labels_coco_compare.py");
    let report = run_ok(
        Command::new("python3")
            .arg(script)
            .arg(&expected)
            .arg(out.path().join("coco/annotations.json")),
    );
    let stdout = String::from_utf8(report.stdout).unwrap();
    let report: serde_json::Value = serde_json::from_str(stdout.lines().last().unwrap()).unwrap();
    assert_eq!(
        (report["instances"].as_u64(), report["unmatched"].as_u64()),
        (Some(12), Some(0)),
        "{report}"
    );
    assert!(report["min_iou"].as_f64().unwrap() >= 0.999, "{report}");
    // Boxes and areas recomputed from the polygons: boxes equal, areas within a pixel
    // (Pillow 9.5 vs the export's Pillow 7, as above).
    assert_eq!(report["bbox_differ"], 0, "{report}");
    assert!(
        report["max_area_difference"].as_f64().unwrap() <= 1.0,
        "{report}"
    );
}
