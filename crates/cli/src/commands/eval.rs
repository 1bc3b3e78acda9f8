//! `semcell eval`: COCO detection metrics and mask metrics against ground truth.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::Subcommand;
use semcell_metrics::coco::report::{DetectionConfig, DetectionReport};
use semcell_metrics::coco::IouType;
use semcell_metrics::masks::{MaskConfig, MaskReport};
use semcell_metrics::EvalError;

use crate::exit::bad_input;

mod misses;
mod sweep;
mod synthetic;

const DETECTIONS_HELP: &str = "\
Evaluates a COCO results file (a JSON array of {image_id, category_id, bbox, score}, or
with `segmentation` as compressed RLE) against a COCO instances file, exactly as
pycocotools' COCOeval does: the 12 summary numbers (AP, AP50, AP75, APs/m/l,
AR1/10/100, ARs/m/l), AP per class, mAP at each IoU threshold 0.05..0.95, and
precision/recall at confidence thresholds 0.05..0.95 at one IoU (--iou): detections
with score >= t, matched greedily by score per image and class as COCOeval matches
them, counts pooled over classes.

Image and category ids come from the ground truth. Detections on unknown images, an
empty results file or missing fields are errors (exit 2), as pycocotools fails on them;
detections of categories not in the ground truth are ignored, as pycocotools does.

With --out DIR: DIR/detections.json (the report with its configuration) and the plots
pr_curve, map_vs_iou, pr_vs_confidence as PNG and SVG.

Examples:
  semcell eval detections --gt instances_val2017.json --pred results.json
  semcell eval detections --gt coco.json --pred results.json --iou 0.75 --out eval/
  semcell eval detections --gt coco.json --pred masks.json --iou-type segm
  semcell eval detections --gt cell/truth/coco.json --pred detect/results.json --json";

const MASKS_HELP: &str = "\
PA, mPA, mIoU and fwIoU (Long et al.; the design's Eq. 5.2-5.5), over all pixels of all
images, per class and overall. Either two folders of label PNGs paired by file name
(palette PNGs as in VOC, whose palette index is the class id, or 8/16-bit greyscale), or
a COCO instances file and a COCO results file with masks (instances are painted with
their category id, background 0; predictions below --score are left out; where masks
overlap the higher score wins; crowd regions are ignored).

Ground-truth pixels with an ignore label (default 255, VOC's borders) are left out; a
predicted ignore label is a miss. Classes absent from the ground truth do not enter mPA,
enter mIoU with IoU 0 when predicted, and have weight 0 in fwIoU (FCN's conventions).

Examples:
  semcell eval masks --gt VOC2012/SegmentationClass --pred predictions/
  semcell eval masks --gt labels/ --pred out/labels/ --ignore 255 --ignore 0
  semcell eval masks --gt cell/truth --pred out/ --suffix .class.png   # a synthetic cell
  semcell eval masks --gt coco.json --pred segment/results.json --score 0.3 --out eval/";

const SWEEP_HELP: &str = "\
The design's Table 5.2: the two-stage segmenter at input sizes 64, 128, 256 and 512 on
annotated COCO images, scored with PA, mPA, mIoU and fwIoU, with the mean time per
object. The ground truth is reduced to the categories the segmenter knows (for VOC's
DeepLabV3: person, chair, couch, dining table, tv, bottle, potted plant, ...) and the
images showing one (other objects are background); each box (the ground truth's, or
with --boxes detector the detector's with score >= --score) is cropped with a 10 %
margin, seen by the segmenter at NxN, and its mask mapped back to the image.

DeepLabV3's ONNX graph is fixed at 257x257 (declared input, a 33x33 average pool and
fixed upsampling factors), so neither tract nor ONNX Runtime runs it at another size by
overriding the input shape. A spec named `<segmenter>-<N>` on the models path is the
network made for input N and runs natively: bench/deeplab_at_size.py writes DeepLabV3's
(those numbers recomputed for N, weights untouched). Without one, size N is emulated:
the crop is resized to NxN, then stretched to 257x257; the segmenter sees an NxN input's
detail, but 512 cannot add detail beyond 257 and the inference time is the same at
every N. The table marks each row native or emulated.

Written to --out: sweep.json (the table, per-class numbers, the effective config),
gt.json (the reduced ground truth), results_N.json (each size's masks as COCO
results) and the figures sweep_metrics and sweep_time (PNG + SVG).
`semcell eval masks --gt OUT/gt.json --pred OUT/results_N.json` gives row N's numbers.

Examples:
  semcell eval sweep                      # ../shared/data/coco, ground-truth boxes
  semcell eval sweep --boxes detector --detector yolov12n --backend ort
  semcell eval sweep --size 128 --size 257 --out sweep-257/
  # Native sizes: DeepLabV3 rewritten for each (needs `pip install onnx`)
  python3 bench/deeplab_at_size.py --out deeplab-sizes 64 128 256 512
  semcell eval sweep --models deeplab-sizes --out sweep-native/
  semcell eval sweep --gt instances.json --images val2017/ --json";

/// Arguments of `semcell eval`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    which: Which,
}

#[derive(Debug, Subcommand)]
enum Which {
    /// COCO AP/AR (pycocotools-equal), mAP vs IoU, precision/recall vs confidence.
    #[command(after_help = DETECTIONS_HELP)]
    Detections(DetectionArgs),
    /// PA, mPA, mIoU, fwIoU over label images or COCO masks.
    #[command(after_help = MASKS_HELP)]
    Masks(MaskArgs),
    /// Segmenter input-size sweep: PA, mPA, mIoU, fwIoU and time per size.
    #[command(after_help = SWEEP_HELP)]
    Sweep(sweep::SweepArgs),
    /// The online stage on rendered cells against their truth: tools found in their
    /// regions and 3D centroid errors, with a detector (e.g. one taught on other seeds)
    /// or the oracle.
    Synthetic(synthetic::SyntheticArgs),
}

#[derive(Debug, clap::Args)]
struct DetectionArgs {
    /// COCO instances file (ground truth).
    #[arg(long, value_name = "FILE")]
    gt: PathBuf,
    /// COCO results file (detections).
    #[arg(long, value_name = "FILE")]
    pred: PathBuf,
    /// Compare boxes or masks.
    #[arg(long, value_enum, default_value = "bbox")]
    iou_type: IouKind,
    /// IoU threshold of the confidence table and the PR curve.
    #[arg(long, default_value_t = 0.5)]
    iou: f64,
    /// Write detections.json and the plots here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the report as JSON instead of tables.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum IouKind {
    Bbox,
    Segm,
}

#[derive(Debug, clap::Args)]
struct MaskArgs {
    /// Ground truth: a folder of label PNGs, or a COCO instances file.
    #[arg(long, value_name = "DIR|FILE")]
    gt: PathBuf,
    /// Prediction: a folder of label PNGs, or a COCO results file with masks.
    #[arg(long, value_name = "DIR|FILE")]
    pred: PathBuf,
    /// Ground-truth label to leave out (repeatable; default 255).
    #[arg(long, value_name = "LABEL")]
    ignore: Vec<u16>,
    /// COCO predictions: minimum score of a painted mask.
    #[arg(long, default_value_t = 0.5)]
    score: f64,
    /// Label folders: only files whose name ends with this.
    #[arg(long, default_value = ".png", value_name = "SUFFIX")]
    suffix: String,
    /// Write masks.json here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the report as JSON instead of tables.
    #[arg(long)]
    json: bool,
}

/// Runs `semcell eval`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.which {
        Which::Detections(a) => detections(a),
        Which::Masks(a) => masks(a),
        Which::Sweep(a) => sweep::run(a),
        Which::Synthetic(a) => synthetic::run(a),
    }
}

fn detections(a: DetectionArgs) -> anyhow::Result<ExitCode> {
    let config = DetectionConfig {
        iou_type: match a.iou_type {
            IouKind::Bbox => IouType::Bbox,
            IouKind::Segm => IouType::Segm,
        },
        iou: a.iou,
        ..DetectionConfig::default()
    };
    let report = DetectionReport::from_files(&a.gt, &a.pred, &config).map_err(classify)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", semcell_metrics::text::detection_table(&report));
    }
    if let Some(dir) = &a.out {
        create_dir(dir)?;
        let json = dir.join("detections.json");
        write_json(&json, &report)?;
        let mut files = vec![json];
        files.extend(semcell_metrics::figures::detection_figures(&report, dir).map_err(classify)?);
        for f in files {
            eprintln!("wrote {}", f.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn masks(a: MaskArgs) -> anyhow::Result<ExitCode> {
    let config = MaskConfig {
        ignore: if a.ignore.is_empty() {
            MaskConfig::default().ignore
        } else {
            a.ignore.clone()
        },
        min_score: a.score,
        file_suffix: a.suffix.clone(),
    };
    let report: MaskReport = match (a.gt.is_dir(), a.pred.is_dir()) {
        (true, true) => semcell_metrics::masks::evaluate_label_folders(&a.gt, &a.pred, &config),
        (false, false) => semcell_metrics::masks::evaluate_coco_masks(&a.gt, &a.pred, &config),
        _ => {
            return Err(bad_input(anyhow::anyhow!(
                "--gt {:?} and --pred {:?} must both be label folders or both COCO JSON files",
                a.gt,
                a.pred
            )))
        }
    }
    .map_err(classify)?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", semcell_metrics::text::mask_table(&report));
    }
    if let Some(dir) = &a.out {
        create_dir(dir)?;
        let json = dir.join("masks.json");
        write_json(&json, &report)?;
        eprintln!("wrote {}", json.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// Input problems exit 2; failures to write outputs exit 1.
fn classify(e: EvalError) -> anyhow::Error {
    use semcell_io::coco::CocoError;
    match e {
        EvalError::Plot { .. } | EvalError::Io(_) | EvalError::Coco(CocoError::Write { .. }) => {
            e.into()
        }
        other => bad_input(other),
    }
}

fn create_dir(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating output folder {dir:?}"))
}

fn write_json(path: &Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value)?;
    semcell_io::atomic_write(path, |w| std::io::Write::write_all(w, text.as_bytes()))
        .with_context(|| format!("writing {path:?}"))
}
