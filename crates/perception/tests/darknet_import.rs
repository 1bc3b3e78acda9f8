//! Darknet import (`semcell_perception::darknet_import`) against OpenCV's own Darknet
//! reader (`cv2.dnn.readNetFromDarknet`, run live by reference/darknet_opencv.py):
//! the raw tensors feeding each `[yolo]` layer, on a real photo preprocessed by the
//! imported spec, run by tract (and ONNX Runtime with the `ort` feature).
//!
//! - yolo-fastest-1.1 and -1.1-xl with their real weights: every element within
//!   `1e-4 * max(1, |opencv|)` (f32 runtimes summing in different orders over ~130
//!   layers; measured below 2e-5).
//! - yolov4, yolov4-tiny, yolov3-tiny, yolov4-csp-swish (no weights exist here) with
//!   seeded random weights from reference/darknet_opencv.py, at 160x160 instead of the
//!   cfgs' 608/416/640 (2 cores; the networks are fully convolutional): every element
//!   within `1e-3 * max |opencv|` of its head.

use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_perception::darknet_import::{import_darknet, DarknetImportOptions};
use semcell_perception::{prepare, BackendKind, BackendOptions, Model, ModelDirs, Tensor};
use semcell_testkit::{require, require_tool, run_ok, workspace_root};

const SCRIPT: &str = "reference/darknet_opencv.py";

fn opencv_present(test: &str) -> bool {
    let script = workspace_root().join(SCRIPT);
    require_tool(
        "python3",
        &[script.to_str().unwrap(), "probe"],
        "OpenCV 4 with its Darknet reader (.ci/setup installs it)",
        test,
    )
    .is_some()
}

/// OpenCV's tensors feeding each `[yolo]` layer for `input`.
fn opencv_heads(cfg: &Path, weights: &Path, input: &Tensor, dir: &Path) -> Vec<Vec<f32>> {
    let input_path = dir.join("input.f32");
    let bytes: Vec<u8> = input.data().iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(&input_path, bytes).unwrap();
    let out = dir.join("opencv");
    run_ok(
        Command::new("python3")
            .arg(workspace_root().join(SCRIPT))
            .arg("forward")
            .args([cfg, weights, &input_path, &out]),
    );
    (0..)
        .map(|i| out.join(format!("yolo{i}.f32")))
        .take_while(|p| p.exists())
        .map(|p| {
            std::fs::read(p)
                .unwrap()
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect()
        })
        .collect()
}

/// Imports, runs on `image` with `kind`, compares with OpenCV; returns the largest
/// error relative to `scale(head)` over all heads.
fn compare(
    name: &str,
    cfg: &Path,
    weights: &Path,
    kind: BackendKind,
    relative_to_max: bool,
    dir: &Path,
) -> f32 {
    let models = dir.join("models");
    let report = import_darknet(cfg, weights, &models, &DarknetImportOptions::default()).unwrap();
    let resolved = ModelDirs::new(vec![models]).find(&report.name).unwrap();
    let model = Model::load(&resolved, &BackendOptions { kind, threads: 2 }).unwrap();
    let image = semcell_io::read_color(
        semcell_testkit::shared_path("data/images/dog.jpg").expect("shared images"),
    )
    .unwrap();
    let (input, _) = prepare(&image, &model.spec.input);
    let theirs = opencv_heads(cfg, weights, &input, dir);
    let ours = model.backend.run(input).unwrap();
    let heads = report.model_spec.decoder.as_ref().unwrap().output_names();
    assert_eq!(theirs.len(), heads.len(), "{name}: OpenCV heads");
    let mut worst = 0.0f32;
    for (head, reference) in heads.iter().zip(&theirs) {
        let t = ours.get(head).unwrap();
        assert_eq!(
            t.data().len(),
            reference.len(),
            "{name} {head}: {:?}",
            t.shape()
        );
        let max_ref = reference.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        assert!(
            max_ref > 0.1,
            "{name} {head}: degenerate reference, max |v| = {max_ref}"
        );
        for (i, (&a, &b)) in t.data().iter().zip(reference).enumerate() {
            let scale = if relative_to_max {
                max_ref
            } else {
                b.abs().max(1.0)
            };
            let err = (a - b).abs() / scale;
            assert!(err.is_finite(), "{name} {head}[{i}]: {a} vs {b}");
            worst = worst.max(err);
        }
        eprintln!(
            "{name} {head} ({kind:?}): {:?}, max |opencv| {max_ref:.3}",
            t.shape()
        );
    }
    eprintln!("{name} ({kind:?}): worst relative error {worst:.2e}");
    worst
}

fn backends() -> Vec<BackendKind> {
    let mut kinds = vec![BackendKind::Tract];
    if cfg!(feature = "ort")
        && require_tool(
            "python3",
            &["-c", "import onnxruntime"],
            "python3 with onnxruntime",
            "darknet_import (ort)",
        )
        .is_some()
    {
        kinds.push(BackendKind::Ort);
    }
    kinds
}

#[test]
fn yolo_fastest_heads_match_opencv() {
    let test = "yolo_fastest_heads_match_opencv";
    let Some(dir) = require("models/yolo-fastest", test) else {
        return;
    };
    if !opencv_present(test) {
        return;
    }
    for net in ["yolo-fastest-1.1", "yolo-fastest-1.1-xl"] {
        for kind in backends() {
            let tmp = tempfile::tempdir().unwrap();
            let (cfg, weights) = (
                dir.join(format!("{net}.cfg")),
                dir.join(format!("{net}.weights")),
            );
            let worst = compare(net, &cfg, &weights, kind, false, tmp.path());
            assert!(worst <= 1e-4, "{net} ({kind:?}): {worst:e} > 1e-4");
        }
    }
}

/// `cfg` with `[net]` width and height replaced (fully convolutional networks).
fn resized_cfg(cfg: &Path, size: usize, out: &Path) -> PathBuf {
    let text = std::fs::read_to_string(cfg).unwrap();
    let mut in_net = false;
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            let t = l.trim();
            if t.starts_with('[') {
                in_net = t == "[net]";
            }
            let key = t.split('=').next().unwrap_or("").trim();
            if in_net && (key == "width" || key == "height") {
                format!("{key}={size}")
            } else {
                l.to_string()
            }
        })
        .collect();
    let path = out.join(cfg.file_name().unwrap());
    std::fs::write(&path, lines.join("\n")).unwrap();
    path
}

#[test]
fn random_weight_networks_match_opencv() {
    let test = "random_weight_networks_match_opencv";
    let Some(dir) = require("models/darknet-cfg", test) else {
        return;
    };
    if !opencv_present(test) || require("data/images", test).is_none() {
        return;
    }
    for (seed, net) in ["yolov4-tiny", "yolov3-tiny", "yolov4", "yolov4-csp-swish"]
        .into_iter()
        .enumerate()
    {
        let tmp = tempfile::tempdir().unwrap();
        let cfg = resized_cfg(&dir.join(format!("{net}.cfg")), 160, tmp.path());
        let weights = tmp.path().join(format!("{net}.weights"));
        run_ok(
            Command::new("python3")
                .arg(workspace_root().join(SCRIPT))
                .arg("weights")
                .args([&cfg, &weights])
                .arg(seed.to_string()),
        );
        let worst = compare(net, &cfg, &weights, BackendKind::Tract, true, tmp.path());
        assert!(worst <= 1e-3, "{net}: {worst:e} > 1e-3 of the head's max");
    }
}

/// The imported yolo-fastest models find what the shipped ONNX conversions
/// (`models/yolo-fastest-1.1*.toml`, converted elsewhere) find: same count, same classes,
/// IoU >= 0.99 and score within 1e-3 per detection (tract), on the 8 photos of
/// data/images and 5 TUM fr1/desk frames.
#[test]
fn imported_yolo_fastest_detects_like_shipped_onnx() {
    let test = "imported_yolo_fastest_detects_like_shipped_onnx";
    let (Some(dir), Some(photos), Some(tum)) = (
        require("models/yolo-fastest", test),
        require("data/images", test),
        require("data/rgbd/tum_fr1_desk/rgb", test),
    ) else {
        return;
    };
    let mut images: Vec<PathBuf> = std::fs::read_dir(&photos)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "jpg"))
        .collect();
    let mut frames: Vec<PathBuf> = std::fs::read_dir(&tum)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    images.sort();
    frames.sort();
    images.extend(frames.into_iter().take(5));
    let opts = BackendOptions {
        kind: BackendKind::Tract,
        threads: 2,
    };
    let (mut compared, mut min_iou, mut max_dscore) = (0, 1.0f32, 0.0f32);
    for net in ["yolo-fastest-1.1", "yolo-fastest-1.1-xl"] {
        let tmp = tempfile::tempdir().unwrap();
        let options = DarknetImportOptions {
            // Darknet's coco.names spells some classes the old way (sofa, tvmonitor);
            // the shipped specs use COCO's names.
            names: Some(workspace_root().join("models/coco80.txt")),
            ..Default::default()
        };
        let cfg = dir.join(format!("{net}.cfg"));
        let weights = dir.join(format!("{net}.weights"));
        let report = import_darknet(&cfg, &weights, tmp.path(), &options).unwrap();
        let ours = ModelDirs::new(vec![tmp.path().to_path_buf()])
            .find(&report.name)
            .unwrap();
        let ours = semcell_perception::Detector::load(&ours, &opts).unwrap();
        let shipped = ModelDirs::discover(&[]).find(net).unwrap();
        let shipped = semcell_perception::Detector::load(&shipped, &opts).unwrap();
        assert_eq!(ours.labels(), shipped.labels(), "{net}: labels");
        for path in &images {
            let img = semcell_io::read_color(path).unwrap();
            let a = ours.detect(&img).unwrap().detections;
            let b = shipped.detect(&img).unwrap().detections;
            assert_eq!(a.len(), b.len(), "{net} {path:?}: {a:?} vs {b:?}");
            for (x, y) in a.iter().zip(&b) {
                let iou = x.bbox.iou(&y.bbox);
                assert_eq!(x.class_index, y.class_index, "{net} {path:?}");
                assert!(iou >= 0.99, "{net} {path:?}: IoU {iou} {x:?} vs {y:?}");
                assert!(
                    (x.score - y.score).abs() <= 1e-3,
                    "{net} {path:?}: {x:?} vs {y:?}"
                );
                compared += 1;
                min_iou = min_iou.min(iou);
                max_dscore = max_dscore.max((x.score - y.score).abs());
            }
        }
    }
    eprintln!("{compared} detections compared: min IoU {min_iou}, max |score diff| {max_dscore:e}");
    assert!(
        compared >= 20,
        "only {compared} detections on {} images",
        images.len()
    );
}
