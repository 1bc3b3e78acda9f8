//! DeepLabV3 (../shared/models/deeplabv3-mnv2-voc) on real crops against the Python
//! onnxruntime reference (reference/onnx_segment.py, golden in
//! tests/golden/segment/deeplab.json): two-stage masks on the COCO ground-truth boxes of
//! VOC classes (so detection does not enter), and raw full-frame label images.
//!
//! The reference reads PNGs of *our* decoding of the images (JPEG decoders differ by a
//! few levels, which alone moves ~1 % of a mask border), so the comparison isolates
//! segmentation. Regenerate the golden with
//! `cargo test --release -p semcell-perception --test segment_deeplab -- --ignored`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use semcell_core::{BBox, Detection, Mask, RgbImage};
use semcell_io::coco::RleJson;
use semcell_io::shared::{require, require_tool, shared_dir, workspace_root};
use semcell_perception::segment::{
    segment_detections, segment_raw, CropWindow, MaskRule, SegmentConfig, Segmenter,
};
use semcell_perception::{BackendOptions, ModelDirs};
use serde::Deserialize;

const MODEL: &str = "models/deeplabv3-mnv2-voc/deeplab_v3_1_default_1.opset11.onnx";

#[derive(Deserialize)]
struct Golden {
    decoded_by: String,
    image_checksums: BTreeMap<String, String>,
    margin_frac: f32,
    min_probability: f32,
    objects: Vec<Object>,
    raw: Vec<Raw>,
}

#[derive(Deserialize)]
struct Object {
    image: String,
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

/// PNGs of our decoding of every image the reference may read.
fn dump_decoded(dir: &Path) {
    let shared = shared_dir().unwrap();
    let coco =
        semcell_io::coco::read_dataset(shared.join("data/coco/instances_val2017_indoor_a.json"))
            .unwrap();
    let mut rels: Vec<String> = coco
        .images
        .iter()
        .map(|i| format!("data/coco/val2017/{}", i.file_name))
        .collect();
    rels.extend(
        [
            "data/images/000000000139.jpg",
            "data/images/000000001503.jpg",
            "data/images/000000002431.jpg",
            "data/rgbd/tum_fr1_desk/rgb/1305031453.359684.png",
        ]
        .map(String::from),
    );
    for rel in rels {
        let png = dir.join(format!("{}.png", rel.replace('/', "__")));
        semcell_io::write_color_png(png, &read(&rel)).unwrap();
    }
}

/// Runs reference/onnx_segment.py on our decoded images, writing `out`.
fn run_reference(decoded: &Path, out: &Path, max_images: usize) {
    let status = Command::new("python3")
        .arg(workspace_root().join("reference/onnx_segment.py"))
        .arg("--shared")
        .arg(shared_dir().unwrap())
        .arg("--decoded")
        .arg(decoded)
        .arg("--max-images")
        .arg(max_images.to_string())
        .arg("--out")
        .arg(out)
        .status()
        .unwrap();
    assert!(status.success(), "reference/onnx_segment.py failed");
}

fn reference_tools(test: &str) -> Option<()> {
    require_tool(
        "python3",
        &["-c", "import onnxruntime, cv2, numpy, pycocotools"],
        "python3 with onnxruntime, opencv, numpy and pycocotools",
        test,
    )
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
    assert!(
        golden.objects.len() >= 50,
        "golden has {} objects",
        golden.objects.len()
    );
    check_two_stage(&golden);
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
    run_reference(dir.path(), &out, 6);
    let golden = load_golden(&out);
    assert!(!golden.objects.is_empty());
    check_two_stage(&golden);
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
    run_reference(dir.path(), &golden_path(), 30);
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

fn check_two_stage(golden: &Golden) {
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
    let mut images: BTreeMap<&str, RgbImage> = BTreeMap::new();
    let mut ious = Vec::new();
    for o in &golden.objects {
        let img = images
            .entry(&o.image)
            .or_insert_with(|| read_checked(golden, &o.image));
        let bbox = BBox::new(o.bbox[0], o.bbox[1], o.bbox[2], o.bbox[3]);
        // Same crop as the reference (floor/ceil of the grown, clamped box).
        let w = CropWindow::from_box(&bbox, config.margin_frac, img.width(), img.height()).unwrap();
        assert_eq!(
            [w.x0, w.y0, w.width, w.height],
            o.window,
            "{} {}",
            o.image,
            o.label
        );
        // Our label map picks the class the reference's own COCO-to-VOC table picked.
        assert_eq!(
            config.label_map.resolve(&o.label, seg.labels()),
            Some(o.voc_class)
        );
        let det = Detection {
            class_index: 0,
            label: o.label.clone(),
            score: 1.0,
            bbox,
        };
        let out =
            segment_detections(img, None, std::slice::from_ref(&det), Some(&seg), &config).unwrap();
        let ours = &out.objects[0];
        assert_eq!(ours.method.name(), "segmenter", "{}", o.label);
        let theirs = decode(&o.mask);
        assert_eq!(theirs.count() as u64, o.area);
        let iou = ours.object.mask.iou(&theirs);
        ious.push(iou);
        // Tolerance from the issue: IoU >= 0.99 per object. Same pixels in; what may
        // differ is f32 rounding (normalisation, tract vs onnxruntime kernels, bilinear
        // weights), which can flip pixels only where two logits nearly tie.
        assert!(
            iou >= 0.99,
            "{} {} {:?}: IoU {iou:.4} (ours {} px, reference {} px)",
            o.image,
            o.label,
            o.bbox,
            ours.object.mask.count(),
            theirs.count()
        );
        // The probability rule (softmax per cell, interpolated, >= threshold): same
        // tolerance and reason.
        let out = segment_detections(img, None, &[det], Some(&seg), &config_p).unwrap();
        let iou_p = out.objects[0].object.mask.iou(&decode(&o.mask_probability));
        assert!(
            iou_p >= 0.99,
            "{} {}: probability rule IoU {iou_p:.4}",
            o.image,
            o.label
        );
        ious.push(iou_p);
    }
    let min = ious.iter().copied().fold(1.0, f64::min);
    let mean = ious.iter().sum::<f64>() / ious.len() as f64;
    eprintln!(
        "{} objects x 2 rules: mask IoU min {min:.4}, mean {mean:.5}",
        golden.objects.len()
    );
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
