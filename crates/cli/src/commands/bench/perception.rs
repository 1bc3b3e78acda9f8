//! `semcell bench perception`: per-stage latency of the perception pipeline on a real
//! 640x480 frame: detection (preprocess, inference, decode, NMS), two-stage
//! segmentation of 1, 2, 3 detected objects (crop/resize, segmenter inference, remap)
//! and raw full-frame segmentation, for each backend. Warm-up runs, then N timed runs;
//! mean, standard deviation and median per stage. `--export DIR` writes the frame, the
//! boxes and our numbers for the Python peer (bench/python_pipeline.py), which runs
//! the same pipeline with onnxruntime + numpy + OpenCV and prints the ratios.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use anyhow::Context;
use semcell_core::{BBox, Detection, PixelWindow, RgbImage};
use semcell_perception::segment::{
    segment_raw, segmenter_masks, SegmentConfig, SegmentTimings, Segmenter,
};
use semcell_perception::{BackendKind, BackendOptions, Detector, ModelDirs, PerceptionError};
use serde::Serialize;

use crate::exit::{bad_input, ResultExt};

mod stats;

use stats::{measure, print_table, rows_for, rows_with_total, Report, Row};

const EXAMPLES: &str = "\
Examples:
  # Both backends, 1 thread, 3 warm-up and 20 timed runs per case, on TUM fr1/desk frame 0
  semcell bench perception --repeats 20

  # Side by side with the same pipeline in Python (onnxruntime + numpy + OpenCV)
  semcell bench perception --export /tmp/pb --json > /tmp/pb/ours.json
  python3 bench/python_pipeline.py /tmp/pb

  # Another frame, detector and thread count; tract only
  semcell bench perception --image photo.png --detector nanodet-m --threads 2 --backend tract

The k objects of the two-stage cases are the detector's k best boxes on the frame;
each is segmented by the segmenter (its class only selects the channel read).";

/// Arguments of `semcell bench perception`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = EXAMPLES)]
pub struct Args {
    /// 640x480 colour frame [default: TUM fr1/desk frame 0 from the shared data].
    #[arg(long, value_name = "FILE")]
    image: Option<PathBuf>,
    /// Detector spec.
    #[arg(long, value_name = "NAME", default_value = "yolox-nano")]
    detector: String,
    /// Segmenter spec.
    #[arg(long, value_name = "NAME", default_value = "deeplabv3")]
    segmenter: String,
    /// Backends to measure (repeatable) [default: tract and ort].
    #[arg(long, value_name = "tract|ort")]
    backend: Vec<BackendKind>,
    /// Thread budget: the detector's threads, and the segmenter's lanes (crops run side
    /// by side, one thread each).
    #[arg(long, value_name = "N", default_value_t = 1)]
    threads: usize,
    /// Largest number of objects for the two-stage cases (1..=K).
    #[arg(long, value_name = "K", default_value_t = 3)]
    objects: usize,
    /// Untimed runs before measuring each case.
    #[arg(long, value_name = "N", default_value_t = 3)]
    warmup: usize,
    /// Timed runs per case.
    #[arg(long, value_name = "N", default_value_t = 20)]
    repeats: usize,
    /// Models directory searched first.
    #[arg(long = "models", value_name = "DIR")]
    models: Vec<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Write frame.png, boxes.json and meta.json here for bench/python_pipeline.py.
    #[arg(long, value_name = "DIR")]
    export: Option<PathBuf>,
}

/// The boxes the two-stage cases segment (exported for the peer).
#[derive(Serialize)]
struct BenchBox {
    label: String,
    score: f32,
    bbox: [f32; 4],
    segmenter_class: usize,
    window: [u32; 4],
}

/// Runs `semcell bench perception`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.repeats == 0 || args.objects == 0 {
        return Err(bad_input(anyhow::anyhow!(
            "--repeats and --objects must be at least 1"
        )));
    }
    let frame_path = match &args.image {
        Some(p) => p.clone(),
        None => semcell_io::shared::shared_path("data/rgbd/tum_fr1_desk/rgb/1305031453.359684.png")
            .ok_or_else(|| bad_input(anyhow::anyhow!("no shared data; give --image FILE")))?,
    };
    let image = semcell_io::read_color(&frame_path).bad_input()?;
    let dirs = ModelDirs::discover(&args.models);
    let backends = if args.backend.is_empty() {
        vec![BackendKind::Tract, BackendKind::Ort]
    } else {
        args.backend.clone()
    };
    let config = SegmentConfig::default();
    let mut rows = Vec::new();
    let mut boxes: Option<Vec<BenchBox>> = None;
    for kind in backends {
        let options = BackendOptions {
            kind,
            threads: args.threads,
        };
        let detector = match load(&dirs, &args.detector, &options, Detector::load) {
            Ok(d) => d,
            Err(e) if kind == BackendKind::Ort => {
                eprintln!("skipping ort: {e:#}");
                continue;
            }
            Err(e) => return Err(e),
        };
        let segmenter = load(&dirs, &args.segmenter, &options, |m, o| {
            Segmenter::load(m, o).map_err(|e| match e {
                semcell_perception::segment::SegmentError::Model(p) => p,
                other => PerceptionError::InvalidInput(other.to_string()),
            })
        })?;
        // The detector's best boxes, the same for every backend (the first one's).
        let found = detector.detect(&image).context("detecting")?.detections;
        let chosen = boxes
            .get_or_insert_with(|| pick_boxes(&found, &segmenter, &config, &image, args.objects));
        if chosen.len() < args.objects {
            return Err(bad_input(anyhow::anyhow!(
                "the detector found {} objects in {}, --objects asks for {}",
                chosen.len(),
                frame_path.display(),
                args.objects
            )));
        }
        rows.extend(bench_detector(&detector, &image, kind, &args));
        for k in 1..=args.objects {
            rows.extend(bench_two_stage(
                &segmenter,
                &image,
                &chosen[..k],
                &config,
                kind,
                &args,
            )?);
        }
        rows.extend(bench_raw(&segmenter, &image, &config, kind, &args)?);
    }
    let report = Report {
        frame: frame_path.display().to_string(),
        width: image.width(),
        height: image.height(),
        detector: args.detector.clone(),
        segmenter: args.segmenter.clone(),
        threads: args.threads,
        warmup: args.warmup,
        repeats: args.repeats,
        rows,
    };
    if let Some(dir) = &args.export {
        export(dir, &image, boxes.as_deref().unwrap_or(&[]), &report)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_table(&report);
    }
    Ok(ExitCode::SUCCESS)
}

fn load<T>(
    dirs: &ModelDirs,
    name: &str,
    options: &BackendOptions,
    f: impl Fn(&semcell_perception::ResolvedModel, &BackendOptions) -> Result<T, PerceptionError>,
) -> anyhow::Result<T> {
    let model = dirs.find(name).bad_input()?;
    f(&model, options).with_context(|| format!("loading {name} with {}", options.kind))
}

/// The `k` best detections, with the segmenter class each reads (its own class when
/// the segmenter knows it, else class 1: the class does not change the work done).
fn pick_boxes(
    found: &[Detection],
    segmenter: &Segmenter,
    config: &SegmentConfig,
    image: &RgbImage,
    k: usize,
) -> Vec<BenchBox> {
    found
        .iter()
        .take(k)
        .filter_map(|d| {
            let w =
                PixelWindow::from_box(&d.bbox, config.margin_frac, image.width(), image.height())?;
            Some(BenchBox {
                label: d.label.clone(),
                score: d.score,
                bbox: [d.bbox.x0, d.bbox.y0, d.bbox.x1, d.bbox.y1],
                segmenter_class: config
                    .label_map
                    .resolve(&d.label, segmenter.labels())
                    .unwrap_or(1),
                window: [w.x0, w.y0, w.width, w.height],
            })
        })
        .collect()
}

fn bench_detector(
    detector: &Detector,
    image: &RgbImage,
    kind: BackendKind,
    args: &Args,
) -> Vec<Row> {
    let samples = measure(args.warmup, args.repeats, || {
        let t = detector.detect(image)?.timings;
        Ok([t.preprocess, t.inference, t.decode, t.nms])
    });
    match samples {
        Ok(s) => rows_for(
            kind,
            "detect",
            ["preprocess", "inference", "decode", "nms"],
            &s,
        ),
        Err(e) => {
            eprintln!("detect with {kind}: {e:#}");
            Vec::new()
        }
    }
}

fn bench_two_stage(
    segmenter: &Segmenter,
    image: &RgbImage,
    boxes: &[BenchBox],
    config: &SegmentConfig,
    kind: BackendKind,
    args: &Args,
) -> anyhow::Result<Vec<Row>> {
    let jobs: Vec<(BBox, usize)> = boxes
        .iter()
        .map(|b| {
            let bbox = BBox::new(b.bbox[0], b.bbox[1], b.bbox[2], b.bbox[3]);
            (bbox, b.segmenter_class)
        })
        .collect();
    let samples = measure(args.warmup, args.repeats, || {
        let mut t = SegmentTimings::default();
        let t0 = Instant::now();
        segmenter_masks(image, &jobs, segmenter, config, &mut t)?;
        Ok([t.crop_resize, t.inference, t.remap, t0.elapsed()])
    })?;
    let case = format!("two_stage_{}", boxes.len());
    // The crops run side by side on the segmenter's lanes: the stages are summed over
    // the crops, the total is the wall time.
    let stages: Vec<[Duration; 3]> = samples.iter().map(|s| [s[0], s[1], s[2]]).collect();
    let walls: Vec<Duration> = samples.iter().map(|s| s[3]).collect();
    Ok(rows_with_total(
        kind,
        &case,
        ["crop_resize", "inference", "remap"],
        &stages,
        &walls,
    ))
}

fn bench_raw(
    segmenter: &Segmenter,
    image: &RgbImage,
    config: &SegmentConfig,
    kind: BackendKind,
    args: &Args,
) -> anyhow::Result<Vec<Row>> {
    let samples = measure(args.warmup, args.repeats, || {
        let t = segment_raw(image, segmenter, config.sampling)?.timings;
        Ok([t.crop_resize, t.inference, t.remap])
    })?;
    Ok(rows_for(
        kind,
        "raw",
        ["crop_resize", "inference", "remap"],
        &samples,
    ))
}

fn export(
    dir: &std::path::Path,
    image: &RgbImage,
    boxes: &[BenchBox],
    report: &Report,
) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    semcell_io::write_color_png(dir.join("frame.png"), image)?;
    let meta = serde_json::json!({
        "detector": report.detector,
        "segmenter": report.segmenter,
        "threads": report.threads,
        "warmup": report.warmup,
        "repeats": report.repeats,
        "margin_frac": SegmentConfig::default().margin_frac,
        "boxes": boxes,
    });
    semcell_io::atomic_write(dir.join("meta.json"), |w| {
        serde_json::to_writer_pretty(&mut *w, &meta)?;
        Ok(())
    })?;
    Ok(())
}
