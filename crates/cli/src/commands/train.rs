//! `semcell train detector`: a new YOLOX head for the user's classes, and `semcell train
//! segmenter` (`segmenter.rs`): a new DeepLabV3 classifier, each trained on a CPU
//! (`semcell_train`) and exported as a normal model.

mod segmenter;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Subcommand;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use semcell_train::data::DataSource;
use semcell_train::{train_detector, Progress, TrainConfig, TrainError, TrainRequest};

use super::models::ModelArgs;
use crate::exit::bad_input;

const DETECTOR_HELP: &str = "\
Teaches a YOLOX detector new classes on a CPU. The base network (YOLOX-nano by
default) is frozen up to its head's 1x1 stems; its features there (the feature
pyramid's outputs) of every training image and of --copies augmented copies
(horizontal flip p 0.5, scale jitter 0.6-1.4 by padding or cropping,
brightness/contrast/saturation x 0.7-1.3; seeded) are computed once with the backend
(ONNX Runtime when found, else tract) and kept in memory as f16. The head is trained
in candle from the base's weights: the stems, the branch convolutions (two blocks of
a depthwise 3x3 and a 1x1 convolution per branch and stride) and the box and
objectness 1x1 convs, with a fresh class conv (prior 0.01); --train branches keeps
the stems frozen (its cache is their outputs), --train head the branches too. YOLOX's
SimOTA assignment and loss (5 IoU + objectness + class BCE), AdamW with warm-up and
cosine decay. Each epoch, mAP@0.5 on the validation set (the COCO evaluator of
`semcell eval detections`, over classes with >= 10 validation objects) picks the best
head; training stops after --patience epochs without a better one.

Default recipe: --train stems --epochs 12 --batch 16 --lr 0.002 --branch-lr 1
--copies 2 --patience 8 --seed 0, weight decay 5e-4, 1 warm-up epoch. The feature
pyramid and the backbone stay frozen.

Data: --data is a labelled dataset (ultralytics data.yaml folder by default; --format
for yolo, labelme, voc, coco); its `train` split is trained on, its `valid` split
validates unless --valid names another dataset. Every problem in the labels (class id
out of range, missing labels, bad numbers) is refused before anything is written
(exit 2; `semcell dataset check` lists them all).

Writes into --out: NAME.onnx, NAME.txt, NAME.toml (a model: `semcell detect --models
OUT --model NAME`), and train/: config.json, features.onnx, last.safetensors (head
and AdamW moments; --resume goes on from it), best.safetensors, state.json (every
epoch's loss and mAP), loss.png/svg and map.png/svg (the curves), valid_gt.json,
valid_detections.json and valid_report.json (the best head on the validation set).

Examples:
  # The default recipe on the rokey tools (17 classes)
  semcell train detector --data ../shared/data/tools/rokey --out runs/tools
  semcell eval detections --gt runs/tools/train/valid_gt.json \\
      --pred runs/tools/train/valid_detections.json
  semcell detect --models runs/tools --model detector photo.jpg

  # A quick run: 5 epochs, 1 augmented copy, 2 threads, then 5 more from its checkpoint
  semcell train detector --data DIR --out runs/quick --epochs 5 --copies 1 --threads 2
  semcell train detector --data DIR --out runs/quick --epochs 10 --copies 1 --threads 2 --resume";

/// Arguments of `semcell train`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    which: Which,
}

#[derive(Debug, Subcommand)]
enum Which {
    /// Train a new head of a YOLOX detector for a labelled dataset's classes.
    #[command(after_long_help = DETECTOR_HELP)]
    Detector(DetectorArgs),
    /// Train a new classifier of a DeepLabV3 segmenter for a crops folder's classes.
    #[command(after_long_help = segmenter::HELP)]
    Segmenter(segmenter::SegmenterArgs),
}

/// How far back from its predictions `semcell train detector` trains the base network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Part {
    /// The 1x1 predictions only.
    Head,
    /// The predictions and the branch convolutions.
    Branches,
    /// The predictions, the branch convolutions and the stems.
    Stems,
}

/// Arguments of `semcell train detector`.
#[derive(Debug, clap::Args)]
pub struct DetectorArgs {
    /// The labelled dataset (its `train` split is trained on).
    #[arg(long, value_name = "DIR")]
    data: PathBuf,
    /// Label format of --data and --valid.
    #[arg(long, default_value = "ultralytics")]
    format: String,
    /// Validation dataset [default: the `valid` split of --data].
    #[arg(long, value_name = "DIR")]
    valid: Option<PathBuf>,
    /// Base detector: a YOLOX spec name on the models path, or a spec file.
    #[arg(long, value_name = "MODEL", default_value = "yolox-nano")]
    base: String,
    /// Output folder (the model and the run's files).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Name of the exported model.
    #[arg(long, default_value = "detector")]
    name: String,
    /// Epochs at most.
    #[arg(long, value_name = "N")]
    epochs: Option<usize>,
    /// Images per step.
    #[arg(long, value_name = "N")]
    batch: Option<usize>,
    /// Peak learning rate.
    #[arg(long, value_name = "X")]
    lr: Option<f64>,
    /// Seed of augmentation, initialisation and batch order.
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// Augmented copies per training image.
    #[arg(long, value_name = "N")]
    copies: Option<usize>,
    /// Epochs without a better validation mAP@0.5 before stopping.
    #[arg(long, value_name = "N")]
    patience: Option<usize>,
    /// Go on from OUT/train/last.safetensors (same data and classes).
    #[arg(long)]
    resume: bool,
    /// What is trained: `head` (the 1x1 predictions), `branches` (and YOLOX's
    /// cls_convs and reg_convs), `stems` (and the 1x1 stems before them), each from
    /// its pretrained weights [default: stems].
    #[arg(long, value_enum, value_name = "PART")]
    train: Option<Part>,
    /// The branch convolutions' (and stems') learning rate as a fraction of --lr.
    #[arg(long, value_name = "X")]
    branch_lr: Option<f64>,
    #[command(flatten)]
    models: ModelArgs,
}

/// Runs `semcell train`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.which {
        Which::Detector(a) => detector(a),
        Which::Segmenter(a) => segmenter::run(a),
    }
}

fn detector(a: DetectorArgs) -> anyhow::Result<ExitCode> {
    let defaults = TrainConfig::default();
    let config = TrainConfig {
        epochs: a.epochs.unwrap_or(defaults.epochs),
        batch: a.batch.unwrap_or(defaults.batch),
        lr: a.lr.unwrap_or(defaults.lr),
        seed: a.seed.unwrap_or(defaults.seed),
        copies: a.copies.unwrap_or(defaults.copies),
        patience: a.patience.unwrap_or(defaults.patience),
        threads: a.models.threads,
        branches: a.train.map_or(defaults.branches, |p| p != Part::Head),
        stems: a.train.map_or(defaults.stems, |p| p == Part::Stems),
        branch_lr: a.branch_lr.unwrap_or(defaults.branch_lr),
        ..defaults
    };
    let base = a.models.find(&a.base)?;
    let source = |path: &PathBuf, split: &str| DataSource {
        path: path.clone(),
        format: a.format.clone(),
        split: Some(split.to_string()),
    };
    let request = TrainRequest {
        train: source(&a.data, "train"),
        valid: source(a.valid.as_ref().unwrap_or(&a.data), "valid"),
        base,
        out: a.out.clone(),
        name: a.name.clone(),
        config,
        backend: a.models.backend_options(),
        resume: a.resume,
    };
    let outcome = train_detector(&request, &mut Bars::default()).map_err(train_error)?;
    let t = outcome.seconds;
    println!(
        "trained {} epochs (best {}) on {} samples, {} validation images, backbone on {}",
        outcome.history.len(),
        outcome.best_epoch,
        outcome.samples.0,
        outcome.samples.1,
        outcome.backend
    );
    println!(
        "time: features {:.1} s, epochs {:.1} s ({:.1} s each), total {:.1} s",
        t.features,
        t.epochs,
        t.epochs / outcome.history.len().max(1) as f64,
        t.total
    );
    let ev = &outcome.evaluation;
    println!(
        "valid mAP@0.5 {:.4} over {} classes (with >= {} objects, or all when none has); mAP@[0.5:0.95] {:.4}",
        ev.map50,
        ev.classes.len(),
        request.config.min_instances,
        ev.report.stats.ap
    );
    let e = &outcome.exported;
    println!(
        "model: {}, {}, {}",
        e.onnx.display(),
        e.spec.display(),
        e.labels.display()
    );
    println!(
        "run it with: semcell detect --models {} --model {} IMAGE",
        a.out.display(),
        a.name
    );
    Ok(ExitCode::SUCCESS)
}

pub(super) fn train_error(e: TrainError) -> anyhow::Error {
    if e.is_bad_input() {
        bad_input(e)
    } else {
        anyhow::Error::new(e)
    }
}

/// Progress bars on a terminal; one line per stage when piped.
#[derive(Default)]
pub(super) struct Bars {
    bar: Option<ProgressBar>,
    stage: String,
}

impl Progress for Bars {
    fn start(&mut self, stage: &str, len: u64) {
        self.stage = stage.to_string();
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
            if let Ok(style) =
                ProgressStyle::with_template("{prefix:>16} {bar:30} {pos}/{len} {elapsed} {msg}")
            {
                bar.set_style(style);
            }
            bar.set_prefix(stage.to_string());
            self.bar = Some(bar);
        }
    }

    fn step(&mut self, message: &str) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
            if !message.is_empty() {
                bar.set_message(message.to_string());
            }
        }
    }

    fn finish(&mut self, summary: &str) {
        match self.bar.take() {
            Some(bar) => bar.finish_with_message(summary.to_string()),
            None => eprintln!("{}: {summary}", self.stage),
        }
    }
}
