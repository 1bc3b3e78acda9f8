//! `train_segmenter` on a small rokey subset (a CI-sized version of the recipe): crops
//! of 8 training and 4 validation photos, 3 epochs; the exported model loads as a
//! segmenter with tract and ONNX Runtime and gives the same masks as Python
//! onnxruntime (reference/train_onnxruntime.py) on every validation crop (IoU >= 0.99
//! per crop); the loss goes down; bad input is refused naming the file, nothing
//! exported.

use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_io::labels::{self, Format, LabelSet, ReadOptions};
use semcell_perception::crops::{write_crops, CropConfig};
use semcell_perception::segment::Segmenter;
use semcell_perception::{BackendKind, BackendOptions, ModelDirs};
use semcell_testkit::{require, require_python, run_ok, workspace_root};
use semcell_train::segmenter::data::CropSet;
use semcell_train::{train_segmenter, KillAt, Quiet, SegmenterRequest};

/// The first `n` photos of each split with labelled objects, as a crops folder.
fn crops(rokey: &Path, dir: &Path) -> PathBuf {
    let (set, problems) =
        labels::read(Format::Ultralytics, rokey, &ReadOptions::default()).unwrap();
    assert!(problems.is_empty(), "{problems:?}");
    let mut subset = LabelSet::new(set.classes.clone());
    for (split, n) in [("train", 8), ("valid", 4)] {
        subset.images.extend(
            set.images
                .iter()
                .filter(|i| i.split.as_deref() == Some(split) && !i.objects.is_empty())
                .take(n)
                .cloned(),
        );
    }
    let out = dir.join("crops");
    write_crops(&subset, &CropConfig::default(), &out).unwrap();
    out
}

fn request(crops: &Path, out: &Path) -> SegmenterRequest {
    SegmenterRequest {
        crops: crops.to_path_buf(),
        train_split: "train".into(),
        valid_split: "valid".into(),
        base: ModelDirs::new(vec![workspace_root().join("models")])
            .find("deeplabv3")
            .unwrap(),
        out: out.to_path_buf(),
        name: "toolseg".into(),
        epochs: 3,
        batch: 4,
        lr: 0.003,
        seed: 0,
        patience: 5,
        backend: BackendOptions {
            kind: BackendKind::Tract,
            threads: 2,
        },
        resume: false,
    }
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
fn a_small_subset_trains_and_its_export_matches_python_onnxruntime() {
    let Some(rokey) = require("data/tools/rokey", "train_segmenter") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let crops = crops(&rokey, tmp.path());
    let out = tmp.path().join("out");
    let outcome = train_segmenter(&request(&crops, &out), &mut Quiet).unwrap();
    println!(
        "{} epochs, best {}: tuned {:?} / in the box {:?} / boxes {:?}",
        outcome.history.len(),
        outcome.best_epoch,
        (outcome.tuned.pa, outcome.tuned.miou),
        (outcome.tuned_in_box.pa, outcome.tuned_in_box.miou),
        (outcome.boxes.pa, outcome.boxes.miou)
    );
    let (first, last) = (&outcome.history[0], outcome.history.last().unwrap());
    assert!(last.loss < first.loss, "{:?}", outcome.history);
    // Killed when epoch 3 starts and resumed, the run equals the straight one to the
    // bit (the classifier, AdamW's moments and step are in the checkpoint; the crop
    // order is seeded by epoch).
    let out2 = tmp.path().join("out2");
    let mut req = request(&crops, &out2);
    let killed = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        train_segmenter(&req, &mut KillAt("epoch 3/3"))
    }));
    assert!(killed.is_err(), "the run was not killed");
    req.resume = true;
    let resumed = train_segmenter(&req, &mut Quiet).unwrap();
    assert_eq!(resumed.history, outcome.history);
    assert_eq!(resumed.best_epoch, outcome.best_epoch);
    assert_eq!(resumed.tuned.miou, outcome.tuned.miou);
    assert!(out.join("toolseg.toml").is_file() && out.join("miou.png").is_file());
    let valid = CropSet::read(&crops, "valid").unwrap();
    let model = ModelDirs::new(vec![out.clone()]).find("toolseg").unwrap();
    let python = require_python("onnxruntime, onnx, numpy", "train_segmenter_python").is_some();
    for kind in backends() {
        let seg = Segmenter::load(&model, &BackendOptions { kind, threads: 2 }).unwrap();
        assert_eq!(seg.labels().len(), 18, "{kind}: background and 17 tools");
        for (image, _) in &valid.pairs {
            let img = semcell_io::read_color(image).unwrap();
            let input = seg.prepare(&img);
            let output = seg.run_tensor(input.clone()).unwrap();
            let scores = output.scores();
            let ours = scores.argmax_grid();
            if !python {
                continue;
            }
            let dir = tempfile::tempdir().unwrap();
            let (inp, res) = (dir.path().join("in.f32"), dir.path().join("out.f32"));
            let bytes: Vec<u8> = input.data().iter().flat_map(|v| v.to_le_bytes()).collect();
            std::fs::write(&inp, bytes).unwrap();
            run_ok(
                Command::new("python3").args([
                    workspace_root()
                        .join("reference/train_onnxruntime.py")
                        .to_str()
                        .unwrap(),
                    model.model_path.to_str().unwrap(),
                    inp.to_str().unwrap(),
                    "257",
                    "257",
                    res.to_str().unwrap(),
                    "nhwc",
                ]),
            );
            let py: Vec<f32> = std::fs::read(&res)
                .unwrap()
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect();
            assert_eq!(py.len(), 257 * 257 * 18, "{kind}");
            // The logits, relative to max(1, |v|).
            let mut worst = 0.0f32;
            for y in 0..257 {
                for x in 0..257 {
                    for c in 0..18 {
                        let v = py[(y * 257 + x) * 18 + c];
                        worst = worst.max((scores.get(x, y, c) - v).abs() / v.abs().max(1.0));
                    }
                }
            }
            assert!(worst <= 1e-3, "{kind}: logits differ by {worst} (relative)");
            // Python's arg-max per pixel (NHWC, first maximum on ties, as numpy's).
            let theirs: Vec<u16> = py
                .chunks_exact(18)
                .map(|p| (0..18).fold(0, |best, c| if p[c] > p[best] { c } else { best }) as u16)
                .collect();
            // Every pixel's class, and the IoU of each class present in either.
            let agree = ours.iter().zip(&theirs).filter(|(a, b)| a == b).count();
            assert!(
                agree as f64 >= 0.99 * ours.len() as f64,
                "{kind}: {agree} pixels agree"
            );
            for class in 1..18u16 {
                let (mut both, mut either) = (0usize, 0usize);
                for (a, b) in ours.iter().zip(&theirs) {
                    let (a, b) = (*a == class, *b == class);
                    both += usize::from(a && b);
                    either += usize::from(a || b);
                }
                if either > 0 {
                    let iou = both as f64 / either as f64;
                    assert!(
                        iou >= 0.99,
                        "{kind} {}: class {class} IoU {iou}",
                        image.display()
                    );
                }
            }
        }
    }
}

#[test]
fn bad_input_is_refused_naming_the_file_and_nothing_is_exported() {
    let Some(rokey) = require("data/tools/rokey", "train_segmenter_bad") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    let crops = crops(&rokey, tmp.path());
    let out = tmp.path().join("out");
    // No class list.
    let names = crops.join("class_names.txt");
    let kept = std::fs::read(&names).unwrap();
    std::fs::remove_file(&names).unwrap();
    let e = train_segmenter(&request(&crops, &out), &mut Quiet)
        .err()
        .unwrap();
    assert!(
        e.is_bad_input() && e.to_string().contains("class_names.txt"),
        "{e}"
    );
    std::fs::write(&names, kept).unwrap();
    // A crop without its mask.
    let masks = crops.join("train/SegmentationClass");
    let first = std::fs::read_dir(&masks)
        .unwrap()
        .next()
        .unwrap()
        .unwrap()
        .path();
    std::fs::remove_file(&first).unwrap();
    let e = train_segmenter(&request(&crops, &out), &mut Quiet)
        .err()
        .unwrap();
    assert!(
        e.is_bad_input() && e.to_string().contains(first.to_str().unwrap()),
        "{e}"
    );
    // A base whose classifier cannot be found: a detector.
    let mut req = request(&crops, &out);
    req.base = ModelDirs::new(vec![workspace_root().join("models")])
        .find("yolox-nano")
        .unwrap();
    let e = train_segmenter(&req, &mut Quiet).err().unwrap();
    let text = e.to_string();
    assert!(
        e.is_bad_input() && text.contains("yolox") && text.contains("no head to train found"),
        "{e}"
    );
    assert!(!out.join("toolseg.toml").exists(), "a model was exported");
}
