//! `semcell bench perception`: per-stage latency of the perception pipeline on a real
//! 640x480 frame: detection (preprocess, inference, decode, NMS), two-stage
//! segmentation of 1, 2, 3 detected objects (crop/resize, segmenter inference, remap)
//! and raw full-frame segmentation, for each backend. Warm-up runs, then N timed runs;
//! mean, standard deviation and median per stage. `--export DIR` writes the frame, the
//! boxes and our numbers for the Python peer (bench/python_pipeline.py), which runs
//! the same pipeline with onnxruntime + numpy + OpenCV and prints the ratios.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::Context;
use semcell_core::{BBox, Detection, RgbImage};
use semcell_perception::segment::{
    segment_raw, segmenter_mask, CropWindow, SegmentConfig, SegmentTimings, Segmenter,
};
use semcell_perception::{BackendKind, BackendOptions, Detector, ModelDirs, PerceptionError};
use serde::Serialize;

use crate::exit::{bad_input, ResultExt};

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
    /// Threads per inference.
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

/// One measured stage.
#[derive(Debug, Serialize)]
struct Row {
    backend: BackendKind,
    case: String,
    stage: &'static str,
    mean_ms: f64,
    std_ms: f64,
    median_ms: f64,
}

#[derive(Serialize)]
struct Report {
    frame: String,
    width: u32,
    height: u32,
    detector: String,
    segmenter: String,
    threads: usize,
    warmup: usize,
    repeats: usize,
    rows: Vec<Row>,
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
                CropWindow::from_box(&d.bbox, config.margin_frac, image.width(), image.height())?;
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

/// Warm-up, then `repeats` runs of `f`, each returning its stage durations.
fn measure<const N: usize>(
    args: &Args,
    mut f: impl FnMut() -> anyhow::Result<[Duration; N]>,
) -> anyhow::Result<Vec<[Duration; N]>> {
    for _ in 0..args.warmup {
        f()?;
    }
    (0..args.repeats).map(|_| f()).collect()
}

fn rows_for<const N: usize>(
    kind: BackendKind,
    case: &str,
    stages: [&'static str; N],
    samples: &[[Duration; N]],
) -> Vec<Row> {
    let mut rows: Vec<Row> = (0..N)
        .map(|i| stats(kind, case, stages[i], samples.iter().map(|s| s[i])))
        .collect();
    rows.push(stats(
        kind,
        case,
        "total",
        samples.iter().map(|s| s.iter().sum()),
    ));
    rows
}

fn stats(
    kind: BackendKind,
    case: &str,
    stage: &'static str,
    d: impl Iterator<Item = Duration>,
) -> Row {
    let mut ms: Vec<f64> = d.map(|d| d.as_secs_f64() * 1e3).collect();
    ms.sort_by(f64::total_cmp);
    let n = ms.len() as f64;
    let mean = ms.iter().sum::<f64>() / n;
    let var = ms.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    let mid = ms.len() / 2;
    let median = if ms.len() % 2 == 1 {
        ms[mid]
    } else {
        0.5 * (ms[mid - 1] + ms[mid])
    };
    Row {
        backend: kind,
        case: case.to_string(),
        stage,
        mean_ms: mean,
        std_ms: var.sqrt(),
        median_ms: median,
    }
}

fn bench_detector(
    detector: &Detector,
    image: &RgbImage,
    kind: BackendKind,
    args: &Args,
) -> Vec<Row> {
    let samples = measure(args, || {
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
    let samples = measure(args, || {
        let mut t = SegmentTimings::default();
        for b in boxes {
            let bbox = BBox::new(b.bbox[0], b.bbox[1], b.bbox[2], b.bbox[3]);
            segmenter_mask(image, &bbox, segmenter, b.segmenter_class, config, &mut t)?;
        }
        Ok([t.crop_resize, t.inference, t.remap])
    })?;
    let case = format!("two_stage_{}", boxes.len());
    Ok(rows_for(
        kind,
        &case,
        ["crop_resize", "inference", "remap"],
        &samples,
    ))
}

fn bench_raw(
    segmenter: &Segmenter,
    image: &RgbImage,
    config: &SegmentConfig,
    kind: BackendKind,
    args: &Args,
) -> anyhow::Result<Vec<Row>> {
    let samples = measure(args, || {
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

fn print_table(r: &Report) {
    println!(
        "{} ({}x{}), detector {}, segmenter {}, {} thread(s), {} warm-up + {} runs",
        r.frame, r.width, r.height, r.detector, r.segmenter, r.threads, r.warmup, r.repeats
    );
    println!(
        "{:<7} {:<12} {:<12} {:>9} {:>8} {:>9}",
        "backend", "case", "stage", "mean ms", "std ms", "median ms"
    );
    for row in &r.rows {
        println!(
            "{:<7} {:<12} {:<12} {:>9.2} {:>8.2} {:>9.2}",
            row.backend.name(),
            row.case,
            row.stage,
            row.mean_ms,
            row.std_ms,
            row.median_ms
        );
    }
}
