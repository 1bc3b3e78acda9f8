//! `semcell train detector`'s library on real data: a small subset of the rokey tools
//! (3 classes, 30 training images) and the real YOLOX-nano.
//!
//! - Training works: the loss of the last epoch is below 0.7 x the first's, and the
//!   exported model's mAP@0.5 on its training images is at least 0.3 above the
//!   untrained head's and at least 0.5 (a broken loss, assignment or optimiser stays
//!   near the untrained head; measured numbers are printed).
//! - The export is the trained head: its output through tract (and ONNX Runtime when
//!   found) equals the candle forward on the same image's f32 features within 1e-4
//!   absolute (f32 sums of 64 products in different orders; sigmoid outputs in [0, 1],
//!   box logits of order 1), and `Detector::detect` gives the same detections (IoU >=
//!   0.99, score within 1e-4); Python onnxruntime (reference/train_onnxruntime.py) gives
//!   the same output within `5e-4 * max(1, |value|)` (~360 f32 nodes summed in other
//!   orders; measured 1.1e-4; the shipped detectors' golden test allows 1e-3 on scores).
//! - Bad input (no labels, a class id out of range, a base model without a YOLOX head)
//!   is refused naming the file, before anything is written.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use candle_core::Tensor;
use semcell_io::labels::{self, Format, LabelSet, ReadOptions};
use semcell_perception::{prepare, BackendKind, BackendOptions, Detector, ModelDirs};
use semcell_testkit::{require, require_python, run_ok, workspace_root};
use semcell_train::data::DataSource;
use semcell_train::export::export;
use semcell_train::features::FeatureExtractor;
use semcell_train::head::Head;
use semcell_train::head_graph::{find_head, HeadGraph};
use semcell_train::validate::{decode_rows, output_rows, Decoding};
use semcell_train::{
    checkpoint, train_detector, Depth, KillAt, Quiet, TrainConfig, TrainOutcome, TrainRequest,
};

const ROKEY: &str = "data/tools/rokey";

/// The subset: the 3 classes with the most training objects, the first 30 training
/// images showing one of them, other objects dropped.
fn subset(rokey: &Path, dir: &Path) -> LabelSet {
    let (set, problems) =
        labels::read(Format::Ultralytics, rokey, &ReadOptions::default()).unwrap();
    assert!(problems.is_empty(), "{problems:?}");
    let mut counts = vec![0usize; set.classes.len()];
    for img in set
        .images
        .iter()
        .filter(|i| i.split.as_deref() == Some("train"))
    {
        for o in &img.objects {
            counts[o.class.unwrap()] += 1;
        }
    }
    let mut order: Vec<usize> = (0..counts.len()).collect();
    order.sort_by_key(|&c| std::cmp::Reverse(counts[c]));
    let keep = &order[..3];
    let mut out = LabelSet::new(keep.iter().map(|&c| set.classes[c].clone()).collect());
    for img in set
        .images
        .iter()
        .filter(|i| i.split.as_deref() == Some("train"))
    {
        let mut img = img.clone();
        img.objects.retain(|o| keep.contains(&o.class.unwrap()));
        for o in &mut img.objects {
            o.class = keep.iter().position(|&c| Some(c) == o.class);
        }
        if !img.objects.is_empty() && out.images.len() < 30 {
            out.images.push(img);
        }
    }
    labels::write(Format::Ultralytics, &out, dir).unwrap();
    out
}

fn base_model() -> semcell_perception::ResolvedModel {
    ModelDirs::new(vec![workspace_root().join("models")])
        .find("yolox-nano")
        .unwrap()
}

fn request(data: &Path, out: &Path, config: TrainConfig) -> TrainRequest {
    let source = DataSource {
        path: data.to_path_buf(),
        format: "ultralytics".into(),
        split: Some("train".into()),
    };
    TrainRequest {
        train: source.clone(),
        // Validation on the training images: the test asks whether it learnt them.
        valid: source,
        base: base_model(),
        out: out.to_path_buf(),
        name: "tools3".into(),
        config,
        backend: BackendOptions {
            kind: BackendKind::Tract,
            threads: 2,
        },
        resume: false,
    }
}

struct Trained {
    _tmp: tempfile::TempDir,
    data: PathBuf,
    out: PathBuf,
    outcome: TrainOutcome,
}

/// One training run shared by the tests of this file.
fn trained() -> Option<&'static Trained> {
    static RUN: OnceLock<Option<Trained>> = OnceLock::new();
    RUN.get_or_init(|| {
        let rokey = require(ROKEY, "train")?;
        let tmp = tempfile::tempdir().unwrap();
        let data = tmp.path().join("data");
        subset(&rokey, &data);
        let out = tmp.path().join("out");
        let config = TrainConfig {
            // 6 epochs: loss 5.93 -> 2.67 and mAP@0.5 0.265 -> 0.937 (measured
            // 2026-12-18; 12 gave 1.60 and 0.992), far inside the bounds below.
            epochs: 6,
            batch: 8,
            copies: 1,
            lr: 4e-3,
            patience: 6,
            min_instances: 1,
            branches: true,
            stems: true,
            ..TrainConfig::default()
        };
        let outcome = train_detector(&request(&data, &out, config), &mut Quiet).unwrap();
        for r in &outcome.history {
            println!(
                "epoch {}: loss {:.4}, mAP@0.5 {:.4}",
                r.epoch, r.loss.total, r.map50
            );
        }
        println!(
            "untrained mAP@0.5 {:.4}, best {:.4}",
            outcome.initial_map50, outcome.evaluation.map50
        );
        Some(Trained {
            _tmp: tmp,
            data,
            out,
            outcome,
        })
    })
    .as_ref()
}

#[test]
fn a_small_subset_trains_and_its_export_detects_the_training_objects() {
    let Some(t) = trained() else { return };
    let h = &t.outcome.history;
    let (first, last) = (h[0].loss.total, h[h.len() - 1].loss.total);
    assert!(last < 0.7 * first, "loss {first} -> {last}");
    let (before, after) = (t.outcome.initial_map50, t.outcome.evaluation.map50);
    assert!(
        after >= before + 0.3 && after >= 0.5,
        "mAP@0.5 {before} -> {after}"
    );
    for f in [
        "tools3.onnx",
        "tools3.toml",
        "tools3.txt",
        "train/loss.png",
        "train/map.svg",
        "train/best.safetensors",
    ] {
        assert!(t.out.join(f).is_file(), "{f} missing");
    }
}

/// The trained head of the shared run (branches and stems trained too).
fn trained_head(t: &Trained) -> Head {
    let graph = base_graph();
    let head = Head::new(&graph, 3, 0, Depth::Stems).unwrap();
    checkpoint::load(&head, None, &t.out.join("train/best.safetensors")).unwrap();
    head
}

fn base_graph() -> HeadGraph {
    let base = base_model();
    find_head(&base.model_path, "output", &[8, 16, 32], (416, 416)).unwrap()
}

/// The candle forward of `head` on `img`'s f32 features: output rows.
fn candle_rows(
    head: &Head,
    dir: &Path,
    img: &semcell_core::RgbImage,
    kind: BackendKind,
) -> (Vec<f32>, semcell_perception::Letterbox) {
    let base = base_model();
    let graph = base_graph();
    let options = BackendOptions { kind, threads: 2 };
    let depth = head.depth();
    let ex = FeatureExtractor::new(
        &graph,
        depth,
        &base.spec.input,
        &dir.join(format!("features-{kind}-{depth:?}.onnx")),
        &options,
    )
    .unwrap();
    let (feats, lb) = ex.features_f32(img).unwrap();
    let channels = graph.feature_channels(depth).unwrap();
    let tensors: Vec<Vec<Tensor>> = feats
        .iter()
        .zip(&channels)
        .map(|(level, &c)| {
            level
                .iter()
                .map(|f| Tensor::from_vec(f.clone(), (f.len() / c, c), &head.device).unwrap())
                .collect()
        })
        .collect();
    let rows = output_rows(&head.forward(&tensors, 1).unwrap()).unwrap();
    (rows.flatten_all().unwrap().to_vec1().unwrap(), lb)
}

fn backends() -> Vec<BackendKind> {
    let mut out = vec![BackendKind::Tract];
    let choice = semcell_perception::backend::auto::choose(
        semcell_perception::BackendRequest::Auto,
        &ModelDirs::discover(&[]),
    );
    if choice.backend == BackendKind::Ort {
        out.push(BackendKind::Ort);
    } else {
        println!("ONNX Runtime not found: tract only ({})", choice.reason);
    }
    out
}

#[test]
fn the_export_equals_the_training_forward_in_tract_and_ort() {
    let Some(t) = trained() else { return };
    let head = trained_head(t);
    equal_to_the_forward(&head, &t.out, "tools3", &t.data, true);
}

#[test]
fn head_only_and_branch_exports_equal_their_forward() {
    // The other recipes (branches frozen; branches trained, stems frozen): an untrained
    // head with the base's reg/obj (and branch) weights and a seeded cls, exported and
    // run like the trained one.
    let Some(t) = trained() else { return };
    for (depth, name) in [(Depth::Head, "plain"), (Depth::Branches, "branches")] {
        let head = Head::new(&base_graph(), 3, 5, depth).unwrap();
        assert_eq!(head.depth(), depth);
        let out = t.out.join(name);
        let base = base_model();
        let labels = ["a", "b", "c"].map(String::from);
        let exported = export(&base_graph(), &head, &base.spec, &labels, name, &out).unwrap();
        assert_eq!(
            exported
                .model_spec
                .description
                .contains("branch convolutions"),
            depth == Depth::Branches,
            "{}",
            exported.model_spec.description
        );
        equal_to_the_forward(&head, &out, name, &t.data, false);
    }
}

/// The exported model `name` in `dir` gives `head`'s candle forward on the first three
/// images of `data`, and the same detections (some, if `detects`).
fn equal_to_the_forward(head: &Head, dir: &Path, name: &str, data: &Path, detects: bool) {
    let dirs = ModelDirs::new(vec![dir.to_path_buf()]);
    let model = dirs.find(name).unwrap();
    let set = labels::read(Format::Ultralytics, data, &ReadOptions::default())
        .unwrap()
        .0;
    for kind in backends() {
        let options = BackendOptions { kind, threads: 2 };
        let mut detector = Detector::load(&model, &options).unwrap();
        detector.thresholds.score = 0.05;
        for image in set.images.iter().take(3) {
            let img = semcell_io::read_color(&image.file).unwrap();
            let (want, lb) = candle_rows(head, dir, &img, kind);
            let (input, _) = prepare(&img, detector.input());
            let got = detector.model().backend.run(input).unwrap();
            let got = got.get("output").unwrap();
            assert_eq!(got.shape(), &[1, 3549, 8]);
            let worst = got
                .data()
                .iter()
                .zip(&want)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            assert!(worst <= 1e-4, "{kind}: output differs by {worst}");
            // The same detections through Detector::detect and the training decode.
            let labels: Vec<String> = detector.labels().to_vec();
            let decoding = Decoding {
                decoder: model.spec.decoder.as_ref().unwrap(),
                thresholds: detector.thresholds,
                labels: &labels,
                input_size: (416, 416),
                channels: &[64, 64, 64],
            };
            let sample = semcell_train::features::Sample {
                image: 0,
                copy: 0,
                boxes: Vec::new(),
                letterbox: lb,
                features: Vec::new(),
            };
            let ours = decode_rows(&want, 3549, 8, &sample, &decoding).unwrap();
            let theirs = detector.detect(&img).unwrap().detections;
            assert_eq!(ours.len(), theirs.len(), "{kind}");
            assert!(
                !detects || !theirs.is_empty(),
                "{kind}: nothing detected on a training image"
            );
            for (a, b) in ours.iter().zip(&theirs) {
                assert_eq!(a.class_index, b.class_index);
                assert!((a.score - b.score).abs() <= 1e-4, "{kind}: {a:?} vs {b:?}");
                assert!(a.bbox.iou(&b.bbox) >= 0.99, "{kind}: {a:?} vs {b:?}");
            }
        }
    }
}

#[test]
fn python_onnxruntime_gives_the_same_output() {
    let Some(t) = trained() else { return };
    if require_python(
        "onnxruntime, onnx, numpy",
        "python_onnxruntime_gives_the_same_output",
    )
    .is_none()
    {
        return;
    }
    let model = ModelDirs::new(vec![t.out.clone()]).find("tools3").unwrap();
    let options = BackendOptions {
        kind: BackendKind::Tract,
        threads: 2,
    };
    let detector = Detector::load(&model, &options).unwrap();
    let set = labels::read(Format::Ultralytics, &t.data, &ReadOptions::default())
        .unwrap()
        .0;
    let img = semcell_io::read_color(&set.images[0].file).unwrap();
    let (input, _) = prepare(&img, detector.input());
    let dir = tempfile::tempdir().unwrap();
    let (inp, out) = (dir.path().join("input.f32"), dir.path().join("output.f32"));
    std::fs::write(
        &inp,
        input
            .data()
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect::<Vec<u8>>(),
    )
    .unwrap();
    let tract = detector.model().backend.run(input).unwrap();
    run_ok(
        Command::new("python3").args([
            workspace_root()
                .join("reference/train_onnxruntime.py")
                .to_str()
                .unwrap(),
            model.model_path.to_str().unwrap(),
            inp.to_str().unwrap(),
            "416",
            "416",
            out.to_str().unwrap(),
        ]),
    );
    let bytes = std::fs::read(&out).unwrap();
    let py: Vec<f32> = bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    let ours = tract.get("output").unwrap().data();
    assert_eq!(py.len(), ours.len());
    // Relative to max(1, |value|), as the Darknet import's check: box logits reach ~5.
    let worst = py
        .iter()
        .zip(ours)
        .map(|(a, b)| (a - b).abs() / a.abs().max(1.0))
        .fold(0.0f32, f32::max);
    println!("onnxruntime vs tract: max |diff| / max(1, |v|) = {worst:e}");
    assert!(worst <= 5e-4, "onnxruntime differs by {worst} (relative)");
}

/// The error of a run that must be refused, after checking nothing was written.
fn refused(req: &TrainRequest) -> String {
    let err = train_detector(req, &mut Quiet).unwrap_err();
    assert!(err.is_bad_input(), "{err}");
    assert!(!req.out.exists(), "{err}: --out was written");
    let text = err.to_string();
    assert_eq!(text.lines().count(), 1, "{text}");
    text
}

#[test]
fn bad_input_is_refused_naming_the_file_before_anything_is_written() {
    let Some(rokey) = require(ROKEY, "bad_input") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    let set = subset(&rokey, &data);
    let out = tmp.path().join("out");
    let config = TrainConfig {
        epochs: 1,
        ..TrainConfig::default()
    };

    // A class id out of range in one label file: that file and line.
    let bad = data
        .join("train/labels")
        .join(format!("{}.txt", set.images[3].stem()));
    let text = std::fs::read_to_string(&bad).unwrap();
    std::fs::write(&bad, format!("{text}\n7 0.5 0.5 0.1 0.1\n")).unwrap();
    let err = refused(&request(&data, &out, config.clone()));
    assert!(
        err.contains(&bad.display().to_string()) && err.contains("7"),
        "{err}"
    );
    std::fs::write(&bad, text).unwrap();

    // A base model whose head cannot be found: a YOLOX spec on FastestDet's graph.
    if let Some(fastest) = require("models/fastestdet/FastestDet.onnx", "bad_input") {
        let models = tmp.path().join("models");
        std::fs::create_dir_all(&models).unwrap();
        std::fs::copy(&fastest, models.join("other.onnx")).unwrap();
        std::fs::copy(
            workspace_root().join("models/coco80.txt"),
            models.join("coco80.txt"),
        )
        .unwrap();
        let spec =
            std::fs::read_to_string(workspace_root().join("models/yolox-nano.toml")).unwrap();
        let spec = spec
            .replace("yolox-nano/yolox_nano.onnx", "other.onnx")
            .replace("name = \"images\"", "name = \"input.1\"");
        std::fs::write(models.join("other.toml"), spec).unwrap();
        let mut req = request(&data, &out, config.clone());
        req.base = ModelDirs::new(vec![models.clone()]).find("other").unwrap();
        let err = refused(&req);
        assert!(
            err.starts_with(&models.join("other.onnx").display().to_string())
                && err.contains("no head to train found"),
            "{err}"
        );
    }

    // A training folder without labels: the labels folder is named.
    std::fs::remove_dir_all(data.join("train/labels")).unwrap();
    let err = refused(&request(&data, &out, config));
    // (data.yaml says `path: .`, so the folder is named `DATA/./train/labels`.)
    assert!(
        err.starts_with(&data.display().to_string())
            && err.contains("train/labels: no label files"),
        "{err}"
    );
}

#[test]
fn resume_goes_on_exactly_where_the_run_stopped() {
    // A run killed after 2 of 3 epochs and resumed equals 3 epochs straight: same loss
    // and mAP to the bit (AdamW's moments and step are in the checkpoint, batches are
    // seeded by epoch, features are recomputed deterministically).
    let Some(rokey) = require(ROKEY, "resume") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    subset(&rokey, &data);
    let config = |epochs| TrainConfig {
        epochs,
        batch: 8,
        copies: 0,
        min_instances: 1,
        branches: true,
        ..TrainConfig::default()
    };
    let straight = train_detector(
        &request(&data, &tmp.path().join("a"), config(3)),
        &mut Quiet,
    )
    .unwrap();
    // The same run killed when epoch 3 starts (after epoch 2's checkpoint), then resumed.
    let out = tmp.path().join("b");
    let mut req = request(&data, &out, config(3));
    let killed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        train_detector(&req, &mut KillAt("epoch 3/3"))
    }));
    assert!(killed.is_err(), "the run was not killed");
    req.resume = true;
    let resumed = train_detector(&req, &mut Quiet).unwrap();
    assert_eq!(resumed.history.len(), 3);
    for (a, b) in straight.history.iter().zip(&resumed.history) {
        assert_eq!(
            (a.loss.total, a.map50),
            (b.loss.total, b.map50),
            "epoch {}",
            a.epoch
        );
    }
    // A run state made for other classes is refused, naming it.
    let state = out.join("train/state.json");
    let text = std::fs::read_to_string(&state).unwrap().replacen(
        "\"classes\": [",
        "\"classes\": [\"other\", ",
        1,
    );
    std::fs::write(&state, text).unwrap();
    let err = train_detector(&req, &mut Quiet).unwrap_err().to_string();
    assert!(
        err.starts_with(&state.display().to_string()) && err.contains("made for classes"),
        "{err}"
    );
}

#[test]
fn the_branches_of_yolox_nano_are_found_and_other_convolutions_refused() {
    let graph = base_graph();
    for l in &graph.levels {
        let b = l.branches.as_ref().unwrap();
        assert_eq!((b.cls.len(), b.reg.len(), b.cls[0].dw.channels), (2, 2, 64));
        assert_eq!(b.cls[0].dw.weight.len(), 64 * 9);
        let s = l.stem.as_ref().unwrap();
        assert_eq!(s.conv.out, 64);
        assert_eq!(s.conv.inp, [64, 128, 256][(l.stride / 16) as usize]);
    }
    assert_eq!(
        graph.feature_channels(Depth::Stems).unwrap(),
        [64, 128, 256]
    );
    // The depthwise convolutions made dense (group 1): no branches to train, and a run
    // asking for them is refused naming the base file, before anything is written.
    let mut model = graph.model.clone();
    let mut changed = 0;
    for n in &mut model.graph.as_mut().unwrap().node {
        for a in &mut n.attribute {
            if a.name.as_deref() == Some("group") && a.i == Some(64) {
                a.i = Some(1);
                changed += 1;
            }
        }
    }
    assert!(changed >= 12, "{changed} depthwise convolutions");
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("dense.onnx");
    std::fs::write(&path, semcell_onnx::Model(model).to_bytes()).unwrap();
    let dense = find_head(&path, "output", &[8, 16, 32], (416, 416)).unwrap();
    let why = dense.levels[0].branches.as_ref().unwrap_err();
    assert!(why.contains("not a depthwise 3x3"), "{why}");
    for depth in [Depth::Branches, Depth::Stems] {
        let err = Head::new(&dense, 3, 0, depth).err().unwrap().to_string();
        assert!(
            err.starts_with(&path.display().to_string()) && err.contains("branch convolutions"),
            "{err}"
        );
    }
    assert!(Head::new(&dense, 3, 0, Depth::Head).is_ok());
}
