//! `semcell train segmenter`: a new DeepLabV3 classifier for the classes of a crops
//! folder (`semcell dataset crops`), trained on a CPU, exported as a normal segmenter.

use std::path::PathBuf;
use std::process::ExitCode;

use semcell_metrics::masks::MaskMetrics;
use semcell_train::{train_segmenter, SegmenterRequest};

use super::{train_error, Bars};
use crate::commands::models::ModelArgs;

pub(super) const HELP: &str = "\
Teaches a DeepLabV3 segmenter new classes on a CPU, the design's second training step.
The base network (DeepLabV3 MobileNetV2 by default) is frozen and cut before its last
1x1 convolution; its features of every crop are computed once with the backend (ONNX
Runtime when found, else tract) and kept in memory as f16. A new 1x1 classifier for
the crops' classes (background from the base's, the rest zero) is trained in candle
with per-cell softmax cross-entropy on the feature grid (targets: the mask's label at
the pixel each cell stands for; void 255 ignored) and AdamW with warm-up and cosine
decay. Each epoch the validation mIoU on the grid picks the best classifier; training
stops after --patience epochs without a better one. The exported model is then run by
semcell's own segmenter on every validation crop, and PA, mPA, mIoU and fwIoU are
reported at full resolution: for its arg-max labels; as the two-stage pipeline uses
a segmenter for a box of the crop's class, with `mask_rule = \"argmax\"` (the pixels
whose arg-max is that class) and `mask_rule = \"foreground\"` (those whose arg-max is
not the background: the detector names the class, the segmenter gives the extent;
the rule to use with a segmenter trained here); and for the box masks (what the
pipeline uses for classes the base does not know).

Default recipe: --epochs 20 --batch 16 --lr 0.003 --patience 5 --seed 0, weight
decay 1e-4.

Data: --crops is a `semcell dataset crops` folder of a split dataset (its --train and
--valid splits: SPLIT/JPEGImages/*.png and SPLIT/SegmentationClass/*.png, and
class_names.txt with `_background_` first).

Writes into --out: NAME.onnx, NAME.txt, NAME.toml (a segmenter: `semcell segment
--models OUT --segmenter NAME`), report.json (every epoch, both evaluations),
loss.png/svg and miou.png/svg (the curves), and train/features.onnx.

Example:
  semcell dataset crops --format ultralytics ../shared/data/tools/rokey crops
  semcell train segmenter --crops crops --out runs/tools-seg";

/// Arguments of `semcell train segmenter`.
#[derive(Debug, clap::Args)]
pub struct SegmenterArgs {
    /// The crops folder (`semcell dataset crops` of a split dataset).
    #[arg(long, value_name = "DIR")]
    crops: PathBuf,
    /// The split trained on.
    #[arg(long, default_value = "train")]
    train: String,
    /// The split validated on.
    #[arg(long, default_value = "valid")]
    valid: String,
    /// Base segmenter: a spec name on the models path, or a spec file.
    #[arg(long, value_name = "MODEL", default_value = "deeplabv3")]
    base: String,
    /// Output folder (the model and the run's files).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Name of the exported model.
    #[arg(long, default_value = "segmenter")]
    name: String,
    /// Epochs at most.
    #[arg(long, value_name = "N", default_value_t = 20)]
    epochs: usize,
    /// Crops per step.
    #[arg(long, value_name = "N", default_value_t = 16)]
    batch: usize,
    /// Peak learning rate.
    #[arg(long, value_name = "X", default_value_t = 0.003)]
    lr: f64,
    /// Seed of the crop order.
    #[arg(long, value_name = "S", default_value_t = 0)]
    seed: u64,
    /// Epochs without a better validation mIoU before stopping.
    #[arg(long, value_name = "N", default_value_t = 5)]
    patience: usize,
    /// Go on from OUT/train/last.safetensors (same crops and classes).
    #[arg(long)]
    resume: bool,
    #[command(flatten)]
    models: ModelArgs,
}

/// Runs `semcell train segmenter`.
pub(super) fn run(a: SegmenterArgs) -> anyhow::Result<ExitCode> {
    let request = SegmenterRequest {
        crops: a.crops.clone(),
        train_split: a.train.clone(),
        valid_split: a.valid.clone(),
        base: a.models.find(&a.base)?,
        out: a.out.clone(),
        name: a.name.clone(),
        epochs: a.epochs,
        batch: a.batch,
        lr: a.lr,
        seed: a.seed,
        patience: a.patience,
        backend: a.models.backend_options(),
        resume: a.resume,
    };
    let outcome = train_segmenter(&request, &mut Bars::default()).map_err(train_error)?;
    let (tf, te, tt) = outcome.seconds;
    println!(
        "trained {} epochs (best {}) on {} crops, {} validation crops",
        outcome.history.len(),
        outcome.best_epoch,
        outcome.crops.0,
        outcome.crops.1
    );
    println!(
        "time: features {tf:.1} s, epochs {te:.1} s ({:.1} s each), total {tt:.1} s",
        te / outcome.history.len().max(1) as f64
    );
    let row = |what: &str, m: &MaskMetrics| {
        println!(
            "{what:<28} PA {:.4}  mPA {:.4}  mIoU {:.4}  fwIoU {:.4}",
            m.pa, m.mpa, m.miou, m.fwiou
        )
    };
    row("valid crops, trained", &outcome.tuned);
    row("  argmax is the crop's class", &outcome.tuned_in_box);
    row("  argmax is not background", &outcome.tuned_foreground);
    row("valid crops, box masks", &outcome.boxes);
    let report = a.out.join("report.json");
    let text = serde_json::to_string_pretty(&outcome)?;
    semcell_io::atomic_write(&report, |w| std::io::Write::write_all(w, text.as_bytes()))?;
    println!(
        "model: {}; report: {}",
        outcome.spec.display(),
        report.display()
    );
    Ok(ExitCode::SUCCESS)
}
