//! DeepLabV3 (../shared/models/deeplabv3-mnv2-voc) on real crops against the Python
//! onnxruntime reference (reference/onnx_segment.py, golden in
//! tests/golden/segment/deeplab.json): two-stage masks, by both mask rules, on boxes
//! from two kinds of source, and raw full-frame label images.
//!
//! - `gt`: the COCO ground-truth boxes of VOC classes (segmentation apart from detection);
//! - `yolov12n`, `yolox-nano`: the boxes real detectors propose, taken from the detector
//!   goldens (tests/golden/detect/<model>.json, made with onnxruntime by
//!   reference/onnx_detect.py) on the 30 COCO images and the 9 TUM fr1/desk frames.
//!
//! Every object must match with IoU >= 0.99 (issue 3); the test reports count and
//! minimum IoU per source. The reference reads PNGs of *our* decoding of every image it
//! uses (JPEG decoders differ by a few levels, which alone moves ~1 % of a mask border),
//! and the golden holds a checksum of those pixels, so the comparison isolates
//! segmentation. Regenerate the golden with
//! `cargo test --release -p semcell-perception --test segment_deeplab -- --ignored`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_core::{BBox, Detection, Mask, PixelWindow, RgbImage};
use semcell_io::coco::RleJson;
use semcell_perception::segment::{
    segment_detections, segment_raw, MaskRule, SegmentConfig, Segmenter,
};
use semcell_perception::{BackendOptions, ModelDirs};
use semcell_testkit::{require, require_python, run_ok, shared_dir, workspace_root};
use serde::Deserialize;

const MODEL: &str = "models/deeplabv3-mnv2-voc/deeplab_v3_1_default_1.opset11.onnx";
/// Full-frame (raw) images of the reference (its `RAW_IMAGES`).
const RAW_IMAGES: [&str; 4] = [
    "data/images/000000000139.jpg",
    "data/images/000000001503.jpg",
    "data/images/000000002431.jpg",
    "data/rgbd/tum_fr1_desk/rgb/1305031453.359684.png",
];

#[derive(Deserialize)]
struct Golden {
    decoded_by: String,
    image_checksums: BTreeMap<String, String>,
    detectors: Vec<String>,
    margin_frac: f32,
    min_probability: f32,
    objects: Vec<Object>,
    raw: Vec<Raw>,
}

#[derive(Deserialize)]
struct Object {
    /// Where the box came from: "gt" or a detector's name.
    source: String,
    image: String,
    /// The detector's score (absent for ground-truth boxes).
    score: Option<f32>,
    label: String,
    voc_class: usize,
    bbox: [f32; 4],
    window: [u32; 4],
    area: u64,
    mask: RleJson,
    mask_probability: RleJson,
}

#[derive(Deserialize)]
struct Raw {
    image: String,
    classes: BTreeMap<String, RleJson>,
}

fn golden_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/segment/deeplab.json")
}

fn load_golden(path: &Path) -> Golden {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `sum((i + 1) * byte_i) mod 2^64` over the row-major RGB bytes, as the reference.
fn pixel_checksum(img: &RgbImage) -> String {
    let sum = img
        .pixels()
        .iter()
        .flatten()
        .enumerate()
        .fold(0u64, |acc, (i, &b)| {
            acc.wrapping_add((i as u64 + 1).wrapping_mul(b as u64))
        });
    format!("{sum:016x}")
}

/// The images of every detector golden (tests/golden/detect/*.json): the reference takes
/// detector boxes from some of them.
fn detector_golden_images() -> BTreeSet<String> {
    #[derive(Deserialize)]
    struct DetectGolden {
        images: Vec<DetectImage>,
    }
    #[derive(Deserialize)]
    struct DetectImage {
        file: String,
    }
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/detect");
    let mut files = BTreeSet::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let golden: DetectGolden =
                serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
            files.extend(golden.images.into_iter().map(|i| i.file));
        }
    }
    files
}

/// PNGs of our decoding of every image the reference may read: the COCO images, those
/// of the detector goldens (COCO and TUM) and the raw images.
fn dump_decoded(dir: &Path) {
    let shared = shared_dir().unwrap();
    let coco =
        semcell_io::coco::read_dataset(shared.join("data/coco/instances_val2017_indoor_a.json"))
            .unwrap();
    let mut rels: BTreeSet<String> = coco
        .images
        .iter()
        .map(|i| format!("data/coco/val2017/{}", i.file_name))
        .collect();
    rels.extend(detector_golden_images());
    rels.extend(RAW_IMAGES.map(String::from));
    for rel in rels {
        let png = dir.join(format!("{}.png", rel.replace('/', "__")));
        semcell_io::write_color_png(png, &read(&rel)).unwrap();
    }
}

/// Runs reference/onnx_segment.py on our decoded images, writing `out`, on the first
/// `max_images` COCO images and (for the detector sources) `max_frames` TUM frames.
fn run_reference(decoded: &Path, out: &Path, max_images: usize, max_frames: usize) {
    let run = run_ok(
        Command::new("python3")
            .arg(workspace_root().join("reference/onnx_segment.py"))
            .arg("--shared")
            .arg(shared_dir().unwrap())
            .arg("--decoded")
            .arg(decoded)
            .arg("--max-images")
            .arg(max_images.to_string())
            .arg("--max-frames")
            .arg(max_frames.to_string())
            .arg("--out")
            .arg(out),
    );
    eprint!("{}", String::from_utf8_lossy(&run.stdout));
}

fn reference_tools(test: &str) -> Option<()> {
    require_python("onnxruntime, cv2, numpy, pycocotools", test)
}

fn segmenter() -> Segmenter {
    let dirs = ModelDirs::discover(&[]);
    let model = dirs.find("deeplabv3").expect("deeplabv3 spec in models/");
    Segmenter::load(&model, &BackendOptions::default()).expect("DeepLabV3 loads in tract")
}

fn decode(rle: &RleJson) -> Mask {
    rle.to_rle().unwrap().to_mask().unwrap()
}

fn read(rel: &str) -> RgbImage {
    semcell_io::read_color(shared_dir().unwrap().join(rel)).unwrap()
}

#[test]
fn two_stage_masks_equal_the_golden() {
    if require(MODEL, "two_stage_masks_equal_the_golden").is_none() {
        return;
    }
    let golden = load_golden(&golden_path());
    // The issue asks for detector crops of the default detector and YOLOX-nano.
    for model in ["yolov12n", "yolox-nano"] {
        assert!(golden.detectors.iter().any(|d| d == model), "{model}");
    }
    let stats = check_two_stage(&golden);
    assert_eq!(stats["gt"].objects, 71, "ground-truth objects");
    for model in &golden.detectors {
        let s = &stats[model];
        // Boxes on most of the 30 COCO images and on the TUM frames.
        assert!(s.objects >= 50, "{model}: {} objects", s.objects);
        assert!(s.tum_objects >= 1, "{model}: no objects on TUM frames");
    }
}

#[test]
fn raw_label_images_equal_the_golden() {
    if require(MODEL, "raw_label_images_equal_the_golden").is_none() {
        return;
    }
    check_raw(&load_golden(&golden_path()));
}

/// The reference run live on freshly decoded images (a subset, to stay quick).
#[test]
fn masks_equal_the_live_reference() {
    let test = "masks_equal_the_live_reference";
    if require(MODEL, test).is_none() || reference_tools(test).is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    dump_decoded(dir.path());
    let out = dir.path().join("deeplab.json");
    run_reference(dir.path(), &out, 6, 2);
    let golden = load_golden(&out);
    let stats = check_two_stage(&golden);
    for source in std::iter::once("gt").chain(golden.detectors.iter().map(String::as_str)) {
        assert!(stats.contains_key(source), "no objects from {source}");
    }
    check_raw(&golden);
}

/// Rewrites tests/golden/segment/deeplab.json (run with `-- --ignored`).
#[test]
#[ignore]
fn regenerate_golden() {
    let test = "regenerate_golden";
    if require(MODEL, test).is_none() || reference_tools(test).is_none() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    dump_decoded(dir.path());
    run_reference(dir.path(), &golden_path(), 30, 9);
}

/// Our decoding of `rel`, checked against the pixels the reference used.
fn read_checked(golden: &Golden, rel: &str) -> RgbImage {
    let img = read(rel);
    assert_eq!(
        golden.decoded_by, "semcell",
        "the reference must read our decoded pixels"
    );
    assert_eq!(
        Some(&pixel_checksum(&img)),
        golden.image_checksums.get(rel),
        "{rel}: decoded pixels differ from those the golden was made from; regenerate it \
         (see the module docs)"
    );
    img
}

/// Objects of one source and how closely they match the reference.
#[derive(Default)]
struct SourceStats {
    objects: usize,
    /// Objects on TUM frames (PNG, not COCO JPEG).
    tum_objects: usize,
    /// Minimum IoU by the argmax rule and by the probability rule.
    min_iou: [f64; 2],
    sum_iou: [f64; 2],
    /// Masks (over both rules) equal to the reference's pixel for pixel.
    identical: usize,
}

/// One golden object to check: its description, the detection, the reference's masks
/// by the two rules.
type GoldenObject = (String, Detection, [Mask; 2]);

/// Segments every golden object from its box, asserts IoU >= 0.99 per object and rule,
/// and returns (after printing) the statistics per source.
fn check_two_stage(golden: &Golden) -> BTreeMap<String, SourceStats> {
    let seg = segmenter();
    let config = SegmentConfig {
        margin_frac: golden.margin_frac,
        ..Default::default()
    };
    let config_p = SegmentConfig {
        mask_rule: MaskRule::Probability,
        min_probability: golden.min_probability,
        ..config.clone()
    };
    // All the cores as lanes: each image's objects are segmented in one call, their
    // crops side by side (`segmenter_masks`), as the pipeline does.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert_eq!(
        seg.lanes(),
        cores,
        "the segmenter spends its threads as lanes"
    );
    let mut images: BTreeMap<&str, RgbImage> = BTreeMap::new();
    let mut stats: BTreeMap<String, SourceStats> = BTreeMap::new();
    let mut failures = Vec::new();
    // Per image, in golden order: (description, detection, the reference's two masks).
    let mut per_image: BTreeMap<&str, Vec<GoldenObject>> = BTreeMap::new();
    for o in &golden.objects {
        let img = images
            .entry(&o.image)
            .or_insert_with(|| read_checked(golden, &o.image));
        let bbox = BBox::new(o.bbox[0], o.bbox[1], o.bbox[2], o.bbox[3]);
        let what = format!("{} {} {} {:?}", o.source, o.image, o.label, o.bbox);
        // Same crop as the reference (floor/ceil of the grown, clamped box).
        let w =
            PixelWindow::from_box(&bbox, config.margin_frac, img.width(), img.height()).unwrap();
        assert_eq!([w.x0, w.y0, w.width, w.height], o.window, "{what}");
        // Our label map picks the class the reference's own COCO-to-VOC table picked.
        assert_eq!(
            config.label_map.resolve(&o.label, seg.labels()),
            Some(o.voc_class),
            "{what}"
        );
        let det = Detection {
            class_index: 0,
            label: o.label.clone(),
            score: o.score.unwrap_or(1.0),
            bbox,
        };
        let theirs = [decode(&o.mask), decode(&o.mask_probability)];
        assert_eq!(theirs[0].count() as u64, o.area, "{what}");
        let s = stats.entry(o.source.clone()).or_insert(SourceStats {
            min_iou: [1.0; 2],
            ..Default::default()
        });
        s.objects += 1;
        s.tum_objects += usize::from(o.image.starts_with("data/rgbd/"));
        per_image
            .entry(&o.image)
            .or_default()
            .push((what, det, theirs));
    }
    for (image, objects) in &per_image {
        let img = &images[image];
        let dets: Vec<Detection> = objects.iter().map(|(_, d, _)| d.clone()).collect();
        for (rule, config) in [&config, &config_p].into_iter().enumerate() {
            let out = segment_detections(img, None, &dets, Some(&seg), config).unwrap();
            assert_eq!(out.objects.len(), objects.len(), "{image}");
            for (ours, (what, det, theirs)) in out.objects.iter().zip(objects) {
                let theirs = &theirs[rule];
                let source = what.split(' ').next().unwrap();
                let s = stats.get_mut(source).unwrap();
                assert_eq!(ours.method.name(), "segmenter", "{what}");
                // In input order.
                assert_eq!(ours.object.detection.bbox, det.bbox, "{what}");
                let iou = ours.object.mask.iou(theirs);
                s.min_iou[rule] = s.min_iou[rule].min(iou);
                s.sum_iou[rule] += iou;
                s.identical += usize::from(ours.object.mask.pixels() == theirs.pixels());
                // Tolerance from the issue: IoU >= 0.99 per object, for both rules
                // (argmax; softmax per cell, interpolated, >= threshold). Same pixels in;
                // what may differ is f32 rounding (normalisation, tract vs onnxruntime
                // kernels, bilinear weights), which can flip pixels only where two
                // logits nearly tie.
                if iou < 0.99 {
                    failures.push(format!(
                        "{what} rule {}: IoU {iou:.4} (ours {} px, reference {} px)",
                        ["argmax", "probability"][rule],
                        ours.object.mask.count(),
                        theirs.count()
                    ));
                }
            }
        }
    }
    for (source, s) in &stats {
        let n = s.objects as f64;
        eprintln!(
            "{source}: {} objects ({} on TUM frames); mask IoU min {:.6} / {:.6}, mean \
             {:.6} / {:.6} (argmax / probability rule); {} of {} masks identical",
            s.objects,
            s.tum_objects,
            s.min_iou[0],
            s.min_iou[1],
            s.sum_iou[0] / n,
            s.sum_iou[1] / n,
            s.identical,
            2 * s.objects
        );
    }
    assert!(
        failures.is_empty(),
        "{} masks below IoU 0.99:\n{}",
        failures.len(),
        failures.join("\n")
    );
    stats
}

fn check_raw(golden: &Golden) {
    let seg = segmenter();
    for r in &golden.raw {
        let img = read_checked(golden, &r.image);
        let raw = segment_raw(&img, &seg, SegmentConfig::default().sampling).unwrap();
        let n = (img.width() * img.height()) as usize;
        // The reference's label image from its per-class masks (0 = background).
        let mut theirs = vec![0u16; n];
        for (class, rle) in &r.classes {
            let id: u16 = class.parse().unwrap();
            let mask = decode(rle);
            for (t, &m) in theirs.iter_mut().zip(mask.pixels()) {
                if m {
                    *t = id;
                }
            }
            // Classes covering at least 1 % of the frame: IoU >= 0.99, as for crops.
            if mask.count() * 100 >= n {
                let iou = raw.labels.map(|l| l == id).iou(&mask);
                assert!(iou >= 0.99, "{} class {class}: IoU {iou:.4}", r.image);
            }
        }
        let differ = raw
            .labels
            .pixels()
            .iter()
            .zip(&theirs)
            .filter(|(a, b)| a != b)
            .count();
        // At most 0.1 % of the pixels labelled differently: only near-ties of two
        // logits can flip, along class borders.
        assert!(
            differ * 1000 <= n,
            "{}: {differ} of {n} pixels differ",
            r.image
        );
        eprintln!("raw {}: {differ} of {n} pixels differ", r.image);
    }
}
